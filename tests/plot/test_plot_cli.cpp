// `fuzzy plot` and `fuzzy explain --svg`, run as a subprocess.

#include <catch2/catch.hpp>

#include <filesystem>
#include <set>
#include <string>

#include "plot_test_support.hpp"

using fuzzy::test::parse_svg;
using fuzzy::test::read_file;
using fuzzy::test::run;
using fuzzy::test::temp_path;

namespace {

const std::string kTool = FUZZY_CLI_PATH;
const std::string kRules = FUZZY_RULES_DIR;

std::set<std::string> files_in(const std::filesystem::path& dir) {
    std::set<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) names.insert(entry.path().filename().string());
    return names;
}

}  // namespace

TEST_CASE("fuzzy plot writes one SVG per variable and per surface, and an index", "[plot][cli]") {
    const std::filesystem::path dir = temp_path("plot_ca", "");
    const auto result = run(kTool, {"plot", kRules + "/collision_avoidance_paper.json", "--out", dir.string(),
                                    "--at", "d_obs=1", "--grid", "9"});
    INFO(result.err);
    REQUIRE(result.status == 0);
    CHECK(result.out.empty());
    CHECK(result.err.empty());
    const std::set<std::string> expected = {
        "index.html", "input_d_obs.svg", "input_v_rel.svg", "input_theta.svg", "input_phi.svg",
        "output_psi_ca.svg", "surface_psi_ca__d_obs__v_rel.svg", "surface_psi_ca__d_obs__theta.svg",
        "surface_psi_ca__d_obs__phi.svg", "surface_psi_ca__v_rel__theta.svg", "surface_psi_ca__v_rel__phi.svg",
        "surface_psi_ca__theta__phi.svg"};
    REQUIRE(files_in(dir) == expected);
    const std::string index = read_file(dir / "index.html");
    for (const std::string& name : expected) {
        if (name == "index.html") continue;
        CHECK(index.find("src=\"" + name + "\"") != std::string::npos);
        parse_svg(read_file(dir / name));
    }
    // --grid and --at reach the surfaces.
    const auto surface = parse_svg(read_file(dir / "surface_psi_ca__theta__phi.svg"));
    CHECK(surface->all("rect", "cell").size() == 81);
    const auto held = surface->all("text", "fixed-inputs");
    REQUIRE(held.size() == 1);
    CHECK(held[0]->text == "d_obs = 1, v_rel = 0.3");
    std::filesystem::remove_all(dir);
}

TEST_CASE("fuzzy plot reports bad arguments in one line with status 2 and writes nothing", "[plot][cli][errors]") {
    const std::filesystem::path dir = temp_path("plot_bad", "");
    const std::string rules = kRules + "/track_keeping.json";
    struct Case {
        std::vector<std::string> args;
        std::string message;
    };
    const std::vector<Case> cases = {
        {{"plot", rules, "--out", dir.string(), "--at", "speed=3"}, "fuzzy: --at: unknown input 'speed' (inputs: d)\n"},
        {{"plot", rules, "--out", dir.string(), "--at", "d=x"},
         "fuzzy: --at: malformed value 'x' for input 'd' (expected a finite number)\n"},
        {{"plot", rules, "--out", dir.string(), "--at", "d"}, "fuzzy: --at: expected NAME=VALUE, got 'd'\n"},
    };
    for (const Case& c : cases) {
        const auto result = run(kTool, c.args);
        CHECK(result.status == 2);
        CHECK(result.err == c.message);
        CHECK(result.out.empty());
        CHECK_FALSE(std::filesystem::exists(dir));
    }
    const auto missing = run(kTool, {"plot", rules});
    CHECK(missing.status == 2);
    CHECK(missing.err.rfind("fuzzy: --out is required", 0) == 0);
    // --out naming a file, not a folder.
    const std::filesystem::path file = temp_path("plot_file", ".txt");
    fuzzy::test::write_file(file, "x");
    const auto not_dir = run(kTool, {"plot", rules, "--out", file.string()});
    CHECK(not_dir.status == 2);
    CHECK(not_dir.err.rfind("fuzzy: cannot create directory '" + file.string() + "'", 0) == 0);
    std::filesystem::remove(file);
}

TEST_CASE("fuzzy explain --svg writes the rule viewer beside the usual text", "[plot][cli][explain]") {
    const std::filesystem::path svg = temp_path("explain", ".svg");
    const std::string rules = kRules + "/track_keeping.json";
    const auto with = run(kTool, {"explain", rules, "d=1", "--svg", svg.string()});
    const auto without = run(kTool, {"explain", rules, "d=1"});
    REQUIRE(with.status == 0);
    CHECK(with.out == without.out);
    const auto root = parse_svg(read_file(svg));
    CHECK(root->all("line", "crisp").size() == 2);
    std::filesystem::remove(svg);

    const auto bad = run(kTool, {"explain", rules, "d=1", "--svg", "/nonexistent-dir/x.svg"});
    CHECK(bad.status == 2);
    CHECK(bad.out.empty());
    CHECK(bad.err == "fuzzy: cannot write '/nonexistent-dir/x.svg': No such file or directory\n");
}
