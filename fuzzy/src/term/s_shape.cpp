#include "fuzzy/term/s_shape.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "term/fuzzylite_epsilon.hpp"


#include "term/parameter_check.hpp"

namespace fuzzy {

SShapeTerm::SShapeTerm(double start, double end, double height) noexcept
    : Term(height), start_(start), end_(end) {}

std::shared_ptr<const Term> SShapeTerm::create(std::span<const double> p, double height) {
    detail::expect_parameters("SShape", p, 2, "start end");
    if (!(p[0] < p[1])) detail::parameter_error("SShape needs start < end");
    return std::make_shared<SShapeTerm>(p[0], p[1], height);
}

// fuzzylite's branches: the midpoint belongs to the lower arc, so it is exactly 0.5.
double SShapeTerm::membership(double x) const noexcept {
    if (std::isnan(x)) return std::numeric_limits<double>::quiet_NaN();
    if (x <= start_) return 0.0;
    const double width = end_ - start_;
    if (x <= 0.5 * (start_ + end_)) {
        const double t = (x - start_) / width;
        return height() * (2.0 * t * t);
    }
    if (x < end_) {
        const double t = (x - end_) / width;
        return height() * (1.0 - 2.0 * t * t);
    }
    return height();
}

std::vector<double> SShapeTerm::parameters() const { return {start_, end_}; }

// fuzzylite 6: the two candidate inverses of the quadratic halves, keeping the one whose
// membership is nearer the degree (the second when they tie or either is NaN).
double SShapeTerm::tsukamoto(double degree, double, double) const noexcept {
    // fuzzylite's expressions in its order of operations (the roots round as its do).
    const double difference = end_ - start_;
    const double first = start_ + std::sqrt(0.5 * degree * difference * difference);
    const double second = end_ + std::sqrt(-0.5 * (degree - 1.0) * difference * difference);
    // fuzzylite picks the root by its own membership (its 1e-6 comparisons), so do we.
    return std::abs(degree - fuzzylite_membership(first)) < std::abs(degree - fuzzylite_membership(second)) ? first : second;
}

double SShapeTerm::fuzzylite_membership(double x) const noexcept {
    using namespace detail;
    if (std::isnan(x)) return x;
    if (fuzzylite_less_equal(x, start_)) return height() * 0.0;
    if (fuzzylite_less_equal(x, 0.5 * (start_ + end_))) return height() * (2.0 * std::pow((x - start_) / (end_ - start_), 2));
    if (fuzzylite_less(x, end_)) return height() * (1.0 - 2.0 * std::pow((x - end_) / (end_ - start_), 2));
    return height() * 1.0;
}

}  // namespace fuzzy
