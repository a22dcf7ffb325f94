#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "defuzzifier/piecewise_linear.hpp"

namespace fuzzy::detail {

/// The aggregated set of an output whose piecewise-linear terms are clipped at their degrees
/// (Minimum implication) and merged by Maximum, laid out so that its centroid is one fixed
/// sequence of operations whatever the degrees: the same steps in evaluate() and, one row per
/// vector lane, in the batch (engine/batch_simd_mamdani.cpp), hence bitwise the same results.
///
/// The output's range is cut once, when the engine is built, at every term's corner and
/// wherever two terms' pieces cross. On each interval every term is then one line a + s u (u
/// measured from the interval's start) and no two lines cross inside. A term implied at
/// degree h is min(a + s u, h), so the envelope can bend inside the interval only where some
/// line meets some degree: a_i + s_i u = h_j (its own degree: the clip; another's: where a
/// clipped term is overtaken by a rising or falling one). Those T^2 candidates (T lines on the
/// interval), sorted by a network, bound pieces on which the envelope is linear, and the
/// trapezoids between them give its area and first moment exactly. A candidate outside the
/// interval is moved to its start, where it makes a piece of width zero that adds nothing.
struct ClipEnvelope {
    /// Lines per interval at most (9 candidates to sort). An output whose terms overlap more
    /// keeps the merging integration of piecewise_linear.cpp.
    static constexpr std::size_t kMaxLines = 3;
    struct Line {
        std::uint32_t term;  // index among the output's terms
        double a, s;         // the term's value at the interval's start, and its slope
        // 1 / s: a candidate is one subtraction and one multiplication. A level line has an
        // infinite one, and its candidates come out infinite or NaN, which no interval keeps.
        double inv_s;
    };
    struct Interval {
        double width;
        double three_x0;  // 3 * the interval's start from the range's minimum
        std::uint32_t line_begin, line_count;
    };
    std::vector<Interval> intervals;  // only those where some term is above zero
    std::vector<Line> lines;
};

/// The envelope of the terms whose shapes over the output's range are
/// corners[shape_begin[t], shape_begin[t + 1]), as build_exact_shapes() stores them; nothing
/// when some shape has a negative or non-finite value, or more than kMaxLines terms overlap.
std::optional<ClipEnvelope> make_clip_envelope(std::span<const Corner> corners,
                                               std::span<const std::uint32_t> shape_begin);

/// The centroid, measured from the range's minimum, of the terms clipped at `degrees` (one per
/// term; <= 0 or NaN adds nothing), in `u`: NaN when the set has no area. False when a degree
/// is +infinity (not a clip level): the caller samples then, as for the merging integration.
bool clip_envelope_centroid(const ClipEnvelope& envelope, std::span<const double> degrees, double& u) noexcept;

}  // namespace fuzzy::detail
