#pragma once

#include "fuzzy/defuzzifier/integral.hpp"

namespace fuzzy {

/// The centre of gravity of the aggregated set: integral(x mu) / integral(mu), sampled.
class Centroid final : public IntegralDefuzzifier {
public:
    using IntegralDefuzzifier::IntegralDefuzzifier;
    [[nodiscard]] std::string_view type_name() const noexcept override { return "Centroid"; }
    [[nodiscard]] double defuzzify(const FuzzyOutput& output, double minimum,
                                   double maximum) const noexcept override;
};

}  // namespace fuzzy
