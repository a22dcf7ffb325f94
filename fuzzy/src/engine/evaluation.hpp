#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "engine/plan.hpp"

namespace fuzzy {

/// Octave's Sugeno aggregation (aggregate_output_sugeno) over `count` consequents sorted by
/// their value z (stably): each run of equal z, from the last run to the first, has its
/// weights folded from the left with `merge`; `run(begin, end, weight)` gets each run and its
/// merged weight. Evaluation::merged_sums() and Engine::explain() both fold with this.
template <class Z, class W, class Run>
void fold_equal_values(std::size_t count, Z z, W w, Norm::Function merge, Run run) {
    for (std::size_t end = count; end > 0;) {
        std::size_t begin = end - 1;
        while (begin > 0 && z(begin - 1) == z(end - 1)) --begin;
        // From the left, as the toolkit's loop: w(i + 1) = merge(w(i), w(i + 1)). The order
        // matters for bounded_sum with weights above 1 or below 0 (min(1, -0.5 + 1) + 1 ...).
        double weight = w(begin);
        for (std::size_t k = begin + 1; k < end; ++k) weight = merge(weight, w(k));
        run(begin, end, weight);
        end = begin;
    }
}

/// The steps of one evaluation over a plan and a workspace, shared by `Engine::evaluate()`
/// and `Engine::explain()` so both compute the same numbers. Nothing here allocates.
struct Evaluation {
    const Engine::Plan& plan;
    Workspace& workspace;

    /// Stores the inputs after non-finite handling and locking, and fuzzifies them: the
    /// nonzero terms of each input always, every term's membership slot when
    /// `all_memberships` (the flat rule loop reads them; the grid path needs only the former).
    /// Returns false if an input is NaN (every output then takes its default).
    bool fuzzify(std::span<const double> inputs, bool all_memberships = true) const noexcept;
    /// fuzzify() without membership slots, for a plan whose inputs are all paired
    /// (Plan::all_paired).
    bool fuzzify_paired(std::span<const double> inputs) const noexcept;
    /// Clears the per-output accumulators.
    void reset() const noexcept;
    /// The antecedent degree of one rule (before its weight).
    [[nodiscard]] double antecedent(const Engine::Plan::Block& block,
                                    const Engine::Plan::CompiledRule& rule) const noexcept;
    /// Adds the consequents of a fired rule at `activation` to the outputs.
    void fire(const Engine::Plan::Block& block, const Engine::Plan::CompiledRule& rule,
              double activation) const noexcept;
    /// fire(), with the common one-Constant Sugeno consequent done inline.
    void fire_fast(const Engine::Plan::Block& block, const Engine::Plan::CompiledRule& rule,
                   double activation) const noexcept;
    /// The grid path of run_block() for one conjunction operator.
    template <class Conjunction>
    void run_grid(const Engine::Plan::Block& block, Conjunction conjunction) const noexcept;
    /// Runs every rule of a block (through the grid when the block has one).
    void run_block(const Engine::Plan::Block& block) const noexcept;
    /// Called for each rule the general path fires, with its index in the plan and the
    /// degree it fired with (after the activation method).
    using FiredCallback = void (*)(void* context, std::uint32_t rule, double activation);
    /// The general path (general_path.cpp): the block's activation method picks the rules
    /// that fire, and chained engines record each implied term's degree.
    void run_general(const Engine::Plan::Block& block, FiredCallback on_fired = nullptr,
                     void* context = nullptr) const noexcept;
    /// fire(), also recording the implied terms' degrees when the engine is chained.
    void fire_general(const Engine::Plan::Block& block, const Engine::Plan::CompiledRule& rule,
                      double activation) const noexcept;
    /// The value of output `o` when no rule fired: the previous value (lock-previous) or the
    /// default, bounded by lock-range.
    [[nodiscard]] double fallback(std::size_t o) const noexcept;
    /// A sampled Centroid output with a membership table (output.sample_count > 0), given
    /// its activated terms.
    [[nodiscard]] double sampled_centroid(const Engine::Plan::Output& output,
                                          std::span<const ActivatedTerm> terms) const noexcept;
    /// Octave semantics: a sampled Centroid output as the toolkit divides (Output::octave_centroid).
    [[nodiscard]] double octave_centroid(const Engine::Plan::Output& output,
                                         std::span<const ActivatedTerm> terms) const noexcept;
    /// Records `value` as output `o`'s value of this evaluation: its previous value when
    /// lock-previous (and finite), and, in an engine whose Function terms read outputs, what
    /// they read from now on. Returns it.
    double settle(const Engine::Plan::Output& output, std::size_t o, double value) const noexcept;
    /// A deferred output's sum of degree x z over its fired consequents, z computed now.
    [[nodiscard]] double deferred_weighted_sum(std::size_t o) const noexcept;
    /// The sums of an output with `merge`: equal consequent values merged first; `rows` is
    /// the number of merged (z, w) pairs whose w is not 0.
    void merged_sums(std::size_t o, double& weighted_sum, double& weight_sum, std::size_t& rows) const noexcept;
    /// An exact output (output.exact) from its merged term degrees and precomputed shapes,
    /// as its Centroid or Bisector would compute it; false when the set outgrows the scratch
    /// space (the defuzzifier then runs as usual).
    [[nodiscard]] bool exact_defuzzify(const Engine::Plan::Output& output, double& value) const noexcept;
    /// The crisp value of output `o` after all blocks ran; outputs are defuzzified in order,
    /// each after the ones before it (a deferred output reads their values).
    [[nodiscard]] double defuzzify(std::size_t o) const noexcept;
    /// The activated terms of a Mamdani output (valid until the next reset).
    [[nodiscard]] std::span<const ActivatedTerm> activated(std::size_t o) const noexcept;
    /// Sugeno: the consequent value z of one consequent.
    [[nodiscard]] double consequent_value(const Engine::Plan::Consequent& consequent) const noexcept;
    /// The crisp z of a consequent fired at `degree` on a weighted output: its Sugeno value, or
    /// for a Tsukamoto output the x at which its term reaches the degree.
    [[nodiscard]] double weighted_value(const Engine::Plan::Consequent& consequent, double degree) const noexcept;
    /// The degree a consequent is implied at, after its hedges.
    [[nodiscard]] double consequent_degree(const Engine::Plan::Consequent& consequent,
                                           double activation) const noexcept;
    /// Fuzzylite semantics (fuzzylite_path.cpp): one whole evaluation, as fuzzylite 6's
    /// Engine::process() computes it.
    void run_fuzzylite(std::span<const double> inputs, std::span<double> outputs) const noexcept;
    /// InputVariable::setValue and every term's membership (a NaN input goes to the terms),
    /// with no rule fired yet: the start of run_fuzzylite().
    void fuzzify_fuzzylite(std::span<const double> inputs) const noexcept;
    /// One block: its activation method with fuzzylite's comparisons. `on_fired`, if given,
    /// hears every rule that fires (degree above 0 by 1e-6), in firing order (explain()).
    void run_fuzzylite_block(const Engine::Plan::Block& block, FiredCallback on_fired = nullptr,
                             void* context = nullptr) const noexcept;
    /// Rule::trigger: fires a rule whose degree exceeds 1e-6, recording every consequent.
    void fire_fuzzylite(const Engine::Plan::Block& block, const Engine::Plan::CompiledRule& rule,
                        double activation) const noexcept;
    /// OutputVariable::defuzzify: the default only when nothing fired, a NaN result kept.
    [[nodiscard]] double defuzzify_fuzzylite(std::size_t o) const noexcept;
    /// Writes every output's default value.
    void write_defaults(std::span<double> outputs) const noexcept;
};

}  // namespace fuzzy
