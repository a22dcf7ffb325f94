// plot_surface(): one output over two inputs as a heat map with contours and a colour scale.

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "fuzzy/error.hpp"
#include "fuzzy/plot/svg.hpp"
#include "plot/axes.hpp"
#include "plot/contour.hpp"
#include "plot/lookup.hpp"
#include "plot/palette.hpp"
#include "plot/svg_writer.hpp"

namespace fuzzy::plot {
namespace {

constexpr double kWidth = 640, kHeight = 500;
constexpr double kLeft = 80, kRight = 480, kTop = 40, kBottom = 440;
constexpr double kBarLeft = 510, kBarWidth = 18;
constexpr int kBarSteps = 64;

// Cell centres: value k of n evenly spaced across [min, max].
std::vector<double> centres(Range range, std::size_t n) {
    std::vector<double> result(n);
    for (std::size_t k = 0; k < n; ++k) {
        result[k] = range.min + (range.max - range.min) * (static_cast<double>(k) + 0.5) / static_cast<double>(n);
    }
    return result;
}

void draw_colour_scale(SvgWriter& svg, const Scale& z, std::span<const double> levels, std::string_view label) {
    svg.open("g", {{"class", "colour-scale"}});
    const double step_px = (kBottom - kTop) / kBarSteps;
    for (int s = 0; s < kBarSteps; ++s) {
        const double t = (s + 0.5) / kBarSteps;
        svg.element("rect", {{"x", num(kBarLeft)}, {"y", num(kBottom - (s + 1) * step_px)}, {"width", num(kBarWidth)},
                             {"height", num(step_px + 0.5)}, {"fill", sequential_colour(t)}});
    }
    svg.element("rect", {{"x", num(kBarLeft)}, {"y", num(kTop)}, {"width", num(kBarWidth)},
                         {"height", num(kBottom - kTop)}, {"fill", "none"}, {"stroke", "#333333"}});
    const std::vector<double> ticks = nice_ticks(z.domain_min, z.domain_max, 6);
    const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
    for (const double tick : ticks) {
        const double py = z(tick);
        svg.element("line", {{"x1", num(kBarLeft + kBarWidth)}, {"y1", num(py)}, {"x2", num(kBarLeft + kBarWidth + 4)},
                             {"y2", num(py)}, {"stroke", "#333333"}});
        svg.text(kBarLeft + kBarWidth + 6, py + 4, tick_label(tick, step), {{"class", "tick-label"}});
    }
    for (const double level : levels) {
        svg.element("line", {{"class", "contour-level"}, {"x1", num(kBarLeft)}, {"y1", num(z(level))},
                             {"x2", num(kBarLeft + kBarWidth)}, {"y2", num(z(level))}, {"stroke", "#ffffff"}});
    }
    svg.text(kBarLeft, kTop - 10, label, {{"class", "axis-label"}});
    svg.close();
}

}  // namespace

std::string plot_surface(const Engine& engine, std::string_view input_a, std::string_view input_b,
                         std::string_view output, std::span<const double> fixed_inputs,
                         const SurfaceOptions& options) {
    const std::size_t a = require_input(engine, input_a);
    const std::size_t b = require_input(engine, input_b);
    const std::size_t o = require_output(engine, output);
    if (a == b) throw Error("", "", "a surface needs two different inputs, got '" + std::string(input_a) + "' twice");
    require_input_count(engine, fixed_inputs.size());
    const InputVariable& va = engine.inputs()[a];
    const InputVariable& vb = engine.inputs()[b];
    const OutputVariable& vo = engine.outputs()[o];

    const std::size_t n = static_cast<std::size_t>(std::max(2, options.grid));
    const std::vector<double> xs = centres(va.range, n);
    const std::vector<double> ys = centres(vb.range, n);
    std::vector<double> values(n * n);
    std::vector<double> in(fixed_inputs.begin(), fixed_inputs.end());
    std::vector<double> out(engine.outputs().size());
    Workspace workspace = engine.make_workspace();
    double z_min = std::numeric_limits<double>::infinity();
    double z_max = -z_min;
    for (std::size_t j = 0; j < n; ++j) {
        for (std::size_t i = 0; i < n; ++i) {
            in[a] = xs[i];
            in[b] = ys[j];
            engine.evaluate(in, out, workspace);
            values[j * n + i] = out[o];
            if (std::isfinite(out[o])) {
                z_min = std::min(z_min, out[o]);
                z_max = std::max(z_max, out[o]);
            }
        }
    }
    if (!(z_min <= z_max)) z_min = z_max = 0.0;  // nothing fired anywhere
    if (z_max - z_min < 1e-12 * std::max(1.0, std::abs(z_max))) {
        z_min -= 0.5;
        z_max += 0.5;
    }

    const Scale x{va.range.min, va.range.max, kLeft, kRight};
    const Scale y{vb.range.min, vb.range.max, kBottom, kTop};
    const Scale z{z_min, z_max, kBottom, kTop};
    std::string title = vo.name + " over " + va.name + " and " + vb.name;
    std::string held;
    for (std::size_t k = 0; k < engine.inputs().size(); ++k) {
        if (k == a || k == b) continue;
        held.append(held.empty() ? "" : ", ").append(engine.inputs()[k].name).append(" = ").append(tick_label(in[k], 1e-9));
    }

    SvgWriter svg(kWidth, kHeight, title);
    svg.text(kLeft, 18, title, {{"class", "title"}, {"font-weight", "bold"}});
    if (!held.empty()) svg.text(kLeft, 32, held, {{"class", "fixed-inputs"}});
    open_panel(svg, "surface", x, y);
    svg.open("g", {{"class", "cells"}, {"shape-rendering", "crispEdges"}});
    const double cell_w = (kRight - kLeft) / static_cast<double>(n);
    const double cell_h = (kBottom - kTop) / static_cast<double>(n);
    for (std::size_t j = 0; j < n; ++j) {
        for (std::size_t i = 0; i < n; ++i) {
            const double v = values[j * n + i];
            // Overlap by a fraction of a pixel so that anti-aliasing leaves no seams.
            svg.element("rect", {{"class", "cell"}, {"x", num(kLeft + cell_w * static_cast<double>(i))},
                                 {"y", num(kBottom - cell_h * static_cast<double>(j + 1))},
                                 {"width", num(cell_w + 0.3)}, {"height", num(cell_h + 0.3)},
                                 {"fill", std::isfinite(v) ? sequential_colour((v - z_min) / (z_max - z_min)) : kMissingColour},
                                 {"data-value", precise(v)}});
        }
    }
    svg.close();

    std::vector<double> levels;
    if (options.contour_levels > 0) {
        for (const double level : nice_ticks(z_min, z_max, options.contour_levels)) {
            if (level > z_min && level < z_max) levels.push_back(level);
        }
    }
    svg.open("g", {{"class", "contours"}, {"fill", "none"}, {"stroke", "#ffffff"}, {"stroke-width", "1"}});
    for (const double level : levels) {
        std::string d;
        for (const Segment& s : contour_segments(values, xs, ys, level)) {
            d.append(d.empty() ? "M" : " M").append(num(x(s.a.x))).append(" ").append(num(y(s.a.y)));
            d.append(" L").append(num(x(s.b.x))).append(" ").append(num(y(s.b.y)));
        }
        if (!d.empty()) svg.element("path", {{"class", "contour"}, {"data-level", num(level)}, {"d", d}});
    }
    svg.close();
    svg.element("rect", {{"x", num(kLeft)}, {"y", num(kTop)}, {"width", num(kRight - kLeft)},
                         {"height", num(kBottom - kTop)}, {"fill", "none"}, {"stroke", "#333333"}});
    draw_x_axis(svg, x, kBottom, axis_label(va.name, va.unit));
    draw_y_axis(svg, y, kLeft, axis_label(vb.name, vb.unit));
    svg.close();
    draw_colour_scale(svg, z, levels, axis_label(vo.name, vo.unit));
    return svg.finish();
}

}  // namespace fuzzy::plot
