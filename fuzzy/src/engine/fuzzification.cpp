#include "engine/fuzzification.hpp"

#include <algorithm>
#include <cmath>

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
    std::vector<Piece> pieces;
    std::vector<Entry> entries;
    const auto open_piece = [&](double left, double right) {
        pieces.push_back(Piece{left, right, to_u32(out.entries.size() + entries.size()), 0});
    };
    const auto close_piece = [&] { pieces.back().entry_end = to_u32(out.entries.size() + entries.size()); };
    // A half-line beyond the outermost breakpoint: each term is constant there.
    const auto outer = [&](double near, double far) {
        open_piece(0.0, 0.0);
        for (std::size_t t = 0; t < terms.size(); ++t) {
            const double c = terms[t]->membership(near);
            if (terms[t]->membership(far) != c) return false;
            if (c != 0.0) entries.push_back(Entry{to_u32(t), 0.0, 0.0, c});
        }
        close_piece();
        return true;
    };

    if (!outer(xs.front() - span, xs.front() - 1e6 * span)) return false;
    for (std::size_t k = 0; k < xs.size(); ++k) {
        open_piece(0.0, 0.0);  // the breakpoint itself: the exact value, jump or not
        for (std::size_t t = 0; t < terms.size(); ++t) {
            const double c = terms[t]->membership(xs[k]);
            if (c != 0.0) entries.push_back(Entry{to_u32(t), 0.0, 0.0, c});
        }
        close_piece();
        if (k + 1 == xs.size()) break;
        const double left = xs[k];
        const double right = xs[k + 1];
        const double width = right - left;
        open_piece(left, right);
        for (std::size_t t = 0; t < terms.size(); ++t) {
            const std::span<const Vertex> vertices = terms[t]->vertices();
            const double at_left = right_limit(vertices, left);
            const double at_right = left_limit(vertices, right);
            const Entry entry{to_u32(t), at_left / width, at_right / width, 0.0};
            for (const double fraction : {0.25, 0.5, 0.75}) {
                const double x = left + fraction * width;
                if (!(x > left && x < right)) continue;  // a width of a few ulps
                const double reference = terms[t]->membership(x);
                const double compiled = entry.a * (right - x) + entry.b * (x - left);
                if (!close(compiled, reference) || ((reference == 0.0) != (compiled == 0.0))) return false;
            }
            if (at_left != 0.0 || at_right != 0.0) entries.push_back(entry);
        }
        close_piece();
    }
    if (!outer(xs.back() + span, xs.back() + 1e6 * span)) return false;

    CompiledFuzzification::Input& input = out.inputs.back();
    input.piecewise = true;
    input.breakpoint_begin = to_u32(out.breakpoints.size());
    out.breakpoints.insert(out.breakpoints.end(), xs.begin(), xs.end());
    input.breakpoint_end = to_u32(out.breakpoints.size());
    input.piece_begin = to_u32(out.pieces.size());
    out.pieces.insert(out.pieces.end(), pieces.begin(), pieces.end());
    out.entries.insert(out.entries.end(), entries.begin(), entries.end());
    return true;
}

}  // namespace

CompiledFuzzification CompiledFuzzification::compile(std::span<const std::vector<const Term*>> terms_per_input) {
    CompiledFuzzification out;
    for (const std::vector<const Term*>& terms : terms_per_input) {
        out.inputs.emplace_back();
        compile_input(terms, out);
    }
    return out;
}

}  // namespace fuzzy
