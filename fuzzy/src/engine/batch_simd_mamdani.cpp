// The SIMD batch of a piecewise-linear Mamdani engine (engine/batch_simd_mamdani.hpp).
// Highway compiles this file once per instruction set (foreach_target.h re-includes it) and
// picks one at run time.

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "engine/batch_simd_mamdani.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h

#include <hwy/highway.h>

#include <array>
#include <cstddef>
#include <limits>
#include <utility>

#include "defuzzifier/clip_envelope.hpp"
#include "engine/batch_simd_mamdani.hpp"
#include "engine/simd_paired_fuzzify-inl.hpp"

HWY_BEFORE_NAMESPACE();
namespace fuzzy::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// The envelope kernel's arithmetic on vectors of rows.
struct VectorOps {
    using V = hn::Vec<D>;
    using M = hn::Mask<D>;
    static V set(double x) { return hn::Set(D(), x); }
    static V add(V a, V b) { return hn::Add(a, b); }
    static V sub(V a, V b) { return hn::Sub(a, b); }
    static V mul(V a, V b) { return hn::Mul(a, b); }
    static V div(V a, V b) { return hn::Div(a, b); }
    static M lt(V a, V b) { return hn::Lt(a, b); }
    static M both(M a, M b) { return hn::And(a, b); }
    static V select(M m, V a, V b) { return hn::IfThenElse(m, a, b); }
};

#include "defuzzifier/clip_envelope_kernel.inc"

using Kernel = ClipEnvelopeKernel<VectorOps>;

// Rows of `count` outputs from one vector per output, row-major.
HWY_INLINE void store_rows(const V* columns, std::size_t count, double* HWY_RESTRICT out) {
    const D d;
    switch (count) {
        case 1: hn::StoreU(columns[0], d, out); return;
        case 2: hn::StoreInterleaved2(columns[0], columns[1], d, out); return;
        case 3: hn::StoreInterleaved3(columns[0], columns[1], columns[2], d, out); return;
        case 4: hn::StoreInterleaved4(columns[0], columns[1], columns[2], columns[3], d, out); return;
        default: break;
    }
    HWY_ALIGN double lane_values[HWY_MAX_BYTES / sizeof(double)];
    for (std::size_t o = 0; o < count; ++o) {
        hn::Store(columns[o], d, lane_values);
        for (std::size_t lane = 0; lane < hn::Lanes(d); ++lane) out[lane * count + o] = lane_values[lane];
    }
}

SimdRowsDone MamdaniRows(const SimdMamdani& engine, const double* HWY_RESTRICT inputs, double* HWY_RESTRICT outputs,
                         std::size_t rows, std::uint8_t* HWY_RESTRICT flags) {
    const D d;
    const std::size_t lanes = hn::Lanes(d);
    const std::size_t width = engine.paired.input_count;
    const std::size_t output_count = engine.outputs.size();
    const V zero = hn::Zero(d);
    const V infinity = hn::Set(d, std::numeric_limits<double>::infinity());
    std::array<V, SimdMamdani::kMaxInputs> degree0, degree1, term0, term1;
    std::array<V, SimdMamdani::kMaxSlots> membership;
    std::array<V, SimdMamdani::kMaxOutputTerms> degrees;
    std::array<V, SimdMamdani::kMaxStack> stack;
    std::array<V, SimdMamdani::kMaxOutputTerms> values;  // one per output
    std::size_t r = 0;
    std::size_t flagged = 0;
    for (; r + lanes <= rows; r += lanes) {
        const RowBlock block(inputs + r * width, width);
        for (std::size_t i = 0; i < width; ++i) {
            const SimdPairedInputs::Input& input = engine.paired.inputs[i];
            const Fuzzified f = fuzzify(engine.paired, input, block.column(i));
            degree0[i] = f.degree0;
            degree1[i] = f.degree1;
            term0[i] = lookup(d, engine.paired.term0.data() + input.piece_begin, input.piece_count, f.piece);
            term1[i] = lookup(d, engine.paired.term1.data() + input.piece_begin, input.piece_count, f.piece);
        }
        for (std::size_t s = 0; s < engine.slots.size(); ++s) {
            const SimdMamdani::Slot& slot = engine.slots[s];
            const V term = hn::Set(d, slot.term);
            membership[s] = hn::IfThenElse(hn::Eq(term0[slot.input], term), degree0[slot.input],
                                           hn::IfThenElseZero(hn::Eq(term1[slot.input], term), degree1[slot.input]));
        }
        for (std::size_t t = 0; t < engine.output_terms; ++t) degrees[t] = zero;
        for (const SimdMamdani::Rule& rule : engine.rules) {
            std::size_t top = 0;
            for (std::uint32_t c = rule.code_begin; c < rule.code_end; ++c) {
                const SimdMamdani::Instruction& instruction = engine.code[c];
                switch (instruction.op) {
                    case SimdMamdani::Op::load: stack[top++] = membership[instruction.slot]; break;
                    case SimdMamdani::Op::conjunction:
                        --top;
                        stack[top - 1] = Kernel::min(stack[top - 1], stack[top]);
                        break;
                    case SimdMamdani::Op::disjunction:
                        --top;
                        stack[top - 1] = Kernel::max(stack[top - 1], stack[top]);
                        break;
                }
            }
            const V activation = hn::Mul(hn::Set(d, rule.weight), stack[0]);
            for (std::uint32_t k = rule.consequent_begin; k < rule.consequent_end; ++k) {
                V& degree = degrees[engine.consequents[k]];
                degree = Kernel::max(degree, activation);  // fire(): only above the degree so far
            }
        }
        // An infinite degree is no clip level: evaluate() samples that row.
        auto redo = block.nan_lanes;
        for (std::size_t t = 0; t < engine.output_terms; ++t) redo = hn::Or(redo, hn::Eq(degrees[t], infinity));
        for (std::size_t o = 0; o < output_count; ++o) {
            const SimdMamdani::Output& output = engine.outputs[o];
            const V u = Kernel::centroid(output.envelope, degrees.data() + output.term_begin);
            const V raw = hn::Add(hn::Set(d, output.range_min), u);
            V value = raw;
            if (output.lock_range) {  // std::clamp
                const V lo = hn::Set(d, output.range_min);
                const V hi = hn::Set(d, output.range_max);
                value = hn::IfThenElse(hn::Lt(value, lo), lo, hn::IfThenElse(hn::Lt(hi, value), hi, value));
            }
            values[o] = hn::IfThenElse(hn::IsNaN(raw), hn::Set(d, output.fallback), value);
        }
        store_rows(values.data(), output_count, outputs + r * output_count);
        flagged += flag_rows(redo, flags + r);
    }
    return SimdRowsDone{r, flagged};
}

}  // namespace fuzzy::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace fuzzy::detail {

HWY_EXPORT(MamdaniRows);

SimdRowsDone simd_mamdani_rows(const SimdMamdani& engine, const double* inputs, double* outputs, std::size_t rows,
                               std::uint8_t* flags) noexcept {
    return HWY_DYNAMIC_DISPATCH(MamdaniRows)(engine, inputs, outputs, rows, flags);
}

}  // namespace fuzzy::detail
#endif
