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
    CHECK(eval.out == "Tip = 10.000003106\nCheck_Plus_Tip = 1.100000031\n");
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
