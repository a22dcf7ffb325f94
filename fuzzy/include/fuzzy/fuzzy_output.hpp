#pragma once

#include <span>

#include "fuzzy/norm.hpp"
#include "fuzzy/term.hpp"

namespace fuzzy {

/// One consequent term implied by a fired rule: its shape, activation degree and the
/// implication operator of the rule block it came from.
struct ActivatedTerm {
    const Term* term = nullptr;
    double degree = 0.0;
    Norm::Function implication = nullptr;

    /// The implied membership at x: implication(degree, term(x)).
    [[nodiscard]] double membership(double x) const noexcept {
        return implication(degree, term->membership(x));
    }
};

/// The aggregated fuzzy set of one Mamdani output: what a defuzzifier integrates.
///
/// A non-owning view into evaluation scratch space; valid only during defuzzification.
struct FuzzyOutput {
    std::span<const ActivatedTerm> terms;
    SNorm aggregation = SNorm::maximum();

    /// The aggregated membership at x: aggregation over the implied terms.
    [[nodiscard]] double membership(double x) const noexcept {
        double result = 0.0;
        for (const ActivatedTerm& activated : terms) {
            result = aggregation(result, activated.membership(x));
        }
        return result;
    }
};

}  // namespace fuzzy
