#include "defuzzifier/piecewise_linear.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace fuzzy::detail {
namespace {

// Scratch bounds: plenty for rule bases people write (a breakpoint per vertex and per level
// crossing of each implied term); beyond them the defuzzifiers fall back to sampling.
constexpr std::size_t kMaxBreakpoints = 512;
constexpr std::size_t kMaxTerms = 64;

struct LinearPiece {
    double x0, y0, x1, y1;
};

struct Line {
    double y0;     // value at the left end of the interval
    double slope;
};

// Calls visit(piece) for each linear piece of the aggregated set over [minimum, maximum], left
// to right, when the set is exactly piecewise linear: every term piecewise linear, Minimum or
// AlgebraicProduct implication, Maximum aggregation. Returns false otherwise, or when the set
// has more pieces than the fixed scratch space holds. Allocates nothing.
template <class Visitor>
bool for_each_linear_piece(const FuzzyOutput& output, double minimum, double maximum, Visitor&& visit) {
    if (!(output.aggregation == SNorm::maximum()) || output.terms.size() > kMaxTerms || !(minimum < maximum)) {
        return false;
    }
    const auto min_implication = TNorm::minimum().function();
    const auto product_implication = TNorm::algebraic_product().function();
    std::array<double, kMaxBreakpoints> xs;
    std::size_t n = 0;
    const auto add = [&](double x) {
        if (x > minimum && x < maximum && n < kMaxBreakpoints) xs[n++] = x;
        return n < kMaxBreakpoints;
    };
    xs[n++] = minimum;
    xs[n++] = maximum;
    for (const ActivatedTerm& activated : output.terms) {
        const auto vertices = activated.term->vertices();
        if (vertices.empty()) return false;
        if (activated.implication != min_implication && activated.implication != product_implication) return false;
        for (std::size_t v = 0; v < vertices.size(); ++v) {
            if (!add(vertices[v].x)) return false;
            // Clipping at the degree adds a corner where a segment crosses that level.
            if (activated.implication == min_implication && v + 1 < vertices.size()) {
                const Vertex& a = vertices[v];
                const Vertex& b = vertices[v + 1];
                const double w = activated.degree;
                if ((a.y < w && b.y > w) || (a.y > w && b.y < w)) {
                    if (!add(a.x + (w - a.y) * (b.x - a.x) / (b.y - a.y))) return false;
                }
            }
        }
    }
    std::sort(xs.begin(), xs.begin() + static_cast<std::ptrdiff_t>(n));
    n = static_cast<std::size_t>(std::unique(xs.begin(), xs.begin() + static_cast<std::ptrdiff_t>(n)) - xs.begin());

    std::array<Line, kMaxTerms> lines;
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const double x0 = xs[i];
        const double x1 = xs[i + 1];
        const double width = x1 - x0;
        // Inside (x0, x1) every implied term is one line (jumps happen only at breakpoints):
        // two interior samples give it exactly.
        const double p = x0 + width / 3.0;
        const double q = x0 + 2.0 * width / 3.0;
        // Breakpoints a few ulps apart (a clipping corner landing on another term's corner up
        // to rounding) leave no room for two distinct samples: the slope would be 0/0. Such an
        // interval holds no area worth the name (width * height, both tiny); skip it.
        if (!(x0 < p && p < q && q < x1)) continue;
        for (std::size_t t = 0; t < output.terms.size(); ++t) {
            const double yp = output.terms[t].membership(p);
            const double yq = output.terms[t].membership(q);
            const double slope = (yq - yp) / (q - p);
            lines[t] = Line{yp - slope * (p - x0), slope};
        }
        // Walk the upper envelope (a convex chain) from left to right.
        double x = x0;
        while (x < x1) {
            // The line that leads right of x: the steepest of those (nearly) highest at x. Near
            // ties matter: at a crossing that rounding puts a hair left of x, the line that is
            // about to win must be taken now, or its crossing would seem to lie behind us.
            constexpr double kTie = 1e-12;
            double highest = -1.0;
            for (std::size_t t = 0; t < output.terms.size(); ++t) {
                highest = std::max(highest, lines[t].y0 + lines[t].slope * (x - x0));
            }
            std::size_t best = output.terms.size();
            double best_y = 0.0;
            for (std::size_t t = 0; t < output.terms.size(); ++t) {
                const double y = lines[t].y0 + lines[t].slope * (x - x0);
                if (y >= highest - kTie && (best == output.terms.size() || lines[t].slope > lines[best].slope)) {
                    best = t;
                    best_y = y;
                }
            }
            if (best == output.terms.size()) return false;  // no finite line: sample instead
            double next = x1;
            for (std::size_t t = 0; t < output.terms.size(); ++t) {
                if (lines[t].slope <= lines[best].slope) continue;
                const double y = lines[t].y0 + lines[t].slope * (x - x0);
                const double crossing = x + (best_y - y) / (lines[t].slope - lines[best].slope);
                if (crossing > x && crossing < next) next = crossing;
            }
            const double y_end = lines[best].y0 + lines[best].slope * (next - x0);
            visit(LinearPiece{x, std::max(best_y, 0.0), next, std::max(y_end, 0.0)});
            x = next;
        }
    }
    return true;
}

}  // namespace

bool exact_moments(const FuzzyOutput& output, double minimum, double maximum, double& area,
                   double& moment) noexcept {
    area = 0.0;
    moment = 0.0;
    return for_each_linear_piece(output, minimum, maximum, [&](const LinearPiece& piece) {
        const double h = piece.x1 - piece.x0;
        area += 0.5 * (piece.y0 + piece.y1) * h;
        moment += h * (piece.x0 * (2.0 * piece.y0 + piece.y1) + piece.x1 * (piece.y0 + 2.0 * piece.y1)) / 6.0;
    });
}

bool exact_bisector(const FuzzyOutput& output, double minimum, double maximum, double& x) noexcept {
    double area = 0.0;
    double moment = 0.0;
    if (!exact_moments(output, minimum, maximum, area, moment)) return false;
    x = std::nan("");
    if (!(area > 0.0)) return true;
    const double half = 0.5 * area;
    double cumulative = 0.0;
    bool found = false;
    for_each_linear_piece(output, minimum, maximum, [&](const LinearPiece& piece) {
        if (found) return;
        const double h = piece.x1 - piece.x0;
        const double piece_area = 0.5 * (piece.y0 + piece.y1) * h;
        if (cumulative + piece_area < half) {
            cumulative += piece_area;
            return;
        }
        // Solve cumulative + y0 t + s t^2 / 2 = half for t in [0, h], s the slope.
        const double need = half - cumulative;
        const double s = (piece.y1 - piece.y0) / h;
        double t = 0.0;
        if (std::abs(s) < 1e-300) {
            t = piece.y0 > 0.0 ? need / piece.y0 : 0.0;
        } else {
            const double discriminant = std::max(piece.y0 * piece.y0 + 2.0 * s * need, 0.0);
            t = (-piece.y0 + std::sqrt(discriminant)) / s;
        }
        x = piece.x0 + std::clamp(t, 0.0, h);
        found = true;
    });
    return true;
}

}  // namespace fuzzy::detail
