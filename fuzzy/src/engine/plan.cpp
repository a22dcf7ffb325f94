#include "engine/plan.hpp"
#include "engine/octave_terms.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "fuzzy/defuzzifier/bisector.hpp"
#include "fuzzy/defuzzifier/centroid.hpp"
#include "fuzzy/defuzzifier/weighted.hpp"
#include "fuzzy/term/constant.hpp"
#include "fuzzy/term/function.hpp"
#include "engine/batch_simd.hpp"
#include "engine/batch_simd_mamdani.hpp"
#include "fuzzylite_semantics.hpp"

namespace fuzzy {
namespace {

// Dense grids beyond this many cells fall back to the flat rule loop.
constexpr std::size_t kMaxGridCells = std::size_t{1} << 22;
// Sample tables beyond this many values (8 MB) per output are not built.
constexpr std::size_t kMaxSampleTable = std::size_t{1} << 20;

using Plan = Engine::Plan;

std::uint32_t to_u32(std::size_t value) { return static_cast<std::uint32_t>(value); }

std::pair<std::uint32_t, std::uint32_t> append_hedges(Plan& plan, const std::vector<Hedge>& hedges) {
    const auto begin = to_u32(plan.hedges.size());
    const bool fuzzylite = plan.semantics == Semantics::fuzzylite;
    if (plan.semantics == Semantics::octave) {
        for (const Hedge::Function function : detail::octave_hedges(hedges)) plan.hedges.push_back(function);
        return {begin, to_u32(plan.hedges.size())};
    }
    for (const Hedge& hedge : hedges) plan.hedges.push_back(fuzzylite ? detail::fuzzylite_hedge(hedge) : hedge.function());
    return {begin, to_u32(plan.hedges.size())};
}

// The term a plan evaluates: under octave semantics its Octave-arithmetic twin (owned by the
// plan), otherwise the variable's own.
const Term* plan_term(Plan& plan, const std::shared_ptr<const Term>& term, bool octave) {
    if (!octave) return term.get();
    std::shared_ptr<const Term> twin = detail::octave_term(term);
    if (twin == term) return term.get();
    plan.octave_terms.push_back(std::move(twin));
    return plan.octave_terms.back().get();
}

// Emits postfix code; returns the stack depth the expression needs.
std::size_t emit(Plan& plan, const Expression& expression) {
    if (expression.kind == Expression::Kind::proposition) {
        const Proposition& p = expression.proposition;
        Plan::Instruction instruction;
        instruction.op = p.output ? Plan::Op::load_output : Plan::Op::load;
        instruction.slot = p.output ? to_u32(plan.outputs[p.variable].term_begin + p.term)
                                    : to_u32(plan.inputs[p.variable].term_begin + p.term);
        std::tie(instruction.hedge_begin, instruction.hedge_end) = append_hedges(plan, p.hedges);
        plan.code.push_back(instruction);
        return 1;
    }
    const std::size_t left = emit(plan, *expression.left);
    const std::size_t right = emit(plan, *expression.right);
    Plan::Instruction instruction;
    instruction.op = expression.kind == Expression::Kind::conjunction ? Plan::Op::conjunction
                                                                      : Plan::Op::disjunction;
    plan.code.push_back(instruction);
    return std::max(left, right + 1);
}

// Collects the propositions of a pure conjunction without hedges; false if it is not one.
bool plain_conjunction(const Expression& expression, std::vector<const Proposition*>& out) {
    if (expression.kind == Expression::Kind::proposition) {
        if (!expression.proposition.hedges.empty() || expression.proposition.output) return false;
        out.push_back(&expression.proposition);
        return true;
    }
    if (expression.kind != Expression::Kind::conjunction) return false;
    return plain_conjunction(*expression.left, out) && plain_conjunction(*expression.right, out);
}

std::optional<Plan::Grid> try_grid(const Plan& plan, const RuleBlock& block, std::uint32_t rule_begin) {
    if (block.rules.size() < 2) return std::nullopt;
    Plan::Grid grid;
    std::vector<std::vector<std::uint32_t>> tuples;
    for (const Rule& rule : block.rules) {
        std::vector<const Proposition*> propositions;
        if (!plain_conjunction(*rule.antecedent, propositions)) return std::nullopt;
        std::sort(propositions.begin(), propositions.end(),
                  [](const Proposition* a, const Proposition* b) { return a->variable < b->variable; });
        std::vector<std::uint32_t> variables;
        std::vector<std::uint32_t> tuple;
        for (const Proposition* p : propositions) {
            if (!variables.empty() && variables.back() == p->variable) return std::nullopt;
            variables.push_back(to_u32(p->variable));
            tuple.push_back(to_u32(p->term));
        }
        if (tuples.empty()) {
            grid.variables = variables;
        } else if (variables != grid.variables) {
            return std::nullopt;
        }
        tuples.push_back(std::move(tuple));
    }
    if (grid.variables.size() > kMaxGridVariables) return std::nullopt;
    std::size_t cells = 1;
    grid.strides.assign(grid.variables.size(), 0);
    for (std::size_t k = grid.variables.size(); k-- > 0;) {
        grid.strides[k] = to_u32(cells);
        const Plan::Input& input = plan.inputs[grid.variables[k]];
        cells *= input.term_end - input.term_begin;
        if (cells > kMaxGridCells) return std::nullopt;
    }
    std::vector<std::uint32_t> counts(cells + 1, 0);
    std::vector<std::size_t> cell_of(tuples.size());
    for (std::size_t r = 0; r < tuples.size(); ++r) {
        std::size_t cell = 0;
        for (std::size_t k = 0; k < tuples[r].size(); ++k) cell += std::size_t{tuples[r][k]} * grid.strides[k];
        cell_of[r] = cell;
        ++counts[cell + 1];
    }
    for (std::size_t c = 0; c < cells; ++c) counts[c + 1] += counts[c];
    grid.cell_begin = counts;
    grid.cell_rules.assign(tuples.size(), 0);
    std::vector<std::uint32_t> fill(counts.begin(), counts.end() - 1);
    for (std::size_t r = 0; r < tuples.size(); ++r) {
        grid.cell_rules[fill[cell_of[r]]++] = to_u32(r);  // rule order kept within a cell
    }
    const Plan::CompiledRule& first = plan.rules[rule_begin];
    bool sugeno = first.simple_output >= 0;
    for (std::size_t r = 0; r < tuples.size() && sugeno; ++r) {
        sugeno = plan.rules[rule_begin + r].simple_output == first.simple_output;
    }
    for (std::size_t c = 0; c < cells && sugeno; ++c) sugeno = grid.cell_begin[c + 1] - grid.cell_begin[c] <= 1;
    if (sugeno) {
        grid.sugeno_output = first.simple_output;
        grid.cell_sums.assign(2 * cells, 0.0);
        for (const std::uint32_t stride : grid.strides) grid.sum_strides.push_back(2 * stride);
        for (std::size_t r = 0; r < tuples.size(); ++r) {
            const Plan::CompiledRule& rule = plan.rules[rule_begin + r];
            grid.cell_sums[2 * cell_of[r]] = rule.weight * rule.simple_value;
            grid.cell_sums[2 * cell_of[r] + 1] = rule.weight;
        }
    }
    const Norm::Function conjunction = block.conjunction.function();
    if (conjunction == TNorm::minimum().function()) {
        grid.conjunction = Plan::GridConjunction::minimum;
    } else if (conjunction == TNorm::algebraic_product().function()) {
        grid.conjunction = Plan::GridConjunction::product;
    }
    return grid;
}

// The points are the ones Centroid::defuzzify samples, computed by the same expression.
void build_sample_table(Plan& plan, Plan::Output& output) {
    const auto* centroid = dynamic_cast<const Centroid*>(output.defuzzifier);
    // The table holds midpoint samples; MATLAB's endpoint sampling (FIS) keeps the plain loop.
    if (centroid == nullptr || centroid->exact() || centroid->sampling() != Sampling::midpoints ||
        !output.merge_by_max ||
        output.implication != TNorm::minimum().function() ||
        output.aggregation.function() != SNorm::maximum().function()) {
        return;
    }
    const int n = centroid->samples();
    const std::size_t terms = output.term_end - output.term_begin;
    if (n <= 0 || terms * static_cast<std::size_t>(n) > kMaxSampleTable) return;
    const double minimum = output.range.min;
    const double dx = (output.range.max - minimum) / n;
    const std::size_t begin = plan.sample_table.size();
    for (std::size_t t = output.term_begin; t < output.term_end; ++t) {
        for (int i = 0; i < n; ++i) {
            const double y = plan.output_terms[t]->membership(minimum + (i + 0.5) * dx);
            // min/max with NaN depend on the argument order; keep such terms on the plain loop.
            if (std::isnan(y)) {
                plan.sample_table.resize(begin);
                return;
            }
            plan.sample_table.push_back(y);
        }
    }
    output.sample_begin = begin;
    output.sample_count = n;
}

// Whether an output's Centroid or Bisector can integrate precomputed shapes: exact mode,
// terms merged by max under Minimum or AlgebraicProduct implication (so the merged degrees
// are the whole aggregated set), every term piecewise linear.
std::optional<detail::ExactKind> exact_kind(const Plan& plan, const Plan::Output& output) {
    std::optional<detail::ExactKind> kind;
    if (const auto* centroid = dynamic_cast<const Centroid*>(output.defuzzifier); centroid && centroid->exact()) {
        kind = detail::ExactKind::centroid;
    } else if (const auto* bisector = dynamic_cast<const Bisector*>(output.defuzzifier); bisector && bisector->exact()) {
        kind = detail::ExactKind::bisector;
    }
    if (!kind || !output.merge_by_max || output.aggregation.function() != SNorm::maximum().function() ||
        (output.implication != TNorm::minimum().function() &&
         output.implication != TNorm::algebraic_product().function())) {
        return std::nullopt;
    }
    for (std::size_t t = output.term_begin; t < output.term_end; ++t) {
        if (!plan.output_terms[t]->is_piecewise_linear()) return std::nullopt;
    }
    return kind;
}

// Appends the shapes of an output's terms over its range to plan.exact_corners, and marks the
// output exact, when exact_kind() allows and every clipped shape fits the scratch space.
void build_exact_shapes(Plan& plan, Plan::Output& output) {
    const std::size_t begin = plan.exact_corners.size();
    const auto give_up = [&] {
        plan.exact_corners.resize(begin);
        for (std::size_t t = output.term_begin; t < output.term_end; ++t) plan.exact_shape_begin.push_back(to_u32(begin));
    };
    const std::optional<detail::ExactKind> kind = exact_kind(plan, output);
    if (!kind) return give_up();
    std::vector<detail::Corner> shape;
    std::vector<std::uint32_t> starts;
    for (std::size_t t = output.term_begin; t < output.term_end; ++t) {
        const std::span<const Vertex> vertices = plan.output_terms[t]->vertices();
        shape.resize(vertices.size() + 2);
        const std::size_t count = detail::shape_over_range(vertices, output.range.min, output.range.max, shape);
        // Clipping may add a corner per piece.
        if (count == 0 || 2 * count > detail::kMaxCorners + 1) return give_up();
        starts.push_back(to_u32(plan.exact_corners.size()));
        plan.exact_corners.insert(plan.exact_corners.end(), shape.begin(), shape.begin() + static_cast<std::ptrdiff_t>(count));
    }
    plan.exact_shape_begin.insert(plan.exact_shape_begin.end(), starts.begin(), starts.end());
    output.exact = true;
    output.exact_kind = *kind;
    output.exact_clip = output.implication == TNorm::minimum().function();
    if (output.exact_kind == detail::ExactKind::centroid && output.exact_clip) {
        const std::size_t first = plan.exact_shape_begin.size() - starts.size();
        std::vector<std::uint32_t> bounds(plan.exact_shape_begin.begin() + static_cast<std::ptrdiff_t>(first),
                                          plan.exact_shape_begin.end());
        bounds.push_back(to_u32(plan.exact_corners.size()));
        if (std::optional<detail::ClipEnvelope> envelope = detail::make_clip_envelope(plan.exact_corners, bounds)) {
            output.clip_envelope = static_cast<std::int32_t>(plan.clip_envelopes.size());
            plan.clip_envelopes.push_back(std::move(*envelope));
        }
    }
}

// Fuzzylite semantics: which of its integral algorithms serves an output, at what resolution.
void choose_fuzzylite_integral(Plan::Output& output) {
    const std::string_view type = output.defuzzifier->type_name();
    using Integral = Plan::FuzzyliteIntegral;
    output.fuzzylite_integral = type == "Bisector"            ? Integral::bisector
                                : type == "SmallestOfMaximum" ? Integral::smallest_of_maximum
                                : type == "MeanOfMaximum"     ? Integral::mean_of_maximum
                                : type == "LargestOfMaximum"  ? Integral::largest_of_maximum
                                                              : Integral::centroid;
    const int resolution = output.defuzzifier->resolution();
    output.fuzzylite_resolution = resolution > 0 ? resolution : kDefaultResolution;
}

}  // namespace

Plan compile_plan(const EngineDefinition& definition, const std::vector<RuleBlock>& blocks) {
    Plan plan;
    plan.semantics = definition.semantics;
    const bool fuzzylite = plan.semantics == Semantics::fuzzylite;
    const bool octave = plan.semantics == Semantics::octave;
    for (const InputVariable& variable : definition.inputs) {
        Plan::Input input;
        input.range = variable.range;
        input.lock_range = variable.lock_range;
        if (input.lock_range) {
            input.clamp_min = input.range.min;
            input.clamp_max = input.range.max;
        }
        input.term_begin = plan.input_terms.size();
        for (const NamedTerm& term : variable.terms) plan.input_terms.push_back(plan_term(plan, term.shape, octave));
        input.term_end = plan.input_terms.size();
        plan.max_terms_per_input = std::max(plan.max_terms_per_input, variable.terms.size());
        plan.inputs.push_back(input);
    }
    {
        std::vector<std::vector<const Term*>> terms_per_input;
        for (const Plan::Input& input : plan.inputs) {
            terms_per_input.emplace_back(plan.input_terms.begin() + static_cast<std::ptrdiff_t>(input.term_begin),
                                         plan.input_terms.begin() + static_cast<std::ptrdiff_t>(input.term_end));
        }
        plan.fuzzification = CompiledFuzzification::compile(terms_per_input);
        // Octave semantics: every degree from the term's own formula, which is the toolkit's
        // arithmetic for trimf and trapmf; the tables' c + a (right - x) + b (x - left) is
        // an ulp off at some x, enough to tip a drastic_product's "== 1" or a tie.
        if (octave) {
            for (CompiledFuzzification::Input& input : plan.fuzzification.inputs) input.piecewise = input.paired = false;
        }
    }
    for (const OutputVariable& variable : definition.outputs) {
        Plan::Output output;
        output.range = variable.range;
        output.lock_range = variable.lock_range;
        output.lock_previous = variable.lock_previous;
        plan.stateful = plan.stateful || variable.lock_previous;
        output.default_value = variable.default_value;
        output.aggregation = variable.aggregation;
        if (fuzzylite) output.aggregation = SNorm(variable.aggregation.name(), detail::fuzzylite_norm(variable.aggregation));
        output.defuzzifier = variable.defuzzifier.get();
        output.weighted = dynamic_cast<const WeightedDefuzzifier*>(variable.defuzzifier.get());
        output.tsukamoto = output.weighted != nullptr && output.weighted->mode() == WeightedMode::tsukamoto;
        if (dynamic_cast<const WeightedAverage*>(output.weighted) != nullptr) {
            output.combine = Plan::WeightedCombine::average;
        } else if (dynamic_cast<const WeightedSum*>(output.weighted) != nullptr) {
            output.combine = Plan::WeightedCombine::sum;
        }
        output.term_begin = plan.output_terms.size();
        for (const NamedTerm& term : variable.terms) plan.output_terms.push_back(plan_term(plan, term.shape, octave));
        output.term_end = plan.output_terms.size();
        for (const NamedTerm& term : variable.terms) {
            const auto* function = dynamic_cast<const FunctionTerm*>(term.shape.get());
            if (function == nullptr || !function->reads_outputs()) continue;
            output.deferred = output.weighted != nullptr;
            plan.reads_outputs = true;
            // outputs_read() is ascending: its last is the latest output read.
            plan.stateful = plan.stateful || function->outputs_read().back() >= plan.outputs.size();
        }
        if (output.weighted != nullptr && output.weighted->merge().has_value()) {
            output.merge = output.weighted->merge()->function();
            output.deferred = true;
            plan.merges = true;
        }
        // A deferred output keeps every fired consequent (its segment holds one per consequent).
        output.merge_by_max = output.aggregation == SNorm::maximum() && !output.deferred;
        if (fuzzylite) {
            // fuzzylite keeps every fired consequent, and never merges equal Sugeno values.
            output.merge_by_max = false;
            output.merge = nullptr;
            if (output.weighted == nullptr) choose_fuzzylite_integral(output);
        }
        // Octave's toolkit implies every fired rule on its own and aggregates the implied sets
        // in rule order. Merging the rules on one term first (the largest degree) is exact
        // only for degrees in [0, 1] and an implication monotone in the degree, and 'sum' and
        // rounding (hamacher_sum near 1) give degrees above 1 (Semantics::octave).
        if (octave) {
            output.merge_by_max = false;
            const auto* centroid = dynamic_cast<const Centroid*>(output.defuzzifier);
            if (centroid != nullptr && !centroid->exact()) output.octave_centroid = centroid;
        }
        plan.outputs.push_back(output);
    }

    // Consequent counts per output bound the activated-term segments of a workspace.
    std::vector<std::size_t> consequents_per_output(plan.outputs.size(), 0);
    for (const RuleBlock& block : blocks) {
        Plan::Block compiled;
        compiled.conjunction = fuzzylite ? detail::fuzzylite_norm(block.conjunction) : block.conjunction.function();
        compiled.disjunction = fuzzylite ? detail::fuzzylite_norm(block.disjunction) : block.disjunction.function();
        compiled.implication = fuzzylite ? detail::fuzzylite_norm(block.implication) : block.implication.function();
        compiled.rule_begin = to_u32(plan.rules.size());
        compiled.activation = block.activation;
        plan.max_block_rules = std::max(plan.max_block_rules, block.rules.size());
        for (const Rule& rule : block.rules) {
            Plan::CompiledRule compiled_rule;
            compiled_rule.weight = rule.weight;
            compiled_rule.code_begin = to_u32(plan.code.size());
            plan.max_stack = std::max(plan.max_stack, emit(plan, *rule.antecedent));
            compiled_rule.code_end = to_u32(plan.code.size());
            compiled_rule.consequent_begin = to_u32(plan.consequents.size());
            // Cumulative hedging is compiled into the hedge lists: a consequent's list is the
            // hedges of every earlier consequent of the rule, then its own, so every path that
            // fires a consequent (flat loop, grid, general path, explain) applies the same
            // consequent_degree() and the fast paths stay valid.
            std::vector<Hedge> inherited;
            const bool cumulative = definition.consequent_hedging == ConsequentHedging::cumulative;
            for (const Proposition& p : rule.consequents) {
                Plan::Output& output = plan.outputs[p.variable];
                Plan::Consequent consequent;
                consequent.output = to_u32(p.variable);
                consequent.term_slot = to_u32(output.term_begin + p.term);
                consequent.term = plan.output_terms[consequent.term_slot];
                if (const auto* constant = dynamic_cast<const ConstantTerm*>(consequent.term)) {
                    consequent.is_constant = true;
                    consequent.constant = constant->constant();
                }
                if (cumulative) {
                    inherited.insert(inherited.end(), p.hedges.begin(), p.hedges.end());
                    std::tie(consequent.hedge_begin, consequent.hedge_end) = append_hedges(plan, inherited);
                } else {
                    std::tie(consequent.hedge_begin, consequent.hedge_end) = append_hedges(plan, p.hedges);
                }
                plan.consequents.push_back(consequent);
                ++consequents_per_output[p.variable];
                if (output.implication == nullptr) {
                    output.implication = compiled.implication;
                } else if (output.implication != compiled.implication) {
                    output.merge_by_max = false;
                }
            }
            compiled_rule.consequent_end = to_u32(plan.consequents.size());
            if (compiled_rule.consequent_end - compiled_rule.consequent_begin == 1) {
                const Plan::Consequent& only = plan.consequents[compiled_rule.consequent_begin];
                if (plan.outputs[only.output].weighted != nullptr && !plan.outputs[only.output].deferred &&
                    only.is_constant && only.hedge_begin == only.hedge_end) {
                    compiled_rule.simple_output = static_cast<std::int32_t>(only.output);
                    compiled_rule.simple_value = only.constant;
                }
            }
            plan.rules.push_back(compiled_rule);
        }
        compiled.rule_end = to_u32(plan.rules.size());
        compiled.grid = try_grid(plan, block, compiled.rule_begin);
        plan.blocks.push_back(std::move(compiled));
    }
    // Eligibility of the fast paths: the grid visits cells in its own order and the inline
    // Sugeno sums record no term degrees, so neither serves activation methods or chaining.
    for (const Plan::Instruction& instruction : plan.code) {
        plan.chained = plan.chained || instruction.op == Plan::Op::load_output;
    }
    for (Plan::Block& compiled : plan.blocks) {
        // Under octave semantics, for the rule order: the grid visits cells in term order.
        compiled.general = fuzzylite || octave || plan.chained ||
                           compiled.activation.method != Activation::Method::general;
        if (compiled.general) compiled.grid.reset();
    }
    plan.needs_all_memberships = fuzzylite || std::any_of(plan.blocks.begin(), plan.blocks.end(),
                                                          [](const Plan::Block& block) { return !block.grid; });
    // A deferred output records its fired consequents (activated_counts_), which reset() must
    // then clear: it is not "only sums".
    plan.all_weighted = std::all_of(plan.outputs.begin(), plan.outputs.end(), [](const Plan::Output& output) {
        return output.weighted != nullptr && !output.deferred;
    });
    plan.all_paired = !plan.needs_all_memberships &&
                      std::all_of(plan.fuzzification.inputs.begin(), plan.fuzzification.inputs.end(),
                                  [](const CompiledFuzzification::Input& input) {
                                      return input.paired && input.bucketed;
                                  });
    plan.sole_sugeno_grid = plan.all_paired && plan.all_weighted && !plan.chained && plan.outputs.size() == 1 &&
                            plan.blocks.size() == 1 && !plan.blocks[0].general && plan.blocks[0].grid &&
                            plan.blocks[0].grid->sugeno_output == 0;
    if (plan.all_paired) {
        for (std::size_t i = 0; i < plan.inputs.size(); ++i) {
            const Plan::Input& input = plan.inputs[i];
            plan.fuzzification.add_paired(i, input.clamp_min, input.clamp_max, input.range.min, input.range.max);
        }
    }
    for (std::size_t o = 0; o < plan.outputs.size(); ++o) {
        Plan::Output& output = plan.outputs[o];
        if (fuzzylite) {
            // No table and no exact shapes: run_fuzzylite() samples the terms themselves.
            for (std::size_t t = output.term_begin; t < output.term_end; ++t) {
                plan.exact_shape_begin.push_back(to_u32(plan.exact_corners.size()));
            }
        } else {
            build_sample_table(plan, output);
            build_exact_shapes(plan, output);
        }
        output.activated_begin = plan.activated_capacity;
        // A merged output holds at most one activated term per term.
        plan.activated_capacity += output.merge_by_max ? output.term_end - output.term_begin
                                                       : consequents_per_output[o];
    }
    plan.exact_shape_begin.push_back(to_u32(plan.exact_corners.size()));
    plan.simd_grid = detail::make_simd_sugeno_grid(plan);
    if (!plan.simd_grid) plan.simd_mamdani = detail::make_simd_mamdani(plan);
    return plan;
}

}  // namespace fuzzy
