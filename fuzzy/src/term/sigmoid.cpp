#include "fuzzy/term/sigmoid.hpp"

#include <cmath>

#include "term/fuzzylite_epsilon.hpp"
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

// The logistic never reaches 0 or 1, so fuzzylite answers the output range's bound there
// (within 1e-6); in between it inverts the logistic, ignoring the height.
double SigmoidTerm::tsukamoto(double degree, double minimum, double maximum) const noexcept {
    const bool rising = slope_ > 0.0 || detail::fuzzylite_equal(slope_, 0.0);
    if (detail::fuzzylite_equal(degree, 1.0)) return rising ? maximum : minimum;
    if (detail::fuzzylite_equal(degree, 0.0)) return rising ? minimum : maximum;
    return inflection_ + std::log(1.0 / degree - 1.0) / -slope_;
}

}  // namespace fuzzy
