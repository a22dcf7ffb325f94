#pragma once

#include "fuzzy/fuzzy_output.hpp"

namespace fuzzy::detail {

/// Area and first moment of the aggregated set, exactly; false when not piecewise linear.
bool exact_moments(const FuzzyOutput& output, double minimum, double maximum, double& area,
                   double& moment) noexcept;

/// The x splitting the area in halves, exactly; false when not piecewise linear.
bool exact_bisector(const FuzzyOutput& output, double minimum, double maximum, double& x) noexcept;

}  // namespace fuzzy::detail
