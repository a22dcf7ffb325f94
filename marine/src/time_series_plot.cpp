#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <vector>

#include "marine/angles.hpp"
#include "marine/svg_plot.hpp"
#include "svg_text.hpp"

namespace marine {

namespace {

using detail::escape;
using detail::fmt;
using detail::nice_step;

struct Series {
    const char* name;
    const char* label;
    const char* colour;
    const char* dash;
    std::vector<double> deg;
};

// Headings are unwrapped along the run so a pass through +-180 deg draws no vertical jump.
std::vector<double> unwrapped_deg(const std::vector<Sample>& samples, double Sample::*field) {
    std::vector<double> out;
    out.reserve(samples.size());
    double previous = 0.0;
    for (const Sample& s : samples) {
        const double v = s.*field;
        previous = out.empty() ? v : previous + angle_diff_rad(v, previous);
        out.push_back(rad_to_deg(previous));
    }
    return out;
}

class Chart {
public:
    Chart(std::ostringstream& out, double px, double py, double pw, double ph, double t0, double t1)
        : out_(out), px_(px), py_(py), pw_(pw), ph_(ph), t0_(t0), t1_(std::max(t1, t0 + 1e-6)) {}

    void set_range(const std::vector<const Series*>& series, double floor_span) {
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (const Series* s : series) {
            for (double v : s->deg) {
                if (!std::isfinite(v)) continue;
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
        }
        if (!(lo <= hi)) lo = hi = 0.0;
        const double mid = 0.5 * (lo + hi);
        const double span = std::max(hi - lo, floor_span);
        step_ = nice_step(span * 1.1, 6);
        y0_ = std::floor((mid - 0.55 * span) / step_) * step_;
        y1_ = std::ceil((mid + 0.55 * span) / step_) * step_;
    }
    [[nodiscard]] double X(double t) const { return px_ + pw_ * (t - t0_) / (t1_ - t0_); }
    [[nodiscard]] double Y(double v) const { return py_ + ph_ * (y1_ - v) / (y1_ - y0_); }

    void background() {
        out_ << "<rect x=\"" << px_ << "\" y=\"" << py_ << "\" width=\"" << pw_ << "\" height=\"" << ph_
             << "\" fill=\"#f8f9fa\"/>\n";
    }

    void frame(const std::string& ylabel, bool xlabel) {
        out_ << "<rect x=\"" << px_ << "\" y=\"" << py_ << "\" width=\"" << pw_ << "\" height=\"" << ph_
             << "\" fill=\"none\" stroke=\"#333\"/>\n";
        const double tstep = nice_step(t1_ - t0_, 10);
        for (double t = std::ceil(t0_ / tstep) * tstep; t <= t1_ + 1e-9; t += tstep) {
            out_ << "<line x1=\"" << fmt(X(t)) << "\" y1=\"" << py_ << "\" x2=\"" << fmt(X(t)) << "\" y2=\""
                 << py_ + ph_ << "\" stroke=\"#ccc\" stroke-width=\"0.5\"/>\n";
            out_ << "<text class=\"tick\" x=\"" << fmt(X(t)) << "\" y=\"" << py_ + ph_ + 14
                 << "\" text-anchor=\"middle\" font-size=\"10\" fill=\"#555\">" << fmt(t, 0) << "</text>\n";
        }
        for (double v = y0_; v <= y1_ + 1e-9; v += step_) {
            out_ << "<line x1=\"" << px_ << "\" y1=\"" << fmt(Y(v)) << "\" x2=\"" << px_ + pw_ << "\" y2=\""
                 << fmt(Y(v)) << "\" stroke=\"" << (std::abs(v) < 1e-9 ? "#888" : "#ccc")
                 << "\" stroke-width=\"0.5\"/>\n";
            out_ << "<text class=\"tick\" x=\"" << px_ - 6 << "\" y=\"" << fmt(Y(v) + 4)
                 << "\" text-anchor=\"end\" font-size=\"10\" fill=\"#555\">" << fmt(v, step_ < 1 ? 1 : 0)
                 << "</text>\n";
        }
        out_ << "<text class=\"axis-label\" x=\"18\" y=\"" << py_ + ph_ / 2 << "\" transform=\"rotate(-90 18 "
             << py_ + ph_ / 2 << ")\" text-anchor=\"middle\">" << escape(ylabel) << "</text>\n";
        if (xlabel) {
            out_ << "<text class=\"axis-label\" x=\"" << px_ + pw_ / 2 << "\" y=\"" << py_ + ph_ + 32
                 << "\" text-anchor=\"middle\">time (min)</text>\n";
        }
    }

    void shade_avoidance(const std::vector<Sample>& samples) {
        for (std::size_t i = 0; i < samples.size();) {
            if (!samples[i].avoiding) {
                ++i;
                continue;
            }
            std::size_t j = i;
            while (j + 1 < samples.size() && samples[j + 1].avoiding) ++j;
            const double a = X(samples[i].time_min);
            const double b = X(samples[std::min(j + 1, samples.size() - 1)].time_min);
            out_ << "<rect class=\"avoiding\" x=\"" << fmt(a) << "\" y=\"" << py_ << "\" width=\""
                 << fmt(std::max(b - a, 0.5)) << "\" height=\"" << ph_ << "\" fill=\"#fff3cd\"/>\n";
            i = j + 1;
        }
    }

    void draw(const Series& s, const std::vector<Sample>& samples) {
        out_ << "<polyline class=\"series " << s.name << "\" fill=\"none\" stroke=\"" << s.colour
             << "\" stroke-width=\"1.8\"" << (s.dash[0] != '\0' ? std::string(" stroke-dasharray=\"") + s.dash + "\"" : "")
             << " points=\"";
        for (std::size_t i = 0; i < samples.size() && i < s.deg.size(); ++i) {
            if (!std::isfinite(s.deg[i])) continue;
            out_ << fmt(X(samples[i].time_min)) << ',' << fmt(Y(std::clamp(s.deg[i], y0_, y1_))) << ' ';
        }
        out_ << "\"/>\n";
    }

private:
    std::ostringstream& out_;
    double px_, py_, pw_, ph_, t0_, t1_;
    double y0_ = -1.0, y1_ = 1.0, step_ = 1.0;
};

}  // namespace

std::string render_time_series_svg(const SimulationResult& run) {
    const std::vector<Sample>& samples = run.samples;
    Series psi_tk{"psi_tk", "psi_tk: track-keeping heading", "#1f77b4", "", unwrapped_deg(samples, &Sample::psi_tk_rad)};
    Series psi_d{"psi_d", "psi_d: desired heading", "#000000", "6 3", unwrapped_deg(samples, &Sample::psi_d_rad)};
    Series psi_ca{"psi_ca", "psi_ca: avoidance offset", "#d62728", "", {}};
    Series rudder{"rudder", "rudder angle", "#2ca02c", "", {}};
    for (const Sample& s : samples) {
        psi_ca.deg.push_back(rad_to_deg(s.psi_ca_rad));
        rudder.deg.push_back(rad_to_deg(s.ship.rudder_rad));
    }
    const double t0 = samples.empty() ? 0.0 : samples.front().time_min;
    const double t1 = samples.empty() ? 1.0 : samples.back().time_min;

    std::ostringstream out;
    const double width = 980, height = 560;
    out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
        << "\" viewBox=\"0 0 " << width << ' ' << height << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
    out << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
    out << "<text class=\"title\" x=\"20\" y=\"26\" font-size=\"16\" font-weight=\"bold\">" << escape(run.scenario.name)
        << ": headings and rudder over time</text>\n";

    Chart top(out, 70, 45, 880, 270, t0, t1);
    top.set_range({&psi_tk, &psi_d, &psi_ca}, 20.0);
    top.background();
    top.shade_avoidance(samples);
    top.frame("angle (deg)", false);
    for (const Series* s : {&psi_tk, &psi_ca, &psi_d}) top.draw(*s, samples);

    Chart bottom(out, 70, 345, 880, 140, t0, t1);
    bottom.set_range({&rudder}, 10.0);
    bottom.background();
    bottom.shade_avoidance(samples);
    bottom.frame("rudder (deg)", true);
    bottom.draw(rudder, samples);

    double x = 70;
    const double y = 538;
    for (const Series* s : {&psi_tk, &psi_ca, &psi_d, &rudder}) {
        out << "<line x1=\"" << x << "\" y1=\"" << y - 4 << "\" x2=\"" << x + 22 << "\" y2=\"" << y - 4
            << "\" stroke=\"" << s->colour << "\" stroke-width=\"2\""
            << (s->dash[0] != '\0' ? std::string(" stroke-dasharray=\"") + s->dash + "\"" : "") << "/>\n";
        out << "<text class=\"legend\" x=\"" << x + 27 << "\" y=\"" << y << "\">" << escape(s->label) << "</text>\n";
        x += 34 + 7.0 * static_cast<double>(std::string(s->label).size());
    }
    out << "<rect x=\"" << x << "\" y=\"" << y - 10 << "\" width=\"14\" height=\"10\" fill=\"#fff3cd\" stroke=\"#ccc\"/>\n";
    out << "<text class=\"legend\" x=\"" << x + 19 << "\" y=\"" << y << "\">avoidance mode</text>\n";
    out << "</svg>\n";
    return out.str();
}

}  // namespace marine
