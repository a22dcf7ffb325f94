#include "engine/evaluation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace fuzzy {

using Plan = Engine::Plan;

bool Evaluation::fuzzify(std::span<const double> inputs, bool all_memberships) const noexcept {
    // Everything through local pointers: the stores below are to doubles and indices the
    // compiler cannot prove apart from the plan's own fields otherwise.
    const Plan::Input* plan_inputs = plan.inputs.data();
    const std::size_t input_count = plan.inputs.size();
    const CompiledFuzzification& compiled = plan.fuzzification;
    const Term* const* terms = plan.input_terms.data();
    const std::size_t width = plan.max_terms_per_input;
    double* stored = workspace.inputs_.data();
    double* memberships = workspace.memberships_.data();
    std::uint32_t* active_terms = workspace.active_terms_.data();
    double* active_degrees = workspace.active_degrees_.data();
    std::size_t* active_counts = workspace.active_counts_.data();
    for (std::size_t i = 0; i < input_count; ++i) {
        const Plan::Input& input = plan_inputs[i];
        double value = inputs[i];
        if (std::isnan(value)) return false;
        if (std::isinf(value)) {
            value = value > 0 ? input.range.max : input.range.min;
        } else if (input.lock_range) {
            value = std::clamp(value, input.range.min, input.range.max);
        }
        stored[i] = value;
        std::uint32_t* nonzero_terms = active_terms + i * width;
        double* nonzero_degrees = active_degrees + i * width;
        const std::size_t term_count = input.term_end - input.term_begin;
        double* own = memberships + input.term_begin;
        std::size_t count = 0;
        if (compiled.inputs[i].piecewise) {
            count = compiled.fuzzify(i, value, nonzero_terms, nonzero_degrees);
            if (all_memberships) {
                for (std::size_t t = 0; t < term_count; ++t) own[t] = 0.0;
                for (std::size_t j = 0; j < count; ++j) own[nonzero_terms[j]] = nonzero_degrees[j];
            }
        } else {
            for (std::size_t t = 0; t < term_count; ++t) {
                const double degree = terms[input.term_begin + t]->membership(value);
                own[t] = degree;
                if (degree > 0.0) {
                    nonzero_terms[count] = static_cast<std::uint32_t>(t);
                    nonzero_degrees[count] = degree;
                    ++count;
                }
            }
        }
        active_counts[i] = count;
    }
    return true;
}

void Evaluation::reset() const noexcept {
    // Per output rather than four std::fill calls: most engines have one or two outputs, and
    // a library memset call per buffer costs more than the stores.
    double* term_degrees = workspace.term_degrees_.data();
    double* weighted_sums = workspace.weighted_sums_.data();
    double* weight_sums = workspace.weight_sums_.data();
    std::size_t* activated_counts = workspace.activated_counts_.data();
    for (std::size_t o = 0; o < plan.outputs.size(); ++o) {
        const Plan::Output& output = plan.outputs[o];
        weighted_sums[o] = 0.0;
        weight_sums[o] = 0.0;
        activated_counts[o] = 0;
        if (output.weighted == nullptr) {
            for (std::size_t t = output.term_begin; t < output.term_end; ++t) term_degrees[t] = 0.0;
        }
    }
    // Chained engines only (empty otherwise).
    std::fill(workspace.term_activation_.begin(), workspace.term_activation_.end(), 0.0);
}

double Evaluation::antecedent(const Plan::Block& block, const Plan::CompiledRule& rule) const noexcept {
    double* stack = workspace.stack_.data();
    std::size_t top = 0;
    for (std::uint32_t c = rule.code_begin; c < rule.code_end; ++c) {
        const Plan::Instruction& instruction = plan.code[c];
        switch (instruction.op) {
            case Plan::Op::load: {
                double degree = workspace.memberships_[instruction.slot];
                for (std::uint32_t h = instruction.hedge_begin; h < instruction.hedge_end; ++h) {
                    degree = plan.hedges[h](degree);
                }
                stack[top++] = degree;
                break;
            }
            case Plan::Op::load_output: {
                double degree = workspace.term_activation_[instruction.slot];
                for (std::uint32_t h = instruction.hedge_begin; h < instruction.hedge_end; ++h) {
                    degree = plan.hedges[h](degree);
                }
                stack[top++] = degree;
                break;
            }
            case Plan::Op::conjunction:
                --top;
                stack[top - 1] = block.conjunction(stack[top - 1], stack[top]);
                break;
            case Plan::Op::disjunction:
                --top;
                stack[top - 1] = block.disjunction(stack[top - 1], stack[top]);
                break;
        }
    }
    return stack[0];
}

double Evaluation::consequent_degree(const Plan::Consequent& consequent, double activation) const noexcept {
    for (std::uint32_t h = consequent.hedge_begin; h < consequent.hedge_end; ++h) {
        activation = plan.hedges[h](activation);
    }
    return activation;
}

double Evaluation::consequent_value(const Plan::Consequent& consequent) const noexcept {
    return consequent.is_constant ? consequent.constant : consequent.term->value(workspace.inputs_);
}

double Evaluation::weighted_value(const Plan::Consequent& consequent, double degree) const noexcept {
    const Plan::Output& output = plan.outputs[consequent.output];
    if (output.tsukamoto) return consequent.term->tsukamoto(degree, output.range.min, output.range.max);
    return consequent_value(consequent);
}

void Evaluation::fire(const Plan::Block& block, const Plan::CompiledRule& rule,
                      double activation) const noexcept {
    for (std::uint32_t c = rule.consequent_begin; c < rule.consequent_end; ++c) {
        const Plan::Consequent& consequent = plan.consequents[c];
        const double degree = consequent_degree(consequent, activation);
        if (!(degree > 0.0)) continue;
        const Plan::Output& output = plan.outputs[consequent.output];
        if (output.weighted != nullptr) {
            workspace.weighted_sums_[consequent.output] += degree * weighted_value(consequent, degree);
            workspace.weight_sums_[consequent.output] += degree;
        } else if (output.merge_by_max) {
            double& merged = workspace.term_degrees_[consequent.term_slot];
            merged = std::max(merged, degree);
        } else {
            std::size_t& count = workspace.activated_counts_[consequent.output];
            workspace.activated_[output.activated_begin + count++] =
                ActivatedTerm{consequent.term, degree, block.implication};
        }
    }
}

namespace {

struct MinimumOp {
    double operator()(double a, double b) const noexcept { return a < b ? a : b; }
};
struct ProductOp {
    double operator()(double a, double b) const noexcept { return a * b; }
};
struct AnyTNorm {
    Norm::Function function;
    double operator()(double a, double b) const noexcept { return function(a, b); }
};

// One grid variable during a visit: its nonzero terms' cell offsets and degrees.
struct Level {
    const std::uint32_t* terms;
    const double* degrees;
    std::size_t count;
    std::size_t stride;
};

// The cells of the first levels, expanded breadth first: every combination of their nonzero
// terms as (cell, degree), in the order nested loops would visit them. Up to this many
// combinations fit in the stack buffer; beyond, the odometer visits one cell at a time.
constexpr std::size_t kExpandedCells = 256;

// Visits the product of the nonzero terms of each grid variable in lexicographic order of
// the term tuples (the rule order of a table). Every t-norm has 1 as identity, so the degree
// starts at 1 and each level folds in its term. Returns false when the prefix levels have
// too many combinations for the buffer.
template <class Conjunction, class Leaf>
bool expand_visit(const Level* levels, std::size_t dimensions, Conjunction conjunction, Leaf& leaf) noexcept {
    std::array<std::size_t, kExpandedCells> cells;
    std::array<double, kExpandedCells> degrees;
    std::size_t size = 1;
    cells[0] = 0;
    degrees[0] = 1.0;
    for (std::size_t k = 0; k + 1 < dimensions; ++k) {
        const Level level = levels[k];
        if (size * level.count > kExpandedCells) return false;
        // In place, from the back, so that no source entry is overwritten before it is read.
        for (std::size_t p = size; p-- > 0;) {
            const std::size_t cell = cells[p];
            const double degree = degrees[p];
            for (std::size_t j = level.count; j-- > 0;) {
                cells[p * level.count + j] = cell + level.terms[j] * level.stride;
                degrees[p * level.count + j] = conjunction(degree, level.degrees[j]);
            }
        }
        size *= level.count;
    }
    const Level last = levels[dimensions - 1];
    for (std::size_t p = 0; p < size; ++p) {
        for (std::size_t j = 0; j < last.count; ++j) {
            leaf(cells[p] + last.terms[j] * last.stride, conjunction(degrees[p], last.degrees[j]));
        }
    }
    return true;
}

// The same for any number of combinations, one cell at a time.
template <class Conjunction, class Leaf>
void odometer_visit(const Level* levels, std::size_t dimensions, Conjunction conjunction, Leaf& leaf) noexcept {
    std::array<std::size_t, kMaxGridVariables> odometer{};
    std::array<double, kMaxGridVariables + 1> prefix_degree;
    std::array<std::size_t, kMaxGridVariables + 1> prefix_cell;
    prefix_cell[0] = 0;
    prefix_degree[0] = 1.0;
    std::size_t changed = 0;
    for (;;) {
        for (std::size_t k = changed; k < dimensions; ++k) {
            const std::size_t j = odometer[k];
            prefix_cell[k + 1] = prefix_cell[k] + levels[k].terms[j] * levels[k].stride;
            prefix_degree[k + 1] = conjunction(prefix_degree[k], levels[k].degrees[j]);
        }
        leaf(prefix_cell[dimensions], prefix_degree[dimensions]);
        std::size_t k = dimensions;
        while (k-- > 0) {
            if (++odometer[k] < levels[k].count) break;
            odometer[k] = 0;
        }
        if (k == static_cast<std::size_t>(-1)) return;
        changed = k;
    }
}

// The common case of a grid whose neighbouring terms overlap pairwise: at most 2 nonzero
// terms per variable. A variable with one is given a second slot of degree 0 (pointing at the
// same cell), so every visit is the full 2^dimensions cells as straight-line code without a
// loop bound to test. A degree-0 cell adds exactly nothing: min(d, 0) = d * 0 = 0 (degrees
// are finite and nonnegative), its activation is 0 and 0 * value = 0 for a finite value.
struct PairLevel {
    std::array<std::size_t, 2> offset;
    std::array<double, 2> degree;
};

template <std::size_t Depth, class Conjunction, class Leaf>
inline void pair_nest(const PairLevel* levels, std::size_t cell, double degree, Conjunction conjunction,
                      Leaf& leaf) noexcept {
    const PairLevel& level = *levels;
    for (std::size_t j = 0; j < 2; ++j) {
        const std::size_t next_cell = cell + level.offset[j];
        const double next_degree = conjunction(degree, level.degree[j]);
        if constexpr (Depth == 1) {
            leaf(next_cell, next_degree);
        } else {
            pair_nest<Depth - 1>(levels + 1, next_cell, next_degree, conjunction, leaf);
        }
    }
}

// Visits the cells with pair_nest when every variable has at most 2 nonzero terms and the
// grid has at most 6 variables; false otherwise.
template <class Conjunction, class Leaf>
bool pair_visit(const Level* levels, std::size_t dimensions, Conjunction conjunction, Leaf& leaf) noexcept {
    constexpr std::size_t kMaxPairDepth = 6;
    if (dimensions > kMaxPairDepth) return false;
    std::array<PairLevel, kMaxPairDepth> pairs{};
    for (std::size_t k = 0; k < dimensions; ++k) {
        const Level& level = levels[k];
        if (level.count > 2) return false;
        const std::size_t first = level.terms[0] * level.stride;
        pairs[k].offset = {first, level.count == 2 ? level.terms[1] * level.stride : first};
        pairs[k].degree = {level.degrees[0], level.count == 2 ? level.degrees[1] : 0.0};
    }
    switch (dimensions) {
        case 1: pair_nest<1>(pairs.data(), 0, 1.0, conjunction, leaf); break;
        case 2: pair_nest<2>(pairs.data(), 0, 1.0, conjunction, leaf); break;
        case 3: pair_nest<3>(pairs.data(), 0, 1.0, conjunction, leaf); break;
        case 4: pair_nest<4>(pairs.data(), 0, 1.0, conjunction, leaf); break;
        case 5: pair_nest<5>(pairs.data(), 0, 1.0, conjunction, leaf); break;
        default: pair_nest<6>(pairs.data(), 0, 1.0, conjunction, leaf); break;
    }
    return true;
}

template <class Conjunction>
inline constexpr bool kZeroAnnihilates = false;  // not known for an arbitrary t-norm's code
template <>
inline constexpr bool kZeroAnnihilates<MinimumOp> = true;
template <>
inline constexpr bool kZeroAnnihilates<ProductOp> = true;

template <class Conjunction, class Leaf>
void visit_cells(const Level* levels, std::size_t dimensions, Conjunction conjunction, Leaf& leaf) noexcept {
    if constexpr (kZeroAnnihilates<Conjunction>) {
        if (pair_visit(levels, dimensions, conjunction, leaf)) return;
    }
    if (!expand_visit(levels, dimensions, conjunction, leaf)) odometer_visit(levels, dimensions, conjunction, leaf);
}

}  // namespace

void Evaluation::fire_fast(const Plan::Block& block, const Plan::CompiledRule& rule,
                           double activation) const noexcept {
    if (rule.simple_output >= 0) {
        workspace.weighted_sums_[static_cast<std::size_t>(rule.simple_output)] += activation * rule.simple_value;
        workspace.weight_sums_[static_cast<std::size_t>(rule.simple_output)] += activation;
    } else {
        fire(block, rule, activation);
    }
}

template <class Conjunction>
void Evaluation::run_grid(const Plan::Block& block, Conjunction conjunction) const noexcept {
    const Plan::Grid& grid = *block.grid;
    const std::size_t dimensions = grid.variables.size();
    const std::size_t width = plan.max_terms_per_input;
    // The levels live on the stack (dimensions <= kMaxGridVariables), so that nothing the
    // visit writes can alias what it reads.
    std::array<Level, kMaxGridVariables> levels{};
    for (std::size_t k = 0; k < dimensions; ++k) {
        const std::size_t v = grid.variables[k];
        const std::size_t count = workspace.active_counts_[v];
        if (count == 0) return;  // some input has no nonzero term: no rule of the block fires
        levels[k] = Level{workspace.active_terms_.data() + v * width, workspace.active_degrees_.data() + v * width,
                          count, grid.strides[k]};
    }
    if (grid.sugeno_output >= 0) {
        const double* cell_weights = grid.cell_weights.data();
        const double* cell_values = grid.cell_values.data();
        double weighted_sum = 0.0;
        double weight_sum = 0.0;
        auto leaf = [&](std::size_t cell, double degree) {
            const double activation = cell_weights[cell] * degree;  // 0 for an empty cell
            weighted_sum += activation * cell_values[cell];
            weight_sum += activation;
        };
        visit_cells(levels.data(), dimensions, conjunction, leaf);
        workspace.weighted_sums_[static_cast<std::size_t>(grid.sugeno_output)] += weighted_sum;
        workspace.weight_sums_[static_cast<std::size_t>(grid.sugeno_output)] += weight_sum;
        return;
    }
    auto leaf = [&](std::size_t cell, double degree) {
        for (std::uint32_t i = grid.cell_begin[cell]; i < grid.cell_begin[cell + 1]; ++i) {
            const Plan::CompiledRule& rule = plan.rules[block.rule_begin + grid.cell_rules[i]];
            const double activation = rule.weight * degree;
            if (activation > 0.0) fire_fast(block, rule, activation);
        }
    };
    visit_cells(levels.data(), dimensions, conjunction, leaf);
}

void Evaluation::run_block(const Plan::Block& block) const noexcept {
    if (block.general) {
        run_general(block);
        return;
    }
    if (!block.grid) {
        for (std::uint32_t r = block.rule_begin; r < block.rule_end; ++r) {
            const Plan::CompiledRule& rule = plan.rules[r];
            const double activation = rule.weight * antecedent(block, rule);
            if (activation > 0.0) fire_fast(block, rule, activation);
        }
        return;
    }
    // The two common t-norms inline; any other goes through its function pointer.
    if (block.conjunction == TNorm::minimum().function()) {
        run_grid(block, MinimumOp{});
    } else if (block.conjunction == TNorm::algebraic_product().function()) {
        run_grid(block, ProductOp{});
    } else {
        run_grid(block, AnyTNorm{block.conjunction});
    }
}

std::span<const ActivatedTerm> Evaluation::activated(std::size_t o) const noexcept {
    const Plan::Output& output = plan.outputs[o];
    ActivatedTerm* segment = workspace.activated_.data() + output.activated_begin;
    if (output.merge_by_max) {
        std::size_t count = 0;
        for (std::size_t t = output.term_begin; t < output.term_end; ++t) {
            const double degree = workspace.term_degrees_[t];
            if (degree > 0.0) segment[count++] = ActivatedTerm{plan.output_terms[t], degree, output.implication};
        }
        workspace.activated_counts_[o] = count;
    }
    return {segment, workspace.activated_counts_[o]};
}

double Evaluation::sampled_centroid(const Plan::Output& output,
                                    std::span<const ActivatedTerm> terms) const noexcept {
    // Centroid::defuzzify's sampling loop over Minimum implication and Maximum aggregation,
    // with each term's membership read from the plan's table: the same values summed in the
    // same order, so the result is bitwise the plain loop's.
    constexpr std::size_t kMaxActive = 64;
    if (terms.size() > kMaxActive) {
        return output.defuzzifier->defuzzify(FuzzyOutput{terms, output.aggregation},
                                             output.range.min, output.range.max);
    }
    std::array<const double*, kMaxActive> rows{};
    std::array<double, kMaxActive> degrees{};
    const auto n = static_cast<std::size_t>(output.sample_count);
    std::size_t count = 0;
    for (std::size_t t = output.term_begin; t < output.term_end; ++t) {
        const double degree = workspace.term_degrees_[t];
        if (degree > 0.0) {
            rows[count] = plan.sample_table.data() + output.sample_begin + (t - output.term_begin) * n;
            degrees[count] = degree;
            ++count;
        }
    }
    const double minimum = output.range.min;
    const double dx = (output.range.max - minimum) / output.sample_count;
    double area = 0.0;
    double moment = 0.0;
    // The two sums form a dependency chain of floating-point adds, which bounds this loop
    // (about 2 ns per sample); reordering them would change the result in the last bits.
    for (int i = 0; i < output.sample_count; ++i) {
        const double x = minimum + (i + 0.5) * dx;
        double y = 0.0;
        for (std::size_t k = 0; k < count; ++k) {
            y = std::max(y, std::min(degrees[k], rows[k][static_cast<std::size_t>(i)]));
        }
        area += y;
        moment += y * x;
    }
    if (!(area > 0.0)) return std::numeric_limits<double>::quiet_NaN();
    return moment / area;
}

bool Evaluation::exact_defuzzify(const Plan::Output& output, double& value) const noexcept {
    const std::size_t terms = output.term_end - output.term_begin;
    return detail::exact_defuzzify(
        output.exact_kind, plan.exact_corners,
        std::span<const std::uint32_t>(plan.exact_shape_begin).subspan(output.term_begin, terms + 1),
        std::span<const double>(workspace.term_degrees_).subspan(output.term_begin, terms), output.exact_clip,
        output.range.min, value);
}

double Evaluation::defuzzify(std::size_t o) const noexcept {
    const Plan::Output& output = plan.outputs[o];
    double value = std::numeric_limits<double>::quiet_NaN();
    if (output.weighted != nullptr) {
        value = output.weighted->combine(workspace.weighted_sums_[o], workspace.weight_sums_[o]);
    } else if (!(output.exact && exact_defuzzify(output, value))) {
        // Not exact, or the exact set outgrew its scratch space: the defuzzifier as usual.
        const std::span<const ActivatedTerm> terms = activated(o);
        if (!terms.empty() && output.sample_count > 0) {
            value = sampled_centroid(output, terms);
        } else if (!terms.empty()) {
            value = output.defuzzifier->defuzzify(FuzzyOutput{terms, output.aggregation},
                                                  output.range.min, output.range.max);
        }
    }
    if (std::isnan(value)) return fallback(o);
    if (output.lock_range) value = std::clamp(value, output.range.min, output.range.max);
    if (output.lock_previous && std::isfinite(value)) workspace.previous_[o] = value;
    return value;
}

double Evaluation::fallback(std::size_t o) const noexcept {
    const Plan::Output& output = plan.outputs[o];
    double value = output.default_value;
    if (output.lock_previous && !std::isnan(workspace.previous_[o])) value = workspace.previous_[o];
    // As fuzzylite, lock-range bounds whatever value the output takes, the default included.
    if (output.lock_range) value = std::clamp(value, output.range.min, output.range.max);
    if (output.lock_previous && std::isfinite(value)) workspace.previous_[o] = value;
    return value;
}

void Evaluation::write_defaults(std::span<double> outputs) const noexcept {
    for (std::size_t o = 0; o < plan.outputs.size(); ++o) outputs[o] = fallback(o);
}

void Engine::evaluate(std::span<const double> inputs, std::span<double> outputs,
                      Workspace& workspace) const noexcept {
    const Plan& plan = *plan_;
    if (inputs.size() < plan.inputs.size() || outputs.size() < plan.outputs.size() ||
        workspace.plan_ != &plan) {
        std::fill(outputs.begin(), outputs.end(), std::numeric_limits<double>::quiet_NaN());
        return;
    }
    const Evaluation evaluation{plan, workspace};
    if (!evaluation.fuzzify(inputs, plan.needs_all_memberships)) {
        evaluation.write_defaults(outputs);
        return;
    }
    evaluation.reset();
    for (const Plan::Block& block : plan.blocks) evaluation.run_block(block);
    for (std::size_t o = 0; o < plan.outputs.size(); ++o) outputs[o] = evaluation.defuzzify(o);
}

}  // namespace fuzzy
