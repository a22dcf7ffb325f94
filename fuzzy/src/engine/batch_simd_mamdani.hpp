#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "defuzzifier/clip_envelope.hpp"
#include "engine/plan.hpp"
#include "engine/simd_paired_inputs.hpp"

namespace fuzzy::detail {

/// A piecewise-linear Mamdani engine laid out for evaluating several rows at once, one row per
/// vector lane (the 3-rule track-keeping base, and any base of this form): paired inputs;
/// rules of `and` / `or` over unhedged input terms, under Minimum and Maximum; unhedged
/// consequents on outputs merged by Maximum and defuzzified by the exact Centroid through a
/// clipped envelope (defuzzifier/clip_envelope.hpp), with no lock_previous. Every step is
/// evaluate()'s, operation for operation, so the results are bitwise equal:
///  - fuzzification from `paired`, a term's membership the degree of the piece entry that
///    names it, else 0 (what the membership slots and the grid visit see);
///  - each rule's antecedent by its own instruction sequence, min and max being exact in any
///    order; activation = weight * antecedent; a term's degree the largest activation;
///  - the centroid by the same template as evaluate() (clip_envelope_kernel.inc).
/// Built once, by compile_plan() (Plan::simd_mamdani); self-contained.
struct SimdMamdani {
    static constexpr std::size_t kMaxSlots = 64;        // input terms
    static constexpr std::size_t kMaxOutputTerms = 64;
    static constexpr std::size_t kMaxInputs = 16;
    static constexpr std::size_t kMaxStack = 16;

    SimdPairedInputs paired;
    struct Slot {
        std::uint32_t input;
        double term;  // its index among the input's terms, as the paired tables store it
    };
    std::vector<Slot> slots;  // the plan's membership slots
    enum class Op : std::uint8_t { load, conjunction, disjunction };
    struct Instruction {
        Op op;
        std::uint32_t slot;
    };
    struct Rule {
        std::uint32_t code_begin, code_end;
        std::uint32_t consequent_begin, consequent_end;  // into consequents: output term slots
        double weight;
    };
    std::vector<Instruction> code;
    std::vector<Rule> rules;
    std::vector<std::uint32_t> consequents;
    struct Output {
        std::uint32_t term_begin;  // into the output term slots
        double range_min, range_max;
        bool lock_range;
        double fallback;  // the default, clamped under lock_range as evaluate() does
        ClipEnvelope envelope;
    };
    std::vector<Output> outputs;
    std::size_t output_terms = 0;
};

/// The vector tables of a compiled plan when it is such an engine, else null.
std::shared_ptr<const SimdMamdani> make_simd_mamdani(const Engine::Plan& plan);

/// Evaluates rows (row-major, input_count values each) into outputs (row-major, one per
/// output), as many as fill whole vectors, with the widest instructions the CPU has. Rows with
/// a NaN input or an infinite degree get an unspecified output and their flag set in `flags`
/// (zeroed by the caller), for the caller to evaluate the usual way.
SimdRowsDone simd_mamdani_rows(const SimdMamdani& engine, const double* inputs, double* outputs, std::size_t rows,
                               std::uint8_t* flags) noexcept;

}  // namespace fuzzy::detail
