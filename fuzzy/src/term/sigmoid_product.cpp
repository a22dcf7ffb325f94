#include "fuzzy/term/sigmoid_product.hpp"

#include <cmath>

#include "term/logistic.hpp"
#include "term/parameter_check.hpp"

namespace fuzzy {

SigmoidProductTerm::SigmoidProductTerm(double left, double rising, double falling, double right,
                         double height) noexcept
    : Term(height), left_(left), rising_(rising), falling_(falling), right_(right) {}

std::shared_ptr<const Term> SigmoidProductTerm::create(std::span<const double> p, double height) {
    detail::expect_parameters("SigmoidProduct", p, 4, "left rising falling right");
    return std::make_shared<SigmoidProductTerm>(p[0], p[1], p[2], p[3], height);
}

double SigmoidProductTerm::membership(double x) const noexcept {
    return height() * detail::logistic(rising_, left_, x) * detail::logistic(falling_, right_, x);
}

std::vector<double> SigmoidProductTerm::parameters() const { return {left_, rising_, falling_, right_}; }

double SigmoidProductTerm::fuzzylite_membership(double x) const noexcept {
    // fuzzylite's expression, in its order: one division by the product of the denominators.
    if (std::isnan(x)) return x;
    const double a = 1.0 + std::exp(-rising_ * (x - left_));
    const double b = 1.0 + std::exp(-falling_ * (x - right_));
    return height() * 1.0 / (a * b);
}

}  // namespace fuzzy
