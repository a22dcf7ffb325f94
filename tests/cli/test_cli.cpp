// The `fuzzy` tool, run as a subprocess exactly as a user would run it.

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace {

using fuzzy::test::fields_of;
using fuzzy::test::lines_of;
using fuzzy::test::RunResult;

const std::string kTrack = std::string(FUZZY_RULES_DIR) + "/track_keeping.json";
const std::string kCollision = std::string(FUZZY_RULES_DIR) + "/collision_avoidance_paper.json";

RunResult fuzzy_tool(const std::vector<std::string>& args, const std::string& stdin_text = "") {
    return fuzzy::test::run(FUZZY_CLI_PATH, args, stdin_text);
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

/// "name = value" lines into a number per name.
double value_of(const std::string& out, const std::string& name) {
    for (const std::string& line : lines_of(out)) {
        const std::string prefix = name + " = ";
        if (line.rfind(prefix, 0) == 0) return std::stod(line.substr(prefix.size()));
    }
    FAIL("no line '" << name << " = ...' in:\n" << out);
    return 0.0;
}

/// A usage or input error: status 2, nothing on stdout, exactly one stderr line.
void require_usage_error(const RunResult& result, const std::string& message) {
    INFO("stderr: " << result.err);
    CHECK(result.status == 2);
    CHECK(result.out.empty());
    REQUIRE(lines_of(result.err).size() == 1);
    CHECK(result.err.rfind("fuzzy: ", 0) == 0);
    CHECK(contains(result.err, message));
}

// Sampling error of a centroid with resolution 1000 on [0, 1]: the midpoint sums of these
// triangles differ from the exact centroids by about 3e-7 (computed separately).
constexpr double kCentroidSampling = 1e-5;

}  // namespace

TEST_CASE("cli: check prints the engine summary", "[cli][check]") {
    const RunResult result = fuzzy_tool({"check", kTrack});
    INFO(result.err);
    REQUIRE(result.status == 0);
    CHECK(result.err.empty());
    const std::string& out = result.out;
    CHECK(contains(out, "engine: track_keeping\n"));
    CHECK(contains(out, "type: Mamdani\n"));
    CHECK(contains(out, "inputs: 1\n"));
    CHECK(contains(out, "  d [0, 5] nm, lock-range, 3 terms\n"));
    CHECK(contains(out, "    Near: Ramp 2.5 0\n"));
    CHECK(contains(out, "    Middle: Triangle 0 2.5 5\n"));
    CHECK(contains(out, "    Far: Ramp 2.5 5\n"));
    CHECK(contains(out, "outputs: 2\n"));
    CHECK(contains(out, "  alpha [0, 1], aggregation Maximum, defuzzifier Centroid (exact), default nan, 3 terms\n"));
    CHECK(contains(out, "    B: Triangle 0.5 1 1\n"));
    CHECK(contains(out, "  eq6: 3 rules, conjunction Minimum, disjunction Maximum, implication Minimum\n"));
    CHECK(contains(out, "batch: vector, piecewise-linear Mamdani\n"));
    CHECK(contains(out, "ok: 1 inputs, 2 outputs, 3 rules\n"));
}

TEST_CASE("cli: check says which terms exact integration samples", "[cli][check][exact]") {
    // The 27-rule Gaussian base integrates exactly (a Function term would be named as sampled).
    const RunResult gaussian = fuzzy_tool({"check", std::string(FUZZY_RULES_DIR) + "/../bench/gaussian_mamdani_27.json"});
    INFO(gaussian.err);
    REQUIRE(gaussian.status == 0);
    CHECK(contains(gaussian.out, "defuzzifier Centroid (exact), default nan, 5 terms\n"));
}

TEST_CASE("cli: check summarises the Takagi-Sugeno table base", "[cli][check]") {
    const RunResult result = fuzzy_tool({"check", kCollision});
    INFO(result.err);
    REQUIRE(result.status == 0);
    CHECK(contains(result.out, "type: Takagi-Sugeno\n"));
    CHECK(contains(result.out, "  theta [-180, 180] deg, lock-range, 7 terms\n"));
    CHECK(contains(result.out, "  psi_ca [-90, 90] deg, defuzzifier WeightedAverage, default 0"));
    CHECK(contains(result.out, "  table1: 210 rules, conjunction Minimum"));
    CHECK(contains(result.out, "batch: vector, Sugeno grid\n"));
    CHECK(contains(result.out, "ok: 4 inputs, 1 outputs, 210 rules\n"));
}

TEST_CASE("cli: eval by name matches hand-computed values", "[cli][eval]") {
    SECTION("d = 0: only Near fires, alpha = centroid of B, beta = centroid of S") {
        const RunResult result = fuzzy_tool({"eval", kTrack, "d=0"});
        INFO(result.err);
        REQUIRE(result.status == 0);
        CHECK(lines_of(result.out).size() == 2);
        CHECK(value_of(result.out, "alpha") == Approx((0.5 + 1.0 + 1.0) / 3.0).margin(kCentroidSampling));
        CHECK(value_of(result.out, "beta") == Approx(1.0 / 6.0).margin(kCentroidSampling));
    }
    SECTION("d = 2.5: only Middle fires, both outputs are the centroid of M") {
        const RunResult result = fuzzy_tool({"eval", kTrack, "d=2.5"});
        REQUIRE(result.status == 0);
        CHECK(value_of(result.out, "alpha") == Approx(0.5).margin(kCentroidSampling));
        CHECK(value_of(result.out, "beta") == Approx(0.5).margin(kCentroidSampling));
    }
    SECTION("d beyond the locked range is clamped to 5: only Far fires") {
        const RunResult result = fuzzy_tool({"eval", kTrack, "d=+7"});
        REQUIRE(result.status == 0);
        CHECK(value_of(result.out, "alpha") == Approx(0.5).margin(kCentroidSampling));
        CHECK(value_of(result.out, "beta") == Approx(5.0 / 6.0).margin(kCentroidSampling));
    }
    SECTION("Sugeno: one rule fires fully and gives its table cell") {
        // Near, v_rel S, theta F, phi F: row 3 (Near, phi F), column 4 (S, theta F) = -22.5.
        RunResult result = fuzzy_tool({"eval", kCollision, "d_obs=0", "v_rel=0", "theta=0", "phi=0"});
        INFO(result.err);
        REQUIRE(result.status == 0);
        CHECK(result.out == "psi_ca = -22.5\n");
        // The paper's own example: Near, S, theta LF, phi LB is -22.5 (row 1, column 3);
        // the order of the arguments does not matter.
        result = fuzzy_tool({"eval", kCollision, "phi=180", "theta=30", "v_rel=0", "d_obs=0"});
        REQUIRE(result.status == 0);
        CHECK(result.out == "psi_ca = -22.5\n");
    }
    SECTION("--decimals prints fixed-point") {
        const RunResult result = fuzzy_tool({"eval", kTrack, "d=2.5", "--decimals", "3"});
        REQUIRE(result.status == 0);
        CHECK(result.out == "alpha = 0.500\nbeta = 0.500\n");
    }
}

TEST_CASE("cli: eval --data reads an FLD table from stdin and round-trips", "[cli][eval][data]") {
    const std::string table = "# cross-track distances\n"
                              "\n"
                              "d\n"
                              "0\n"
                              "   2.5\t\n"
                              "# a comment between rows\n"
                              "5\n";
    const RunResult first = fuzzy_tool({"eval", kTrack, "--data", "-"}, table);
    INFO(first.err);
    REQUIRE(first.status == 0);
    CHECK(first.err.empty());
    const std::vector<std::string> lines = lines_of(first.out);
    REQUIRE(lines.size() == 4);
    CHECK(lines[0] == "d alpha beta");
    const double expected[3][3] = {{0.0, 2.5 / 3.0, 1.0 / 6.0}, {2.5, 0.5, 0.5}, {5.0, 0.5, 5.0 / 6.0}};
    for (int row = 0; row < 3; ++row) {
        const std::vector<std::string> fields = fields_of(lines[row + 1]);
        REQUIRE(fields.size() == 3);
        for (int column = 0; column < 3; ++column) {
            CHECK(std::stod(fields[column]) == Approx(expected[row][column]).margin(kCentroidSampling));
        }
    }

    // The output is itself a valid table: its output columns are ignored on the way back in,
    // so feeding it back gives the same text.
    const RunResult second = fuzzy_tool({"eval", kTrack, "--data", "-"}, first.out);
    REQUIRE(second.status == 0);
    CHECK(second.out == first.out);
}

TEST_CASE("cli: eval --data maps header columns by name", "[cli][eval][data]") {
    const std::filesystem::path path = fuzzy::test::temp_path("columns", ".fld");
    fuzzy::test::write_file(path, "psi_ca theta phi v_rel d_obs\n"
                                  "99 0 0 0 0\n"
                                  "99 30 180 0 0\n");
    const RunResult result = fuzzy_tool({"eval", kCollision, "--data", path.string()});
    std::filesystem::remove(path);
    INFO(result.err);
    REQUIRE(result.status == 0);
    CHECK(result.out == "d_obs v_rel theta phi psi_ca\n"
                        "0 0 0 0 -22.5\n"
                        "0 0 30 180 -22.5\n");
}

TEST_CASE("cli: explain lists the fired rules", "[cli][explain]") {
    SECTION("Mamdani, one rule") {
        const RunResult result = fuzzy_tool({"explain", kTrack, "d=0"});
        INFO(result.err);
        REQUIRE(result.status == 0);
        const std::string& out = result.out;
        CHECK(contains(out, "inputs:\n  d = 0\n"));
        CHECK(contains(out, "fired rules: 1 of 3\n"));
        CHECK(contains(out, "  eq6 rule 1: if d is Near then alpha is B and beta is S\n"));
        CHECK(contains(out, "    activation 1\n"));
        // Exactly 5/6 and 1/6: the output integrates exactly, and so does the explanation.
        CHECK(contains(out, "    alpha is B: value 0.833333333, share 1\n"));
        CHECK(contains(out, "    beta is S: value 0.166666667, share 1\n"));
        CHECK(contains(out, "outputs:\n  alpha = 0.833333"));
        CHECK_FALSE(contains(out, "rule 2:"));
    }
    SECTION("Mamdani, two rules, and the clamped input is reported") {
        const RunResult result = fuzzy_tool({"explain", kTrack, "d=1.25"});
        REQUIRE(result.status == 0);
        CHECK(contains(result.out, "fired rules: 2 of 3\n"));
        CHECK(contains(result.out, "  eq6 rule 1: if d is Near then alpha is B and beta is S\n    activation 0.5\n"));
        CHECK(contains(result.out, "  eq6 rule 2: if d is Middle then alpha is M and beta is M\n    activation 0.5\n"));

        const RunResult clamped = fuzzy_tool({"explain", kTrack, "d=9"});
        REQUIRE(clamped.status == 0);
        CHECK(contains(clamped.out, "  d = 9 (used as 5)\n"));
        CHECK(contains(clamped.out, "  eq6 rule 3: if d is Far then alpha is M and beta is B\n"));
    }
    SECTION("Sugeno: the shares add up to the output") {
        const RunResult result =
            fuzzy_tool({"explain", kCollision, "d_obs=0", "v_rel=0", "theta=15", "phi=0"});
        INFO(result.err);
        REQUIRE(result.status == 0);
        // theta = 15 is half F, half LF: two rules fire at 0.5.
        CHECK(contains(result.out, "fired rules: 2 of 210\n"));
        CHECK(contains(result.out, "    activation 0.5\n"));
        CHECK(contains(result.out, "    psi_ca is "));
        CHECK(contains(result.out, "outputs:\n  psi_ca = "));
    }
}

TEST_CASE("cli: export writes FLL and JSON", "[cli][export]") {
    SECTION("FLL to stdout") {
        const RunResult result = fuzzy_tool({"export", kTrack, "--to", "fll"});
        INFO(result.err);
        REQUIRE(result.status == 0);
        std::vector<std::string> lines = lines_of(result.out);
        // After the comment saying the engine has the library's own semantics.
        while (!lines.empty() && lines.front().rfind('#', 0) == 0) lines.erase(lines.begin());
        REQUIRE_FALSE(lines.empty());
        CHECK(lines.front() == "Engine: track_keeping");
        CHECK(contains(result.out, "InputVariable: d\n"));
        CHECK(contains(result.out, "  term: Near Ramp 2.5 0\n"));
        CHECK(contains(result.out, "  defuzzifier: Centroid 1000\n"));
        CHECK(contains(result.out, "  rule: if d is Near then alpha is B and beta is S\n"));
        // FLL is the default format.
        CHECK(fuzzy_tool({"export", kTrack}).out == result.out);
    }
    SECTION("FLL to a file, nothing on stdout") {
        const std::filesystem::path path = fuzzy::test::temp_path("export", ".fll");
        const RunResult result = fuzzy_tool({"export", kCollision, "--to", "fll", "-o", path.string()});
        INFO(result.err);
        REQUIRE(result.status == 0);
        CHECK(result.out.empty());
        const std::string fll = fuzzy::test::read_file(path);
        std::filesystem::remove(path);
        CHECK(fll.rfind("# This engine was written with the library's own semantics", 0) == 0);
        CHECK(contains(fll, "\nEngine: collision_avoidance_paper\n"));
        CHECK(contains(fll, "  defuzzifier: WeightedAverage TakagiSugeno\n"));
        CHECK(contains(fll, "  implication: none\n"));
    }
    SECTION("JSON that loads again to the same engine") {
        const std::filesystem::path path = fuzzy::test::temp_path("export", ".json");
        const RunResult result = fuzzy_tool({"export", kCollision, "--to", "json", "-o", path.string()});
        INFO(result.err);
        REQUIRE(result.status == 0);
        const RunResult again = fuzzy_tool({"eval", path.string(), "d_obs=0", "v_rel=0", "theta=30", "phi=180"});
        std::filesystem::remove(path);
        INFO(again.err);
        REQUIRE(again.status == 0);
        CHECK(again.out == "psi_ca = -22.5\n");
    }
}

TEST_CASE("cli: --help exits 0", "[cli][usage]") {
    RunResult result = fuzzy_tool({"--help"});
    CHECK(result.status == 0);
    CHECK(contains(result.out, "check"));
    CHECK(contains(result.out, "export"));
    result = fuzzy_tool({"eval", "--help"});
    CHECK(result.status == 0);
    CHECK(contains(result.out, "--data"));
}

TEST_CASE("cli: every error exits 2 with one line on stderr", "[cli][errors]") {
    SECTION("input values") {
        require_usage_error(fuzzy_tool({"eval", kTrack, "d=0", "q=1"}), "fuzzy: unknown input 'q' (inputs: d)");
        require_usage_error(fuzzy_tool({"eval", kTrack, "d=abc"}),
                            "fuzzy: malformed value 'abc' for input 'd' (expected a number)");
        require_usage_error(fuzzy_tool({"eval", kTrack, "d="}), "fuzzy: malformed value '' for input 'd'");
        require_usage_error(fuzzy_tool({"eval", kTrack, "d"}), "fuzzy: expected NAME=VALUE, got 'd'");
        require_usage_error(fuzzy_tool({"eval", kTrack, "d=1", "d=2"}), "fuzzy: input 'd' is given twice");
        require_usage_error(fuzzy_tool({"eval", kTrack}), "fuzzy: missing input 'd'");
        require_usage_error(fuzzy_tool({"eval", kCollision, "d_obs=1", "theta=0", "phi=0"}),
                            "fuzzy: missing input 'v_rel' (give NAME=VALUE for each of: d_obs, v_rel, theta, phi)");
        require_usage_error(fuzzy_tool({"explain", kTrack, "x=1"}), "fuzzy: unknown input 'x'");
        require_usage_error(fuzzy_tool({"eval", kTrack, "d=1", "--data", "-"}, "d\n1\n"),
                            "fuzzy: give either NAME=VALUE inputs or --data, not both");
    }
    SECTION("data tables, with the line number") {
        require_usage_error(fuzzy_tool({"eval", kTrack, "--data", "-"}, "d\n0\n# c\nx\n"),
                            "fuzzy: <stdin>:4: malformed data row: 'x' is not a number (column 1)");
        require_usage_error(fuzzy_tool({"eval", kTrack, "--data", "-"}, "d\n0 1\n"),
                            "fuzzy: <stdin>:2: malformed data row: expected 1 values, got 2");
        require_usage_error(fuzzy_tool({"eval", kTrack, "--data", "-"}, "\nalpha\n0.5\n"),
                            "fuzzy: <stdin>:2: header lacks input 'd'");
        require_usage_error(fuzzy_tool({"eval", kTrack, "--data", "-"}, "d speed\n1 2\n"),
                            "fuzzy: <stdin>:1: header names unknown column 'speed' (inputs: d)");
        require_usage_error(fuzzy_tool({"eval", kTrack, "--data", "-"}, "d d\n1 2\n"),
                            "fuzzy: <stdin>:1: column 'd' appears twice");
        require_usage_error(fuzzy_tool({"eval", kTrack, "--data", "-"}, "# only a comment\n"),
                            "fuzzy: <stdin>: no header line");
        require_usage_error(fuzzy_tool({"eval", kTrack, "--data", "/nonexistent/rows.fld"}),
                            "fuzzy: cannot read '/nonexistent/rows.fld': No such file or directory");
    }
    SECTION("rule files") {
        require_usage_error(fuzzy_tool({"check", "/nonexistent/engine.json"}),
                            "fuzzy: cannot read '/nonexistent/engine.json': No such file or directory");
        require_usage_error(fuzzy_tool({"check", FUZZY_RULES_DIR}), "fuzzy: cannot read '" FUZZY_RULES_DIR "'");

        const std::filesystem::path broken = fuzzy::test::temp_path("broken", ".json");
        fuzzy::test::write_file(broken, "{\n  \"name\": \"x\",\n  \"inputs\": [\n");
        require_usage_error(fuzzy_tool({"check", broken.string()}), std::string("fuzzy: ").append(broken.string()).append(":"));
        require_usage_error(fuzzy_tool({"export", broken.string()}), std::string("fuzzy: ").append(broken.string()).append(":"));
        std::filesystem::remove(broken);

        // A semantic error: the message comes from the library and names the file.
        std::string text = fuzzy::test::read_file(kTrack);
        const std::string rule = "if d is Near then alpha is B";
        text.replace(text.find(rule), rule.size(), "if d is Nowhere then alpha is B");
        const std::filesystem::path bad_rule = fuzzy::test::temp_path("bad_rule", ".json");
        fuzzy::test::write_file(bad_rule, text);
        const RunResult result = fuzzy_tool({"eval", bad_rule.string(), "d=1"});
        std::filesystem::remove(bad_rule);
        require_usage_error(result, std::string("fuzzy: ").append(bad_rule.string()).append(":"));
        CHECK(contains(result.err, "Nowhere"));
    }
    SECTION("output files") {
        require_usage_error(fuzzy_tool({"export", kTrack, "-o", "/nonexistent/dir/x.fll"}),
                            "fuzzy: cannot write '/nonexistent/dir/x.fll': No such file or directory");
    }
    SECTION("command-line usage, mapped from CLI11's own exit codes") {
        require_usage_error(fuzzy_tool({}), "fuzzy: A subcommand is required");
        require_usage_error(fuzzy_tool({"frobnicate"}), "fuzzy: ");
        require_usage_error(fuzzy_tool({"eval"}), "fuzzy: engine is required");
        require_usage_error(fuzzy_tool({"eval", kTrack, "d=1", "--bogus"}), "--bogus");
        require_usage_error(fuzzy_tool({"export", kTrack, "--to", "xml"}), "xml");
        require_usage_error(fuzzy_tool({"eval", kTrack, "d=1", "--decimals", "many"}), "many");
    }
}
