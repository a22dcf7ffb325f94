#include "fuzzy/defuzzifier/centroid.hpp"

#include <limits>

#include "defuzzifier/piecewise_linear.hpp"

namespace fuzzy {

double Centroid::defuzzify(const FuzzyOutput& output, double minimum, double maximum) const noexcept {
    double area = 0.0;
    double moment = 0.0;
    if (exact() && detail::exact_moments(output, minimum, maximum, area, moment)) {
        if (!(area > 0.0)) return std::numeric_limits<double>::quiet_NaN();
        return moment / area;
    }
    area = 0.0;
    moment = 0.0;
    const int n = samples();
    const double dx = (maximum - minimum) / n;
    for (int i = 0; i < n; ++i) {
        const double x = minimum + (i + 0.5) * dx;
        const double y = output.membership(x);
        area += y;
        moment += y * x;
    }
    if (!(area > 0.0)) return std::numeric_limits<double>::quiet_NaN();
    return moment / area;
}

}  // namespace fuzzy
