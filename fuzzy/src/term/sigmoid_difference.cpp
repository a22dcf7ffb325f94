#include "fuzzy/term/sigmoid_difference.hpp"

#include <cmath>

#include "term/logistic.hpp"
#include "term/parameter_check.hpp"

namespace fuzzy {

SigmoidDifferenceTerm::SigmoidDifferenceTerm(double left, double rising, double falling, double right,
                         double height) noexcept
    : Term(height), left_(left), rising_(rising), falling_(falling), right_(right) {}

std::shared_ptr<const Term> SigmoidDifferenceTerm::create(std::span<const double> p, double height) {
    detail::expect_parameters("SigmoidDifference", p, 4, "left rising falling right");
    return std::make_shared<SigmoidDifferenceTerm>(p[0], p[1], p[2], p[3], height);
}

double SigmoidDifferenceTerm::membership(double x) const noexcept {
    return height() * std::abs(detail::logistic(rising_, left_, x) - detail::logistic(falling_, right_, x));
}

std::vector<double> SigmoidDifferenceTerm::parameters() const { return {left_, rising_, falling_, right_}; }

}  // namespace fuzzy
