#pragma once

#include <memory>
#include <span>

#include "fuzzy/term.hpp"

namespace fuzzy {

/// exp(-|10 (x - center) / width|), a sharp peak of 1 at `center` (fuzzylite's Spike); width > 0.
class SpikeTerm final : public Term {
public:
    SpikeTerm(double center, double width, double height = 1.0) noexcept;

    /// Validates the parameters (center, width) and builds the term; throws
    /// `fuzzy::Error` saying what is wrong.
    [[nodiscard]] static std::shared_ptr<const Term> create(std::span<const double> parameters,
                                                            double height);

    [[nodiscard]] std::string_view type_name() const noexcept override { return "Spike"; }
    [[nodiscard]] double membership(double x) const noexcept override;
    [[nodiscard]] std::vector<double> parameters() const override;
    [[nodiscard]] double center() const noexcept { return center_; }
    [[nodiscard]] double width() const noexcept { return width_; }

private:
    double center_;  ///< where the degree is 1
    double width_;  ///< the spread, > 0
};

}  // namespace fuzzy
