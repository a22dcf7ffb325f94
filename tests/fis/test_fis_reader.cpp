// The FIS reader and writer (fuzzy/io/fis_reader.hpp, fis_writer.hpp): Octave's
// fuzzy-logic-toolkit examples replayed on evalfis reference tables, fuzzylite's FIS twins of
// its examples replayed on fuzzylite's .fld tables, round trips, and malformed files.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "fuzzy/engine.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/io/any_format.hpp"
#include "fuzzy/io/fis_reader.hpp"
#include "fuzzy/io/fis_writer.hpp"
#include "fuzzy/io/fll_writer.hpp"
#include "fuzzy/io/json_loader.hpp"

#include "../support/fld_replay.hpp"

namespace {

const std::filesystem::path kDir = FUZZY_FIS_TESTS_DIR;

using fuzzy_test::read_text;
using fuzzy_test::same;
using fuzzy_test::Table;
// A table with a header row; columns are inputs then outputs, in FIS order.
const auto read_table = fuzzy_test::read_fld;

/// Largest |ours - table| over every row and output (columns by position); NaN on one side
/// only counts as infinite.
double max_difference(const fuzzy::Engine& engine, const Table& table) {
    const std::size_t n = engine.inputs().size();
    REQUIRE(table.names.size() == n + engine.outputs().size());
    double worst = 0.0;
    for (const std::vector<double>& row : table.rows) {
        const std::vector<double> outputs = engine.evaluate(std::vector<double>(row.begin(), row.begin() + static_cast<long>(n)));
        for (std::size_t o = 0; o < outputs.size(); ++o) {
            const double expected = row[n + o];
            if (std::isnan(expected) && std::isnan(outputs[o])) continue;
            if (std::isnan(expected) != std::isnan(outputs[o])) return INFINITY;
            worst = std::max(worst, std::abs(expected - outputs[o]));
        }
    }
    return worst;
}

/// Both engines give bit-identical outputs on every row of the table's inputs.
bool same_behaviour(const fuzzy::Engine& a, const fuzzy::Engine& b, const Table& table) {
    const std::size_t n = a.inputs().size();
    for (const std::vector<double>& row : table.rows) {
        const std::vector<double> inputs(row.begin(), row.begin() + static_cast<long>(n));
        const std::vector<double> x = a.evaluate(inputs);
        const std::vector<double> y = b.evaluate(inputs);
        if (x.size() != y.size()) return false;
        for (std::size_t o = 0; o < x.size(); ++o) {
            if (!same(x[o], y[o])) return false;
        }
    }
    return true;
}

struct OctaveExample {
    const char* name;
    /// The table matched: the toolkit's own, or ".sum" (AggMethod='sum', see docs/formats.md).
    const char* table;
    double tolerance;  ///< < 0: refused, with this error
    const char* why_or_error;
};

// Tolerances: both sides sample 101 endpoints and integrate with the trapezoid rule (Mamdani)
// or form the same weighted average (Sugeno) over the same doubles, so only the order of
// floating-point operations differs.
const OctaveExample kOctave[] = {
    {"cubic_approximator", "", 1e-12, "Sugeno, linear consequents: same arithmetic, rounding only"},
    {"heart_disease_risk", ".sum", 1e-12,
     "Sugeno, AggMethod='max': the toolkit max-merges equal rule outputs, MATLAB and we do not; matched with 'sum'"},
    {"linear_tip_calculator", ".sum", 1e-12,
     "Sugeno, AggMethod='max': the toolkit max-merges equal rule outputs, MATLAB and we do not; matched with 'sum'"},
    {"mamdani_tip_calculator", "", 1e-9, "Mamdani centroid, 101 endpoints and trapz as evalfis; rounding of the sums"},
    {"investment_portfolio", "", 1e-9,
     "Mamdani centroid; 'not cubed' antecedents (Octave's -2.3: 1 - mu^3), Einstein norms; rounding of the sums"},
    // The toolkit's copy has AggMethod='sum' (fuzzylite's twin says 'max'), so no merge of
    // equal outputs intervenes.
    {"sugeno_tip_calculator", "", 1e-12,
     "Sugeno, AggMethod='sum': cubed and very very antecedents, cube_root and somewhat consequents; rounding only"},
};

}  // namespace

TEST_CASE("fis: Octave's examples match evalfis on a 21^n grid", "[fis][octave]") {
    for (const OctaveExample& example : kOctave) {
        INFO(example.name);
        const std::filesystem::path fis = kDir / "octave" / (std::string(example.name) + ".fis");
        if (example.tolerance < 0) {
            try {
                (void)fuzzy::load_fis(fis);
                FAIL("expected an error");
            } catch (const fuzzy::Error& error) {
                const std::string what = error.what();
                CHECK(what.find(example.why_or_error) != std::string::npos);
                INFO(what);
            }
            continue;
        }
        const fuzzy::Engine engine = fuzzy::load_fis(fis);
        const Table table = read_table(kDir / "reference" / (std::string(example.name) + example.table + ".tsv"));
        const double difference = max_difference(engine, table);
        std::cout << "fis octave " << example.name << example.table << ": max difference " << difference << " ("
                  << table.rows.size() << " rows)\n";
        CHECK(difference <= example.tolerance);
        if (std::string(example.table) == ".sum") {
            // The toolkit's own table differs wherever two fired rules give the same value.
            const double own = max_difference(engine, read_table(kDir / "reference" / (std::string(example.name) + ".tsv")));
            std::cout << "fis octave " << example.name << " (toolkit's AggMethod): max difference " << own << "\n";
            CHECK(own > example.tolerance);
        }
    }
}

TEST_CASE("fis: with octave_sugeno_aggregation the toolkit's own Sugeno tables match", "[fis][octave]") {
    fuzzy::FisOptions octave;
    octave.octave_sugeno_aggregation = true;
    for (const char* name : {"heart_disease_risk", "linear_tip_calculator", "cubic_approximator"}) {
        INFO(name);
        const fuzzy::Engine engine = fuzzy::load_fis(kDir / "octave" / (std::string(name) + ".fis"), octave);
        // The toolkit's AggMethod='max' tables, which plain (MATLAB) evaluation misses by 0.4.
        const double own = max_difference(engine, read_table(kDir / "reference" / (std::string(name) + ".tsv")));
        std::cout << "fis octave " << name << " (octave_sugeno_aggregation): max difference " << own << "\n";
        CHECK(own <= 1e-12);
        // Round trips keep the merging: JSON names it, FIS writes it as AggMethod.
        const fuzzy::Engine from_json = fuzzy::load_engine_from_string(fuzzy::to_json(engine), "merged.json");
        CHECK(max_difference(from_json, read_table(kDir / "reference" / (std::string(name) + ".tsv"))) <= 1e-12);
        const fuzzy::Engine from_fis = fuzzy::load_fis_from_string(fuzzy::to_fis(engine), "merged.fis", octave);
        CHECK(max_difference(from_fis, read_table(kDir / "reference" / (std::string(name) + ".tsv"))) <= 1e-12);
        CHECK_THROWS_WITH(fuzzy::to_fll(engine), Catch::Matchers::Contains("(Octave's Sugeno aggregation) as FLL"));
    }
}

TEST_CASE("fis: the oracle's cases match evalfis under fis-octave", "[fis][octave]") {
    // Each file of tests/fis/octave_cases/ is a cause of a difference the random FIS oracle
    // found, or the arithmetic they turned on (its comment says which, some with a value by
    // hand); NAME.tsv holds evalfis's
    // outputs on the rows of NAME.in (scripts/octave-fis-cases.m). Read as fis-octave each
    // must match to rounding, NaN where evalfis fails; read as MATLAB's FIS (the library's
    // own semantics) each must differ, or the case would not test what it is for.
    struct Case {
        std::string name;
        double tolerance;     ///< fis-octave against evalfis
        double own_differs;   ///< MATLAB's reading differs by more than this somewhere
    };
    // mf_arithmetic: every MF type's degree, and hedged ones, to the bit (the library's own
    // formulas are the same functions, an ulp away at some rows).
    const std::vector<Case> cases{{"sum_or_drastic_implication", 1e-12, 1e-6},
                                  {"sum_or_negated_sugeno", 1e-12, 1e-6},
                                  {"hamacher_sum_above_one", 1e-12, 1e-6},
                                  {"bounded_difference_tiny_degree", 1e-12, 1e-6},
                                  {"sugeno_merge_from_the_left", 1e-12, 1e-6},
                                  {"negative_area_centroid", 1e-12, 1e-6},
                                  {"mf_arithmetic", 0.0, 0.0}};
    for (const auto& [name, tolerance, own_differs] : cases) {
        INFO(name);
        const std::filesystem::path fis = kDir / "octave_cases" / (name + ".fis");
        const Table table = read_table(kDir / "octave_cases" / (name + ".tsv"));
        const fuzzy::Engine octave = fuzzy::load_fis(fis, fuzzy::octave_fis_options());
        CHECK(octave.semantics() == fuzzy::Semantics::octave);
        const double difference = max_difference(octave, table);
        std::cout << "fis octave case " << name << ": max difference " << difference << "\n";
        CHECK(difference <= tolerance);
        CHECK(max_difference(fuzzy::load_fis(fis), table) > own_differs);
        // The semantics survives JSON (its "semantics" key), with the same numbers.
        const fuzzy::Engine from_json = fuzzy::load_engine_from_string(fuzzy::to_json(octave), name + ".json");
        CHECK(from_json.semantics() == fuzzy::Semantics::octave);
        CHECK(same_behaviour(octave, from_json, table));
    }
}

TEST_CASE("merging equal Sugeno values, by hand", "[fis][octave][defuzzifier]") {
    // Rules 1 and 2 both give z = 10 with weights 0.5 and 0.3, rule 3 gives z = 20 with 0.2
    // (x = 0.5 on overlapping triangles). Plain: (0.5*10 + 0.3*10 + 0.2*20) / 1.0 = 12.
    // Merged by max: (0.5*10 + 0.2*20) / 0.7 = 12.857142857...; by AlgebraicSum:
    // w = 0.5 + 0.3 - 0.15 = 0.65, (6.5 + 4) / 0.85 = 12.352941176...
    const std::string base = R"({"name": "m", "inputs": [{"name": "x", "range": [0, 1], "terms": [
        {"name": "a", "type": "Triangle", "parameters": [-0.5, 0.0, 1.0]},
        {"name": "b", "type": "Triangle", "parameters": [0.0, 1.0, 1.0]},
        {"name": "c", "type": "Triangle", "parameters": [0.0, 1.25, 2.5]}]}],
      "outputs": [{"name": "y", "range": [0, 30], "defuzzifier": DEFUZZIFIER, "terms": [
        {"name": "ten", "type": "Constant", "parameters": [10]},
        {"name": "twenty", "type": "Constant", "parameters": [20]}]}],
      "rule_blocks": [{"rules": ["if x is a then y is ten", "if x is b then y is ten with 0.6",
                                 "if x is c then y is twenty with 0.5"]}]})";
    const auto engine_with = [&](const std::string& defuzzifier) {
        std::string text = base;
        text.replace(text.find("DEFUZZIFIER"), 11, defuzzifier);
        return fuzzy::load_engine_from_string(text);
    };
    const std::vector<double> x{0.5};  // a: 0.5, b: 0.5 (x 0.6 = 0.3), c: 0.4 (x 0.5 = 0.2)
    const double a = 0.5, b = 0.3, c = 0.2;
    CHECK(engine_with(R"("WeightedAverage")").evaluate(x)[0] == Approx((a * 10 + b * 10 + c * 20) / (a + b + c)).epsilon(1e-14));
    CHECK(engine_with(R"({"type": "WeightedAverage", "merge": "Maximum"})").evaluate(x)[0] ==
          Approx((a * 10 + c * 20) / (a + c)).epsilon(1e-14));
    const double probor = a + b - a * b;
    CHECK(engine_with(R"({"type": "WeightedAverage", "merge": "AlgebraicSum"})").evaluate(x)[0] ==
          Approx((probor * 10 + c * 20) / (probor + c)).epsilon(1e-14));
    CHECK(engine_with(R"({"type": "WeightedSum", "merge": "Maximum"})").evaluate(x)[0] ==
          Approx(a * 10 + c * 20).epsilon(1e-14));
    // explain(): the merged group z = 10 (weight max(a, b) = a) counts once; its part of the
    // output, a * 10 / (a + c), is shared by rules 1 and 2 in proportion to their weights, so
    // the shares add up to the output.
    for (const char* merge : {"Maximum", "AlgebraicSum"}) {
        INFO(merge);
        const fuzzy::Engine merged = engine_with(std::string(R"({"type": "WeightedAverage", "merge": ")") + merge + "\"}");
        const fuzzy::Explanation why = merged.explain(x);
        REQUIRE(why.fired.size() == 3);
        const double w = std::string(merge) == "Maximum" ? a : probor;
        CHECK(why.fired[0].contributions[0].share == Approx(w * 10 / (w + c) * a / (a + b)).epsilon(1e-14));
        CHECK(why.fired[1].contributions[0].share == Approx(w * 10 / (w + c) * b / (a + b)).epsilon(1e-14));
        CHECK(why.fired[2].contributions[0].share == Approx(c * 20 / (w + c)).epsilon(1e-14));
        double total = 0.0;
        for (const fuzzy::FiredRule& rule : why.fired) total += rule.contributions[0].share;
        CHECK(total == Approx(why.outputs[0]).epsilon(1e-14));
        CHECK(why.outputs[0] == merged.evaluate(x)[0]);
    }
    const fuzzy::Explanation summed = engine_with(R"({"type": "WeightedSum", "merge": "Maximum"})").explain(x);
    CHECK(summed.fired[0].contributions[0].share + summed.fired[1].contributions[0].share == Approx(a * 10).epsilon(1e-14));
    CHECK(summed.fired[2].contributions[0].share == Approx(c * 20).epsilon(1e-14));
    // The JSON writer keeps the key, and a wrong one is an error at its pointer.
    CHECK(fuzzy::to_json(engine_with(R"({"type": "WeightedAverage", "merge": "Maximum"})")).find(R"("merge": "Maximum")") !=
          std::string::npos);
    CHECK_THROWS_WITH(engine_with(R"({"type": "WeightedAverage", "merge": "Maximal"})"),
                      Catch::Matchers::Contains("/outputs/0/defuzzifier/merge"));
    CHECK_THROWS_WITH(engine_with(R"({"type": "Centroid", "merge": "Maximum"})"),
                      Catch::Matchers::Contains("\"merge\" applies to WeightedAverage and WeightedSum only"));
}

TEST_CASE("fis: round trips FIS -> engine -> FIS and FIS -> JSON -> FIS keep the outputs", "[fis][roundtrip]") {
    for (const OctaveExample& example : kOctave) {
        if (example.tolerance < 0) continue;
        INFO(example.name);
        const std::filesystem::path fis = kDir / "octave" / (std::string(example.name) + ".fis");
        const fuzzy::Engine engine = fuzzy::load_fis(fis);
        const Table table = read_table(kDir / "reference" / (std::string(example.name) + example.table + ".tsv"));
        const std::string written = fuzzy::to_fis(engine);
        const fuzzy::Engine again = fuzzy::load_fis_from_string(written, "written.fis");
        CHECK(same_behaviour(engine, again, table));
        CHECK(fuzzy::to_fis(again) == written);
        const fuzzy::Engine via_json = fuzzy::load_engine_from_string(fuzzy::to_json(engine), "written.json");
        CHECK(same_behaviour(engine, via_json, table));
        const fuzzy::Engine back = fuzzy::load_fis_from_string(fuzzy::to_fis(via_json), "back.fis");
        CHECK(same_behaviour(engine, back, table));
    }
}

TEST_CASE("fis: endpoints sampling is MATLAB's trapz over linspace", "[fis][defuzzifier]") {
    // One rule fired at 0.5 over a Triangle 0 1 2 on [0, 2] with 5 samples: x = 0 .5 1 1.5 2,
    // mu = 0 .5 .5 .5 0; trapz weights .5 1 1 1 .5 give a centroid of exactly 1; an asymmetric
    // range [0, 3] (x = 0 .75 1.5 2.25 3, mu = 0 .5 .5 0 0 after clipping... computed below).
    const char* json = R"({"name": "e", "inputs": [{"name": "x", "range": [0, 1], "terms": [
        {"name": "a", "type": "Ramp", "parameters": [0, 1]}]}],
      "outputs": [{"name": "y", "range": [0, 3],
        "defuzzifier": {"type": "Centroid", "resolution": 5, "sampling": "endpoints"},
        "terms": [{"name": "t", "type": "Triangle", "parameters": [0, 1, 2]}]}],
      "rule_blocks": [{"rules": ["if x is a then y is t"]}]})";
    const fuzzy::Engine engine = fuzzy::load_engine_from_string(json);
    // x = 0, .75, 1.5, 2.25, 3; mu = min(.5, tri) = 0, .5, .5, 0, 0; weights .5 1 1 1 .5:
    // sum(w mu x) / sum(w mu) = (.375 + .75) / 1 = 1.125.
    CHECK(engine.evaluate(std::vector<double>{0.5})[0] == Approx(1.125).epsilon(1e-15));
    CHECK(fuzzy::to_json(engine).find("\"sampling\": \"endpoints\"") != std::string::npos);
}

namespace {

// Two rules fire at 0.5 (x = 2.5 on trimf [0 5 10]) into two separate plateaus, [0.5, 2.5]
// of trapmf [0 1 2 3] and [6.5, 9.5] of trapmf [6 7 9 10]; x = 0 fires nothing.
std::string two_plateaus(const std::string& defuzz_method) {
    return "[System]\nName='two_plateaus'\nType='mamdani'\nNumInputs=1\nNumOutputs=1\nNumRules=2\n"
           "AndMethod='min'\nOrMethod='max'\nImpMethod='min'\nAggMethod='max'\nDefuzzMethod='" +
           defuzz_method +
           "'\n[Input1]\nName='x'\nRange=[0 10]\nNumMFs=1\nMF1='a':'trimf',[0 5 10]\n"
           "[Output1]\nName='y'\nRange=[0 10]\nNumMFs=2\nMF1='left':'trapmf',[0 1 2 3]\n"
           "MF2='right':'trapmf',[6 7 9 10]\n[Rules]\n1, 1 (1) : 1\n1, 2 (1) : 1\n";
}

}  // namespace

TEST_CASE("fis: mom, som and lom are MATLAB's and Octave's defuzz", "[fis][octave][defuzzifier]") {
    // Octave 7.3, fuzzy-logic-toolkit 0.4.6: evalfis(2.5, readfis(...)) and evalfis(0, ...).
    // mom is the mean of every sample at the maximum, 21 on the left plateau and 31 on the
    // right one (fuzzylite's first plateau's middle would be 1.5).
    const struct {
        const char* method;
        double fired, empty;  // Octave's values at x = 2.5 and x = 0
    } cases[] = {{"mom", 5.3749999999999991, 5.0}, {"som", 0.5, 0.0}, {"lom", 9.5, 10.0}};
    fuzzy::FisOptions octave;
    octave.octave_empty_sets = true;
    for (const auto& c : cases) {
        INFO(c.method);
        const fuzzy::Engine engine = fuzzy::load_fis_from_string(two_plateaus(c.method));
        CHECK(engine.evaluate(std::vector<double>{2.5})[0] == Approx(c.fired).epsilon(1e-15));
        // No rule fires: the library's NaN; with octave_empty_sets, what Octave's defuzz finds
        // on a zero set (every sample at the maximum 0).
        CHECK(std::isnan(engine.evaluate(std::vector<double>{0.0})[0]));
        const fuzzy::Engine as_octave = fuzzy::load_fis_from_string(two_plateaus(c.method), "<string>", octave);
        CHECK(as_octave.evaluate(std::vector<double>{2.5})[0] == Approx(c.fired).epsilon(1e-15));
        CHECK(as_octave.evaluate(std::vector<double>{0.0})[0] == c.empty);
    }
    // centroid: Octave's 0/0 is NaN either way.
    const fuzzy::Engine centroid = fuzzy::load_fis_from_string(two_plateaus("centroid"), "<string>", octave);
    CHECK(centroid.evaluate(std::vector<double>{2.5})[0] == Approx(5.2916666666666661).epsilon(1e-14));
    CHECK(std::isnan(centroid.evaluate(std::vector<double>{0.0})[0]));
}

TEST_CASE("fis: names that are no identifiers are renamed, and the file's own still find them", "[fis][names]") {
    // 'a_b' is an identifier and keeps its name, so 'a-b' becomes a_b_2, not a_b: each name
    // finds its own variable. '2x' becomes _2x; the second 'y' (a duplicate) y_2.
    const std::string text =
        "[System]\nName='n'\nType='sugeno'\nNumInputs=3\nNumOutputs=2\nNumRules=1\nDefuzzMethod='wtaver'\n"
        "[Input1]\nName='a-b'\nRange=[0 1]\nNumMFs=1\nMF1='lo-w':'trimf',[-1 0 1]\n"
        "[Input2]\nName='a_b'\nRange=[0 1]\nNumMFs=1\nMF1='m':'trimf',[-1 0 1]\n"
        "[Input3]\nName='2x'\nRange=[0 1]\nNumMFs=1\nMF1='m':'trimf',[-1 0 1]\n"
        "[Output1]\nName='y'\nRange=[0 1]\nNumMFs=1\nMF1='c':'constant',[1]\n"
        "[Output2]\nName='y'\nRange=[0 1]\nNumMFs=1\nMF1='c':'constant',[2]\n"
        "[Rules]\n1 1 1, 1 1 (1) : 1\n";
    const fuzzy::Engine engine = fuzzy::load_fis_from_string(text);
    REQUIRE(engine.inputs().size() == 3);
    CHECK(engine.inputs()[0].name == "a_b_2");
    CHECK(engine.inputs()[0].original_name == "a-b");
    CHECK(engine.inputs()[1].name == "a_b");
    CHECK(engine.inputs()[1].original_name.empty());
    CHECK(engine.inputs()[2].name == "_2x");
    CHECK(engine.inputs()[0].terms[0].name == "lo_w");
    CHECK(engine.find_input("a-b") == 0u);
    CHECK(engine.find_input("a_b_2") == 0u);
    CHECK(engine.find_input("a_b") == 1u);
    CHECK(engine.find_input("2x") == 2u);
    CHECK(engine.find_input("_2x") == 2u);
    CHECK(engine.input_index("2x") == 2u);
    CHECK(engine.outputs()[0].name == "y");
    CHECK(engine.outputs()[1].name == "y_2");
    CHECK(engine.outputs()[1].original_name == "y");
    CHECK(engine.find_output("y") == 0u);  // the first of equal names
    CHECK(engine.find_output("y_2") == 1u);
    CHECK_FALSE(engine.find_input("y"));
    // FIS -> engine -> FIS writes the file's names back.
    const std::string back = fuzzy::to_fis(engine);
    CHECK(back.find("Name='a-b'") != std::string::npos);
    CHECK(back.find("Name='2x'") != std::string::npos);
    const fuzzy::Engine again = fuzzy::load_fis_from_string(back);
    CHECK(again.inputs()[0].name == "a_b_2");
    CHECK(again.find_input("a-b") == 0u);
}

TEST_CASE("fis: endpoints Bisector and the sampling key's errors", "[fis][defuzzifier]") {
    const auto engine_with = [](const std::string& defuzzifier, const std::string& term) {
        return R"({"name": "e", "inputs": [{"name": "x", "range": [0, 1], "terms": [
            {"name": "a", "type": "Ramp", "parameters": [0, 1]}]}],
          "outputs": [{"name": "y", "range": [0, 4], "defuzzifier": )" + defuzzifier + R"(,
            "terms": [{"name": "t", )" + term + R"(}]}],
          "rule_blocks": [{"rules": ["if x is a then y is t"]}]})";
    };
    const std::string bisector = R"({"type": "Bisector", "resolution": 5, "sampling": "endpoints"})";
    // x = 0 1 2 3 4, weights .5 1 1 1 .5. A flat set: half the area (2 of 4) is reached in
    // the cell [1.5, 2.5] of x = 2 after 1.5, so at 1.5 + 0.5 = 2.
    const fuzzy::Engine flat = fuzzy::load_engine_from_string(
        engine_with(bisector, R"("type": "Rectangle", "parameters": [-1, 5])"));
    CHECK(flat.evaluate(std::vector<double>{1.0})[0] == Approx(2.0).epsilon(1e-15));
    // A rising ramp: weighted samples 0 .25 .5 .75 .5 (area 2, half 1); the cell of x = 3
    // starts at 2.5 after .75 and holds .75, so 2.5 + .25 / .75.
    const fuzzy::Engine ramp = fuzzy::load_engine_from_string(
        engine_with(bisector, R"("type": "Ramp", "parameters": [0, 4])"));
    CHECK(ramp.evaluate(std::vector<double>{1.0})[0] == Approx(2.5 + 1.0 / 3.0).epsilon(1e-15));
    const auto error_of = [&](const std::string& defuzzifier) -> std::string {
        try {
            (void)fuzzy::load_engine_from_string(engine_with(defuzzifier, R"("type": "Ramp", "parameters": [0, 4])"), "e.json");
        } catch (const fuzzy::Error& error) {
            return error.what();
        }
        return "no error";
    };
    CHECK(error_of(R"({"type": "Centroid", "sampling": "endpoints"})") ==
          "e.json:/outputs/0/defuzzifier/sampling: \"sampling\" needs a \"resolution\" (exact integration does not sample)");
    CHECK(error_of(R"({"type": "Centroid", "resolution": 9, "sampling": "ends"})") ==
          "e.json:/outputs/0/defuzzifier/sampling: expected \"midpoints\" or \"endpoints\", got \"ends\"");
    CHECK(error_of(R"({"type": "Centroid", "resolution": 1, "sampling": "endpoints"})") ==
          "e.json:/outputs/0/defuzzifier/type: endpoints sampling needs a resolution of at least 2, got 1");
}

#ifdef FUZZY_FLL_EXAMPLES_DIR
namespace {

/// Reading `fis` as it was read, writing it back (in the same dialect) and reading that, or
/// going through JSON, gives the same outputs on every row of the table.
void check_round_trips(const fuzzy::Engine& engine, const fuzzy::FisOptions& options, const Table& table) {
    const std::string written = fuzzy::to_fis(engine, options);
    const fuzzy::Engine again = fuzzy::load_fis_from_string(written, "written.fis", options);
    CHECK(same_behaviour(engine, again, table));
    CHECK(fuzzy::to_fis(again, options) == written);
    const fuzzy::Engine via_json = fuzzy::load_engine_from_string(fuzzy::to_json(engine), "written.json");
    CHECK(same_behaviour(engine, via_json, table));
    const fuzzy::Engine back = fuzzy::load_fis_from_string(fuzzy::to_fis(via_json, options), "back.fis", options);
    CHECK(same_behaviour(engine, back, table));
}

}  // namespace

TEST_CASE("fis: fuzzylite's FIS twins of its examples match its .fld tables", "[fis][fuzzylite]") {
    const std::filesystem::path root = FUZZY_FLL_EXAMPLES_DIR;
    std::size_t by_matlab = 0;     // read by MATLAB's rules, match
    std::size_t by_fuzzylite = 0;  // need fuzzylite's dialect, match in it
    std::size_t differing = 0;     // load by MATLAB's rules as other engines
    std::size_t chained = 0;       // mean other engines than their FLL twins to fuzzylite's importer
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
        if (entry.path().extension() != ".fis") continue;
        if (entry.path().string().find("/original/") != std::string::npos) continue;
        std::filesystem::path fld = entry.path();
        fld.replace_extension(".fld");
        if (!std::filesystem::exists(fld)) continue;
        const std::string name = entry.path().lexically_relative(root).string();
        INFO(name);
        // fuzzylite wrote these files from its own engines: its Centroid samples midpoints,
        // 100 of them unless the FLL twin (which made the .fld) says otherwise; the FIS file
        // does not carry the resolution.
        fuzzy::FisOptions options{100, fuzzy::Sampling::midpoints};
        std::filesystem::path fll = entry.path();
        fll.replace_extension(".fll");
        if (std::filesystem::exists(fll)) {
            const std::string text = read_text(fll);
            for (const char* type : {"Centroid ", "Bisector ", "MeanOfMaximum ", "SmallestOfMaximum ", "LargestOfMaximum "}) {
                const std::size_t at = text.find(std::string("defuzzifier: ") + type);
                if (at != std::string::npos) options.resolution = std::stoi(text.substr(at + 13 + std::string(type).size()));
            }
        }
        fuzzy::FisOptions as_fuzzylite = options;
        as_fuzzylite.fuzzylite_dialect = true;
        const Table table = read_table(fld);
        // The .fld prints 9 decimals; cubic_approximator's outputs reach 125, so its last
        // digits carry more of fuzzylite's own rounding.
        const double tolerance = name.find("cubic") != std::string::npos ? 1e-7 : 1e-8;
        std::string refusal;
        try {
            const fuzzy::Engine engine = fuzzy::load_fis(entry.path(), options);
            const double difference = max_difference(engine, table);
            std::cout << "fis fuzzylite " << name << ": max difference " << difference << "\n";
            // fuzzylite exports its 'extremely' (an S-curve) as the code .3, which Octave and we
            // read as mu^3 (w^(1/3) in a Sugeno consequent): the FIS file means another engine
            // than the FLL that made the .fld (docs/formats.md).
            if (name.find("investment_portfolio") == std::string::npos &&
                name.find("sugeno_tip_calculator") == std::string::npos) {
                CHECK(difference <= tolerance);
                check_round_trips(engine, options, table);
                ++by_matlab;
                continue;
            }
            CHECK(difference > 1e-3);
            ++differing;
        } catch (const fuzzy::Error& error) {
            refusal = error.what();
            std::cout << "fis fuzzylite " << name << ": refused by MATLAB's rules: " << refusal << "\n";
        }
        // Each refusal by MATLAB's rules is one of the documented ones (docs/formats.md).
        const bool extension = refusal.find("is fuzzylite's extension of FIS; read the file in fuzzylite's dialect") !=
                               std::string::npos;
        const bool lossy = refusal.find("a rule needs at least one nonzero antecedent index") != std::string::npos;
        CHECK((refusal.empty() || extension || lossy || refusal.find("'dsigmf' is max(0, min(1, s1 - s2))") != std::string::npos));
        // No reading brings back what fuzzylite's export dropped (the antecedents of chained
        // rules), and its importer integrates a hybrid file's Sugeno outputs: read in the
        // dialect these files are what fuzzylite computes from them, not their FLL twins,
        // which tests/semantics/test_fuzzylite_examples.cpp checks against the fuzzylite tool.
        if (lossy || name.starts_with("hybrid/")) {
            check_round_trips(fuzzy::load_fis(entry.path(), as_fuzzylite), as_fuzzylite, table);
            ++chained;
            continue;
        }
        // Read as fuzzylite reads its own exports, they are the FLL's engines again.
        const fuzzy::Engine engine = fuzzy::load_fis(entry.path(), as_fuzzylite);
        // Tolerances as the FLL twins': 1e-5 where activations below fuzzylite's 1e-6 firing
        // threshold fire here (investment_portfolio, sugeno_tip_calculator), AllTerms' 5e-9
        // (Centroid 200, 9 decimals), the .fld's 9 decimals otherwise.
        const double dialect_tolerance = name.find("investment_portfolio") != std::string::npos ||
                                                 name.find("sugeno_tip_calculator") != std::string::npos
                                             ? 1e-5
                                         : name.find("AllTerms") != std::string::npos ? 5e-9
                                                                                       : tolerance;
        Table compared = table;
        if (name.find("approximation") != std::string::npos) {
            // Its FLL's outputFx locks the previous value, which FIS cannot say: at x = 10 no
            // rule fires and the FIS reading (fuzzylite's too) gives NaN where the .fld has the
            // previous 0.04. Every other row matches.
            REQUIRE(compared.rows.back()[0] == 10.0);
            CHECK(std::isnan(engine.evaluate(std::vector<double>{10.0})[0]));
            CHECK(compared.rows.back()[1] == Approx(0.04).margin(1e-12));
            compared.rows.pop_back();
        }
        const double difference = max_difference(engine, compared);
        std::cout << "fis fuzzylite " << name << " (fuzzylite_dialect): max difference " << difference << "\n";
        CHECK(difference <= dialect_tolerance);
        check_round_trips(engine, as_fuzzylite, table);
        ++by_fuzzylite;
    }
    CHECK(by_matlab == 8);
    CHECK(differing == 2);
    CHECK(by_fuzzylite == 5);  // the two above, AllTerms, tsukamoto, approximation
    CHECK(chained == 5);       // Laundry, SimpleDimmerChained, SimpleDimmerInverse, the two hybrid ones
}
#endif

namespace {

const std::string kGood = R"([System]
Name='t'
Type='mamdani'
NumInputs=1
NumOutputs=1
NumRules=1
AndMethod='min'
OrMethod='max'
ImpMethod='min'
AggMethod='max'
DefuzzMethod='centroid'

[Input1]
Name='x'
Range=[0 1]
NumMFs=2
MF1='lo':'trimf',[0 0 1]
MF2='hi':'trimf',[0 1 1]

[Output1]
Name='y'
Range=[0 1]
NumMFs=1
MF1='a':'trimf',[0 0.5 1]

[Rules]
1, 1 (1) : 1
)";

/// kGood with the first occurrence of `from` replaced by `to`.
std::string variant(const std::string& from, const std::string& to) {
    std::string text = kGood;
    const std::size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
    return text;
}

struct Malformed {
    std::string text;
    std::string message;
};

}  // namespace

TEST_CASE("fis: the reference file loads", "[fis][errors]") {
    const fuzzy::Engine engine = fuzzy::load_fis_from_string(kGood, "t.fis");
    CHECK(engine.evaluate(std::vector<double>{0.0})[0] == Approx(0.5).epsilon(1e-12));
}

TEST_CASE("fis: malformed files name the line and column", "[fis][errors]") {
    const std::vector<Malformed> cases = {
        {"", "t.fis:1:1: expected a [System] section (is this a FIS file?)"},
        {variant("[System]", "[Sistem]"), "t.fis:1:1: expected [System] first, got [Sistem]"},
        {variant("[Rules]\n1, 1 (1) : 1\n", ""), "t.fis:27:1: expected a [Rules] section (the file ends without one)"},
        {variant("NumInputs=1", "NumInputs=2"), "t.fis:4:11: NumInputs=2 but the file has 1 [InputN] sections"},
        {variant("NumRules=1", "NumRules=2"), "t.fis:6:10: NumRules=2 but [Rules] (line 26) has 1 rules"},
        {variant("NumMFs=2", "NumMFs=3"), "t.fis:16:8: NumMFs=3 but [Input1] has 2 MF lines"},
        {variant("NumInputs=1", "NumInputs=one"), "t.fis:4:11: expected a non-negative integer, got 'one'"},
        {variant("Range=[0 1]", "Range=[0 x]"), "t.fis:15:10: expected a number, got 'x'"},
        {variant("Range=[0 1]", "Range=[1 0]"), "t.fis:15:7: expected Range=[min max] with finite min < max"},
        {variant("Range=[0 1]", "Range=[0 1 2]"), "t.fis:15:7: expected Range=[min max], got 3 numbers"},
        {variant("Range=[0 1]", "Range=[0 1"), "t.fis:15:11: expected ']' to close the list of numbers"},
        {variant("'trimf',[0 0 1]", "'blobmf',[0 0 1]"), "t.fis:17:10: unknown MF type 'blobmf' (expected trimf"},
        {variant("'trimf',[0 0 1]", "'trimf',[0 1]"), "t.fis:17:18: 'trimf' expects 3 parameters [a b c], got 2"},
        {variant("'trimf',[0 0 1]", "'function',[0 1]"), "t.fis:17:10: the 'function' MF is fuzzylite's extension of FIS; read the file in fuzzylite's dialect"},
        {variant("'trimf',[0 0 1]", "'dsigmf',[1 0 2 1]"), "t.fis:17:19: 'dsigmf' is max(0, min(1, s1 - s2)) in MATLAB and Octave"},
        {variant("MF2='hi'", "MF3='hi'"), "t.fis:18:1: expected MF2, got MF3"},
        {variant("1, 1 (1) : 1", "3, 1 (1) : 1"), "t.fis:27:1: 'x' has 2 MFs, so index 3 refers to no MF"},
        {variant("1, 1 (1) : 1", "1, 2 (1) : 1"), "t.fis:27:4: 'y' has 1 MFs, so index 2 refers to no MF"},
        // Found by fuzz_fis_reader (UBSan): an index beyond size_t was cast before the range check.
        {variant("1, 1 (1) : 1", "1e300, 1 (1) : 1"), "t.fis:27:1: expected a term index from 1 (or 0 for none), got 1e+300"},
        {variant("1, 1 (1) : 1", "-1e30, 1 (1) : 1"), "t.fis:27:1: expected a term index from 1 (or 0 for none), got -1e+30"},
        {variant("1, 1 (1) : 1", "1 1, 1 (1) : 1"), "t.fis:27:1: expected 1 antecedent indices (one per input) before ',', got 2"},
        {variant("1, 1 (1) : 1", "1, 1 (1) : 3"), "t.fis:27:12: expected the connection 1 (and) or 2 (or) after ':'"},
        {variant("1, 1 (1) : 1", "1, 1 (1.5) : 1"), "t.fis:27:7: expected a rule weight in [0, 1]"},
        {variant("1, 1 (1) : 1", "1, 1 (1)"), "t.fis:27:9: expected ': 1' (and) or ': 2' (or) after the weight"},
        {variant("1, 1 (1) : 1", "1 1 (1) : 1"), "t.fis:27:12: expected a rule 'antecedents, consequents (weight) : connection'"},
        {variant("1, 1 (1) : 1", "0, 1 (1) : 1"), "t.fis:27:1: a rule needs at least one nonzero antecedent index"},
        {variant("1, 1 (1) : 1", "1, -1 (1) : 1"), "t.fis:27:4: a negated or hedged Mamdani consequent (-1) hedges the output MF itself"},
        {variant("1, 1 (1) : 1", "1.6, 1 (1) : 1"), "t.fis:27:1: Octave's hedge .60 (mu^(6)) has no equivalent here; supported: .05 (mu^0.5), .20 (mu^2), .30 (mu^3) and .40 (mu^4)"},
        {variant("AndMethod='min'", "AndMethod='sum'"), "t.fis:7:11: AndMethod='sum' is an s-norm; AndMethod needs a t-norm"},
        {variant("OrMethod='max'", "OrMethod='maxx'"), "t.fis:8:10: unknown OrMethod 'maxx' (expected max, probor, sum, or"},
        {variant("DefuzzMethod='centroid'", "DefuzzMethod='wtaver'"),
         "t.fis:11:14: Type='mamdani' needs an integrating DefuzzMethod"},
        {variant("Type='mamdani'", "Type='fuzzy'"), "t.fis:3:6: expected Type='mamdani' or Type='sugeno', got 'fuzzy'"},
        {variant("Type='mamdani'", "Type=mamdani"), "t.fis:3:6: expected a string in single quotes, got 'mamdani'"},
        {variant("Name='x'", "Name='x"), "t.fis:14:6: expected ' to close the string that starts here"},
        {variant("Name='t'", "Nome='t'"), "t.fis:2:1: unknown [System] key 'Nome'"},
        {variant("[Input1]", "[Input2]"), "t.fis:13:1: expected [Input1], got [Input2]"},
        {variant("MF1='a':'trimf'", "MF1='a':'constant'"),
         "t.fis:24:9: 'constant' MFs are Sugeno consequents: they belong to outputs of Type='sugeno' only"},
        {variant("MF1='lo':'trimf'", "MF1='lo' 'trimf'"), "t.fis:17:10: expected ':' after the MF name, then 'type'"},
        {kGood.substr(0, kGood.find("[Output1]")), "t.fis:5:12: NumOutputs=1 but the file has 0 [OutputN] sections"},
    };
    for (const Malformed& each : cases) {
        INFO(each.text);
        try {
            (void)fuzzy::load_fis_from_string(each.text, "t.fis");
            FAIL("expected an error: " + each.message);
        } catch (const fuzzy::Error& error) {
            const std::string what = error.what();
            INFO(what);
            CHECK(what.compare(0, each.message.size(), each.message) == 0);
        }
    }
}

TEST_CASE("fis: the writer refuses what FIS cannot express", "[fis][writer]") {
    const fuzzy::Engine engine = fuzzy::load_fis_from_string(kGood, "t.fis");
    CHECK(fuzzy::to_fis(engine).find("DefuzzMethod='centroid'") != std::string::npos);
    const auto refused = [](const std::string& json, const std::string& message) {
        const fuzzy::Engine other = fuzzy::load_engine_from_string(json, "e.json");
        try {
            (void)fuzzy::to_fis(other);
            FAIL("expected an error: " + message);
        } catch (const fuzzy::Error& error) {
            const std::string what = error.what();
            INFO(what);
            CHECK(what.find(message) != std::string::npos);
        }
    };
    const std::string head = R"({"name": "e", "inputs": [{"name": "x", "range": [0, 1], "terms": [
        {"name": "a", "type": "Ramp", "parameters": [0, 1]}, {"name": "b", "type": "Ramp", "parameters": [1, 0]}]}],
      "outputs": [{"name": "y", "range": [0, 1], )";
    refused(head + R"("defuzzifier": "Centroid", "terms": [{"name": "t", "type": "Triangle", "parameters": [0, 0.5, 1]}]}],
      "rule_blocks": [{"rules": ["if x is a then y is t"]}]})",
            "cannot write as FIS: output 'y' with exact Centroid: FIS cannot record a resolution");
    refused(head + R"("defuzzifier": {"type": "Centroid", "resolution": 101, "sampling": "endpoints"},
      "terms": [{"name": "t", "type": "Discrete", "parameters": [0, 0, 1, 1]}]}],
      "rule_blocks": [{"rules": ["if x is a then y is t"]}]})",
            "cannot write as FIS: term 'y.t' of type Discrete (FIS has no such MF; fuzzylite's dialect has 'discretemf')");
    refused(head + R"("defuzzifier": {"type": "Centroid", "resolution": 101, "sampling": "endpoints"},
      "terms": [{"name": "t", "type": "Triangle", "parameters": [0, 0.5, 1]}]}],
      "rule_blocks": [{"rules": ["if x is extremely a then y is t"]}]})",
            "the hedge 'extremely' has no FIS code");
    refused(head + R"("defuzzifier": {"type": "Centroid", "resolution": 101, "sampling": "endpoints"},
      "terms": [{"name": "t", "type": "Triangle", "parameters": [0, 0.5, 1]}]}],
      "rule_blocks": [{"rules": ["if x is a and x is b then y is t"]}]})",
            "it tests input 'x' twice");
    refused(head + R"("defuzzifier": {"type": "Centroid", "resolution": 101, "sampling": "endpoints"},
      "terms": [{"name": "t", "type": "Triangle", "parameters": [0, 0.5, 1]}]}],
      "rule_blocks": [{"rules": ["if x is a then y is very t"]}]})",
            "a hedged Mamdani consequent means another thing in Octave");
}
