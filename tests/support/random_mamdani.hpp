#pragma once

#include <algorithm>
#include <cstddef>
#include <random>
#include <sstream>
#include <string>
#include <vector>

// Random Mamdani engines (JSON) whose outputs take the exact piecewise-linear centroid: the
// family on which the clipped-envelope integration and its vector batch are held to
// independent references (tests/test_clip_envelope.cpp, tests/test_batch_simd.cpp).
namespace fuzzy_test {

struct RandomMamdaniOptions {
    bool hedges = false;       // some antecedents "very": an engine the vector batch leaves to evaluate()
    bool product = false;      // AlgebraicProduct implication: the merging integration serves it
    bool continuous = false;   // no Rectangle output terms: sampling converges fast enough for a reference
};

inline std::string number_text(double x) {
    std::ostringstream text;
    text.precision(17);
    text << x;
    return text.str();
}

// The terms t0, t1, ... of a Ruspini partition of `count` terms over [lo, hi]: ramps at both
// ends, triangles between, at random knots (JSON objects, in order).
inline std::vector<std::string> ruspini_terms(std::mt19937_64& rng, std::size_t count, double lo, double hi) {
    std::vector<double> knots{lo, hi};
    while (knots.size() < count) knots.push_back(std::uniform_real_distribution<double>(lo, hi)(rng));
    std::sort(knots.begin(), knots.end());
    std::vector<std::string> terms;
    for (std::size_t t = 0; t < count; ++t) {
        std::string shape;
        if (t == 0) {
            shape = R"("type": "Ramp", "parameters": [)" + number_text(knots[1]) + ", " + number_text(knots[0]) + "]";
        } else if (t + 1 == count) {
            shape = R"("type": "Ramp", "parameters": [)" + number_text(knots[t - 1]) + ", " + number_text(knots[t]) + "]";
        } else {
            shape = R"("type": "Triangle", "parameters": [)" + number_text(knots[t - 1]) + ", " +
                    number_text(knots[t]) + ", " + number_text(knots[t + 1]) + "]";
        }
        terms.push_back(R"({"name": "t)" + std::to_string(t) + R"(", )" + shape + "}");
    }
    return terms;
}

// An input partitioned into 2 to 6 terms (paired inputs, as the fast paths need them).
inline std::string random_partition(std::mt19937_64& rng, const std::string& name, std::size_t& count) {
    count = 2 + rng() % 5;
    const double lo = std::uniform_real_distribution<double>(-50, 0)(rng);
    const double hi = lo + std::uniform_real_distribution<double>(1, 100)(rng);
    std::string terms;
    for (const std::string& term : ruspini_terms(rng, count, lo, hi)) terms += (terms.empty() ? "" : ", ") + term;
    return R"({"name": ")" + name + R"(", "range": [)" + number_text(lo) + ", " + number_text(hi) +
           R"(], "lock_range": )" + (rng() % 2 ? "true" : "false") + R"(, "terms": [)" + terms + "]}";
}

// A nonnegative piecewise-linear output term somewhere over [lo, hi] (partly beyond it at
// times): every shape the exact path takes, with heights below 1, shared vertices and
// vertical edges.
inline std::string random_output_term(std::mt19937_64& rng, double lo, double hi, bool continuous,
                                      std::vector<double>& vertices_so_far) {
    const double span = hi - lo;
    std::uniform_real_distribution<double> u(lo - 0.1 * span, hi + 0.1 * span);
    std::vector<double> p{u(rng), u(rng), u(rng), u(rng)};
    // Now and then a vertex of an earlier term: corners that coincide.
    for (double& x : p) {
        if (!vertices_so_far.empty() && rng() % 4 == 0) x = vertices_so_far[rng() % vertices_so_far.size()];
    }
    std::sort(p.begin(), p.end());
    p[3] += 0.05 * span;
    vertices_so_far.insert(vertices_so_far.end(), p.begin(), p.end());
    const std::string height = rng() % 3 == 0 ? number_text(std::uniform_real_distribution<double>(0.3, 1.0)(rng)) : "1";
    std::string type, parameters;
    switch (rng() % (continuous ? 5 : 6)) {
        case 0: type = "Triangle"; parameters = number_text(p[0]) + ", " + number_text(p[1]) + ", " + number_text(p[3]); break;
        case 1: type = "Trapezoid"; parameters = number_text(p[0]) + ", " + number_text(p[1]) + ", " + number_text(p[2]) + ", " + number_text(p[3]); break;
        case 2: type = "Ramp"; parameters = number_text(p[1]) + ", " + number_text(p[3]); break;
        case 3: type = "Ramp"; parameters = number_text(p[3]) + ", " + number_text(p[0]); break;
        case 4:
            type = "Discrete";  // its x must increase strictly
            for (std::size_t i = 1; i < p.size(); ++i) p[i] = std::max(p[i], p[i - 1] + 0.01 * span);
            parameters = number_text(p[0]) + ", 0, " + number_text(p[1]) + ", " +
                         number_text(std::uniform_real_distribution<double>(0, 1)(rng)) + ", " + number_text(p[2]) +
                         ", 1, " + number_text(p[3]) + ", 0";
            break;
        default:
            type = "Rectangle";
            parameters = number_text(p[0]) + ", " + number_text(std::max(p[2], p[0] + 0.01 * span));
            break;
    }
    return R"("type": ")" + type + R"(", "parameters": [)" + parameters + R"(], "height": )" + height;
}

inline std::string random_mamdani(std::mt19937_64& rng, const RandomMamdaniOptions& options = {}) {
    const std::size_t input_count = 1 + rng() % 3;
    std::vector<std::size_t> term_counts(input_count);
    std::string inputs;
    for (std::size_t i = 0; i < input_count; ++i) {
        inputs += std::string(i ? ", " : "") + random_partition(rng, "x" + std::to_string(i), term_counts[i]);
    }
    const std::size_t output_count = 1 + rng() % 2;
    std::vector<std::size_t> output_terms(output_count);
    std::string outputs;
    for (std::size_t o = 0; o < output_count; ++o) {
        const double lo = std::uniform_real_distribution<double>(-10, 10)(rng);
        const double hi = lo + std::uniform_real_distribution<double>(0.5, 20)(rng);
        output_terms[o] = 2 + rng() % 5;
        std::vector<double> vertices;
        std::string terms;
        std::string previous;
        // Half the outputs a partition, as most bases have: each term overlaps its neighbours
        // only (the envelope's usual case), with a shoulder, a plateau or a lower height at times.
        const bool partition = rng() % 2 == 0;
        if (partition) {
            std::vector<double> knots;
            const double span = hi - lo;
            for (std::size_t k = 0; k < output_terms[o] + 2; ++k) {
                knots.push_back(std::uniform_real_distribution<double>(lo - 0.05 * span, hi + 0.05 * span)(rng));
            }
            std::sort(knots.begin(), knots.end());
            for (std::size_t t = 0; t < output_terms[o]; ++t) {
                const double a = knots[t];
                const double b = knots[t + 1];
                const double c = knots[t + 2];
                std::string shape;
                switch (rng() % 4) {
                    case 0: shape = R"("type": "Trapezoid", "parameters": [)" + number_text(a) + ", " + number_text(b) + ", " +
                                    number_text(0.5 * (b + c)) + ", " + number_text(c) + "]"; break;
                    case 1: shape = t == 0 ? R"("type": "Ramp", "parameters": [)" + number_text(b) + ", " + number_text(a) + "]"
                                           : R"("type": "Ramp", "parameters": [)" + number_text(b) + ", " + number_text(c) + "]"; break;
                    default: shape = R"("type": "Triangle", "parameters": [)" + number_text(a) + ", " + number_text(b) + ", " +
                                     number_text(c) + "]"; break;
                }
                if (rng() % 4 == 0) shape += R"(, "height": )" + number_text(std::uniform_real_distribution<double>(0.3, 1.0)(rng));
                terms += std::string(t ? ", " : "") + R"({"name": "o)" + std::to_string(t) + R"(", )" + shape + "}";
            }
        }
        for (std::size_t t = 0; !partition && t < output_terms[o]; ++t) {
            // Now and then a twin of the term before: identical terms.
            const std::string shape = !previous.empty() && rng() % 8 == 0
                                          ? previous
                                          : random_output_term(rng, lo, hi, options.continuous, vertices);
            previous = shape;
            terms += std::string(t ? ", " : "") + R"({"name": "o)" + std::to_string(t) + R"(", )" + shape + "}";
        }
        outputs += std::string(o ? ", " : "") + R"({"name": "y)" + std::to_string(o) + R"(", "range": [)" +
                   number_text(lo) + ", " + number_text(hi) + R"(], "lock_range": )" + (rng() % 2 ? "true" : "false") +
                   R"(, "default": )" + number_text(lo - 1) + R"(, "aggregation": "Maximum", "defuzzifier": "Centroid", "terms": [)" +
                   terms + "]}";
    }
    std::string rules;
    const std::size_t rule_count = 1 + rng() % 12;
    for (std::size_t r = 0; r < rule_count; ++r) {
        std::string rule = "if ";
        const bool disjunction = rng() % 5 == 0;
        for (std::size_t i = 0; i < input_count; ++i) {
            if (i) rule += disjunction ? " or " : " and ";
            rule += "x" + std::to_string(i) + " is " + (options.hedges && rng() % 3 == 0 ? "very " : "") + "t" +
                    std::to_string(rng() % term_counts[i]);
        }
        rule += " then ";
        for (std::size_t o = 0, said = 0; o < output_count; ++o) {
            if (o + 1 < output_count && rng() % 3 == 0) continue;  // not every rule sets every output
            rule += std::string(said++ ? " and " : "") + "y" + std::to_string(o) + " is o" + std::to_string(rng() % output_terms[o]);
        }
        if (rng() % 3 == 0) rule += " with " + number_text(std::uniform_real_distribution<double>(0.05, 1.0)(rng));
        rules += std::string(r ? ", " : "") + "\"" + rule + "\"";
    }
    return R"({"name": "random_mamdani", "inputs": [)" + inputs + R"(], "outputs": [)" + outputs +
           R"(], "rule_blocks": [{"conjunction": "Minimum", "disjunction": "Maximum", "implication": ")" +
           (options.product ? "AlgebraicProduct" : "Minimum") + R"(", "rules": [)" + rules + "]}]}";
}

}  // namespace fuzzy_test
