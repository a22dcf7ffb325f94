#pragma once

#include "fuzzy/defuzzifier.hpp"

namespace fuzzy {

/// Base of the defuzzifiers that integrate the aggregated set.
///
/// With a `resolution` N > 0 they sample it at the midpoints x_i = min + (i + 0.5)(max - min)/N,
/// i = 0 .. N - 1, as fuzzylite does, so results can be compared with fuzzylite's at the same
/// resolution. With resolution 0 ("exact") Centroid and Bisector integrate piecewise-linear
/// sets (Triangle, Trapezoid, Rectangle, Ramp, Discrete under Minimum or AlgebraicProduct
/// implication and Maximum aggregation) in closed form, and sample at kDefaultResolution
/// anything else.
class IntegralDefuzzifier : public Defuzzifier {
public:
    explicit IntegralDefuzzifier(int resolution) noexcept : resolution_(resolution) {}
    /// 0 in exact mode.
    [[nodiscard]] int resolution() const noexcept final { return resolution_; }
    [[nodiscard]] bool exact() const noexcept { return resolution_ == 0; }
    /// The sample count actually used when sampling.
    [[nodiscard]] int samples() const noexcept { return resolution_ > 0 ? resolution_ : kDefaultResolution; }

private:
    int resolution_;
};

}  // namespace fuzzy
