// The general evaluation path: activation methods other than General, and chained engines
// (outputs tested in antecedents). Kept apart from the grid path, which only serves blocks
// with General activation in unchained engines (see compile_plan).

#include <cstddef>

#include "engine/evaluation.hpp"

namespace fuzzy {

using Plan = Engine::Plan;

void Evaluation::fire_general(const Plan::Block& block, const Plan::CompiledRule& rule,
                              double activation) const noexcept {
    fire(block, rule, activation);
    if (!plan.chained) return;
    // The degree fuzzylite's Aggregated::activationDegree gives a term: the output's
    // aggregation over every activation of that term so far (a sum for weighted outputs,
    // whose aggregation is none).
    for (std::uint32_t c = rule.consequent_begin; c < rule.consequent_end; ++c) {
        const Plan::Consequent& consequent = plan.consequents[c];
        const double degree = consequent_degree(consequent, activation);
        double& recorded = workspace.term_activation_[consequent.term_slot];
        const Plan::Output& output = plan.outputs[consequent.output];
        recorded = output.weighted != nullptr ? recorded + degree : output.aggregation(recorded, degree);
    }
}

void Evaluation::run_general(const Plan::Block& block, FiredCallback on_fired, void* context) const noexcept {
    const Activation& activation = block.activation;
    const auto trigger = [&](std::uint32_t r, double degree) {
        fire_general(block, plan.rules[r], degree);
        if (on_fired != nullptr) on_fired(context, r, degree);
    };
    const auto degree_of = [&](std::uint32_t r) {
        const Plan::CompiledRule& rule = plan.rules[r];
        return rule.weight * antecedent(block, rule);
    };
    const std::size_t limit = activation.rules > 0 ? static_cast<std::size_t>(activation.rules) : 0;
    // General, First, Last and Threshold compute and fire rule by rule, as fuzzylite does, so
    // that in a chained block a rule sees the terms implied by the rules fired before it.
    switch (activation.method) {
        case Activation::Method::general:
            for (std::uint32_t r = block.rule_begin; r < block.rule_end; ++r) {
                const double degree = degree_of(r);
                if (degree > 0.0) trigger(r, degree);
            }
            return;
        case Activation::Method::threshold:
            for (std::uint32_t r = block.rule_begin; r < block.rule_end; ++r) {
                const double degree = degree_of(r);
                if (degree > 0.0 && compare(activation.comparison, degree, activation.threshold)) trigger(r, degree);
            }
            return;
        case Activation::Method::first: {
            std::size_t fired = 0;
            for (std::uint32_t r = block.rule_begin; r < block.rule_end && fired < limit; ++r) {
                const double degree = degree_of(r);
                if (degree > 0.0 && compare(Activation::Comparison::greater_or_equal, degree, activation.threshold)) {
                    trigger(r, degree);
                    ++fired;
                }
            }
            return;
        }
        case Activation::Method::last: {
            std::size_t fired = 0;
            for (std::uint32_t r = block.rule_end; r-- > block.rule_begin && fired < limit;) {
                const double degree = degree_of(r);
                if (degree > 0.0 && compare(Activation::Comparison::greater_or_equal, degree, activation.threshold)) {
                    trigger(r, degree);
                    ++fired;
                }
            }
            return;
        }
        case Activation::Method::highest:
        case Activation::Method::lowest:
        case Activation::Method::proportional:
            break;
    }
    // Highest, Lowest and Proportional need every degree before any rule fires.
    double* degrees = workspace.rule_degrees_.data();
    const std::uint32_t count = block.rule_end - block.rule_begin;
    double sum = 0.0;
    for (std::uint32_t i = 0; i < count; ++i) {
        degrees[i] = degree_of(block.rule_begin + i);
        sum += degrees[i];
    }
    if (activation.method == Activation::Method::proportional) {
        for (std::uint32_t i = 0; i < count; ++i) {
            const double degree = degrees[i] / sum;  // NaN when nothing fired: no rule fires
            if (degree > 0.0) trigger(block.rule_begin + i, degree);
        }
        return;
    }
    // Insertion sort of the fired rules by degree (stable: ties stay in rule order), in the
    // workspace's buffer so that nothing allocates.
    const bool highest = activation.method == Activation::Method::highest;
    std::size_t* order = workspace.rule_order_.data();
    std::size_t selected = 0;
    for (std::uint32_t i = 0; i < count; ++i) {
        if (!(degrees[i] > 0.0)) continue;
        std::size_t k = selected++;
        while (k > 0 && (highest ? degrees[order[k - 1]] < degrees[i] : degrees[order[k - 1]] > degrees[i])) {
            order[k] = order[k - 1];
            --k;
        }
        order[k] = i;
    }
    for (std::size_t k = 0; k < selected && k < limit; ++k) {
        trigger(block.rule_begin + static_cast<std::uint32_t>(order[k]), degrees[order[k]]);
    }
}

}  // namespace fuzzy
