#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "fuzzy/term.hpp"

namespace fuzzy {

/// The compiled fuzzification of the inputs: for every input whose terms are all piecewise
/// linear, the sorted union of their vertex abscissas (the breakpoints) splits the line into
/// pieces -- the open intervals between breakpoints, the breakpoints themselves, and the two
/// outer half-lines -- on each of which every term is linear or constant. Each piece lists
/// only the terms that are nonzero on it, so fuzzifying a value is one binary search plus one
/// multiply-add per nonzero term (at most 2 for neighbours that overlap pairwise), with no
/// virtual call. The degree of a listed term on a piece is
///     c + a * (right - x) + b * (x - left)
/// where, on an open interval, a = y(left+) / width and b = y(right-) / width (a convex
/// combination of the end values, so it is positive wherever the term is), and on the other
/// pieces a = b = 0 and c is the term's own membership() there (at a breakpoint it is the exact
/// value, jump or not). Inputs with any other term keep the virtual membership() calls.
struct CompiledFuzzification {
    struct Input {
        bool piecewise = false;
        std::uint32_t breakpoint_begin = 0, breakpoint_end = 0;  // into breakpoints
        std::uint32_t piece_begin = 0;  // 2 * breakpoints + 1 pieces, into pieces
    };
    struct Piece {
        double left = 0.0, right = 0.0;
        std::uint32_t entry_begin = 0, entry_end = 0;  // into entries
    };
    struct Entry {
        std::uint32_t term = 0;  // index within the input's terms
        double a = 0.0, b = 0.0, c = 0.0;
    };

    std::vector<Input> inputs;
    std::vector<double> breakpoints;
    std::vector<Piece> pieces;
    std::vector<Entry> entries;

    /// Compiles the terms of each input (one span of terms per input). An input is compiled
    /// only if every term has vertices and its membership() agrees with them on every piece
    /// (checked here, so a term whose vertices describe it wrongly costs speed, never accuracy).
    [[nodiscard]] static CompiledFuzzification compile(
        std::span<const std::vector<const Term*>> terms_per_input);

    /// Fuzzifies the finite value `x` of piecewise input `i`: writes the nonzero terms' local
    /// indices and degrees, in term order, and returns their count.
    [[nodiscard]] std::size_t fuzzify(std::size_t i, double x, std::uint32_t* terms,
                                      double* degrees) const noexcept {
        const Input& input = inputs[i];
        const double* first = breakpoints.data() + input.breakpoint_begin;
        std::size_t n = input.breakpoint_end - input.breakpoint_begin;
        // Branch-free lower bound: the number of breakpoints below x.
        const double* base = first;
        while (n > 1) {
            const std::size_t half = n / 2;
            base = base[half - 1] < x ? base + half : base;
            n -= half;
        }
        const std::size_t below = static_cast<std::size_t>(base - first) + (*base < x ? 1 : 0);
        const std::size_t count = input.breakpoint_end - input.breakpoint_begin;
        const bool on_breakpoint = below < count && first[below] == x;
        const Piece& piece = pieces[input.piece_begin + 2 * below + (on_breakpoint ? 1 : 0)];
        const double to_right = piece.right - x;
        const double from_left = x - piece.left;
        std::size_t written = 0;
        for (std::uint32_t e = piece.entry_begin; e < piece.entry_end; ++e) {
            const Entry& entry = entries[e];
            terms[written] = entry.term;
            degrees[written] = entry.c + entry.a * to_right + entry.b * from_left;
            ++written;
        }
        return written;
    }
};

}  // namespace fuzzy
