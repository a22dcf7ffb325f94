// The `fuzzy` tool on FCL files: format by extension or --format, and `fuzzy convert` to and
// from FCL.

#include <catch2/catch.hpp>

#ifdef FUZZY_CLI_PATH

#include <filesystem>
#include <string>
#include <vector>

#include "../cli/test_support.hpp"

namespace {

using fuzzy::test::RunResult;

RunResult fuzzy_tool(const std::vector<std::string>& args, const std::string& stdin_text = "") {
    return fuzzy::test::run(FUZZY_CLI_PATH, args, stdin_text);
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

const std::string kFcl = R"(FUNCTION_BLOCK dimmer
VAR_INPUT Ambient : REAL; END_VAR
VAR_OUTPUT Power : REAL; END_VAR
FUZZIFY Ambient
  RANGE := (0 .. 1);
  TERM DARK := Triangle 0 0.25 0.5;
  TERM BRIGHT := Triangle 0.5 0.75 1;
END_FUZZIFY
DEFUZZIFY Power
  RANGE := (0 .. 1);
  TERM LOW := 0.25;
  TERM HIGH := 0.75;
  METHOD : COGS;
END_DEFUZZIFY
RULEBLOCK
  RULE 1 : IF Ambient IS DARK THEN Power IS HIGH;
  RULE 2 : IF Ambient IS BRIGHT THEN Power IS LOW;
END_RULEBLOCK
END_FUNCTION_BLOCK
)";

}  // namespace

TEST_CASE("fcl cli: check, eval and convert read and write .fcl files", "[fcl][cli]") {
    const std::filesystem::path fcl = fuzzy::test::temp_path("dimmer", ".fcl");
    fuzzy::test::write_file(fcl, kFcl);
    const RunResult check = fuzzy_tool({"check", fcl.string()});
    INFO(check.err);
    REQUIRE(check.status == 0);
    CHECK(contains(check.out, "ok: 1 inputs, 1 outputs, 2 rules"));
    // DARK(0.25) = 1, so Power = HIGH = 0.75.
    const RunResult eval = fuzzy_tool({"eval", fcl.string(), "Ambient=0.25"});
    REQUIRE(eval.status == 0);
    CHECK(eval.out == "Power = 0.75\n");
    // stdin has no extension: --format says what it is.
    const RunResult piped = fuzzy_tool({"eval", "--format", "fcl", "-", "Ambient=0.75"}, kFcl);
    REQUIRE(piped.status == 0);
    CHECK(piped.out == "Power = 0.25\n");

    const std::filesystem::path json = fuzzy::test::temp_path("dimmer", ".json");
    const std::filesystem::path back = fuzzy::test::temp_path("dimmer_back", ".fcl");
    REQUIRE(fuzzy_tool({"convert", fcl.string(), json.string()}).status == 0);
    const RunResult to_fcl = fuzzy_tool({"convert", json.string(), back.string()});
    INFO(to_fcl.err);
    REQUIRE(to_fcl.status == 0);
    const RunResult again = fuzzy_tool({"eval", back.string(), "Ambient=0.25"});
    CHECK(again.out == "Power = 0.75\n");
    const RunResult stdout_fcl = fuzzy_tool({"convert", json.string(), "-", "--to", "fcl"});
    REQUIRE(stdout_fcl.status == 0);
    CHECK(contains(stdout_fcl.out, "  METHOD : COGS;\n"));
    CHECK(contains(stdout_fcl.out, "  RULE 1 : if Ambient is DARK then Power is HIGH;\n"));
}

TEST_CASE("fcl cli: errors name the file and line:column", "[fcl][cli]") {
    const std::filesystem::path fcl = fuzzy::test::temp_path("broken", ".fcl");
    std::string text = kFcl;
    text.replace(text.find("METHOD : COGS"), 13, "METHOD : XYZ");
    fuzzy::test::write_file(fcl, text);
    const RunResult check = fuzzy_tool({"check", fcl.string()});
    CHECK(check.status != 0);
    CHECK(contains(check.err, fcl.string() + ":13:12: unknown defuzzification METHOD 'XYZ'"));
}

#endif
