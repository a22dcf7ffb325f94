#include "engine/evaluation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace fuzzy {

using Plan = Engine::Plan;

bool Evaluation::fuzzify_paired(std::span<const double> inputs) const noexcept {
    // fuzzify() and CompiledFuzzification::View::fuzzify() for paired, bucketed inputs, over
    // the packed tables (same arithmetic, so the same degrees).
    const CompiledFuzzification& compiled = plan.fuzzification;
    const CompiledFuzzification::PairedInput* paired_inputs = compiled.paired_inputs.data();
    const CompiledFuzzification::PairedPiece* pieces = compiled.paired_pieces.data();
    const double* breakpoints = compiled.breakpoints.data();
    const std::uint32_t* bucket_starts = compiled.bucket_starts.data();
    const std::size_t input_count = compiled.paired_inputs.size();
    const std::size_t width = plan.max_terms_per_input;
    double* stored = workspace.variables_.data();
    std::uint32_t* terms = workspace.active_terms_.data();
    double* degrees = workspace.active_degrees_.data();
    std::size_t* active_counts = workspace.active_counts_.data();
    for (std::size_t i = 0; i < input_count; ++i, terms += width, degrees += width) {
        const CompiledFuzzification::PairedInput& input = paired_inputs[i];
        double x = inputs[i];
        if (!(std::abs(x) <= std::numeric_limits<double>::max())) [[unlikely]] {
            if (std::isnan(x)) return false;
            x = x > 0 ? input.range_max : input.range_min;
        } else {
            // The range with lock_range, else +-infinity: no branch on the flag.
            x = std::min(std::max(x, input.clamp_min), input.clamp_max);
        }
        stored[i] = x;
        const double* first = breakpoints + input.breakpoint_begin;
        std::size_t below = bucket_starts[input.bucket_begin + CompiledFuzzification::bucket(input, x)];
        while (first[below] < x) ++below;  // stops at the +infinity sentinel at the latest
        const CompiledFuzzification::PairedPiece& piece =
            pieces[input.piece_begin + 2 * below + (first[below] == x ? 1 : 0)];
        const double to_right = piece.right - x;
        const double from_left = x - piece.left;
        terms[0] = piece.term[0];
        terms[1] = piece.term[1];
        degrees[0] = piece.c[0] + piece.a[0] * to_right + piece.b[0] * from_left;
        degrees[1] = piece.c[1] + piece.a[1] * to_right + piece.b[1] * from_left;
        active_counts[i] = piece.count;
    }
    return true;
}

bool Evaluation::fuzzify(std::span<const double> inputs, bool all_memberships) const noexcept {
    // Everything through local pointers: the stores below are to doubles and indices the
    // compiler cannot prove apart from the plan's own fields otherwise.
    const Plan::Input* plan_inputs = plan.inputs.data();
    const std::size_t input_count = plan.inputs.size();
    const CompiledFuzzification::View compiled = plan.fuzzification.view();
    const Term* const* terms = plan.input_terms.data();
    const std::size_t width = plan.max_terms_per_input;
    double* stored = workspace.variables_.data();
    double* memberships = workspace.memberships_.data();
    std::uint32_t* active_terms = workspace.active_terms_.data();
    double* active_degrees = workspace.active_degrees_.data();
    std::size_t* active_counts = workspace.active_counts_.data();
    for (std::size_t i = 0; i < input_count; ++i) {
        const Plan::Input& input = plan_inputs[i];
        double value = inputs[i];
        if (!(std::abs(value) <= std::numeric_limits<double>::max())) [[unlikely]] {
            if (std::isnan(value)) return false;
            value = value > 0 ? input.range.max : input.range.min;
        } else {
            // The range with lock_range, else +-infinity: no branch on the flag.
            value = std::min(std::max(value, input.clamp_min), input.clamp_max);
        }
        stored[i] = value;
        std::uint32_t* nonzero_terms = active_terms + i * width;
        double* nonzero_degrees = active_degrees + i * width;
        const CompiledFuzzification::Input& piecewise = compiled.inputs[i];
        std::size_t count = 0;
        if (piecewise.paired && !all_memberships) {  // the common case: two slots, no padding
            active_counts[i] = compiled.fuzzify(i, value, nonzero_terms, nonzero_degrees);
            continue;
        }
        const std::size_t term_count = input.term_end - input.term_begin;
        double* own = memberships + input.term_begin;
        if (piecewise.piecewise) {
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
        // The pair visit of the grid reads two slots (a paired input has written both already).
        if (count == 1) {
            nonzero_terms[1] = nonzero_terms[0];
            nonzero_degrees[1] = 0.0;
        }
        active_counts[i] = count;
    }
    return true;
}

void Evaluation::reset() const noexcept {
    if (plan.all_weighted) {
        double* weighted_sums = workspace.weighted_sums_.data();
        double* weight_sums = workspace.weight_sums_.data();
        const std::size_t n = plan.outputs.size();
        if (n == 1) {  // the common case as two stores, where the loop would be two memset calls
            weighted_sums[0] = 0.0;
            weight_sums[0] = 0.0;
        } else {
            std::fill(weighted_sums, weighted_sums + n, 0.0);
            std::fill(weight_sums, weight_sums + n, 0.0);
        }
        if (plan.chained) std::fill(workspace.term_activation_.begin(), workspace.term_activation_.end(), 0.0);
        return;
    }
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
    return consequent.is_constant ? consequent.constant : consequent.term->value(workspace.variables_);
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
        const Plan::Output& output = plan.outputs[consequent.output];
        // Octave's toolkit keeps a Sugeno weight below 0 (`1 - w` of a degree above 1) and
        // averages it like any other; 0 and NaN are nothing everywhere.
        if (!(degree > 0.0) && !(degree < 0.0 && output.weighted != nullptr && plan.semantics == Semantics::octave)) {
            continue;
        }
        if (output.weighted != nullptr) {
            if (output.deferred) {
                // z is computed by defuzzify(), once the outputs before this one have values.
                std::size_t& count = workspace.activated_counts_[consequent.output];
                workspace.activated_[output.activated_begin + count++] =
                    ActivatedTerm{consequent.term, degree, block.implication};
            } else {
                workspace.weighted_sums_[consequent.output] += degree * weighted_value(consequent, degree);
            }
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
// terms per variable. A variable with one has a second slot of degree 0 pointing at the same
// cell (written by fuzzify()), so every visit is the full 2^dimensions cells as straight-line
// code without a loop bound to test. A degree-0 cell adds exactly nothing: min(d, 0) = d * 0
// = 0 (degrees are finite and nonnegative), its activation is 0 and 0 * value = 0 for a
// finite value.
constexpr std::size_t kMaxPairDepth = 6;
struct PairLevel {
    std::array<std::size_t, 2> offset;
    std::array<double, 2> degree;
};

// Every combination of the terms of `Depth` pair levels as (cell offset, degree), in the
// order nested loops would visit them.
template <std::size_t Depth, class Conjunction>
inline void expand_pairs(const PairLevel* levels, Conjunction conjunction, std::size_t* cells,
                         double* degrees) noexcept {
    cells[0] = levels[0].offset[0];
    cells[1] = levels[0].offset[1];
    degrees[0] = levels[0].degree[0];
    degrees[1] = levels[0].degree[1];
    std::size_t size = 2;
    for (std::size_t k = 1; k < Depth; ++k) {
        for (std::size_t p = size; p-- > 0;) {  // from the back: in place
            const std::size_t cell = cells[p];
            const double degree = degrees[p];
            cells[2 * p] = cell + levels[k].offset[0];
            cells[2 * p + 1] = cell + levels[k].offset[1];
            degrees[2 * p] = conjunction(degree, levels[k].degree[0]);
            degrees[2 * p + 1] = conjunction(degree, levels[k].degree[1]);
        }
        size *= 2;
    }
}

// The cells of `Depth` pair levels: the first half and the second half of the levels are
// expanded separately (2^(Depth/2) combinations each), then every cell is one addition of
// offsets and one conjunction of the two halves' degrees. Both t-norms used here are
// associative, so the degree is that of the rule's conjunction (bitwise for Minimum, to
// rounding for the product).
template <std::size_t Depth, class Conjunction, class Leaf>
inline void pair_grid(const PairLevel* levels, Conjunction conjunction, Leaf& leaf) noexcept {
    constexpr std::size_t kOuter = Depth / 2;
    constexpr std::size_t kInner = Depth - kOuter;
    std::array<std::size_t, std::size_t{1} << kInner> inner_cells;
    std::array<double, std::size_t{1} << kInner> inner_degrees;
    expand_pairs<kInner>(levels + kOuter, conjunction, inner_cells.data(), inner_degrees.data());
    if constexpr (kOuter == 0) {
        for (std::size_t j = 0; j < inner_cells.size(); ++j) leaf(inner_cells[j], inner_degrees[j]);
    } else {
        std::array<std::size_t, std::size_t{1} << kOuter> outer_cells;
        std::array<double, std::size_t{1} << kOuter> outer_degrees;
        expand_pairs<kOuter>(levels, conjunction, outer_cells.data(), outer_degrees.data());
        for (std::size_t i = 0; i < outer_cells.size(); ++i) {
            for (std::size_t j = 0; j < inner_cells.size(); ++j) {
                leaf(outer_cells[i] + inner_cells[j], conjunction(outer_degrees[i], inner_degrees[j]));
            }
        }
    }
}

// Visits the cells of at most kMaxPairDepth pair levels with straight-line code.
template <class Conjunction, class Leaf>
void pair_visit(const PairLevel* pairs, std::size_t dimensions, Conjunction conjunction, Leaf& leaf) noexcept {
    switch (dimensions) {
        case 1: pair_grid<1>(pairs, conjunction, leaf); break;
        case 2: pair_grid<2>(pairs, conjunction, leaf); break;
        case 3: pair_grid<3>(pairs, conjunction, leaf); break;
        case 4: pair_grid<4>(pairs, conjunction, leaf); break;
        case 5: pair_grid<5>(pairs, conjunction, leaf); break;
        case 6: pair_grid<6>(pairs, conjunction, leaf); break;
        default: break;  // not called with other depths
    }
}

template <class Conjunction>
inline constexpr bool kZeroAnnihilates = false;  // not known for an arbitrary t-norm's code
template <>
inline constexpr bool kZeroAnnihilates<MinimumOp> = true;
template <>
inline constexpr bool kZeroAnnihilates<ProductOp> = true;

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
    const std::uint32_t* variables = grid.variables.data();
    // A Sugeno grid's cells are two doubles each: its offsets count doubles of cell_sums.
    const std::uint32_t* strides = grid.sugeno_output >= 0 ? grid.sum_strides.data() : grid.strides.data();
    const std::size_t* counts = workspace.active_counts_.data();
    const std::uint32_t* terms = workspace.active_terms_.data();
    const double* degrees = workspace.active_degrees_.data();
    // The levels live on the stack (dimensions <= kMaxGridVariables), so that nothing the
    // visit writes can alias what it reads; only the first `dimensions` are set.
    std::array<PairLevel, kMaxPairDepth> pairs;
    bool paired = kZeroAnnihilates<Conjunction> && dimensions <= kMaxPairDepth;
    if (paired) {
        for (std::size_t k = 0; k < dimensions; ++k) {
            const std::size_t v = variables[k];
            const std::size_t count = counts[v];
            if (count == 0) return;  // some input has no nonzero term: no rule of the block fires
            paired = paired && count <= 2;
            // Slot 1 is a degree-0 copy of slot 0 when count == 1 (fuzzify() writes it).
            const std::uint32_t* t = terms + v * width;
            const double* d = degrees + v * width;
            pairs[k] = PairLevel{{t[0] * std::size_t{strides[k]}, t[1] * std::size_t{strides[k]}}, {d[0], d[1]}};
        }
    }
    std::array<Level, kMaxGridVariables> levels;
    if (!paired) {
        for (std::size_t k = 0; k < dimensions; ++k) {
            const std::size_t v = variables[k];
            const std::size_t count = counts[v];
            if (count == 0) return;
            levels[k] = Level{terms + v * width, degrees + v * width, count, strides[k]};
        }
    }
    const auto visit = [&](auto& leaf) {
        if (paired) {
            pair_visit(pairs.data(), dimensions, conjunction, leaf);
        } else if (!expand_visit(levels.data(), dimensions, conjunction, leaf)) {
            odometer_visit(levels.data(), dimensions, conjunction, leaf);
        }
    };
    if (grid.sugeno_output >= 0) {
        const double* cell_sums = grid.cell_sums.data();
        double weighted_sum = 0.0;
        double weight_sum = 0.0;
        auto leaf = [&](std::size_t cell, double degree) {
            // The activation is weight * degree; both are 0 for an empty cell. The pair of
            // products is independent, so the compiler may do it as one vector operation.
            const double* sums = cell_sums + cell;  // offsets count doubles here (sum_strides)
            weighted_sum += degree * sums[0];
            weight_sum += degree * sums[1];
        };
        visit(leaf);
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
    visit(leaf);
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
    switch (block.grid->conjunction) {
        case Plan::GridConjunction::minimum: run_grid(block, MinimumOp{}); break;
        case Plan::GridConjunction::product: run_grid(block, ProductOp{}); break;
        case Plan::GridConjunction::other: run_grid(block, AnyTNorm{block.conjunction}); break;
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

double Evaluation::octave_centroid(const Plan::Output& output, std::span<const ActivatedTerm> terms) const noexcept {
    // Centroid::defuzzify's sums without its "area > 0" test: Octave's centroid is
    // trapz(x, x .* y) / trapz(x, y) even when implied values below 0 (an einstein_product of
    // a degree above 1) make the area negative; 0/0 is NaN there as here.
    // The aggregation as the toolkit's: 'max' is Octave's max over the rules' columns, which
    // include a 0 only for a rule that gave this output nothing (FuzzyOutput folds from 0, so
    // it differs where every rule fired and every implied value is below 0); the other
    // s-norms fold from 0 in rule order, as FuzzyOutput does.
    const IntegralDefuzzifier& centroid = *output.octave_centroid;
    const bool maximum = output.aggregation == SNorm::maximum();
    const bool zero_column = terms.size() < plan.rules.size();
    const FuzzyOutput set{terms, output.aggregation};
    const auto membership = [&](double x) {
        if (!maximum || zero_column) return set.membership(x);
        double y = terms[0].membership(x);
        for (std::size_t k = 1; k < terms.size(); ++k) y = std::max(y, terms[k].membership(x));
        return y;
    };
    double area = 0.0;
    double moment = 0.0;
    for (int i = 0; i < centroid.samples(); ++i) {
        const double x = centroid.sample_x(i, output.range.min, output.range.max);
        const double y = centroid.sample_weight(i) * membership(x);
        area += y;
        moment += y * x;
    }
    return moment / area;
}

// Defined before its callers so that it is inlined: it runs once per output and evaluation.
inline double Evaluation::settle(const Plan::Output& output, std::size_t o, double value) const noexcept {
    if (output.lock_previous && std::isfinite(value)) workspace.previous_[o] = value;
    // From here on this evaluation's Function consequents read this value for output o.
    if (plan.reads_outputs) workspace.variables_[plan.inputs.size() + o] = value;
    return value;
}

double Evaluation::deferred_weighted_sum(std::size_t o) const noexcept {
    const Plan::Output& output = plan.outputs[o];
    const ActivatedTerm* segment = workspace.activated_.data() + output.activated_begin;
    double sum = 0.0;
    // In firing order, as fire() sums the other weighted outputs.
    for (std::size_t k = 0; k < workspace.activated_counts_[o]; ++k) {
        sum += segment[k].degree * segment[k].term->value(workspace.variables_);
    }
    return sum;
}

void Evaluation::merged_sums(std::size_t o, double& weighted_sum, double& weight_sum,
                             std::size_t& rows) const noexcept {
    const Plan::Output& output = plan.outputs[o];
    const ActivatedTerm* segment = workspace.activated_.data() + output.activated_begin;
    const std::size_t count = workspace.activated_counts_[o];
    std::pair<double, double>* pairs = workspace.merge_pairs_.data() + output.activated_begin;
    rows = 0;
    for (std::size_t k = 0; k < count; ++k) {
        const double degree = segment[k].degree;
        const double z = output.tsukamoto ? segment[k].term->tsukamoto(degree, output.range.min, output.range.max)
                                          : segment[k].term->value(workspace.variables_);
        if (std::isnan(z)) {  // no order to sort by, and the result is NaN anyway
            weighted_sum = z;
            return;
        }
        pairs[k] = {z, degree};
    }
    // As the toolkit's aggregate_output_sugeno: sorted by z (stable for equal z), runs of
    // equal z folded from the left with the s-norm, then summed in ascending z.
    std::stable_sort(pairs, pairs + count,
                     [](const std::pair<double, double>& a, const std::pair<double, double>& b) { return a.first < b.first; });
    weighted_sum = 0.0;
    weight_sum = 0.0;
    // The toolkit also sorts in a (z 0, w 0) row for each rule that gave this output nothing
    // (not fired, or a 0 consequent index); it merges into a run at z = 0, where max(w, 0)
    // drops a negative w and bounded_sum(w, 0) clips a w above 1 (s(w, 0) = w otherwise).
    const bool phantom = plan.semantics == Semantics::octave && count < plan.rules.size();
    const Norm::Function merge = output.merge;
    // The merged pairs are written from the back; `write` never falls below the run being
    // read, so nothing unread is overwritten.
    std::size_t write = count;
    fold_equal_values(
        count, [pairs](std::size_t k) { return pairs[k].first; }, [pairs](std::size_t k) { return pairs[k].second; },
        merge, [pairs, &write, phantom, merge](std::size_t, std::size_t end, double weight) {
            const double z = pairs[end - 1].first;
            pairs[--write] = {z, phantom && z == 0.0 ? merge(weight, 0.0) : weight};
        });
    for (std::size_t k = write; k < count; ++k) {
        // The toolkit's remove_null_rows: a merged weight of 0 is no row.
        if (pairs[k].second == 0.0) continue;
        weighted_sum += pairs[k].first * pairs[k].second;
        weight_sum += pairs[k].second;
        ++rows;
    }
}

bool Evaluation::exact_defuzzify(const Plan::Output& output, double& value) const noexcept {
    const std::size_t terms = output.term_end - output.term_begin;
    if (output.clip_envelope >= 0) {
        double u = 0.0;
        if (!detail::clip_envelope_centroid(plan.clip_envelopes[static_cast<std::size_t>(output.clip_envelope)],
                                            std::span<const double>(workspace.term_degrees_).subspan(output.term_begin, terms),
                                            u)) {
            return false;
        }
        value = output.range.min + u;
        return true;
    }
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
        double weighted_sum = output.deferred && output.merge == nullptr ? deferred_weighted_sum(o)
                                                                         : workspace.weighted_sums_[o];
        double weight_sum = workspace.weight_sums_[o];
        std::size_t rows = 0;
        if (output.merge != nullptr) merged_sums(o, weighted_sum, weight_sum, rows);
        if (plan.semantics == Semantics::octave) [[unlikely]] {
            // Octave's wtaver and wtsum of the rows left (negative weights too); with none left
            // evalfis fails: NaN.
            const bool any = output.merge != nullptr ? rows > 0 : weight_sum != 0.0;
            const bool sum = output.combine == Plan::WeightedCombine::sum;
            return any ? settle(output, o, sum ? weighted_sum : weighted_sum / weight_sum) : fallback(o);
        }
        // WeightedAverage / WeightedSum::combine() without the virtual call.
        switch (output.combine) {
            case Plan::WeightedCombine::average: value = weight_sum > 0.0 ? weighted_sum / weight_sum : value; break;
            case Plan::WeightedCombine::sum: value = weight_sum > 0.0 ? weighted_sum : value; break;
            case Plan::WeightedCombine::other: value = output.weighted->combine(weighted_sum, weight_sum); break;
        }
    } else if (output.octave_centroid != nullptr) [[unlikely]] {
        const std::span<const ActivatedTerm> terms = activated(o);
        if (!terms.empty()) value = octave_centroid(output, terms);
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
    return settle(output, o, value);
}

double Evaluation::fallback(std::size_t o) const noexcept {
    const Plan::Output& output = plan.outputs[o];
    double value = output.default_value;
    if (output.lock_previous && !std::isnan(workspace.previous_[o])) value = workspace.previous_[o];
    // As fuzzylite, lock-range bounds whatever value the output takes, the default included.
    if (output.lock_range) value = std::clamp(value, output.range.min, output.range.max);
    return settle(output, o, value);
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
    if (plan.sole_sugeno_grid) {
        // The same steps as below for one output and one grid block, without the loops.
        if (!evaluation.fuzzify_paired(inputs)) {
            evaluation.write_defaults(outputs);
            return;
        }
        workspace.weighted_sums_[0] = 0.0;
        workspace.weight_sums_[0] = 0.0;
        const Plan::Block& block = plan.blocks[0];
        switch (block.grid->conjunction) {
            case Plan::GridConjunction::minimum: evaluation.run_grid(block, MinimumOp{}); break;
            case Plan::GridConjunction::product: evaluation.run_grid(block, ProductOp{}); break;
            case Plan::GridConjunction::other: evaluation.run_grid(block, AnyTNorm{block.conjunction}); break;
        }
        const Plan::Output& output = plan.outputs[0];
        if (output.combine == Plan::WeightedCombine::average && !output.lock_range && !output.lock_previous) {
            // defuzzify(0) for the plain WeightedAverage output.
            const double weight_sum = workspace.weight_sums_[0];
            const double value = weight_sum > 0.0 ? workspace.weighted_sums_[0] / weight_sum
                                                  : std::numeric_limits<double>::quiet_NaN();
            outputs[0] = std::isnan(value) ? output.default_value : value;
        } else {
            outputs[0] = evaluation.defuzzify(0);
        }
        return;
    }
    if (plan.semantics == Semantics::fuzzylite) {  // resolved at compile time: one branch per call
        evaluation.run_fuzzylite(inputs, outputs);
        return;
    }
    const bool fuzzified = plan.all_paired ? evaluation.fuzzify_paired(inputs)
                                           : evaluation.fuzzify(inputs, plan.needs_all_memberships);
    if (!fuzzified) {
        evaluation.write_defaults(outputs);
        return;
    }
    evaluation.reset();
    for (const Plan::Block& block : plan.blocks) evaluation.run_block(block);
    for (std::size_t o = 0; o < plan.outputs.size(); ++o) outputs[o] = evaluation.defuzzify(o);
}

}  // namespace fuzzy
