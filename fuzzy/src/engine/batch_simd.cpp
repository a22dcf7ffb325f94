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
#include "engine/simd_paired_fuzzify-inl.hpp"

HWY_BEFORE_NAMESPACE();
namespace fuzzy::detail::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

struct Level {
    V degree0, degree1;
    VI offset0, offset1;
};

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
    const std::size_t width = grid.paired.input_count;
    const V weight = hn::Set(d, grid.weight);
    const double* HWY_RESTRICT cubes = grid.cubes.front().corner;
    alignas(64) std::int64_t bases[kLanes];
    std::size_t r = 0;
    std::size_t flagged = 0;
    const VI row_offsets = hn::Mul(hn::Iota(di, 0), hn::Set(di, static_cast<std::int64_t>(width)));
    std::array<V, kMaxLoadedColumns> columns;
    for (; r + kLanes <= rows; r += kLanes) {
        // Not RowBlock: this, the hottest loop, keeps its columns in locals (with RowBlock and
        // the flagging loop inlined it measured 12-18% slower, more of it on the stack).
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
            const SimdPairedInputs::Input& input = grid.paired.inputs[grid.grid_inputs[k]];
            levels[k] = fuzzify(grid.paired, input, column(grid.grid_inputs[k]));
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
        flagged += flag_rows(nan_lanes, nan_rows + r);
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
    const std::size_t width = grid.paired.input_count;
    const V zero = hn::Zero(d);
    const V weight = hn::Set(d, grid.weight);
    const double* HWY_RESTRICT sums = grid.cell_sums.data();
    std::array<Level, 6> levels;
    std::size_t r = 0;
    std::size_t flagged = 0;
    for (; r + lanes <= rows; r += lanes) {
        const RowBlock block(inputs + r * width, width);
        for (std::size_t k = 0; k < dims; ++k) {
            const SimdPairedInputs::Input& input = grid.paired.inputs[grid.grid_inputs[k]];
            const Fuzzified f = fuzzify(grid.paired, input, block.column(grid.grid_inputs[k]));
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
        flagged += flag_rows(block.nan_lanes, nan_rows + r);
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
