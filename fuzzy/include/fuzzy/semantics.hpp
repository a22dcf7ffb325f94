#pragma once

#include <optional>
#include <string_view>

namespace fuzzy {

/// What an engine's numbers mean where libraries disagree (docs/engine.md, "Semantics").
///
/// The choice is made once, when the engine is built: the compiled plan of one semantics holds
/// nothing of the other, so neither pays for the other at evaluation.
enum class Semantics {
    /// The library's own (the default, and what JSON files mean unless they say otherwise):
    /// exact comparisons, every NaN output replaced by the default value, Bisector and the
    /// of-maximum defuzzifiers by interpolation and relative ties, exact integration when asked.
    own,
    /// fuzzylite 6's, what an FLL file means: the 1e-6 comparisons fuzzylite makes (term
    /// vertices, norms, the firing threshold, activation methods, defuzzifier scans), its
    /// NormalizedSum and sampled Bisector/of-maximum algorithms, NaN inputs passed to the
    /// terms, and a defuzzifier's NaN kept (the default only when no rule fired).
    fuzzylite,
    /// Octave fuzzy-logic-toolkit 0.4.6's `evalfis`, what a FIS file read as `fis-octave`
    /// means: every fired rule implied on its own and aggregated in rule order (never merged
    /// per term first, which is exact only for degrees in [0, 1]), and a Sugeno rule's weight
    /// kept whenever it is not 0, a negative one (`1 - w` of a degree above 1) included;
    /// merged equal Sugeno values (WeightedDefuzzifier::merge) also merge with the (z 0, w 0)
    /// rows the toolkit keeps for rules that gave the output nothing, and an output with no
    /// nonzero weight left is NaN (where `evalfis` fails); the terms and hedges of FIS types
    /// computed with the toolkit's arithmetic, to the bit. The FIS reader writes the toolkit's
    /// n-ary AndMethod into the rules themselves (docs/engine.md, "Semantics").
    octave,
};

/// "own", "fuzzylite" or "octave".
[[nodiscard]] constexpr std::string_view to_string(Semantics semantics) noexcept {
    switch (semantics) {
        case Semantics::fuzzylite: return "fuzzylite";
        case Semantics::octave: return "octave";
        case Semantics::own: break;
    }
    return "own";
}
/// The semantics called `name` ("own", "fuzzylite", "octave"), if any.
[[nodiscard]] constexpr std::optional<Semantics> find_semantics(std::string_view name) noexcept {
    if (name == "own") return Semantics::own;
    if (name == "fuzzylite") return Semantics::fuzzylite;
    if (name == "octave") return Semantics::octave;
    return std::nullopt;
}

}  // namespace fuzzy
