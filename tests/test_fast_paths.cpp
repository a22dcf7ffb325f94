#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "fuzzy/fuzzy.hpp"

// The compiled fast paths (piecewise-linear fuzzification from breakpoints, the grid visit)
// against the plain evaluation of the same engine. The plain engine is the same definition
// rewritten so that neither fast path applies, without changing its meaning:
// - each antecedent A becomes "(A) or (A)" (max(a, a) = a), which is not a plain conjunction,
//   so every block runs the flat rule loop;
// - each input gets one more term, a Gaussian that no rule uses, so no input is piecewise
//   linear and every term goes through its virtual membership().

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

struct RandomEngine {
    std::string fast;   // JSON of the engine
    std::string plain;  // JSON of the same engine, fast paths ruled out
    std::vector<std::vector<double>> vertices;  // per input: every term parameter (x values)
};

std::string number(double value) {
    std::ostringstream out;
    out.precision(17);
    out << value;
    return out.str();
}

// A term of input range [0, 10]; smooth terms only when `smooth`.
std::string random_term(std::mt19937_64& rng, bool smooth, std::vector<double>& xs) {
    std::uniform_real_distribution<double> u(-1.0, 11.0);
    std::vector<double> p{u(rng), u(rng), u(rng), u(rng)};
    std::sort(p.begin(), p.end());
    p[3] += 0.25;
    // Exact vertices shared between terms, as in real partitions.
    if (!xs.empty() && rng() % 2 == 0) p[0] = std::min(p[1], xs[rng() % xs.size()]);
    const double height = rng() % 3 == 0 ? 0.7 : 1.0;
    std::string type;
    std::vector<double> parameters;
    std::size_t kind = smooth ? 5 + rng() % 3 : rng() % 5;
    if (kind == 4 && !(p[0] < p[1] && p[1] < p[2])) kind = 1;  // Discrete needs increasing x
    switch (kind) {
        case 0: type = "Triangle"; parameters = {p[0], p[1], p[3]}; break;
        case 1: type = "Trapezoid"; parameters = p; break;
        case 2: type = "Ramp"; parameters = rng() % 2 ? std::vector<double>{p[1], p[3]} : std::vector<double>{p[3], p[1]}; break;
        case 3: type = "Rectangle"; parameters = {p[0], p[2]}; break;
        case 4: type = "Discrete"; parameters = {p[0], 0.0, p[1], 1.0, p[2], 0.5, p[3], 0.0}; break;
        case 5: type = "Gaussian"; parameters = {p[1], 0.5 + p[0] / 10}; break;
        case 6: type = "Bell"; parameters = {p[1], 1.0 + p[0] / 10, 2.0}; break;
        default: type = "Sigmoid"; parameters = {p[1], 2.0}; break;
    }
    if (type != "Gaussian" && type != "Bell" && type != "Sigmoid") {
        for (std::size_t k = 0; k < parameters.size(); k += type == "Discrete" ? 2 : 1) xs.push_back(parameters[k]);
    }
    std::string text = R"({"type": ")" + type + R"(", "height": )" + number(height) + R"(, "parameters": [)";
    for (std::size_t k = 0; k < parameters.size(); ++k) text += (k ? ", " : "") + number(parameters[k]);
    return text + "]}";
}

// The shape of the random engines: inputs in [1, max_inputs], terms per input in
// [min_terms, min_terms + term_spread).
struct EngineShape {
    std::size_t max_inputs = 4;
    std::size_t min_terms = 2;
    std::size_t term_spread = 4;
};

RandomEngine random_engine(std::mt19937_64& rng, EngineShape shape = {}) {
    RandomEngine engine;
    const std::size_t inputs = 1 + rng() % shape.max_inputs;
    const bool mamdani = rng() % 3 == 0;  // a second, Mamdani output besides the Sugeno one
    std::vector<std::size_t> term_counts;
    std::string fast_inputs, plain_inputs;
    for (std::size_t i = 0; i < inputs; ++i) {
        const std::size_t terms = shape.min_terms + rng() % shape.term_spread;
        term_counts.push_back(terms);
        const bool smooth_input = rng() % 4 == 0;
        std::vector<double> xs;
        std::string list;
        for (std::size_t t = 0; t < terms; ++t) {
            std::string term = random_term(rng, smooth_input && t == 0, xs);
            list += std::string(t ? ", " : "") + R"({"name": "t)" + std::to_string(t) + R"(", )" + term.substr(1);
        }
        const std::string head = std::string(i ? ", " : "") + R"({"name": "x)" + std::to_string(i) +
                                 R"(", "range": [0, 10], "lock_range": )" + (rng() % 2 ? "true" : "false") +
                                 R"(, "terms": [)";
        fast_inputs += head + list + "]}";
        plain_inputs += head + list + R"(, {"name": "unused", "type": "Gaussian", "parameters": [5, 1]}]})";
        engine.vertices.push_back(xs);
    }
    std::string outputs = R"({"name": "y", "range": [-10, 10], "default": 0.25, "defuzzifier": "WeightedAverage", "terms": [)";
    for (int c = 0; c < 6; ++c) {
        outputs += std::string(c ? ", " : "") + R"({"name": "c)" + std::to_string(c) +
                   R"(", "type": "Constant", "parameters": [)" + number(std::uniform_real_distribution<double>(-9, 9)(rng)) + "]}";
    }
    outputs += "]}";
    if (mamdani) {
        outputs += R"(, {"name": "z", "range": [0, 1], "defuzzifier": {"type": "Centroid", "resolution": 200}, "terms": [
            {"name": "lo", "type": "Triangle", "parameters": [0, 0, 0.6]},
            {"name": "hi", "type": "Triangle", "parameters": [0.4, 1, 1]}]})";
    }
    const char* conjunctions[] = {"Minimum", "AlgebraicProduct", "HamacherProduct"};
    const char* conjunction = conjunctions[rng() % 3];
    const bool grid = rng() % 4 != 0;  // otherwise some rules use "or", hedges or fewer inputs
    std::string fast_rules, plain_rules;
    std::size_t cells = 1;
    for (std::size_t count : term_counts) cells *= count;
    std::size_t written = 0;
    for (std::size_t cell = 0; cell < cells; ++cell) {
        if (rng() % 5 == 0) continue;  // sparse tables too
        std::string antecedent;
        std::size_t rest = cell;
        for (std::size_t i = 0; i < inputs; ++i) {
            const std::size_t term = rest % term_counts[i];
            rest /= term_counts[i];
            std::string proposition = "x" + std::to_string(i) + " is " + (!grid && rng() % 4 == 0 ? "very " : "") +
                                      "t" + std::to_string(term);
            if (!grid && i > 0 && rng() % 4 == 0) {
                antecedent += " or " + proposition;
            } else {
                antecedent += (i ? " and " : "") + proposition;
            }
        }
        std::string consequent = "y is c" + std::to_string(rng() % 6);
        if (mamdani) consequent += std::string(" and z is ") + (rng() % 2 ? "hi" : "lo");
        const std::string weight = rng() % 4 == 0 ? " with 0.5" : "";
        const std::string sep = written++ ? ", " : "";
        fast_rules += sep + "\"if " + antecedent + " then " + consequent + weight + "\"";
        plain_rules += sep + "\"if (" + antecedent + ") or (" + antecedent + ") then " + consequent + weight + "\"";
    }
    if (written == 0) {
        fast_rules = plain_rules = "\"if x0 is t0 then y is c0\"";
    }
    const auto json = [&](const std::string& input_list, const std::string& rules) {
        return R"({"inputs": [)" + input_list + R"(], "outputs": [)" + outputs +
               R"(], "rule_blocks": [{"conjunction": ")" + conjunction +
               R"(", "disjunction": "Maximum", "implication": "Minimum", "rules": [)" + rules + "]}]}";
    };
    engine.fast = json(fast_inputs, fast_rules);
    engine.plain = json(plain_inputs, plain_rules);
    return engine;
}

bool same(double a, double b, double tolerance) {
    if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
    return std::abs(a - b) <= tolerance;
}

// Evaluates both engines of `definition` on `rows` random inputs and requires the same
// outputs. Inputs: exact vertices (where pieces meet and sets jump) and, with `neighbours`,
// the doubles next to them (where the bucket scan stops one breakpoint earlier or later),
// values out of range, +-infinity, NaN, and uniform values.
// Neighbours only when asked: one ulp from a vertex a term can be a few ulps above 0, where
// the plain membership() of some shapes (Discrete, interpolating y0 + dy * t) loses all its
// digits to cancellation, so that a weighted average of such degrees is not a fair reference.
void check_against_plain(std::mt19937_64& rng, const RandomEngine& definition, int rows, bool neighbours = false) {
    const fuzzy::Engine fast = fuzzy::load_engine_from_string(definition.fast);
    const fuzzy::Engine plain = fuzzy::load_engine_from_string(definition.plain);
    fuzzy::Workspace fast_workspace = fast.make_workspace();
    fuzzy::Workspace plain_workspace = plain.make_workspace();
    const std::size_t inputs = fast.inputs().size();
    std::vector<double> fast_out(fast.outputs().size()), plain_out(plain.outputs().size());
    for (int row = 0; row < rows; ++row) {
        std::vector<double> x(inputs);
        for (std::size_t i = 0; i < inputs; ++i) {
            const std::vector<double>& vertices = definition.vertices[i];
            const double vertex = vertices.empty() ? 5.0 : vertices[rng() % vertices.size()];
            const unsigned kind = static_cast<unsigned>(rng() % 12);
            switch (neighbours || (kind != 3 && kind != 4) ? kind : 0) {
                case 0: case 1: case 2: x[i] = vertex; break;  // exact vertices
                case 3: x[i] = std::nextafter(vertex, -kInf); break;
                case 4: x[i] = std::nextafter(vertex, kInf); break;
                case 5: x[i] = std::uniform_real_distribution<double>(-5, 15)(rng); break;  // out of range
                case 6: x[i] = row % 7 == 0 ? kNaN : (rng() % 2 ? kInf : -kInf); break;
                default: x[i] = std::uniform_real_distribution<double>(0, 10)(rng); break;
            }
        }
        fast.evaluate(x, fast_out, fast_workspace);
        plain.evaluate(x, plain_out, plain_workspace);
        for (std::size_t o = 0; o < fast_out.size(); ++o) {
            std::ostringstream row_inputs;
            row_inputs.precision(17);
            for (const double value : x) row_inputs << value << ' ';
            INFO("row " << row << " inputs " << row_inputs.str() << "output " << o << " fast " << fast_out[o]
                        << " plain " << plain_out[o]);
            // Mamdani outputs integrate the same set sampled at the same points.
            REQUIRE(same(fast_out[o], plain_out[o], 1e-12));
        }
    }
}

}  // namespace

TEST_CASE("Fast paths equal the plain evaluation on random engines and inputs", "[engine][fast][grid]") {
    std::mt19937_64 rng(20261214);
    for (int trial = 0; trial < 300; ++trial) {
        const RandomEngine definition = random_engine(rng);
        INFO("trial " << trial << "\n" << definition.fast);
        check_against_plain(rng, definition, 200);
    }
}

TEST_CASE("Fast paths equal the plain evaluation on grids of 1 to 6 inputs with single-term inputs",
          "[engine][fast][grid]") {
    // Up to 6 grid dimensions (the straight-line pair visit's limit), inputs of 1 to 3 terms:
    // a one-term input has one nonzero slot or none, and the pair visit pads the second.
    std::mt19937_64 rng(20261215);
    for (int trial = 0; trial < 150; ++trial) {
        const RandomEngine definition = random_engine(rng, EngineShape{6, 1, 3});
        INFO("trial " << trial << "\n" << definition.fast);
        check_against_plain(rng, definition, 100);
    }
}

TEST_CASE("Crowded and evenly spread breakpoints: bucket lookup and binary search", "[engine][fast]") {
    // Input a: 24 evenly spaced triangles (one breakpoint per bucket, the bucket scan).
    // Input b: breakpoints 1e-9 apart next to one far away, so that more than
    // kMaxBucketScan share a bucket (the binary search). Both against the plain engine.
    std::string a_terms, b_terms;
    std::vector<double> a_vertices, b_vertices;
    for (int t = 0; t < 24; ++t) {
        const double c = t * 0.5;
        a_terms += std::string(t ? ", " : "") + R"({"name": "t)" + std::to_string(t) + R"(", "type": "Triangle", "parameters": [)" +
                   number(c - 0.5) + ", " + number(c) + ", " + number(c + 0.5) + "]}";
        a_vertices.insert(a_vertices.end(), {c - 0.5, c, c + 0.5});
    }
    for (int t = 0; t < 5; ++t) {
        const double c = 1.0 + t * 1e-9;
        b_terms += std::string(t ? ", " : "") + R"({"name": "t)" + std::to_string(t) + R"(", "type": "Triangle", "parameters": [)" +
                   number(c - 1e-9) + ", " + number(c) + ", " + number(c + 1e-9) + "]}";
        b_vertices.insert(b_vertices.end(), {c - 1e-9, c, c + 1e-9});
    }
    b_terms += R"(, {"name": "t5", "type": "Ramp", "parameters": [2, 9]})";
    b_vertices.insert(b_vertices.end(), {2.0, 9.0});
    std::string fast_rules, plain_rules;
    for (int i = 0; i < 24; ++i) {
        for (int j = 0; j < 6; ++j) {
            const std::string antecedent = "a is t" + std::to_string(i) + " and b is t" + std::to_string(j);
            const std::string consequent = " then y is c" + std::to_string((i + j) % 3);
            const std::string sep = fast_rules.empty() ? "" : ", ";
            fast_rules += sep + "\"if " + antecedent + consequent + "\"";
            plain_rules += sep + "\"if (" + antecedent + ") or (" + antecedent + ")" + consequent + "\"";
        }
    }
    const auto json = [&](const std::string& extra, const std::string& rules) {
        return R"({"inputs": [{"name": "a", "range": [0, 12], "terms": [)" + a_terms + extra +
               R"(]}, {"name": "b", "range": [0, 10], "lock_range": true, "terms": [)" + b_terms + extra +
               R"(]}], "outputs": [{"name": "y", "range": [-10, 10], "defuzzifier": "WeightedAverage", "terms": [
                 {"name": "c0", "type": "Constant", "parameters": [-3]}, {"name": "c1", "type": "Constant", "parameters": [2]},
                 {"name": "c2", "type": "Constant", "parameters": [7]}]}],
               "rule_blocks": [{"conjunction": "AlgebraicProduct", "rules": [)" + rules + "]}]}";
    };
    RandomEngine definition;
    definition.fast = json("", fast_rules);
    definition.plain = json(R"(, {"name": "unused", "type": "Gaussian", "parameters": [5, 1]})", plain_rules);
    definition.vertices = {a_vertices, b_vertices};
    std::mt19937_64 rng(11);
    check_against_plain(rng, definition, 5000, true);
}

TEST_CASE("The compiled fuzzification reproduces every term's membership", "[engine][fast]") {
    // One input per shape, evaluated at its vertices, between them and beyond: a one-rule-per-
    // term Sugeno engine whose output is the degree of that term (the weighted average of
    // constant 1 against a rule that always fires at weight 1 with constant 0 would need an
    // extra input; instead each term's rule is its own block-free engine).
    const char* shapes[] = {
        R"({"type": "Triangle", "parameters": [1, 1, 4]})",       R"({"type": "Triangle", "parameters": [1, 4, 4]})",
        R"({"type": "Trapezoid", "parameters": [1, 2, 2, 6]})",   R"({"type": "Rectangle", "parameters": [2, 5]})",
        R"({"type": "Ramp", "parameters": [6, 2]})",              R"({"type": "Ramp", "parameters": [2, 6]})",
        R"({"type": "Discrete", "parameters": [1, 0.2, 3, 1, 5, 0.4, 7, 0.9]})",
    };
    for (const char* shape : shapes) {
        INFO(shape);
        const std::string json = std::string(R"({"inputs": [{"name": "x", "range": [0, 8], "terms": [{"name": "a", )") +
                                 (shape + 1) + R"(, {"name": "one", "type": "Rectangle", "parameters": [-100, 100]}]}],
            "outputs": [{"name": "y", "range": [0, 1], "defuzzifier": "WeightedSum", "terms": [
              {"name": "one", "type": "Constant", "parameters": [1]}]}],
            "rule_blocks": [{"rules": ["if x is a then y is one"]}]})";
        const fuzzy::Engine engine = fuzzy::load_engine_from_string(json);
        const fuzzy::Term& term = *engine.inputs()[0].terms[0].shape;
        for (double x = -1.0; x <= 9.0; x += 0.125) {
            // WeightedSum of one rule with constant 1 is the rule's activation: the degree.
            const double expected = term.membership(x);
            const double got = engine.evaluate(std::vector<double>{x})[0];
            INFO("x = " << x);
            if (expected == 0.0) {
                CHECK(std::isnan(got));  // no rule fired: the default
            } else {
                CHECK(got == Approx(expected).margin(1e-15));
            }
        }
        // The same term through the grid and the packed paired tables (two rules make a grid;
        // "one" is 1 on the whole line, so the WeightedSum is degree(a) * 1 + 1 * 0).
        const std::string grid_json =
            std::string(R"({"inputs": [{"name": "x", "range": [0, 8], "terms": [{"name": "a", )") + (shape + 1) +
            R"(, {"name": "one", "type": "Rectangle", "parameters": [-100, 100]}]}],
            "outputs": [{"name": "y", "range": [0, 1], "defuzzifier": "WeightedSum", "terms": [
              {"name": "one", "type": "Constant", "parameters": [1]}, {"name": "zero", "type": "Constant", "parameters": [0]}]}],
            "rule_blocks": [{"rules": ["if x is a then y is one", "if x is one then y is zero"]}]})";
        const fuzzy::Engine grid = fuzzy::load_engine_from_string(grid_json);
        const std::vector<double> vertices = [&] {
            std::vector<double> xs;
            for (const fuzzy::Vertex& v : term.vertices()) xs.push_back(v.x);
            return xs;
        }();
        for (double x = -1.0; x <= 9.0; x += 0.125) {
            const double expected = term.membership(x);
            const double got = grid.evaluate(std::vector<double>{x})[0];
            INFO("grid, x = " << x);
            if (std::find(vertices.begin(), vertices.end(), x) != vertices.end() || expected == 0.0 || expected == 1.0) {
                CHECK(got == expected);  // vertices, zeros and plateaus exactly
            } else {
                CHECK(got == Approx(expected).margin(1e-15));
            }
        }
    }
}

TEST_CASE("Exact centroid of the track-keeping base agrees with 10^6-sample integration", "[engine][exact]") {
    const std::string path = std::string(FUZZY_RULES_DIR) + "/track_keeping.json";
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    const auto with_resolution = [&](int resolution) {
        fuzzy::EngineDefinition definition = fuzzy::read_engine_definition(text.str(), path);
        for (fuzzy::OutputVariable& output : definition.outputs) {
            output.defuzzifier = fuzzy::make_defuzzifier("Centroid", resolution);
        }
        return fuzzy::Engine(std::move(definition));
    };
    const fuzzy::Engine exact = with_resolution(0);
    const fuzzy::Engine sampled = with_resolution(1'000'000);
    REQUIRE(exact.outputs()[0].defuzzifier->resolution() == 0);
    std::vector<double> ds;
    for (double d = -0.5; d <= 5.5; d += 0.0625) ds.push_back(d);
    // Near + Middle = 1 here, so the clipping corners of S and M fall within an ulp of each
    // other: once a 0/0 slope and a read past the line table (a wrong beta, 0.148).
    ds.push_back(0.73896014637909124);
    std::mt19937_64 rng(7);
    for (int k = 0; k < 200; ++k) ds.push_back(std::uniform_real_distribution<double>(0, 5)(rng));
    for (const double d : ds) {
        const std::vector<double> x{d};
        const auto e = exact.evaluate(x);
        const auto s = sampled.evaluate(x);
        INFO("d = " << d);
        // Midpoint sampling of these shapes at 10^6 points is accurate to about 1e-12.
        CHECK(e[0] == Approx(s[0]).margin(1e-9));
        CHECK(e[1] == Approx(s[1]).margin(1e-9));
    }
}
