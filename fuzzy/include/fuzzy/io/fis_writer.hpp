#pragma once

#include <string>

#include "fuzzy/engine.hpp"

namespace fuzzy {

/// Writes an engine in MATLAB's FIS format (the inverse of `read_fis`), which Octave's
/// fuzzy-logic-toolkit also reads. Throws `fuzzy::Error` naming what FIS cannot express
/// instead of writing something that means otherwise: several rule blocks with different
/// operators, Mamdani and Sugeno outputs mixed, outputs with different defuzzifiers or
/// aggregations, integrating defuzzifiers other than endpoints sampling at 101 points (what
/// `evalfis` does), terms without an MF type (Discrete, ...), term heights other than 1,
/// rules that are not a flat "and" or "or" of distinct inputs, hedges FIS has no code for.
[[nodiscard]] std::string to_fis(const Engine& engine);

}  // namespace fuzzy
