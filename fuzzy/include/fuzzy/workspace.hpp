#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "fuzzy/fuzzy_output.hpp"

namespace fuzzy {

/// Per-thread scratch buffers for `Engine::evaluate()`, sized once for one engine so that
/// evaluation never allocates. Obtain with `Engine::make_workspace()`; a workspace may be
/// reused for any copy of the engine that made it, but by one thread at a time.
class Workspace {
public:
    Workspace() = default;

    /// Forgets the values kept from earlier evaluations -- the previous values of
    /// lock-previous outputs, and the output values a Function consequent may read -- as if no
    /// evaluation had run with this workspace yet (start of a new, independent sequence).
    void reset_state() noexcept;

private:
    friend class Engine;
    friend struct Evaluation;
    const void* plan_ = nullptr;           // the plan this workspace was sized for
    // The variables a consequent's value() reads: the inputs after non-finite handling and
    // locking (scratch), then each output's value as last defuzzified (state, NaN before the
    // first evaluation: a Function consequent may read an output not yet defuzzified in this
    // evaluation, and then sees the previous one, as in fuzzylite).
    std::vector<double> variables_;
    std::vector<double> memberships_;      // one per input term
    std::vector<double> stack_;            // antecedent evaluation stack
    std::vector<double> term_degrees_;     // one per output term (max-merged Mamdani outputs)
    std::vector<double> weighted_sums_;    // one per output (Sugeno)
    std::vector<double> weight_sums_;      // one per output (Sugeno)
    std::vector<ActivatedTerm> activated_; // per-output segments (Mamdani)
    std::vector<std::size_t> activated_counts_;
    // Per input (max_terms_per_input slots each): the nonzero terms' indices and degrees, in
    // term order, and their count; the grid path visits only these.
    std::vector<std::uint32_t> active_terms_;
    std::vector<double> active_degrees_;
    // General path: each rule's activation degree and a selection order (block-sized).
    std::vector<double> rule_degrees_;
    std::vector<std::size_t> rule_order_;
    // Chained engines: per output term, the degree implied so far in this evaluation.
    std::vector<double> term_activation_;
    // State, not scratch: the last finite value of each output (lock-previous), NaN before.
    std::vector<double> previous_;
    std::vector<std::size_t> active_counts_;
    // Outputs that merge equal consequent values (WeightedDefuzzifier::merge): (z, w) pairs.
    std::vector<std::pair<double, double>> merge_pairs_;
};

}  // namespace fuzzy
