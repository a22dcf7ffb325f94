#include "fuzzy/term/bell.hpp"

#include <cmath>

#include "term/parameter_check.hpp"

namespace fuzzy {

BellTerm::BellTerm(double center, double width, double slope, double height) noexcept
    : Term(height), center_(center), width_(width), slope_(slope) {}

std::shared_ptr<const Term> BellTerm::create(std::span<const double> p, double height) {
    detail::expect_parameters("Bell", p, 3, "center width slope");
    if (!(p[1] > 0.0)) detail::parameter_error("Bell width must be > 0");
    return std::make_shared<BellTerm>(p[0], p[1], p[2], height);
}

double BellTerm::membership(double x) const noexcept {
    const double ratio = std::abs((x - center_) / width_);
    return height() / (1.0 + std::pow(ratio, 2.0 * slope_));
}

std::vector<double> BellTerm::parameters() const { return {center_, width_, slope_}; }

double BellTerm::fuzzylite_membership(double x) const noexcept {
    // fuzzylite's expression, in its order (height times the ratio, not divided by).
    if (std::isnan(x)) return x;
    return height() * (1.0 / (1.0 + std::pow(std::abs((x - center_) / width_), 2.0 * slope_)));
}

}  // namespace fuzzy
