// headings.svg: psi_tk, psi_ca, psi_d and the rudder over time, for every run.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "marine/angles.hpp"
#include "marine/output.hpp"
#include "marine/svg_plot.hpp"
#include "xml.hpp"

using namespace marine;

namespace {

std::vector<std::pair<double, double>> points_of(const fuzzy::test::XmlElement& polyline) {
    std::vector<std::pair<double, double>> out;
    std::istringstream in(polyline.attribute("points"));
    std::string pair;
    while (in >> pair) {
        const std::size_t comma = pair.find(',');
        out.emplace_back(std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1)));
    }
    return out;
}

}  // namespace

TEST_CASE("the time-series plot has the four series, axis labels and the avoidance shading", "[marine][plot]") {
    const Scenario sc = load_scenario(std::string(MARINE_TEST_SCENARIO_DIR) + "/C1-head-on.json");
    const SimulationResult r = simulate(sc);
    const std::string svg = render_time_series_svg(r);
    std::unique_ptr<fuzzy::test::XmlElement> root;
    REQUIRE_NOTHROW(root = fuzzy::test::parse_xml(svg));
    REQUIRE(root->tag == "svg");

    for (const char* name : {"psi_tk", "psi_ca", "psi_d", "rudder"}) {
        INFO(name);
        const auto series = root->all("polyline", name);
        REQUIRE(series.size() == 1);
        CHECK(series[0]->has_class("series"));
        // One vertex per recorded sample, left to right in time.
        const auto points = points_of(*series[0]);
        CHECK(points.size() == r.samples.size());
        for (std::size_t i = 1; i < points.size(); ++i) CHECK(points[i].first >= points[i - 1].first);
    }
    std::vector<std::string> labels;
    for (const auto* t : root->all("text", "axis-label")) labels.push_back(t->text);
    CHECK(std::find(labels.begin(), labels.end(), "time (min)") != labels.end());
    CHECK(std::find(labels.begin(), labels.end(), "angle (deg)") != labels.end());
    CHECK(std::find(labels.begin(), labels.end(), "rudder (deg)") != labels.end());
    // C1 avoids from the start, so at least one shaded interval begins at the left edge.
    const auto shading = root->all("rect", "avoiding");
    REQUIRE(!shading.empty());
    CHECK(std::stod(shading[0]->attribute("x")) == Approx(70.0));

    // psi_ca is zero before and after the manoeuvre and not during it: its polyline leaves
    // the zero line and comes back (same pixel row as a zero sample).
    const auto ca = points_of(*root->all("polyline", "psi_ca")[0]);
    double max_dev = 0.0;
    for (const auto& p : ca) max_dev = std::max(max_dev, std::abs(p.second - ca.back().second));
    CHECK(std::abs(r.samples.back().psi_ca_rad) < 1e-9);
    CHECK(max_dev > 10.0);  // pixels
}

TEST_CASE("write_run writes headings.svg beside the trajectory", "[marine][plot][output]") {
    const Scenario sc = load_scenario(std::string(MARINE_TEST_SCENARIO_DIR) + "/B-static-obstacle.json");
    const SimulationResult r = simulate(sc);
    const auto dir = std::filesystem::temp_directory_path() / "marine_headings_test";
    std::filesystem::remove_all(dir);
    write_run(r, dir);
    CHECK(std::filesystem::exists(dir / "trajectory.svg"));
    REQUIRE(std::filesystem::exists(dir / "headings.svg"));
    std::stringstream text;
    text << std::ifstream(dir / "headings.svg").rdbuf();
    CHECK_NOTHROW(fuzzy::test::parse_xml(text.str()));
    std::filesystem::remove_all(dir);
}
