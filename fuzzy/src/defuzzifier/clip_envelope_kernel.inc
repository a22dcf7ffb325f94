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

    // Twice the area and six times the first moment (about the range's minimum) of the
    // envelope over one interval of T lines, added to the sums.
    template <std::size_t T>
    static void interval(const Interval& span, const Line* lines, const V* degrees, V& twice_area, V& six_moment) {
        const V zero = Ops::set(0.0);
        const V width = Ops::set(span.width);
        std::array<V, T> a, s, h;
        for (std::size_t i = 0; i < T; ++i) {
            a[i] = Ops::set(lines[i].a);
            s[i] = Ops::set(lines[i].s);
            const V degree = degrees[lines[i].term];
            h[i] = Ops::select(Ops::lt(zero, degree), degree, zero);  // <= 0 and NaN: nothing
        }
        std::array<V, T * T> at;
        for (std::size_t i = 0; i < T; ++i) {
            const V inv_s = Ops::set(lines[i].inv_s);
            for (std::size_t j = 0; j < T; ++j) {
                const V u = Ops::mul(Ops::sub(h[j], a[i]), inv_s);
                at[i * T + j] = Ops::select(Ops::both(Ops::lt(zero, u), Ops::lt(u, width)), u, zero);
            }
        }
        sort(at);
        const auto envelope = [&](V u) {
            V y = zero;  // the aggregation starts at 0
            for (std::size_t i = 0; i < T; ++i) y = max(y, min(Ops::add(a[i], Ops::mul(s[i], u)), h[i]));
            return y;
        };
        V area = zero;
        V moment = zero;
        V u0 = zero;
        V y0 = envelope(zero);
        const auto piece = [&](V u1) {
            const V y1 = envelope(u1);
            const V du = Ops::sub(u1, u0);
            const V sum = Ops::add(y0, y1);
            area = Ops::add(area, Ops::mul(du, sum));
            // u0 (2 y0 + y1) + u1 (y0 + 2 y1), as (u0 + u1)(y0 + y1) + u0 y0 + u1 y1
            moment = Ops::add(moment, Ops::mul(du, Ops::add(Ops::mul(Ops::add(u0, u1), sum),
                                                            Ops::add(Ops::mul(u0, y0), Ops::mul(u1, y1)))));
            u0 = u1;
            y0 = y1;
        };
        for (std::size_t k = 0; k < T * T; ++k) piece(at[k]);
        piece(width);
        twice_area = Ops::add(twice_area, area);
        six_moment = Ops::add(six_moment, Ops::add(moment, Ops::mul(Ops::set(span.three_x0), area)));
    }

    // Whether every line of the interval has a degree of 0 (or below, or NaN): the interval
    // adds exactly +0 to both sums then (every product has a factor +0 and no factor below
    // 0), so skipping it leaves them bitwise as they are. Only the scalar side asks.
    static bool idle(const Interval& span, const Line* lines, const V* degrees) {
        for (std::size_t i = 0; i < span.line_count; ++i) {
            if (degrees[lines[i].term] > 0.0) return false;
        }
        return true;
    }

    // The centroid from the range's minimum (NaN without area); `skip_idle` for the scalar side.
    template <bool kSkipIdle>
    static V centroid(const ::fuzzy::detail::ClipEnvelope& envelope, const V* degrees) {
        V twice_area = Ops::set(0.0);
        V six_moment = Ops::set(0.0);
        const Line* lines = envelope.lines.data();
        for (const Interval& span : envelope.intervals) {
            const Line* own = lines + span.line_begin;
            if constexpr (kSkipIdle) {
                if (idle(span, own, degrees)) continue;
            }
            switch (span.line_count) {
                case 1: interval<1>(span, own, degrees, twice_area, six_moment); break;
                case 2: interval<2>(span, own, degrees, twice_area, six_moment); break;
                default: interval<3>(span, own, degrees, twice_area, six_moment); break;
            }
        }
        return Ops::select(Ops::lt(Ops::set(0.0), twice_area),
                           Ops::div(six_moment, Ops::mul(Ops::set(3.0), twice_area)),
                           Ops::set(std::numeric_limits<double>::quiet_NaN()));
    }
};
