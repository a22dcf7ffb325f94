#pragma once

#include <memory>
#include <span>

#include "fuzzy/term.hpp"

namespace fuzzy {

/// s(rising, left) * s(falling, right) with s(k, c) = 1 / (1 + exp(-k (x - c))) (fuzzylite's SigmoidProduct, MATLAB's psigmf).
class SigmoidProductTerm final : public Term {
public:
    SigmoidProductTerm(double left, double rising, double falling, double right, double height = 1.0) noexcept;

    /// Validates the parameters (left, rising, falling, right) and builds the term; throws
    /// `fuzzy::Error` saying what is wrong.
    [[nodiscard]] static std::shared_ptr<const Term> create(std::span<const double> parameters,
                                                            double height);

    [[nodiscard]] std::string_view type_name() const noexcept override { return "SigmoidProduct"; }
    [[nodiscard]] double membership(double x) const noexcept override;
    /// fuzzylite 6's membership: the same function in its order of operations (one division by the product of the two denominators), NaN for NaN.
    [[nodiscard]] double fuzzylite_membership(double x) const noexcept override;
    [[nodiscard]] std::vector<double> parameters() const override;
    [[nodiscard]] double left() const noexcept { return left_; }
    [[nodiscard]] double rising() const noexcept { return rising_; }
    [[nodiscard]] double falling() const noexcept { return falling_; }
    [[nodiscard]] double right() const noexcept { return right_; }

private:
    double left_;  ///< inflection of the first sigmoid
    double rising_;  ///< slope of the first sigmoid
    double falling_;  ///< slope of the second sigmoid
    double right_;  ///< inflection of the second sigmoid
};

}  // namespace fuzzy
