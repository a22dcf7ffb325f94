#include "fuzzy/defuzzifier/bisector.hpp"

#include <limits>

#include "defuzzifier/piecewise_linear.hpp"

namespace fuzzy {

double Bisector::defuzzify(const FuzzyOutput& output, double minimum, double maximum) const noexcept {
    double x = 0.0;
    if (exact() && detail::exact_bisector(output, minimum, maximum, x)) return x;
    const int n = samples();
    const double dx = (maximum - minimum) / n;
    // Two passes instead of a stored array: evaluation must not allocate.
    double area = 0.0;
    for (int i = 0; i < n; ++i) area += output.membership(minimum + (i + 0.5) * dx);
    if (!(area > 0.0)) return std::numeric_limits<double>::quiet_NaN();
    const double half = 0.5 * area;
    double cumulative = 0.0;
    for (int i = 0; i < n; ++i) {
        const double y = output.membership(minimum + (i + 0.5) * dx);
        if (y > 0.0 && cumulative + y >= half) {
            return minimum + (i + (half - cumulative) / y) * dx;
        }
        cumulative += y;
    }
    return maximum;
}

}  // namespace fuzzy
