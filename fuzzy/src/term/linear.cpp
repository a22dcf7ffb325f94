#include "fuzzy/term/linear.hpp"

#include <limits>

#include "term/parameter_check.hpp"

namespace fuzzy {

LinearTerm::LinearTerm(std::vector<double> coefficients) : coefficients_(std::move(coefficients)) {}

std::shared_ptr<const Term> LinearTerm::create(std::span<const double> p, double height,
                                               std::size_t input_count) {
    detail::expect_parameters("Linear", p, input_count + 1,
                              "one coefficient per input, then the constant");
    if (height != 1.0) detail::parameter_error("Linear terms take no height");
    return std::make_shared<LinearTerm>(std::vector<double>(p.begin(), p.end()));
}

double LinearTerm::membership(double) const noexcept {
    return std::numeric_limits<double>::quiet_NaN();
}

double LinearTerm::value(std::span<const double> variables) const noexcept {
    double result = coefficients_.back();
    // One coefficient per input: the outputs that follow the inputs are never read.
    const std::size_t n = std::min(variables.size(), coefficients_.size() - 1);
    for (std::size_t i = 0; i < n; ++i) result += coefficients_[i] * variables[i];
    return result;
}

std::vector<double> LinearTerm::parameters() const { return coefficients_; }

}  // namespace fuzzy
