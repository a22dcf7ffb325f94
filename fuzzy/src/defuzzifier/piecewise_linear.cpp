#include "defuzzifier/piecewise_linear.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace fuzzy::detail {
namespace {

// The aggregated set of piecewise-linear terms under Minimum or AlgebraicProduct implication
// and Maximum aggregation is itself piecewise linear. It is built as a polyline: each term's
// shape over the output range (computed once by an engine), implied at its degree (clipping
// adds a corner where a piece crosses the degree), then max(envelope, term) one term at a time
// in a single pass over the union of both corner lists, adding a corner where the two cross.
// The centroid and the bisector then follow in closed form from the trapezoids between
// consecutive corners. No membership function is called, nothing is sorted or allocated.
// Corner x is measured from the range's minimum: the moments are better conditioned so.

// A piecewise-linear function on [corners[0].x, corners[size - 1].x]: linear from each
// corner's right value to the next corner's left value. x is nondecreasing; a repeated x
// (a crossing that rounding put on a corner) is a zero-width piece and harmless.
struct Polyline {
    // corners[size] is a sentinel at +infinity (kSentinel) once the polyline is complete.
    std::array<Corner, kMaxCorners + 1> corners;  // uninitialised beyond that
    std::size_t size = 0;
};

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr Corner kSentinel{kInfinity, 0.0, 0.0};

// The line through (ax, ay) and (bx, by), ax < bx, at x.
double interpolate(double ax, double ay, double bx, double by, double x) noexcept {
    return ay + (by - ay) * ((x - ax) / (bx - ax));
}

// The shape implied at `degree` into out: clipped (with a corner where a piece crosses the
// degree) or scaled. False when it does not fit.
bool imply(std::span<const Corner> shape, double degree, bool clip, Polyline& out) noexcept {
    const std::size_t n = shape.size();
    if (!clip) {
        if (n > kMaxCorners) return false;
        for (std::size_t i = 0; i < n; ++i) {
            out.corners[i] = Corner{shape[i].x, degree * shape[i].left, degree * shape[i].right};
        }
        out.corners[n] = kSentinel;
        out.size = n;
        return true;
    }
    if (2 * n > kMaxCorners + 1) return false;
    Corner* o = out.corners.data();
    *o++ = Corner{shape[0].x, std::min(shape[0].left, degree), std::min(shape[0].right, degree)};
    for (std::size_t i = 1; i < n; ++i) {
        const Corner& a = shape[i - 1];
        const Corner& b = shape[i];
        // A corner where the piece crosses the degree strictly, between a.x and b.x by
        // construction (the ratio lies in (0, 1)). Stored either way and kept only on a
        // crossing: which pieces cross changes with the degree, a branch would mispredict.
        const bool crosses = (a.right - degree) * (b.left - degree) < 0.0;
        const double x = a.x + (degree - a.right) * ((b.x - a.x) / (b.left - a.right));
        *o = Corner{std::clamp(x, a.x, b.x), degree, degree};
        o += crosses ? 1 : 0;
        *o++ = Corner{b.x, std::min(b.left, degree), std::min(b.right, degree)};
    }
    *o = kSentinel;
    out.size = static_cast<std::size_t>(o - out.corners.data());
    return true;
}

// Where merge_max writes the merged corners: a polyline, or (for the last merge of a
// centroid) the moment sums directly, which saves storing the set only to read it again.
class PolylineSink {
public:
    explicit PolylineSink(Polyline& out) noexcept : out_(&out), next_(out.corners.data()) {}
    [[nodiscard]] bool room_for_two() const noexcept { return out_->corners.data() + kMaxCorners - next_ >= 2; }
    void put(const Corner& corner) noexcept { *next_++ = corner; }
    void finish() noexcept {
        *next_ = kSentinel;
        out_->size = static_cast<std::size_t>(next_ - out_->corners.data());
    }

private:
    Polyline* out_;
    Corner* next_;
};

// Twice the area and six times the first moment of the trapezoids between consecutive
// corners (the factors are applied once, at the end).
class MomentSink {
public:
    [[nodiscard]] static bool room_for_two() noexcept { return true; }
    void put(const Corner& corner) noexcept {
        if (started_) {
            const double h = corner.x - x_;
            twice_area_ += h * (y_ + corner.left);
            six_moment_ += h * (x_ * (2.0 * y_ + corner.left) + corner.x * (y_ + 2.0 * corner.left));
        }
        started_ = true;
        x_ = corner.x;
        y_ = corner.right;
    }
    void finish() noexcept {}
    void put_all(const Polyline& p) noexcept {
        for (std::size_t i = 0; i < p.size; ++i) put(p.corners[i]);
    }
    // The centroid's x (from the range's minimum), NaN without area.
    [[nodiscard]] double centroid() const noexcept {
        return twice_area_ > 0.0 ? six_moment_ / (3.0 * twice_area_) : std::numeric_limits<double>::quiet_NaN();
    }
    [[nodiscard]] double area() const noexcept { return 0.5 * twice_area_; }

private:
    bool started_ = false;
    double x_ = 0.0;
    double y_ = 0.0;
    double twice_area_ = 0.0;
    double six_moment_ = 0.0;
};

// max(a, b) into the sink, a and b over the same range (same first and last x). Between
// consecutive x of the union both are linear, so they cross there exactly when their
// difference changes sign strictly, at the x where it is zero. False when it does not fit.
template <class Sink>
bool merge_max(const Polyline& a, const Polyline& b, Sink& sink) noexcept {
    Sink out = sink;  // a local copy stays in registers; the caller's may alias the corners
    const Corner* pa = a.corners.data();
    const Corner* pb = b.corners.data();
    const Corner* const end_a = pa + a.size;
    const Corner* const end_b = pb + b.size;
    // The previous x of the union, and both functions' values just right of it.
    double x = pa->x;
    double right_a = pa->right;
    double right_b = pb->right;
    out.put(Corner{x, std::max(pa->left, pb->left), std::max(right_a, right_b)});
    ++pa;
    ++pb;
    // Branches, not selects, below: measured faster (the interpolation's division is then
    // done only where one polyline has no corner).
    while (pa != end_a || pb != end_b) {
        if (!out.room_for_two()) return false;
        // Both end at the range's maximum, so they run out together; should one run out
        // first anyway, its sentinel (at +infinity, value 0) keeps its last value.
        const double next_x = std::min(pa->x, pb->x);
        // One polyline's values just left and right of next_x: its corner there (then the
        // next one), or a point on its current segment.
        const auto advance = [next_x](const Corner*& p, double& left, double& next_right) {
            if (p->x == next_x) {
                left = p->left;
                next_right = p->right;
                ++p;
            } else {
                left = next_right = interpolate(p[-1].x, p[-1].right, p->x, p->left, next_x);
            }
        };
        double left_a, next_right_a, left_b, next_right_b;
        advance(pa, left_a, next_right_a);
        advance(pb, left_b, next_right_b);
        const double d0 = right_a - right_b;
        const double d1 = left_a - left_b;
        if (d0 * d1 < 0.0) {
            const double t = d0 / (d0 - d1);
            const double y = right_a + (left_a - right_a) * t;
            out.put(Corner{std::clamp(x + (next_x - x) * t, x, next_x), y, y});
        }
        out.put(Corner{next_x, std::max(left_a, left_b), std::max(next_right_a, next_right_b)});
        x = next_x;
        right_a = next_right_a;
        right_b = next_right_b;
    }
    out.finish();
    sink = out;
    return true;
}

// Builds the aggregated set one term at a time in three stack polylines: the envelope so far,
// the implied term, the merge result (which the envelope then becomes).
class Aggregate {
public:
    Aggregate() = default;
    Aggregate(const Aggregate&) = delete;  // its pointers point into itself
    Aggregate& operator=(const Aggregate&) = delete;

    // Adds a term's shape implied at degree (> 0); false when the set outgrows the scratch.
    bool add(std::span<const Corner> shape, double degree, bool clip) noexcept {
        if (empty_) {
            empty_ = false;
            return imply(shape, degree, clip, *envelope_);
        }
        if (!imply(shape, degree, clip, *term_)) return false;
        PolylineSink sink(*merged_);
        if (!merge_max(*envelope_, *term_, sink)) return false;
        std::swap(envelope_, merged_);
        return true;
    }
    // add() for the last term, summing the result's moments instead of storing it.
    bool add_last(std::span<const Corner> shape, double degree, bool clip, MomentSink& moments) noexcept {
        if (empty_) {
            if (!add(shape, degree, clip)) return false;
            moments.put_all(*envelope_);
            return true;
        }
        return imply(shape, degree, clip, *term_) && merge_max(*envelope_, *term_, moments);
    }
    // Scratch for one shape, free until the next add().
    [[nodiscard]] std::span<Corner> staging() noexcept { return merged_->corners; }
    [[nodiscard]] const Polyline& set() const noexcept { return *envelope_; }

private:
    std::array<Polyline, 3> polylines_;
    Polyline* envelope_ = &polylines_[0];
    Polyline* term_ = &polylines_[1];
    Polyline* merged_ = &polylines_[2];
    bool empty_ = true;
};

// The x splitting the area of p in halves (from the range's minimum), NaN without area.
double bisector(const Polyline& p) noexcept {
    MomentSink moments;
    moments.put_all(p);
    const double area = moments.area();
    if (!(area > 0.0)) return std::numeric_limits<double>::quiet_NaN();
    const double half = 0.5 * area;
    double cumulative = 0.0;
    for (std::size_t i = 1; i < p.size; ++i) {
        const Corner& a = p.corners[i - 1];
        const Corner& b = p.corners[i];
        const double h = b.x - a.x;
        const double piece = 0.5 * h * (a.right + b.left);
        if (cumulative + piece < half) {
            cumulative += piece;
            continue;
        }
        // Solve a.right t + s t^2 / 2 = need for t in [0, h], s the slope, in the form
        // without cancellation: t = 2 need / (a.right + sqrt(a.right^2 + 2 s need)).
        const double need = half - cumulative;
        const double slope = h > 0.0 ? (b.left - a.right) / h : 0.0;
        const double denominator = a.right + std::sqrt(std::max(a.right * a.right + 2.0 * slope * need, 0.0));
        const double t = denominator > 0.0 ? 2.0 * need / denominator : 0.0;
        return a.x + std::clamp(t, 0.0, h);
    }
    return p.corners[p.size - 1].x;  // rounding left the half a hair beyond the total
}

bool valid_range(double minimum, double maximum) noexcept {
    return minimum < maximum && std::isfinite(maximum - minimum);
}

// What both entry points share: `count` terms, term t implied at degree(t) by clip(t), its
// shape over the range shape(t, staging) (written to staging unless it exists already; empty
// when it does not fit). u: the result measured from the range's minimum. A degree <= 0 (or
// NaN: no comparison holds) adds nothing, as both implications give <= 0 there, below the
// aggregation's start at 0; an infinite one is left to sampling.
template <class Shape, class Degree, class Clip>
bool integrate(ExactKind kind, std::size_t count, Shape shape, Degree degree, Clip clip, double& u) noexcept {
    std::size_t end = count;  // one past the last term that adds anything
    while (end > 0 && !(degree(end - 1) > 0.0)) --end;
    u = kind == ExactKind::area ? 0.0 : std::numeric_limits<double>::quiet_NaN();
    if (end == 0) return true;
    Aggregate aggregate;
    const std::size_t stored = kind == ExactKind::bisector ? end : end - 1;
    for (std::size_t t = 0; t < stored; ++t) {
        if (!(degree(t) > 0.0)) continue;
        if (!(degree(t) < kInfinity)) return false;
        const std::span<const Corner> s = shape(t, aggregate.staging());
        if (s.empty() || !aggregate.add(s, degree(t), clip(t))) return false;
    }
    if (kind == ExactKind::bisector) {
        u = bisector(aggregate.set());
        return true;
    }
    if (!(degree(end - 1) < kInfinity)) return false;
    MomentSink moments;
    const std::span<const Corner> s = shape(end - 1, aggregate.staging());
    if (s.empty() || !aggregate.add_last(s, degree(end - 1), clip(end - 1), moments)) return false;
    u = kind == ExactKind::area ? moments.area() : moments.centroid();
    return true;
}

}  // namespace

std::size_t shape_over_range(std::span<const Vertex> v, double minimum, double maximum,
                             std::span<Corner> out) noexcept {
    const std::size_t n = v.size();
    if (n == 0 || out.size() < n + 2 || !valid_range(minimum, maximum)) return 0;
    std::size_t count = 0;
    std::size_t j = 0;
    while (j < n && !(v[j].x > minimum)) ++j;  // now v[j - 1].x <= minimum < v[j].x
    const double first = j == 0   ? v[0].y
                         : j == n ? v[n - 1].y
                                  : interpolate(v[j - 1].x, v[j - 1].y, v[j].x, v[j].y, minimum);
    out[count++] = Corner{0.0, first, first};
    // Vertices inside the range; those sharing an x make one corner (a jump).
    while (j < n && v[j].x < maximum) {
        const double x = v[j].x;
        const double left = v[j].y;
        while (j + 1 < n && v[j + 1].x == x) ++j;
        out[count++] = Corner{x - minimum, left, v[j].y};
        ++j;
    }
    // Now v[j - 1].x < maximum <= v[j].x.
    const double last = j == 0   ? v[0].y
                        : j == n ? v[n - 1].y
                                 : interpolate(v[j - 1].x, v[j - 1].y, v[j].x, v[j].y, maximum);
    out[count++] = Corner{maximum - minimum, last, last};
    return count;
}

bool exact_defuzzify(ExactKind kind, const FuzzyOutput& output, double minimum, double maximum,
                     double& x) noexcept {
    if (!(output.aggregation == SNorm::maximum()) || !valid_range(minimum, maximum)) return false;
    const auto min_implication = TNorm::minimum().function();
    const auto product_implication = TNorm::algebraic_product().function();
    for (const ActivatedTerm& activated : output.terms) {
        if (activated.implication != min_implication && activated.implication != product_implication) return false;
        if (!activated.term->is_piecewise_linear()) return false;
    }
    const std::span<const ActivatedTerm> terms = output.terms;
    double u = 0.0;
    const bool done = integrate(
        kind, terms.size(),
        [&](std::size_t t, std::span<Corner> staging) {
            return staging.first(shape_over_range(terms[t].term->vertices(), minimum, maximum, staging));
        },
        [&](std::size_t t) { return terms[t].degree; },
        [&](std::size_t t) { return terms[t].implication == min_implication; }, u);
    if (!done) return false;
    x = kind == ExactKind::area ? u : minimum + u;
    return true;
}

bool exact_defuzzify(ExactKind kind, std::span<const Corner> corners, std::span<const std::uint32_t> shape_begin,
                     std::span<const double> degrees, bool clip, double minimum, double& x) noexcept {
    double u = 0.0;
    const bool done = integrate(
        kind, degrees.size(),
        [&](std::size_t t, std::span<Corner>) {
            return corners.subspan(shape_begin[t], shape_begin[t + 1] - shape_begin[t]);
        },
        [&](std::size_t t) { return degrees[t]; }, [&](std::size_t) { return clip; }, u);
    if (!done) return false;
    x = kind == ExactKind::area ? u : minimum + u;
    return true;
}

}  // namespace fuzzy::detail
