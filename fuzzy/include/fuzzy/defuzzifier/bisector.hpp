#pragma once

#include "fuzzy/defuzzifier/integral.hpp"

namespace fuzzy {

/// The x that splits the area under the aggregated set into two equal halves, sampled, with
/// linear interpolation inside the sample where the cumulative area crosses one half.
class Bisector final : public IntegralDefuzzifier {
public:
    using IntegralDefuzzifier::IntegralDefuzzifier;
    [[nodiscard]] std::string_view type_name() const noexcept override { return "Bisector"; }
    [[nodiscard]] double defuzzify(const FuzzyOutput& output, double minimum,
                                   double maximum) const noexcept override;
};

}  // namespace fuzzy
