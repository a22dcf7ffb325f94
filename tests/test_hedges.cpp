// Octave's hedges (cubed, cube_root) and the two consequent hedging modes (independent, and
// fuzzylite 6's cumulative), with hand-computed values, round trips and the writers' refusals.

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "fuzzy/fuzzy.hpp"

namespace {

using Catch::Matchers::Contains;

/// The error message of `f()`, or "no error".
template <class F>
std::string error_of(F f) {
    try {
        f();
    } catch (const fuzzy::Error& error) {
        return error.what();
    }
    return "no error";
}

// One input a on [0, 1] with hi = a and lo = 1 - a; two WeightedSum outputs whose only term is
// the constant 1, so each output is the sum of the degrees its consequents are implied at.
std::string two_rule_engine(const std::string& extra) {
    return R"({"name": "e",)" + extra + R"(
      "inputs": [{"name": "a", "range": [0, 1], "terms": [
        {"name": "hi", "type": "Ramp", "parameters": [0, 1]},
        {"name": "lo", "type": "Ramp", "parameters": [1, 0]}]}],
      "outputs": [
        {"name": "y", "range": [0, 1], "defuzzifier": "WeightedSum", "terms": [{"name": "one", "type": "Constant", "parameters": [1]}]},
        {"name": "z", "range": [0, 1], "defuzzifier": "WeightedSum", "terms": [{"name": "one", "type": "Constant", "parameters": [1]}]}],
      "rule_blocks": [{"rules": [
        "if a is hi then y is very one and z is somewhat one",
        "if a is lo then y is one and z is cubed one"]}]})";
}

}  // namespace

TEST_CASE("hedges: cubed and cube_root", "[hedge]") {
    const auto cubed = fuzzy::find_hedge("cubed");
    const auto cube_root = fuzzy::find_hedge("cube_root");
    REQUIRE(cubed);
    REQUIRE(cube_root);
    CHECK((*cubed)(0.5) == 0.125);
    CHECK((*cubed)(0.2) == Approx(0.008).epsilon(1e-15));
    CHECK((*cubed)(0.0) == 0.0);
    CHECK((*cubed)(1.0) == 1.0);
    CHECK((*cube_root)(0.125) == Approx(0.5).epsilon(1e-15));
    CHECK((*cube_root)(0.001) == Approx(0.1).epsilon(1e-15));
    CHECK((*cube_root)(0.0) == 0.0);
    CHECK((*cube_root)(1.0) == 1.0);
    CHECK(!(*cubed == *cube_root));
}

TEST_CASE("hedges: cubed and cube_root in rule text", "[hedge][rules]") {
    const fuzzy::Engine engine = fuzzy::load_engine_from_string(R"({
      "inputs": [{"name": "a", "range": [0, 1], "terms": [{"name": "hi", "type": "Ramp", "parameters": [0, 1]}]}],
      "outputs": [
        {"name": "p", "range": [0, 1], "defuzzifier": "WeightedSum", "terms": [{"name": "one", "type": "Constant", "parameters": [1]}]},
        {"name": "q", "range": [0, 1], "defuzzifier": "WeightedSum", "terms": [{"name": "one", "type": "Constant", "parameters": [1]}]},
        {"name": "r", "range": [0, 1], "defuzzifier": "WeightedSum", "terms": [{"name": "one", "type": "Constant", "parameters": [1]}]}],
      "rule_blocks": [{"rules": [
        "if a is cubed hi then p is one",
        "if a is not cubed hi then q is one",
        "if a is hi then r is cube_root one"]}]})");
    const std::vector<double> out = engine.evaluate(std::vector<double>{0.6});
    CHECK(out[0] == Approx(0.216).epsilon(1e-14));        // 0.6^3
    CHECK(out[1] == Approx(1 - 0.216).epsilon(1e-14));    // not applies last: 1 - 0.6^3
    CHECK(out[2] == Approx(std::cbrt(0.6)).epsilon(1e-15));  // 0.843433...
    CHECK(out[2] == Approx(0.8434326653).epsilon(1e-9));
    // The canonical text keeps the hedges and reads back to the same engine.
    const fuzzy::Engine again = fuzzy::load_engine_from_string(fuzzy::to_json(engine));
    CHECK(again.rule_blocks()[0].rules[1].text == "if a is not cubed hi then q is one");
    CHECK(again.evaluate(std::vector<double>{0.6}) == out);
}

TEST_CASE("hedges: independent and cumulative consequent hedging", "[hedge][consequent]") {
    // a = 0.6: rule 1 fires at 0.6, rule 2 at 0.4.
    const fuzzy::Engine independent = fuzzy::load_engine_from_string(two_rule_engine(""));
    const fuzzy::Engine cumulative =
        fuzzy::load_engine_from_string(two_rule_engine(R"( "consequent_hedging": "cumulative",)"));
    CHECK(independent.consequent_hedging() == fuzzy::ConsequentHedging::independent);
    CHECK(cumulative.consequent_hedging() == fuzzy::ConsequentHedging::cumulative);
    CHECK(independent.consequent_hedging_matters());
    const std::vector<double> a{0.6};
    // Independent: y = very(0.6) + 0.4 = 0.76, z = somewhat(0.6) + cubed(0.4) = 0.7746 + 0.064.
    const std::vector<double> i = independent.evaluate(a);
    CHECK(i[0] == Approx(0.76).epsilon(1e-14));
    CHECK(i[1] == Approx(std::sqrt(0.6) + 0.064).epsilon(1e-14));
    // Cumulative: z inherits "very" in rule 1: somewhat(very(0.6)) = 0.6; rule 2's first
    // consequent is plain, so z gets cubed(0.4) = 0.064 alone. y is unchanged.
    const std::vector<double> c = cumulative.evaluate(a);
    CHECK(c[0] == Approx(0.76).epsilon(1e-14));
    CHECK(c[1] == Approx(0.664).epsilon(1e-14));
    // explain() reports the same degrees: WeightedSum shares are w z with z = 1.
    const fuzzy::Explanation e = cumulative.explain(a);
    REQUIRE(e.fired.size() == 2);
    CHECK(e.fired[0].contributions[1].share == Approx(0.6).epsilon(1e-14));
    CHECK(e.fired[1].contributions[1].share == Approx(0.064).epsilon(1e-14));
    CHECK(e.outputs == c);
    // The general path (an activation method) agrees.
    std::string highest = two_rule_engine(R"( "consequent_hedging": "cumulative",)");
    highest.replace(highest.find(R"("rule_blocks": [{)"), 17, R"("rule_blocks": [{"activation": {"type": "Highest", "rules": 2}, )");
    const fuzzy::Engine general = fuzzy::load_engine_from_string(highest);
    CHECK(general.evaluate(a)[1] == Approx(0.664).epsilon(1e-14));
}

TEST_CASE("hedges: consequent_hedging in JSON", "[hedge][consequent][json]") {
    const fuzzy::Engine cumulative =
        fuzzy::load_engine_from_string(two_rule_engine(R"( "consequent_hedging": "cumulative",)"));
    const std::string json = fuzzy::to_json(cumulative);
    CHECK_THAT(json, Contains(R"("consequent_hedging": "cumulative")"));
    const fuzzy::Engine back = fuzzy::load_engine_from_string(json);
    CHECK(back.evaluate(std::vector<double>{0.3}) == cumulative.evaluate(std::vector<double>{0.3}));
    // The default is not written, nor cumulative where no rule is affected.
    CHECK(fuzzy::to_json(fuzzy::load_engine_from_string(two_rule_engine(""))).find("consequent_hedging") == std::string::npos);
    CHECK(error_of([] {
              (void)fuzzy::load_engine_from_string(two_rule_engine(R"( "consequent_hedging": "fuzzylite",)"), "e.json");
          }) == "e.json:/consequent_hedging: expected \"independent\" or \"cumulative\" (fuzzylite 6's), got \"fuzzylite\"");
}

TEST_CASE("hedges: FLL and FCL read cumulative and write it back", "[hedge][consequent][fll][fcl]") {
    const std::string fll = R"(Engine: e
InputVariable: a
  range: 0 1
  term: hi Ramp 0 1
  term: lo Ramp 1 0
OutputVariable: y
  range: 0 1
  aggregation: none
  defuzzifier: WeightedSum TakagiSugeno
  default: nan
  term: one Constant 1
OutputVariable: z
  range: 0 1
  aggregation: none
  defuzzifier: WeightedSum TakagiSugeno
  default: nan
  term: one Constant 1
RuleBlock: b
  conjunction: Minimum
  disjunction: Maximum
  implication: none
  rule: if a is hi then y is very one and z is somewhat one
  rule: if a is lo then y is one and z is cubed one
)";
    // The FLL reader refuses our Octave hedges, which fuzzylite would take for terms.
    CHECK_THAT(error_of([&] { (void)fuzzy::load_fll_from_string(fll, "e.fll"); }),
               Contains("e.fll:23:43: 'cubed' is not a fuzzylite hedge"));
    std::string plain = fll;
    plain.replace(plain.find("cubed one"), 9, "one");
    const fuzzy::Engine engine = fuzzy::load_fll_from_string(plain, "e.fll");
    CHECK(engine.consequent_hedging() == fuzzy::ConsequentHedging::cumulative);
    // y = 0.36 + 0.4; z = somewhat(very(0.6)) + 0.4 = 1.0.
    CHECK(engine.evaluate(std::vector<double>{0.6})[1] == Approx(1.0).epsilon(1e-14));
    const fuzzy::Engine via_fll = fuzzy::load_fll_from_string(fuzzy::to_fll(engine), "again.fll");
    const fuzzy::Engine via_fcl = fuzzy::load_fcl_from_string(fuzzy::to_fcl(engine), "again.fcl");
    const fuzzy::Engine via_json = fuzzy::load_engine_from_string(fuzzy::to_json(engine), "again.json");
    for (const double x : {0.0, 0.25, 0.6, 1.0}) {
        const std::vector<double> a{x};
        CHECK(via_fll.evaluate(a) == engine.evaluate(a));
        CHECK(via_fcl.evaluate(a) == engine.evaluate(a));
        CHECK(via_json.evaluate(a) == engine.evaluate(a));
    }
}

TEST_CASE("hedges: writers refuse what their readers would read otherwise", "[hedge][consequent][writer]") {
    const fuzzy::Engine independent = fuzzy::load_engine_from_string(two_rule_engine(""), "e.json");
    const fuzzy::Engine cumulative =
        fuzzy::load_engine_from_string(two_rule_engine(R"( "consequent_hedging": "cumulative",)"), "e.json");
    // fuzzylite (FLL, FCL) hedges cumulatively and has no cubed; Octave (FIS) hedges independently.
    CHECK(error_of([&] { (void)fuzzy::to_fll(independent); }) ==
          "e.json: cannot write rule 'if a is hi then y is very one and z is somewhat one' as FLL: the engine hedges "
          "each consequent on its own (consequent hedging 'independent'), but fuzzylite 6 passes a hedged "
          "consequent's degree on to the consequents after it");
    CHECK_THAT(error_of([&] { (void)fuzzy::to_fcl(independent); }),
               Contains("cannot write rule 'if a is hi then y is very one and z is somewhat one' as FCL"));
    CHECK(error_of([&] { (void)fuzzy::to_fll(cumulative); }) ==
          "e.json: cannot write rule 'if a is lo then y is one and z is cubed one' as FLL: fuzzylite 6 has no hedge "
          "'cubed' (its 'extremely' is not mu^3)");
    CHECK_THAT(error_of([&] { (void)fuzzy::to_fis(cumulative); }),
               Contains("rule 'if a is hi then y is very one and z is somewhat one': cumulative consequent hedging "
                        "(fuzzylite's) passes its hedged consequent's degree on to the next consequent, and Octave "
                        "hedges each on its own"));
    // Octave's consequent codes take roots of w (w^(1/h)): "cubed" there (w^3) has no code.
    CHECK(error_of([&] { (void)fuzzy::to_fis(independent); }) ==
          "e.json: cannot write as FIS: rule 'if a is lo then y is one and z is cubed one': FIS hedge codes raise a "
          "degree to the power 1/2, 2, 3 or 4 (w^(1/h) in a Sugeno consequent), and these hedges do not");
}

TEST_CASE("hedges: Octave's FIS codes .30 and .40", "[hedge][fis]") {
    const std::string fis = R"([System]
Name='t'
Type='sugeno'
NumInputs=2
NumOutputs=2
NumRules=2
AndMethod='prod'
OrMethod='max'
ImpMethod='prod'
AggMethod='sum'
DefuzzMethod='wtsum'

[Input1]
Name='a'
Range=[0 1]
NumMFs=1
MF1='hi':'trimf',[0 1 2]

[Input2]
Name='b'
Range=[0 1]
NumMFs=1
MF1='hi':'trimf',[0 1 2]

[Output1]
Name='y'
Range=[0 1]
NumMFs=1
MF1='one':'constant',[1]

[Output2]
Name='z'
Range=[0 1]
NumMFs=1
MF1='one':'constant',[1]

[Rules]
1.3 -1.4, 1.3 1.4 (1) : 1
-1.3 1.05, 1 -1.3 (1) : 1
)";
    const fuzzy::Engine engine = fuzzy::load_fis_from_string(fis, "t.fis");
    const auto& rules = engine.rule_blocks()[0].rules;
    REQUIRE(rules.size() == 2);
    // Antecedent codes: mu^h, then not. Sugeno consequent codes: w^(1/h), then not.
    CHECK(rules[0].text == "if a is cubed hi and b is not very very hi then y is cube_root one and z is somewhat somewhat one");
    CHECK(rules[1].text == "if a is not cubed hi and b is somewhat hi then y is one and z is not cube_root one");
    // a = 0.5, b = 0.8: rule 1 w1 = 0.125 * (1 - 0.4096) = 0.0738; rule 2 w2 = 0.875 * sqrt(0.8).
    const double w1 = 0.125 * (1 - 0.4096);
    const double w2 = 0.875 * std::sqrt(0.8);
    const std::vector<double> out = engine.evaluate(std::vector<double>{0.5, 0.8});
    CHECK(out[0] == Approx(std::cbrt(w1) + w2).epsilon(1e-14));
    CHECK(out[1] == Approx(std::pow(w1, 0.25) + (1 - std::cbrt(w2))).epsilon(1e-14));
    // The writer gives the codes back.
    const std::string written = fuzzy::to_fis(engine);
    CHECK_THAT(written, Contains("1.3 -1.4, 1.3 1.4 (1) : 1"));
    CHECK_THAT(written, Contains("-1.3 1.05, 1 -1.3 (1) : 1"));
    const fuzzy::Engine again = fuzzy::load_fis_from_string(written, "again.fis");
    CHECK(again.evaluate(std::vector<double>{0.5, 0.8}) == out);
    // FIS cannot say "very not" ((1 - mu)^2): Octave negates last.
    const fuzzy::Engine very_not = fuzzy::load_engine_from_string(R"({"name": "e",
      "inputs": [{"name": "a", "range": [0, 1], "terms": [{"name": "hi", "type": "Ramp", "parameters": [0, 1]}]}],
      "outputs": [{"name": "y", "range": [0, 1], "defuzzifier": "WeightedSum", "terms": [{"name": "one", "type": "Constant", "parameters": [1]}]}],
      "rule_blocks": [{"rules": ["if a is very not hi then y is one"]}]})", "e.json");
    CHECK_THAT(error_of([&] { (void)fuzzy::to_fis(very_not); }), Contains("the hedge 'not' has no FIS code where it stands"));
}
