#pragma once

#include <memory>
#include <vector>

#include "fuzzy/hedge.hpp"
#include "fuzzy/term.hpp"

namespace fuzzy::detail {

/// The term with Octave fuzzy-logic-toolkit 0.4.6's arithmetic, for Semantics::octave: the
/// same function as `term`, computed expression for expression as the toolkit's trimf.m,
/// trapmf.m, gaussmf.m, gauss2mf.m, gbellmf.m, sigmf.m, dsigmf.m, psigmf.m, pimf.m, smf.m and
/// zmf.m (`^` as std::pow), so that the last bits agree: they decide drastic_product's
/// "== 1", the ties of mom, som and lom, and `1 - w` after a hamacher_sum near 1. Terms of
/// other types (and Sugeno consequents) are returned as they are.
[[nodiscard]] std::shared_ptr<const Term> octave_term(const std::shared_ptr<const Term>& term);

/// A proposition's hedges (innermost first) as Octave's toolkit computes them: the powers
/// (very, somewhat, cubed, cube_root) multiplied into one `mu .^ h` (std::pow, as Octave's
/// `.^`: "very very" is pow(mu, 4), not (mu^2)^2; a Sugeno consequent's w^(1/h) likewise),
/// then `not` as 1 - mu. Hedges of other kinds, or a `not` inside a power, are kept as they are.
[[nodiscard]] std::vector<Hedge::Function> octave_hedges(const std::vector<Hedge>& hedges);

}  // namespace fuzzy::detail
