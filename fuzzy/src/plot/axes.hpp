#pragma once

// Linear data-to-pixel scales, "nice" tick values, and axes drawn with an SvgWriter.

#include <string>
#include <string_view>
#include <vector>

#include "plot/svg_writer.hpp"

namespace fuzzy::plot {

/// Maps [domain_min, domain_max] linearly onto [px_min, px_max] (px_min may exceed px_max, as
/// for a y axis that grows upwards).
struct Scale {
    double domain_min = 0.0;
    double domain_max = 1.0;
    double px_min = 0.0;
    double px_max = 1.0;

    [[nodiscard]] double operator()(double value) const noexcept {
        return px_min + (value - domain_min) / (domain_max - domain_min) * (px_max - px_min);
    }
};

/// About `target` round values (1, 2 or 5 times a power of ten apart) within [min, max].
[[nodiscard]] std::vector<double> nice_ticks(double min, double max, int target = 6);

/// A tick label: up to 6 significant digits, "0" for values within rounding of zero.
[[nodiscard]] std::string tick_label(double value, double step);

/// "name (unit)", or "name" without a unit.
[[nodiscard]] std::string axis_label(std::string_view name, std::string_view unit);

/// Opens `<g class="panel ..." data-x-domain data-x-px data-y-domain data-y-px>` for a
/// drawing area; the caller closes it.
void open_panel(SvgWriter& svg, std::string_view extra_class, const Scale& x, const Scale& y);

/// A horizontal axis at pixel row `y_px` with ticks, tick labels and (when not empty) `label`
/// centred below.
void draw_x_axis(SvgWriter& svg, const Scale& x, double y_px, std::string_view label,
                 int tick_target = 6);

/// A vertical axis at pixel column `x_px` with ticks, tick labels and a rotated `label`.
void draw_y_axis(SvgWriter& svg, const Scale& y, double x_px, std::string_view label,
                 int tick_target = 5);

}  // namespace fuzzy::plot
