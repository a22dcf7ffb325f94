// Activation methods, chained engines, lock-previous and engine types, checked against
// fuzzylite 6 itself (linked as the oracle) on small engines written for the purpose, and
// against values computed by hand.

#include <catch2/catch.hpp>

#include <fl/Headers.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "fuzzy/engine.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/io/fll_reader.hpp"
#include "fuzzy/io/fll_writer.hpp"
#include "fuzzy/io/json_loader.hpp"

namespace {

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
        text.replace(at, from.size(), to);
    }
    return text;
}

/// Evaluates `rows` in sequence with both libraries (one workspace, one fuzzylite engine, so
/// that lock-previous state carries over) and returns the largest difference; NaN must match.
struct Comparison {
    double max_difference = 0.0;
    std::size_t nan_mismatches = 0;
    std::size_t values = 0;
};

/// `theirs`: fuzzylite's engine when it cannot import `fll` itself (by default it does).
Comparison compare_with_fuzzylite(const std::string& fll, const std::vector<std::vector<double>>& rows,
                                  std::unique_ptr<fl::Engine> theirs = nullptr) {
    const fuzzy::Engine ours = fuzzy::load_fll_from_string(fll);
    if (!theirs) theirs.reset(fl::FllImporter().fromString(fll));
    REQUIRE(theirs->numberOfInputVariables() == ours.inputs().size());
    REQUIRE(theirs->numberOfOutputVariables() == ours.outputs().size());
    fuzzy::Workspace workspace = ours.make_workspace();
    std::vector<double> outputs(ours.outputs().size());
    Comparison result;
    for (const std::vector<double>& row : rows) {
        for (std::size_t i = 0; i < row.size(); ++i) theirs->getInputVariable(i)->setValue(row[i]);
        theirs->process();
        ours.evaluate(row, outputs, workspace);
        for (std::size_t o = 0; o < outputs.size(); ++o) {
            const double expected = theirs->getOutputVariable(o)->getValue();
            ++result.values;
            if (std::isnan(expected) != std::isnan(outputs[o])) {
                ++result.nan_mismatches;
                UNSCOPED_INFO("row x0=" << row[0] << " output " << o << ": fuzzylite " << expected
                                        << ", ours " << outputs[o]);
            } else if (!std::isnan(expected)) {
                result.max_difference = std::max(result.max_difference, std::abs(expected - outputs[o]));
            }
        }
    }
    return result;
}

std::vector<std::vector<double>> grid_1d(double min, double max, int count) {
    std::vector<std::vector<double>> rows;
    for (int i = 0; i < count; ++i) rows.push_back({min + (max - min) * (i + 0.5) / count});
    rows.push_back({min});
    rows.push_back({max});
    return rows;
}

std::vector<std::vector<double>> grid_2d(double min, double max, int count) {
    std::vector<std::vector<double>> rows;
    for (int i = 0; i <= count; ++i) {
        for (int j = 0; j <= count; ++j) {
            rows.push_back({min + (max - min) * (i + 0.21) / (count + 1), min + (max - min) * (j + 0.37) / (count + 1)});
        }
    }
    return rows;
}

// Three overlapping terms, so that one to three rules fire; weights make degrees differ.
// At x = 0.25: a = 0.75, b = 0.25, c = 0.5 (weights 1).
const char* const kActivationEngine = R"(Engine: activation
InputVariable: x
  range: 0.000 1.000
  term: a Triangle -1.000 0.000 1.000
  term: b Triangle 0.000 1.000 2.000
  term: c Triangle 0.000 0.500 1.000
OutputVariable: y
  range: 0.000 4.000
  aggregation: none
  defuzzifier: WeightedAverage TakagiSugeno
  default: nan
  term: A Constant 1.000
  term: B Constant 2.000
  term: C Constant 3.000
OutputVariable: s
  range: 0.000 4.000
  aggregation: none
  defuzzifier: WeightedSum TakagiSugeno
  default: nan
  term: A Constant 1.000
  term: B Constant 2.000
  term: C Constant 3.000
OutputVariable: m
  range: 0.000 3.000
  aggregation: Maximum
  defuzzifier: Centroid 300
  default: nan
  term: A Triangle 0.000 0.500 1.500
  term: B Triangle 0.500 1.500 2.500
  term: C Triangle 1.500 2.500 3.000
RuleBlock:
  conjunction: Minimum
  disjunction: Maximum
  implication: Minimum
  activation: METHOD
  rule: if x is a then y is A and s is A and m is A
  rule: if x is b then y is B and s is B and m is B
  rule: if x is c then y is C and s is C and m is C
)";

std::string activation_engine(const std::string& method, const std::string& weights = "") {
    std::string fll = replace_all(kActivationEngine, "METHOD", method);
    if (!weights.empty()) {
        std::istringstream in(weights);
        std::string w;
        for (const char* term : {"m is A", "m is B", "m is C"}) {
            in >> w;
            fll = replace_all(fll, std::string(term) + "\n", std::string(term) + " with " + w + "\n");
        }
    }
    return fll;
}

const char* const kMethods[] = {
    "General",        "First",        "First 2 0.3",      "First 1 0.6",   "Last",
    "Last 2 0.0",     "Last 1 0.6",   "Highest 1",        "Highest 2",     "Lowest 1",
    "Lowest 2",       "Proportional", "Threshold",        "Threshold >= 0.5", "Threshold > 0.5",
    "Threshold < 0.5", "Threshold <= 0.25", "Threshold == 0.25", "Threshold != 0.25", "Highest 0",
};

}  // namespace

TEST_CASE("activation methods: hand-computed degrees at x = 0.25", "[engine][activation]") {
    // a = 0.75 (A = 1), b = 0.25 (B = 2), c = 0.5 (C = 3); y is the weighted average, s the
    // weighted sum.
    struct Case {
        const char* method;
        double average;
        double sum;
    };
    const Case cases[] = {
        {"General", (0.75 * 1 + 0.25 * 2 + 0.5 * 3) / 1.5, 0.75 * 1 + 0.25 * 2 + 0.5 * 3},
        {"Highest 1", 1.0, 0.75},
        {"Highest 2", (0.75 + 1.5) / 1.25, 0.75 + 1.5},
        {"Lowest 1", 2.0, 0.5},
        {"Lowest 2", (0.5 + 1.5) / 0.75, 0.5 + 1.5},
        {"First 1 0.3", 1.0, 0.75},
        {"First 2 0.3", (0.75 + 1.5) / 1.25, 0.75 + 1.5},
        {"Last 1 0.3", 3.0, 1.5},
        {"Last 2 0.0", (0.5 + 1.5) / 0.75, 0.5 + 1.5},
        {"Proportional", (0.75 * 1 + 0.25 * 2 + 0.5 * 3) / 1.5, (0.75 * 1 + 0.25 * 2 + 0.5 * 3) / 1.5},
        {"Threshold >= 0.5", (0.75 + 1.5) / 1.25, 0.75 + 1.5},
        {"Threshold < 0.5", 2.0, 0.5},
        {"Threshold == 0.25", 2.0, 0.5},
    };
    for (const Case& c : cases) {
        DYNAMIC_SECTION(c.method) {
            const fuzzy::Engine engine = fuzzy::load_fll_from_string(activation_engine(c.method));
            const std::vector<double> out = engine.evaluate(std::vector<double>{0.25});
            CHECK(out[0] == Approx(c.average).epsilon(1e-12));
            CHECK(out[1] == Approx(c.sum).epsilon(1e-12));
        }
    }
}

TEST_CASE("activation methods match fuzzylite", "[engine][activation][fuzzylite]") {
    for (const char* method : kMethods) {
        for (const char* weights : {"", "1.0 0.8 0.6"}) {
            DYNAMIC_SECTION(method << " weights '" << weights << "'") {
                const Comparison c = compare_with_fuzzylite(activation_engine(method, weights), grid_1d(0, 1, 200));
                INFO("max difference " << c.max_difference << " over " << c.values << " values");
                CHECK(c.nan_mismatches == 0);
                // Centroid 300 is sampled in both libraries the same way; the sums differ in
                // the last bits only.
                CHECK(c.max_difference <= 1e-9);
            }
        }
    }
}

TEST_CASE("activation methods on a two-input Sugeno grid match fuzzylite", "[engine][activation][fuzzylite]") {
    // A block the grid path would take with General activation: the other methods must use
    // the general path.
    const std::string base = R"(Engine: grid
InputVariable: x
  range: 0.000 1.000
  term: lo Triangle -1.000 0.000 1.000
  term: hi Triangle 0.000 1.000 2.000
InputVariable: z
  range: 0.000 1.000
  term: lo Triangle -1.000 0.000 1.000
  term: hi Triangle 0.000 1.000 2.000
OutputVariable: y
  range: 0.000 10.000
  aggregation: none
  defuzzifier: WeightedAverage TakagiSugeno
  default: 7.000
  term: a Constant 1.000
  term: b Constant 2.000
  term: c Constant 4.000
  term: d Constant 8.000
RuleBlock:
  conjunction: AlgebraicProduct
  implication: none
  activation: METHOD
  rule: if x is lo and z is lo then y is a
  rule: if x is lo and z is hi then y is b
  rule: if x is hi and z is lo then y is c
  rule: if x is hi and z is hi then y is d
)";
    for (const char* method : kMethods) {
        DYNAMIC_SECTION(method) {
            const Comparison c = compare_with_fuzzylite(replace_all(base, "METHOD", method), grid_2d(0, 1, 24));
            INFO("max difference " << c.max_difference);
            CHECK(c.nan_mismatches == 0);
            CHECK(c.max_difference <= 1e-12);
        }
    }
}

TEST_CASE("activation methods: JSON, FLL and their round trips", "[engine][activation]") {
    const fuzzy::Engine from_fll = fuzzy::load_fll_from_string(activation_engine("Threshold != 0.25"));
    const fuzzy::Activation& activation = from_fll.rule_blocks()[0].activation;
    CHECK(activation.method == fuzzy::Activation::Method::threshold);
    CHECK(activation.comparison == fuzzy::Activation::Comparison::not_equal);
    CHECK(activation.threshold == 0.25);
    const std::string fll = fuzzy::to_fll(from_fll);
    CHECK(fll.find("activation: Threshold != 0.25\n") != std::string::npos);
    const fuzzy::Engine again = fuzzy::load_fll_from_string(fll);
    CHECK(again.rule_blocks()[0].activation == activation);
    const fuzzy::Engine from_json = fuzzy::load_engine_from_string(fuzzy::to_json(from_fll));
    CHECK(from_json.rule_blocks()[0].activation == activation);

    const fuzzy::Engine first = fuzzy::load_fll_from_string(activation_engine("First 2 0.3"));
    const std::string json = fuzzy::to_json(first);
    CHECK(json.find("\"type\": \"First\"") != std::string::npos);
    CHECK(fuzzy::load_engine_from_string(json).rule_blocks()[0].activation == first.rule_blocks()[0].activation);
}

TEST_CASE("activation methods: malformed FLL names the line and column", "[engine][activation]") {
    struct Case {
        const char* method;
        const char* location;
        const char* detail;
    };
    // "  activation: " puts the method at column 15 on line 35.
    const Case cases[] = {
        {"Often", "35:15", "unknown activation 'Often'"},
        {"General 2", "35:23", "expected nothing after 'General'"},
        {"Highest 1 2", "35:25", "too many parameters for activation 'Highest'"},
        {"First -1", "35:21", "expected a whole number of rules >= 0, got '-1'"},
        {"First 1.5", "35:21", "expected a whole number of rules >= 0, got '1.5'"},
        {"Threshold => 0.5", "35:25", "expected a comparison (<, <=, ==, !=, >=, >), got '=>'"},
        {"Threshold >= nan", "35:28", "expected a finite activation threshold"},
    };
    for (const Case& c : cases) {
        DYNAMIC_SECTION(c.method) {
            try {
                (void)fuzzy::load_fll_from_string(activation_engine(c.method));
                FAIL("loaded");
            } catch (const fuzzy::Error& error) {
                INFO(error.what());
                CHECK(error.location() == c.location);
                CHECK(error.detail().rfind(c.detail, 0) == 0);
            }
        }
    }
}

namespace {

std::string read_text(const std::filesystem::path& path) {
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace

#ifdef FUZZY_FLL_EXAMPLES_DIR
TEST_CASE("chained engines: fuzzylite's Laundry matches fuzzylite", "[engine][chained][fuzzylite]") {
    const std::string fll = read_text(std::filesystem::path(FUZZY_FLL_EXAMPLES_DIR) / "mamdani/Laundry.fll");
    const Comparison c = compare_with_fuzzylite(fll, grid_2d(0, 6, 30));
    INFO("max difference " << c.max_difference);
    CHECK(c.nan_mismatches == 0);
    CHECK(c.max_difference <= 1e-9);
}
#endif

namespace {

// Two blocks: the first sets `p` from `x`, the second tests `p` (and `x`) to set `q`; the
// third block's first rule tests `q` before any rule of that block implies more of it.
const char* const kChainedEngine = R"(Engine: chained
InputVariable: x
  range: 0.000 1.000
  term: lo Triangle -1.000 0.000 1.000
  term: mid Triangle 0.000 0.500 1.000
  term: hi Triangle 0.000 1.000 2.000
OutputVariable: p
  range: 0.000 1.000
  aggregation: AGGREGATION
  defuzzifier: Centroid 200
  default: nan
  term: small Triangle 0.000 0.250 0.500
  term: large Triangle 0.500 0.750 1.000
OutputVariable: q
  range: 0.000 10.000
  aggregation: none
  defuzzifier: WeightedAverage TakagiSugeno
  default: nan
  term: one Constant 1.000
  term: five Constant 5.000
  term: nine Constant 9.000
RuleBlock: first
  conjunction: Minimum
  disjunction: Maximum
  implication: Minimum
  activation: General
  rule: if x is lo then p is small
  rule: if x is mid then p is large with 0.7
  rule: if x is hi then p is small with 0.4
RuleBlock: second
  conjunction: AlgebraicProduct
  disjunction: Maximum
  implication: Minimum
  activation: SECOND
  rule: if p is very small then q is one
  rule: if p is large and x is somewhat hi then q is five
  rule: if p is small or p is large then q is nine with 0.5
RuleBlock: third
  conjunction: Minimum
  disjunction: Maximum
  implication: Minimum
  activation: General
  rule: if q is nine then p is large with 0.3
  rule: if x is hi then q is nine
  rule: if q is nine then q is five with 0.2
)";

}  // namespace

TEST_CASE("chained engines match fuzzylite: several blocks, hedges, order within a block", "[engine][chained][fuzzylite]") {
    for (const char* aggregation : {"Maximum", "AlgebraicSum"}) {
        for (const char* second : {"General", "Highest 1", "Proportional", "Last 2 0.1", "First 1 0.2"}) {
            DYNAMIC_SECTION(aggregation << ", second block " << second) {
                const std::string fll =
                    replace_all(replace_all(kChainedEngine, "AGGREGATION", aggregation), "SECOND", second);
                const Comparison c = compare_with_fuzzylite(fll, grid_1d(0, 1, 200));
                INFO("max difference " << c.max_difference);
                CHECK(c.nan_mismatches == 0);
                CHECK(c.max_difference <= 1e-9);
            }
        }
    }
}

TEST_CASE("chained engines: an output tested before it is implied reads 0", "[engine][chained]") {
    // Rule 1 tests p before rule 2 implies it: it never fires, so q only gets rule 3.
    const fuzzy::Engine engine = fuzzy::load_fll_from_string(R"(Engine: order
InputVariable: x
  range: 0 1
  term: all Triangle -1 0.5 2
OutputVariable: p
  range: 0 1
  aggregation: none
  defuzzifier: WeightedAverage TakagiSugeno
  term: c Constant 0.5
OutputVariable: q
  range: 0 10
  aggregation: none
  defuzzifier: WeightedAverage TakagiSugeno
  term: early Constant 1
  term: late Constant 9
RuleBlock:
  conjunction: Minimum
  rule: if p is c then q is early
  rule: if x is all then p is c
  rule: if p is c then q is late
)");
    // x = 0.5: all = 1, so p's term c has degree 1 after rule 2; q = 9 (only rule 3 fired).
    const std::vector<double> out = engine.evaluate(std::vector<double>{0.5});
    CHECK(out[0] == 0.5);
    CHECK(out[1] == 9.0);
}

TEST_CASE("lock-previous keeps the last value when no rule fires, as fuzzylite", "[engine][lock-previous][fuzzylite]") {
    // No term covers (0.4, 0.6): there no rule fires. The default is 3 for one output.
    const std::string fll = R"(Engine: previous
InputVariable: x
  range: 0.000 1.000
  term: lo Triangle -0.100 0.000 0.400
  term: hi Triangle 0.600 1.000 1.100
OutputVariable: y
  range: 0.000 10.000
  lock-range: LOCK
  aggregation: none
  defuzzifier: WeightedAverage TakagiSugeno
  default: 30.000
  lock-previous: true
  term: a Constant 2.000
  term: b Constant 8.000
OutputVariable: z
  range: 0.000 1.000
  aggregation: Maximum
  defuzzifier: Centroid 100
  default: nan
  lock-previous: true
  term: a Triangle 0.000 0.200 0.400
  term: b Triangle 0.600 0.800 1.000
OutputVariable: w
  range: 0.000 10.000
  aggregation: none
  defuzzifier: WeightedAverage TakagiSugeno
  default: 3.000
  lock-previous: false
  term: a Constant 2.000
  term: b Constant 8.000
RuleBlock:
  conjunction: Minimum
  implication: Minimum
  rule: if x is lo then y is a and z is a and w is a
  rule: if x is hi then y is b and z is b and w is b
)";
    // Starting inside the gap (no previous value yet), then in and out of it.
    const std::vector<std::vector<double>> rows = {{0.5}, {0.45}, {0.1}, {0.5}, {0.55}, {0.9}, {0.5},
                                                   {0.3}, {0.52}, {1.0}, {0.49}, {0.0}, {0.5}};
    for (const char* lock : {"false", "true"}) {
        DYNAMIC_SECTION("lock-range " << lock) {
            const std::string text = replace_all(fll, "LOCK", lock);
            const Comparison c = compare_with_fuzzylite(text, rows);
            CHECK(c.nan_mismatches == 0);
            CHECK(c.max_difference <= 1e-12);
            // By hand: before any rule fired y is its default (30, or 10 when locked into
            // [0, 10]); afterwards the gap keeps the last value.
            const fuzzy::Engine engine = fuzzy::load_fll_from_string(text);
            fuzzy::Workspace workspace = engine.make_workspace();
            std::vector<double> out(3);
            engine.evaluate(std::vector<double>{0.5}, out, workspace);
            CHECK(out[0] == (std::string(lock) == "true" ? 10.0 : 30.0));
            CHECK(std::isnan(out[1]));
            CHECK(out[2] == 3.0);
            engine.evaluate(std::vector<double>{0.9}, out, workspace);
            CHECK(out[0] == 8.0);
            const double z = out[1];
            engine.evaluate(std::vector<double>{0.5}, out, workspace);
            CHECK(out[0] == 8.0);
            CHECK(out[1] == z);
            CHECK(out[2] == 3.0);
            // A fresh sequence forgets the state; the engine never held it.
            workspace.reset_state();
            engine.evaluate(std::vector<double>{0.5}, out, workspace);
            CHECK(out[0] == (std::string(lock) == "true" ? 10.0 : 30.0));
            CHECK(std::isnan(out[1]));
            // evaluate_batch keeps the row order on one workspace.
            const std::vector<double> batch_in = {0.5, 0.9, 0.5};
            std::vector<double> batch_out(9);
            engine.evaluate_batch(batch_in, batch_out, 4);
            CHECK(batch_out[6] == 8.0);
            CHECK(batch_out[7] == z);
        }
    }
}

TEST_CASE("engine types are fuzzylite's", "[engine][type][fuzzylite]") {
    const auto fuzzylite_type = [](const std::string& fll) {
        std::unique_ptr<fl::Engine> engine(fl::FllImporter().fromString(fll));
        std::string name;
        engine->type(&name);
        return name;
    };
    const std::string larsen = replace_all(activation_engine("General"), "implication: Minimum", "implication: AlgebraicProduct");
    // Only the Mamdani output, so that fuzzylite may call it Larsen.
    std::string mamdani_only = larsen;
    mamdani_only.erase(mamdani_only.find("OutputVariable: y"), mamdani_only.find("OutputVariable: m") - mamdani_only.find("OutputVariable: y"));
    mamdani_only = replace_all(replace_all(mamdani_only, "y is A and s is A and ", ""), "y is B and s is B and ", "");
    mamdani_only = replace_all(mamdani_only, "y is C and s is C and ", "");
    CHECK(fuzzylite_type(mamdani_only) == "Larsen");
    CHECK(fuzzy::to_string(fuzzy::load_fll_from_string(mamdani_only).type()) == "Larsen");
    const std::string minimum = replace_all(mamdani_only, "AlgebraicProduct", "Minimum");
    CHECK(fuzzylite_type(minimum) == "Mamdani");
    CHECK(fuzzy::load_fll_from_string(minimum).type() == fuzzy::EngineType::mamdani);
    CHECK(fuzzy::load_fll_from_string(larsen).type() == fuzzy::EngineType::hybrid);
}

TEST_CASE("chained engines and lock-previous survive JSON and FLL round trips; explain agrees", "[engine][chained][lock-previous]") {
    const std::string fll = replace_all(replace_all(kChainedEngine, "AGGREGATION", "Maximum"), "SECOND", "Lowest 2");
    const fuzzy::Engine engine = fuzzy::load_fll_from_string(
        replace_all(fll, "  default: nan\n  term: one", "  default: nan\n  lock-previous: true\n  term: one"));
    REQUIRE(engine.outputs()[1].lock_previous);
    const fuzzy::Engine from_json = fuzzy::load_engine_from_string(fuzzy::to_json(engine));
    const fuzzy::Engine from_fll = fuzzy::load_fll_from_string(fuzzy::to_fll(engine));
    CHECK(from_json.outputs()[1].lock_previous);
    CHECK(from_fll.outputs()[1].lock_previous);
    CHECK(fuzzy::to_fll(from_json).find("rule: if p is very small then q is one") != std::string::npos);
    for (const std::vector<double>& row : grid_1d(0, 1, 50)) {
        const std::vector<double> expected = engine.evaluate(row);
        const fuzzy::Explanation explanation = engine.explain(row);
        for (const fuzzy::Engine* other : {&from_json, &from_fll}) {
            const std::vector<double> got = other->evaluate(row);
            for (std::size_t o = 0; o < expected.size(); ++o) {
                if (std::isnan(expected[o])) {
                    CHECK(std::isnan(got[o]));
                } else {
                    CHECK(got[o] == expected[o]);
                }
            }
        }
        for (std::size_t o = 0; o < expected.size(); ++o) {
            if (std::isnan(expected[o])) {
                CHECK(std::isnan(explanation.outputs[o]));
            } else {
                CHECK(explanation.outputs[o] == expected[o]);
            }
        }
    }
}

namespace {

// fuzzylite's own Tsukamoto example: Ramp, Sigmoid, SShape/ZShape and Concave outputs, all
// WeightedAverage Automatic over monotonic terms.
std::string tsukamoto_example() {
    std::ifstream in(std::string(FUZZY_FLL_EXAMPLES_DIR) + "/tsukamoto/tsukamoto.fll");
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

std::unique_ptr<fl::Term> fuzzylite_term(const std::string& type, double a, double b, double height) {
    if (type == "Ramp") return std::make_unique<fl::Ramp>("t", a, b, height);
    if (type == "Sigmoid") return std::make_unique<fl::Sigmoid>("t", a, b, height);
    if (type == "SShape") return std::make_unique<fl::SShape>("t", a, b, height);
    if (type == "ZShape") return std::make_unique<fl::ZShape>("t", a, b, height);
    return std::make_unique<fl::Concave>("t", a, b, height);
}

}  // namespace

TEST_CASE("Tsukamoto inverses of the monotonic terms are fuzzylite's", "[engine][tsukamoto][fuzzylite]") {
    struct Case {
        const char* type;
        double a, b, height;
    };
    // Rising, falling, flat (a slope-0 Sigmoid; flat Ramp/SShape/ZShape are refused) and
    // scaled shapes of every monotonic term, at degrees 0, 1, beyond, and within 1e-6 of 0 and 1.
    const Case cases[] = {
        {"Ramp", 0.0, 0.25, 1.0},   {"Ramp", 0.6, 0.4, 1.0},     {"Ramp", 0.0, 1.0, 0.5},
        {"Sigmoid", 0.5, -30.0, 1.0}, {"Sigmoid", 0.13, 30.0, 1.0}, {"Sigmoid", 0.5, 0.0, 1.0}, {"Sigmoid", 0.4, 8.0, 0.7},
        {"SShape", 0.0, 0.25, 1.0}, {"SShape", 0.2, 0.9, 0.6},
        {"ZShape", 0.3, 0.6, 1.0},  {"ZShape", 0.1, 0.8, 0.6},
        {"Concave", 0.5, 0.4, 1.0}, {"Concave", 0.24, 0.25, 1.0}, {"Concave", 0.9, 1.0, 1.0}, {"Concave", 0.3, 0.7, 0.8},
    };
    std::vector<double> degrees = {0.0, 1e-9, 5e-7, 2e-6, 1.0 - 5e-7, 1.0 - 2e-6, 1.0, 1.2, -0.1};
    for (int i = 1; i < 40; ++i) degrees.push_back(i / 40.0);
    for (const Case& c : cases) {
        const std::vector<double> parameters = {c.a, c.b};
        const auto ours = fuzzy::make_term(c.type, parameters, c.height);
        const auto theirs = fuzzylite_term(c.type, c.a, c.b, c.height);
        CHECK(ours->is_monotonic());
        CHECK(theirs->isMonotonic());
        for (double degree : degrees) {
            const double expected = theirs->tsukamoto(degree, 0.02, 1.0);
            const double actual = ours->tsukamoto(degree, 0.02, 1.0);
            INFO(c.type << " " << c.a << " " << c.b << " height " << c.height << " degree " << degree
                        << ": fuzzylite " << expected << ", ours " << actual);
            CHECK(std::isnan(expected) == std::isnan(actual));
            if (!std::isnan(expected)) CHECK((expected == actual || std::abs(expected - actual) <= 1e-12));
        }
    }
    const std::vector<double> triangle = {0.0, 0.5, 1.0};
    CHECK_FALSE(fuzzy::make_term("Triangle", triangle)->is_monotonic());
    CHECK(std::isnan(fuzzy::make_term("Triangle", triangle)->tsukamoto(0.5, 0.0, 1.0)));
}

TEST_CASE("Tsukamoto engines match fuzzylite", "[engine][tsukamoto][fuzzylite]") {
    const std::string example = tsukamoto_example();
    REQUIRE(example.find("WeightedAverage Automatic") != std::string::npos);
    const std::vector<std::string> variants = {
        example,
        replace_all(example, "WeightedAverage Automatic", "WeightedAverage Tsukamoto"),
        replace_all(example, "WeightedAverage Automatic", "WeightedSum Tsukamoto"),
        // Hedges and rule weights change the degree each term is inverted at.
        replace_all(replace_all(example, "Concaves is a\n", "Concaves is very a\n"), "Concaves is c\n",
                    "Concaves is somewhat c with 0.6\n"),
    };
    for (std::size_t v = 0; v < variants.size(); ++v) {
        DYNAMIC_SECTION("variant " << v) {
            const Comparison c = compare_with_fuzzylite(variants[v], grid_1d(-10, 10, 1000));
            CHECK(c.nan_mismatches == 0);
            CHECK(c.max_difference <= 1e-12);
        }
    }
}

TEST_CASE("Tsukamoto engine types, explain and round trips", "[engine][tsukamoto][type][fuzzylite]") {
    const auto fuzzylite_type = [](const std::string& fll) {
        std::unique_ptr<fl::Engine> engine(fl::FllImporter().fromString(fll));
        std::string name;
        engine->type(&name);
        return name;
    };
    const std::string example = tsukamoto_example();
    CHECK(fuzzylite_type(example) == "Tsukamoto");
    const fuzzy::Engine engine = fuzzy::load_fll_from_string(example);
    CHECK(engine.type() == fuzzy::EngineType::tsukamoto);
    CHECK(fuzzy::to_string(engine.type()) == "Tsukamoto");

    // A Takagi-Sugeno output beside the Tsukamoto ones: fuzzylite calls it InverseTsukamoto.
    const std::string mixed = replace_all(example, "OutputVariable: Concaves",
                                          "OutputVariable: k\n  range: 0 1\n  defuzzifier: WeightedAverage Automatic\n"
                                          "  term: c Constant 0.7\nOutputVariable: Concaves");
    const std::string mixed_rules = replace_all(mixed, "Concaves is c", "Concaves is c and k is c");
    CHECK(fuzzylite_type(mixed_rules) == "Inverse Tsukamoto");
    CHECK(fuzzy::to_string(fuzzy::load_fll_from_string(mixed_rules).type()) == "Inverse Tsukamoto");
    const Comparison c = compare_with_fuzzylite(mixed_rules, grid_1d(-10, 10, 200));
    CHECK(c.nan_mismatches == 0);
    CHECK(c.max_difference <= 1e-12);

    // FLL and JSON keep the mode; the reloaded engines answer the same.
    const std::string fll = fuzzy::to_fll(engine);
    CHECK(fuzzylite_type(fll) == "Tsukamoto");
    const fuzzy::Engine from_fll = fuzzy::load_fll_from_string(fll);
    const std::string json = fuzzy::to_json(engine);
    CHECK(json.find("\"mode\": \"Tsukamoto\"") != std::string::npos);
    const fuzzy::Engine from_json = fuzzy::load_engine_from_string(json);
    CHECK(from_json.type() == fuzzy::EngineType::tsukamoto);
    for (double x = -10.0; x <= 10.0; x += 0.37) {
        const std::vector<double> in = {x};
        const std::vector<double> a = engine.evaluate(in);
        const std::vector<double> b = from_fll.evaluate(in);
        const std::vector<double> d = from_json.evaluate(in);
        for (std::size_t o = 0; o < 4; ++o) {
            CHECK(a[o] == b[o]);
            CHECK(a[o] == d[o]);
        }
    }
    // explain reports each rule's Tsukamoto value z and its share of the output.
    const std::vector<double> in = {-2.0};
    const auto explanation = engine.explain(in);
    double share = 0.0;
    for (const auto& fired : explanation.fired) {
        for (const auto& contribution : fired.contributions) {
            if (contribution.output == 0) share += contribution.share;
        }
    }
    CHECK(std::abs(share - engine.evaluate(in)[0]) <= 1e-12);

    // Non-monotonic terms cannot be inverted: refused with the line and column.
    const std::string triangle = replace_all(example, "term: b Ramp 0.600 0.400", "term: b Triangle 0.3 0.5 0.7");
    try {
        (void)fuzzy::load_fll_from_string(triangle);
        FAIL("expected an error");
    } catch (const fuzzy::Error& error) {
        CHECK(error.location() == "14:32");
        CHECK(std::string(error.what()).find("needs monotonic terms") != std::string::npos);
    }
}

// fuzzylite 6's Consequent::modify hedges the activation in place: each consequent inherits the
// hedges of the ones before it (ConsequentHedging::cumulative, which the FLL reader chooses).
// Degrees stay above fuzzylite's 1e-6 firing threshold on these grids except near the ends,
// where both sides give the default.
TEST_CASE("cumulative consequent hedging matches fuzzylite", "[engine][hedge][fuzzylite]") {
    const std::string kHedgedConsequents = R"(Engine: hedged
InputVariable: x
  range: 0 1
  term: lo Triangle -1 0 1
  term: hi Triangle 0 1 2
OutputVariable: s
  range: 0 1
  aggregation: none
  defuzzifier: WeightedAverage TakagiSugeno
  default: nan
  term: a Constant 0.2
  term: b Constant 0.9
OutputVariable: t
  range: 0 1
  aggregation: none
  defuzzifier: WeightedAverage TakagiSugeno
  default: nan
  term: a Constant 0.2
  term: b Constant 0.9
OutputVariable: m
  range: 0 1
  aggregation: AGGREGATION
  defuzzifier: Centroid 200
  default: nan
  term: a Triangle 0 0.3 0.6
  term: b Triangle 0.4 0.7 1
RuleBlock: b
  conjunction: Minimum
  disjunction: Maximum
  implication: Minimum
  activation: General
  rule: if x is lo then s is extremely a and m is very a and t is somewhat a
  rule: if x is hi then t is seldom b and s is not b and m is b
  rule: if x is very hi then m is somewhat b and s is very a
)";
    for (const char* aggregation : {"Maximum", "AlgebraicSum"}) {
        DYNAMIC_SECTION(aggregation) {
            const std::string fll = replace_all(kHedgedConsequents, "AGGREGATION", aggregation);
            CHECK(fuzzy::load_fll_from_string(fll).consequent_hedging() == fuzzy::ConsequentHedging::cumulative);
            const Comparison c = compare_with_fuzzylite(fll, grid_1d(0.01, 0.99, 200));
            INFO("max difference " << c.max_difference);
            CHECK(c.nan_mismatches == 0);
            CHECK(c.max_difference <= 1e-12);
            // The same engine hedging each consequent on its own differs.
            fuzzy::EngineDefinition independent = fuzzy::read_fll(fll);
            independent.consequent_hedging = fuzzy::ConsequentHedging::independent;
            const fuzzy::Engine other(independent);
            const fuzzy::Engine ours = fuzzy::load_fll_from_string(fll);
            CHECK(other.evaluate(std::vector<double>{0.3}) != ours.evaluate(std::vector<double>{0.3}));
        }
    }
}

namespace {

// Functions reading outputs in both orders: `early` reads `late` (declared after it: the
// previous evaluation's value, NaN at first, which max(., ~1) turns into -1 in both
// libraries), `mid` reads `early` (this evaluation's) and itself (the previous one), `late`
// reads `early` and `mid` (this evaluation's) and itself, and is clamped by lock-range before
// anyone reads it. Rule weights, a Linear next to the Functions, WeightedSum and lock-previous
// complete it. Every input lies strictly inside (0, 1), where every term is nonzero, so no
// output is left without a fired rule.
const char* const kFunctionOutputsEngine = R"(Engine: function_outputs
InputVariable: u
  range: 0.000 1.000
  term: low Triangle -1.000 0.000 1.000
  term: high Triangle 0.000 1.000 2.000
InputVariable: v
  range: 0.000 1.000
  term: low Triangle -1.000 0.000 1.000
  term: high Triangle 0.000 1.000 2.000
OutputVariable: early
  range: -10.000 10.000
  aggregation: none
  defuzzifier: WeightedAverage TakagiSugeno
  default: nan
  term: e1 Function 0.5 * max(late, ~1) + u
  term: e2 Constant 0.300
OutputVariable: mid
  range: -10.000 10.000
  aggregation: none
  defuzzifier: WeightedSum TakagiSugeno
  default: nan
  lock-previous: true
  term: m1 Linear 1.000 2.000 0.500
  term: m2 Function early - v + 0.5 * max(mid, ~2)
OutputVariable: late
  range: -1.000 1.500
  lock-range: true
  aggregation: none
  defuzzifier: WeightedAverage TakagiSugeno
  default: 0.000
  term: l1 Function 3 * fabs(early - mid) - 0.5 * max(late, 0)
  term: l2 Constant 1.000
RuleBlock:
  conjunction: Minimum
  disjunction: Maximum
  implication: none
  activation: General
  rule: if u is low and v is low then early is e1 and mid is m1
  rule: if u is high then early is e2 and late is l1
  rule: if v is high then mid is m2 and late is l2
  rule: if u is low or v is high then late is l1 with 0.5
)";

/// fuzzylite's engine for `fll`, its Function formulas loaded once every variable exists.
/// fuzzylite's FLL importer evaluates a formula while loading it, so it refuses one naming a
/// variable declared later ("unknown variable <late>"); an engine built in code has no such
/// limit, and that is the meaning compared here: each term is imported as "Function 0", then
/// given its formula.
std::unique_ptr<fl::Engine> fuzzylite_with_functions_loaded_last(const std::string& fll) {
    std::vector<std::string> formulas;
    std::istringstream in(fll);
    std::string placeholder;
    for (std::string line; std::getline(in, line);) {
        const std::size_t at = line.find(" Function ");
        if (line.find("term:") != std::string::npos && at != std::string::npos) {
            formulas.push_back(line.substr(at + 10));
            line = line.substr(0, at) + " Function 0";
        }
        placeholder += line + "\n";
    }
    std::unique_ptr<fl::Engine> engine(fl::FllImporter().fromString(placeholder));
    std::size_t next = 0;
    std::vector<fl::Variable*> variables;
    for (std::size_t i = 0; i < engine->numberOfInputVariables(); ++i) variables.push_back(engine->getInputVariable(i));
    for (std::size_t o = 0; o < engine->numberOfOutputVariables(); ++o) variables.push_back(engine->getOutputVariable(o));
    for (fl::Variable* variable : variables) {
        for (std::size_t t = 0; t < variable->numberOfTerms(); ++t) {
            if (auto* function = dynamic_cast<fl::Function*>(variable->getTerm(t))) function->load(formulas.at(next++));
        }
    }
    REQUIRE(next == formulas.size());
    return engine;
}

}  // namespace

TEST_CASE("Function consequents reading outputs match fuzzylite in sequence", "[engine][function-outputs][fuzzylite]") {
    std::vector<std::vector<double>> rows = grid_2d(0.0, 1.0, 30);
    std::mt19937_64 generator(20261215);
    std::uniform_real_distribution<double> inside(1e-3, 1.0 - 1e-3);
    for (int r = 0; r < 500; ++r) rows.push_back({inside(generator), inside(generator)});
    const Comparison c =
        compare_with_fuzzylite(kFunctionOutputsEngine, rows, fuzzylite_with_functions_loaded_last(kFunctionOutputsEngine));
    CHECK(c.values == rows.size() * 3);
    CHECK(c.nan_mismatches == 0);
    CHECK(c.max_difference <= 1e-12);  // measured: 0 (the same sums in the same order)

    // The first evaluation reads late's NaN: e1 = 0.5 x -1 + u. At u = v = 0.5 every term is
    // 0.5, so early = (0.5 (u - 0.5) + 0.5 x 0.3) / 1 = 0.15.
    const fuzzy::Engine engine = fuzzy::load_fll_from_string(kFunctionOutputsEngine);
    fuzzy::Workspace workspace = engine.make_workspace();
    std::vector<double> out(3);
    engine.evaluate(std::vector<double>{0.5, 0.5}, out, workspace);
    CHECK(out[0] == Approx(0.15).epsilon(1e-14));
}

#ifdef FUZZY_FLL_EXAMPLES_DIR
TEST_CASE("fuzzylite's approximation example matches fuzzylite in sequence", "[engine][function-outputs][fuzzylite]") {
    std::ifstream in(std::string(FUZZY_FLL_EXAMPLES_DIR) + "/takagi-sugeno/approximation.fll");
    std::stringstream text;
    text << in.rdbuf();
    // x = 0 first (sin(x)/x is NaN there: both give NaN, there being no previous value yet;
    // later, fuzzylite would keep trueFx's NaN where we take its previous value, docs/engine.md
    // Edge cases), then random points with x = 10 (no rule for outputFx: lock-previous) now and
    // then. Measured: no difference at all; the tolerance leaves room for a compiler's
    // contractions.
    std::vector<std::vector<double>> rows = {{0.0}};
    std::mt19937_64 generator(4);
    std::uniform_real_distribution<double> inside(1e-6, 10.0);
    for (int r = 0; r < 2000; ++r) rows.push_back({r % 97 == 5 ? 10.0 : inside(generator)});
    const Comparison c = compare_with_fuzzylite(text.str(), rows);
    CHECK(c.nan_mismatches == 0);
    CHECK(c.max_difference <= 1e-15);
}
#endif
