// Per-target code shared by the vector batches (engine/batch_simd.cpp, the Sugeno grid, and
// engine/batch_simd_mamdani.cpp): reading a block of rows as columns and fuzzifying paired
// inputs from SimdPairedInputs, one row per lane. Highway's "-inl" convention: included by a
// file that foreach_target.h compiles once per instruction set, so the guard toggles with
// HWY_TARGET_TOGGLE instead of keeping it out.

#if defined(FUZZY_SIMD_PAIRED_FUZZIFY_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef FUZZY_SIMD_PAIRED_FUZZIFY_INL_H_
#undef FUZZY_SIMD_PAIRED_FUZZIFY_INL_H_
#else
#define FUZZY_SIMD_PAIRED_FUZZIFY_INL_H_
#endif

#include <hwy/highway.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "engine/simd_paired_inputs.hpp"

HWY_BEFORE_NAMESPACE();
namespace fuzzy::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using D = hn::ScalableTag<double>;
using DI = hn::RebindToSigned<D>;
using V = hn::Vec<D>;
using VI = hn::Vec<DI>;

// table[index] per lane, for a table of `size` entries padded with zeros to a multiple of
// kPieceTable: in-register permutes when it fits two AVX-512 vectors, else a gather (on AVX2
// a table of at most 4 entries, an input with one breakpoint, is too rare to matter).
template <class DT, class T>
HWY_INLINE hn::Vec<DT> lookup(DT dt, const T* HWY_RESTRICT table, [[maybe_unused]] std::size_t size, VI index) {
#if HWY_TARGET == HWY_AVX3 || HWY_TARGET == HWY_AVX3_DL
    static_assert(SimdPairedInputs::kPieceTable == 16);
    if (size <= 16) {  // vpermt2pd / vpermt2q: 16 entries from two registers
        const auto low = hn::LoadU(dt, table);
        const auto high = hn::LoadU(dt, table + 8);
        if constexpr (sizeof(T) == 8 && hwy::IsFloat<T>()) {
            return hn::Vec<DT>{_mm512_permutex2var_pd(low.raw, index.raw, high.raw)};
        } else {
            return hn::Vec<DT>{_mm512_permutex2var_epi64(low.raw, index.raw, high.raw)};
        }
    }
#endif
    return hn::GatherIndex(dt, table, index);
}

// One vector of rows of `width` values (row-major) as columns: deinterleaving loads for up
// to four inputs, gathers beyond; and which lanes have a NaN input.
constexpr std::size_t kMaxLoadedColumns = 4;
HWY_INLINE void load_columns(const double* HWY_RESTRICT block, std::size_t width, V* columns) {
    const D d;
    switch (width) {
        case 1: columns[0] = hn::LoadU(d, block); break;
        case 2: hn::LoadInterleaved2(d, block, columns[0], columns[1]); break;
        case 3: hn::LoadInterleaved3(d, block, columns[0], columns[1], columns[2]); break;
        case 4: hn::LoadInterleaved4(d, block, columns[0], columns[1], columns[2], columns[3]); break;
        default: break;
    }
}
struct RowBlock {
    const double* HWY_RESTRICT block;
    std::size_t width;
    std::array<V, kMaxLoadedColumns> loaded;
    VI row_offsets;
    hn::Mask<D> nan_lanes;

    HWY_INLINE RowBlock(const double* HWY_RESTRICT rows, std::size_t row_width) : block(rows), width(row_width) {
        const D d;
        const DI di;
        loaded.fill(hn::Zero(d));  // the columns beyond the row's width, or all (gathered by column())
        load_columns(block, width, loaded.data());
        // Only a row wider than the loads is gathered (a 64-bit multiply, kept off the common path).
        row_offsets = width > kMaxLoadedColumns ? hn::Mul(hn::Iota(di, 0), hn::Set(di, static_cast<std::int64_t>(width)))
                                                : hn::Zero(di);
        nan_lanes = hn::IsNaN(column(0));
        for (std::size_t i = 1; i < width; ++i) nan_lanes = hn::Or(nan_lanes, hn::IsNaN(column(i)));
    }
    [[nodiscard]] HWY_INLINE V column(std::size_t i) const {
        return width <= kMaxLoadedColumns ? loaded[i] : hn::GatherIndex(D(), block + i, row_offsets);
    }
};

// The degrees of both entries of input `input`'s piece at x, as fuzzify_paired() computes
// them, and the piece's index in the input's tables.
struct Fuzzified {
    V degree0, degree1;
    VI piece;
};
HWY_INLINE Fuzzified fuzzify(const SimdPairedInputs& tables, const SimdPairedInputs::Input& input, V x) {
    const D d;
    const DI di;
    const V zero = hn::Zero(d);
    // Infinities become the range's ends, finite values are clamped (NaN rows are redone by
    // the caller; here they just take some valid piece).
    const auto finite = hn::Le(hn::Abs(x), hn::Set(d, std::numeric_limits<double>::max()));
    const V infinite = hn::IfThenElse(hn::Gt(x, zero), hn::Set(d, input.range_max), hn::Set(d, input.range_min));
    const V lower = hn::Set(d, input.clamp_min);
    const V upper = hn::Set(d, input.clamp_max);
    V clamped = hn::IfThenElse(hn::Lt(x, lower), lower, x);            // std::max(x, lower)
    clamped = hn::IfThenElse(hn::Lt(upper, clamped), upper, clamped);  // std::min(., upper)
    x = hn::IfThenElse(finite, clamped, infinite);
    // 2 * #(b < x) + (x is a breakpoint): counted in doubles (small integers, exact).
    const V one = hn::Set(d, 1.0);
    V count = zero;
    const double* breakpoints = tables.breakpoints.data() + input.breakpoint_begin;
    for (std::uint32_t j = 0; j < input.breakpoint_count; ++j) {
        const V b = hn::Set(d, breakpoints[j]);
        count = hn::Add(count, hn::IfThenElseZero(hn::Lt(b, x), one));
        count = hn::Add(count, hn::IfThenElseZero(hn::Le(b, x), one));
    }
    const VI piece = hn::ConvertTo(di, count);
    const std::size_t at = input.piece_begin;
    const std::size_t size = input.piece_count;
    const V to_right = hn::Sub(lookup(d, tables.right.data() + at, size, piece), x);
    const V from_left = hn::Sub(x, lookup(d, tables.left.data() + at, size, piece));
    // c + a * to_right + b * from_left, rounded as the scalar code (no FMA)
    const V degree0 = hn::Add(hn::Add(lookup(d, tables.c0.data() + at, size, piece),
                                      hn::Mul(lookup(d, tables.a0.data() + at, size, piece), to_right)),
                              hn::Mul(lookup(d, tables.b0.data() + at, size, piece), from_left));
    const V degree1 = hn::Add(hn::Add(lookup(d, tables.c1.data() + at, size, piece),
                                      hn::Mul(lookup(d, tables.a1.data() + at, size, piece), to_right)),
                              hn::Mul(lookup(d, tables.b1.data() + at, size, piece), from_left));
    return Fuzzified{degree0, degree1, piece};
}

// Flags the rows of one vector whose lane is set in `lanes`, for the caller to evaluate;
// returns how many.
// The rare case out of line, so that the hot loops keep their registers.
template <class Mask>
HWY_NOINLINE std::size_t flag_set_lanes(Mask lanes, std::uint8_t* flags) {
    const D d;
    std::uint8_t bits[HWY_MAX_BYTES / sizeof(double) / 8 + 8] = {};
    hn::StoreMaskBits(d, lanes, bits);
    std::size_t flagged = 0;
    for (std::size_t lane = 0; lane < hn::Lanes(d); ++lane) {
        const bool set = ((bits[lane / 8] >> (lane % 8)) & 1U) != 0;
        flags[lane] = set ? 1 : 0;
        flagged += set ? 1 : 0;
    }
    return flagged;
}
template <class Mask>
HWY_INLINE std::size_t flag_rows(Mask lanes, std::uint8_t* flags) {
    if (hn::AllFalse(D(), lanes)) [[likely]] return 0;
    return flag_set_lanes(lanes, flags);
}

}  // namespace fuzzy::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // FUZZY_SIMD_PAIRED_FUZZIFY_INL_H_
