#pragma once

#include <string>

#include "fuzzy/engine.hpp"

namespace fuzzy {

/// Writes an engine in FCL (IEC 61131-7) as fuzzylite 6 reads it, with fuzzylite's term
/// extension (`TERM t := Triangle 0 1 2;`) and numbers in the shortest form that reads back as
/// the same double, so `read_fcl` gives an engine with identical outputs.
///
/// Throws `fuzzy::Error` for what FCL cannot carry: an integrating defuzzifier whose
/// resolution is not 100 (FCL has no resolution and its readers sample 100 points), or a
/// term, norm or defuzzifier fuzzylite has no name for. Descriptions are written as comments,
/// which readers ignore. An input's lock-range is written as `LOCK : RANGE;` in its FUZZIFY
/// block, which `read_fcl` reads but fuzzylite 6 rejects.
[[nodiscard]] std::string to_fcl(const Engine& engine);

}  // namespace fuzzy
