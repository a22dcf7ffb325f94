#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "defuzzifier/piecewise_linear.hpp"
#include "engine/evaluation.hpp"
#include "fuzzy/defuzzifier.hpp"
#include "fuzzy/defuzzifier/integral.hpp"

namespace fuzzy {
namespace {

// Samples used to describe one implied set in an explanation (not on the evaluation path)
// when its output does not integrate exactly.
constexpr int kExplainSamples = 1000;

struct SetMoments {
    double area = 0.0;
    double centroid = std::numeric_limits<double>::quiet_NaN();
};

SetMoments moments(const ActivatedTerm& implied, Range range, const Defuzzifier* defuzzifier) {
    SetMoments result;
    // An output that integrates exactly describes each implied set exactly too, so that a
    // rule's value is the centroid its output would take if it fired alone.
    const auto* integral = dynamic_cast<const IntegralDefuzzifier*>(defuzzifier);
    const FuzzyOutput alone{std::span(&implied, 1)};
    double area = 0.0;
    double centroid = 0.0;
    if (integral != nullptr && integral->exact() &&
        detail::exact_defuzzify(detail::ExactKind::area, alone, range.min, range.max, area) &&
        detail::exact_defuzzify(detail::ExactKind::centroid, alone, range.min, range.max, centroid)) {
        result.area = area;
        result.centroid = centroid;
        return result;
    }
    const double dx = (range.max - range.min) / kExplainSamples;
    double moment = 0.0;
    for (int i = 0; i < kExplainSamples; ++i) {
        const double x = range.min + (i + 0.5) * dx;
        const double y = implied.membership(x);
        result.area += y * dx;
        moment += y * x * dx;
    }
    if (result.area > 0.0) result.centroid = moment / result.area;
    return result;
}

/// An output that merges rules with equal z (Octave's Sugeno aggregation): each group of equal
/// z counts once, with its weights merged by the s-norm (fold_equal_values(), as evaluation);
/// the group's part of the output is shared among its rules in proportion to their weights,
/// so that the shares still add up to the output.
/// (A template so that it may take the engine's private plan types.)
template <class Output, class Member>
void share_merged(const Output& output, std::vector<Member> members, Explanation& explanation) {
    std::stable_sort(members.begin(), members.end(), [](const Member& a, const Member& b) { return a.z < b.z; });
    struct Group {
        std::size_t begin, end;
        double weight, degrees;
    };
    std::vector<Group> groups;
    double weight_sum = 0.0;
    fold_equal_values(
        members.size(), [&](std::size_t k) { return members[k].z; }, [&](std::size_t k) { return members[k].degree; },
        output.merge, [&](std::size_t begin, std::size_t end, double weight) {
            double degrees = 0.0;
            for (std::size_t k = begin; k < end; ++k) degrees += members[k].degree;
            groups.push_back({begin, end, weight, degrees});
            weight_sum += weight;
        });
    for (const Group& group : groups) {
        const double part = output.weighted->combine(group.weight * members[group.begin].z, weight_sum);
        for (std::size_t k = group.begin; k < group.end; ++k) {
            const double share = group.degrees > 0.0 ? part * members[k].degree / group.degrees : 0.0;
            explanation.fired[members[k].fired].contributions[members[k].contribution].share = std::isnan(share) ? 0.0 : share;
        }
    }
}

}  // namespace

Explanation Engine::explain(std::span<const double> inputs) const {
    const Plan& plan = *plan_;
    Explanation explanation;
    explanation.outputs.assign(plan.outputs.size(), std::numeric_limits<double>::quiet_NaN());
    if (inputs.size() < plan.inputs.size()) return explanation;
    Workspace workspace = make_workspace();
    const Evaluation evaluation{plan, workspace};
    // Fuzzylite semantics: fuzzylite's fuzzification (a NaN input reaches the terms), its
    // activation methods and firing threshold, and its defuzzification, as evaluate() does.
    const bool fuzzylite = plan.semantics == Semantics::fuzzylite;
    if (fuzzylite) {
        evaluation.fuzzify_fuzzylite(inputs);
    } else if (!evaluation.fuzzify(inputs)) {
        explanation.inputs.assign(inputs.begin(), inputs.begin() + static_cast<std::ptrdiff_t>(plan.inputs.size()));
        evaluation.write_defaults(explanation.outputs);
        return explanation;
    }
    explanation.inputs.assign(workspace.variables_.begin(),
                              workspace.variables_.begin() + static_cast<std::ptrdiff_t>(plan.inputs.size()));
    if (!fuzzylite) evaluation.reset();
    std::vector<double> total_area(plan.outputs.size(), 0.0);
    // Each block through the general path (the same rules fire as on the grid), or
    // fuzzylite's, collecting the fired rules; their contributions are described afterwards.
    struct Fired {
        std::size_t block;
        std::uint32_t rule;
        double activation;
    };
    std::vector<Fired> fired_rules;
    struct Context {
        std::vector<Fired>* fired;
        std::size_t block;
    };
    for (std::size_t b = 0; b < plan.blocks.size(); ++b) {
        Context context{&fired_rules, b};
        const Evaluation::FiredCallback record = [](void* raw, std::uint32_t rule, double activation) {
            auto* c = static_cast<Context*>(raw);
            c->fired->push_back({c->block, rule, activation});
        };
        if (fuzzylite) {
            evaluation.run_fuzzylite_block(plan.blocks[b], record, &context);
        } else {
            evaluation.run_general(plan.blocks[b], record, &context);
        }
    }
    // A deferred output's consequent values depend on the outputs defuzzified before it, so
    // they are computed just before that output is defuzzified (below).
    struct Pending {
        std::size_t fired, contribution;
        const Plan::Consequent* consequent;
        double degree;
    };
    std::vector<Pending> pending;
    // The weighted rules of outputs that merge equal z (WeightedDefuzzifier::merge), whose
    // shares come from their merged groups (below).
    struct Member {
        std::size_t fired, contribution;
        double z, degree;
    };
    std::vector<std::vector<Member>> members(plan.outputs.size());
    std::vector<double> fired_weights(plan.outputs.size(), 0.0);  // per weighted output, sum of w
    for (const Fired& entry : fired_rules) {
        const std::size_t b = entry.block;
        const Plan::Block& block = plan.blocks[b];
        const std::uint32_t r = entry.rule;
        const Plan::CompiledRule& rule = plan.rules[r];
        const double activation = entry.activation;
            FiredRule fired;
            fired.block = b;
            fired.rule = r - block.rule_begin;
            fired.text = (*rule_blocks_)[b].rules[fired.rule].text;
            fired.activation = activation;
            for (std::uint32_t c = rule.consequent_begin; c < rule.consequent_end; ++c) {
                const Plan::Consequent& consequent = plan.consequents[c];
                const Plan::Output& output = plan.outputs[consequent.output];
                const double degree = evaluation.consequent_degree(consequent, activation);
                FiredRule::Contribution contribution;
                contribution.output = consequent.output;
                contribution.term = outputs()[consequent.output].terms[consequent.term_slot - output.term_begin].name;
                if (output.weighted != nullptr) fired_weights[consequent.output] += degree;
                if (output.deferred) {
                    pending.push_back({explanation.fired.size(), fired.contributions.size(), &consequent, degree});
                } else if (output.weighted != nullptr) {
                    contribution.value = evaluation.weighted_value(consequent, degree);
                    contribution.share = degree * contribution.value;  // divided below
                    if (output.merge != nullptr) {
                        members[consequent.output].push_back(
                            {explanation.fired.size(), fired.contributions.size(), contribution.value, degree});
                    }
                } else {
                    const SetMoments m = moments(ActivatedTerm{consequent.term, degree, block.implication}, output.range,
                                                output.defuzzifier);
                    contribution.value = m.centroid;
                    contribution.share = m.area;
                    total_area[consequent.output] += m.area;
                }
                fired.contributions.push_back(std::move(contribution));
            }
            explanation.fired.push_back(std::move(fired));
    }
    for (std::size_t o = 0; o < plan.outputs.size(); ++o) {
        for (const Pending& p : pending) {
            if (p.consequent->output != o) continue;
            FiredRule::Contribution& contribution = explanation.fired[p.fired].contributions[p.contribution];
            contribution.value = evaluation.weighted_value(*p.consequent, p.degree);
            contribution.share = p.degree * contribution.value;  // divided below
            if (plan.outputs[o].merge != nullptr) members[o].push_back({p.fired, p.contribution, contribution.value, p.degree});
        }
        explanation.outputs[o] = fuzzylite ? evaluation.defuzzify_fuzzylite(o) : evaluation.defuzzify(o);
    }
    // The weights each weighted output divides by: the own path sums them as it fires;
    // fuzzylite's WeightedAverage sums every fired consequent's degree.
    std::vector<double> weight_sums = fired_weights;
    if (!fuzzylite) {
        for (std::size_t o = 0; o < plan.outputs.size(); ++o) {
            if (plan.outputs[o].weighted != nullptr) weight_sums[o] = workspace.weight_sums_[o];
        }
    }
    for (FiredRule& fired : explanation.fired) {
        for (FiredRule::Contribution& contribution : fired.contributions) {
            const Plan::Output& output = plan.outputs[contribution.output];
            if (output.merge != nullptr) continue;  // below
            if (output.weighted != nullptr) {
                // The defuzzifier's own combination of this rule's w z with all weights: the
                // shares then add up to the output for WeightedAverage and WeightedSum alike.
                const double share = output.weighted->combine(contribution.share, weight_sums[contribution.output]);
                contribution.share = std::isnan(share) ? 0.0 : share;
            } else {
                const double total = total_area[contribution.output];
                contribution.share = total > 0.0 ? contribution.share / total : 0.0;
            }
        }
    }
    for (std::size_t o = 0; o < plan.outputs.size(); ++o) {
        if (plan.outputs[o].merge != nullptr) share_merged(plan.outputs[o], members[o], explanation);
    }
    return explanation;
}

}  // namespace fuzzy
