#pragma once

#include <memory>
#include <span>

#include "fuzzy/term.hpp"

namespace fuzzy {

/// exp(-(x - mean)^2 / (2 sd^2)), sd > 0.
class GaussianTerm final : public Term {
public:
    GaussianTerm(double mean, double standard_deviation, double height = 1.0) noexcept;

    /// Validates the parameters (mean, standard_deviation) and builds the term; throws
    /// `fuzzy::Error` saying what is wrong.
    [[nodiscard]] static std::shared_ptr<const Term> create(std::span<const double> parameters,
                                                            double height);

    [[nodiscard]] std::string_view type_name() const noexcept override { return "Gaussian"; }
    [[nodiscard]] double membership(double x) const noexcept override;
    /// fuzzylite 6's membership: the same function in its order of operations (the last bits differ, and a norm that switches at 1e-6 of 1 can turn them into a different answer), NaN for NaN.
    [[nodiscard]] double fuzzylite_membership(double x) const noexcept override;
    [[nodiscard]] std::vector<double> parameters() const override;
    [[nodiscard]] double mean() const noexcept { return mean_; }
    [[nodiscard]] double standard_deviation() const noexcept { return standard_deviation_; }

private:
    double mean_;  ///< centre
    double standard_deviation_;  ///< width, > 0
};

}  // namespace fuzzy
