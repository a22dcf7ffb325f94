// The gallery of `mvff paper` (marine::write_paper): index.html links every run's trajectory
// and headings plots, and every file it links exists and is a well-formed SVG.

#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "marine/paper.hpp"
#include "xml.hpp"

namespace {

std::string slurp(const std::filesystem::path& path) {
    std::ifstream file(path, std::ios::binary);
    std::ostringstream text;
    text << file.rdbuf();
    return text.str();
}

// Every href="..." and src="..." target, in order of appearance.
std::vector<std::string> links_of(const std::string& html) {
    static const std::regex link(R"re((?:href|src)="([^"]+)")re");
    std::vector<std::string> targets;
    for (auto it = std::sregex_iterator(html.begin(), html.end(), link); it != std::sregex_iterator(); ++it) {
        targets.push_back((*it)[1].str());
    }
    return targets;
}

bool has(const std::string& html, const std::string& fragment) { return html.find(fragment) != std::string::npos; }

}  // namespace

TEST_CASE("the paper gallery links headings and trajectory plots of every run, and they exist",
          "[marine][paper][plot]") {
    namespace fs = std::filesystem;
    marine::PaperOptions options;
    options.scenario_dir = MARINE_TEST_SCENARIO_DIR;
    const marine::PaperReport report = marine::run_paper(options);
    const fs::path dir = fs::path(MARINE_TEST_TMP_DIR) / ("gallery_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    marine::write_paper(report, dir);
    const std::string index = slurp(dir / "index.html");
    REQUIRE_FALSE(index.empty());

    // The runs, from the scenario folder rather than from the paper code: A for S = 0 ... 10,
    // and every B and C file, each also with the paper-faithful base.
    std::set<std::string> cases;
    for (const auto& entry : fs::directory_iterator(MARINE_TEST_SCENARIO_DIR)) {
        const std::string stem = entry.path().stem().string();
        if (entry.path().extension() == ".json" && stem.rfind("A-", 0) != 0) cases.insert(stem);
    }
    REQUIRE(cases.size() == 9);  // B, C1 ... C8
    std::vector<std::string> runs;
    for (int s = 0; s <= 10; ++s) runs.push_back("A-track-keeping-S" + std::to_string(s));
    for (const std::string& c : cases) {
        runs.push_back(c);
        runs.push_back(c + "-paper-base");
    }

    for (const std::string& run : runs) {
        INFO(run);
        // The results table links both plots of every run.
        CHECK(has(index, "href=\"" + run + "/trajectory.svg\""));
        CHECK(has(index, "href=\"" + run + "/headings.svg\""));
    }
    for (const std::string& c : cases) {
        INFO(c);
        // Each B and C case shows both pictures inline.
        CHECK(has(index, "<img src=\"" + c + "/trajectory.svg\""));
        CHECK(has(index, "<img src=\"" + c + "/headings.svg\""));
    }

    const std::vector<std::string> links = links_of(index);
    CHECK(links.size() >= 2 * runs.size() + 2 * cases.size());
    for (const std::string& link : std::set<std::string>(links.begin(), links.end())) {
        INFO(link);
        REQUIRE(fs::is_regular_file(dir / link));
        if (fs::path(link).extension() == ".svg") {
            std::unique_ptr<fuzzy::test::XmlElement> root;
            REQUIRE_NOTHROW(root = fuzzy::test::parse_xml(slurp(dir / link)));
            CHECK(root->tag == "svg");
        }
    }
    fs::remove_all(dir);
}
