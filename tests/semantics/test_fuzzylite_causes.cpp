// The ten differences between the library's own semantics and fuzzylite's (issue 13), each
// on a minimal engine: FLL read as fuzzylite means it gives fuzzylite 6's value, the same
// engine with the library's own semantics gives the library's. fuzzylite's values were
// obtained by running its tool on each engine below (`fuzzylite -i case.fll -of fld -d
// row.fld -decimals 17`, fuzzylite 6.0 from Debian 12) and are hard-coded; the [oracle] test
// at the end re-runs the tool on the same files when it is installed.

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "fuzzy/engine.hpp"
#include "fuzzy/io/fll_reader.hpp"

#ifdef FUZZY_FUZZYLITE_PATH
#include "fuzzylite_tool.hpp"
#endif

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Inputs a (and b) with one term r, by default Ramp 0 10 on [0, 10]: a degree is input / 10.
std::string inputs(int count, const std::string& term = "Ramp 0 10", const std::string& range = "0 10") {
    std::string text;
    for (int i = 0; i < count; ++i) {
        text += std::string("InputVariable: ") + (i == 0 ? "a" : "b") + "\n  enabled: true\n  range: " + range +
                "\n  lock-range: false\n  term: r " + term + "\n";
    }
    return text;
}

// A Takagi-Sugeno output z on [0, 1] with one Constant 1 term.
std::string sugeno(const std::string& defuzzifier = "WeightedSum", const std::string& default_value = "nan") {
    return "OutputVariable: z\n  enabled: true\n  range: 0 1\n  lock-range: false\n  aggregation: none\n"
           "  defuzzifier: " + defuzzifier + " TakagiSugeno\n  default: " + default_value +
           "\n  lock-previous: false\n  term: one Constant 1\n";
}

// A Mamdani output y on [0, 1].
std::string mamdani(const std::string& defuzzifier, const std::vector<std::string>& terms,
                    const std::string& aggregation = "Maximum") {
    std::string text = "OutputVariable: y\n  enabled: true\n  range: 0 1\n  lock-range: false\n  aggregation: " +
                       aggregation + "\n  defuzzifier: " + defuzzifier + "\n  default: nan\n  lock-previous: false\n";
    for (const std::string& term : terms) text += "  term: " + term + "\n";
    return text;
}

std::string block(const std::vector<std::string>& rules, const std::string& conjunction = "Minimum",
                  const std::string& disjunction = "Maximum", const std::string& implication = "none") {
    std::string text = "RuleBlock: rules\n  enabled: true\n  conjunction: " + conjunction + "\n  disjunction: " +
                       disjunction + "\n  implication: " + implication + "\n  activation: General\n";
    for (const std::string& rule : rules) text += "  rule: " + rule + "\n";
    return text;
}

struct Case {
    std::string name;
    std::string fll;
    std::vector<double> inputs;
    double fuzzylite;  ///< fuzzylite 6's output (its tool, 17 decimals)
    double own;        ///< the library's own semantics
    double own_margin = 1e-12;
};

std::vector<Case> cases() {
    const std::string mamdani_rule = "if a is r then y is t";
    return {
        // 1. NormalizedSum: (a + b) / max(1, a + b) in fuzzylite, / max(1, max(a, b)) ours.
        {"normalized_sum", "Engine: e\n" + inputs(2) + sugeno() + block({"if a is r or b is r then z is one"}, "Minimum", "NormalizedSum"),
         {8, 6}, 1.0, 1.4},
        {"normalized_sum_aggregation", "Engine: e\n" + inputs(2) + mamdani("Centroid 100", {"t Triangle 0 0.2 1"}, "NormalizedSum") +
         block({"if a is r then y is t", "if b is r then y is t"}, "Minimum", "Maximum", "Minimum"),
         {8, 6}, 0.43333333333333335, 0.4142222222222224, 1e-9},  // own: the same midpoint sum in Python
        // 2. Bisector at a finite resolution: fuzzylite walks samples in from both ends; we
        // interpolate inside the crossing sample, or the middle of a gap of zero.
        {"bisector", "Engine: e\n" + inputs(1) + mamdani("Bisector 10", {"t Triangle 0 0.2 1"}) + block({mamdani_rule}, "Minimum", "Maximum", "Minimum"),
         {10}, 0.40499999999999997, 0.36923076923076925, 1e-9},
        {"bisector_gap", "Engine: e\n" + inputs(1) + mamdani("Bisector 100", {"low Triangle 0 0.1 0.2", "high Triangle 0.8 0.9 1"}) +
         block({"if a is r then y is low", "if a is r then y is high"}, "Minimum", "Maximum", "Minimum"),
         {10}, 0.79999999999999993, 0.2, 1e-9},
        // 3. A rule fires in fuzzylite only at a degree of 1e-6 or more.
        {"firing_threshold", "Engine: e\n" + inputs(1) + sugeno() + block({"if a is r then z is one"}), {0.000005}, kNaN, 5e-7},
        // 4. Of-maximum scans with 1e-6 comparisons against relative 1e-12 ties.
        {"smallest_of_maximum", "Engine: e\n" + inputs(1) + mamdani("SmallestOfMaximum 100", {"t Triangle 0 0.5 1"}) + block({mamdani_rule}, "Minimum", "Maximum", "HamacherProduct"),
         {0.01}, 0.27500000000000002, 0.495},
        {"mean_of_maximum", "Engine: e\n" + inputs(1) + mamdani("MeanOfMaximum 100", {"t Triangle 0 0.5 1"}) + block({mamdani_rule}, "Minimum", "Maximum", "HamacherProduct"),
         {0.01}, 0.54500000000000004, 0.5},
        {"largest_of_maximum", "Engine: e\n" + inputs(1) + mamdani("LargestOfMaximum 100", {"t Triangle 0 0.5 1"}) + block({mamdani_rule}, "Minimum", "Maximum", "HamacherProduct"),
         {0.01}, 0.92500000000000004, 0.505},
        // 5. A fired set that is zero everywhere (max(0, 0.5 t + 0.05 - 1) = 0).
        {"zero_set_smallest", "Engine: e\n" + inputs(1) + mamdani("SmallestOfMaximum 100", {"t Triangle 0 0.5 1 0.5"}) + block({mamdani_rule}, "Minimum", "Maximum", "BoundedDifference"),
         {0.5}, 0.005, kNaN},
        {"zero_set_mean", "Engine: e\n" + inputs(1) + mamdani("MeanOfMaximum 100", {"t Triangle 0 0.5 1 0.5"}) + block({mamdani_rule}, "Minimum", "Maximum", "BoundedDifference"),
         {0.5}, 0.5, kNaN},
        {"zero_set_largest", "Engine: e\n" + inputs(1) + mamdani("LargestOfMaximum 100", {"t Triangle 0 0.5 1 0.5"}) + block({mamdani_rule}, "Minimum", "Maximum", "BoundedDifference"),
         {0.5}, 0.995, kNaN},
        // 6. Drastic norms compare with 1 and 0 within 1e-6.
        {"drastic_product", "Engine: e\n" + inputs(2) + sugeno() + block({"if a is r and b is r then z is one"}, "DrasticProduct"),
         {9.999995, 5}, 0.5, kNaN},
        {"drastic_sum", "Engine: e\n" + inputs(2) + sugeno() + block({"if a is r or b is r then z is one"}, "Minimum", "DrasticSum"),
         {0.000005, 5}, 0.5, 1.0},
        // 7. Nilpotent norms compare a + b with 1 within 1e-6.
        {"nilpotent_maximum", "Engine: e\n" + inputs(2) + sugeno() + block({"if a is r or b is r then z is one"}, "Minimum", "NilpotentMaximum"),
         {6, 3.999995}, 1.0, 0.6},
        {"nilpotent_minimum", "Engine: e\n" + inputs(2) + sugeno() + block({"if a is r and b is r then z is one"}, "NilpotentMinimum"),
         {6, 4.000005}, kNaN, 0.4000005},
        // 8. HamacherSum at a b within 1e-6 of 1 is 1 in fuzzylite; ours divides (2 here).
        {"hamacher_sum", "Engine: e\n" + inputs(2, "Ramp 0 1", "0 1") + sugeno() + block({"if a is r or b is r then z is one"}, "Minimum", "HamacherSum"),
         {0.9999999999999999, 1}, 1.0, 2.0},
        // 9. Inputs within 1e-6 of a vertex.
        {"triangle_vertex", "Engine: e\n" + inputs(1, "Triangle 0 0.1 0.2", "0 1") + sugeno() + block({"if a is r then z is one"}),
         {0.0999995}, 1.0, 0.999995, 1e-9},
        {"rectangle_vertex", "Engine: e\n" + inputs(1, "Rectangle 0.2 0.6", "0 1") + sugeno() + block({"if a is r then z is one"}),
         {0.6000005}, 1.0, kNaN},
        // 10. A defuzzifier's NaN (0 / 0: the rule fired, "not one" at degree 0) is kept by
        // fuzzylite; ours gives the default, 0.5.
        {"defuzzifier_nan", "Engine: e\n" + inputs(1) + sugeno("WeightedAverage", "0.5") + block({"if a is r then z is not one"}),
         {10}, kNaN, 0.5},
    };
}

void check_value(double actual, double expected, double margin) {
    if (std::isnan(expected)) {
        CHECK(std::isnan(actual));
    } else {
        CHECK(actual == Approx(expected).margin(margin));
    }
}

}  // namespace

TEST_CASE("semantics: FLL means fuzzylite's value, own semantics the library's", "[semantics][fuzzylite]") {
    for (const Case& c : cases()) {
        INFO(c.name);
        const fuzzy::Engine engine = fuzzy::load_fll_from_string(c.fll, c.name + ".fll");
        REQUIRE(engine.semantics() == fuzzy::Semantics::fuzzylite);
        check_value(engine.evaluate(c.inputs)[0], c.fuzzylite, 1e-15);
        const fuzzy::Engine own = engine.with_semantics(fuzzy::Semantics::own);
        REQUIRE(own.semantics() == fuzzy::Semantics::own);
        check_value(own.evaluate(c.inputs)[0], c.own, c.own_margin);
    }
}

TEST_CASE("semantics: NaN inputs reach fuzzylite's terms, Op::min lets the other operand through",
          "[semantics][fuzzylite]") {
    // fuzzylite's Minimum(NaN, x) is x, so "a is r and b is r" with a NaN fires at b's degree
    // (fuzzylite 6 gives 0.5 for a = nan, b = 5); ours gives every output its default.
    const std::string fll = "Engine: e\n" + inputs(2) + sugeno("WeightedSum", "0.25") +
                            block({"if a is r and b is r then z is one"});
    const fuzzy::Engine engine = fuzzy::load_fll_from_string(fll, "nan.fll");
    CHECK(engine.evaluate(std::vector<double>{kNaN, 5})[0] == Approx(0.5).margin(1e-15));
    CHECK(engine.with_semantics(fuzzy::Semantics::own).evaluate(std::vector<double>{kNaN, 5})[0] == 0.25);
}

TEST_CASE("semantics: fuzzylite integrates a Constant term as a flat set; own semantics refuses it",
          "[semantics][fuzzylite]") {
    // What fuzzylite's FIS importer makes of a 'hybrid' file's Sugeno outputs (the file's
    // DefuzzMethod): Constant::membership is its value whatever x. Here the set is
    // max(min(0.1, 0.8), min(1 - x, 0.2)) on 100 midpoints of [0, 1]; its centroid by hand
    // (a Python sum) is 0.46577027027027..., fuzzylite 6 prints 0.46577027027027040.
    const std::string fll = "Engine: e\n" + inputs(1) + mamdani("Centroid 100", {"c Constant 0.1", "t Triangle 0 0 1"}) +
                            block({"if a is r then y is c", "if a is not r then y is t"}, "Minimum", "Maximum", "Minimum");
    const fuzzy::Engine engine = fuzzy::load_fll_from_string(fll, "flat.fll");
    CHECK(engine.evaluate(std::vector<double>{8})[0] == Approx(0.46577027027027040).margin(1e-15));
    CHECK_THROWS_WITH(engine.with_semantics(fuzzy::Semantics::own),
                      Catch::Matchers::Contains("term 'c' is a Constant but output 'y' uses Centroid"));
#ifdef FUZZY_FUZZYLITE_PATH
    const fuzzy::test::FuzzyliteRun run = fuzzy::test::run_fuzzylite(FUZZY_FUZZYLITE_PATH, fll, {{8.0}}, 1, "flat");
    INFO(run.error);
    REQUIRE(run.ok);
    CHECK(run.outputs[0][0] == Approx(0.46577027027027040).margin(1e-15));
#endif
}

#ifdef FUZZY_FUZZYLITE_PATH
TEST_CASE("semantics: the hard-coded values are what the fuzzylite tool computes", "[semantics][oracle]") {
    for (const Case& c : cases()) {
        INFO(c.name);
        const fuzzy::test::FuzzyliteRun run =
            fuzzy::test::run_fuzzylite(FUZZY_FUZZYLITE_PATH, c.fll, {c.inputs}, 1, c.name);
        INFO(run.error);
        REQUIRE(run.ok);
        check_value(run.outputs[0][0], c.fuzzylite, 1e-15);
    }
}
#endif
