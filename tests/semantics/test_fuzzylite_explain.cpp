// Engine::explain() under fuzzylite semantics reports the rules fuzzylite fires (its 1e-6
// firing threshold, its Highest/Lowest order, NaN inputs reaching the terms) and the outputs
// evaluate() gives. Which rules fuzzylite 6.0 triggers was read from libfuzzylite itself
// (Rule::isTriggered() after Engine::process() on the same file and inputs).

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "fuzzy/engine.hpp"
#include "fuzzy/io/fll_reader.hpp"
#include "fuzzylite_tool.hpp"

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const std::string kTwoInputs =
    "Engine: e\n"
    "InputVariable: a\n  enabled: true\n  range: 0 10\n  lock-range: false\n  term: r Ramp 0 10\n"
    "InputVariable: b\n  enabled: true\n  range: 0 10\n  lock-range: false\n  term: r Ramp 0 10\n"
    "OutputVariable: z\n  enabled: true\n  range: 0 1\n  lock-range: false\n  aggregation: none\n"
    "  defuzzifier: WeightedAverage TakagiSugeno\n  default: 0.25\n  lock-previous: false\n"
    "  term: one Constant 1\n  term: half Constant 0.5\n"
    "RuleBlock: rules\n  enabled: true\n  conjunction: Minimum\n  disjunction: Maximum\n  implication: none\n"
    "  activation: General\n"
    "  rule: if a is r then z is one\n"
    "  rule: if a is r and b is r then z is half\n";

std::vector<std::size_t> fired_rules(const fuzzy::Explanation& explanation) {
    std::vector<std::size_t> rules;
    for (const fuzzy::FiredRule& fired : explanation.fired) rules.push_back(fired.rule);
    return rules;
}

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

}  // namespace

TEST_CASE("explain, fuzzylite semantics: a degree within 1e-6 of 0 does not fire", "[semantics][fuzzylite][explain]") {
    const fuzzy::Engine engine = fuzzy::load_fll_from_string(kTwoInputs, "e.fll");
    // a = 0.000005: degree 5e-7 for both rules, below fuzzylite's threshold: nothing fires, so
    // the output is the default (own semantics fires both at 5e-7).
    const fuzzy::Explanation explanation = engine.explain(std::vector<double>{0.000005, 5});
    CHECK(explanation.fired.empty());
    REQUIRE(explanation.outputs.size() == 1);
    CHECK(explanation.outputs[0] == 0.25);
    CHECK(explanation.outputs[0] == engine.evaluate(std::vector<double>{0.000005, 5})[0]);
    const fuzzy::Engine own = engine.with_semantics(fuzzy::Semantics::own);
    CHECK(own.explain(std::vector<double>{0.000005, 5}).fired.size() == 2);
    // a = 0.00002: degree 2e-6 fires; both rules, z = (2e-6 * 1 + 2e-6 * 0.5) / 4e-6 = 0.75.
    const fuzzy::Explanation firing = engine.explain(std::vector<double>{0.00002, 5});
    CHECK(fired_rules(firing) == std::vector<std::size_t>{0, 1});
    CHECK(firing.outputs[0] == Approx(0.75).margin(1e-12));
    // Shares add up to the output, as for the own semantics.
    CHECK(firing.fired[0].contributions[0].share + firing.fired[1].contributions[0].share == Approx(0.75).margin(1e-12));
}

TEST_CASE("explain, fuzzylite semantics: a NaN input reaches the terms, Minimum lets b through",
          "[semantics][fuzzylite][explain]") {
    const fuzzy::Engine engine = fuzzy::load_fll_from_string(kTwoInputs, "e.fll");
    // Rule 0's degree is NaN (not above 0: not fired); rule 1's is Op::min(NaN, 0.5) = 0.5.
    // fuzzylite 6 gives z = 0.5 for a = nan, b = 5.
    const fuzzy::Explanation explanation = engine.explain(std::vector<double>{kNaN, 5});
    REQUIRE(fired_rules(explanation) == std::vector<std::size_t>{1});
    CHECK(explanation.fired[0].activation == 0.5);
    CHECK(explanation.outputs[0] == 0.5);
    // The library's own semantics: a NaN input gives every output its default, nothing fires.
    const fuzzy::Explanation own = engine.with_semantics(fuzzy::Semantics::own).explain(std::vector<double>{kNaN, 5});
    CHECK(own.fired.empty());
    CHECK(own.outputs[0] == 0.25);
}

TEST_CASE("explain, fuzzylite semantics: Highest fires the rules fuzzylite triggers", "[semantics][fuzzylite][explain]") {
    // long run engine 12564 (Highest 2 over four rules, three of them at degree 1):
    // libfuzzylite triggers rules 1 and 3 (0-based 0 and 2), not rule 2 nor rule 4.
    const std::filesystem::path fll =
        std::filesystem::path(FUZZY_LONG_RUN_DISAGREEMENTS_DIR) / "disagreement_long-20261218_12564.fll";
    const fuzzy::Engine engine = fuzzy::load_fll_from_string(fuzzy::test::read_file(fll), fll.string());
    const std::vector<double> row{4.9640019949776324, 3.596821095755014, -4.5202469563412357};
    const fuzzy::Explanation explanation = engine.explain(row);
    CHECK(fired_rules(explanation) == std::vector<std::size_t>{0, 2});
    const std::vector<double> outputs = engine.evaluate(row);
    REQUIRE(explanation.outputs.size() == outputs.size());
    for (std::size_t o = 0; o < outputs.size(); ++o) CHECK(same(explanation.outputs[o], outputs[o]));
}

TEST_CASE("explain, fuzzylite semantics: its outputs are evaluate()'s on the long run's engines",
          "[semantics][fuzzylite][explain]") {
    std::size_t files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(FUZZY_LONG_RUN_DISAGREEMENTS_DIR)) {
        if (entry.path().extension() != ".fll") continue;
        INFO(entry.path().filename().string());
        const fuzzy::Engine engine = fuzzy::load_fll_from_string(fuzzy::test::read_file(entry.path()), entry.path().string());
        std::filesystem::path fld = entry.path();
        fld.replace_extension(".fld");
        const std::vector<std::string> lines = fuzzy::test::lines_of(fuzzy::test::read_file(fld));
        for (std::size_t l = 1; l < lines.size(); ++l) {
            const std::vector<std::string> fields = fuzzy::test::fields_of(lines[l]);
            if (fields.empty()) continue;
            std::vector<double> row;
            for (std::size_t i = 0; i < engine.inputs().size(); ++i) row.push_back(std::strtod(fields[i].c_str(), nullptr));
            const fuzzy::Explanation explanation = engine.explain(row);
            const std::vector<double> outputs = engine.evaluate(row);
            for (std::size_t o = 0; o < outputs.size(); ++o) CHECK(same(explanation.outputs[o], outputs[o]));
            // Every reported rule fired by fuzzylite's rule: degree above 0 by more than 1e-6.
            for (const fuzzy::FiredRule& fired : explanation.fired) CHECK(fired.activation > 1e-6);
        }
        ++files;
    }
    CHECK(files >= 17);
}
