#pragma once

#include <cmath>

namespace fuzzy::detail {

/// 1 / (1 + exp(-slope (x - inflection))), as fuzzylite computes it, except that a zero slope
/// gives 0.5 even for infinite x (where 0 * inf would make it NaN). NaN x gives NaN.
inline double logistic(double slope, double inflection, double x) noexcept {
    if (slope == 0.0 && !std::isnan(x)) return 0.5;
    return 1.0 / (1.0 + std::exp(-slope * (x - inflection)));
}

}  // namespace fuzzy::detail
