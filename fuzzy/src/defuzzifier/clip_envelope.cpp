#include "defuzzifier/clip_envelope.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

namespace fuzzy::detail {
namespace {

// The kernel's arithmetic on plain doubles.
struct ScalarOps {
    using V = double;
    using M = bool;
    static V set(double x) noexcept { return x; }
    static V add(V a, V b) noexcept { return a + b; }
    static V sub(V a, V b) noexcept { return a - b; }
    static V mul(V a, V b) noexcept { return a * b; }
    static V div(V a, V b) noexcept { return a / b; }
    static M lt(V a, V b) noexcept { return a < b; }
    static M both(M a, M b) noexcept { return a && b; }
    static V select(M m, V a, V b) noexcept { return m ? a : b; }
};

#include "defuzzifier/clip_envelope_kernel.inc"

// The sorting networks sort: by the 0-1 principle, checking every input of zeros and ones
// proves it for any values.
template <std::size_t N>
constexpr bool sorts_every_zero_one_input() {
    constexpr auto pairs = ClipEnvelopeKernel<ScalarOps>::network<N>();
    for (std::size_t bits = 0; bits < (std::size_t{1} << N); ++bits) {
        std::array<int, N> v{};
        for (std::size_t i = 0; i < N; ++i) v[i] = static_cast<int>((bits >> i) & 1U);
        for (const auto& [i, j] : pairs) {
            if (v[j] < v[i]) std::swap(v[i], v[j]);
        }
        for (std::size_t i = 1; i < N; ++i) {
            if (v[i] < v[i - 1]) return false;
        }
    }
    return true;
}
static_assert(sorts_every_zero_one_input<1>() && sorts_every_zero_one_input<4>() && sorts_every_zero_one_input<9>());

// A shape's values just right and just left of x (between its first and last corner): its
// corner's own values there, or the point on the piece that contains x.
struct Sides {
    double left, right;
};
Sides sides_at(std::span<const Corner> shape, double x) noexcept {
    std::size_t i = 0;
    while (i + 1 < shape.size() && shape[i + 1].x <= x) ++i;
    if (shape[i].x == x || i + 1 == shape.size()) return Sides{shape[i].left, shape[i].right};
    const Corner& a = shape[i];
    const Corner& b = shape[i + 1];
    const double y = a.right + (b.left - a.right) * ((x - a.x) / (b.x - a.x));
    return Sides{y, y};
}

bool valid_shape(std::span<const Corner> shape) noexcept {
    if (shape.empty()) return false;
    return std::all_of(shape.begin(), shape.end(), [](const Corner& c) {
        return std::isfinite(c.x) && std::isfinite(c.left) && std::isfinite(c.right) && c.left >= 0.0 &&
               c.right >= 0.0;
    });
}

}  // namespace

std::optional<ClipEnvelope> make_clip_envelope(std::span<const Corner> corners,
                                               std::span<const std::uint32_t> shape_begin) {
    if (shape_begin.size() < 2) return std::nullopt;
    const std::size_t terms = shape_begin.size() - 1;
    std::vector<std::span<const Corner>> shapes;
    std::vector<double> cuts;
    for (std::size_t t = 0; t < terms; ++t) {
        const std::span<const Corner> shape = corners.subspan(shape_begin[t], shape_begin[t + 1] - shape_begin[t]);
        if (!valid_shape(shape)) return std::nullopt;
        shapes.push_back(shape);
        for (const Corner& c : shape) cuts.push_back(c.x);
    }
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    ClipEnvelope envelope;
    struct Active {
        std::uint32_t term;
        double start, end;  // its values just right of the cut and just left of the next
    };
    std::vector<Active> active;
    std::vector<double> inner;
    for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
        const double x0 = cuts[k];
        const double x1 = cuts[k + 1];
        active.clear();
        for (std::size_t t = 0; t < terms; ++t) {
            const double start = sides_at(shapes[t], x0).right;
            const double end = sides_at(shapes[t], x1).left;
            if (start > 0.0 || end > 0.0) active.push_back(Active{static_cast<std::uint32_t>(t), start, end});
        }
        if (active.empty()) continue;
        // Where two lines cross strictly inside: the envelope may switch from one to the other
        // there whatever the degrees, so it is a cut of its own.
        inner.assign({x0});
        for (std::size_t i = 0; i < active.size(); ++i) {
            for (std::size_t j = i + 1; j < active.size(); ++j) {
                const double d0 = active[i].start - active[j].start;
                const double d1 = active[i].end - active[j].end;
                if (!(d0 * d1 < 0.0)) continue;
                const double x = x0 + (x1 - x0) * (d0 / (d0 - d1));
                if (x0 < x && x < x1) inner.push_back(x);
            }
        }
        std::sort(inner.begin(), inner.end());
        inner.erase(std::unique(inner.begin(), inner.end()), inner.end());
        inner.push_back(x1);
        const auto value = [&](const Active& line, double x) {
            if (x == x0) return line.start;
            if (x == x1) return line.end;
            return line.start + (line.end - line.start) * ((x - x0) / (x1 - x0));
        };
        for (std::size_t p = 0; p + 1 < inner.size(); ++p) {
            const double u0 = inner[p];
            const double u1 = inner[p + 1];
            const auto begin = static_cast<std::uint32_t>(envelope.lines.size());
            for (const Active& line : active) {
                const double a = value(line, u0);
                const double b = value(line, u1);
                if (!(a > 0.0 || b > 0.0)) continue;
                const double s = (b - a) / (u1 - u0);
                envelope.lines.push_back(ClipEnvelope::Line{line.term, a, s, 1.0 / s});
            }
            const auto count = static_cast<std::uint32_t>(envelope.lines.size()) - begin;
            if (count > ClipEnvelope::kMaxLines) return std::nullopt;
            if (count > 0) envelope.intervals.push_back(ClipEnvelope::Interval{u1 - u0, 3.0 * u0, begin, count});
        }
    }
    return envelope;
}

bool clip_envelope_centroid(const ClipEnvelope& envelope, std::span<const double> degrees, double& u) noexcept {
    for (const double degree : degrees) {
        if (!(degree < std::numeric_limits<double>::infinity()) && degree > 0.0) return false;
    }
    // The vector side's sums with what adds exactly +0 left out: lines whose term has no
    // degree (the floor, bending nothing), candidates outside their interval (pieces of
    // width zero). What is left is added in the same order, by the same primitives.
    using Kernel = ClipEnvelopeKernel<ScalarOps>;
    constexpr std::size_t kMax = ClipEnvelope::kMaxLines;
    double twice_area = 0.0;
    double six_moment = 0.0;
    std::array<double, kMax> a{}, s{}, h{}, inv_s{};
    std::array<double, kMax * kMax> at{};
    for (const ClipEnvelope::Interval& span : envelope.intervals) {
        std::size_t lines = 0;
        for (std::size_t i = span.line_begin; i < span.line_begin + span.line_count; ++i) {
            const ClipEnvelope::Line& line = envelope.lines[i];
            const double degree = degrees[line.term];
            if (!(degree > 0.0)) continue;
            a[lines] = line.a;
            s[lines] = line.s;
            inv_s[lines] = line.inv_s;
            h[lines] = degree;
            ++lines;
        }
        if (lines == 0) continue;
        std::size_t count = 0;
        for (std::size_t i = 0; i < lines; ++i) {
            for (std::size_t j = 0; j < lines; ++j) {
                const double u = Kernel::candidate(h[j], a[i], inv_s[i]);
                if (0.0 < u && u < span.width) {
                    // Insertion into the sorted prefix: at most 9 values.
                    std::size_t k = count++;
                    for (; k > 0 && u < at[k - 1]; --k) at[k] = at[k - 1];
                    at[k] = u;
                }
            }
        }
        const auto envelope_at = [&](double u) {
            double y = 0.0;
            for (std::size_t i = 0; i < lines; ++i) y = Kernel::max(y, Kernel::implied(a[i], s[i], h[i], u));
            return y;
        };
        double area = 0.0;
        double moment = 0.0;
        double u0 = 0.0;
        double y0 = envelope_at(0.0);
        for (std::size_t k = 0; k <= count; ++k) {
            const double u1 = k < count ? at[k] : span.width;
            const double y1 = envelope_at(u1);
            Kernel::add_piece(u0, y0, u1, y1, area, moment);
            u0 = u1;
            y0 = y1;
        }
        Kernel::add_interval(span, area, moment, twice_area, six_moment);
    }
    u = Kernel::centroid_of(twice_area, six_moment);
    return true;
}

}  // namespace fuzzy::detail
