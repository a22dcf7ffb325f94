#pragma once

#include <memory>
#include <span>

#include "fuzzy/term.hpp"

namespace fuzzy {

/// The generalised bell 1 / (1 + |(x - center) / width|^(2 slope)), width > 0.
class BellTerm final : public Term {
public:
    BellTerm(double center, double width, double slope, double height = 1.0) noexcept;

    /// Validates the parameters (center, width, slope) and builds the term; throws
    /// `fuzzy::Error` saying what is wrong.
    [[nodiscard]] static std::shared_ptr<const Term> create(std::span<const double> parameters,
                                                            double height);

    [[nodiscard]] std::string_view type_name() const noexcept override { return "Bell"; }
    [[nodiscard]] double membership(double x) const noexcept override;
    /// fuzzylite 6's membership: the same function in its order of operations, NaN for NaN.
    [[nodiscard]] double fuzzylite_membership(double x) const noexcept override;
    [[nodiscard]] std::vector<double> parameters() const override;
    [[nodiscard]] double center() const noexcept { return center_; }
    [[nodiscard]] double width() const noexcept { return width_; }
    [[nodiscard]] double slope() const noexcept { return slope_; }

private:
    double center_;  ///< centre
    double width_;  ///< half width at degree 0.5, > 0
    double slope_;  ///< steepness
};

}  // namespace fuzzy
