// The SVG plots of the library: well formed, one path per term, labelled axes, markers where
// the plot's own axis mapping puts the values, one cell per grid point.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "fuzzy/error.hpp"
#include "fuzzy/io/json_loader.hpp"
#include "fuzzy/plot/svg.hpp"
#include "plot_test_support.hpp"

using fuzzy::test::parse_svg;
using fuzzy::test::rule_file;
using fuzzy::test::XmlElement;

namespace {

std::vector<std::string> texts(const XmlElement& root, const std::string& cls) {
    std::vector<std::string> result;
    for (const XmlElement* e : root.all("text", cls)) result.push_back(e->text);
    return result;
}

bool contains(const std::vector<std::string>& list, const std::string& item) {
    return std::find(list.begin(), list.end(), item) != list.end();
}

const char* const kEscapes = R"({
  "name": "a<b & \"c\"",
  "inputs": [{"name": "x", "unit": "m<s>", "range": [0, 1],
              "terms": [{"name": "Low", "type": "Triangle", "parameters": [0, 0, 1]},
                        {"name": "Bump", "type": "Gaussian", "parameters": [0.5, 0.1]}]}],
  "outputs": [{"name": "y", "range": [0, 10], "defuzzifier": "WeightedAverage",
               "terms": [{"name": "k", "type": "Constant", "parameters": [3]},
                         {"name": "far", "type": "Constant", "parameters": [12]}]}],
  "rule_blocks": [{"rules": ["if x is Low then y is k", "if x is Bump then y is far"]}]
})";

}  // namespace

TEST_CASE("a variable plot has one path per term, a legend and labelled axes", "[plot][variable]") {
    const fuzzy::Engine engine = rule_file("track_keeping.json");
    const auto root = parse_svg(fuzzy::plot::plot_variable(engine, "d"));
    const auto paths = root->all("path", "term");
    REQUIRE(paths.size() == 3);
    CHECK(paths[0]->attribute("data-term") == "Near");
    CHECK(paths[2]->attribute("data-term") == "Far");
    // Distinct colours.
    CHECK(paths[0]->attribute("stroke") != paths[1]->attribute("stroke"));
    CHECK(paths[1]->attribute("stroke") != paths[2]->attribute("stroke"));
    const auto labels = texts(*root, "axis-label");
    CHECK(contains(labels, "d (nm)"));
    CHECK(contains(labels, "membership"));
    const auto legend = texts(*root, "legend-label");
    CHECK(legend == std::vector<std::string>{"Near", "Middle", "Far"});
    CHECK(contains(texts(*root, "tick-label"), "2.5") == false);  // ticks are round: 0, 1, ... 5
    CHECK(contains(texts(*root, "tick-label"), "5"));
}

TEST_CASE("Sugeno constants are vertical markers at their values", "[plot][variable][sugeno]") {
    const fuzzy::Engine engine = fuzzy::load_engine_from_string(kEscapes);
    const auto root = parse_svg(fuzzy::plot::plot_variable(engine, "y"));
    const auto panel = root->all("g", "variable");
    REQUIRE(panel.size() == 1);
    const auto markers = root->all("path", "constant");
    REQUIRE(markers.size() == 2);
    // "M<x> <y0> V<y1>": a vertical line at the constant's pixel column.
    for (const auto& [marker, value] : {std::pair{markers[0], 3.0}, std::pair{markers[1], 12.0}}) {
        const std::string d = marker->attribute("d");
        REQUIRE(d.front() == 'M');
        CHECK(std::stod(d.substr(1)) == Approx(fuzzy::test::panel_x_px(*panel[0], value)).margin(0.001));
        CHECK(d.find(" V") != std::string::npos);
    }
    // The axis widened to show the constant beyond the range.
    CHECK(fuzzy::test::number_pair(panel[0]->attribute("data-x-domain")).second == 12.0);
}

TEST_CASE("names and units are escaped", "[plot][escaping]") {
    const fuzzy::Engine engine = fuzzy::load_engine_from_string(kEscapes);
    const auto root = parse_svg(fuzzy::plot::plot_variable(engine, "x"));
    CHECK(contains(texts(*root, "axis-label"), "x (m<s>)"));
    CHECK(root->all("path", "term").size() == 2);
    parse_svg(fuzzy::plot::plot_inference(engine, std::vector<double>{0.4}));
}

TEST_CASE("the crisp marker of a Mamdani inference sits at the output's pixel", "[plot][inference]") {
    const fuzzy::Engine engine = rule_file("track_keeping.json");
    const std::vector<double> inputs{1.0};
    const std::vector<double> outputs = engine.evaluate(inputs);
    const auto root = parse_svg(fuzzy::plot::plot_inference(engine, inputs));
    const auto aggregates = root->all("g", "aggregate");
    REQUIRE(aggregates.size() == 2);  // alpha, beta
    for (std::size_t o = 0; o < 2; ++o) {
        const auto crisp = aggregates[o]->all("line", "crisp");
        REQUIRE(crisp.size() == 1);
        const double expected = fuzzy::test::panel_x_px(*aggregates[o], outputs[o]);
        CHECK(std::stod(crisp[0]->attribute("x1")) == Approx(expected).margin(0.001));
        CHECK(std::stod(crisp[0]->attribute("data-value")) == Approx(outputs[o]).epsilon(1e-9));
        CHECK(aggregates[o]->all("path", "aggregated").size() == 1);
    }
    // d = 1 fires Near and Middle: two rule rows, each with its antecedent term and input marker.
    const auto rows = root->all("g", "rule-row");
    REQUIRE(rows.size() == 2);
    const auto antecedents = rows[0]->all("g", "antecedent");
    REQUIRE(antecedents.size() == 1);
    const auto terms = antecedents[0]->all("path", "term");
    REQUIRE(terms.size() == 1);
    CHECK(terms[0]->attribute("data-term") == "Near");
    const auto marker = antecedents[0]->all("line", "input-marker");
    REQUIRE(marker.size() == 1);
    CHECK(std::stod(marker[0]->attribute("x1")) == Approx(fuzzy::test::panel_x_px(*antecedents[0], 1.0)).margin(0.001));
    CHECK(rows[0]->all("path", "implied").size() == 2);  // alpha is B, beta is S
}

TEST_CASE("each antecedent panel marks the term's membership at the input", "[plot][inference]") {
    // Peak is a triangle with feet 2 and 8 and its peak at 6; Up rises from 0 at 0 to 1 at 10.
    const fuzzy::Engine engine = fuzzy::load_engine_from_string(R"({
      "name": "levels",
      "inputs": [{"name": "x", "range": [0, 10], "terms": [{"name": "Peak", "type": "Triangle", "parameters": [2, 6, 8]}]},
                 {"name": "y", "range": [0, 10], "terms": [{"name": "Up", "type": "Ramp", "parameters": [0, 10]}]}],
      "outputs": [{"name": "z", "range": [0, 1], "defuzzifier": "Centroid",
                   "terms": [{"name": "Low", "type": "Triangle", "parameters": [0, 0, 1]},
                             {"name": "High", "type": "Triangle", "parameters": [0, 1, 1]}]}],
      "rule_blocks": [{"rules": ["if x is Peak and y is not Up then z is High", "if x is very Peak then z is Low"]}]
    })");
    // x = 3: Peak = (3 - 2) / (6 - 2) = 0.25, very Peak = 0.25^2 = 0.0625. y = 4: Up = 0.4, not Up = 0.6.
    const auto root = parse_svg(fuzzy::plot::plot_inference(engine, std::vector<double>{3.0, 4.0}));
    const auto rows = root->all("g", "rule-row");
    REQUIRE(rows.size() == 2);
    struct Expected {
        std::size_t row, column;
        std::string term;
        double degree;
    };
    for (const Expected& e : {Expected{0, 0, "Peak", 0.25}, Expected{0, 1, "Up", 0.6}, Expected{1, 0, "Peak", 0.0625}}) {
        INFO("row " << e.row << " column " << e.column);
        const auto panels = rows[e.row]->all("g", "antecedent");
        REQUIRE(panels.size() == 2);  // one per input, used or not
        const auto lines = panels[e.column]->all("line", "antecedent-degree");
        REQUIRE(lines.size() == 1);
        CHECK(lines[0]->attribute("data-term") == e.term);
        CHECK(std::stod(lines[0]->attribute("data-degree")) == Approx(e.degree).epsilon(1e-12));
        // Horizontal, at the degree's pixel row of the panel's own mapping, across the panel.
        const double py = fuzzy::test::panel_y_px(*panels[e.column], e.degree);
        CHECK(std::stod(lines[0]->attribute("y1")) == Approx(py).margin(0.001));
        CHECK(std::stod(lines[0]->attribute("y2")) == Approx(py).margin(0.001));
        CHECK(std::stod(lines[0]->attribute("x1")) == Approx(fuzzy::test::panel_x_px(*panels[e.column], 0.0)).margin(0.001));
        CHECK(std::stod(lines[0]->attribute("x2")) == Approx(fuzzy::test::panel_x_px(*panels[e.column], 10.0)).margin(0.001));
    }
    // The second rule does not use y: its y panel has no level.
    CHECK(rows[1]->all("g", "antecedent")[1]->all("line", "antecedent-degree").empty());
}

TEST_CASE("a Sugeno inference shows each rule's value and weight and the crisp result", "[plot][inference][sugeno]") {
    const fuzzy::Engine engine = rule_file("collision_avoidance_paper.json");
    const std::vector<double> inputs{1.0, 0.2, 20.0, -100.0};
    const fuzzy::Explanation explanation = engine.explain(inputs);
    const auto root = parse_svg(fuzzy::plot::plot_inference(engine, inputs));
    const auto rows = root->all("g", "rule-row");
    REQUIRE(rows.size() == explanation.fired.size());
    for (std::size_t r = 0; r < rows.size(); ++r) {
        const auto bars = rows[r]->all("line", "sugeno-value");
        REQUIRE(bars.size() == 1);
        CHECK(std::stod(bars[0]->attribute("data-weight")) == Approx(explanation.fired[r].activation).margin(0.001));
        CHECK(std::stod(bars[0]->attribute("data-value")) == Approx(explanation.fired[r].contributions[0].value).margin(0.001));
    }
    const auto aggregate = root->all("g", "aggregate");
    REQUIRE(aggregate.size() == 1);
    const auto crisp = aggregate[0]->all("line", "crisp");
    REQUIRE(crisp.size() == 1);
    CHECK(std::stod(crisp[0]->attribute("x1")) ==
          Approx(fuzzy::test::panel_x_px(*aggregate[0], explanation.outputs[0])).margin(0.001));
}

TEST_CASE("the result row and the rule rows can be drawn apart, on the same columns", "[plot][inference]") {
    const fuzzy::Engine engine = rule_file("collision_avoidance.json");
    const std::vector<double> inputs{2.5, 0.1, 18.0, 9.0};
    const fuzzy::Explanation explanation = engine.explain(inputs);
    REQUIRE(explanation.fired.size() >= 8);
    const std::string whole = fuzzy::plot::plot_inference(engine, inputs);
    const std::string result = fuzzy::plot::plot_inference(engine, inputs, {.rule_rows = false});
    const std::string rules = fuzzy::plot::plot_inference(engine, inputs, {.result_row = false});
    const auto whole_root = parse_svg(whole);
    const auto result_root = parse_svg(result);
    const auto rules_root = parse_svg(rules);

    CHECK(result_root->all("g", "rule-row").empty());
    REQUIRE(result_root->all("g", "aggregate").size() == 1);
    CHECK(result_root->all("line", "crisp").size() == 1);
    CHECK(result_root->all("line", "crisp")[0]->attribute("data-value") ==
          whole_root->all("line", "crisp")[0]->attribute("data-value"));
    CHECK(result_root->all("line", "sugeno-value").size() == explanation.fired.size());

    CHECK(rules_root->all("g", "rule-row").size() == explanation.fired.size());
    CHECK(rules_root->all("g", "aggregate").empty());
    CHECK(rules_root->all("line", "crisp").empty());
    // Without the result row the axes go under the last rule row.
    CHECK(contains(texts(*rules_root, "axis-label"), "d_obs (nm)"));
    // Same columns: every header of the whole picture is in each part.
    CHECK(texts(*result_root, "column-header") == texts(*whole_root, "column-header"));
    CHECK(texts(*rules_root, "column-header") == texts(*whole_root, "column-header"));
    // What the studio sends while a slider moves is a small part of the whole.
    CHECK(result.size() * 5 < whole.size());
}

TEST_CASE("an inference where nothing fires says so and has no crisp marker", "[plot][inference]") {
    const fuzzy::Engine engine = fuzzy::load_engine_from_string(kEscapes);
    const auto root = parse_svg(fuzzy::plot::plot_inference(engine, std::vector<double>{std::nan("")}));
    CHECK(root->all("g", "rule-row").empty());
    CHECK(root->all("line", "crisp").empty());
    CHECK(contains(texts(*root, "note"), "no rule fired"));
}

TEST_CASE("a surface has grid * grid cells, contours, a colour scale and labelled axes", "[plot][surface]") {
    const fuzzy::Engine engine = rule_file("collision_avoidance_paper.json");
    const std::vector<double> held{1.0, 0.3, 0.0, 0.0};
    for (const int grid : {41, 7}) {
        const auto root = parse_svg(fuzzy::plot::plot_surface(engine, "theta", "phi", "psi_ca", held, {grid, 8}));
        CHECK(root->all("rect", "cell").size() == static_cast<std::size_t>(grid * grid));
        CHECK_FALSE(root->all("path", "contour").empty());
        CHECK(root->all("g", "colour-scale").size() == 1);
        const auto labels = texts(*root, "axis-label");
        CHECK(contains(labels, "theta (deg)"));
        CHECK(contains(labels, "phi (deg)"));
        CHECK(contains(labels, "psi_ca (deg)"));
        CHECK(contains(texts(*root, "fixed-inputs"), "d_obs = 1, v_rel = 0.3"));
    }
    // The first cell is the output at the first cell centre.
    const int grid = 5;
    const auto root = parse_svg(fuzzy::plot::plot_surface(engine, "theta", "phi", "psi_ca", held, {grid, 0}));
    const auto cells = root->all("rect", "cell");
    const std::vector<double> at{1.0, 0.3, -180.0 + 36.0, -180.0 + 36.0};
    CHECK(std::stod(cells[0]->attribute("data-value")) == Approx(engine.evaluate(at)[0]).margin(0.001));
    CHECK(root->all("path", "contour").empty());
}

TEST_CASE("plot functions reject unknown names and wrong input counts", "[plot][errors]") {
    const fuzzy::Engine engine = rule_file("track_keeping.json");
    CHECK_THROWS_AS(fuzzy::plot::plot_variable(engine, "speed"), fuzzy::Error);
    CHECK_THROWS_WITH(fuzzy::plot::plot_inference(engine, std::vector<double>{1.0, 2.0}),
                      "expected 1 input values, got 2");
    const fuzzy::Engine two = rule_file("collision_avoidance_paper.json");
    const std::vector<double> held{1, 0.3, 0, 0};
    CHECK_THROWS_WITH(fuzzy::plot::plot_surface(two, "theta", "theta", "psi_ca", held),
                      "a surface needs two different inputs, got 'theta' twice");
    CHECK_THROWS_WITH(fuzzy::plot::plot_surface(two, "theta", "phi", "nope", held),
                      "no output called 'nope' (outputs: psi_ca)");
}
