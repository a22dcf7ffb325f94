#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "fuzzy/fuzzy_output.hpp"

namespace fuzzy::detail {

/// A corner of a piecewise-linear function: its x and the values just left and right of it
/// (equal where the function is continuous, different where it jumps). No default member
/// initialisers: scratch arrays of corners are left uninitialised on purpose.
struct Corner {
    double x, left, right;
};

/// Corners per polyline of the exact integration's scratch space; sets with more are sampled.
inline constexpr std::size_t kMaxCorners = 256;

/// The corners of a piecewise-linear term over [minimum, maximum] (its vertices, constant
/// beyond the first and the last), with x measured from `minimum`: the first at 0, the last
/// at maximum - minimum, x strictly increasing in between when the vertices are sorted.
/// Writes them to `out` and returns their count, at most vertices.size() + 2; 0 when `out` is
/// too small or the range is not finite and ordered.
std::size_t shape_over_range(std::span<const Vertex> vertices, double minimum, double maximum,
                             std::span<Corner> out) noexcept;

/// What exact integration computes from the aggregated set: its centroid's or bisector's x,
/// or its area (which `x` then holds as it is, 0 for an empty set).
enum class ExactKind : std::uint8_t { centroid, bisector, area };

/// The centroid (or bisector) of the aggregated set over [minimum, maximum], exactly, in `x`
/// (NaN when the set has no area); false when the set is not piecewise linear (every term
/// piecewise linear, Minimum or AlgebraicProduct implication, Maximum aggregation, finite
/// degrees) or too large for the scratch space: the caller samples then.
bool exact_defuzzify(ExactKind kind, const FuzzyOutput& output, double minimum, double maximum,
                     double& x) noexcept;

/// The same for terms whose shapes over the range were computed beforehand (an engine does so
/// when it is built): term t is corners[shape_begin[t], shape_begin[t + 1]) implied at
/// degrees[t] (skipped when <= 0), clipped (Minimum implication) or scaled (AlgebraicProduct).
/// Same result, bit for bit, as the FuzzyOutput form over the same terms in the same order.
bool exact_defuzzify(ExactKind kind, std::span<const Corner> corners, std::span<const std::uint32_t> shape_begin,
                     std::span<const double> degrees, bool clip, double minimum, double& x) noexcept;

}  // namespace fuzzy::detail
