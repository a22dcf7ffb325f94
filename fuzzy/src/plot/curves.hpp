#pragma once

// Membership functions turned into SVG paths: sampled where needed, exact at the corners of
// piecewise-linear terms.

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "fuzzy/term.hpp"
#include "plot/axes.hpp"

namespace fuzzy::plot {

struct Point {
    double x = 0.0;
    double y = 0.0;
};

/// `f` over [min, max]: both ends, `samples` - 1 evenly spaced points between them, and points
/// at and just either side of each corner of `shape` (when piecewise linear), so that kinks and
/// jumps stay sharp. With `samples` <= 1 only the ends and the corners: exact when `f` is the
/// unmodified membership of a piecewise-linear `shape`.
[[nodiscard]] std::vector<Point> sample(const std::function<double(double)>& f, const Term& shape,
                                        double min, double max, int samples = 400);

/// "M x y L x y ..." in pixels.
[[nodiscard]] std::string line_path(std::span<const Point> points, const Scale& x, const Scale& y);

/// The same line closed down to y = 0, for a filled area.
[[nodiscard]] std::string area_path(std::span<const Point> points, const Scale& x, const Scale& y);

}  // namespace fuzzy::plot
