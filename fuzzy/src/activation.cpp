#include "fuzzy/activation.hpp"

#include <array>
#include <cmath>
#include <utility>

#include "number_text.hpp"

namespace fuzzy {
namespace {

constexpr std::array<std::pair<Activation::Method, std::string_view>, 7> kMethods = {{
    {Activation::Method::general, "General"},
    {Activation::Method::first, "First"},
    {Activation::Method::last, "Last"},
    {Activation::Method::highest, "Highest"},
    {Activation::Method::lowest, "Lowest"},
    {Activation::Method::proportional, "Proportional"},
    {Activation::Method::threshold, "Threshold"},
}};

constexpr std::array<std::pair<Activation::Comparison, std::string_view>, 6> kComparisons = {{
    {Activation::Comparison::less, "<"},
    {Activation::Comparison::less_or_equal, "<="},
    {Activation::Comparison::equal, "=="},
    {Activation::Comparison::not_equal, "!="},
    {Activation::Comparison::greater_or_equal, ">="},
    {Activation::Comparison::greater, ">"},
}};

// fuzzylite's default machine epsilon (fuzzylite::macheps()), used by its Op::isEq.
constexpr double kEqualityTolerance = 1e-6;

bool nearly_equal(double a, double b) noexcept { return a == b || std::abs(a - b) < kEqualityTolerance; }

}  // namespace

std::string_view to_string(Activation::Method method) noexcept {
    for (const auto& [value, name] : kMethods) {
        if (value == method) return name;
    }
    return "General";
}

std::optional<Activation::Method> find_activation_method(std::string_view name) noexcept {
    for (const auto& [value, known] : kMethods) {
        if (known == name) return value;
    }
    return std::nullopt;
}

std::string_view to_string(Activation::Comparison comparison) noexcept {
    for (const auto& [value, symbol] : kComparisons) {
        if (value == comparison) return symbol;
    }
    return ">=";
}

std::optional<Activation::Comparison> find_comparison(std::string_view symbol) noexcept {
    for (const auto& [value, known] : kComparisons) {
        if (known == symbol) return value;
    }
    return std::nullopt;
}

bool compare(Activation::Comparison comparison, double degree, double threshold) noexcept {
    const bool equal = nearly_equal(degree, threshold);
    switch (comparison) {
        case Activation::Comparison::less: return !equal && degree < threshold;
        case Activation::Comparison::less_or_equal: return equal || degree < threshold;
        case Activation::Comparison::equal: return equal;
        case Activation::Comparison::not_equal: return !equal;
        case Activation::Comparison::greater_or_equal: return equal || degree > threshold;
        case Activation::Comparison::greater: return !equal && degree > threshold;
    }
    return false;
}

std::string to_fll(const Activation& activation) {
    std::string text(to_string(activation.method));
    switch (activation.method) {
        case Activation::Method::first:
        case Activation::Method::last:
            text += " " + std::to_string(activation.rules) + " " + detail::shortest_text(activation.threshold);
            break;
        case Activation::Method::highest:
        case Activation::Method::lowest:
            text += " " + std::to_string(activation.rules);
            break;
        case Activation::Method::threshold:
            text += " " + std::string(to_string(activation.comparison)) + " " + detail::shortest_text(activation.threshold);
            break;
        case Activation::Method::general:
        case Activation::Method::proportional:
            break;
    }
    return text;
}

}  // namespace fuzzy
