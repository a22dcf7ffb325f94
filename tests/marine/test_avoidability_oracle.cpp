// The avoidability oracle: its closed-form straight runs and segment CPAs against a plain
// fine-step simulation, its maximum over the family, hand-made avoidable and unavoidable
// encounters, the sweep's figures among avoidable encounters, and `--export`, whose
// scenario files replay to the same summary.

#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "fuzzy/io/json_loader.hpp"
#include "marine/angles.hpp"
#include "marine/avoidability_oracle.hpp"
#include "marine/scenario_writer.hpp"
#include "marine/sweep.hpp"

using namespace marine;
namespace fs = std::filesystem;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

SweepOptions oracle_sweep() {
    SweepOptions o;
    o.scenarios = 12;
    o.seed = 2026;
    o.encounter.track_keeping_rules = MARINE_TEST_RULES_DIR "/track_keeping.json";
    o.encounter.collision_avoidance_rules = MARINE_TEST_RULES_DIR "/collision_avoidance.json";
    o.oracle = true;
    return o;
}

RuleEngines engines_for(const SweepOptions& o) {
    return {fuzzy::load_engine(o.encounter.track_keeping_rules),
            fuzzy::load_engine(o.encounter.collision_avoidance_rules)};
}

// The same manoeuvre flown by brute force: RK4 at a fine step all the way (no closed-form
// straight runs), the distance to every obstacle sampled at every step.
double brute_force_cpa(const SimulationResult& run, double turn_deg, double hold_min,
                       const OracleSettings& settings) {
    const Scenario& sc = run.scenario;
    double before = inf;
    const Sample* start = nullptr;
    for (const Sample& s : run.samples) {
        double nearest = inf;
        for (const ObstacleSpec& o : sc.obstacles) {
            nearest = std::min(nearest, (o.position_at(s.time_min) - Eigen::Vector2d(s.ship.x_nm, s.ship.y_nm)).norm());
        }
        if (nearest <= sc.avoidance.detection_range_nm) {
            start = &s;
            break;
        }
        before = std::min(before, nearest);
    }
    REQUIRE(start != nullptr);
    const ShipModel model(sc.ship);
    ShipState ship = start->ship;
    const double h0 = ship.heading_rad;
    double unwrapped = h0;
    const double dt = 0.005;
    double best = before;
    const double max_rudder = deg_to_rad(sc.ship.max_rudder_deg);
    for (double t = start->time_min; t < sc.duration_min - 1e-9; t += dt) {
        const double target = t < start->time_min + hold_min ? h0 + deg_to_rad(turn_deg) : h0;
        const double cmd = std::clamp(settings.kp * (target - unwrapped) - settings.kd_min * ship.yaw_rate_rad_per_min,
                                      -max_rudder, max_rudder);
        const double old = ship.heading_rad;
        model.step(ship, cmd, dt);
        unwrapped += angle_diff_rad(ship.heading_rad, old);
        for (const ObstacleSpec& o : sc.obstacles) {
            best = std::min(best, (o.position_at(t + dt) - Eigen::Vector2d(ship.x_nm, ship.y_nm)).norm());
        }
    }
    return best;
}

Scenario straight_encounter(const ObstacleSpec& obstacle) {
    EncounterSettings settings;
    settings.track_length_nm = 13.0;
    settings.duration_min = 40.0;
    settings.track_keeping_rules = MARINE_TEST_RULES_DIR "/track_keeping.json";
    settings.collision_avoidance_rules = MARINE_TEST_RULES_DIR "/collision_avoidance.json";
    Scenario sc = encounter_base(settings);
    sc.obstacles.push_back(obstacle);
    return sc;
}

int run_command(const std::string& command) {
    const int status = std::system(command.c_str());
    REQUIRE(WIFEXITED(status));
    return WEXITSTATUS(status);
}

}  // namespace

TEST_CASE("segment_min_distance_nm matches dense sampling, also across an obstacle's turns",
          "[marine][oracle]") {
    std::mt19937 rng(4242);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 300; ++trial) {
        ObstacleSpec o;
        o.position_nm = {3.0 * u(rng), 3.0 * u(rng)};
        o.velocity_nm_per_min = {0.3 * u(rng), 0.3 * u(rng)};
        if (trial % 2 == 0) {
            const double turn_at = 2.0 + u(rng);
            const Eigen::Vector2d new_velocity(0.3 * u(rng), 0.3 * u(rng));
            o.legs.push_back({turn_at, o.position_at(turn_at), new_velocity});
        }
        const Eigen::Vector2d a(u(rng), u(rng)), b(u(rng), u(rng));
        const double t0 = 1.0, t1 = 3.5;
        double sampled = inf;
        for (int k = 0; k <= 100000; ++k) {
            const double t = t0 + (t1 - t0) * k / 100000.0;
            const Eigen::Vector2d own = a + ((t - t0) / (t1 - t0)) * (b - a);
            sampled = std::min(sampled, (o.position_at(t) - own).norm());
        }
        const double exact = segment_min_distance_nm(a, b, t0, t1, o);
        CHECK(exact <= sampled + 1e-12);
        CHECK(exact == Approx(sampled).margin(1e-4));
    }
}

TEST_CASE("the oracle's manoeuvres match a brute-force fine-step simulation of the same turn",
          "[marine][oracle]") {
    const SweepOptions o = oracle_sweep();
    const RuleEngines engines = engines_for(o);
    const OracleSettings settings;
    for (std::size_t i : {0U, 1U, 2U, 5U}) {
        const SimulationResult run = simulate(sweep_scenario(o, i), engines);
        for (const auto& [turn, hold] : {std::pair{90.0, inf}, std::pair{-135.0, 10.0},
                                         std::pair{30.0, 20.0}, std::pair{0.0, inf}, std::pair{180.0, inf}}) {
            INFO("encounter " << i << ", turn " << turn << " hold " << hold);
            CHECK(oracle_manoeuvre_cpa_nm(run, turn, hold, settings) ==
                  Approx(brute_force_cpa(run, turn, hold, settings)).margin(0.01));
        }
    }
}

TEST_CASE("the oracle's best is the maximum over its family and at least the unmanoeuvred pass",
          "[marine][oracle]") {
    const SweepOptions o = oracle_sweep();
    const RuleEngines engines = engines_for(o);
    std::mt19937 rng(99);
    std::uniform_int_distribution<int> turn_step(-36, 36);
    for (std::size_t i = 0; i < 6; ++i) {
        const SimulationResult run = simulate(sweep_scenario(o, i), engines);
        const OracleResult r = avoidability_oracle(run);
        REQUIRE(r.detected);
        CHECK(r.candidates == 1 + 3 * 72);
        CHECK(r.best_cpa_nm >= r.no_manoeuvre_cpa_nm);
        CHECK(oracle_manoeuvre_cpa_nm(run, r.heading_change_deg, r.hold_min) == Approx(r.best_cpa_nm).margin(1e-12));
        CHECK(oracle_manoeuvre_cpa_nm(run, 0.0, inf) == Approx(r.no_manoeuvre_cpa_nm).margin(1e-12));
        for (int k = 0; k < 10; ++k) {
            const double turn = 5.0 * turn_step(rng);
            for (double hold : {inf, 10.0, 20.0}) {
                CHECK(oracle_manoeuvre_cpa_nm(run, turn, hold) <= r.best_cpa_nm + 1e-12);
            }
        }
        // Every random encounter is a collision course within the safety radius unmanoeuvred.
        CHECK(r.no_manoeuvre_cpa_nm < 0.5 + 0.05);
    }
}

TEST_CASE("the oracle calls a head-on target at 0.3 nm unavoidable and a static one at 3 nm avoidable",
          "[marine][oracle]") {
    const RuleEngines engines = engines_for(oracle_sweep());
    SECTION("head-on, closing at 0.575 nm/min from 0.3 nm: no turn gets clear in half a minute") {
        const SimulationResult run =
            simulate(straight_encounter({"O1", {0.3, 0.0}, {-0.3, 0.0}, {}}), engines);
        const OracleResult r = avoidability_oracle(run);
        CHECK(r.detected);
        CHECK(r.detection_min == 0.0);
        CHECK(r.best_cpa_nm < 0.1);
        CHECK_FALSE(r.avoidable);
        CHECK_FALSE(r.safety_achievable);
    }
    SECTION("static, dead ahead at 6 nm: straight on hits it, a turn clears it widely") {
        const SimulationResult run = simulate(straight_encounter({"O1", {6.0, 0.0}, {0.0, 0.0}, {}}), engines);
        const OracleResult r = avoidability_oracle(run);
        CHECK(r.detected);
        // Detected when the range first falls to 5 nm: one nm of straight track, 3.6 min.
        CHECK(r.detection_min == Approx(1.0 / 0.275).margin(0.11));
        CHECK(r.no_manoeuvre_cpa_nm < 0.01);
        CHECK(r.best_cpa_nm > 3.0);
        CHECK(r.avoidable);
        CHECK(r.safety_achievable);
        CHECK(std::abs(r.heading_change_deg) >= 90.0);
    }
    SECTION("never within detection range: nothing to avoid") {
        const SimulationResult run = simulate(straight_encounter({"O1", {6.0, 8.0}, {0.0, 0.0}, {}}), engines);
        const OracleResult r = avoidability_oracle(run);
        CHECK_FALSE(r.detected);
        CHECK(r.best_cpa_nm == *run.summary.min_distance_nm);
        CHECK(r.avoidable);
    }
}

TEST_CASE("sweep --oracle counts the failures among the avoidable encounters", "[marine][oracle]") {
    SweepOptions o = oracle_sweep();
    o.threads = 2;
    const SweepResult result = run_sweep(o, engines_for(o));
    std::size_t avoidable = 0, collisions = 0, unclear = 0, achievable = 0, unclear_achievable = 0;
    for (const SweepRow& row : result.rows) {
        REQUIRE(row.oracle.has_value());
        avoidable += row.oracle->avoidable ? 1 : 0;
        collisions += row.oracle->avoidable && row.collision ? 1 : 0;
        unclear += row.oracle->avoidable && !row.clear_of_safety_radius ? 1 : 0;
        achievable += row.oracle->safety_achievable ? 1 : 0;
        unclear_achievable += row.oracle->safety_achievable && !row.clear_of_safety_radius ? 1 : 0;
        // The navigator's own pass is one the ship can fly, so the best single turn is usually
        // at least as good; it is never worse than doing nothing.
        CHECK(row.oracle->best_cpa_nm >= row.oracle->no_manoeuvre_cpa_nm);
    }
    const SweepAggregate& a = result.aggregate;
    CHECK(a.oracle_rows == 12);
    CHECK(a.avoidable == avoidable);
    CHECK(a.collisions_among_avoidable == collisions);
    CHECK(a.unclear_among_avoidable == unclear);
    CHECK(a.safety_achievable == achievable);
    CHECK(a.unclear_among_safety_achievable == unclear_achievable);
    CHECK(result.oracle_cpu_seconds > 0.0);
    const std::string csv = sweep_rows_csv(result.rows);
    CHECK(csv.substr(0, csv.find('\n')).find(",oracle_best_cpa_nm,oracle_avoidable,") != std::string::npos);
    CHECK(sweep_summary_text(result).find("among avoidable: collisions") != std::string::npos);
    const auto j = nlohmann::json::parse(sweep_summary_json(result));
    CHECK(j.at("oracle").at("avoidable").get<std::size_t>() == avoidable);
    // Without the oracle: the columns and lines stay as they were.
    o.oracle = false;
    const SweepResult plain = run_sweep(o, engines_for(o));
    CHECK(sweep_rows_csv(plain.rows).find("oracle") == std::string::npos);
    CHECK(sweep_summary_text(plain).find("oracle") == std::string::npos);
}

TEST_CASE("a written scenario reads back to the same scenario and the same run", "[marine][oracle][export]") {
    const SweepOptions o = oracle_sweep();
    const RuleEngines engines = engines_for(o);
    for (std::size_t i = 0; i < 12; ++i) {
        Scenario sc = sweep_scenario(o, i);
        if (i % 3 == 0) {
            // A turning target too, so that legs round-trip.
            ObstacleSpec& first = sc.obstacles.front();
            first.legs.push_back({7.3, first.position_at(7.3), {0.1 / 3.0, -0.2}});
        }
        const Scenario back = parse_scenario(scenario_json(sc), "exported.json");
        REQUIRE(back.obstacles.size() == sc.obstacles.size());
        for (std::size_t k = 0; k < sc.obstacles.size(); ++k) {
            CHECK(back.obstacles[k].position_nm == sc.obstacles[k].position_nm);
            CHECK(back.obstacles[k].velocity_nm_per_min == sc.obstacles[k].velocity_nm_per_min);
            REQUIRE(back.obstacles[k].legs.size() == sc.obstacles[k].legs.size());
            for (std::size_t l = 0; l < sc.obstacles[k].legs.size(); ++l) {
                CHECK(back.obstacles[k].legs[l].start_nm == sc.obstacles[k].legs[l].start_nm);
                CHECK(back.obstacles[k].legs[l].velocity_nm_per_min == sc.obstacles[k].legs[l].velocity_nm_per_min);
            }
        }
        CHECK(fs::equivalent(back.track_keeping_rules, sc.track_keeping_rules));
        CHECK(fs::equivalent(back.collision_avoidance_rules, sc.collision_avoidance_rules));
        const Summary a = simulate(sc, engines).summary;
        const Summary b = simulate(back, engines).summary;
        CHECK(a.min_distance_nm == b.min_distance_nm);
        CHECK(a.time_min == b.time_min);
        CHECK(a.path_length_nm == b.path_length_nm);
        CHECK(a.heading_span_deg == b.heading_span_deg);
    }
}

TEST_CASE("a written scenario keeps every setting, not only the defaults", "[marine][oracle][export]") {
    Scenario sc = sweep_scenario(oracle_sweep(), 1);
    sc.name = "all settings";
    sc.track.mode_s = 3.5;
    sc.track.mode_max = 9.0;
    sc.track.safe_half_width_nm = 4.5;
    sc.track.danger_width_nm = 2.5;
    sc.track.boundary_layer_nm = 1.25;
    sc.track.acceptance_radius_nm = 0.3;
    sc.rejoin_tolerance_nm = 0.4;
    sc.safety_radius_nm = 0.6;
    sc.collision_radius_nm = 0.15;
    sc.ship.b_min = 2.5;
    sc.ship.max_rudder_deg = 30.0;
    sc.controller.kp = 0.1;
    sc.controller.ki_per_min = 0.01;
    sc.controller.kd_min = 0.2;
    CollisionAvoidanceSettings& a = sc.avoidance;
    a.detection_range_nm = 4.0;
    a.activation_dcpa_nm = 1.2;
    a.release_dcpa_nm = 2.5;
    a.offset_rate_deg_per_min = 25.0;
    a.psi_ca_sign = -1.0;
    a.hold_course_while_avoiding = false;
    a.engagement_rate_per_min = 0.7;
    a.phi_reading = PhiReading::relative_from;
    a.combination = Combination::weighted;
    a.pass_distance_nm = 1.1;
    a.max_alteration_deg = 100.0;
    a.candidate_step_deg = 2.5;
    a.predicted_turn_rate_deg_per_min = 15.0;
    a.prediction_horizon_min = 25.0;
    a.colreg_offset_rate_deg_per_min = 50.0;
    a.close_quarters_nm = 1.5;
    a.close_quarters_turn_deg = 70.0;
    a.close_quarters_helm = {0.9, 0.4, 3.0};
    sc.avoidance_enabled = false;
    sc.watchdog.window_min = 20.0;
    sc.watchdog.turn_deg = 300.0;
    sc.watchdog.min_progress_nm = 0.25;
    const Scenario b = parse_scenario(scenario_json(sc), "exported.json");
    CHECK(b.name == sc.name);
    CHECK(b.track.mode_s == 3.5);
    CHECK(b.track.mode_max == 9.0);
    CHECK(b.track.safe_half_width_nm == 4.5);
    CHECK(b.track.danger_width_nm == 2.5);
    CHECK(b.track.boundary_layer_nm == 1.25);
    CHECK(b.track.acceptance_radius_nm == 0.3);
    CHECK(b.rejoin_tolerance_nm == 0.4);
    CHECK(b.safety_radius_nm == 0.6);
    CHECK(b.collision_radius_nm == 0.15);
    CHECK(b.ship.b_min == 2.5);
    CHECK(b.ship.max_rudder_deg == 30.0);
    CHECK(b.controller.kp == 0.1);
    CHECK(b.controller.ki_per_min == 0.01);
    CHECK(b.controller.kd_min == 0.2);
    const CollisionAvoidanceSettings& c = b.avoidance;
    CHECK(c.detection_range_nm == 4.0);
    CHECK(c.activation_dcpa_nm == 1.2);
    CHECK(c.release_dcpa_nm == 2.5);
    CHECK(c.offset_rate_deg_per_min == 25.0);
    CHECK(c.psi_ca_sign == -1.0);
    CHECK_FALSE(c.hold_course_while_avoiding);
    CHECK(c.engagement_rate_per_min == 0.7);
    CHECK(c.phi_reading == PhiReading::relative_from);
    CHECK(c.combination == Combination::weighted);
    CHECK(c.pass_distance_nm == 1.1);
    CHECK(c.max_alteration_deg == 100.0);
    CHECK(c.candidate_step_deg == 2.5);
    CHECK(c.predicted_turn_rate_deg_per_min == 15.0);
    CHECK(c.prediction_horizon_min == 25.0);
    CHECK(c.colreg_offset_rate_deg_per_min == 50.0);
    CHECK(c.close_quarters_nm == 1.5);
    CHECK(c.close_quarters_turn_deg == 70.0);
    CHECK(c.close_quarters_helm == CloseQuartersHelmSettings{0.9, 0.4, 3.0});
    CHECK_FALSE(b.avoidance_enabled);
    CHECK(b.watchdog.window_min == 20.0);
    CHECK(b.watchdog.turn_deg == 300.0);
    CHECK(b.watchdog.min_progress_nm == 0.25);
    // An unset combination stays unset (the navigator's own default).
    sc.avoidance.combination.reset();
    CHECK_FALSE(parse_scenario(scenario_json(sc), "exported.json").avoidance.combination.has_value());
}

TEST_CASE("mvff sweep --export writes encounters that mvff simulate replays to the same summary",
          "[marine][oracle][export][cli]") {
    const fs::path dir = fs::path(MARINE_TEST_TMP_DIR) / "sweep_export";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string mvff = std::string("\"") + MVFF_EXECUTABLE + "\"";
    REQUIRE(run_command("cd \"" + dir.string() + "\" && " + mvff +
                        " sweep -n 40 --seed 7 -j 2 --out rows.csv --export exported --index 3 --index 11 "
                        "--failing --collision-avoidance-rules collision_avoidance.json > log.txt 2>&1") == 0);
    // The rows, to compare with.
    std::ifstream rows(dir / "rows.csv");
    std::string line;
    std::getline(rows, line);
    std::vector<std::vector<std::string>> table;
    while (std::getline(rows, line)) {
        std::vector<std::string> cells;
        std::stringstream s(line);
        for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
        table.push_back(cells);
    }
    REQUIRE(table.size() == 40);
    std::size_t failing = 0;
    for (const auto& row : table) failing += row[4] == "0" ? 1 : 0;
    std::size_t files = 0;
    for (const auto& entry : fs::directory_iterator(dir / "exported")) {
        ++files;
        const std::string stem = entry.path().stem().string();
        REQUIRE(stem.rfind("sweep-", 0) == 0);
        const std::size_t index = std::stoul(stem.substr(6));
        INFO(entry.path());
        const fs::path out = dir / ("replay-" + stem);
        REQUIRE(run_command(mvff + " simulate \"" + entry.path().string() + "\" --out \"" + out.string() +
                            "\" > /dev/null") == 0);
        std::ifstream in(out / "summary.json");
        const auto summary = nlohmann::json::parse(in);
        const auto& row = table.at(index);
        // The CSV prints 10 significant digits.
        CHECK(summary.at("min_distance_nm").get<double>() == Approx(std::stod(row[2])).epsilon(1e-9));
        CHECK(summary.at("collision").get<bool>() == (row[3] == "1"));
        CHECK(summary.at("clear_of_safety_radius").get<bool>() == (row[4] == "1"));
        CHECK(summary.at("time_min").get<double>() == Approx(std::stod(row[6])).epsilon(1e-9));
        CHECK(summary.at("path_length_nm").get<double>() == Approx(std::stod(row[7])).epsilon(1e-9));
        CHECK(index < 40);
        CHECK((index == 3 || index == 11 || row[4] == "0"));
    }
    const std::size_t chosen_failing_extra =
        failing - ((table[3][4] == "0" ? 1 : 0) + (table[11][4] == "0" ? 1 : 0));
    CHECK(files == 2 + chosen_failing_extra);
    // The table base fails about one in ten of seed 7 (the COLREG default none of the first
    // 40), so --failing has something to export.
    CHECK(failing > 0);

    // --export needs a selection, and --index needs --export.
    CHECK(run_command(mvff + " sweep -n 2 --export \"" + (dir / "x").string() + "\" > /dev/null 2>&1") == 3);
    CHECK(run_command(mvff + " sweep -n 2 --index 1 > /dev/null 2>&1") == 3);
    CHECK(run_command(mvff + " sweep -n 2 --export \"" + (dir / "x").string() + "\" --index 5 > /dev/null 2>&1") == 1);
    fs::remove_all(dir);
}
