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
// kPieceTable: in-register permutes when it fits two vectors (AVX-512) or one, else a gather.
template <class DT, class T>
HWY_INLINE hn::Vec<DT> lookup(DT dt, const T* HWY_RESTRICT table, std::size_t size, VI index) {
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
    if (size <= hn::Lanes(dt)) {
        return hn::TableLookupLanes(hn::LoadU(dt, table), hn::IndicesFromVec(dt, index));
    }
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

// The degrees of both entries of input `input`'s piece at x, as fuzzify_paired() computes them.
HWY_INLINE Level fuzzify(const SimdSugenoGrid& grid, const SimdSugenoGrid::Input& input, V x) {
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
    return Level{degree0, degree1, lookup(di, grid.offset0.data() + at, size, piece),
                 lookup(di, grid.offset1.data() + at, size, piece)};
}

template <bool kUniformWeight>
void sugeno_grid_rows(const SimdSugenoGrid& grid, const double* HWY_RESTRICT inputs, double* HWY_RESTRICT outputs,
                      std::size_t rows, std::uint8_t* HWY_RESTRICT scalar_rows) {
    const D d;
    const DI di;
    const std::size_t lanes = hn::Lanes(d);
    const std::size_t dims = grid.grid_inputs.size();
    const std::size_t width = grid.input_count;
    const VI row_offsets = hn::Mul(hn::Iota(di, 0), hn::Set(di, static_cast<std::int64_t>(width)));
    const V zero = hn::Zero(d);
    const V nan = hn::Set(d, std::numeric_limits<double>::quiet_NaN());
    const V weight = hn::Set(d, grid.weight);
    const V default_value = hn::Set(d, grid.default_value);
    const double* HWY_RESTRICT sums = grid.cell_sums;
    std::array<Level, 6> levels;
    std::array<V, kMaxLoadedColumns> columns;
    std::size_t r = 0;
    for (; r + lanes <= rows; r += lanes) {
        const double* block = inputs + r * width;
        if (width <= kMaxLoadedColumns) load_columns(block, width, columns.data());
        const auto column = [&](std::size_t i) {
            return width <= kMaxLoadedColumns ? columns[i] : hn::GatherIndex(d, block + i, row_offsets);
        };
        auto nan_lanes = hn::IsNaN(column(0));
        for (std::size_t i = 1; i < width; ++i) nan_lanes = hn::Or(nan_lanes, hn::IsNaN(column(i)));
        for (std::size_t k = 0; k < dims; ++k) {
            const std::size_t i = grid.grid_inputs[k];
            levels[k] = fuzzify(grid, grid.inputs[i], column(i));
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
        // The workspace's sums start at 0 (0 + s turns a -0 into +0, as there).
        weighted = hn::Add(zero, weighted);
        weights = hn::Add(zero, weights);
        V value = hn::IfThenElse(hn::Gt(weights, zero), hn::Div(weighted, weights), nan);
        value = hn::IfThenElse(hn::IsNaN(value), default_value, value);
        hn::StoreU(value, d, outputs + r);
        // Lanes with a NaN input are the caller's: flag them (their output is overwritten).
        if (!hn::AllFalse(d, nan_lanes)) [[unlikely]] {
            for (std::size_t lane = 0; lane < lanes; ++lane) {
                for (std::size_t i = 0; i < width; ++i) {
                    if (std::isnan(block[lane * width + i])) scalar_rows[r + lane] = 1;
                }
            }
        }
    }
    for (; r < rows; ++r) scalar_rows[r] = 1;  // the tail: fewer rows than lanes
}

void SugenoGridRows(const SimdSugenoGrid& grid, const double* inputs, double* outputs, std::size_t rows,
                    std::uint8_t* scalar_rows) {
    if (grid.uniform_weight) {
        sugeno_grid_rows<true>(grid, inputs, outputs, rows, scalar_rows);
    } else {
        sugeno_grid_rows<false>(grid, inputs, outputs, rows, scalar_rows);
    }
}

const char* TargetName() { return hwy::TargetName(HWY_TARGET); }

}  // namespace fuzzy::detail::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace fuzzy::detail {

HWY_EXPORT(SugenoGridRows);
HWY_EXPORT(TargetName);

void simd_sugeno_grid_rows(const SimdSugenoGrid& grid, const double* inputs, double* outputs, std::size_t rows,
                           std::uint8_t* scalar_rows) noexcept {
    HWY_DYNAMIC_DISPATCH(SugenoGridRows)(grid, inputs, outputs, rows, scalar_rows);
}

const char* simd_target_name() noexcept { return HWY_DYNAMIC_DISPATCH(TargetName)(); }

}  // namespace fuzzy::detail
#endif
