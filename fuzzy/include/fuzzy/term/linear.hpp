#pragma once

#include <memory>
#include <span>
#include <vector>

#include "fuzzy/term.hpp"

namespace fuzzy {

/// A first-order Takagi-Sugeno consequent: c_1 x_1 + ... + c_n x_n + c_0, one coefficient per
/// engine input (in input order) followed by the constant c_0.
/// `membership()` is not meaningful for it and returns NaN.
class LinearTerm final : public Term {
public:
    explicit LinearTerm(std::vector<double> coefficients);

    /// Needs `input_count + 1` parameters.
    [[nodiscard]] static std::shared_ptr<const Term> create(std::span<const double> parameters,
                                                            double height,
                                                            std::size_t input_count);

    [[nodiscard]] std::string_view type_name() const noexcept override { return "Linear"; }
    [[nodiscard]] double membership(double x) const noexcept override;
    [[nodiscard]] std::vector<double> parameters() const override;
    [[nodiscard]] bool is_sugeno() const noexcept override { return true; }
    /// Reads the first n values of `variables` (the inputs); the outputs after them are
    /// ignored, and missing inputs count as 0.
    [[nodiscard]] double value(std::span<const double> variables) const noexcept override;

private:
    std::vector<double> coefficients_;
};

}  // namespace fuzzy
