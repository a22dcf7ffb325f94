#pragma once

#include <string>

#include "fuzzy/engine.hpp"

namespace fuzzy {

/// Writes an engine in fuzzylite's FLL format, so that the `fuzzylite` tool can evaluate the
/// same engine. Numbers are written in the shortest form that reads back as the same double.
/// An exact (resolution 0) Centroid or Bisector is written with kDefaultResolution samples,
/// since fuzzylite only samples.
[[nodiscard]] std::string to_fll(const Engine& engine);

}  // namespace fuzzy
