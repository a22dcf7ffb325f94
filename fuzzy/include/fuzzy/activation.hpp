#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace fuzzy {

/// Which rules of a rule block fire, and with what degree (fuzzylite 6's activation methods).
///
/// Every rule first gets its activation degree, weight * antecedent. Then:
/// - `general`: every rule with a degree > 0 fires (the default);
/// - `first`: the first `rules` rules, in rule order, whose degree is > 0 and >= `threshold`;
/// - `last`: the same, iterating from the last rule backwards;
/// - `highest`: the `rules` rules with the highest degrees > 0 (ties in rule order);
/// - `lowest`: the `rules` rules with the lowest degrees > 0 (ties in rule order);
/// - `proportional`: every rule, with its degree divided by the sum of the block's degrees;
/// - `threshold`: every rule whose degree compares to `threshold` as `comparison` says.
/// Comparisons with `threshold` treat values closer than 1e-6 as equal, as fuzzylite does.
struct Activation {
    enum class Method { general, first, last, highest, lowest, proportional, threshold };
    enum class Comparison { less, less_or_equal, equal, not_equal, greater_or_equal, greater };

    Method method = Method::general;
    int rules = 1;          ///< first, last, highest, lowest: how many rules may fire (>= 0)
    double threshold = 0.0; ///< first, last, threshold
    Comparison comparison = Comparison::greater_or_equal;  ///< threshold

    friend bool operator==(const Activation&, const Activation&) = default;
};

/// fuzzylite's class name of a method: "General", "First", ... "Threshold".
[[nodiscard]] std::string_view to_string(Activation::Method method) noexcept;
/// The method called `name` (fuzzylite's class name, case-sensitive), if any.
[[nodiscard]] std::optional<Activation::Method> find_activation_method(std::string_view name) noexcept;
/// fuzzylite's operator of a comparison: "<", "<=", "==", "!=", ">=", ">".
[[nodiscard]] std::string_view to_string(Activation::Comparison comparison) noexcept;
[[nodiscard]] std::optional<Activation::Comparison> find_comparison(std::string_view symbol) noexcept;
/// Whether `degree` passes the comparison with `threshold` (1e-6 equality tolerance).
[[nodiscard]] bool compare(Activation::Comparison comparison, double degree, double threshold) noexcept;
/// The activation as fuzzylite writes it after "activation:", e.g. "First 2 0.5", "Threshold >= 0.3".
[[nodiscard]] std::string to_fll(const Activation& activation);

}  // namespace fuzzy
