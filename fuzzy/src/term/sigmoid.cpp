#include "fuzzy/term/sigmoid.hpp"

#include <cmath>

#include "term/parameter_check.hpp"

namespace fuzzy {

SigmoidTerm::SigmoidTerm(double inflection, double slope, double height) noexcept
    : Term(height), inflection_(inflection), slope_(slope) {}

std::shared_ptr<const Term> SigmoidTerm::create(std::span<const double> p, double height) {
    detail::expect_parameters("Sigmoid", p, 2, "inflection slope");
    return std::make_shared<SigmoidTerm>(p[0], p[1], height);
}

double SigmoidTerm::membership(double x) const noexcept {
    return height() / (1.0 + std::exp(-slope_ * (x - inflection_)));
}

std::vector<double> SigmoidTerm::parameters() const { return {inflection_, slope_}; }

}  // namespace fuzzy
