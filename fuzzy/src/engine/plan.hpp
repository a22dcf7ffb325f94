#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "defuzzifier/clip_envelope.hpp"
#include "defuzzifier/piecewise_linear.hpp"
#include "engine/fuzzification.hpp"
#include "fuzzy/defuzzifier/integral.hpp"
#include "fuzzy/engine.hpp"

namespace fuzzy {

namespace detail {
struct SimdSugenoGrid;  // engine/batch_simd.hpp
struct SimdMamdani;     // engine/batch_simd_mamdani.hpp
}

/// The compiled form of an engine: flat arrays indexed by position, so that evaluation does no
/// name lookups, follows no maps and allocates nothing. Built once by the Engine constructor.
struct Engine::Plan {
    struct Input {
        Range range;
        bool lock_range = false;
        // Finite inputs are clamped to [clamp_min, clamp_max]: the range with lock_range,
        // else +-infinity.
        double clamp_min = -std::numeric_limits<double>::infinity();
        double clamp_max = std::numeric_limits<double>::infinity();
        std::size_t term_begin = 0, term_end = 0;  // into input_terms / memberships
    };
    enum class WeightedCombine : std::uint8_t { average, sum, other };
    enum class FuzzyliteIntegral : std::uint8_t {
        centroid, bisector, smallest_of_maximum, mean_of_maximum, largest_of_maximum
    };
    struct Output {
        Range range;
        bool lock_range = false;
        bool lock_previous = false;
        double default_value = 0.0;
        SNorm aggregation = SNorm::maximum();
        const Defuzzifier* defuzzifier = nullptr;
        /// Octave semantics, a sampled Centroid: trapz(x, x y) / trapz(x, y) whatever the sign
        /// of the area (degrees above 1 make implied values negative), as the toolkit divides.
        const IntegralDefuzzifier* octave_centroid = nullptr;
        const WeightedDefuzzifier* weighted = nullptr;  // non-null for Sugeno outputs
        WeightedCombine combine = WeightedCombine::other;  // how `weighted` combines the sums
        bool tsukamoto = false;  // weighted, with z = term->tsukamoto(degree, range)
        // Weighted, with a term whose value reads outputs (a Function): its z can only be
        // computed when this output is defuzzified, after the outputs declared before it. Its
        // fired (term, degree) pairs go to its activated segment, and no fast path serves it.
        bool deferred = false;
        // Weighted with WeightedDefuzzifier::merge() (Octave's Sugeno aggregation): deferred
        // too, and at defuzzification equal z are merged with this s-norm.
        Norm::Function merge = nullptr;
        std::size_t term_begin = 0, term_end = 0;       // into output_terms / term_degrees
        // Maximum aggregation with one implication operator: rules that imply the same term
        // can be merged by their highest degree, since every t-norm is monotone.
        bool merge_by_max = false;
        Norm::Function implication = nullptr;  // when merge_by_max
        std::size_t activated_begin = 0;       // segment of Workspace::activated_
        // A sampled Centroid over Minimum implication and Maximum aggregation: every term's
        // membership at the N sample points, computed once by the term itself, so the
        // per-evaluation loop reads a table instead of calling the term N times (bitwise the
        // same sums). sample_count 0: no table.
        std::size_t sample_begin = 0;  // into sample_table, term-major
        int sample_count = 0;
        // An exact Centroid or Bisector over piecewise-linear terms, merged by max with
        // Minimum (clip) or AlgebraicProduct implication: every term's shape over the range
        // is in exact_corners, computed once, and evaluation integrates the merged degrees
        // without calling the terms or the defuzzifier (defuzzifier/piecewise_linear.hpp).
        bool exact = false;
        detail::ExactKind exact_kind = detail::ExactKind::centroid;
        bool exact_clip = true;
        // An exact Centroid under Minimum implication whose terms overlap at most
        // ClipEnvelope::kMaxLines deep: integrated by Plan::clip_envelopes[clip_envelope], the
        // fixed sequence that the vector batch runs too (-1: the merging integration).
        std::int32_t clip_envelope = -1;
        // Fuzzylite semantics: which of fuzzylite's integral algorithms, at what resolution
        // (an exact one samples kDefaultResolution midpoints, as our FLL export writes it).
        FuzzyliteIntegral fuzzylite_integral = FuzzyliteIntegral::centroid;
        int fuzzylite_resolution = 0;
    };
    // load_output reads the degree of an output term implied so far (chained engines).
    enum class Op : std::uint8_t { load, load_output, conjunction, disjunction };
    struct Instruction {
        Op op = Op::load;
        std::uint32_t slot = 0;  // membership slot (load) or output term slot (load_output)
        std::uint32_t hedge_begin = 0, hedge_end = 0;
    };
    struct Consequent {
        std::uint32_t output = 0;
        std::uint32_t term_slot = 0;  // index into output_terms
        const Term* term = nullptr;
        bool is_constant = false;  // Sugeno Constant: value known at compile time
        double constant = 0.0;
        std::uint32_t hedge_begin = 0, hedge_end = 0;
    };
    struct CompiledRule {
        std::uint32_t code_begin = 0, code_end = 0;
        std::uint32_t consequent_begin = 0, consequent_end = 0;
        double weight = 1.0;
        // The common Takagi-Sugeno rule -- one unhedged Constant consequent -- is fired inline:
        // simple_output is its output (or -1) and simple_value its constant.
        std::int32_t simple_output = -1;
        double simple_value = 0.0;
    };
    /// A block whose rules are all plain conjunctions over the same inputs, indexed by the
    /// tuple of their terms. Only rules whose every term has a nonzero degree can fire (a
    /// t-norm with a zero argument is zero), so evaluation visits the product of the nonzero
    /// terms instead of every rule: at most 2^4 = 16 of the 210 MVFF cells.
    enum class GridConjunction : std::uint8_t { minimum, product, other };
    struct Grid {
        std::vector<std::uint32_t> variables;  // input indices, in tuple order
        std::vector<std::uint32_t> strides;    // cell = sum(term * stride)
        std::vector<std::uint32_t> cell_begin; // CSR offsets, size cells + 1
        std::vector<std::uint32_t> cell_rules; // rule indices
        // The common MVFF case: every rule a one-Constant Sugeno rule for the same output, at
        // most one rule per cell. Then a visit needs only the cell's weight (0 = no rule) and
        // weight * constant, and the sums stay in registers.
        std::int32_t sugeno_output = -1;
        std::vector<double> cell_sums;  // per cell: weight * constant, then weight
        std::vector<std::uint32_t> sum_strides;  // 2 * strides: offsets into cell_sums
        // The block's conjunction, resolved once (the grid visit inlines the first two).
        GridConjunction conjunction = GridConjunction::other;
    };
    struct Block {
        Norm::Function conjunction = nullptr;
        Norm::Function disjunction = nullptr;
        Norm::Function implication = nullptr;
        std::uint32_t rule_begin = 0, rule_end = 0;
        std::optional<Grid> grid;
        Activation activation;
        // The general path (Evaluation::run_general): any activation method but General, or
        // a chained engine. The grid and the inline Sugeno sums are only valid otherwise.
        bool general = false;
    };

    /// Octave semantics: every block general (rule order), nothing merged by max, Sugeno
    /// weights below 0 kept (Evaluation::fire, merged_sums). Fuzzylite semantics: evaluate()
    /// runs Evaluation::run_fuzzylite() and no fast path is
    /// built (norms and hedges are fuzzylite's, every block general, nothing merged by max).
    Semantics semantics = Semantics::own;
    std::vector<Input> inputs;
    std::vector<const Term*> input_terms;
    std::vector<Output> outputs;
    std::vector<const Term*> output_terms;
    /// Octave semantics: the terms with the toolkit's arithmetic (engine/octave_terms.hpp) that
    /// input_terms and output_terms point to in place of the variables' own.
    std::vector<std::shared_ptr<const Term>> octave_terms;
    std::vector<Instruction> code;
    std::vector<Hedge::Function> hedges;
    std::vector<Consequent> consequents;
    std::vector<CompiledRule> rules;
    std::vector<Block> blocks;
    std::vector<double> sample_table;
    /// Output term slot t's shape over its output's range is exact_corners[exact_shape_begin[t],
    /// exact_shape_begin[t + 1]) (empty for the terms of outputs that are not exact).
    std::vector<detail::Corner> exact_corners;
    std::vector<std::uint32_t> exact_shape_begin;
    std::vector<detail::ClipEnvelope> clip_envelopes;
    std::size_t max_stack = 1;
    std::size_t activated_capacity = 0;
    std::size_t max_terms_per_input = 2;  // at least 2: the pair visit reads two slots
    std::size_t max_block_rules = 0;
    // Some antecedent tests an output: every fired consequent records its term's degree.
    bool chained = false;
    // An evaluation may depend on the previous one through the workspace: some output is
    // lock-previous, or some Function consequent reads an output not defuzzified before its
    // own (itself or a later one), which still holds the previous evaluation's value.
    bool stateful = false;
    // Some Function term reads outputs: each output's value is stored in the workspace as it
    // is defuzzified (Workspace::variables_).
    bool reads_outputs = false;
    bool merges = false;  // some output has `merge`: workspaces get a (z, w) buffer
    bool all_weighted = false;   // every output is weighted and not deferred: reset() clears only the sums
    /// Piecewise-linear inputs fuzzified from precomputed breakpoints (engine/fuzzification.hpp).
    CompiledFuzzification fuzzification;
    /// Some block runs the flat rule loop, which reads every membership slot; when all blocks
    /// are grids, evaluation fills only the nonzero-term lists.
    bool needs_all_memberships = true;
    /// No block needs the membership slots and every input is piecewise with at most two
    /// nonzero terms per piece: evaluate() runs Evaluation::fuzzify_paired().
    bool all_paired = false;
    /// all_paired, one weighted output, one block and that a Sugeno grid (the MVFF bases):
    /// evaluate() skips the loops over blocks and outputs.
    bool sole_sugeno_grid = false;
    /// The tables of evaluate_batch()'s vector path when the plan has one (a sole Sugeno
    /// grid), built once here rather than per call (a cube per cell is some 27 KB to fill).
    std::shared_ptr<const detail::SimdSugenoGrid> simd_grid;
    /// The same for a piecewise-linear Mamdani engine whose outputs take the clipped envelope.
    std::shared_ptr<const detail::SimdMamdani> simd_mamdani;
};

/// Grids have at most this many variables (their odometer state lives on the stack); blocks
/// over more inputs run the flat loop.
inline constexpr std::size_t kMaxGridVariables = 16;

/// Builds the plan; the rule blocks must already be parsed and validated.
[[nodiscard]] Engine::Plan compile_plan(const EngineDefinition& definition,
                                        const std::vector<RuleBlock>& blocks);

}  // namespace fuzzy
