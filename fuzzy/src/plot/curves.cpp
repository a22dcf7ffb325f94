#include "plot/curves.hpp"

#include <algorithm>

namespace fuzzy::plot {

std::vector<Point> sample(const std::function<double(double)>& f, const Term& shape, double min,
                          double max, int samples) {
    std::vector<double> xs;
    xs.reserve(static_cast<std::size_t>(samples) + 2 * shape.vertices().size() + 1);
    xs.push_back(min);
    for (int i = 1; i < samples; ++i) xs.push_back(min + (max - min) * i / samples);
    xs.push_back(max);
    const double nudge = (max - min) * 1e-7;
    for (const Vertex& vertex : shape.vertices()) {
        for (const double x : {vertex.x - nudge, vertex.x, vertex.x + nudge}) {
            if (x > min && x < max) xs.push_back(x);
        }
    }
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
    std::vector<Point> points;
    points.reserve(xs.size());
    for (const double x : xs) points.push_back({x, f(x)});
    return points;
}

std::string line_path(std::span<const Point> points, const Scale& x, const Scale& y) {
    std::string d;
    for (std::size_t i = 0; i < points.size(); ++i) {
        d.append(i == 0 ? "M" : " L").append(num(x(points[i].x))).append(" ").append(num(y(points[i].y)));
    }
    return d;
}

std::string area_path(std::span<const Point> points, const Scale& x, const Scale& y) {
    if (points.empty()) return {};
    std::string d = "M";
    d.append(num(x(points.front().x))).append(" ").append(num(y(0.0)));
    for (const Point& point : points) d.append(" L").append(num(x(point.x))).append(" ").append(num(y(point.y)));
    d.append(" L").append(num(x(points.back().x))).append(" ").append(num(y(0.0))).append(" Z");
    return d;
}

}  // namespace fuzzy::plot
