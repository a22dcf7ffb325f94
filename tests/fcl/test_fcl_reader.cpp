// The FCL reader and writer (fuzzy/io/fcl_reader.hpp, fcl_writer.hpp): fuzzylite 6's FCL twins
// of its example engines replayed on the .fld result tables beside them and compared with our
// reading of the FLL twins, round trips through to_json and to_fcl, the standard's forms, and
// malformed files whose errors must name line:column.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "fuzzy/engine.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/io/fcl_reader.hpp"
#include "fuzzy/io/fcl_writer.hpp"
#include "fuzzy/io/fll_reader.hpp"
#include "fuzzy/io/json_loader.hpp"

#include "../support/fld_replay.hpp"

namespace {

using fuzzy_test::inputs_of;
using fuzzy_test::read_fld;
using fuzzy_test::read_text;
using fuzzy_test::Replay;
using fuzzy_test::replay;
using fuzzy_test::same;
using fuzzy_test::Table;

/// Seeded random points over each input's range, plus the range corners.
std::vector<std::vector<double>> random_inputs(const fuzzy::Engine& engine, std::size_t count) {
    std::mt19937_64 generator(20240611);
    std::vector<std::vector<double>> rows;
    for (std::size_t r = 0; r < count; ++r) {
        std::vector<double> row;
        for (const fuzzy::InputVariable& input : engine.inputs()) {
            std::uniform_real_distribution<double> uniform(input.range.min, input.range.max);
            row.push_back(uniform(generator));
        }
        rows.push_back(std::move(row));
    }
    std::vector<double> low, high;
    for (const fuzzy::InputVariable& input : engine.inputs()) {
        low.push_back(input.range.min);
        high.push_back(input.range.max);
    }
    rows.push_back(low);
    rows.push_back(high);
    return rows;
}

void require_identical(const fuzzy::Engine& a, const fuzzy::Engine& b,
                       const std::vector<std::vector<double>>& rows) {
    REQUIRE(a.outputs().size() == b.outputs().size());
    for (const std::vector<double>& row : rows) {
        const std::vector<double> x = a.evaluate(row);
        const std::vector<double> y = b.evaluate(row);
        for (std::size_t o = 0; o < x.size(); ++o) {
            INFO("output " << a.outputs()[o].name << " at row " << row[0]);
            REQUIRE(same(x[o], y[o]));
        }
    }
}

/// One of Debian's fuzzylite examples with an .fcl twin and an .fld results file.
struct Example {
    const char* path;  ///< under the examples folder, without extension
    /// Largest |ours - fuzzylite's .fld| allowed; < 0: unsupported.
    double tolerance;
    /// Why those tolerances, or for an unsupported engine the location of our error.
    const char* why_or_location;
    const char* error_detail;  ///< unsupported: the start of our error's detail
};

// fuzzylite writes FCL with 3 decimals and without a defuzzifier resolution (its reader, and
// ours, sample 100 points). Every FCL twin has the same numbers as its FLL twin, so the FCL
// reading must equal our FLL reading exactly once the FLL's resolution is set to 100 (checked
// below), and where the FLL says 100 (or nothing) the .fld tolerances are the FLL suite's
// (9-decimal .fld times the output's slope, see tests/fll/test_fll_reader.cpp). Four FLL twins
// say Centroid 200, which the FCL cannot carry: fuzzylite evaluating those FCL files
// (`fuzzylite -i X.fcl -of fld -d inputs -decimals 9`) differs from the .fld by 0.0027413,
// 4.3627e-05, 0.0047034 and 0.00090942, the very amounts ours does, so the tolerance is that,
// rounded up.
const Example kExamples[] = {
    {"hybrid/ObstacleAvoidance", 2e-9, "9-decimal .fld; Ramp slopes 1, Centroid 100", nullptr},
    {"hybrid/tipper", 1e-8, "9-decimal .fld; tip slope up to ~6 per input, 2 inputs", nullptr},
    {"mamdani/ObstacleAvoidance", 2e-9, "9-decimal .fld; Ramp slopes 1, Centroid 100", nullptr},
    {"mamdani/Laundry", 0.33, "chained; FCL has no resolution: MeanOfMaximum 100, the .fld's 500 (fuzzylite on the FCL: 0.32)", nullptr},
    {"mamdani/SimpleDimmerChained", 4e-4, "chained; FCL has no resolution: Centroid 100, the .fld's 200 (fuzzylite on the FCL: 3.9e-04)", nullptr},
    {"mamdani/SimpleDimmerInverse", 4e-4, "chained; FCL has no resolution: Centroid 100, the .fld's 200 (fuzzylite on the FCL: 3.9e-04)", nullptr},
    {"mamdani/SimpleDimmer", 5e-5, "FCL has no resolution: Centroid 100, the .fld's 200 (fuzzylite on the FCL: 4.4e-05)", nullptr},
    {"mamdani/octave/mamdani_tip_calculator", 3e-3, "FCL has no resolution: Centroid 100, the .fld's 200 (fuzzylite on the FCL: 0.0027)", nullptr},
    {"takagi-sugeno/ObstacleAvoidance", 2e-9, "9-decimal .fld; weighted average, slope < 1", nullptr},
    {"takagi-sugeno/SimpleDimmer", 2e-9, "9-decimal .fld; weighted average, slope 1", nullptr},
    {"takagi-sugeno/octave/cubic_approximator", 1e-7, "9-decimal .fld; slope of x^3 up to 75 (+ blending)", nullptr},
    {"takagi-sugeno/octave/heart_disease_risk", 2e-9, "9-decimal .fld; slopes ~0.5 per input", nullptr},
    {"takagi-sugeno/octave/linear_tip_calculator", 1e-8, "9-decimal .fld; tip slope up to ~1.25 per input", nullptr},
    {"tsukamoto/tsukamoto", 1e-9, "9-decimal .fld; Tsukamoto (COGS over monotonic terms), slopes < 1", nullptr},
    {"mamdani/AllTerms", 5e-3, "FCL has no resolution: Centroid 100, the .fld's 200 (fuzzylite on the FCL: 4.7e-03)", nullptr},
    {"mamdani/octave/investment_portfolio", 1e-3, "FCL has no resolution: Centroid 100, the .fld's 200 (fuzzylite on the FCL: 9.1e-04)", nullptr},
    {"takagi-sugeno/approximation", 2e-9, "9-decimal .fld; Functions reading outputs, NC (lock-previous); slopes < 0.9", nullptr},
    {"takagi-sugeno/octave/sugeno_tip_calculator", 1e-5, "cumulative consequent hedges; activations below 1e-6 fire here, not in fuzzylite (rule 10 reaches 9.9e-7: up to 4.6e-6)", nullptr},
};

#ifdef FUZZY_FCL_EXAMPLES_DIR
std::filesystem::path example_path(const Example& example, const char* extension) {
    return std::filesystem::path(FUZZY_FCL_EXAMPLES_DIR) / (std::string(example.path) + extension);
}

/// The largest |a - b| over the rows (NaN equal to NaN; a NaN against a number is infinite).
double max_difference(const fuzzy::Engine& a, const fuzzy::Engine& b, const std::vector<std::vector<double>>& rows) {
    double largest = 0.0;
    for (const std::vector<double>& row : rows) {
        const std::vector<double> x = a.evaluate(row);
        const std::vector<double> y = b.evaluate(row);
        for (std::size_t o = 0; o < x.size(); ++o) {
            if (std::isnan(x[o]) || std::isnan(y[o])) {
                if (std::isnan(x[o]) != std::isnan(y[o])) largest = INFINITY;
                continue;
            }
            largest = std::max(largest, std::abs(x[o] - y[o]));
        }
    }
    return largest;
}

/// Our reading of the example's FLL twin, with its Centroid resolution set to the 100 samples
/// an FCL reader uses.
fuzzy::Engine fll_at_resolution_100(const Example& example) {
    // FCL cannot carry a resolution, so its twin samples 100 points: set every integrating
    // defuzzifier of the FLL (Centroid 200, MeanOfMaximum 500, ...) to 100 as well.
    static const std::regex integral(
        R"((defuzzifier: (Centroid|Bisector|MeanOfMaximum|SmallestOfMaximum|LargestOfMaximum)) [0-9]+)");
    const std::string text =
        std::regex_replace(read_text(example_path(example, ".fll")), integral, "$1 100");
    return fuzzy::load_fll_from_string(text, example_path(example, ".fll").string());
}

std::vector<std::vector<double>> fld_inputs(const fuzzy::Engine& engine, const Table& table) {
    std::vector<std::vector<double>> rows;
    for (const std::vector<double>& row : table.rows) rows.push_back(inputs_of(engine, table, row));
    return rows;
}
#endif

/// The error that loading `text` gives.
fuzzy::Error error_of(const std::string& text) {
    try {
        (void)fuzzy::load_fcl_from_string(text, "bad.fcl");
    } catch (const fuzzy::Error& error) {
        return error;
    }
    FAIL("no error for:\n" << text);
    return fuzzy::Error("", "", "");
}

const std::string kGood = R"(FUNCTION_BLOCK good

VAR_INPUT
  x: REAL;
END_VAR

VAR_OUTPUT
  y: REAL;
END_VAR

FUZZIFY x
  RANGE := (0 .. 1);
  TERM low := Triangle 0 0 1;
  TERM high := Triangle 0 1 1;
END_FUZZIFY

DEFUZZIFY y
  RANGE := (0 .. 1);
  TERM low := Triangle 0 0 1;
  TERM high := Triangle 0 1 1;
  METHOD : COG;
  ACCU : MAX;
  DEFAULT := nan;
END_DEFUZZIFY

RULEBLOCK rules
  AND : MIN;
  OR : MAX;
  ACT : MIN;
  RULE 1 : if x is low then y is high;
  RULE 2 : if x is high then y is low;
END_RULEBLOCK

END_FUNCTION_BLOCK
)";

/// kGood with line `number` (1-based) replaced by `line`.
std::string with_line(std::size_t number, const std::string& line) {
    std::istringstream in(kGood);
    std::string out;
    std::size_t n = 0;
    for (std::string current; std::getline(in, current);) {
        out += (++n == number ? line : current) + "\n";
    }
    return out;
}

}  // namespace

// ---- (a) fuzzylite's FCL examples against fuzzylite's recorded results and our FLL reading ---

#ifdef FUZZY_FCL_EXAMPLES_DIR
TEST_CASE("fcl: fuzzylite's FCL examples reproduce their .fld results and our FLL reading", "[fcl][fuzzylite]") {
    for (const Example& example : kExamples) {
        DYNAMIC_SECTION(example.path) {
            const std::filesystem::path fcl = example_path(example, ".fcl");
            if (example.tolerance < 0) {
                try {
                    (void)fuzzy::load_fcl(fcl);
                    FAIL(example.path << " loaded, but is listed as unsupported: update the table");
                } catch (const fuzzy::Error& error) {
                    INFO(error.what());
                    CHECK(error.source() == fcl.string());
                    CHECK(error.location() == example.why_or_location);
                    CHECK(error.detail().rfind(example.error_detail, 0) == 0);
                }
                continue;
            }
            const fuzzy::Engine engine = fuzzy::load_fcl(fcl);
            const Table table = read_fld(example_path(example, ".fld"));
            REQUIRE(table.rows.size() == 1024);
            const Replay result = replay(engine, table);
            INFO(example.path << ": max difference " << result.max_difference << " (" << example.why_or_location << ")");
            CHECK(result.mismatched_nan == 0);
            CHECK(result.max_difference <= example.tolerance);
            // The same engine as our reading of the FLL twin: identical outputs.
            const fuzzy::Engine fll = fll_at_resolution_100(example);
            CHECK(max_difference(engine, fll, fld_inputs(engine, table)) == 0.0);
        }
    }
}

TEST_CASE("fcl: every example with an .fcl twin is in the table", "[fcl][fuzzylite]") {
    std::vector<std::string> listed;
    for (const Example& example : kExamples) listed.emplace_back(example.path);
    for (const auto& entry : std::filesystem::recursive_directory_iterator(FUZZY_FCL_EXAMPLES_DIR)) {
        if (entry.path().extension() != ".fcl") continue;
        std::string relative =
            std::filesystem::relative(entry.path(), FUZZY_FCL_EXAMPLES_DIR).replace_extension().generic_string();
        INFO(relative);
        CHECK(std::find(listed.begin(), listed.end(), relative) != listed.end());
    }
}

// Prints the FCL rows of the per-engine table of docs/formats.md: ./fuzzy_fcl_tests "[.table]"
TEST_CASE("fcl: print the per-engine results table", "[.table]") {
    for (const Example& example : kExamples) {
        std::cout << "| " << example.path << " | FCL | ";
        try {
            const fuzzy::Engine engine = fuzzy::load_fcl(example_path(example, ".fcl"));
            const Table table = read_fld(example_path(example, ".fld"));
            const Replay result = replay(engine, table);
            const fuzzy::Engine fll = fll_at_resolution_100(example);
            char buffer[96];
            std::snprintf(buffer, sizeof buffer, "%.2g | %g | vs FLL %.2g | ", result.max_difference, example.tolerance,
                          max_difference(engine, fll, fld_inputs(engine, table)));
            std::cout << buffer << example.why_or_location << " |\n";
        } catch (const fuzzy::Error& error) {
            std::cout << "- | - | - | unsupported: " << error.location() << ": " << error.detail() << " |\n";
        }
    }
}

// ---- (b) round trips ------------------------------------------------------------------------

TEST_CASE("fcl: FCL -> engine -> FCL and FCL -> JSON -> FCL keep the outputs identical", "[fcl][roundtrip]") {
    for (const Example& example : kExamples) {
        if (example.tolerance < 0) continue;
        DYNAMIC_SECTION(example.path) {
            const fuzzy::Engine first = fuzzy::load_fcl(example_path(example, ".fcl"));
            std::vector<std::vector<double>> rows = fld_inputs(first, read_fld(example_path(example, ".fld")));
            for (std::vector<double>& row : random_inputs(first, 300)) rows.push_back(std::move(row));

            const std::string written = fuzzy::to_fcl(first);
            INFO(written);
            const fuzzy::Engine second = fuzzy::load_fcl_from_string(written, "written.fcl");
            require_identical(first, second, rows);
            // Writing again gives the same text: the FCL we write is a fixed point.
            CHECK(fuzzy::to_fcl(second) == written);

            const fuzzy::Engine from_json = fuzzy::load_engine_from_string(fuzzy::to_json(first), "written.json");
            require_identical(first, from_json, rows);
            const fuzzy::Engine back = fuzzy::load_fcl_from_string(fuzzy::to_fcl(from_json), "back.fcl");
            require_identical(first, back, rows);
            CHECK(back.rule_count() == first.rule_count());
        }
    }
}
#endif

TEST_CASE("fcl: to_fcl refuses what FCL cannot carry", "[fcl][writer]") {
    // rules/*.json name their own resolution; FCL readers would sample 100 points instead.
    const std::string json = fuzzy::to_json(fuzzy::load_fcl_from_string(kGood, "good.fcl"));
    const std::string key = "\"resolution\": 100";
    const std::size_t at = json.find(key);
    REQUIRE(at != std::string::npos);
    const std::string changed = json.substr(0, at) + "\"resolution\": 1000" + json.substr(at + key.size());
    const fuzzy::Engine engine = fuzzy::load_engine_from_string(changed, "fine.json");
    try {
        (void)fuzzy::to_fcl(engine);
        FAIL("no error");
    } catch (const fuzzy::Error& error) {
        CHECK(error.source() == "fine.json");
        CHECK(error.detail() ==
              "cannot write output 'y' as FCL: its Centroid uses resolution 1000, but FCL has no resolution and its "
              "readers sample 100 points (use resolution 100, or write FLL or JSON)");
    }
}

TEST_CASE("fcl: read_fcl gives a plain definition", "[fcl]") {
    const fuzzy::EngineDefinition definition = fuzzy::read_fcl(kGood, "good.fcl");
    CHECK(definition.name == "good");
    CHECK(definition.source == "good.fcl");
    REQUIRE(definition.inputs.size() == 1);
    REQUIRE(definition.outputs.size() == 1);
    CHECK(definition.outputs[0].defuzzifier->type_name() == "Centroid");
    CHECK(definition.outputs[0].defuzzifier->resolution() == fuzzy::kFuzzyliteDefaultResolution);
    REQUIRE(definition.rule_blocks.size() == 1);
    CHECK(definition.rule_blocks[0].name == "rules");
    CHECK(definition.rule_blocks[0].rules == std::vector<std::string>{"if x is low then y is high", "if x is high then y is low"});
    CHECK(definition.rule_blocks[0].rule_locations[0] == "line 30");
    // x = 0.25: low 0.75, high 0.25; the clipped sets' centroid, sampled as fuzzylite does.
    const fuzzy::Engine engine(definition);
    CHECK(engine.rule_count() == 2);
    CHECK(engine.evaluate(std::vector<double>{0.5})[0] == Approx(0.5));
}

TEST_CASE("fcl: the standard's forms, jFuzzyLogic's names, comments and any case", "[fcl]") {
    const std::string text =
        "(* a block comment\r\n   over two lines *)\r\n"
        "function_block e // trailing comment\r\n"
        "var_input a : real; b : REAL; end_var\r\n"
        "VAR_OUTPUT z : REAL; m : REAL; END_VAR\r\n"
        "FUZZIFY a RANGE := (0..1); TERM t := trian 0 0.5 1; TERM g := gbell 0.2 2 0.5; END_FUZZIFY\r\n"
        "FUZZIFY b\r\n  range := (0 .. 1);\r\n  TERM u := (0, 0) (1, 0.5);\r\n  LOCK : RANGE;\r\nEND_FUZZIFY\r\n"
        "DEFUZZIFY z RANGE := (0 .. 10); TERM k := 4; TERM l := Linear 2 0 1; METHOD : COGSS; DEFAULT := 3; END_DEFUZZIFY\r\n"
        "DEFUZZIFY m RANGE := (0 .. 1); TERM s := sigm 10 0.5; METHOD : Bisector; LOCK : RANGE; END_DEFUZZIFY\r\n"
        "RULEBLOCK first\r\n  and : prod; ACTIVATION : MIN; ACCU : BSUM;\r\n"
        "  RULE 1 : IF a IS t AND b IS u\r\n     THEN z IS k WITH 0.5;\r\n"
        "  RULE r2 : IF (a IS NOT g) THEN z IS l, m IS s\r\n"
        "END_RULEBLOCK\r\nEND_FUNCTION_BLOCK\r\n";
    // A comma between consequents is jFuzzyLogic's; ours is 'and'.
    const fuzzy::Error error = error_of(text);
    CHECK(error.location() == "line 18");
    const std::size_t comma = text.find("l, m");
    const std::string fixed = text.substr(0, comma + 1) + " and" + text.substr(comma + 2);
    const fuzzy::Engine engine = fuzzy::load_fcl_from_string(fixed, "ok.fcl");
    CHECK(engine.name() == "e");
    REQUIRE(engine.inputs().size() == 2);
    CHECK(engine.inputs()[0].terms[0].shape->type_name() == "Triangle");
    // gbell width slope center -> Bell center width slope; sigm gain center -> Sigmoid center gain.
    CHECK(engine.inputs()[0].terms[1].shape->parameters() == std::vector<double>{0.5, 0.2, 2});
    CHECK(engine.outputs()[1].terms[0].shape->parameters() == std::vector<double>{0.5, 10});
    CHECK(engine.inputs()[1].lock_range);
    CHECK(engine.inputs()[1].terms[0].shape->type_name() == "Discrete");
    CHECK(engine.outputs()[0].terms[0].shape->type_name() == "Constant");
    CHECK(engine.outputs()[0].defuzzifier->type_name() == "WeightedSum");
    CHECK(engine.outputs()[1].lock_range);
    CHECK(engine.outputs()[1].aggregation.name() == "BoundedSum");  // the RULEBLOCK's ACCU
    CHECK(engine.rule_blocks()[0].conjunction.name() == "AlgebraicProduct");
    CHECK(engine.rule_blocks()[0].rules[0].weight == 0.5);
    // a = 0.5: t = 1; b = 1: u = 0.5; w = 0.5 * 0.5 (with 0.5); z = WeightedSum: 0.25 * 4 = 1.
    // Rule 2: g(0.5) = 1, not g = 0: nothing more.
    CHECK(engine.evaluate(std::vector<double>{0.5, 1.0})[0] == Approx(1.0));
    // Nothing fires (a = 0 gives t = 0 and g(0) ~ 0.0039 fires rule 2): check the default with b = 0, a = 0.5.
    CHECK(engine.evaluate(std::vector<double>{0.5, 0.0})[0] == 3.0);
}

TEST_CASE("fcl: a Function term reads its formula to ';' and writes it back", "[fcl]") {
    std::string text = with_line(19, "  TERM low := 0;");
    text = text.substr(0, text.find("  TERM high := Triangle 0 1 1;\n  METHOD")) +
           "  TERM high := Function 0.5 * x + 0.25;\n  METHOD : COGS;\n" + text.substr(text.find("  DEFAULT"));
    // A Takagi-Sugeno consequent of the input x: at x = 0 only rule 1 fires, y = high(0) = 0.25.
    const fuzzy::Engine engine = fuzzy::load_fcl_from_string(text, "f.fcl");
    CHECK(engine.evaluate(std::vector<double>{0.0})[0] == Approx(0.25));
    CHECK(engine.outputs()[0].terms[1].shape->type_name() == "Function");
    const std::string written = fuzzy::to_fcl(engine);
    CHECK(written.find("TERM high := Function ") != std::string::npos);
    const fuzzy::Engine back = fuzzy::load_fcl_from_string(written, "back.fcl");
    require_identical(engine, back, random_inputs(engine, 200));
}

// ---- (c) malformed files name line:column ---------------------------------------------------

TEST_CASE("fcl: malformed files give errors naming line:column", "[fcl][errors]") {
    struct Case {
        std::size_t line;
        std::string replacement;
        std::string location;
        std::string detail;
    };
    const std::vector<Case> cases = {
        {1, "FUNCTION_BLOK good", "1:1", "expected FUNCTION_BLOCK, got 'FUNCTION_BLOK'"},
        {4, "  x REAL;", "4:5", "expected ':' and a type after the variable name, got 'REAL'"},
        {4, "  x: INT;", "4:6", "expected the type REAL (the only one FCL engines use), got 'INT'"},
        {4, "  x: REAL", "5:1", "expected ';' after the type, got 'END_VAR'"},
        {8, "  x: REAL;", "8:3", "duplicate variable name 'x' (first at line 4)"},
        {11, "FUZZIFY z", "11:9", "FUZZIFY 'z': no such input in VAR_INPUT"},
        {12, "  RANGE := (0 , 1);", "12:15", "expected '..' between the range's MIN and MAX, got ','"},
        {12, "  RANGE := (0 .. one);", "12:18", "expected a number for the range maximum, got 'one'"},
        {12, "  RANGE := (1 .. 0);", "12:12", "reversed range: min 1 > max 0 (expected [min, max] with min < max)"},
        {12, "  RANGE (0 .. 1);", "12:9", "expected ':=' after RANGE, got '('"},
        {13, "  TERM low := Triangle 0 0;", "13:24", "Triangle expects 3 parameters (vertexA vertexB vertexC) and an optional height, got 2"},
        {13, "  TERM low := Triangel 0 0 1;", "13:15", "unknown term type 'Triangel' (expected a number, a point list '(x, y) ...', or one of fuzzylite's: Bell, Binary, Concave, Constant, Cosine, Discrete, Function, Gaussian, GaussianProduct, Linear, PiShape, Ramp, Rectangle, SShape, Sigmoid, SigmoidDifference, SigmoidProduct, Spike, Trapezoid, Triangle, ZShape)"},
        {13, "  TERM low := Function x ^;", "13:24", "column 4: expected a number, a variable, a function or '(', found the end of the formula"},
        {13, "  TERM low := (0, 0) (1 1);", "13:25", "expected ',' between a point's x and y, got '1'"},
        {14, "  TERM low := Triangle 0 1 1;", "14:8", "duplicate term name 'low' in variable 'x' (first at line 13)"},
        {14, "  COLOUR : red;", "14:3", "expected TERM, RANGE, LOCK, ENABLED or END_FUZZIFY, got 'COLOUR'"},
        {14, "  ENABLED : FALSE;", "14:13", "disabled variables (ENABLED : FALSE) are not supported yet; remove the variable or enable it"},
        {14, "  RANGE := (0 .. 2);", "14:3", "'RANGE' given twice (first at line 12)"},
        {21, "  METHOD : MIDDLE;", "21:12", "unknown defuzzification METHOD 'MIDDLE' (expected one of: COG, COA, MM, LM, RM, COGS, COGSS, or fuzzylite's class names)"},
        {21, "  METHOD : COGS;", "21:12", "COGS on term 'low' (Triangle, line 19) means Tsukamoto inference, which needs monotonic terms (Concave, Ramp, Sigmoid, SShape, ZShape) (an output's terms cannot mix the two)"},
        {21, "", "17:1", "output 'y' needs a METHOD (e.g. 'METHOD : COG;' or 'METHOD : COGS;')"},
        {22, "  ACCU : MAXIMAL;", "22:10", "unknown s-norm 'MAXIMAL' after ACCU (expected one of: MAX, ASUM, PROBOR, BSUM, DSUM, ESUM, HSUM, NMAX, NSUM, SUM, or fuzzylite's class names)"},
        {22, "", "21:12", "output 'y' uses COG, which needs an aggregation: add 'ACCU : MAX;' (or another s-norm) to its DEFUZZIFY block"},
        {23, "  DEFAULT := none;", "23:14", "expected a number for DEFAULT (a number, nan or NC), got 'none'"},
        {27, "  AND : HPRODUCT;", "27:9", "unknown t-norm 'HPRODUCT' after AND (expected one of: MIN, PROD, BDIF, DPROD, EPROD, HPROD, NMIN, or fuzzylite's class names)"},
        {29, "  ACT : Highest;", "29:9", "activation method 'Highest' is not supported yet (ACT takes a t-norm, the implication: MIN or PROD)"},
        {29, "", "30:29", "output 'y' is Mamdani (COG) but the rule block has no ACT operator (e.g. 'ACT : MIN;')"},
        {29, "  ACT : MIN", "30:3", "expected ';' after ACT, got 'RULE'"},
        {30, "  RULE 1 : if x is lo then y is high;", "line 30", "in rule 'if x is lo then y is high': column 9: expected a term of input 'x' (known: low, high), found 'lo'"},
        {30, "  RULE 1 : if x is cubed low then y is high;", "30:20", "'cubed' is not a fuzzylite hedge (it is this library's, for Octave's FIS hedge codes)"},
        {30, "  (* unterminated", "30:3", "unterminated comment: '(*' without '*)'"},
        {34, "END_FUNCTION_BLOCK extra", "34:20", "expected nothing after END_FUNCTION_BLOCK, got 'extra'"},
        {34, "", "35:1", "expected VAR_INPUT, VAR_OUTPUT, FUZZIFY, DEFUZZIFY, RULEBLOCK or END_FUNCTION_BLOCK, got the end of the file"},
        {15, "END_FUZZIF", "15:1", "expected TERM, RANGE, LOCK, ENABLED or END_FUZZIFY, got 'END_FUZZIF'"},
        {17, "DEFUZZIFY x", "17:11", "DEFUZZIFY 'x': no such output in VAR_OUTPUT"},
    };
    for (const Case& c : cases) {
        DYNAMIC_SECTION("line " << c.line << ": " << c.replacement) {
            const fuzzy::Error error = error_of(with_line(c.line, c.replacement));
            INFO(error.what());
            CHECK(error.source() == "bad.fcl");
            CHECK(error.location() == c.location);
            CHECK(error.detail() == c.detail);
        }
    }
}

TEST_CASE("fcl: an operator left out is an error only where a rule needs it", "[fcl][errors]") {
    const std::string text = with_line(27, "");
    // No rule uses 'and': fine (fuzzylite leaves the conjunction unset).
    CHECK_NOTHROW((void)fuzzy::load_fcl_from_string(text, "ok.fcl"));
    const std::size_t end = text.find("END_RULEBLOCK");
    const fuzzy::Error error =
        error_of(text.substr(0, end) + "  RULE 3 : if x is low and x is high then y is high;\n" + text.substr(end));
    CHECK(error.location() == "32:24");
    CHECK(error.detail() == "the rule uses 'and' but the rule block has no AND operator (e.g. 'AND : MIN;')");
}

TEST_CASE("fcl: truncated and mutated files give errors, never crashes", "[fcl][errors]") {
    // Every prefix of a good file, and seeded single-byte mutations: each either loads or
    // throws fuzzy::Error with a line:column or rule location.
    std::size_t errors = 0;
    const auto attempt = [&](const std::string& text) {
        try {
            (void)fuzzy::load_fcl_from_string(text, "cut.fcl");
        } catch (const fuzzy::Error& error) {
            ++errors;
            CHECK(!error.location().empty());
            CHECK(!error.detail().empty());
        }
    };
    for (std::size_t n = 0; n < kGood.size(); ++n) attempt(kGood.substr(0, n));
    std::mt19937_64 generator(20261214);
    const std::string alphabet = "();:=.,|*/ \n0-9eAZaz_\t";
    std::uniform_int_distribution<std::size_t> position(0, kGood.size() - 1);
    std::uniform_int_distribution<std::size_t> pick(0, alphabet.size() - 1);
    for (int i = 0; i < 2000; ++i) {
        std::string text = kGood;
        text[position(generator)] = alphabet[pick(generator)];
        attempt(text);
    }
    // Most prefixes lack END_FUNCTION_BLOCK; the last complete one is kGood minus its newline.
    CHECK(errors >= kGood.size() - 1);
}

TEST_CASE("fcl: load_fcl names the file", "[fcl][errors]") {
    try {
        (void)fuzzy::load_fcl("/nonexistent/engine.fcl");
        FAIL("no error");
    } catch (const fuzzy::Error& error) {
        CHECK(error.source() == "/nonexistent/engine.fcl");
        CHECK(error.detail() == "cannot open file");
    }
}

TEST_CASE("fcl: NC and LOCK : PREVIOUS keep the previous output (lock_previous)", "[fcl]") {
    // kGood's line 23 is DEFUZZIFY y's DEFAULT; each spelling turns lock_previous on.
    for (const char* spelling : {"  DEFAULT := 0.25 | NC;", "  DEFAULT := NC;", "  LOCK : PREVIOUS;"}) {
        INFO(spelling);
        std::vector<std::string> lines;
        std::istringstream in(kGood);
        for (std::string l; std::getline(in, l);) lines.push_back(l);
        if (std::string(spelling).find("DEFAULT") != std::string::npos) {
            lines[22] = spelling;  // replaces "DEFAULT := nan;"
        } else {
            lines.insert(lines.begin() + 22, spelling);
        }
        std::string text;
        for (const std::string& l : lines) text += l + "\n";
        const fuzzy::Engine engine = fuzzy::load_fcl_from_string(text, "nc.fcl");
        CHECK(engine.outputs()[0].lock_previous);
        if (std::string(spelling).find("0.25") != std::string::npos) CHECK(engine.outputs()[0].default_value == 0.25);
        // Written back as fuzzylite does ("| NC" after the default) and read again the same.
        const std::string written = fuzzy::to_fcl(engine);
        CHECK(written.find("| NC;") != std::string::npos);
        CHECK(fuzzy::load_fcl_from_string(written, "again.fcl").outputs()[0].lock_previous);
    }
}
