#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "engine/plan.hpp"
#include "engine/simd_paired_inputs.hpp"

namespace fuzzy::detail {

/// The tables of a sole Sugeno grid (Plan::sole_sugeno_grid: paired inputs, one Minimum grid
/// block of at most 6 variables, a plain WeightedAverage output) laid out for evaluating
/// several rows at once, one row per vector lane. Built once, by compile_plan()
/// (Plan::simd_grid); self-contained (the cell sums are copied), so engines sharing the plan
/// share it. The inputs are fuzzified from `paired` (engine/simd_paired_inputs.hpp: pieces
/// counted by compares, piece fields read by in-register permutes); then:
///  - a piece with no nonzero term has degrees exactly +0, so the grid adds nothing, as
///    evaluate()'s early return does;
///  - when every cell's weight is the same (all rules of weight 1 filling the grid, as the
///    MVFF bases do) the weight sum multiplies that constant instead of gathering it.
/// What remains is the cell's weight * constant, one gather per visited cell; or, for a
/// 4-level grid on AVX-512 (the 210-rule base), none: see `cubes`.
struct SimdSugenoGrid {
    SimdPairedInputs paired;
    std::vector<std::uint32_t> grid_inputs;  // grid level k reads input grid_inputs[k]
    // Per piece of `paired`: offsets of its terms, term * the grid level's stride in doubles
    // of cell_sums (0 for inputs outside the grid), padded as `paired`'s tables.
    std::vector<std::int64_t> offset0, offset1;
    std::vector<double> cell_sums;  // the grid's, copied: per cell weight * constant, then weight
    /// The cube layout, when every level's two terms are neighbours (term[1] = term[0] + 1
    /// wherever both are nonzero), the weights uniform, every cell sum finite (a degree-0
    /// slot may read another cell: 0 * inf would be NaN) and the grid 4 levels deep: for each
    /// cell c, the weight * constant of the 16 cells a row whose first terms make c visits,
    /// in visit order (level 0 the most significant bit), 0 where a neighbour lies beyond the
    /// grid. A row then reads two aligned vectors instead of 16 gathered lanes; 8 rows are
    /// transposed in registers. A level with one nonzero term has degree +0 on its second
    /// slot, so which cell that slot reads changes only the sign of zero terms of the sum,
    /// which 0 + sum (as the workspace starts) erases: bitwise the scalar result.
    struct alignas(64) Cube {
        double corner[16];
    };
    std::vector<Cube> cubes;  // empty: gathers
    std::vector<std::int64_t> cube_offset;  // per piece: term[0] * cell stride * 16 (doubles)
    bool uniform_weight = false;  // every cell_sums[2 c + 1] equals `weight`
    double weight = 0.0;
    double default_value = 0.0;
};

/// The SIMD tables of a compiled plan when it is such a grid, else null.
std::shared_ptr<const SimdSugenoGrid> make_simd_sugeno_grid(const Engine::Plan& plan);

/// Evaluates rows (row-major, input_count values each) into outputs (one per row), several
/// at a time with the widest vector instructions the CPU has (Highway's dynamic dispatch),
/// as many as fill whole vectors. The arithmetic is evaluate()'s, operation for operation (no
/// fused multiply-add), so the results are bitwise equal. Rows with a NaN input get an
/// unspecified output and their flag in `nan_rows` set (the caller zeroed the flags), for the
/// caller to evaluate them the usual way, as the rows beyond the returned count.
SimdRowsDone simd_sugeno_grid_rows(const SimdSugenoGrid& grid, const double* inputs, double* outputs,
                                   std::size_t rows, std::uint8_t* nan_rows) noexcept;

/// The instruction set the dispatch chose on this CPU ("AVX3", "AVX2", "SSE4", ...).
const char* simd_target_name() noexcept;

}  // namespace fuzzy::detail
