#include "fuzzy/hedge.hpp"

#include <array>
#include <cmath>

namespace fuzzy {
namespace {

double hedge_not(double x) noexcept { return 1.0 - x; }
double hedge_very(double x) noexcept { return x * x; }
double hedge_somewhat(double x) noexcept { return std::sqrt(x); }
double hedge_extremely(double x) noexcept {
    return x <= 0.5 ? 2.0 * x * x : 1.0 - 2.0 * (1.0 - x) * (1.0 - x);
}
// "x is any": fuzzylite's Any is 1 whatever the degree (even NaN), and the rule parser lets
// no term follow it, so the proposition holds for every x.
// Octave's FIS hedge codes .30 (an antecedent's mu^3) and, in a Sugeno consequent, .30 again
// (the firing strength's w^(1/3)). fuzzylite has neither: its "extremely" is an S-curve.
double hedge_cubed(double x) noexcept { return x * x * x; }
double hedge_cube_root(double x) noexcept { return std::cbrt(x); }
double hedge_any(double) noexcept { return 1.0; }
double hedge_seldom(double x) noexcept {
    return x <= 0.5 ? std::sqrt(0.5 * x) : 1.0 - std::sqrt(0.5 * (1.0 - x));
}

// Adding a hedge: one function above and one line here ("any" also has a rule in the parser).
constexpr std::array kHedges{
    Hedge{"not", &hedge_not},
    Hedge{"very", &hedge_very},
    Hedge{"somewhat", &hedge_somewhat},
    Hedge{"extremely", &hedge_extremely},
    Hedge{"seldom", &hedge_seldom},
    Hedge{"any", &hedge_any},
    Hedge{"cubed", &hedge_cubed},
    Hedge{"cube_root", &hedge_cube_root},
};

}  // namespace

std::optional<Hedge> find_hedge(std::string_view name) noexcept {
    for (const Hedge& hedge : kHedges) {
        if (hedge.name() == name) return hedge;
    }
    return std::nullopt;
}

std::vector<std::string_view> hedge_names() {
    std::vector<std::string_view> names;
    for (const Hedge& hedge : kHedges) names.push_back(hedge.name());
    return names;
}

}  // namespace fuzzy
