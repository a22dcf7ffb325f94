#pragma once

#include <optional>
#include <string_view>
#include <vector>

namespace fuzzy {

/// A linguistic hedge ("very", "somewhat", "not") that reshapes a membership degree; "any"
/// maps every degree to 1 and takes no term ("x is any").
class Hedge {
public:
    using Function = double (*)(double) noexcept;

    constexpr Hedge(std::string_view name, Function function) noexcept
        : name_(name), function_(function) {}

    [[nodiscard]] constexpr std::string_view name() const noexcept { return name_; }
    [[nodiscard]] double operator()(double degree) const noexcept { return function_(degree); }
    [[nodiscard]] constexpr Function function() const noexcept { return function_; }
    /// True for "any", after which a proposition has no term.
    [[nodiscard]] constexpr bool is_any() const noexcept { return name_ == "any"; }
    friend bool operator==(const Hedge& a, const Hedge& b) noexcept {
        return a.function_ == b.function_;
    }

private:
    std::string_view name_;
    Function function_;
};

/// The hedge with that rule-text name, if any: fuzzylite's "not" (1 - mu), "very" (mu^2),
/// "somewhat" (sqrt(mu)), "extremely", "seldom" and "any", and Octave's "cubed" (mu^3) and
/// "cube_root" (mu^(1/3)), which fuzzylite lacks.
[[nodiscard]] std::optional<Hedge> find_hedge(std::string_view name) noexcept;
[[nodiscard]] std::vector<std::string_view> hedge_names();

}  // namespace fuzzy
