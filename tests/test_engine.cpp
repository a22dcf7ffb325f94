#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <thread>

#include "fuzzy/fuzzy.hpp"

namespace {

const std::string kRules = FUZZY_RULES_DIR;
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

std::string read_file(const std::string& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// Resolution 1000 midpoint sampling of these shapes is accurate to about 1e-6.
constexpr double kSampling = 2e-6;

}  // namespace

TEST_CASE("Track-keeping base against hand-computed alpha and beta", "[engine][track_keeping]") {
    const fuzzy::Engine engine = fuzzy::load_engine(kRules + "/track_keeping.json");
    REQUIRE(engine.type() == fuzzy::EngineType::mamdani);
    REQUIRE(engine.rule_count() == 3);
    const auto at = [&](double d) { return engine.evaluate(std::vector<double>{d}); };

    SECTION("d = 0: only Near fires; alpha = centroid of B, beta = centroid of S") {
        const auto out = at(0.0);
        CHECK(out[0] == Approx((0.5 + 1 + 1) / 3.0).margin(kSampling));
        CHECK(out[1] == Approx((0 + 0 + 0.5) / 3.0).margin(kSampling));
    }
    SECTION("d = H/2: only Middle fires; alpha = beta = centroid of M = 0.5") {
        const auto out = at(2.5);
        CHECK(out[0] == Approx(0.5).margin(kSampling));
        CHECK(out[1] == Approx(0.5).margin(kSampling));
    }
    SECTION("d = H and beyond: only Far fires; alpha = 0.5, beta = 5/6") {
        for (double d : {5.0, 7.5, 100.0}) {
            const auto out = at(d);
            CHECK(out[0] == Approx(0.5).margin(kSampling));
            CHECK(out[1] == Approx(2.5 / 3.0).margin(kSampling));
        }
    }
    SECTION("d = H/4: Near and Middle at 0.5; union of clipped M and B is 2x then 0.5") {
        const double alpha = (2.0 * std::pow(0.25, 3) / 3.0 + 0.25 * (1 - 0.0625)) / 0.4375;
        const auto out = at(1.25);
        CHECK(out[0] == Approx(alpha).margin(kSampling));
        CHECK(out[1] == Approx(1.0 - alpha).margin(kSampling));  // mirror image
    }
    SECTION("alpha falls and beta rises with d") {
        double last_alpha = 2, last_beta = -1;
        for (double d = 0; d <= 2.5; d += 0.25) {
            const auto out = at(d);
            CHECK(out[0] < last_alpha);
            CHECK(out[1] > last_beta);
            last_alpha = out[0];
            last_beta = out[1];
        }
    }
}

namespace {

// An independent evaluation of the 210-rule base straight from the file: every one of the
// 210 cells, min conjunction, weighted average, no plan and no grid.
double reference_psi_ca(const nlohmann::json& file, const fuzzy::Engine& engine, const std::vector<double>& x) {
    std::vector<std::vector<double>> mu(4);
    for (std::size_t i = 0; i < 4; ++i) {
        const double v = std::clamp(x[i], engine.inputs()[i].range.min, engine.inputs()[i].range.max);
        for (const auto& term : engine.inputs()[i].terms) mu[i].push_back(term.shape->membership(v));
    }
    const auto& cells = file["rule_blocks"][0]["table"]["cells"];
    double weighted = 0, weights = 0;
    for (std::size_t row = 0; row < 10; ++row) {
        for (std::size_t col = 0; col < 21; ++col) {
            // rows: (d_obs, phi), d_obs slowest; columns: (v_rel, theta), v_rel slowest
            const std::size_t d_obs = row / 5, phi = row % 5, v_rel = col / 7, theta = col % 7;
            const double w = std::min({mu[0][d_obs], mu[1][v_rel], mu[2][theta], mu[3][phi]});
            weighted += w * cells[row][col].get<double>();
            weights += w;
        }
    }
    return weights > 0 ? weighted / weights : 0.0;
}

std::vector<std::vector<double>> random_inputs(const fuzzy::Engine& engine, std::size_t count, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::vector<std::vector<double>> rows;
    for (std::size_t n = 0; n < count; ++n) {
        std::vector<double> row;
        for (const auto& input : engine.inputs()) {
            row.push_back(std::uniform_real_distribution<double>(input.range.min, input.range.max)(rng));
        }
        rows.push_back(row);
    }
    return rows;
}

}  // namespace

TEST_CASE("The 210-rule base matches an independent brute-force evaluation", "[engine][collision_avoidance][grid]") {
    const std::string path = kRules + "/collision_avoidance_paper.json";
    const fuzzy::Engine engine = fuzzy::load_engine(path);
    const nlohmann::json file = nlohmann::json::parse(read_file(path));
    REQUIRE(engine.type() == fuzzy::EngineType::takagi_sugeno);
    REQUIRE(engine.rule_count() == 210);
    fuzzy::Workspace workspace = engine.make_workspace();
    double out = 0;
    auto rows = random_inputs(engine, 2000, 42);
    // Vertices and range ends, where shoulders and feet meet.
    for (double theta : {-180.0, -90.0, -30.0, 0.0, 30.0, 90.0, 180.0}) {
        for (double phi : {-180.0, -90.0, 0.0, 90.0, 180.0}) rows.push_back({0.0, 0.3, theta, phi});
    }
    for (const auto& row : rows) {
        engine.evaluate(row, std::span<double>(&out, 1), workspace);
        REQUIRE(out == Approx(reference_psi_ca(file, engine, row)).margin(1e-12));
    }
}

TEST_CASE("Rule 3 of Table 1 is (Near, S, LF, LB) -> -22.5", "[engine][collision_avoidance]") {
    const fuzzy::Engine engine = fuzzy::load_engine(kRules + "/collision_avoidance_paper.json");
    const fuzzy::Rule& rule = engine.rule_blocks()[0].rules[2];
    CHECK(rule.text == "if d_obs is Near and v_rel is S and theta is LF and phi is LB then psi_ca is c_m22_5");
    // At the peaks of those terms only rule 3 fires fully.
    const auto out = engine.evaluate(std::vector<double>{0.0, 0.0, 30.0, 180.0});
    CHECK(out[0] == Approx(-22.5));
    // Rule 10 is row 1, column 10 (-67.5); rule 200 is row 10 (Far, RB), column 11 (M, F).
    CHECK(engine.rule_blocks()[0].rules[9].text.find("then psi_ca is c_m67_5") != std::string::npos);
    CHECK(engine.rule_blocks()[0].rules[199].text ==
          "if d_obs is Far and v_rel is M and theta is F and phi is RB then psi_ca is c_0");
}

TEST_CASE("Grid evaluation equals the flat rule loop", "[engine][grid]") {
    // Writing each rule as "(A) or (A)" keeps its meaning (max(x, x) = x) but rules out the
    // grid, so the same base runs through the flat loop.
    const std::string path = kRules + "/collision_avoidance_paper.json";
    const fuzzy::Engine grid = fuzzy::load_engine(path);
    fuzzy::EngineDefinition definition = fuzzy::read_engine_definition(read_file(path), path);
    for (std::string& rule : definition.rule_blocks[0].rules) {
        const auto then = rule.find(" then ");
        const std::string antecedent = rule.substr(3, then - 3);
        rule = "if (" + antecedent + ") or (" + antecedent + ")" + rule.substr(then);
    }
    const fuzzy::Engine flat(definition);
    for (const auto& row : random_inputs(grid, 1000, 7)) {
        REQUIRE(grid.evaluate(row)[0] == Approx(flat.evaluate(row)[0]).margin(1e-12));
    }
}

TEST_CASE("Non-finite, out-of-range and unmatched inputs", "[engine][robustness]") {
    const fuzzy::Engine tk = fuzzy::load_engine(kRules + "/track_keeping.json");
    const fuzzy::Engine ca = fuzzy::load_engine(kRules + "/collision_avoidance_paper.json");
    SECTION("NaN gives each output its default: NaN for alpha/beta, 0 for psi_ca") {
        const auto out = tk.evaluate(std::vector<double>{kNaN});
        CHECK(std::isnan(out[0]));
        CHECK(std::isnan(out[1]));
        CHECK(ca.evaluate(std::vector<double>{1.0, kNaN, 0.0, 0.0})[0] == 0.0);
    }
    SECTION("+-infinity is the end of the range") {
        CHECK(tk.evaluate(std::vector<double>{kInf}) == tk.evaluate(std::vector<double>{5.0}));
        CHECK(tk.evaluate(std::vector<double>{-kInf}) == tk.evaluate(std::vector<double>{0.0}));
    }
    SECTION("lock_range clamps values outside the range") {
        CHECK(tk.evaluate(std::vector<double>{-3.0}) == tk.evaluate(std::vector<double>{0.0}));
        CHECK(ca.evaluate(std::vector<double>{9, 2, 0, 0}) == ca.evaluate(std::vector<double>{5, 0.6, 0, 0}));
    }
    SECTION("no rule firing gives the default") {
        const fuzzy::Engine engine = fuzzy::load_engine_from_string(R"({
          "inputs": [{"name": "x", "range": [0, 10], "terms": [{"name": "low", "type": "Triangle", "parameters": [0, 1, 2]}]}],
          "outputs": [{"name": "y", "range": [0, 1], "default": 0.25, "defuzzifier": "Centroid",
                       "terms": [{"name": "a", "type": "Triangle", "parameters": [0, 0.5, 1]}]}],
          "rule_blocks": [{"rules": ["if x is low then y is a"]}]})");
        CHECK(engine.evaluate(std::vector<double>{5.0})[0] == 0.25);
        CHECK(engine.evaluate(std::vector<double>{1.0})[0] == Approx(0.5).margin(1e-9));
    }
    SECTION("short spans or a foreign workspace give NaN, never a crash") {
        fuzzy::Workspace foreign = ca.make_workspace();
        std::vector<double> out(2, 1.0);
        tk.evaluate(std::vector<double>{1.0}, out, foreign);
        CHECK(std::isnan(out[0]));
        fuzzy::Workspace own = tk.make_workspace();
        tk.evaluate(std::vector<double>{}, out, own);
        CHECK(std::isnan(out[1]));
    }
}

TEST_CASE("Operators, hedges and weights", "[engine][rules]") {
    const fuzzy::Engine engine = fuzzy::load_engine_from_string(R"({
      "inputs": [
        {"name": "a", "range": [0, 1], "terms": [{"name": "hi", "type": "Ramp", "parameters": [0, 1]}]},
        {"name": "b", "range": [0, 1], "terms": [{"name": "hi", "type": "Ramp", "parameters": [0, 1]}]}],
      "outputs": [
        {"name": "and_min", "range": [0, 1], "defuzzifier": "WeightedSum", "terms": [{"name": "one", "type": "Constant", "parameters": [1]}]},
        {"name": "or_max", "range": [0, 1], "defuzzifier": "WeightedSum", "terms": [{"name": "one", "type": "Constant", "parameters": [1]}]},
        {"name": "hedged", "range": [0, 1], "defuzzifier": "WeightedSum", "terms": [{"name": "one", "type": "Constant", "parameters": [1]}]},
        {"name": "weighted", "range": [0, 1], "defuzzifier": "WeightedSum", "terms": [{"name": "one", "type": "Constant", "parameters": [1]}]}],
      "rule_blocks": [{"rules": [
        "if a is hi and b is hi then and_min is one",
        "if a is hi or b is hi then or_max is one",
        "if a is very hi and (b is not hi or b is somewhat hi) then hedged is one",
        "if a is hi then weighted is one with 0.5"]},
        {"conjunction": "AlgebraicProduct", "rules": ["if a is hi and b is hi then and_min is one"]}]})");
    const auto out = engine.evaluate(std::vector<double>{0.6, 0.25});
    CHECK(out[0] == Approx(0.25 + 0.6 * 0.25));  // min from block 1 plus product from block 2
    CHECK(out[1] == Approx(0.6));
    CHECK(out[2] == Approx(std::min(0.36, std::max(0.75, 0.5))));
    CHECK(out[3] == Approx(0.3));
    // WeightedSum: each fired rule's share is its w z, so the shares add up to the output.
    const fuzzy::Explanation e = engine.explain(std::vector<double>{0.6, 0.25});
    double and_min = 0;
    for (const auto& fired : e.fired) {
        for (const auto& c : fired.contributions) {
            if (c.output == 0) and_min += c.share;
        }
    }
    CHECK(and_min == Approx(out[0]));
}

TEST_CASE("Evaluation by name", "[engine][api]") {
    const fuzzy::Engine engine = fuzzy::load_engine(kRules + "/track_keeping.json");
    const auto out = engine.evaluate({{"d", 2.5}});
    CHECK(out.at("alpha") == Approx(0.5).margin(kSampling));
    CHECK_THROWS_WITH(engine.evaluate({{"dd", 1.0}}), Catch::Matchers::Contains("unknown input 'dd' (known inputs: d)"));
    CHECK_THROWS_WITH(engine.evaluate(std::map<std::string, double, std::less<>>{}),
                      Catch::Matchers::Contains("missing value for input 'd'"));
    CHECK(engine.input_index("d") == 0);
    CHECK(engine.output_index("beta") == 1);
}

TEST_CASE("Explanations list the fired rules and shares that add up", "[engine][explain]") {
    const fuzzy::Engine ca = fuzzy::load_engine(kRules + "/collision_avoidance_paper.json");
    const std::vector<double> x{1.0, 0.2, 20.0, -100.0};
    const fuzzy::Explanation e = ca.explain(x);
    CHECK(e.fired.size() == 16);  // 2 terms nonzero per input
    double total = 0;
    for (const auto& fired : e.fired) total += fired.contributions[0].share;
    CHECK(total == Approx(e.outputs[0]));
    CHECK(e.outputs[0] == Approx(ca.evaluate(x)[0]).margin(1e-12));
    const fuzzy::Engine tk = fuzzy::load_engine(kRules + "/track_keeping.json");
    const fuzzy::Explanation m = tk.explain(std::vector<double>{1.25});
    REQUIRE(m.fired.size() == 2);
    CHECK(m.fired[0].activation == Approx(0.5));
    CHECK(m.fired[0].contributions[0].term == "B");
    // By hand: B = Triangle(0.5, 1, 1) clipped at 0.5 is a ramp over [0.5, 0.75] (area 1/16,
    // centroid 2/3) and a block over [0.75, 1] (area 1/8, centroid 7/8): centroid 29/36 of
    // area 3/16; M = Triangle(0, 0.5, 1) clipped at 0.5 has area 3/8, so B's share is 1/3.
    // The output integrates exactly, so the explanation must too (it sampled 1000 points).
    CHECK(m.fired[0].contributions[0].value == Approx(29.0 / 36.0).margin(1e-12));
    CHECK(m.fired[0].contributions[0].share == Approx(1.0 / 3.0).margin(1e-12));
    CHECK(m.outputs[0] == Approx(47.0 / 84.0).margin(1e-12));
}

TEST_CASE("A loaded engine evaluates from many threads at once", "[engine][threads]") {
    const fuzzy::Engine engine = fuzzy::load_engine(kRules + "/collision_avoidance_paper.json");
    const auto rows = random_inputs(engine, 4000, 99);
    std::vector<double> expected(rows.size());
    {
        fuzzy::Workspace workspace = engine.make_workspace();
        for (std::size_t i = 0; i < rows.size(); ++i) engine.evaluate(rows[i], std::span<double>(&expected[i], 1), workspace);
    }
    const fuzzy::Engine copy = engine;  // copies share the compiled plan
    std::vector<std::vector<double>> results(4, std::vector<double>(rows.size()));
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < 4; ++t) {
        threads.emplace_back([&, t] {
            const fuzzy::Engine& e = t % 2 == 0 ? engine : copy;
            fuzzy::Workspace workspace = e.make_workspace();
            for (int repeat = 0; repeat < 5; ++repeat) {
                for (std::size_t i = 0; i < rows.size(); ++i) e.evaluate(rows[i], std::span<double>(&results[t][i], 1), workspace);
            }
        });
    }
    for (auto& thread : threads) thread.join();
    for (const auto& result : results) CHECK(result == expected);
}

TEST_CASE("Batch evaluation equals row-by-row evaluation on any number of threads", "[engine][batch]") {
    const fuzzy::Engine engine = fuzzy::load_engine(kRules + "/track_keeping.json");
    const auto rows = random_inputs(engine, 257, 5);
    std::vector<double> inputs;
    for (const auto& row : rows) inputs.insert(inputs.end(), row.begin(), row.end());
    std::vector<double> expected;
    for (const auto& row : rows) {
        const auto out = engine.evaluate(row);
        expected.insert(expected.end(), out.begin(), out.end());
    }
    for (unsigned threads : {0U, 1U, 2U, 3U, 1000U}) {
        std::vector<double> outputs(rows.size() * 2, -1.0);
        engine.evaluate_batch(inputs, outputs, threads);
        CHECK(outputs == expected);
    }
    std::vector<double> wrong(3);
    CHECK_THROWS_WITH(engine.evaluate_batch(inputs, wrong), Catch::Matchers::Contains("not whole rows"));
    std::vector<double> none;
    CHECK_NOTHROW(engine.evaluate_batch(none, none, 4));
}

TEST_CASE("to_json round-trips an engine", "[engine][json]") {
    for (const char* name : {"track_keeping.json", "collision_avoidance_paper.json"}) {
        const fuzzy::Engine engine = fuzzy::load_engine(kRules + "/" + name);
        const fuzzy::Engine again = fuzzy::load_engine_from_string(fuzzy::to_json(engine));
        CHECK(again.rule_count() == engine.rule_count());
        for (const auto& row : random_inputs(engine, 200, 3)) {
            CHECK(again.evaluate(row) == engine.evaluate(row));
        }
    }
}
