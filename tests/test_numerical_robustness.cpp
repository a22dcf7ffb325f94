// Numerical robustness (docs/reliability.md): every term type, alone and inside an engine, on
// +-infinity, NaN, denormals, +-DBL_MAX, exact vertices and values outside the input range with
// and without range locking. The engine-level reference is the term itself: with the rules
// "if x is t then y is one" and "if x is not t then y is zero" a WeightedAverage output equals
// the membership degree of t at the value the engine fuzzified, so every documented input rule
// (docs/engine.md, "Edge cases") can be checked against make_term(...)->membership().

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "fuzzy/error.hpp"
#include "fuzzy/io/json_loader.hpp"
#include "fuzzy/term.hpp"

namespace {

using limits = std::numeric_limits<double>;
const double kInf = limits::infinity();
const double kNaN = limits::quiet_NaN();
const double kDenormal = limits::denorm_min();

// Parameters for every term type, all inside [-3, 3]. A new term type needs a line here; the
// first test case says which are missing.
struct TermSample {
    const char* type;
    std::vector<double> parameters;
};
const std::vector<TermSample> kMembershipSamples = {
    {"Triangle", {-1, 0, 2}},
    {"Triangle", {-1, -1, 2}},  // a shoulder
    {"Trapezoid", {-2, -1, 1, 3}},
    {"Rectangle", {-1, 1}},
    {"Ramp", {-1, 2}},
    {"Ramp", {2, -1}},
    {"Gaussian", {0.5, 0.7}},
    {"GaussianProduct", {-1, 0.5, 1, 0.8}},
    {"Bell", {0, 1.5, 2}},
    {"Sigmoid", {0.5, 4}},
    {"Sigmoid", {0.5, -4}},
    {"Discrete", {-2, 0, -1, 1, 1, 0.25, 3, 0.75}},
    {"ZShape", {-1, 1}},
    {"SShape", {-1, 1}},
    {"PiShape", {-2, -1, 1, 2}},
    {"Concave", {1, 2}},
    {"Concave", {1, -2}},  // the falling branch
    {"Cosine", {0, 2}},
    {"Spike", {0, 1}},
    {"Binary", {0, 1}},
    {"Binary", {0, -1}},
    {"SigmoidDifference", {-1, 5, 5, 1}},
    {"SigmoidProduct", {-1, 5, -5, 1}},
};
const std::vector<TermSample> kSugenoSamples = {
    {"Constant", {2.5}},
    {"Linear", {2, 1}},  // 2 x + 1 over the one input x
};

// Values that break naive arithmetic, plus zeros of both signs.
std::vector<double> hostile_values() {
    return {kInf, -kInf, limits::max(), -limits::max(), kDenormal, -kDenormal, limits::min(),
            -limits::min(), 0.0, -0.0, 1e-300, -1e-300, 1e300, -1e300};
}

// a == b for infinities, otherwise equal up to rounding (the weighted mean w v / w of one
// value may differ from v in the last bits).
bool same_value(double a, double b) {
    if (std::isinf(b)) return a == b;
    return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(b));
}

std::string json_numbers(const std::vector<double>& values) {
    std::ostringstream out;
    out.precision(17);
    for (std::size_t i = 0; i < values.size(); ++i) out << (i ? ", " : "") << values[i];
    return out.str();
}

// x in [-3, 3] with the term under test as "t"; `y` is the membership reference described at
// the top, `m` a Mamdani output over [0, 1], `lin` an unlocked Takagi-Sugeno output with a
// Linear consequent and `locked` the same clamped into [-1, 1].
std::string probe_engine(const TermSample& term, bool lock_input) {
    return std::string(R"({"inputs": [{"name": "x", "range": [-3, 3], "lock_range": )") +
           (lock_input ? "true" : "false") + R"(, "terms": [{"name": "t", "type": ")" + term.type +
           R"(", "parameters": [)" + json_numbers(term.parameters) + R"(]}]}],
      "outputs": [
        {"name": "y", "range": [0, 1], "default": -7, "defuzzifier": "WeightedAverage", "terms": [
          {"name": "one", "type": "Constant", "parameters": [1]},
          {"name": "zero", "type": "Constant", "parameters": [0]}]},
        {"name": "m", "range": [0, 1], "default": 0.25, "defuzzifier": "Centroid", "terms": [
          {"name": "a", "type": "Triangle", "parameters": [0, 0, 1]},
          {"name": "b", "type": "Triangle", "parameters": [0, 1, 1]}]},
        {"name": "lin", "range": [-1, 1], "defuzzifier": "WeightedAverage", "terms": [
          {"name": "l", "type": "Linear", "parameters": [2, 1]}]},
        {"name": "locked", "range": [-1, 1], "lock_range": true, "defuzzifier": "WeightedAverage", "terms": [
          {"name": "l", "type": "Linear", "parameters": [2, 1]}]}],
      "rule_blocks": [{"rules": [
        "if x is t then y is one and m is b",
        "if x is not t then y is zero and m is a",
        "if x is t or x is not t then lin is l and locked is l"]}]})";
}

}  // namespace

TEST_CASE("every registered term type has a numerical-robustness sample", "[numeric][term]") {
    std::set<std::string> covered;
    for (const auto& s : kMembershipSamples) covered.insert(s.type);
    for (const auto& s : kSugenoSamples) covered.insert(s.type);
    covered.insert("Function");  // built from a formula, not parameters: its own case below
    for (const std::string_view type : fuzzy::term_type_names()) {
        INFO("add parameters for '" << type << "' to tests/test_numerical_robustness.cpp");
        CHECK(covered.count(std::string(type)) == 1);
    }
}

TEST_CASE("memberships stay in [0, height] on hostile values, and +-inf is the limit at +-DBL_MAX",
          "[numeric][term]") {
    for (const TermSample& sample : kMembershipSamples) {
        for (const double height : {1.0, 0.6}) {
            INFO(sample.type << " (" << json_numbers(sample.parameters) << "), height " << height);
            const auto term = fuzzy::make_term(sample.type, sample.parameters, height);
            for (const double x : hostile_values()) {
                INFO("x = " << x);
                const double mu = term->membership(x);
                CHECK(mu >= 0.0);
                CHECK(mu <= height);
            }
            // The limit: equal, or (a hyperbolic tail such as Concave's) within a denormal.
            CHECK(std::abs(term->membership(kInf) - term->membership(limits::max())) < 1e-300);
            CHECK(std::abs(term->membership(-kInf) - term->membership(-limits::max())) < 1e-300);
            (void)term->membership(kNaN);  // unspecified, but no crash or sanitizer report
        }
    }
}

TEST_CASE("a Function membership stays in [0, 1] on hostile values", "[numeric][term]") {
    // Formulas that overflow, divide by zero or leave [0, 1] for some x: the term clips to
    // [0, 1] and turns a NaN result for a finite x into 0 (docs/rule-format.md, Function).
    for (const char* formula : {"1 / (1 + x^2)", "x / 0", "exp(x)", "log(x)", "sin(x) * 1e308 * 10", "x - x"}) {
        INFO(formula);
        fuzzy::TermContext context;
        context.formula = formula;
        const auto term = fuzzy::make_term("Function", {}, 1.0, context);
        for (const double x : hostile_values()) {
            INFO("x = " << x);
            const double mu = term->membership(x);
            CHECK(mu >= 0.0);
            CHECK(mu <= 1.0);
        }
        // NaN in gives NaN out, as for every term; the engine never asks (a NaN input gives the
        // outputs' defaults).
        CHECK(std::isnan(term->membership(kNaN)));
    }
}

TEST_CASE("piecewise-linear terms are exact at their vertices and continuous next to them",
          "[numeric][term]") {
    for (const TermSample& sample : kMembershipSamples) {
        const auto term = fuzzy::make_term(sample.type, sample.parameters, 0.8);
        const auto vertices = term->vertices();
        if (vertices.empty()) continue;
        INFO(sample.type << " (" << json_numbers(sample.parameters) << ")");
        for (const fuzzy::Vertex& v : vertices) {
            // Where the function jumps two vertices share x; the value is one of theirs.
            std::vector<double> allowed;
            for (const fuzzy::Vertex& w : vertices) {
                if (w.x == v.x) allowed.push_back(w.y);
            }
            INFO("vertex (" << v.x << ", " << v.y << ")");
            const double mu = term->membership(v.x);
            CHECK(std::find(allowed.begin(), allowed.end(), mu) != allowed.end());
            if (allowed.size() == 1) {
                // No jump here: a denormal step, or the next double, changes almost nothing.
                for (const double x : {v.x + kDenormal, v.x - kDenormal, std::nextafter(v.x, kInf),
                                       std::nextafter(v.x, -kInf)}) {
                    CHECK(std::abs(term->membership(x) - mu) < 1e-12);
                }
            }
        }
    }
}

TEST_CASE("Sugeno consequents on hostile inputs", "[numeric][term]") {
    const auto constant = fuzzy::make_term("Constant", std::vector<double>{2.5});
    const auto linear = fuzzy::make_term("Linear", std::vector<double>{2, 1}, 1.0, 1);
    for (const double x : hostile_values()) {
        INFO("x = " << x);
        CHECK(constant->value(std::vector<double>{x}) == 2.5);
        // 2 x + 1 overflows to +-inf for huge x, as IEEE arithmetic says; the engine only
        // passes it values from the input range (next test).
        const double expected = 2 * x + 1;
        CHECK(linear->value(std::vector<double>{x}) == expected);
    }
}

TEST_CASE("engines on hostile inputs follow the documented edge cases for every term type",
          "[numeric][engine]") {
    for (const TermSample& sample : kMembershipSamples) {
        const auto term = fuzzy::make_term(sample.type, sample.parameters);
        for (const bool lock : {false, true}) {
            INFO(sample.type << " (" << json_numbers(sample.parameters) << "), input lock_range " << lock);
            const fuzzy::Engine engine = fuzzy::load_engine_from_string(probe_engine(sample, lock), "probe");
            const auto run = [&](double x) { return engine.evaluate(std::vector<double>{x}); };

            // NaN: every output is its default, exactly.
            const std::vector<double> at_nan = run(kNaN);
            CHECK(at_nan[0] == -7.0);
            CHECK(at_nan[1] == 0.25);
            CHECK(std::isnan(at_nan[2]));
            CHECK(std::isnan(at_nan[3]));

            // +-infinity: the nearest end of the range, locked or not.
            CHECK(run(kInf) == run(3.0));
            CHECK(run(-kInf) == run(-3.0));

            // The membership reference at values inside the range: denormals, zeros, vertices.
            std::vector<double> inside = {kDenormal, -kDenormal, 0.0, -0.0, limits::min(), 1e-300, 3.0, -3.0};
            for (const double p : sample.parameters) inside.push_back(p);
            for (const fuzzy::Vertex& v : term->vertices()) inside.push_back(v.x);
            for (const double x : inside) {
                if (x < -3.0 || x > 3.0) continue;
                INFO("x = " << x);
                const std::vector<double> out = run(x);
                CHECK(out[0] == Approx(term->membership(x)).margin(1e-12));
                CHECK(same_value(out[2], 2 * x + 1));
            }

            // Outside the range: clamped when locked, fuzzified as is when not.
            for (const double x : {10.0, -10.0, 1e300, -1e300, limits::max(), -limits::max()}) {
                INFO("x = " << x);
                const double nearest = x > 0 ? 3.0 : -3.0;
                const std::vector<double> out = run(x);
                if (lock) {
                    CHECK(out == run(nearest));
                } else {
                    CHECK(out[0] == Approx(term->membership(x)).margin(1e-12));
                    // A Takagi-Sugeno output is its consequents' weighted mean: unlocked, it
                    // follows 2 x + 1 out of its range (documented), or overflows to +-inf.
                    CHECK(same_value(out[2], 2 * x + 1));
                }
            }

            // Whatever the input, the Mamdani output and the locked output stay in their range.
            std::vector<double> all = hostile_values();
            all.insert(all.end(), inside.begin(), inside.end());
            for (const double x : all) {
                INFO("x = " << x);
                const std::vector<double> out = run(x);
                CHECK(out[1] >= 0.0);
                CHECK(out[1] <= 1.0);
                CHECK(out[3] >= -1.0);
                CHECK(out[3] <= 1.0);
            }
        }
    }
}
