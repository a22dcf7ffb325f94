// The SIMD batch of a sole Sugeno grid (engine/batch_simd.hpp). Highway compiles this file
// once per instruction set (foreach_target.h re-includes it) and picks one at run time.

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "engine/batch_simd.cpp"
#include <hwy/foreach_target.h>  // must come before highway.h

#include <hwy/highway.h>

#include <array>
#include <cmath>
#include <limits>

#include "engine/batch_simd.hpp"

HWY_BEFORE_NAMESPACE();
namespace fuzzy::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using D = hn::ScalableTag<double>;
using DI = hn::RebindToSigned<D>;
using V = hn::Vec<D>;
using VI = hn::Vec<DI>;

struct Level {
    V degree0, degree1;
    VI offset0, offset1;
};

// table[index] per lane, for a table of `size` entries padded with zeros to a multiple of
// kPieceTable: in-register permutes when it fits two AVX-512 vectors, else a gather (on AVX2
// a table of at most 4 entries, an input with one breakpoint, is too rare to matter).
template <class DT, class T>
HWY_INLINE hn::Vec<DT> lookup(DT dt, const T* HWY_RESTRICT table, [[maybe_unused]] std::size_t size, VI index) {
#if HWY_TARGET == HWY_AVX3 || HWY_TARGET == HWY_AVX3_DL
    static_assert(SimdSugenoGrid::kPieceTable == 16);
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

// expand_pairs() of evaluation.cpp, one row per lane: every combination of the terms of
// `count` levels as (cell offset, degree), in the order nested loops visit them.
HWY_INLINE void expand(const Level* levels, std::size_t count, V* degrees, VI* cells) {
    degrees[0] = levels[0].degree0;
    degrees[1] = levels[0].degree1;
    cells[0] = levels[0].offset0;
    cells[1] = levels[0].offset1;
    std::size_t size = 2;
    for (std::size_t k = 1; k < count; ++k) {
        for (std::size_t p = size; p-- > 0;) {  // from the back: in place
            const VI cell = cells[p];
            const V degree = degrees[p];
            cells[2 * p] = hn::Add(cell, levels[k].offset0);
            cells[2 * p + 1] = hn::Add(cell, levels[k].offset1);
            degrees[2 * p] = hn::Min(degree, levels[k].degree0);
            degrees[2 * p + 1] = hn::Min(degree, levels[k].degree1);
        }
        size *= 2;
    }
}

// The columns of `lanes` rows of `width` values (row-major): deinterleaving loads for up to
// four inputs, gathers beyond.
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

// The degrees of both entries of input `input`'s piece at x, as fuzzify_paired() computes
// them, and the piece's index in the input's tables.
struct Fuzzified {
    V degree0, degree1;
    VI piece;
};
HWY_INLINE Fuzzified fuzzify(const SimdSugenoGrid& grid, const SimdSugenoGrid::Input& input, V x) {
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
    const double* breakpoints = grid.breakpoints.data() + input.breakpoint_begin;
    for (std::uint32_t j = 0; j < input.breakpoint_count; ++j) {
        const V b = hn::Set(d, breakpoints[j]);
        count = hn::Add(count, hn::IfThenElseZero(hn::Lt(b, x), one));
        count = hn::Add(count, hn::IfThenElseZero(hn::Le(b, x), one));
    }
    const VI piece = hn::ConvertTo(di, count);
    const std::size_t at = input.piece_begin;
    const std::size_t size = input.piece_count;
    const V to_right = hn::Sub(lookup(d, grid.right.data() + at, size, piece), x);
    const V from_left = hn::Sub(x, lookup(d, grid.left.data() + at, size, piece));
    // c + a * to_right + b * from_left, rounded as the scalar code (no FMA)
    const V degree0 = hn::Add(hn::Add(lookup(d, grid.c0.data() + at, size, piece),
                                      hn::Mul(lookup(d, grid.a0.data() + at, size, piece), to_right)),
                              hn::Mul(lookup(d, grid.b0.data() + at, size, piece), from_left));
    const V degree1 = hn::Add(hn::Add(lookup(d, grid.c1.data() + at, size, piece),
                                      hn::Mul(lookup(d, grid.a1.data() + at, size, piece), to_right)),
                              hn::Mul(lookup(d, grid.b1.data() + at, size, piece), from_left));
    return Fuzzified{degree0, degree1, piece};
}

// The outputs of one vector of rows from the sums, as evaluate() finishes a sole grid.
HWY_INLINE void finish(const SimdSugenoGrid& grid, V weighted, V weights, double* HWY_RESTRICT out) {
    const D d;
    const V zero = hn::Zero(d);
    // The workspace's sums start at 0 (0 + s turns a -0 into +0, as there).
    weighted = hn::Add(zero, weighted);
    weights = hn::Add(zero, weights);
    V value = hn::IfThenElse(hn::Gt(weights, zero), hn::Div(weighted, weights),
                             hn::Set(d, std::numeric_limits<double>::quiet_NaN()));
    value = hn::IfThenElse(hn::IsNaN(value), hn::Set(d, grid.default_value), value);
    hn::StoreU(value, d, out);
}

// Flags the rows of one vector that have a NaN input, for the caller to evaluate.
// Flags the rows of one vector that have a NaN input, for the caller to evaluate; returns
// how many.
template <class Mask>
HWY_INLINE std::size_t flag_nan_rows(Mask nan_lanes, const double* block, std::size_t width, std::uint8_t* flags) {
    const D d;
    if (hn::AllFalse(d, nan_lanes)) [[likely]] return 0;
    std::size_t flagged = 0;
    for (std::size_t lane = 0; lane < hn::Lanes(d); ++lane) {
        bool nan = false;
        for (std::size_t i = 0; i < width; ++i) nan = nan || std::isnan(block[lane * width + i]);
        flags[lane] = nan ? 1 : 0;
        flagged += nan ? 1 : 0;
    }
    return flagged;
}

#if HWY_TARGET == HWY_AVX3 || HWY_TARGET == HWY_AVX3_DL
// Rows r[0..7] of 8 doubles into columns c[0..7] (c[j] lane i = r[i] lane j).
HWY_INLINE void transpose8x8(const __m512d* r, V* c) {
    __m512d t[8], u[8];
    for (int k = 0; k < 4; ++k) {
        t[2 * k] = _mm512_unpacklo_pd(r[2 * k], r[2 * k + 1]);
        t[2 * k + 1] = _mm512_unpackhi_pd(r[2 * k], r[2 * k + 1]);
    }
    // u[0..3]: rows 0-3, columns (0,4), (1,5), (2,6), (3,7) as 128-bit blocks; u[4..7] rows 4-7.
    for (int h = 0; h < 2; ++h) {
        u[4 * h + 0] = _mm512_shuffle_f64x2(t[4 * h + 0], t[4 * h + 2], 0x88);
        u[4 * h + 1] = _mm512_shuffle_f64x2(t[4 * h + 1], t[4 * h + 3], 0x88);
        u[4 * h + 2] = _mm512_shuffle_f64x2(t[4 * h + 0], t[4 * h + 2], 0xDD);
        u[4 * h + 3] = _mm512_shuffle_f64x2(t[4 * h + 1], t[4 * h + 3], 0xDD);
    }
    for (int j = 0; j < 4; ++j) {
        c[j] = V{_mm512_shuffle_f64x2(u[j], u[4 + j], 0x88)};
        c[j + 4] = V{_mm512_shuffle_f64x2(u[j], u[4 + j], 0xDD)};
    }
}

// The 4-level grid with cubes (SimdSugenoGrid::cubes), 8 rows per AVX-512 vector: the 16
// cells of a row are two aligned loads from its cube, transposed to one vector per cell.
SimdRowsDone cube_grid_rows(const SimdSugenoGrid& grid, const double* HWY_RESTRICT inputs, double* HWY_RESTRICT outputs,
                    std::size_t rows, std::uint8_t* HWY_RESTRICT nan_rows) {
    const D d;
    const DI di;
    constexpr std::size_t kLanes = 8;
    const std::size_t width = grid.input_count;
    const VI row_offsets = hn::Mul(hn::Iota(di, 0), hn::Set(di, static_cast<std::int64_t>(width)));
    const V weight = hn::Set(d, grid.weight);
    const double* HWY_RESTRICT cubes = grid.cubes.front().corner;
    std::array<V, kMaxLoadedColumns> columns;
    alignas(64) std::int64_t bases[kLanes];
    std::size_t r = 0;
    std::size_t flagged = 0;
    for (; r + kLanes <= rows; r += kLanes) {
        const double* block = inputs + r * width;
        if (width <= kMaxLoadedColumns) load_columns(block, width, columns.data());
        const auto column = [&](std::size_t i) {
            return width <= kMaxLoadedColumns ? columns[i] : hn::GatherIndex(d, block + i, row_offsets);
        };
        auto nan_lanes = hn::IsNaN(column(0));
        for (std::size_t i = 1; i < width; ++i) nan_lanes = hn::Or(nan_lanes, hn::IsNaN(column(i)));
        std::array<Fuzzified, 4> levels;
        VI base = hn::Zero(di);
        for (std::size_t k = 0; k < 4; ++k) {
            const SimdSugenoGrid::Input& input = grid.inputs[grid.grid_inputs[k]];
            levels[k] = fuzzify(grid, input, column(grid.grid_inputs[k]));
            base = hn::Add(base, lookup(di, grid.cube_offset.data() + input.piece_begin, input.piece_count,
                                        levels[k].piece));
        }
        hn::Store(base, di, bases);
        __m512d low[kLanes], high[kLanes];
        for (std::size_t lane = 0; lane < kLanes; ++lane) {
            low[lane] = _mm512_load_pd(cubes + bases[lane]);
            high[lane] = _mm512_load_pd(cubes + bases[lane] + 8);
        }
        std::array<V, 16> sums;
        transpose8x8(low, sums.data());
        transpose8x8(high, sums.data() + 8);
        // pair_grid<4>: outer = levels 0 and 1, inner = levels 2 and 3, each in nested order.
        const V outer[4] = {hn::Min(levels[0].degree0, levels[1].degree0), hn::Min(levels[0].degree0, levels[1].degree1),
                            hn::Min(levels[0].degree1, levels[1].degree0), hn::Min(levels[0].degree1, levels[1].degree1)};
        const V inner[4] = {hn::Min(levels[2].degree0, levels[3].degree0), hn::Min(levels[2].degree0, levels[3].degree1),
                            hn::Min(levels[2].degree1, levels[3].degree0), hn::Min(levels[2].degree1, levels[3].degree1)};
        V weighted = hn::Zero(d);
        V weights = hn::Zero(d);
        for (std::size_t i = 0; i < 4; ++i) {
            for (std::size_t j = 0; j < 4; ++j) {
                const V degree = hn::Min(outer[i], inner[j]);
                weighted = hn::Add(weighted, hn::Mul(degree, sums[4 * i + j]));
                weights = hn::Add(weights, hn::Mul(degree, weight));
            }
        }
        finish(grid, weighted, weights, outputs + r);
        flagged += flag_nan_rows(nan_lanes, block, width, nan_rows + r);
    }
    return SimdRowsDone{r, flagged};
}
#endif

template <bool kUniformWeight>
SimdRowsDone sugeno_grid_rows(const SimdSugenoGrid& grid, const double* HWY_RESTRICT inputs, double* HWY_RESTRICT outputs,
                      std::size_t rows, std::uint8_t* HWY_RESTRICT nan_rows) {
    const D d;
    const DI di;
    const std::size_t lanes = hn::Lanes(d);
    const std::size_t dims = grid.grid_inputs.size();
    const std::size_t width = grid.input_count;
    const VI row_offsets = hn::Mul(hn::Iota(di, 0), hn::Set(di, static_cast<std::int64_t>(width)));
    const V zero = hn::Zero(d);
    const V weight = hn::Set(d, grid.weight);
    const double* HWY_RESTRICT sums = grid.cell_sums.data();
    std::array<Level, 6> levels;
    std::array<V, kMaxLoadedColumns> columns;
    std::size_t r = 0;
    std::size_t flagged = 0;
    for (; r + lanes <= rows; r += lanes) {
        const double* block = inputs + r * width;
        if (width <= kMaxLoadedColumns) load_columns(block, width, columns.data());
        const auto column = [&](std::size_t i) {
            return width <= kMaxLoadedColumns ? columns[i] : hn::GatherIndex(d, block + i, row_offsets);
        };
        auto nan_lanes = hn::IsNaN(column(0));
        for (std::size_t i = 1; i < width; ++i) nan_lanes = hn::Or(nan_lanes, hn::IsNaN(column(i)));
        for (std::size_t k = 0; k < dims; ++k) {
            const SimdSugenoGrid::Input& input = grid.inputs[grid.grid_inputs[k]];
            const Fuzzified f = fuzzify(grid, input, column(grid.grid_inputs[k]));
            levels[k] = Level{f.degree0, f.degree1,
                              lookup(di, grid.offset0.data() + input.piece_begin, input.piece_count, f.piece),
                              lookup(di, grid.offset1.data() + input.piece_begin, input.piece_count, f.piece)};
        }
        // pair_grid(): both halves expanded, then every (outer, inner) cell in order.
        const std::size_t outer = dims / 2;
        const std::size_t inner = dims - outer;
        std::array<V, 8> inner_degrees, outer_degrees;
        std::array<VI, 8> inner_cells, outer_cells;
        expand(levels.data() + outer, inner, inner_degrees.data(), inner_cells.data());
        V weighted = zero;
        V weights = zero;
        const auto leaf = [&](const VI cell, const V degree) {
            weighted = hn::Add(weighted, hn::Mul(degree, hn::GatherIndex(d, sums, cell)));
            if constexpr (kUniformWeight) {
                weights = hn::Add(weights, hn::Mul(degree, weight));
            } else {
                weights = hn::Add(weights, hn::Mul(degree, hn::GatherIndex(d, sums + 1, cell)));
            }
        };
        if (outer == 0) {
            for (std::size_t j = 0; j < (std::size_t{1} << inner); ++j) leaf(inner_cells[j], inner_degrees[j]);
        } else {
            expand(levels.data(), outer, outer_degrees.data(), outer_cells.data());
            for (std::size_t i = 0; i < (std::size_t{1} << outer); ++i) {
                for (std::size_t j = 0; j < (std::size_t{1} << inner); ++j) {
                    leaf(hn::Add(outer_cells[i], inner_cells[j]), hn::Min(outer_degrees[i], inner_degrees[j]));
                }
            }
        }
        finish(grid, weighted, weights, outputs + r);
        flagged += flag_nan_rows(nan_lanes, block, width, nan_rows + r);
    }
    return SimdRowsDone{r, flagged};
}

SimdRowsDone SugenoGridRows(const SimdSugenoGrid& grid, const double* inputs, double* outputs, std::size_t rows,
                            std::uint8_t* nan_rows) {
#if HWY_TARGET == HWY_AVX3 || HWY_TARGET == HWY_AVX3_DL
    if (!grid.cubes.empty()) return cube_grid_rows(grid, inputs, outputs, rows, nan_rows);
#endif
    if (grid.uniform_weight) return sugeno_grid_rows<true>(grid, inputs, outputs, rows, nan_rows);
    return sugeno_grid_rows<false>(grid, inputs, outputs, rows, nan_rows);
}

const char* TargetName() { return hwy::TargetName(HWY_TARGET); }

}  // namespace fuzzy::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace fuzzy::detail {

HWY_EXPORT(SugenoGridRows);
HWY_EXPORT(TargetName);

SimdRowsDone simd_sugeno_grid_rows(const SimdSugenoGrid& grid, const double* inputs, double* outputs,
                                   std::size_t rows, std::uint8_t* nan_rows) noexcept {
    return HWY_DYNAMIC_DISPATCH(SugenoGridRows)(grid, inputs, outputs, rows, nan_rows);
}

const char* simd_target_name() noexcept { return HWY_DYNAMIC_DISPATCH(TargetName)(); }

}  // namespace fuzzy::detail
#endif
