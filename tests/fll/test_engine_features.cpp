// Activation methods, chained engines, lock-previous and engine types, checked against
// fuzzylite 6 itself (linked as the oracle) on small engines written for the purpose, and
// against values computed by hand.

#include <catch2/catch.hpp>

#include <fl/Headers.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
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

Comparison compare_with_fuzzylite(const std::string& fll, const std::vector<std::vector<double>>& rows) {
    const fuzzy::Engine ours = fuzzy::load_fll_from_string(fll);
    std::unique_ptr<fl::Engine> theirs(fl::FllImporter().fromString(fll));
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
