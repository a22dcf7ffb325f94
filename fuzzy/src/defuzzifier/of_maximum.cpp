#include "fuzzy/defuzzifier/of_maximum.hpp"

#include <limits>

namespace fuzzy {

std::string_view OfMaximum::type_name() const noexcept {
    switch (point_) {
        case MaximumPoint::smallest: return "SmallestOfMaximum";
        case MaximumPoint::largest: return "LargestOfMaximum";
        case MaximumPoint::mean: break;
    }
    return "MeanOfMaximum";
}

double OfMaximum::defuzzify(const FuzzyOutput& output, double minimum, double maximum) const noexcept {
    const int n = samples();
    // A plateau of a clipped set is flat to the last bit, but a plateau of a smooth peak is not:
    // samples within this relative tolerance of the maximum count as on it.
    constexpr double kRelativeTolerance = 1e-12;
    double highest = 0.0;
    double smallest = std::numeric_limits<double>::quiet_NaN();
    double largest = smallest;
    // fuzzylite 6's MeanOfMaximum takes the middle of the first plateau at the maximum only
    // (two separate peaks of equal height give the first one's middle, not a point between).
    double plateau_end = smallest;
    bool on_plateau = false;
    for (int i = 0; i < n; ++i) {
        const double x = sample_x(i, minimum, maximum);
        const double y = output.membership(x);
        if (!(y > 0.0)) {
            on_plateau = false;
            continue;
        }
        if (y > highest * (1.0 + kRelativeTolerance)) {
            highest = y;
            smallest = largest = plateau_end = x;
            on_plateau = true;
        } else if (y >= highest * (1.0 - kRelativeTolerance)) {
            largest = x;
            if (on_plateau) plateau_end = x;
        } else {
            on_plateau = false;
        }
    }
    switch (point_) {
        case MaximumPoint::smallest: return smallest;
        case MaximumPoint::largest: return largest;
        case MaximumPoint::mean: break;
    }
    return 0.5 * (smallest + plateau_end);
}

}  // namespace fuzzy
