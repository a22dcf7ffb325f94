// mvff sweep: seeded random encounters run on several threads give the same rows as one
// thread and as the single-scenario simulate(); the aggregate is checked on hand-made rows.

#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fuzzy/io/json_loader.hpp"
#include "marine/sweep.hpp"

using namespace marine;

namespace {

SweepOptions small_sweep() {
    SweepOptions o;
    o.scenarios = 8;
    o.seed = 77;
    o.encounter.duration_min = 30.0;  // the meeting happens at 10-40 min: some within
    o.encounter.track_keeping_rules = MARINE_TEST_RULES_DIR "/track_keeping.json";
    o.encounter.collision_avoidance_rules = MARINE_TEST_RULES_DIR "/collision_avoidance.json";
    return o;
}

RuleEngines engines_for(const SweepOptions& o) {
    return {fuzzy::load_engine(o.encounter.track_keeping_rules),
            fuzzy::load_engine(o.encounter.collision_avoidance_rules)};
}

void check_same(const SweepRow& a, const SweepRow& b) {
    CHECK(a.index == b.index);
    CHECK(a.obstacles == b.obstacles);
    // Bitwise: the same scenario must take the same steps whatever thread runs it.
    CHECK(a.min_distance_nm == b.min_distance_nm);
    CHECK(a.collision == b.collision);
    CHECK(a.clear_of_safety_radius == b.clear_of_safety_radius);
    CHECK(a.reached_goal == b.reached_goal);
    CHECK(a.time_min == b.time_min);
    CHECK(a.path_length_nm == b.path_length_nm);
    CHECK(a.max_cross_track_nm == b.max_cross_track_nm);
    CHECK(a.avoidance_time_min == b.avoidance_time_min);
    CHECK(a.heading_span_deg == b.heading_span_deg);
    CHECK(a.finite == b.finite);
}

}  // namespace

TEST_CASE("sweep scenarios depend only on the seed and the index", "[marine][sweep]") {
    const SweepOptions o = small_sweep();
    const Scenario a = sweep_scenario(o, 3);
    const Scenario b = sweep_scenario(o, 3);
    const Scenario c = sweep_scenario(o, 4);
    REQUIRE(!a.obstacles.empty());
    REQUIRE(a.obstacles.size() <= 3);
    REQUIRE(a.obstacles.size() == b.obstacles.size());
    for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
        CHECK(a.obstacles[i].position_nm == b.obstacles[i].position_nm);
        CHECK(a.obstacles[i].velocity_nm_per_min == b.obstacles[i].velocity_nm_per_min);
        CHECK(a.obstacles[i].position_nm.norm() >= 1.5);
    }
    CHECK(a.obstacles[0].position_nm != c.obstacles[0].position_nm);
    CHECK(a.waypoints.back() == Eigen::Vector2d(13.0, 0.0));
    CHECK(a.duration_min == 30.0);
}

TEST_CASE("a random encounter is a collision course: each obstacle meets the straight own course within the safety radius",
          "[marine][sweep]") {
    const SweepOptions o = small_sweep();
    for (std::size_t i = 0; i < 20; ++i) {
        const Scenario sc = sweep_scenario(o, i);
        for (const ObstacleSpec& obstacle : sc.obstacles) {
            // Closest approach of the unmanoeuvred courses, sampled over the 10-40 min window.
            double closest = 1e9;
            for (double t = 10.0; t <= 40.0; t += 0.001) {
                const Eigen::Vector2d own(sc.speed_nm_per_min * t, 0.0);
                closest = std::min(closest, (obstacle.position_at(t) - own).norm());
            }
            INFO("scenario " << i << " " << obstacle.name);
            CHECK(closest <= sc.safety_radius_nm + 1e-3);
        }
    }
}

TEST_CASE("sweep rows are identical on one and two threads and equal to simulate()", "[marine][sweep]") {
    SweepOptions o = small_sweep();
    const RuleEngines engines = engines_for(o);
    o.threads = 1;
    const SweepResult one = run_sweep(o, engines);
    o.threads = 2;
    const SweepResult two = run_sweep(o, engines);
    REQUIRE(one.rows.size() == o.scenarios);
    REQUIRE(two.rows.size() == o.scenarios);
    CHECK(one.threads == 1);
    CHECK(two.threads == 2);
    for (std::size_t i = 0; i < o.scenarios; ++i) {
        INFO("scenario " << i);
        check_same(one.rows[i], two.rows[i]);
        const SimulationResult single = simulate(sweep_scenario(o, i), engines);
        check_same(one.rows[i], sweep_row(i, single));
        CHECK(one.rows[i].min_distance_nm == *single.summary.min_distance_nm);
    }
    CHECK(one.aggregate.scenarios == o.scenarios);
}

TEST_CASE("the sweep aggregate: shares, nearest-rank percentiles and the histogram", "[marine][sweep]") {
    std::vector<SweepRow> rows;
    // Closest passes 0.05, 0.15, ..., 0.95 and 1.5 nm (11 rows); the first one a collision.
    for (int i = 0; i < 11; ++i) {
        SweepRow r;
        r.index = static_cast<std::size_t>(i);
        r.min_distance_nm = i < 10 ? 0.05 + 0.1 * i : 1.5;
        r.collision = i == 0;
        r.clear_of_safety_radius = r.min_distance_nm >= 0.5;
        r.reached_goal = i % 2 == 0;
        r.time_min = 30.0 + i;
        r.heading_span_deg = i == 3 ? 400.0 : 90.0;
        rows.push_back(r);
    }
    const SweepAggregate a = aggregate_sweep(rows);
    CHECK(a.scenarios == 11);
    CHECK(a.collision_share == Approx(1.0 / 11));
    CHECK(a.clear_share == Approx(6.0 / 11));  // 0.55 ... 0.95 and 1.5
    CHECK(a.goal_share == Approx(6.0 / 11));
    CHECK(a.full_circles == 1);
    CHECK(a.mean_time_min == Approx(35.0));
    CHECK(a.max_time_min == 40.0);
    CHECK(a.simulated_hours == Approx(385.0 / 60.0));
    REQUIRE(a.min_distance_percentiles.size() == 9);
    CHECK(a.min_distance_percentiles.front().second == Approx(0.05));
    // p50 of 11 sorted values: rank ceil(5.5) = 6, the sixth value 0.55.
    CHECK(a.min_distance_percentiles[5].first == 50.0);
    CHECK(a.min_distance_percentiles[5].second == Approx(0.55));
    // p10: rank ceil(1.1) = 2 -> 0.15.
    CHECK(a.min_distance_percentiles[3].second == Approx(0.15));
    CHECK(a.min_distance_percentiles.back().second == Approx(1.5));
    REQUIRE(a.min_distance_histogram.size() == 11);
    for (std::size_t b = 0; b < 11; ++b) CHECK(a.min_distance_histogram[b] == 1);
}

TEST_CASE("mvff sweep writes the rows and the summary only where told", "[marine][sweep][cli]") {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / "marine_sweep_cli_test";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path rows = dir / "rows.csv", summary = dir / "summary.json", log = dir / "stdout.txt",
                   err = dir / "stderr.txt";
    const std::string cmd = "cd \"" + dir.string() + "\" && \"" + MVFF_EXECUTABLE +
                            "\" sweep -n 4 --duration 20 --seed 5 -j 2 --out rows.csv --summary summary.json > \"" +
                            log.string() + "\" 2> \"" + err.string() + "\"";
    const int status = std::system(cmd.c_str());
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 0);
    std::ifstream in(rows);
    std::string line;
    std::getline(in, line);
    CHECK(line.rfind("index,obstacles,min_distance_nm,collision,", 0) == 0);
    int count = 0;
    while (std::getline(in, line)) ++count;
    CHECK(count == 4);
    std::stringstream s;
    s << std::ifstream(summary).rdbuf();
    CHECK(s.str().find("\"scenarios\": 4") != std::string::npos);
    CHECK(s.str().find("\"scenarios_per_second\"") != std::string::npos);
    std::stringstream out;
    out << std::ifstream(log).rdbuf();
    CHECK(out.str().find("scenarios/s") != std::string::npos);
    // stderr is a file here, not a terminal: no progress line.
    CHECK(fs::file_size(err) == 0);
    // Only the two files asked for (plus the captured streams).
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++files;
    CHECK(files == 4);
    fs::remove_all(dir);
}

TEST_CASE("sweep progress counts up and reports the total exactly once", "[marine][sweep]") {
    SweepOptions o = small_sweep();
    o.scenarios = 6;
    o.encounter.duration_min = 10.0;
    o.progress_interval_s = 0.001;
    std::vector<std::size_t> calls;
    o.progress = [&calls](std::size_t done) { calls.push_back(done); };
    const SweepResult r = run_sweep(o, engines_for(o));
    REQUIRE(!calls.empty());
    CHECK(calls.back() == 6);
    CHECK(std::count(calls.begin(), calls.end(), std::size_t{6}) == 1);
    CHECK(std::is_sorted(calls.begin(), calls.end()));
    CHECK(r.rows.size() == 6);
}

TEST_CASE("the sweep's helm and turn prediction reach every encounter, which stays the same", "[marine][sweep]") {
    SweepOptions o = small_sweep();
    const Scenario paper = sweep_scenario(o, 3);
    CHECK(paper.controller.kp == 0.08);  // the paper's P loop unless told
    CHECK(paper.controller.kd_min == 0.0);
    const double default_rate = paper.avoidance.predicted_turn_rate_deg_per_min;
    o.encounter.controller.kp = 1.0;
    o.encounter.controller.kd_min = 0.45;
    o.encounter.predicted_turn_rate_deg_per_min = 60.0;
    const Scenario hard = sweep_scenario(o, 3);
    CHECK(hard.controller.kp == 1.0);
    CHECK(hard.controller.kd_min == 0.45);
    CHECK(hard.avoidance.predicted_turn_rate_deg_per_min == 60.0);
    CHECK(default_rate != 60.0);
    REQUIRE(hard.obstacles.size() == paper.obstacles.size());
    for (std::size_t i = 0; i < hard.obstacles.size(); ++i) {
        CHECK(hard.obstacles[i].position_nm == paper.obstacles[i].position_nm);
        CHECK(hard.obstacles[i].velocity_nm_per_min == paper.obstacles[i].velocity_nm_per_min);
    }
}
