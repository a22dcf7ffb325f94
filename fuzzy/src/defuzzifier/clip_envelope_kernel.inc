// The clipped-envelope centroid (defuzzifier/clip_envelope.hpp) as one template over the
// arithmetic, so that evaluate() (plain doubles, clip_envelope.cpp) and the vector batch
// (Highway vectors, engine/batch_simd_mamdani.cpp) run the same operations in the same order.
// Included inside a namespace by both: the vector code must be compiled in Highway's
// per-target region, which a template defined once elsewhere would not be. The includer has
// included <array>, <cstddef>, <limits>, <utility> and defuzzifier/clip_envelope.hpp.
//
// Ops provides: V, M; static V set(double); V add(V, V), sub, mul, div; M lt(V, V) (ordered:
// false with a NaN); M both(M, M); V select(M, V if_true, V if_false). Every operation rounds
// once (the includers are compiled with -ffp-contract=off), and min and max are written as
// selects, so that both sides agree on signed zeros too.

template <class Ops>
struct ClipEnvelopeKernel {
    using V = typename Ops::V;
    using Interval = ::fuzzy::detail::ClipEnvelope::Interval;
    using Line = ::fuzzy::detail::ClipEnvelope::Line;

    static V min(V a, V b) { return Ops::select(Ops::lt(a, b), a, b); }
    static V max(V a, V b) { return Ops::select(Ops::lt(a, b), b, a); }

    // Batcher's odd-even merge sort for N values (padded to a power of two: a comparator that
    // reaches into the padding never swaps, so it is left out). The candidates are +0 or
    // positive, so every correct network gives the same sorted values bit for bit.
    template <std::size_t N>
    static constexpr std::size_t network_size() {
        std::size_t count = 0;
        std::size_t n = 1;
        while (n < N) n *= 2;
        for (std::size_t p = 1; p < n; p *= 2) {
            for (std::size_t k = p; k >= 1; k /= 2) {
                for (std::size_t j = k % p; j + k < n; j += 2 * k) {
                    for (std::size_t i = 0; i < k && i + j + k < n; ++i) {
                        if ((i + j) / (2 * p) == (i + j + k) / (2 * p) && i + j + k < N) ++count;
                    }
                }
            }
        }
        return count;
    }
    template <std::size_t N>
    static constexpr std::array<std::pair<std::size_t, std::size_t>, network_size<N>()> network() {
        std::array<std::pair<std::size_t, std::size_t>, network_size<N>()> pairs{};
        std::size_t count = 0;
        std::size_t n = 1;
        while (n < N) n *= 2;
        for (std::size_t p = 1; p < n; p *= 2) {
            for (std::size_t k = p; k >= 1; k /= 2) {
                for (std::size_t j = k % p; j + k < n; j += 2 * k) {
                    for (std::size_t i = 0; i < k && i + j + k < n; ++i) {
                        if ((i + j) / (2 * p) == (i + j + k) / (2 * p) && i + j + k < N) {
                            pairs[count++] = {i + j, i + j + k};
                        }
                    }
                }
            }
        }
        return pairs;
    }
    template <std::size_t N>
    static void sort(std::array<V, N>& v) {
        static constexpr auto kPairs = network<N>();
        // Unrolled with constant indices, so that the values stay in registers.
        [&]<std::size_t... K>(std::index_sequence<K...>) {
            ((void)[&] {
                const V lo = min(v[kPairs[K].first], v[kPairs[K].second]);
                v[kPairs[K].second] = max(v[kPairs[K].first], v[kPairs[K].second]);
                v[kPairs[K].first] = lo;
            }(), ...);
        }(std::make_index_sequence<kPairs.size()>{});
    }

    // The primitives both sides share, so that each value is computed by the same operations.
    // Where line (a, s, inv_s) meets a level (NaN for a line or level whose term has no
    // degree: such a line is the floor 0 and bends nothing, and neither side keeps it).
    static V candidate(V level, V a, V inv_s) { return Ops::mul(Ops::sub(level, a), inv_s); }
    // A line implied at degree h, at u.
    static V implied(V a, V s, V h, V u) { return min(Ops::add(a, Ops::mul(s, u)), h); }
    // Twice the area and six times the first moment (about the interval's start) of the
    // piece from (u0, y0) to (u1, y1), added to the interval's sums.
    static void add_piece(V u0, V y0, V u1, V y1, V& area, V& moment) {
        const V du = Ops::sub(u1, u0);
        const V sum = Ops::add(y0, y1);
        area = Ops::add(area, Ops::mul(du, sum));
        // u0 (2 y0 + y1) + u1 (y0 + 2 y1), as (u0 + u1)(y0 + y1) + u0 y0 + u1 y1
        moment = Ops::add(moment, Ops::mul(du, Ops::add(Ops::mul(Ops::add(u0, u1), sum),
                                                        Ops::add(Ops::mul(u0, y0), Ops::mul(u1, y1)))));
    }
    // An interval's sums into the set's (the moment taken about the range's minimum).
    static void add_interval(const Interval& span, V area, V moment, V& twice_area, V& six_moment) {
        twice_area = Ops::add(twice_area, area);
        six_moment = Ops::add(six_moment, Ops::add(moment, Ops::mul(Ops::set(span.three_x0), area)));
    }
    // The centroid from the range's minimum, NaN without area.
    static V centroid_of(V twice_area, V six_moment) {
        return Ops::select(Ops::lt(Ops::set(0.0), twice_area),
                           Ops::div(six_moment, Ops::mul(Ops::set(3.0), twice_area)),
                           Ops::set(std::numeric_limits<double>::quiet_NaN()));
    }

    // The fixed sequence (the vector side): one interval of T lines, every candidate computed
    // and sorted, those outside the interval or of a line or level without degree at its
    // start (pieces of width zero, which add exactly +0: the sums are those of the valid
    // candidates alone, as the scalar side computes them).
    template <std::size_t T>
    static void interval(const Interval& span, const Line* lines, const V* degrees, V& twice_area, V& six_moment) {
        const V zero = Ops::set(0.0);
        const V nan = Ops::set(std::numeric_limits<double>::quiet_NaN());
        const V width = Ops::set(span.width);
        std::array<V, T> a, s, h, level, inv_s;
        for (std::size_t i = 0; i < T; ++i) {
            a[i] = Ops::set(lines[i].a);
            s[i] = Ops::set(lines[i].s);
            const V degree = degrees[lines[i].term];
            const auto alive = Ops::lt(zero, degree);  // <= 0 and NaN: nothing
            h[i] = Ops::select(alive, degree, zero);
            level[i] = Ops::select(alive, degree, nan);
            inv_s[i] = Ops::select(alive, Ops::set(lines[i].inv_s), nan);
        }
        std::array<V, T * T> at;
        for (std::size_t i = 0; i < T; ++i) {
            for (std::size_t j = 0; j < T; ++j) {
                const V u = candidate(level[j], a[i], inv_s[i]);
                at[i * T + j] = Ops::select(Ops::both(Ops::lt(zero, u), Ops::lt(u, width)), u, zero);
            }
        }
        sort(at);
        const auto envelope = [&](V u) {
            V y = zero;  // the aggregation starts at 0
            for (std::size_t i = 0; i < T; ++i) y = max(y, implied(a[i], s[i], h[i], u));
            return y;
        };
        V area = zero;
        V moment = zero;
        V u0 = zero;
        V y0 = envelope(zero);
        for (std::size_t k = 0; k <= T * T; ++k) {
            const V u1 = k < T * T ? at[k] : width;
            const V y1 = envelope(u1);
            add_piece(u0, y0, u1, y1, area, moment);
            u0 = u1;
            y0 = y1;
        }
        add_interval(span, area, moment, twice_area, six_moment);
    }

    // The centroid from the range's minimum (NaN without area), by the fixed sequence.
    static V centroid(const ::fuzzy::detail::ClipEnvelope& envelope, const V* degrees) {
        V twice_area = Ops::set(0.0);
        V six_moment = Ops::set(0.0);
        const Line* lines = envelope.lines.data();
        for (const Interval& span : envelope.intervals) {
            const Line* own = lines + span.line_begin;
            switch (span.line_count) {
                case 1: interval<1>(span, own, degrees, twice_area, six_moment); break;
                case 2: interval<2>(span, own, degrees, twice_area, six_moment); break;
                default: interval<3>(span, own, degrees, twice_area, six_moment); break;
            }
        }
        return centroid_of(twice_area, six_moment);
    }
};
