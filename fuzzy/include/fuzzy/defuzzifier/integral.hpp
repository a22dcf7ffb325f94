#pragma once

#include "fuzzy/defuzzifier.hpp"

namespace fuzzy {

/// Base of the defuzzifiers that integrate the aggregated set.
///
/// With a `resolution` N > 0 they sample it at the midpoints x_i = min + (i + 0.5)(max - min)/N,
/// i = 0 .. N - 1, as fuzzylite does, so results can be compared with fuzzylite's at the same
/// resolution. With resolution 0 ("exact") Centroid and Bisector integrate piecewise-linear
/// sets (Triangle, Trapezoid, Rectangle, Ramp, Discrete under Minimum or AlgebraicProduct
/// implication and Maximum aggregation) in closed form, every other set to about 1e-12 of the
/// range (docs/engine.md, "Exact defuzzification of smooth sets"), and sample at
/// kDefaultResolution only what exact_integration_supported() refuses (Function terms).
///
/// With `Sampling::endpoints` they sample at x_i = min + i (max - min)/(N - 1), i = 0 .. N - 1
/// (MATLAB's and Octave's `linspace(min, max, N)`, computed as Octave's: the upper half as
/// max - (N - 1 - i)(max - min)/(N - 1)) and Centroid and Bisector integrate with the
/// trapezoid rule (end samples weigh one half), as Octave's `defuzz` does with `trapz`.
class IntegralDefuzzifier : public Defuzzifier {
public:
    explicit IntegralDefuzzifier(int resolution, Sampling sampling = Sampling::midpoints) noexcept
        : resolution_(resolution), sampling_(sampling) {}
    /// 0 in exact mode.
    [[nodiscard]] int resolution() const noexcept final { return resolution_; }
    [[nodiscard]] bool exact() const noexcept { return resolution_ == 0; }
    /// The sample count actually used when sampling.
    [[nodiscard]] int samples() const noexcept { return resolution_ > 0 ? resolution_ : kDefaultResolution; }
    [[nodiscard]] Sampling sampling() const noexcept final { return sampling_; }

    /// The i-th of `samples()` sample points over [minimum, maximum].
    [[nodiscard]] double sample_x(int i, double minimum, double maximum) const noexcept {
        const int n = samples();
        if (sampling_ == Sampling::endpoints) {
            // Octave's linspace to the bit (built from both ends, the odd middle the midpoint),
            // so that an MF vertex on a sample is met exactly where evalfis meets it.
            if (i == 0) return minimum;
            if (i == n - 1) return maximum;
            if (2 * i + 1 == n) return minimum == -maximum ? 0.0 : (minimum + maximum) / 2;
            const double delta = (maximum - minimum) / (n - 1);
            return 2 * i < n ? minimum + i * delta : maximum - (n - 1 - i) * delta;
        }
        return minimum + (i + 0.5) * ((maximum - minimum) / n);
    }
    /// The integration weight of the i-th sample (trapezoid rule for endpoints), in units of
    /// the sample spacing.
    [[nodiscard]] double sample_weight(int i) const noexcept {
        if (sampling_ == Sampling::endpoints && (i == 0 || i == samples() - 1)) return 0.5;
        return 1.0;
    }

private:
    int resolution_;
    Sampling sampling_;
};

}  // namespace fuzzy
