#include "plot/axes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace fuzzy::plot {
namespace {

double nice_step(double span, int target) {
    const double raw = span / std::max(1, target);
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    const double fraction = raw / magnitude;
    const double nice = fraction < 1.5 ? 1.0 : fraction < 3.0 ? 2.0 : fraction < 7.0 ? 5.0 : 10.0;
    return nice * magnitude;
}

}  // namespace

std::vector<double> nice_ticks(double min, double max, int target) {
    std::vector<double> ticks;
    if (!(max > min) || !std::isfinite(min) || !std::isfinite(max)) return ticks;
    const double step = nice_step(max - min, target);
    // Counting in steps (not accumulating) keeps 0.1 * 3 from drifting to 0.30000000000000004.
    const double first = std::ceil(min / step - 1e-9);
    const double last = std::floor(max / step + 1e-9);
    for (double k = first; k <= last; k += 1.0) ticks.push_back(k * step);
    return ticks;
}

std::string tick_label(double value, double step) {
    if (std::abs(value) < std::abs(step) * 1e-6) return "0";
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", value);
    return buffer;
}

std::string axis_label(std::string_view name, std::string_view unit) {
    std::string label{name};
    if (!unit.empty()) label.append(" (").append(unit).append(")");
    return label;
}

void open_panel(SvgWriter& svg, std::string_view extra_class, const Scale& x, const Scale& y) {
    std::string cls = "panel";
    if (!extra_class.empty()) cls.append(" ").append(extra_class);
    svg.open("g", {{"class", cls},
                   {"data-x-domain", num(x.domain_min) + " " + num(x.domain_max)},
                   {"data-x-px", num(x.px_min) + " " + num(x.px_max)},
                   {"data-y-domain", num(y.domain_min) + " " + num(y.domain_max)},
                   {"data-y-px", num(y.px_min) + " " + num(y.px_max)}});
}

void draw_x_axis(SvgWriter& svg, const Scale& x, double y_px, std::string_view label,
                 int tick_target) {
    svg.open("g", {{"class", "axis x-axis"}, {"stroke", "#333333"}});
    svg.element("line", {{"x1", num(x.px_min)}, {"y1", num(y_px)}, {"x2", num(x.px_max)}, {"y2", num(y_px)}});
    const std::vector<double> ticks = nice_ticks(x.domain_min, x.domain_max, tick_target);
    const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
    for (const double tick : ticks) {
        const double px = x(tick);
        svg.element("line", {{"x1", num(px)}, {"y1", num(y_px)}, {"x2", num(px)}, {"y2", num(y_px + 4)}});
        svg.text(px, y_px + 16, tick_label(tick, step),
                 {{"class", "tick-label"}, {"text-anchor", "middle"}, {"stroke", "none"}, {"fill", "#333333"}});
    }
    if (!label.empty()) {
        svg.text((x.px_min + x.px_max) / 2, y_px + 34, label,
                 {{"class", "axis-label"}, {"text-anchor", "middle"}, {"stroke", "none"}, {"fill", "#000000"}});
    }
    svg.close();
}

void draw_y_axis(SvgWriter& svg, const Scale& y, double x_px, std::string_view label,
                 int tick_target) {
    svg.open("g", {{"class", "axis y-axis"}, {"stroke", "#333333"}});
    svg.element("line", {{"x1", num(x_px)}, {"y1", num(y.px_min)}, {"x2", num(x_px)}, {"y2", num(y.px_max)}});
    const std::vector<double> ticks = nice_ticks(y.domain_min, y.domain_max, tick_target);
    const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
    for (const double tick : ticks) {
        const double py = y(tick);
        svg.element("line", {{"x1", num(x_px - 4)}, {"y1", num(py)}, {"x2", num(x_px)}, {"y2", num(py)}});
        svg.text(x_px - 6, py + 4, tick_label(tick, step),
                 {{"class", "tick-label"}, {"text-anchor", "end"}, {"stroke", "none"}, {"fill", "#333333"}});
    }
    if (!label.empty()) {
        const double cx = x_px - 44;
        const double cy = (y.px_min + y.px_max) / 2;
        svg.text(cx, cy, label,
                 {{"class", "axis-label"}, {"text-anchor", "middle"}, {"stroke", "none"}, {"fill", "#000000"},
                  {"transform", "rotate(-90 " + num(cx) + " " + num(cy) + ")"}});
    }
    svg.close();
}

}  // namespace fuzzy::plot
