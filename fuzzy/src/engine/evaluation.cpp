#include "engine/evaluation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace fuzzy {

using Plan = Engine::Plan;

bool Evaluation::fuzzify(std::span<const double> inputs) const noexcept {
    for (std::size_t i = 0; i < plan.inputs.size(); ++i) {
        const Plan::Input& input = plan.inputs[i];
        double value = inputs[i];
        if (std::isnan(value)) return false;
        if (std::isinf(value)) {
            value = value > 0 ? input.range.max : input.range.min;
        } else if (input.lock_range) {
            value = std::clamp(value, input.range.min, input.range.max);
        }
        workspace.inputs_[i] = value;
        for (std::size_t t = input.term_begin; t < input.term_end; ++t) {
            workspace.memberships_[t] = plan.input_terms[t]->membership(value);
        }
    }
    return true;
}

void Evaluation::reset() const noexcept {
    std::fill(workspace.term_degrees_.begin(), workspace.term_degrees_.end(), 0.0);
    std::fill(workspace.weighted_sums_.begin(), workspace.weighted_sums_.end(), 0.0);
    std::fill(workspace.weight_sums_.begin(), workspace.weight_sums_.end(), 0.0);
    std::fill(workspace.activated_counts_.begin(), workspace.activated_counts_.end(), 0);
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

void Evaluation::fire(const Plan::Block& block, const Plan::CompiledRule& rule,
                      double activation) const noexcept {
    for (std::uint32_t c = rule.consequent_begin; c < rule.consequent_end; ++c) {
        const Plan::Consequent& consequent = plan.consequents[c];
        const double degree = consequent_degree(consequent, activation);
        if (!(degree > 0.0)) continue;
        const Plan::Output& output = plan.outputs[consequent.output];
        if (output.weighted != nullptr) {
            workspace.weighted_sums_[consequent.output] += degree * consequent_value(consequent);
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

// Visits the product of the nonzero terms of each grid variable, depth-first, as nested
// loops that the compiler unrolls for a fixed depth. Every t-norm has 1 as identity, so the
// degree starts at 1 and each level folds in its term.
template <std::size_t Depth, class Conjunction, class Leaf>
inline void nest(const std::size_t* offsets, const double* degrees, const std::size_t* counts,
                 std::size_t width, std::size_t k, std::size_t cell, double degree,
                 Conjunction conjunction, Leaf& leaf) noexcept {
    const std::size_t base = k * width;
    for (std::size_t j = 0; j < counts[k]; ++j) {
        const std::size_t next_cell = cell + offsets[base + j];
        const double next_degree = conjunction(degree, degrees[base + j]);
        if constexpr (Depth == 1) {
            leaf(next_cell, next_degree);
        } else {
            nest<Depth - 1>(offsets, degrees, counts, width, k + 1, next_cell, next_degree, conjunction, leaf);
        }
    }
}

// The same for any depth, with an odometer.
template <class Conjunction, class Leaf>
void odometer_visit(const std::size_t* offsets, const double* degrees, const std::size_t* counts,
                    std::size_t width, std::size_t dimensions, Conjunction conjunction, Leaf& leaf) noexcept {
    std::array<std::size_t, kMaxGridVariables> odometer{};
    std::array<double, kMaxGridVariables + 1> prefix_degree;
    std::array<std::size_t, kMaxGridVariables + 1> prefix_cell;
    prefix_cell[0] = 0;
    prefix_degree[0] = 1.0;
    std::size_t changed = 0;
    for (;;) {
        for (std::size_t k = changed; k < dimensions; ++k) {
            const std::size_t j = k * width + odometer[k];
            prefix_cell[k + 1] = prefix_cell[k] + offsets[j];
            prefix_degree[k + 1] = conjunction(prefix_degree[k], degrees[j]);
        }
        leaf(prefix_cell[dimensions], prefix_degree[dimensions]);
        std::size_t k = dimensions;
        while (k-- > 0) {
            if (++odometer[k] < counts[k]) break;
            odometer[k] = 0;
        }
        if (k == static_cast<std::size_t>(-1)) return;
        changed = k;
    }
}

template <class Conjunction, class Leaf>
void visit_cells(const std::size_t* offsets, const double* degrees, const std::size_t* counts,
                 std::size_t width, std::size_t dimensions, Conjunction conjunction, Leaf& leaf) noexcept {
    switch (dimensions) {
        case 1: return nest<1>(offsets, degrees, counts, width, 0, 0, 1.0, conjunction, leaf);
        case 2: return nest<2>(offsets, degrees, counts, width, 0, 0, 1.0, conjunction, leaf);
        case 3: return nest<3>(offsets, degrees, counts, width, 0, 0, 1.0, conjunction, leaf);
        case 4: return nest<4>(offsets, degrees, counts, width, 0, 0, 1.0, conjunction, leaf);
        case 5: return nest<5>(offsets, degrees, counts, width, 0, 0, 1.0, conjunction, leaf);
        case 6: return nest<6>(offsets, degrees, counts, width, 0, 0, 1.0, conjunction, leaf);
        default: return odometer_visit(offsets, degrees, counts, width, dimensions, conjunction, leaf);
    }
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
    std::size_t* offsets = workspace.active_offsets_.data();
    double* degrees = workspace.active_degrees_.data();
    // Per-variable counts on the stack (dimensions <= kMaxGridVariables), so that nothing the
    // visit writes can alias what it reads.
    std::array<std::size_t, kMaxGridVariables> counts;
    for (std::size_t k = 0; k < dimensions; ++k) {
        const Plan::Input& input = plan.inputs[grid.variables[k]];
        const std::size_t stride = grid.strides[k];
        std::size_t count = 0;
        for (std::size_t t = input.term_begin; t < input.term_end; ++t) {
            const double membership = workspace.memberships_[t];
            if (membership > 0.0) {
                offsets[k * width + count] = (t - input.term_begin) * stride;
                degrees[k * width + count] = membership;
                ++count;
            }
        }
        if (count == 0) return;  // some input has no nonzero term: no rule of the block fires
        counts[k] = count;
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
        visit_cells(offsets, degrees, counts.data(), width, dimensions, conjunction, leaf);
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
    visit_cells(offsets, degrees, counts.data(), width, dimensions, conjunction, leaf);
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

double Evaluation::defuzzify(std::size_t o) const noexcept {
    const Plan::Output& output = plan.outputs[o];
    double value = std::numeric_limits<double>::quiet_NaN();
    if (output.weighted != nullptr) {
        value = output.weighted->combine(workspace.weighted_sums_[o], workspace.weight_sums_[o]);
    } else {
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
    if (!evaluation.fuzzify(inputs)) {
        evaluation.write_defaults(outputs);
        return;
    }
    evaluation.reset();
    for (const Plan::Block& block : plan.blocks) evaluation.run_block(block);
    for (std::size_t o = 0; o < plan.outputs.size(); ++o) outputs[o] = evaluation.defuzzify(o);
}

}  // namespace fuzzy
