#include "engine/fuzzification.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fuzzy {
namespace {

std::uint32_t to_u32(std::size_t value) { return static_cast<std::uint32_t>(value); }

// The value of a vertex list just right of p (p inside or outside its span).
double right_limit(std::span<const Vertex> v, double p) {
    if (p < v.front().x) return v.front().y;
    if (p >= v.back().x) return v.back().y;
    std::size_t i = 0;
    while (v[i + 1].x <= p) ++i;  // v[i].x <= p < v[i + 1].x
    if (v[i].x == p) return v[i].y;
    return v[i].y + (v[i + 1].y - v[i].y) * (p - v[i].x) / (v[i + 1].x - v[i].x);
}

// The value of a vertex list just left of p.
double left_limit(std::span<const Vertex> v, double p) {
    if (p <= v.front().x) return v.front().y;
    if (p > v.back().x) return v.back().y;
    std::size_t j = v.size() - 1;
    while (v[j - 1].x >= p) --j;  // v[j - 1].x < p <= v[j].x
    if (v[j].x == p) return v[j].y;
    return v[j - 1].y + (v[j].y - v[j - 1].y) * (p - v[j - 1].x) / (v[j].x - v[j - 1].x);
}

bool close(double compiled, double reference) {
    return std::abs(compiled - reference) <= 1e-13 * std::max(1.0, std::abs(reference));
}

// Appends the pieces of one input; false if some term's membership() does not follow its
// vertices (then the input keeps the virtual calls).
bool compile_input(const std::vector<const Term*>& terms, CompiledFuzzification& out) {
    if (terms.empty()) return false;
    std::vector<double> xs;
    for (const Term* term : terms) {
        const std::span<const Vertex> vertices = term->vertices();
        if (vertices.empty()) return false;
        for (const Vertex& vertex : vertices) {
            if (!std::isfinite(vertex.x) || !std::isfinite(vertex.y)) return false;
            xs.push_back(vertex.x);
        }
    }
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
    const double span = std::max(1.0, xs.back() - xs.front());

    using Entry = CompiledFuzzification::Entry;
    using Piece = CompiledFuzzification::Piece;
    // Per piece: its ends and its nonzero terms; laid out once every piece is known.
    struct Draft {
        double left = 0.0, right = 0.0;
        std::vector<Entry> entries;
    };
    std::vector<Draft> drafts;
    // A half-line beyond the outermost breakpoint: each term is constant there.
    const auto outer = [&](double near, double far) {
        Draft& draft = drafts.emplace_back();
        for (std::size_t t = 0; t < terms.size(); ++t) {
            const double c = terms[t]->membership(near);
            if (terms[t]->membership(far) != c) return false;
            if (c != 0.0) draft.entries.push_back(Entry{to_u32(t), 0.0, 0.0, c});
        }
        return true;
    };

    if (!outer(xs.front() - span, xs.front() - 1e6 * span)) return false;
    for (std::size_t k = 0; k < xs.size(); ++k) {
        Draft& point = drafts.emplace_back();  // the breakpoint itself: the exact value, jump or not
        for (std::size_t t = 0; t < terms.size(); ++t) {
            const double c = terms[t]->membership(xs[k]);
            if (c != 0.0) point.entries.push_back(Entry{to_u32(t), 0.0, 0.0, c});
        }
        if (k + 1 == xs.size()) break;
        const double left = xs[k];
        const double right = xs[k + 1];
        const double width = right - left;
        Draft& interval = drafts.emplace_back(Draft{left, right, {}});
        for (std::size_t t = 0; t < terms.size(); ++t) {
            const std::span<const Vertex> vertices = terms[t]->vertices();
            const double at_left = right_limit(vertices, left);
            const double at_right = left_limit(vertices, right);
            // A term constant on the interval (a plateau, a shoulder) keeps its exact value.
            const Entry entry = at_left == at_right ? Entry{to_u32(t), 0.0, 0.0, at_left}
                                                    : Entry{to_u32(t), at_left / width, at_right / width, 0.0};
            for (const double fraction : {0.25, 0.5, 0.75}) {
                const double x = left + fraction * width;
                if (!(x > left && x < right)) continue;  // a width of a few ulps
                const double reference = terms[t]->membership(x);
                const double compiled = entry.c + entry.a * (right - x) + entry.b * (x - left);
                if (!close(compiled, reference) || ((reference == 0.0) != (compiled == 0.0))) return false;
            }
            if (at_left != 0.0 || at_right != 0.0) interval.entries.push_back(entry);
        }
    }
    if (!outer(xs.back() + span, xs.back() + 1e6 * span)) return false;

    CompiledFuzzification::Input& input = out.inputs.back();
    input.piecewise = true;
    input.paired = std::all_of(drafts.begin(), drafts.end(), [](const Draft& d) { return d.entries.size() <= 2; });
    input.piece_begin = to_u32(out.pieces.size());
    for (const Draft& draft : drafts) {
        Piece piece{draft.left, draft.right, to_u32(out.entries.size()), 0};
        out.entries.insert(out.entries.end(), draft.entries.begin(), draft.entries.end());
        piece.entry_end = to_u32(out.entries.size());
        if (input.paired) {
            // Degree 0 (a = b = c = 0; both distances are finite), pointing at a real term.
            const Entry padding{draft.entries.empty() ? 0 : draft.entries.front().term, 0.0, 0.0, 0.0};
            while (out.entries.size() < piece.entry_begin + 2u) out.entries.push_back(padding);
        }
        out.pieces.push_back(piece);
    }
    input.breakpoint_begin = to_u32(out.breakpoints.size());
    out.breakpoints.insert(out.breakpoints.end(), xs.begin(), xs.end());
    input.breakpoint_end = to_u32(out.breakpoints.size());
    out.breakpoints.push_back(std::numeric_limits<double>::infinity());  // ends every scan

    // Buckets about as wide as the narrowest gap hold about one breakpoint each.
    double narrowest = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k + 1 < xs.size(); ++k) narrowest = std::min(narrowest, xs[k + 1] - xs[k]);
    const double extent = xs.back() - xs.front();
    std::size_t buckets = 1;
    if (xs.size() > 1 && std::isfinite(extent) && narrowest > 0.0) {
        buckets = static_cast<std::size_t>(
            std::clamp(std::ceil(extent / narrowest), 1.0, static_cast<double>(CompiledFuzzification::kMaxBuckets)));
    }
    input.bucket_origin = xs.front();
    input.bucket_scale = buckets > 1 ? static_cast<double>(buckets) / extent : 0.0;
    input.bucket_last = static_cast<double>(buckets - 1);
    // starts[b] = breakpoints whose bucket is below b: for any x in bucket b, that many lie
    // below x (bucket() is monotone), so the scan from there is exact.
    std::vector<std::uint32_t> per_bucket(buckets, 0);
    for (const double x : xs) ++per_bucket[CompiledFuzzification::bucket(input, x)];
    const std::uint32_t crowded = *std::max_element(per_bucket.begin(), per_bucket.end());
    if (crowded <= CompiledFuzzification::kMaxBucketScan) {
        input.bucketed = true;
        input.bucket_begin = to_u32(out.bucket_starts.size());
        std::uint32_t below = 0;
        for (const std::uint32_t count : per_bucket) {
            out.bucket_starts.push_back(below);
            below += count;
        }
    }
    return true;
}

}  // namespace

void CompiledFuzzification::add_paired(std::size_t i, double clamp_min, double clamp_max, double range_min,
                                       double range_max) {
    const Input& input = inputs[i];
    PairedInput paired;
    paired.bucket_origin = input.bucket_origin;
    paired.bucket_scale = input.bucket_scale;
    paired.bucket_last = input.bucket_last;
    paired.clamp_min = clamp_min;
    paired.clamp_max = clamp_max;
    paired.range_min = range_min;
    paired.range_max = range_max;
    paired.bucket_begin = input.bucket_begin;
    paired.breakpoint_begin = input.breakpoint_begin;
    paired.piece_begin = to_u32(paired_pieces.size());
    const std::size_t piece_count = 2 * (input.breakpoint_end - input.breakpoint_begin) + 1;
    for (std::size_t p = 0; p < piece_count; ++p) {
        const Piece& piece = pieces[input.piece_begin + p];
        PairedPiece packed;
        packed.left = piece.left;
        packed.right = piece.right;
        packed.count = piece.entry_end - piece.entry_begin;
        for (std::size_t e = 0; e < 2; ++e) {  // both stored, the second maybe padding
            const Entry& entry = entries[piece.entry_begin + e];
            packed.a[e] = entry.a;
            packed.b[e] = entry.b;
            packed.c[e] = entry.c;
            packed.term[e] = entry.term;
        }
        paired_pieces.push_back(packed);
    }
    paired_inputs.push_back(paired);
}

CompiledFuzzification CompiledFuzzification::compile(std::span<const std::vector<const Term*>> terms_per_input) {
    CompiledFuzzification out;
    for (const std::vector<const Term*>& terms : terms_per_input) {
        out.inputs.emplace_back();
        compile_input(terms, out);
    }
    return out;
}

}  // namespace fuzzy
