#pragma once
// Text helpers shared by the marine SVG plots (svg_plot.cpp, time_series_plot.cpp).

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

namespace marine::detail {

/// A tick spacing of 1, 2 or 5 times a power of ten giving about `target` ticks over `span`
/// (a zero span, one flat series, counts as 1e-9 so the logarithm stays finite).
inline double nice_step(double span, int target) {
    const double raw = std::max(span, 1e-9) / target;
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0}) {
        if (m * mag >= raw) return m * mag;
    }
    return 10.0 * mag;
}

/// Fixed-point label text.
inline std::string fmt(double v, int precision = 2) {
    if (std::abs(v) < 0.5 * std::pow(10.0, -precision)) v = 0.0;  // no "-0" labels
    std::ostringstream s;
    s << std::fixed << std::setprecision(precision) << v;
    return s.str();
}

/// `text` with the characters XML gives meaning to escaped.
inline std::string escape(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '&': out += "&amp;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

}  // namespace marine::detail
