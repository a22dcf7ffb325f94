#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "engine/fuzzification.hpp"

namespace fuzzy::detail {

/// The paired, piecewise-linear inputs of a plan (CompiledFuzzification::paired_pieces) laid
/// out for fuzzifying one row per vector lane, as both vector batches do
/// (engine/batch_simd.cpp, engine/batch_simd_mamdani.cpp; the per-target code is
/// engine/simd_paired_fuzzify-inl.hpp). The layout avoids memory gathers wherever the tables
/// are small (a gather of 8 lanes costs about as much as 8 loads):
///  - the piece of x is counted, not searched: with breakpoints b_j strictly increasing,
///    piece = #(b_j < x) + #(b_j <= x) is the scalar path's 2 * below + on_breakpoint
///    (CompiledFuzzification::View::fuzzify), two compares per breakpoint against broadcast
///    constants;
///  - each per-piece field is a table of at most kPieceTable entries, read with one
///    in-register permute on AVX-512 (vpermt2pd over two registers); larger tables, and
///    narrower targets, gather;
///  - a piece with no nonzero term (count 0) has all coefficients 0, so its degrees are
///    exactly +0.
struct SimdPairedInputs {
    /// Entries per piece table; pieces beyond it are gathered.
    static constexpr std::size_t kPieceTable = 16;
    /// Breakpoints per input counted by compares; inputs with more leave the vector path.
    static constexpr std::size_t kMaxBreakpoints = 64;

    struct Input {
        double clamp_min, clamp_max, range_min, range_max;
        std::uint32_t breakpoint_begin, breakpoint_count;  // into breakpoints
        std::uint32_t piece_begin, piece_count;  // into the piece tables; begin is a multiple of kPieceTable
    };
    std::size_t input_count = 0;  // the row width
    std::vector<Input> inputs;
    std::vector<double> breakpoints;
    // Per piece: its ends and both entries' coefficients, and the entries' term indices as
    // doubles (-1 for an entry that is no term). Each input's tables are padded with zeros to
    // a multiple of kPieceTable, so that two vectors load them whole.
    std::vector<double> left, right, a0, a1, b0, b1, c0, c1, term0, term1;
};

/// What a vector batch's rows function left to the caller.
struct SimdRowsDone {
    std::size_t rows = 0;     // rows [0, rows) were evaluated (a multiple of the vector width)
    std::size_t flagged = 0;  // how many of them the caller must evaluate (their flag is set)
};

/// The tables of every input of `compiled` (all of them paired), or false when some input
/// has more than kMaxBreakpoints breakpoints. `per_piece(input, piece)` is called for each
/// piece in table order, and with a null piece for each padding entry, so that a caller's own
/// per-piece tables line up with these.
bool build_simd_paired_inputs(
    const CompiledFuzzification& compiled, SimdPairedInputs& out,
    const std::function<void(std::size_t, const CompiledFuzzification::PairedPiece*)>& per_piece = {});

}  // namespace fuzzy::detail
