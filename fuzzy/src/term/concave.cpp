#include "fuzzy/term/concave.hpp"

#include <cmath>
#include <limits>

#include "term/fuzzylite_epsilon.hpp"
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

// fuzzylite 6's formula, which evaluates the membership at the degree itself (so it is the
// identity on much of the term's range), with that membership's comparisons made within
// fuzzylite's epsilon (a degree within 1e-6 of `end` reads the full height); kept as is to
// give fuzzylite's numbers.
double ConcaveTerm::tsukamoto(double degree, double, double) const noexcept {
    // fuzzylite inverts through its own membership of the degree (NaN stays NaN).
    return (inflection_ - end_) / fuzzylite_membership(degree) + 2.0 * end_ - inflection_;
}

double ConcaveTerm::fuzzylite_membership(double x) const noexcept {
    using namespace detail;
    if (std::isnan(x)) return x;
    if (fuzzylite_less_equal(inflection_, end_)) {
        if (fuzzylite_less(x, end_)) return height() * (end_ - inflection_) / (2.0 * end_ - inflection_ - x);
    } else if (fuzzylite_greater(x, end_)) {
        return height() * (inflection_ - end_) / (inflection_ - 2.0 * end_ + x);
    }
    return height() * 1.0;
}

}  // namespace fuzzy
