#include "plot/contour.hpp"

#include <array>
#include <cmath>

namespace fuzzy::plot {

std::vector<Segment> contour_segments(std::span<const double> values, std::span<const double> xs,
                                      std::span<const double> ys, double level) {
    std::vector<Segment> segments;
    const std::size_t nx = xs.size();
    if (nx < 2 || ys.size() < 2 || values.size() < nx * ys.size()) return segments;
    for (std::size_t j = 0; j + 1 < ys.size(); ++j) {
        for (std::size_t i = 0; i + 1 < nx; ++i) {
            // Corners counter-clockwise from bottom left; edge e joins corner e and e + 1.
            const std::array<Point, 4> p = {{{xs[i], ys[j]}, {xs[i + 1], ys[j]}, {xs[i + 1], ys[j + 1]}, {xs[i], ys[j + 1]}}};
            const std::array<double, 4> v = {values[j * nx + i], values[j * nx + i + 1],
                                             values[(j + 1) * nx + i + 1], values[(j + 1) * nx + i]};
            if (std::isnan(v[0]) || std::isnan(v[1]) || std::isnan(v[2]) || std::isnan(v[3])) continue;
            std::array<Point, 4> cross{};
            std::array<bool, 4> has{};
            int count = 0;
            for (int e = 0; e < 4; ++e) {
                const int f = (e + 1) % 4;
                if ((v[e] >= level) == (v[f] >= level)) continue;
                const double t = (level - v[e]) / (v[f] - v[e]);
                cross[e] = {p[e].x + t * (p[f].x - p[e].x), p[e].y + t * (p[f].y - p[e].y)};
                has[e] = true;
                ++count;
            }
            if (count == 2) {
                int first = -1;
                for (int e = 0; e < 4; ++e) {
                    if (!has[e]) continue;
                    if (first < 0) {
                        first = e;
                    } else {
                        segments.push_back({cross[first], cross[e]});
                    }
                }
            } else if (count == 4) {
                // Edges: 0 bottom, 1 right, 2 top, 3 left.
                const bool centre_above = (v[0] + v[1] + v[2] + v[3]) / 4 >= level;
                if (centre_above == (v[0] >= level)) {
                    segments.push_back({cross[0], cross[1]});
                    segments.push_back({cross[2], cross[3]});
                } else {
                    segments.push_back({cross[0], cross[3]});
                    segments.push_back({cross[1], cross[2]});
                }
            }
        }
    }
    return segments;
}

}  // namespace fuzzy::plot
