// The `fuzzy` tool on FIS files: format by extension or --format, convert and export.

#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "../cli/test_support.hpp"

namespace {

using fuzzy::test::RunResult;

const std::string kTip = std::string(FUZZY_FIS_TESTS_DIR) + "/octave/mamdani_tip_calculator.fis";

RunResult fuzzy_tool(const std::vector<std::string>& args, const std::string& stdin_text = "") {
    return fuzzy::test::run(FUZZY_CLI_PATH, args, stdin_text);
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST_CASE("fis cli: eval reads .fis files with Octave's numbers", "[fis][cli]") {
    // Octave: evalfis([1.45 1], readfis('mamdani_tip_calculator.fis')) (tests/fis/reference).
    const RunResult eval = fuzzy_tool({"eval", kTip, "Food_Quality=1.45", "Service=1", "--decimals", "9"});
    INFO(eval.err);
    REQUIRE(eval.status == 0);
    CHECK(eval.out == "Tip = 10.000003106\nCheck-Plus-Tip = 1.100000031\n");
    const RunResult check = fuzzy_tool({"check", kTip});
    REQUIRE(check.status == 0);
    CHECK(contains(check.out, "Centroid (resolution 101)"));
}

TEST_CASE("fis cli: convert and export write FIS, and refuse what FIS cannot say", "[fis][cli]") {
    const std::filesystem::path json = fuzzy::test::temp_path("tip", ".json");
    const std::filesystem::path fis = fuzzy::test::temp_path("tip", ".fis");
    REQUIRE(fuzzy_tool({"convert", kTip, json.string()}).status == 0);
    REQUIRE(fuzzy_tool({"convert", json.string(), fis.string()}).status == 0);
    const RunResult again = fuzzy_tool({"eval", fis.string(), "Food_Quality=1.45", "Service=1", "--decimals", "9"});
    // Through JSON, whose names are identifiers: the FIS name 'Check-Plus-Tip' is only in
    // the description then.
    CHECK(again.out == "Tip = 10.000003106\nCheck_Plus_Tip = 1.100000031\n");
    const RunResult exported = fuzzy_tool({"export", json.string(), "--to", "fis"});
    REQUIRE(exported.status == 0);
    CHECK(contains(exported.out, "DefuzzMethod='centroid'"));
    const RunResult piped = fuzzy_tool({"check", "-", "--format", "fis"}, exported.out);
    CHECK(piped.status == 0);
    const RunResult refused = fuzzy_tool({"convert", std::string(FUZZY_RULES_DIR) + "/track_keeping.json", fis.string()});
    CHECK(refused.status != 0);
    CHECK(contains(refused.err, "cannot write as FIS: output 'alpha' with exact Centroid: FIS cannot record a resolution"));
}

TEST_CASE("fis cli: --format fis-octave and fis-fuzzylite read a FIS file as those tools do", "[fis][cli]") {
    const std::string heart = std::string(FUZZY_FIS_TESTS_DIR) + "/octave/heart_disease_risk.fis";
    // tests/fis/reference: at LDL 105, HDL 60 the toolkit's evalfis gives 1.6666666666666667
    // (equal rule outputs merged by AggMethod='max'); MATLAB's reading, 2.0833333333333335.
    const RunResult matlab = fuzzy_tool({"eval", heart, "LDL_Level=105", "HDL_Level=60", "--decimals", "12"});
    CHECK(matlab.out == "Heart-Disease-Risk = 2.083333333333\n");
    const RunResult octave =
        fuzzy_tool({"eval", heart, "--format", "fis-octave", "LDL_Level=105", "HDL_Level=60", "--decimals", "12"});
    CHECK(octave.out == "Heart-Disease-Risk = 1.666666666667\n");
    // The merging survives conversion to JSON, which names it.
    const RunResult json = fuzzy_tool({"export", heart, "--format", "fis-octave", "--to", "json"});
    REQUIRE(json.status == 0);
    CHECK(contains(json.out, "\"merge\": \"Maximum\""));
    const RunResult unknown = fuzzy_tool({"eval", heart, "--format", "fis-matlab", "LDL_Level=105", "HDL_Level=60"});
    CHECK(unknown.status != 0);
    CHECK(contains(unknown.err, "fis-matlab not in {json,fll,fcl,fis,fis-octave,fis-fuzzylite}"));
}

#ifdef FUZZY_FLL_EXAMPLES_DIR
TEST_CASE("fis cli: a FIS file's own names work wherever a variable is named", "[fis][cli][names]") {
    // heart_disease_risk.fis names its variables 'LDL-Level', 'HDL-Level' and
    // 'Heart-Disease-Risk', which the rule language reads as LDL_Level, ...; both are accepted.
    const std::string heart = std::string(FUZZY_FIS_TESTS_DIR) + "/octave/heart_disease_risk.fis";
    const std::string expected = "Heart-Disease-Risk = 2.083333333333\n";  // as above
    CHECK(fuzzy_tool({"eval", heart, "LDL-Level=105", "HDL-Level=60", "--decimals", "12"}).out == expected);
    CHECK(fuzzy_tool({"eval", heart, "LDL_Level=105", "HDL-Level=60", "--decimals", "12"}).out == expected);
    // --data: the header may use either name, also for the output columns fuzzylite writes;
    // the table printed back uses the file's names, so it can be read again.
    const std::string table = "LDL-Level HDL-Level Heart-Disease-Risk\n105 60 1\n250 30 1\n";
    const RunResult own = fuzzy_tool({"eval", heart, "--data", "-", "--decimals", "3"}, table);
    INFO(own.err);
    REQUIRE(own.status == 0);
    CHECK(own.out == "LDL-Level HDL-Level Heart-Disease-Risk\n105.000 60.000 2.083\n250.000 30.000 10.000\n");
    const RunResult renamed =
        fuzzy_tool({"eval", heart, "--data", "-", "--decimals", "3"}, "HDL_Level LDL-Level\n60 105\n");
    CHECK(renamed.out == "LDL-Level HDL-Level Heart-Disease-Risk\n105.000 60.000 2.083\n");
    const RunResult again = fuzzy_tool({"eval", heart, "--data", "-", "--decimals", "3"}, own.out);
    CHECK(again.out == own.out);
    // Naming one input twice, by both names, is an error, as is a missing one.
    const RunResult twice = fuzzy_tool({"eval", heart, "LDL-Level=105", "LDL_Level=105", "HDL-Level=60"});
    CHECK(twice.status != 0);
    CHECK(contains(twice.err, "input 'LDL_Level' is given twice"));
    const RunResult twice_column = fuzzy_tool({"eval", heart, "--data", "-"}, "LDL-Level LDL_Level HDL-Level\n1 1 1\n");
    CHECK(contains(twice_column.err, "column 'LDL_Level' appears twice"));
    const RunResult missing = fuzzy_tool({"eval", heart, "LDL-Level=105"});
    CHECK(contains(missing.err, "missing input 'HDL-Level' (give NAME=VALUE for each of: LDL-Level, HDL-Level)"));
    const RunResult explain = fuzzy_tool({"explain", heart, "LDL-Level=105", "HDL-Level=60"});
    CHECK(contains(explain.out, "  LDL-Level = 105\n"));
    CHECK(contains(explain.out, "  Heart-Disease-Risk = 2.08333333\n"));
    // The fired rules and their contributions name the variables as the file does too.
    CHECK(contains(explain.out, "if LDL-Level is "));
    CHECK(contains(explain.out, " then Heart-Disease-Risk is "));
    CHECK(contains(explain.out, "    Heart-Disease-Risk is "));
    CHECK(!contains(explain.out, "LDL_Level"));
    // FIS -> FIS keeps the file's names; JSON has identifiers only (the FIS name is in the
    // description).
    const RunResult fis = fuzzy_tool({"export", heart, "--to", "fis"});
    CHECK(contains(fis.out, "Name='LDL-Level'"));
    CHECK(contains(fis.out, "Name='Heart-Disease-Risk'"));
    CHECK(fuzzy_tool({"eval", "-", "--format", "fis", "LDL-Level=105", "HDL-Level=60", "--decimals", "12"}, fis.out).out ==
          expected);
    // A name with a blank would not read back as one field of a table: the renamed one is
    // printed (and both are accepted).
    const std::string blank =
        "[System]\nName='n'\nType='sugeno'\nNumInputs=1\nNumOutputs=1\nNumRules=1\nDefuzzMethod='wtaver'\n"
        "[Input1]\nName='in put'\nRange=[0 1]\nNumMFs=1\nMF1='m':'trimf',[-1 0 1]\n"
        "[Output1]\nName='out=put'\nRange=[0 1]\nNumMFs=1\nMF1='c':'constant',[1]\n[Rules]\n1, 1 (1) : 1\n";
    const std::filesystem::path blank_fis = fuzzy::test::temp_path("blank", ".fis");
    fuzzy::test::write_file(blank_fis, blank);
    CHECK(fuzzy_tool({"eval", blank_fis.string(), "in put=0.5"}).out == "out_put = 1\n");
    CHECK(fuzzy_tool({"eval", blank_fis.string(), "in_put=0.5"}).out == "out_put = 1\n");
    CHECK(fuzzy_tool({"eval", blank_fis.string(), "--data", "-"}, "in_put\n0.5\n").out == "in_put out_put\n0.5 1\n");
    const RunResult json = fuzzy_tool({"export", heart, "--to", "json"});
    CHECK(contains(json.out, "\"name\": \"LDL_Level\""));
    CHECK(contains(json.out, "FIS name 'LDL-Level'"));
}

TEST_CASE("fis cli: --format fis-fuzzylite gives fuzzylite's numbers for its hybrid tipper", "[fis][cli][fuzzylite]") {
    const std::string tipper = std::string(FUZZY_FLL_EXAMPLES_DIR) + "/hybrid/tipper.fis";
    // A row of fuzzylite's hybrid/tipper.fld: service 3.548387097, food 6.129032258 give
    // mTip 13.551156560 (Centroid, 100 midpoints). Its FLL twin's tsTip is 12.748635804
    // (WeightedAverage), but fuzzylite's FIS importer gives tsTip the file's Centroid over
    // flat Constant sets: `fuzzylite -i tipper.fis -if fis` prints 15.000000000.
    const RunResult eval = fuzzy_tool({"eval", tipper, "--format", "fis-fuzzylite", "service=3.548387097",
                                       "food=6.129032258", "--decimals", "9"});
    INFO(eval.err);
    REQUIRE(eval.status == 0);
    CHECK(eval.out == "mTip = 13.551156560\ntsTip = 15.000000000\n");
    const RunResult matlab = fuzzy_tool({"eval", tipper, "service=3.5", "food=6.1"});
    CHECK(matlab.status == 2);
    CHECK(contains(matlab.err, "tipper.fis:5:6: Type='hybrid' is fuzzylite's extension of FIS"));
    // Written back in the dialect and read again: the same numbers.
    const std::string written = std::string(FUZZY_TEST_TMP_DIR) + "/tipper-fuzzylite.fis";
    const RunResult convert = fuzzy_tool({"convert", tipper, written, "--from", "fis-fuzzylite", "--to", "fis-fuzzylite"});
    INFO(convert.err);
    REQUIRE(convert.status == 0);
    const RunResult again = fuzzy_tool({"eval", written, "--format", "fis-fuzzylite", "service=3.548387097",
                                        "food=6.129032258", "--decimals", "9"});
    CHECK(again.out == eval.out);
}

#ifdef FUZZY_FUZZYLITE_PATH
TEST_CASE("fis cli: fuzzylite reads our fuzzylite-dialect FIS as it reads its own export", "[fis][cli][fuzzylite]") {
    // The six example files that need the dialect: fuzzylite's tool evaluates its own FIS
    // export and our rewrite of it (`convert --to fis-fuzzylite`) on the .fld's inputs; the
    // two tables must be identical to the last printed digit.
    const std::string root = FUZZY_FLL_EXAMPLES_DIR;
    for (const char* name : {"tsukamoto/tsukamoto", "takagi-sugeno/approximation", "mamdani/AllTerms",
                             "mamdani/octave/investment_portfolio", "takagi-sugeno/octave/sugeno_tip_calculator",
                             "hybrid/tipper", "hybrid/ObstacleAvoidance"}) {
        INFO(name);
        const std::string original = root + "/" + name + ".fis";
        const std::string fld = root + "/" + name + ".fld";
        const std::string stem = std::string(FUZZY_TEST_TMP_DIR) + "/oracle-" + std::filesystem::path(name).filename().string();
        const RunResult convert = fuzzy_tool({"convert", original, stem + ".fis", "--from", "fis-fuzzylite", "--to", "fis-fuzzylite"});
        INFO(convert.err);
        REQUIRE(convert.status == 0);
        std::vector<std::string> tables;
        for (const std::string& fis : {original, stem + ".fis"}) {
            const std::string out = stem + (fis == original ? ".theirs.fld" : ".ours.fld");
            const RunResult run = fuzzy::test::run(
                FUZZY_FUZZYLITE_PATH, {"-i", fis, "-if", "fis", "-of", "fld", "-d", fld, "-o", out, "-decimals", "9"});
            INFO(run.err);
            REQUIRE(run.status == 0);
            tables.push_back(fuzzy::test::read_file(out));
        }
        CHECK(tables[0].size() > 1000);
        CHECK(tables[0] == tables[1]);
    }
}
#endif
#endif
