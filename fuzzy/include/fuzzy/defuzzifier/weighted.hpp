#pragma once

#include "fuzzy/defuzzifier.hpp"

namespace fuzzy {

/// Takagi-Sugeno or Tsukamoto: sum(w z) / sum(w) over the fired rules' consequents.
class WeightedAverage final : public WeightedDefuzzifier {
public:
    using WeightedDefuzzifier::WeightedDefuzzifier;
    [[nodiscard]] std::string_view type_name() const noexcept override { return "WeightedAverage"; }
    [[nodiscard]] double combine(double weighted_sum, double weight_sum) const noexcept override;
};

/// Takagi-Sugeno or Tsukamoto: sum(w z) over the fired rules' consequents.
class WeightedSum final : public WeightedDefuzzifier {
public:
    using WeightedDefuzzifier::WeightedDefuzzifier;
    [[nodiscard]] std::string_view type_name() const noexcept override { return "WeightedSum"; }
    [[nodiscard]] double combine(double weighted_sum, double weight_sum) const noexcept override;
};

}  // namespace fuzzy
