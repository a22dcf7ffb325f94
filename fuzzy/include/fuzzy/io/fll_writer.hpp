#pragma once

#include <string>

#include "fuzzy/engine.hpp"

namespace fuzzy {

/// Writes an engine in fuzzylite's FLL format, so that the `fuzzylite` tool can evaluate the
/// same engine. Numbers are written with 17 significant digits.
[[nodiscard]] std::string to_fll(const Engine& engine);

}  // namespace fuzzy
