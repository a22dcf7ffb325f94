// Hostile inputs in the text formats of the other tools (docs/reliability.md): every FIS and FCL
// file of tests/hostile/ listed in expected.tsv gives its documented outcome within a time and
// memory bound, and a million-rule FLL, FCL and FIS text is refused with the rule limit's
// message. (The JSON, FLL and FLD cases are in test_hostile_inputs.cpp.)

#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "fuzzy/engine.hpp"
#include "fuzzy/engine_definition.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/io/fcl_reader.hpp"
#include "fuzzy/io/fis_reader.hpp"
#include "fuzzy/io/fll_reader.hpp"

#include "support/hostile_manifest.hpp"

namespace {

using fuzzy_test::HostileCase;
using fuzzy_test::kHostileDir;
using fuzzy_test::manifest;
using fuzzy_test::peak_rss_mb;
using fuzzy_test::seconds_since;

// Generous, for the ASan + UBSan Debug build; a true hang is stopped by ctest's --timeout.
constexpr double kFileSeconds = 10.0;

using Loader = std::function<fuzzy::Engine(const std::string& text, const std::string& source)>;

// Loads `text`; returns Error::message() (the whole message, so that a quoted NUL byte is
// checked too), or "" when it loads, after evaluating it on hostile doubles.
std::string message_of(const Loader& load, const std::string& text, const std::string& source) {
    try {
        const fuzzy::Engine engine = load(text, source);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const double inf = std::numeric_limits<double>::infinity();
        for (const double value : {0.0, 0.5, nan, inf, -inf, 5e-324, -1e308}) {
            const std::vector<double> outputs = engine.evaluate(std::vector<double>(engine.inputs().size(), value));
            for (std::size_t o = 0; o < outputs.size(); ++o) {
                // A NaN output is only ever the default (here nan) showing through.
                if (std::isnan(outputs[o])) CHECK(std::isnan(engine.outputs()[o].default_value));
            }
        }
        return "";
    } catch (const fuzzy::Error& error) {
        return error.message();
    }
}

// The manifest rows of `kind` (and `kind`-loads): each gives its outcome, in bounded time;
// errors start with "file:line:column: " or "file:line N: " (never a JSON pointer).
void check_manifest(const std::string& kind, const Loader& load, std::size_t at_least) {
    const std::vector<HostileCase> cases = manifest(kind);
    REQUIRE(cases.size() >= at_least);
    for (const HostileCase& c : cases) {
        INFO(c.file << " (" << c.kind << "): expected '" << c.expected << "'");
        const std::string text = fuzzy_test::read_bytes(kHostileDir / c.file);
        const auto start = std::chrono::steady_clock::now();
        const std::string message = message_of(load, text, c.file);
        CHECK(seconds_since(start) < kFileSeconds);
        INFO("got '" << message << "'");
        if (c.kind == kind + "-loads") {
            CHECK(message.empty());
        } else {
            REQUIRE(c.kind == kind);
            CHECK(message.find(c.expected) != std::string::npos);
            CHECK(message.rfind(c.file + ":", 0) == 0);
            const std::string location = message.substr(c.file.size() + 1, 1);
            CHECK(location.find_first_of("0123456789l") == 0);  // a line number, or "line N"
        }
    }
#ifndef FUZZY_TEST_ASAN
    CHECK(peak_rss_mb() < fuzzy_test::kManifestPeakRssMb);
#endif
}

}  // namespace

TEST_CASE("every hostile FIS file gives its documented outcome in bounded time", "[hostile][fis]") {
    check_manifest(
        "fis", [](const std::string& text, const std::string& source) { return fuzzy::load_fis_from_string(text, source); },
        12);
}

TEST_CASE("every hostile FCL file gives its documented outcome in bounded time", "[hostile][fcl]") {
    check_manifest(
        "fcl", [](const std::string& text, const std::string& source) { return fuzzy::load_fcl_from_string(text, source); },
        12);
}

// ---- a million rules -------------------------------------------------------------------------
// Each reader counts rules as it reads them and stops at the first one over fuzzy::kMaxRules,
// naming its line, so that a million-rule file costs a tenth of itself, not a million parsed rules.

namespace {

constexpr std::size_t kMillion = 1'000'000;

std::string fll_with_rules(std::size_t rules) {
    std::string text = R"(Engine: million
InputVariable: x
  range: 0 1
  term: lo Ramp 1 0
  term: hi Ramp 0 1
OutputVariable: y
  range: 0 1
  aggregation: Maximum
  defuzzifier: Centroid 100
  term: small Triangle 0 0 1
RuleBlock: rules
  conjunction: Minimum
  implication: Minimum
  activation: General
)";
    for (std::size_t r = 0; r < rules; ++r) text += r % 2 ? "  rule: if x is hi then y is small\n" : "  rule: if x is lo then y is small\n";
    return text;
}

std::string fcl_with_rules(std::size_t rules) {
    std::string text = R"(FUNCTION_BLOCK million
VAR_INPUT
  x: REAL;
END_VAR
VAR_OUTPUT
  y: REAL;
END_VAR
FUZZIFY x
  RANGE := (0 .. 1);
  TERM lo := Ramp 1 0;
  TERM hi := Ramp 0 1;
END_FUZZIFY
DEFUZZIFY y
  RANGE := (0 .. 1);
  TERM small := Triangle 0 0 1;
  METHOD : COG;
  ACCU : MAX;
END_DEFUZZIFY
RULEBLOCK rules
  AND : MIN;
  ACT : MIN;
)";
    for (std::size_t r = 0; r < rules; ++r) {
        text += "  RULE " + std::to_string(r + 1) + (r % 2 ? " : if x is hi then y is small;\n" : " : if x is lo then y is small;\n");
    }
    return text + "END_RULEBLOCK\nEND_FUNCTION_BLOCK\n";
}

std::string fis_with_rules(std::size_t rules) {
    std::string text = "[System]\nName='million'\nType='mamdani'\nNumInputs=1\nNumOutputs=1\nNumRules=" +
                       std::to_string(rules) + R"(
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
MF1='small':'trimf',[0 0 1]

[Rules]
)";
    for (std::size_t r = 0; r < rules; ++r) text += r % 2 ? "2, 1 (1) : 1\n" : "1, 1 (1) : 1\n";
    return text;
}

// The first line of `text` that is a rule (starts, after blanks, with `marker`), 1-based.
std::size_t first_rule_line(const std::string& text, const std::string& marker) {
    std::size_t line = 1;
    for (std::size_t at = 0; at < text.size(); at = text.find('\n', at) + 1, ++line) {
        const std::size_t start = text.find_first_not_of(' ', at);
        if (text.compare(start, marker.size(), marker) == 0) return line;
    }
    return 0;
}

// `text` of a million rules is refused at rule kMaxRules + 1, and `text` of kMaxRules loads.
void check_million(const Loader& load, const std::function<std::string(std::size_t)>& make, const std::string& marker,
                   const std::string& source) {
    const std::string text = make(kMillion);
    const std::size_t over = first_rule_line(text, marker) + fuzzy::kMaxRules;  // the line of rule 100001
    const auto start = std::chrono::steady_clock::now();
    const std::string message = message_of(load, text, source);
    CHECK_THAT(message, Catch::StartsWith(source + ":" + std::to_string(over) + ":"));
    CHECK_THAT(message, Catch::EndsWith("an engine holds at most 100000 rules; this is rule 100001"));
    WARN(source << " (" << text.size() / 1e6 << " MB, a million rules) refused in " << seconds_since(start)
                << " s, peak RSS " << peak_rss_mb() << " MB");
    // At the limit it loads: the reader refuses only what the engine would.
    CHECK(load(make(fuzzy::kMaxRules), source).rule_count() == fuzzy::kMaxRules);
#ifndef FUZZY_TEST_ASAN
    // The million-rule text itself is up to 45 MB; the engine at the limit adds little.
    CHECK(peak_rss_mb() < 1000.0);
#endif
}

}  // namespace

TEST_CASE("a million-rule FLL text is refused at its rule 100001", "[hostile][fll][large]") {
    check_million([](const std::string& text, const std::string& source) { return fuzzy::load_fll_from_string(text, source); },
                  fll_with_rules, "rule:", "million.fll");
}

TEST_CASE("a million-rule FCL text is refused at its rule 100001", "[hostile][fcl][large]") {
    check_million([](const std::string& text, const std::string& source) { return fuzzy::load_fcl_from_string(text, source); },
                  fcl_with_rules, "RULE ", "million.fcl");
}

TEST_CASE("a million-rule FIS text is refused at its rule 100001", "[hostile][fis][large]") {
    check_million([](const std::string& text, const std::string& source) { return fuzzy::load_fis_from_string(text, source); },
                  fis_with_rules, "1, 1 (1)", "million.fis");
}

// What the manifest only says loads: the name a non-UTF-8 FIS name becomes, and that FCL's
// rule reading an output is a chained engine (the rule sees what the earlier one implied).
TEST_CASE("hostile FIS and FCL files that load mean what the manifest says", "[hostile][fis][fcl]") {
    const fuzzy::Engine fis = fuzzy::load_fis_from_string(fuzzy_test::read_bytes(kHostileDir / "fis/invalid_utf8_name_loads.fis"));
    CHECK(fis.inputs()[0].terms[0].name == "d_rk");
    const fuzzy::Engine fcl = fuzzy::load_fcl_from_string(fuzzy_test::read_bytes(kHostileDir / "fcl/rule_reads_output.fcl"));
    // Rule 2, 'if ambient is bright and power is high then power is low', reads what rule 1
    // ('if ambient is dark then power is high') implied: nothing where ambient is bright, so
    // rule 2 does not fire there either and power is its default, nan. Were the output's
    // proposition ignored or read as 1, power would be low (0.25) at ambient 0.75.
    CHECK(fcl.rule_count() == 2);
    CHECK(fcl.evaluate(std::vector<double>{0.25})[0] == Approx(0.75).margin(0.01));
    CHECK(std::isnan(fcl.evaluate(std::vector<double>{0.75})[0]));
}
