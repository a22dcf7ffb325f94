#include "fuzzy/term/concave.hpp"

#include <cmath>
#include <limits>

#include "term/parameter_check.hpp"

namespace fuzzy {

ConcaveTerm::ConcaveTerm(double inflection, double end, double height) noexcept
    : Term(height), inflection_(inflection), end_(end) {}

std::shared_ptr<const Term> ConcaveTerm::create(std::span<const double> p, double height) {
    detail::expect_parameters("Concave", p, 2, "inflection end");
    return std::make_shared<ConcaveTerm>(p[0], p[1], height);
}

// Both denominators stay positive on their branch ((end - inflection) + (end - x) > 0 while
// rising, mirrored while falling), so no parameters need refusing; inflection == end is a step.
double ConcaveTerm::membership(double x) const noexcept {
    if (std::isnan(x)) return std::numeric_limits<double>::quiet_NaN();
    if (inflection_ <= end_) {
        if (x < end_) return height() * (end_ - inflection_) / (2.0 * end_ - inflection_ - x);
    } else if (x > end_) {
        return height() * (inflection_ - end_) / (inflection_ - 2.0 * end_ + x);
    }
    return height();
}

std::vector<double> ConcaveTerm::parameters() const { return {inflection_, end_}; }

}  // namespace fuzzy
