#pragma once

// Contour lines of a sampled function by marching squares.

#include <cstddef>
#include <span>
#include <vector>

#include "plot/curves.hpp"

namespace fuzzy::plot {

struct Segment {
    Point a;
    Point b;
};

/// The pieces of the line `value == level` through a grid of samples, in data coordinates.
/// `values[j * xs.size() + i]` is the value at (xs[i], ys[j]). Squares with a NaN corner are
/// skipped; a saddle square is resolved by the mean of its corners.
[[nodiscard]] std::vector<Segment> contour_segments(std::span<const double> values,
                                                    std::span<const double> xs,
                                                    std::span<const double> ys, double level);

}  // namespace fuzzy::plot
