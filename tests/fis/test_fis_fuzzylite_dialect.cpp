// fuzzylite's dialect of FIS (FisOptions::fuzzylite_dialect, to read and to write): its engine
// types, its 'function' MF, its hedge and 'any' codes, read and written, with hand-computed
// outputs and the messages of what MATLAB's reading refuses.

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "fuzzy/engine.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/io/fis_reader.hpp"
#include "fuzzy/io/fis_writer.hpp"
#include "fuzzy/io/json_loader.hpp"

namespace {

using Catch::Matchers::Contains;

fuzzy::FisOptions dialect() {
    fuzzy::FisOptions options{100, fuzzy::Sampling::midpoints};
    options.fuzzylite_dialect = true;
    return options;
}

std::string error_of(const std::string& text, const fuzzy::FisOptions& options) {
    try {
        (void)fuzzy::load_fis_from_string(text, "t.fis", options);
    } catch (const fuzzy::Error& error) {
        return error.what();
    }
    return "no error";
}

/// [System] with `type`, `defuzz` and counts, then the given sections.
std::string fis(const std::string& type, const std::string& defuzz, int inputs, int outputs, int rules,
                const std::string& body) {
    return "[System]\nName='t'\nType='" + type + "'\nNumInputs=" + std::to_string(inputs) +
           "\nNumOutputs=" + std::to_string(outputs) + "\nNumRules=" + std::to_string(rules) +
           "\nAndMethod='min'\nOrMethod='max'\nImpMethod='min'\nAggMethod='max'\nDefuzzMethod='" + defuzz + "'\n\n" + body;
}

// x on [0, 1]: lo falls from 1 to 0, hi rises; at x = 0.25 they are 0.75 and 0.25.
const std::string kInput =
    "[Input1]\nName='x'\nRange=[0 1]\nNumMFs=2\nMF1='lo':'rampmf',[1 0]\nMF2='hi':'rampmf',[0 1]\n\n";

const std::string kHybrid = fis("hybrid", "centroid", 1, 2, 4,
                                kInput +
                                    "[Output1]\nName='m'\nRange=[0 1]\nNumMFs=2\n"
                                    "MF1='lo':'trimf',[0 0 1]\nMF2='hi':'trimf',[0 1 1]\n\n"
                                    "[Output2]\nName='s'\nRange=[0 1]\nNumMFs=2\n"
                                    "MF1='lo':'constant',[0.2]\nMF2='hi':'constant',[0.8]\n\n"
                                    "[Rules]\n# RuleBlock mamdani\n1, 1 0 (1) : 1\n2, 2 0 (1) : 1\n"
                                    "# RuleBlock takagiSugeno\n1, 0 1 (1) : 1\n2, 0 2 (1) : 1\n");

}  // namespace

TEST_CASE("fis dialect: Type='hybrid' gives every output DefuzzMethod, as fuzzylite's importer does", "[fis][fuzzylite]") {
    CHECK(error_of(kHybrid, {}) ==
          "t.fis:3:6: Type='hybrid' is fuzzylite's extension of FIS; read the file in fuzzylite's dialect "
          "(FisOptions::fuzzylite_dialect, fuzzy --format fis-fuzzylite)");
    const fuzzy::Engine engine = fuzzy::load_fis_from_string(kHybrid, "t.fis", dialect());
    CHECK(engine.outputs()[0].defuzzifier->type_name() == "Centroid");
    CHECK(engine.outputs()[0].defuzzifier->resolution() == 100);
    // fuzzylite's importer ignores Type and gives s the file's Centroid too, under which a
    // Constant term is flat at its value: lo's set is min(0.2, 0.75) = 0.2 everywhere, hi's
    // min(0.8, 0.25) = 0.25, their max 0.25 everywhere, so the centroid is the middle, 0.5,
    // whatever x (fuzzylite: `fuzzylite -i t.fis` gives 0.5; the weighted average would be 0.35).
    CHECK(engine.outputs()[1].defuzzifier->type_name() == "Centroid");
    const std::vector<double> y = engine.evaluate(std::vector<double>{0.25});
    CHECK(y[1] == Approx(0.5).margin(1e-12));
    CHECK(engine.evaluate(std::vector<double>{0.9})[1] == Approx(0.5).margin(1e-12));
    // m: the max of lo clipped at 0.75 and hi clipped at 0.25 over [0, 1], sampled at 100
    // midpoints: the centroid lies left of the middle.
    CHECK(y[0] > 0.3);
    CHECK(y[0] < 0.5);
    // A 'linear' MF there would be a flat set at its crisp value to fuzzylite, which a
    // membership function of x cannot be here: refused, not given another meaning.
    std::string linear = kHybrid;
    linear.replace(linear.find("'constant',[0.2]"), 16, "'linear',[0 0.2]");
    CHECK_THAT(error_of(linear, dialect()), Contains("'linear' MFs are Sugeno consequents"));
}

TEST_CASE("fis dialect: Type='tsukamoto' and monotonic weighted outputs", "[fis][fuzzylite]") {
    const std::string body = kInput +
                             "[Output1]\nName='y'\nRange=[0 10]\nNumMFs=2\n"
                             "MF1='up':'rampmf',[0 4]\nMF2='down':'rampmf',[10 6]\n\n"
                             "[Rules]\n1, 1 (1) : 1\n2, 2 (1) : 1\n";
    const std::string text = fis("tsukamoto", "wtaver", 1, 1, 2, body);
    CHECK(error_of(text, {}) ==
          "t.fis:3:6: Type='tsukamoto' is fuzzylite's extension of FIS; read the file in fuzzylite's dialect "
          "(FisOptions::fuzzylite_dialect, fuzzy --format fis-fuzzylite)");
    const fuzzy::Engine engine = fuzzy::load_fis_from_string(text, "t.fis", dialect());
    CHECK(engine.type() == fuzzy::EngineType::tsukamoto);
    // x = 0.25: up reaches 0.75 at z = 3, down (1 at 6 to 0 at 10) reaches 0.25 at z = 9:
    // (0.75 * 3 + 0.25 * 9) / 1 = 4.5.
    CHECK(engine.evaluate(std::vector<double>{0.25})[0] == Approx(4.5).epsilon(1e-14));
    // fuzzylite reads a Sugeno file's weighted output with monotonic MFs as Tsukamoto too.
    const fuzzy::Engine sugeno = fuzzy::load_fis_from_string(fis("sugeno", "wtaver", 1, 1, 2, body), "t.fis", dialect());
    CHECK(sugeno.evaluate(std::vector<double>{0.25})[0] == Approx(4.5).epsilon(1e-14));
    // A triangle cannot answer "where does it reach 0.75".
    std::string triangle = text;
    triangle.replace(triangle.find("'rampmf',[10 6]"), 15, "'trimf',[6 8 10]");
    CHECK(error_of(triangle, dialect()) ==
          "t.fis:25:12: in fuzzylite's reading, a weighted output whose MFs are no Sugeno consequents is Tsukamoto, "
          "which needs monotonic MFs (rampmf, linsmf, linzmf, sigmf, smf, zmf, concavemf), got 'trimf'");
    CHECK_THAT(error_of(fis("tsukamoto", "centroid", 1, 1, 2, body), dialect()),
               Contains("t.fis:11:14: Type='tsukamoto' needs DefuzzMethod='wtaver' or 'wtsum', got 'centroid'"));
}

TEST_CASE("fis dialect: the 'function' MF is a formula", "[fis][fuzzylite]") {
    const std::string text = fis("sugeno", "wtaver", 1, 2, 2,
                                 "[Input1]\nName='a'\nRange=[0 2]\nNumMFs=2\nMF1='lo':'trimf',[0 0 2]\n"
                                 "MF2='sq':'function',[ x * x / 4 ]\n\n"
                                 "[Output1]\nName='f'\nRange=[0 10]\nNumMFs=1\nMF1='poly':'function',[a*a + 1]\n\n"
                                 "[Output2]\nName='g'\nRange=[0 10]\nNumMFs=1\nMF1='twice':'function',[2 * f]\n\n"
                                 "[Rules]\n1, 1 0 (1) : 1\n2, 0 1 (1) : 1\n");
    CHECK(error_of(text, {}) ==
          "t.fis:18:10: the 'function' MF is fuzzylite's extension of FIS; read the file in fuzzylite's dialect "
          "(FisOptions::fuzzylite_dialect, fuzzy --format fis-fuzzylite)");
    const fuzzy::Engine engine = fuzzy::load_fis_from_string(text, "t.fis", dialect());
    // An input's formula of x is its membership: sq(1.5) = 2.25 / 4.
    CHECK(engine.inputs()[0].terms[1].shape->membership(1.5) == Approx(0.5625).epsilon(1e-15));
    // f = a^2 + 1 = 3.25 at a = 1.5 (its one rule fires at lo(1.5) = 0.25); g reads f.
    const std::vector<double> y = engine.evaluate(std::vector<double>{1.5});
    CHECK(y[0] == Approx(3.25).epsilon(1e-15));
    CHECK(y[1] == Approx(6.5).epsilon(1e-15));

    std::string broken = text;
    broken.replace(broken.find("a*a + 1"), 7, "a*a + ");
    CHECK_THAT(error_of(broken, dialect()), Contains("t.fis:24:24: in the function's formula: column 7: expected"));
    std::string unclosed = text;
    unclosed.replace(unclosed.find("[a*a + 1]"), 9, "[a*a + 1");
    CHECK(error_of(unclosed, dialect()) == "t.fis:24:31: expected ']' to close the function's formula");
    std::string of_x = text;
    of_x.replace(of_x.find("a*a + 1"), 7, "x + 1");
    CHECK(error_of(of_x, dialect()) ==
          "t.fis:24:12: in fuzzylite's reading, a weighted output whose MFs are no Sugeno consequents is Tsukamoto, "
          "which needs monotonic MFs (rampmf, linsmf, linzmf, sigmf, smf, zmf, concavemf), got 'function'");
}

TEST_CASE("fis dialect: the codes .01 (seldom) and 0.99 (any), and rules fuzzylite's export emptied",
          "[fis][fuzzylite]") {
    const std::string body = "[Input1]\nName='a'\nRange=[0 1]\nNumMFs=1\nMF1='lo':'trimf',[0 0 1]\n\n"
                             "[Input2]\nName='b'\nRange=[0 1]\nNumMFs=1\nMF1='lo':'trimf',[0 0 1]\n\n"
                             "[Output1]\nName='o'\nRange=[0 1]\nNumMFs=1\nMF1='c':'constant',[0.5]\n\n"
                             "[Rules]\n";
    // What fuzzylite reads (checked with `fuzzylite -i t.fis -of fll`): "a is seldom lo and
    // b is any", "a is not any or b is very very lo".
    const fuzzy::EngineDefinition definition =
        fuzzy::read_fis(fis("sugeno", "wtaver", 2, 1, 2, body + "1.01 0.99, 1 (1) : 1\n-0.99 1.4, 1 (1) : 2\n"), "t.fis",
                        dialect());
    CHECK(definition.rule_blocks[0].rules ==
          std::vector<std::string>{"if a is seldom lo and b is any then o is c", "if a is not any or b is very very lo then o is c"});
    // MATLAB has no 0.99.
    CHECK(error_of(fis("sugeno", "wtaver", 2, 1, 1, body + "0.99 0, 1 (1) : 1\n"), {}) ==
          "t.fis:32:1: expected a term index from 1 (or 0 for none), got 0.99");
    CHECK(error_of(fis("sugeno", "wtaver", 2, 1, 1, body + "1 1, 0.99 (1) : 1\n"), dialect()) ==
          "t.fis:32:6: 'any' (the code 0.99) can only be an antecedent");
    CHECK(error_of(fis("sugeno", "wtaver", 2, 1, 1, body + "1.07 1, 1 (1) : 1\n"), dialect()) ==
          "t.fis:32:1: fuzzylite's FIS reading has no hedge for .07; it knows .01 (seldom), .05 (somewhat), "
          ".20 (very), .30 (extremely), .40 (very very) and 0.99 (any)");
    // fuzzylite's export of a chained engine writes rules without antecedents; its importer
    // cannot load them and never fires them, and the dialect drops them so.
    const fuzzy::EngineDefinition emptied =
        fuzzy::read_fis(fis("sugeno", "wtaver", 2, 1, 3, body + "1 0, 1 (1) : 1\n0 0, 1 (1) : 1\n1 1, 0 (1) : 1\n"), "t.fis",
                        dialect());
    CHECK(emptied.rule_blocks[0].rules == std::vector<std::string>{"if a is lo then o is c"});
    CHECK(error_of(fis("sugeno", "wtaver", 2, 1, 1, body + "0 0, 1 (1) : 1\n"), {}) ==
          "t.fis:32:1: a rule needs at least one nonzero antecedent index (0 means 'any term')");
}

TEST_CASE("fis dialect: the writer writes what the dialect reads back, and MATLAB's refuses it", "[fis][fuzzylite][roundtrip]") {
    // Read as fuzzylite reads it, kHybrid has two integrating outputs, one of Constant terms.
    const fuzzy::Engine flat = fuzzy::load_fis_from_string(kHybrid, "t.fis", dialect());
    const std::string written = fuzzy::to_fis(flat, dialect());
    CHECK_THAT(written, Contains("Type='mamdani'"));
    CHECK_THAT(written, Contains("MF1='lo':'rampmf',[1 0]"));
    CHECK_THAT(written, Contains("MF1='lo':'constant',[0.2]"));
    const fuzzy::Engine again = fuzzy::load_fis_from_string(written, "w.fis", dialect());
    for (const double x : {0.0, 0.1, 0.25, 0.5, 0.9, 1.0}) {
        CHECK(again.evaluate(std::vector<double>{x}) == flat.evaluate(std::vector<double>{x}));
    }
    CHECK_THAT(error_of(written, {}), Contains("'constant' MFs are Sugeno consequents"));
    const auto write_error = [](const fuzzy::Engine& engine, bool fuzzylite) -> std::string {
        try {
            (void)fuzzy::to_fis(engine, fuzzylite ? dialect() : fuzzy::FisOptions{});
        } catch (const fuzzy::Error& error) {
            return error.what();
        }
        return "no error";
    };
    // A hybrid engine (a weighted output beside an integrating one) has no FIS: fuzzylite's
    // importer would integrate its weighted output.
    const fuzzy::Engine hybrid = fuzzy::load_engine_from_string(R"({"name": "h", "inputs": [
        {"name": "x", "range": [0, 1], "terms": [{"name": "lo", "type": "Ramp", "parameters": [1, 0]}]}],
      "outputs": [{"name": "m", "range": [0, 1], "defuzzifier": {"type": "Centroid", "resolution": 100},
                   "terms": [{"name": "lo", "type": "Triangle", "parameters": [0, 0, 1]}]},
                  {"name": "s", "range": [0, 1], "defuzzifier": {"type": "WeightedAverage"},
                   "terms": [{"name": "lo", "type": "Constant", "parameters": [0.2]}]}],
      "rule_blocks": [{"rules": ["if x is lo then m is lo and s is lo"]}]})");
    CHECK_THAT(write_error(hybrid, true),
               Contains("cannot write as FIS: Mamdani and Sugeno outputs in one engine ('m' and 's'): fuzzylite's FIS "
                        "importer gives every output the file's DefuzzMethod"));
    CHECK_THAT(write_error(hybrid, false),
               Contains("cannot write as FIS: Mamdani and Sugeno outputs in one engine ('m' and 's'): a FIS has one Type "
                        "(fuzzylite's dialect has 'hybrid')"));

    // Hedges, any, a function consequent, and what neither dialect can say.
    const char* json = R"({"name": "e", "inputs": [
        {"name": "a", "range": [0, 1], "terms": [{"name": "lo", "type": "Triangle", "parameters": [0, 0, 1]}]},
        {"name": "b", "range": [0, 1], "terms": [{"name": "lo", "type": "Triangle", "parameters": [0, 0, 1]}]}],
      "outputs": [{"name": "o", "range": [0, 2], "defuzzifier": {"type": "WeightedAverage"},
        "terms": [{"name": "f", "type": "Function", "formula": "a + b"}]}],
      "consequent_hedging": "cumulative",
      "rule_blocks": [{"rules": ["if a is seldom lo and b is any then o is f",
                                 "if a is not extremely lo or b is very very lo then o is f"]}]})";
    const fuzzy::Engine engine = fuzzy::load_engine_from_string(json);
    const std::string text = fuzzy::to_fis(engine, dialect());
    CHECK_THAT(text, Contains("MF1='f':'function',[(a + b)]"));
    CHECK_THAT(text, Contains("[Rules]\n1.01 0.99, 1 (1) : 1\n-1.3 1.4, 1 (1) : 2\n"));
    const fuzzy::Engine back = fuzzy::load_fis_from_string(text, "w.fis", dialect());
    for (const double a : {0.0, 0.3, 0.7}) {
        for (const double b : {0.1, 0.5, 1.0}) {
            CHECK(back.evaluate(std::vector<double>{a, b}) == engine.evaluate(std::vector<double>{a, b}));
        }
    }
    CHECK_THAT(write_error(engine, false),
               Contains("cannot write as FIS: term 'o.f' of type Function (FIS has no such MF; fuzzylite's dialect has 'function')"));
}

TEST_CASE("fis writer: what no FIS reading has is refused, not dropped", "[fis][roundtrip]") {
    const auto write_error = [](const std::string& json, bool fuzzylite) -> std::string {
        try {
            (void)fuzzy::to_fis(fuzzy::load_engine_from_string(json), fuzzylite ? dialect() : fuzzy::FisOptions{});
        } catch (const fuzzy::Error& error) {
            return error.what();
        }
        return "no error";
    };
    const std::string inputs = R"({"name": "e", "inputs": [
        {"name": "a", "range": [0, 1], "terms": [{"name": "lo", "type": "Triangle", "parameters": [0, 0, 1]}]}],)";
    // Was written without a word before: FIS has no lock-previous.
    const std::string locked = inputs + R"("outputs": [{"name": "o", "range": [0, 1], "lock_previous": true,
        "defuzzifier": {"type": "WeightedAverage"}, "terms": [{"name": "c", "type": "Constant", "parameters": [0.5]}]}],
      "rule_blocks": [{"rules": ["if a is lo then o is c"]}]})";
    for (const bool fuzzylite : {false, true}) {
        CHECK_THAT(write_error(locked, fuzzylite), Contains("cannot write as FIS: lock_previous on output 'o'"));
    }
    // Was written with the output's index in the input's column: a chained antecedent.
    const std::string chained = inputs + R"("outputs": [
        {"name": "o", "range": [0, 1], "defuzzifier": {"type": "Centroid", "resolution": 100},
         "terms": [{"name": "c", "type": "Triangle", "parameters": [0, 0.5, 1]}]},
        {"name": "p", "range": [0, 1], "defuzzifier": {"type": "Centroid", "resolution": 100},
         "terms": [{"name": "d", "type": "Triangle", "parameters": [0, 0.5, 1]}]}],
      "rule_blocks": [{"rules": ["if a is lo then o is c", "if o is c then p is d"]}]})";
    CHECK_THAT(write_error(chained, true),
               Contains("rule 'if o is c then p is d': it tests output 'o' (a chained engine), and a FIS rule's "
                        "antecedent indices are the inputs'"));
}
