#pragma once

#include <memory>
#include <span>

#include "fuzzy/term.hpp"

namespace fuzzy {

/// 1 / (1 + exp(-slope (x - inflection))); rising for slope > 0, falling for slope < 0.
class SigmoidTerm final : public Term {
public:
    SigmoidTerm(double inflection, double slope, double height = 1.0) noexcept;

    /// Validates the parameters (inflection, slope) and builds the term; throws
    /// `fuzzy::Error` saying what is wrong.
    [[nodiscard]] static std::shared_ptr<const Term> create(std::span<const double> parameters,
                                                            double height);

    [[nodiscard]] std::string_view type_name() const noexcept override { return "Sigmoid"; }
    [[nodiscard]] double membership(double x) const noexcept override;
    [[nodiscard]] bool is_monotonic() const noexcept override { return true; }
    [[nodiscard]] double tsukamoto(double degree, double minimum, double maximum) const noexcept override;
    [[nodiscard]] std::vector<double> parameters() const override;
    [[nodiscard]] double inflection() const noexcept { return inflection_; }
    [[nodiscard]] double slope() const noexcept { return slope_; }

private:
    double inflection_;  ///< where the degree is 0.5
    double slope_;  ///< steepness
};

}  // namespace fuzzy
