#pragma once

#include <cmath>

namespace fuzzy::detail {

/// fuzzylite's Op::isEq: equal within its machine epsilon of 1e-6. Its Tsukamoto formulas
/// branch on such comparisons, so giving its numbers means comparing the same way there.
inline bool fuzzylite_equal(double a, double b) noexcept { return a == b || std::abs(a - b) < 1e-6; }

}  // namespace fuzzy::detail
