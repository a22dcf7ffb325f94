#include "fuzzy/term/spike.hpp"

#include <cmath>

#include "term/parameter_check.hpp"

namespace fuzzy {

SpikeTerm::SpikeTerm(double center, double width, double height) noexcept
    : Term(height), center_(center), width_(width) {}

std::shared_ptr<const Term> SpikeTerm::create(std::span<const double> p, double height) {
    detail::expect_parameters("Spike", p, 2, "center width");
    if (!(p[1] > 0.0)) detail::parameter_error("Spike width must be > 0");
    return std::make_shared<SpikeTerm>(p[0], p[1], height);
}

double SpikeTerm::membership(double x) const noexcept {
    return height() * std::exp(-std::abs(10.0 / width_ * (x - center_)));
}

std::vector<double> SpikeTerm::parameters() const { return {center_, width_}; }

}  // namespace fuzzy
