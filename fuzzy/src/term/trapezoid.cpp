#include "fuzzy/term/trapezoid.hpp"

#include "term/parameter_check.hpp"

namespace fuzzy {

TrapezoidTerm::TrapezoidTerm(double a, double b, double c, double d, double height) noexcept
    : Term(height), a_(a), b_(b), c_(c), d_(d), vertices_{{{a, 0.0}, {b, height}, {c, height}, {d, 0.0}}} {}

std::shared_ptr<const Term> TrapezoidTerm::create(std::span<const double> p, double height) {
    detail::expect_parameters("Trapezoid", p, 4, "a b c d");
    if (!(p[0] <= p[1] && p[1] <= p[2] && p[2] <= p[3])) {
        detail::parameter_error("Trapezoid vertices must be ordered a <= b <= c <= d");
    }
    if (!(p[0] < p[3])) detail::parameter_error("Trapezoid has zero width (a == d)");
    return std::make_shared<TrapezoidTerm>(p[0], p[1], p[2], p[3], height);
}

double TrapezoidTerm::membership(double x) const noexcept {
    if (!(x >= a_ && x <= d_)) return 0.0;
    // x < b implies a < b, and x > c with x <= d implies c < d: no division by zero.
    if (x < b_) return height() * (x - a_) / (b_ - a_);
    if (x <= c_) return height();
    return height() * (d_ - x) / (d_ - c_);
}

std::vector<double> TrapezoidTerm::parameters() const { return {a_, b_, c_, d_}; }

}  // namespace fuzzy
