#include "marine/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "svg_text.hpp"

namespace marine {

namespace {

using detail::escape;
using detail::fmt;
using detail::nice_step;

struct Box {
    double x0 = std::numeric_limits<double>::infinity();
    double y0 = std::numeric_limits<double>::infinity();
    double x1 = -std::numeric_limits<double>::infinity();
    double y1 = -std::numeric_limits<double>::infinity();
    void add(const Eigen::Vector2d& p) {
        if (!p.allFinite()) return;
        x0 = std::min(x0, p.x());
        y0 = std::min(y0, p.y());
        x1 = std::max(x1, p.x());
        y1 = std::max(y1, p.y());
    }
    [[nodiscard]] bool valid() const { return x0 <= x1 && y0 <= y1; }
};

/// Maps a world box onto a pixel rectangle with equal scales on both axes (y up).
struct Panel {
    double px = 0, py = 0, pw = 0, ph = 0;  // pixel rectangle
    Box world;
    double scale = 1, ox = 0, oy = 0;

    void fit() {
        const double ww = std::max(world.x1 - world.x0, 1e-6);
        const double wh = std::max(world.y1 - world.y0, 1e-6);
        scale = std::min(pw / ww, ph / wh);
        ox = px + 0.5 * (pw - scale * ww) - scale * world.x0;
        oy = py + 0.5 * (ph - scale * wh) + scale * world.y1;
        // Widen the world box to the whole panel so grid lines span it.
        world.x0 = (px - ox) / scale;
        world.x1 = (px + pw - ox) / scale;
        world.y1 = (oy - py) / scale;
        world.y0 = (oy - py - ph) / scale;
    }
    [[nodiscard]] double X(double x) const { return ox + scale * x; }
    [[nodiscard]] double Y(double y) const { return oy - scale * y; }
};

const char* const kRunColours[] = {"#1f4e9c", "#2a7fd4", "#17a2b8", "#28a745", "#7cb518",
                                   "#c9a400", "#e07b00", "#d9480f", "#c2255c", "#862e9c",
                                   "#5f3dc4"};
const char* const kObstacleColours[] = {"#d62728", "#9467bd", "#8c564b", "#e377c2"};

class Writer {
public:
    Writer(std::span<const SimulationResult> runs, const PlotOptions& options)
        : runs_(runs), options_(options) {}

    std::string render() {
        const SimulationResult& first = runs_.front();
        const bool has_obstacles = !first.scenario.obstacles.empty();
        const bool zoom = options_.zoom && has_obstacles && first.summary.min_distance_nm;
        const double width = zoom ? 1400 : 900;
        const double height = 700;
        out_ << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\""
             << height << "\" viewBox=\"0 0 " << width << ' ' << height
             << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
        out_ << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
        const std::string title = options_.title.empty() ? first.scenario.name : options_.title;
        out_ << "<text x=\"20\" y=\"28\" font-size=\"18\" font-weight=\"bold\">" << escape(title)
             << "</text>\n";

        Panel overview{60, 50, 820, 560, overview_box(), 1, 0, 0};
        overview.fit();
        draw_panel(overview, "overview", options_.time_mark_min, "x (nm)", "y (nm)");
        if (zoom) {
            const ObstacleSummary& cpa = closest(first);
            const Eigen::Vector2d c = 0.5 * (cpa.own_at_min + cpa.obstacle_at_min);
            const double h = options_.zoom_half_width_nm;
            Box b;
            b.add(c - Eigen::Vector2d(h, h));
            b.add(c + Eigen::Vector2d(h, h));
            Panel close{950, 50, 430, 560, b, 1, 0, 0};
            close.fit();
            draw_panel(close, "zoom", options_.zoom_time_mark_min, "x (nm)", "");
            out_ << "<text x=\"950\" y=\"44\" font-weight=\"bold\">close-up at the closest approach"
                 << "</text>\n";
            // Where the close-up sits in the overview.
            out_ << "<rect x=\"" << fmt(overview.X(b.x0)) << "\" y=\"" << fmt(overview.Y(b.y1))
                 << "\" width=\"" << fmt(overview.scale * (b.x1 - b.x0)) << "\" height=\""
                 << fmt(overview.scale * (b.y1 - b.y0))
                 << "\" fill=\"none\" stroke=\"#444\" stroke-dasharray=\"3 2\"/>\n";
        }
        legend(60, 662);
        out_ << "</svg>\n";
        return out_.str();
    }

private:
    static const ObstacleSummary& closest(const SimulationResult& r) {
        const auto& o = r.summary.obstacles;
        return *std::min_element(o.begin(), o.end(), [](const auto& a, const auto& b) {
            return a.min_distance_nm < b.min_distance_nm;
        });
    }

    Box overview_box() const {
        Box b;
        for (const SimulationResult& r : runs_) {
            for (const auto& w : r.scenario.waypoints) b.add(w);
            for (const Sample& s : r.samples) b.add({s.ship.x_nm, s.ship.y_nm});
            for (const ObstacleSpec& o : r.scenario.obstacles) {
                b.add(o.position_nm);
                // Obstacles may sail far away; show them only while the own ship is at sea,
                // but clamp to a sensible frame around the own track.
                b.add(o.position_at(std::min(r.summary.time_min, 30.0)));
            }
        }
        const double pad = std::max(1.0, 0.08 * std::max(b.x1 - b.x0, b.y1 - b.y0));
        b.x0 -= pad;
        b.y0 -= pad;
        b.x1 += pad;
        b.y1 += pad;
        return b;
    }

    void polyline(const Panel& p, const std::vector<Eigen::Vector2d>& pts, const std::string& style) {
        out_ << "<polyline fill=\"none\" " << style << " points=\"";
        for (const auto& q : pts) out_ << fmt(p.X(q.x())) << ',' << fmt(p.Y(q.y())) << ' ';
        out_ << "\"/>\n";
    }

    void draw_panel(const Panel& p, const std::string& id, double mark_min,
                    const std::string& xlabel, const std::string& ylabel) {
        const SimulationResult& first = runs_.front();
        out_ << "<clipPath id=\"clip-" << id << "\"><rect x=\"" << p.px << "\" y=\"" << p.py
             << "\" width=\"" << p.pw << "\" height=\"" << p.ph << "\"/></clipPath>\n";
        out_ << "<g clip-path=\"url(#clip-" << id << ")\">\n";
        out_ << "<rect x=\"" << p.px << "\" y=\"" << p.py << "\" width=\"" << p.pw << "\" height=\""
             << p.ph << "\" fill=\"#f4f6f8\"/>\n";
        regions(p, first.scenario);
        grid(p);
        // Track and waypoints.
        polyline(p, first.scenario.waypoints,
                 "stroke=\"#333\" stroke-width=\"1.5\" stroke-dasharray=\"8 4\"");
        for (std::size_t i = 0; i < first.scenario.waypoints.size(); ++i) {
            const auto& w = first.scenario.waypoints[i];
            out_ << "<circle cx=\"" << fmt(p.X(w.x())) << "\" cy=\"" << fmt(p.Y(w.y()))
                 << "\" r=\"5\" fill=\"white\" stroke=\"#000\" stroke-width=\"1.5\"/>\n";
            out_ << "<text x=\"" << fmt(p.X(w.x()) + 7) << "\" y=\"" << fmt(p.Y(w.y()) - 7)
                 << "\">WP" << i + 1 << "</text>\n";
        }
        // Obstacles (of the first run; runs of one family share them).
        for (std::size_t i = 0; i < first.scenario.obstacles.size(); ++i) {
            const ObstacleSpec& o = first.scenario.obstacles[i];
            const std::string colour = kObstacleColours[i % 4];
            std::vector<Eigen::Vector2d> pts;
            for (const Sample& s : first.samples) pts.push_back(o.position_at(s.time_min));
            polyline(p, pts, "stroke=\"" + colour + "\" stroke-width=\"2\"");
            marks(p, pts, first.samples, mark_min, colour);
            const auto q = o.position_nm;
            out_ << "<rect x=\"" << fmt(p.X(q.x()) - 5) << "\" y=\"" << fmt(p.Y(q.y()) - 5)
                 << "\" width=\"10\" height=\"10\" fill=\"" << colour << "\"/>\n";
            out_ << "<text x=\"" << fmt(p.X(q.x()) + 8) << "\" y=\"" << fmt(p.Y(q.y()) + 14)
                 << "\" fill=\"" << colour << "\">" << escape(o.name) << "</text>\n";
        }
        // Own paths.
        for (std::size_t r = 0; r < runs_.size(); ++r) {
            const std::string colour = kRunColours[r % 11];
            std::vector<Eigen::Vector2d> pts;
            for (const Sample& s : runs_[r].samples) pts.emplace_back(s.ship.x_nm, s.ship.y_nm);
            polyline(p, pts, "stroke=\"" + colour + "\" stroke-width=\"2\"");
            if (runs_.size() == 1) marks(p, pts, runs_[r].samples, mark_min, colour);
            const auto& s0 = runs_[r].scenario.start_nm;
            out_ << "<circle cx=\"" << fmt(p.X(s0.x())) << "\" cy=\"" << fmt(p.Y(s0.y()))
                 << "\" r=\"4\" fill=\"" << colour << "\"/>\n";
        }
        // Closest points of approach.
        for (std::size_t i = 0; i < first.summary.obstacles.size(); ++i) {
            const ObstacleSummary& o = first.summary.obstacles[i];
            const double safety = first.scenario.safety_radius_nm;
            out_ << "<circle cx=\"" << fmt(p.X(o.obstacle_at_min.x())) << "\" cy=\""
                 << fmt(p.Y(o.obstacle_at_min.y())) << "\" r=\"" << fmt(p.scale * safety)
                 << "\" fill=\"none\" stroke=\"#d62728\" stroke-dasharray=\"4 3\"/>\n";
            out_ << "<line x1=\"" << fmt(p.X(o.own_at_min.x())) << "\" y1=\""
                 << fmt(p.Y(o.own_at_min.y())) << "\" x2=\"" << fmt(p.X(o.obstacle_at_min.x()))
                 << "\" y2=\"" << fmt(p.Y(o.obstacle_at_min.y()))
                 << "\" stroke=\"#000\" stroke-width=\"1.5\"/>\n";
            out_ << "<text x=\"" << fmt(p.X(o.own_at_min.x()) + 8) << "\" y=\""
                 << fmt(p.Y(o.own_at_min.y()) + 18) << "\" font-weight=\"bold\">CPA "
                 << fmt(o.min_distance_nm) << " nm at t = " << fmt(o.time_of_min_min, 1)
                 << " min</text>\n";
        }
        out_ << "</g>\n";
        out_ << "<rect x=\"" << p.px << "\" y=\"" << p.py << "\" width=\"" << p.pw << "\" height=\""
             << p.ph << "\" fill=\"none\" stroke=\"#333\"/>\n";
        out_ << "<text x=\"" << p.px + p.pw / 2 << "\" y=\"" << p.py + p.ph + 26
             << "\" text-anchor=\"middle\">" << xlabel << "</text>\n";
        if (!ylabel.empty()) {
            out_ << "<text x=\"16\" y=\"" << p.py + p.ph / 2 << "\" transform=\"rotate(-90 16 "
                 << p.py + p.ph / 2 << ")\" text-anchor=\"middle\">" << ylabel << "</text>\n";
        }
    }

    void regions(const Panel& p, const Scenario& sc) {
        const double safe = sc.track.safe_half_width_nm;
        const double outer = safe + sc.track.danger_width_nm;
        for (std::size_t i = 0; i + 1 < sc.waypoints.size(); ++i) {
            const Eigen::Vector2d a = sc.waypoints[i], b = sc.waypoints[i + 1];
            const Eigen::Vector2d dir = (b - a).normalized();
            const Eigen::Vector2d n(-dir.y(), dir.x());
            for (auto [w, colour] : {std::pair{outer, "#f8d7da"}, std::pair{safe, "#d4edda"}}) {
                std::vector<Eigen::Vector2d> quad{a + w * n, b + w * n, b - w * n, a - w * n};
                out_ << "<polygon fill=\"" << colour << "\" fill-opacity=\"0.7\" points=\"";
                for (const auto& q : quad) out_ << fmt(p.X(q.x())) << ',' << fmt(p.Y(q.y())) << ' ';
                out_ << "\"/>\n";
            }
        }
    }

    void grid(const Panel& p) {
        const double step = nice_step(std::max(p.world.x1 - p.world.x0, p.world.y1 - p.world.y0), 8);
        for (double x = std::ceil(p.world.x0 / step) * step; x <= p.world.x1; x += step) {
            out_ << "<line x1=\"" << fmt(p.X(x)) << "\" y1=\"" << p.py << "\" x2=\"" << fmt(p.X(x))
                 << "\" y2=\"" << p.py + p.ph << "\" stroke=\"#bbb\" stroke-width=\"0.5\"/>\n";
            out_ << "<text x=\"" << fmt(p.X(x)) << "\" y=\"" << p.py + p.ph - 4
                 << "\" text-anchor=\"middle\" fill=\"#555\" font-size=\"10\">" << fmt(x, step < 1 ? 1 : 0)
                 << "</text>\n";
        }
        for (double y = std::ceil(p.world.y0 / step) * step; y <= p.world.y1; y += step) {
            out_ << "<line x1=\"" << p.px << "\" y1=\"" << fmt(p.Y(y)) << "\" x2=\"" << p.px + p.pw
                 << "\" y2=\"" << fmt(p.Y(y)) << "\" stroke=\"#bbb\" stroke-width=\"0.5\"/>\n";
            out_ << "<text x=\"" << p.px + 4 << "\" y=\"" << fmt(p.Y(y) - 3)
                 << "\" fill=\"#555\" font-size=\"10\">" << fmt(y, step < 1 ? 1 : 0) << "</text>\n";
        }
    }

    void marks(const Panel& p, const std::vector<Eigen::Vector2d>& pts,
               const std::vector<Sample>& samples, double every_min, const std::string& colour) {
        double next = every_min;
        for (std::size_t i = 0; i < pts.size() && i < samples.size(); ++i) {
            if (samples[i].time_min + 1e-9 < next) continue;
            next += every_min;
            out_ << "<circle cx=\"" << fmt(p.X(pts[i].x())) << "\" cy=\"" << fmt(p.Y(pts[i].y()))
                 << "\" r=\"3\" fill=\"white\" stroke=\"" << colour << "\"/>\n";
            out_ << "<text x=\"" << fmt(p.X(pts[i].x()) + 4) << "\" y=\"" << fmt(p.Y(pts[i].y()) - 4)
                 << "\" fill=\"" << colour << "\" font-size=\"9\">" << fmt(samples[i].time_min, 0)
                 << "</text>\n";
        }
    }

    void legend(double x, double y) {
        double cx = x;
        auto item = [&](const std::string& colour, const std::string& text, bool box) {
            if (box) {
                out_ << "<rect x=\"" << cx << "\" y=\"" << y - 9 << "\" width=\"14\" height=\"10\" fill=\""
                     << colour << "\"/>\n";
            } else {
                out_ << "<line x1=\"" << cx << "\" y1=\"" << y - 4 << "\" x2=\"" << cx + 14 << "\" y2=\""
                     << y - 4 << "\" stroke=\"" << colour << "\" stroke-width=\"3\"/>\n";
            }
            out_ << "<text x=\"" << cx + 18 << "\" y=\"" << y << "\">" << escape(text) << "</text>\n";
            cx += 26 + 7.0 * static_cast<double>(text.size());
            if (cx > x + 760) {
                cx = x;
                y += 18;
            }
        };
        item("#d4edda", "safe region", true);
        item("#f8d7da", "danger region", true);
        item("#333", "track", false);
        for (std::size_t r = 0; r < runs_.size(); ++r) {
            const std::string label = r < options_.labels.size() ? options_.labels[r]
                                      : runs_.size() == 1        ? std::string("own ship")
                                                                 : runs_[r].scenario.name;
            item(kRunColours[r % 11], label, false);
        }
        for (std::size_t i = 0; i < runs_.front().scenario.obstacles.size(); ++i) {
            item(kObstacleColours[i % 4], runs_.front().scenario.obstacles[i].name, false);
        }
        out_ << "<text x=\"" << x << "\" y=\"" << y + 20 << "\" fill=\"#555\">"
             << "time marks in minutes; dashed circle: safety radius "
             << fmt(runs_.front().scenario.safety_radius_nm) << " nm around the obstacle at the CPA"
             << "</text>\n";
    }

    std::span<const SimulationResult> runs_;
    const PlotOptions& options_;
    std::ostringstream out_;
};

}  // namespace

std::string render_svg(std::span<const SimulationResult> runs, const PlotOptions& options) {
    if (runs.empty()) {
        return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"10\" height=\"10\"/>\n";
    }
    return Writer(runs, options).render();
}

}  // namespace marine
