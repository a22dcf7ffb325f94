#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "engine/plan.hpp"

namespace fuzzy::detail {

/// The tables of a sole Sugeno grid (Plan::sole_sugeno_grid: paired inputs, one Minimum grid
/// block of at most 6 variables, a plain WeightedAverage output) laid out for evaluating
/// several rows at once, one row per vector lane. Built once, by compile_plan()
/// (Plan::simd_grid); self-contained (the cell sums are copied), so engines sharing the plan
/// share it.
///
/// The layout avoids memory gathers wherever the tables are small (a gather of 8 lanes costs
/// about as much as 8 loads):
///  - the piece of x is counted, not searched: with breakpoints b_j strictly increasing,
///    piece = #(b_j < x) + #(b_j <= x) is the scalar path's 2 * below + on_breakpoint
///    (CompiledFuzzification::View::fuzzify), two compares per breakpoint against broadcast
///    constants;
///  - each per-piece field is a table of at most kPieceTable entries, read with one
///    in-register permute on AVX-512 (vpermt2pd over two registers); larger tables, and
///    narrower targets, gather;
///  - a piece with no nonzero term (count 0) has all coefficients 0, so its degrees are
///    exactly +0 and the grid adds nothing, as evaluate()'s early return does;
///  - when every cell's weight is the same (all rules of weight 1 filling the grid, as the
///    MVFF bases do) the weight sum multiplies that constant instead of gathering it.
/// What remains is the cell's weight * constant, one gather per visited cell; or, for a
/// 4-level grid on AVX-512 (the 210-rule base), none: see `cubes`.
struct SimdSugenoGrid {
    /// Entries per piece table; pieces beyond it are gathered.
    static constexpr std::size_t kPieceTable = 16;
    /// Breakpoints per input counted by compares; inputs with more leave the SIMD path.
    static constexpr std::size_t kMaxBreakpoints = 64;

    struct Input {
        double clamp_min, clamp_max, range_min, range_max;
        std::uint32_t breakpoint_begin, breakpoint_count;  // into breakpoints
        std::uint32_t piece_begin, piece_count;  // into the piece tables; begin is a multiple of kPieceTable
    };
    std::size_t input_count = 0;  // the row width
    std::vector<Input> inputs;
    std::vector<std::uint32_t> grid_inputs;  // grid level k reads input grid_inputs[k]
    std::vector<double> breakpoints;
    // Per piece: its ends and both entries' coefficients; offsets are term * the grid level's
    // stride in doubles of cell_sums (0 for inputs outside the grid). Each input's tables are
    // padded with zeros to a multiple of kPieceTable, so that two vectors load them whole.
    std::vector<double> left, right, a0, a1, b0, b1, c0, c1;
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

/// What simd_sugeno_grid_rows() left to the caller.
struct SimdRowsDone {
    std::size_t rows = 0;     // rows [0, rows) were evaluated (a multiple of the vector width)
    std::size_t flagged = 0;  // how many of them have a NaN input (their flag is set)
};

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
