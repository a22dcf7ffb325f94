#include "fuzzy/term/gaussian.hpp"

#include <cmath>

#include "term/parameter_check.hpp"

namespace fuzzy {

GaussianTerm::GaussianTerm(double mean, double standard_deviation, double height) noexcept
    : Term(height), mean_(mean), standard_deviation_(standard_deviation) {}

std::shared_ptr<const Term> GaussianTerm::create(std::span<const double> p, double height) {
    detail::expect_parameters("Gaussian", p, 2, "mean standard_deviation");
    if (!(p[1] > 0.0)) detail::parameter_error("Gaussian standard_deviation must be > 0");
    return std::make_shared<GaussianTerm>(p[0], p[1], height);
}

double GaussianTerm::membership(double x) const noexcept {
    const double z = (x - mean_) / standard_deviation_;
    return height() * std::exp(-0.5 * z * z);
}

std::vector<double> GaussianTerm::parameters() const { return {mean_, standard_deviation_}; }

double GaussianTerm::fuzzylite_membership(double x) const noexcept {
    // fuzzylite's expression, in its order: it rounds differently from ours above.
    if (std::isnan(x)) return x;
    return height() * std::exp((-(x - mean_) * (x - mean_)) / (2.0 * standard_deviation_ * standard_deviation_));
}

}  // namespace fuzzy
