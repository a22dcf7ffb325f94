#pragma once

#include <cstddef>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "fuzzy/term.hpp"

namespace fuzzy {

/// The compiled fuzzification of the inputs: for every input whose terms are all piecewise
/// linear, the sorted union of their vertex abscissas (the breakpoints) splits the line into
/// pieces -- the open intervals between breakpoints, the breakpoints themselves, and the two
/// outer half-lines -- on each of which every term is linear or constant. Each piece lists
/// only the terms that are nonzero on it, so fuzzifying a value is one lookup of its piece plus
/// one multiply-add per nonzero term (at most 2 for neighbours that overlap pairwise), with no
/// virtual call. The degree of a listed term on a piece is
///     c + a * (right - x) + b * (x - left)
/// where, on an open interval, a = y(left+) / width and b = y(right-) / width (a convex
/// combination of the end values, so it is positive wherever the term is), and on the other
/// pieces a = b = 0 and c is the term's own membership() there (at a breakpoint it is the exact
/// value, jump or not). Inputs with any other term keep the virtual membership() calls.
///
/// The piece is found without a search when the breakpoints are spread evenly enough: a
/// uniform table of buckets over the breakpoints' span gives, for the bucket of x, how many
/// breakpoints lie in earlier buckets (a lower bound of how many lie below x, since the bucket
/// index is monotone in x), and a forward scan of at most kMaxBucketScan breakpoints ends at
/// the first breakpoint >= x (each input's breakpoints end with a +infinity sentinel). Inputs
/// whose breakpoints crowd into one bucket keep a binary search.
struct CompiledFuzzification {
    static constexpr std::size_t kMaxBuckets = 1024;
    static constexpr std::size_t kMaxBucketScan = 3;

    struct Input {
        bool piecewise = false;
        // Every piece has at most two nonzero terms, and its entries are stored as exactly two
        // (the second, when unused, of degree 0 and the same term as the first): fuzzify()
        // then writes two slots without a loop.
        bool paired = false;
        bool bucketed = false;
        std::uint32_t breakpoint_begin = 0, breakpoint_end = 0;  // into breakpoints; + sentinel
        std::uint32_t piece_begin = 0;  // 2 * breakpoints + 1 pieces, into pieces
        std::uint32_t bucket_begin = 0;  // into bucket_starts
        // bucket(x) = min(max((x - bucket_origin) * bucket_scale, 0), bucket_last), truncated.
        double bucket_origin = 0.0, bucket_scale = 0.0, bucket_last = 0.0;
    };
    struct Piece {
        double left = 0.0, right = 0.0;
        std::uint32_t entry_begin = 0, entry_end = 0;  // into entries (paired: 2 stored)
    };
    struct Entry {
        std::uint32_t term = 0;  // index within the input's terms
        double a = 0.0, b = 0.0, c = 0.0;
    };

    /// The same tables for the common case (Plan::all_paired: every input paired and
    /// bucketed, no membership slots needed), packed so that one input is one record and one
    /// piece one record with both its entries: the per-input loop of the 210-rule base.
    struct PairedInput {
        double bucket_origin = 0.0, bucket_scale = 0.0, bucket_last = 0.0;
        double clamp_min = 0.0, clamp_max = 0.0;  // Plan::Input's
        double range_min = 0.0, range_max = 0.0;  // -inf and +inf become these
        std::uint32_t bucket_begin = 0, breakpoint_begin = 0, piece_begin = 0;
    };
    struct PairedPiece {
        double left = 0.0, right = 0.0;
        std::array<double, 2> a{}, b{}, c{};
        std::array<std::uint32_t, 2> term{};
        std::uint32_t count = 0;
    };

    std::vector<Input> inputs;
    std::vector<PairedInput> paired_inputs;
    std::vector<PairedPiece> paired_pieces;
    std::vector<double> breakpoints;  // per input: sorted, then one +infinity
    std::vector<Piece> pieces;
    std::vector<Entry> entries;
    std::vector<std::uint32_t> bucket_starts;

    /// Compiles the terms of each input (one span of terms per input). An input is compiled
    /// only if every term has vertices and its membership() agrees with them on every piece
    /// (checked here, so a term whose vertices describe it wrongly costs speed, never accuracy).
    [[nodiscard]] static CompiledFuzzification compile(
        std::span<const std::vector<const Term*>> terms_per_input);

    /// Appends the packed record of input `i` (paired and bucketed) to paired_inputs.
    void add_paired(std::size_t i, double clamp_min, double clamp_max, double range_min, double range_max);

    /// The bucket of x (finite) for an input with a bucket table; monotone in x.
    template <class BucketedInput>
    [[nodiscard]] static std::size_t bucket(const BucketedInput& input, double x) noexcept {
        double t = (x - input.bucket_origin) * input.bucket_scale;
        t = t > 0.0 ? t : 0.0;  // also maps the NaN of inf * 0 to bucket 0
        t = t < input.bucket_last ? t : input.bucket_last;
        return static_cast<std::size_t>(static_cast<std::int32_t>(t));  // t < kMaxBuckets
    }

    /// Raw pointers to the tables, loaded once per evaluation: the stores fuzzify() makes
    /// could otherwise force the compiler to reload every vector's data pointer per input.
    struct View {
        const Input* inputs;
        const double* breakpoints;
        const Piece* pieces;
        const Entry* entries;
        const std::uint32_t* bucket_starts;

        /// The number of breakpoints of `input` below the finite value `x`.
        [[nodiscard]] std::size_t count_below(const Input& input, double x) const noexcept {
            const double* first = breakpoints + input.breakpoint_begin;
            if (input.bucketed) {
                std::size_t below = bucket_starts[input.bucket_begin + bucket(input, x)];
                while (first[below] < x) ++below;  // stops at the sentinel at the latest
                return below;
            }
            // Branch-free lower bound.
            std::size_t n = input.breakpoint_end - input.breakpoint_begin;
            const double* base = first;
            while (n > 1) {
                const std::size_t half = n / 2;
                base = base[half - 1] < x ? base + half : base;
                n -= half;
            }
            return static_cast<std::size_t>(base - first) + (*base < x ? 1 : 0);
        }

        /// Fuzzifies the finite value `x` of piecewise input `i`: writes the nonzero terms'
        /// local indices and degrees, in term order, and returns their count. A paired input
        /// always writes two slots (a count of 1 leaves a degree-0 copy of the first term in
        /// the second).
        [[nodiscard]] std::size_t fuzzify(std::size_t i, double x, std::uint32_t* terms,
                                          double* degrees) const noexcept {
            const Input& input = inputs[i];
            const std::size_t below = count_below(input, x);
            // first[below] is a breakpoint >= x or the sentinel, which no finite x equals.
            const bool on_breakpoint = breakpoints[input.breakpoint_begin + below] == x;
            const Piece& piece = pieces[input.piece_begin + 2 * below + (on_breakpoint ? 1 : 0)];
            const double to_right = piece.right - x;
            const double from_left = x - piece.left;
            const Entry* entry = entries + piece.entry_begin;
            if (input.paired) {
                terms[0] = entry[0].term;
                degrees[0] = entry[0].c + entry[0].a * to_right + entry[0].b * from_left;
                terms[1] = entry[1].term;
                degrees[1] = entry[1].c + entry[1].a * to_right + entry[1].b * from_left;
                return piece.entry_end - piece.entry_begin;
            }
            const std::size_t count = piece.entry_end - piece.entry_begin;
            for (std::size_t e = 0; e < count; ++e) {
                terms[e] = entry[e].term;
                degrees[e] = entry[e].c + entry[e].a * to_right + entry[e].b * from_left;
            }
            return count;
        }
    };

    [[nodiscard]] View view() const noexcept {
        return View{inputs.data(), breakpoints.data(), pieces.data(), entries.data(), bucket_starts.data()};
    }
};

}  // namespace fuzzy
