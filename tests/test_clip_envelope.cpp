#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "fuzzy/defuzzifier.hpp"
#include "fuzzy/engine.hpp"
#include "fuzzy/io/json_loader.hpp"
#include "support/random_mamdani.hpp"

// An engine's exact Centroid under Minimum implication and Maximum aggregation integrates the
// clipped envelope (src/defuzzifier/clip_envelope.hpp: a fixed sequence of operations, the
// one the vector batch runs). Held here to closed forms, to the merging integration of the
// Centroid defuzzifier (an independent algorithm, itself held to 10^6 samples in
// test_exact_integration.cpp) on a random family, and to 10^6 samples directly.

namespace {

const std::string kRules = FUZZY_RULES_DIR;

// Per output, each term's highest activation in this evaluation, from explain(): the
// aggregated set that evaluate() integrated.
std::vector<std::vector<fuzzy::ActivatedTerm>> implied_sets(const fuzzy::Engine& engine,
                                                            const fuzzy::Explanation& explanation) {
    const auto minimum = fuzzy::TNorm::minimum().function();
    std::vector<std::map<std::string, double>> degrees(engine.outputs().size());
    for (const fuzzy::FiredRule& rule : explanation.fired) {
        for (const fuzzy::FiredRule::Contribution& c : rule.contributions) {
            double& degree = degrees[c.output][c.term];
            degree = std::max(degree, rule.activation);
        }
    }
    std::vector<std::vector<fuzzy::ActivatedTerm>> sets(engine.outputs().size());
    for (std::size_t o = 0; o < sets.size(); ++o) {
        for (const auto& term : engine.outputs()[o].terms) {
            const auto found = degrees[o].find(term.name);
            if (found != degrees[o].end() && found->second > 0.0) {
                sets[o].push_back(fuzzy::ActivatedTerm{term.shape.get(), found->second, minimum});
            }
        }
    }
    return sets;
}

// What evaluate() makes of a centroid: the default without area, lock_range clamps.
double settled(const fuzzy::Engine& engine, std::size_t o, double centroid) {
    const auto& output = engine.outputs()[o];
    double value = std::isnan(centroid) ? output.default_value : centroid;
    if (output.lock_range) value = std::clamp(value, output.range.min, output.range.max);
    return value;
}

double sampled_centroid(const std::vector<fuzzy::ActivatedTerm>& set, double lo, double hi, int samples) {
    double area = 0.0;
    double moment = 0.0;
    const double dx = (hi - lo) / samples;
    for (int i = 0; i < samples; ++i) {
        const double x = lo + (i + 0.5) * dx;
        double y = 0.0;
        for (const fuzzy::ActivatedTerm& t : set) y = std::max(y, std::min(t.term->membership(x), t.degree));
        area += y;
        moment += y * x;
    }
    return area > 0.0 ? moment / area : std::numeric_limits<double>::quiet_NaN();
}

std::vector<double> random_inputs(const fuzzy::Engine& engine, std::mt19937_64& rng) {
    std::vector<double> x;
    for (const auto& input : engine.inputs()) {
        const double span = input.range.max - input.range.min;
        x.push_back(std::uniform_real_distribution<double>(input.range.min - 0.05 * span,
                                                           input.range.max + 0.05 * span)(rng));
        // At times exactly on a term's vertex: degrees of 1, clip levels at a corner's height.
        if (rng() % 6 == 0) {
            const auto vertices = input.terms[rng() % input.terms.size()].shape->vertices();
            if (!vertices.empty()) x.back() = vertices[rng() % vertices.size()].x;
        }
    }
    return x;
}

}  // namespace

TEST_CASE("The track-keeping base's exact centroid meets closed forms", "[defuzzifier][exact][envelope]") {
    const fuzzy::Engine engine = fuzzy::load_engine(kRules + "/track_keeping.json");
    fuzzy::Workspace workspace = engine.make_workspace();
    std::vector<double> out(2);
    // d = 0: alpha is B and beta is S at 1, the triangles' centroids (a + b + c) / 3.
    engine.evaluate(std::vector<double>{0.0}, out, workspace);
    CHECK(out[0] == Approx(2.5 / 3).epsilon(1e-15));
    CHECK(out[1] == Approx(0.5 / 3).epsilon(1e-15));
    // d = 1.25: Near and Middle at 0.5. alpha = max(M, B) clipped at 0.5: 2x on [0, 0.25],
    // then 0.5 up to 1; beta is its mirror image.
    engine.evaluate(std::vector<double>{1.25}, out, workspace);
    const double alpha = (2.0 * std::pow(0.25, 3) / 3.0 + 0.25 * (1.0 - 0.0625)) / 0.4375;
    CHECK(out[0] == Approx(alpha).epsilon(1e-15));
    CHECK(out[1] == Approx(1.0 - alpha).epsilon(1e-15));
    // d = 2.5: only Middle, at 1: M for both, centroid 0.5.
    engine.evaluate(std::vector<double>{2.5}, out, workspace);
    CHECK(out[0] == Approx(0.5).epsilon(1e-15));
    CHECK(out[1] == Approx(0.5).epsilon(1e-15));
}

TEST_CASE("Exact Mamdani centroids of random engines agree with the merging integration", "[defuzzifier][exact][envelope]") {
    std::mt19937_64 rng(20261218);
    const auto centroid = fuzzy::make_defuzzifier("Centroid", 0);
    std::size_t compared = 0;
    std::size_t with_area = 0;
    double worst = 0.0;
    for (int e = 0; e < 400; ++e) {
        const std::string json = fuzzy_test::random_mamdani(rng);
        const fuzzy::Engine engine = fuzzy::load_engine_from_string(json, "random mamdani");
        fuzzy::Workspace workspace = engine.make_workspace();
        std::vector<double> out(engine.outputs().size());
        for (int r = 0; r < 40; ++r) {
            const std::vector<double> x = random_inputs(engine, rng);
            engine.evaluate(x, out, workspace);
            const auto sets = implied_sets(engine, engine.explain(x));
            for (std::size_t o = 0; o < out.size(); ++o) {
                const auto& range = engine.outputs()[o].range;
                const double merged = sets[o].empty() ? std::numeric_limits<double>::quiet_NaN()
                                                      : centroid->defuzzify(fuzzy::FuzzyOutput{sets[o], fuzzy::SNorm::maximum()},
                                                                            range.min, range.max);
                const double expected = settled(engine, o, merged);
                const double error = std::abs(out[o] - expected) / (range.max - range.min);
                if (!(error <= 1e-12)) {
                    INFO(json);
                    INFO("row " << r << ", output " << o << ": " << out[o] << " vs " << expected);
                    CHECK(error <= 1e-12);
                }
                worst = std::max(worst, error);
                ++compared;
                with_area += std::isnan(merged) ? 0 : 1;
            }
        }
    }
    INFO("worst relative difference " << worst);
    CHECK(compared > 20'000);
    CHECK(with_area > compared / 2);  // most rows fire something: the family is not vacuous
}

TEST_CASE("Exact Mamdani centroids agree with 10^6 samples of the implied set", "[defuzzifier][exact][envelope]") {
    std::mt19937_64 rng(181226);
    fuzzy_test::RandomMamdaniOptions options;
    options.continuous = true;  // a jump would leave the midpoint rule an error of order 1/N
    int checked = 0;
    for (int e = 0; e < 60 && checked < 40; ++e) {
        const fuzzy::Engine engine = fuzzy::load_engine_from_string(fuzzy_test::random_mamdani(rng, options), "random");
        fuzzy::Workspace workspace = engine.make_workspace();
        std::vector<double> out(engine.outputs().size());
        const std::vector<double> x = random_inputs(engine, rng);
        engine.evaluate(x, out, workspace);
        const auto sets = implied_sets(engine, engine.explain(x));
        for (std::size_t o = 0; o < out.size(); ++o) {
            if (sets[o].empty()) continue;
            const auto& range = engine.outputs()[o].range;
            const double sampled = sampled_centroid(sets[o], range.min, range.max, 1'000'000);
            if (std::isnan(sampled)) continue;
            CHECK(std::abs(out[o] - settled(engine, o, sampled)) <= 1e-9 * (range.max - range.min));
            ++checked;
        }
    }
    CHECK(checked >= 40);
}

TEST_CASE("Exact Mamdani centroid on degenerate sets", "[defuzzifier][exact][envelope]") {
    // Identical terms, a term clipped at exactly its plateau, vertical edges, a term that is
    // zero over the whole range, a zero-width plateau and a level line: against the merging
    // integration and hand-computed values.
    const std::string json = R"({"name": "degenerate", "inputs": [
        {"name": "x", "range": [0, 1], "terms": [
          {"name": "lo", "type": "Ramp", "parameters": [1, 0]}, {"name": "hi", "type": "Ramp", "parameters": [0, 1]}]}],
      "outputs": [{"name": "y", "range": [0, 10], "default": -1, "defuzzifier": "Centroid", "terms": [
          {"name": "a", "type": "Trapezoid", "parameters": [0, 2, 4, 6], "height": 0.5},
          {"name": "a2", "type": "Trapezoid", "parameters": [0, 2, 4, 6], "height": 0.5},
          {"name": "box", "type": "Rectangle", "parameters": [5, 7]},
          {"name": "away", "type": "Triangle", "parameters": [20, 21, 22]},
          {"name": "spike", "type": "Triangle", "parameters": [8, 8, 8.5]},
          {"name": "level", "type": "Rectangle", "parameters": [-1, 11], "height": 0.25}]}],
      "rule_blocks": [{"rules": [
          "if x is lo then y is a and y is a2", "if x is hi then y is box",
          "if x is hi then y is away", "if x is lo then y is spike", "if x is hi then y is level with 0.1"]}]})";
    const fuzzy::Engine engine = fuzzy::load_engine_from_string(json, "degenerate");
    fuzzy::Workspace workspace = engine.make_workspace();
    std::vector<double> out(1);
    const auto centroid = fuzzy::make_defuzzifier("Centroid", 0);
    for (const double x : {0.0, 0.5, 0.25, 0.75, 1.0, 1e-12, 1.0 - 1e-12}) {
        const std::vector<double> in{x};
        engine.evaluate(in, out, workspace);
        const auto sets = implied_sets(engine, engine.explain(in));
        const double merged = centroid->defuzzify(fuzzy::FuzzyOutput{sets[0], fuzzy::SNorm::maximum()}, 0, 10);
        INFO("x = " << x);
        CHECK(out[0] == Approx(merged).epsilon(1e-13));
    }
    // x = 0: a (and its twin) at 1, clipped at its own plateau of 0.5, and the spike: the
    // trapezoid's centroid is 3 by symmetry, area 0.5 * 4 = 2; the spike's area 0.25 at 8 + 0.5/3.
    engine.evaluate(std::vector<double>{0.0}, out, workspace);
    CHECK(out[0] == Approx((2.0 * 3.0 + 0.25 * (8.0 + 0.5 / 3.0)) / 2.25).epsilon(1e-14));
    // x = 1: the box at 1 over [5, 7] and the level line at 0.1 over [0, 10], the away term
    // outside the range adds nothing: area 2 * 0.9 + 10 * 0.1 = 2.8, moment 0.9 * 12 + 0.1 * 50.
    engine.evaluate(std::vector<double>{1.0}, out, workspace);
    CHECK(out[0] == Approx((0.9 * 12.0 + 0.1 * 50.0) / 2.8).epsilon(1e-14));
}
