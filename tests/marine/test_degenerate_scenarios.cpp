// Degenerate scenarios (docs/reliability.md, "Simulation robustness"): each either fails to
// load with an error naming its JSON pointer, or runs to a clear result (finite state, the
// figures the summary reports); and the watchdog reports a ship that circles.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "marine/output.hpp"
#include "marine/scenario.hpp"
#include "marine/simulator.hpp"

using namespace marine;

namespace {

// A straight track along y = 0 from x = 0 to x = 10, the ship at its start heading along it.
// `extra` is spliced into the top-level object (it must start with a comma).
std::string scenario_json(const std::string& own_xy, const std::string& waypoints, const std::string& extra) {
    return R"({"name": "degenerate", "own_ship": {)" + own_xy + R"(},
               "waypoints": )" + waypoints + R"(, "duration_min": 60, "dt_min": 0.02)" + extra + "}";
}

std::string load_message(const std::string& json) {
    try {
        (void)parse_scenario(json, "degenerate.json");
        return "";
    } catch (const fuzzy::Error& error) {
        return error.what();
    }
}

SimulationResult run(const std::string& json) { return simulate(parse_scenario(json, "degenerate.json")); }

// Every sample finite, and the summary's figures numbers.
void check_clear(const SimulationResult& r) {
    CHECK(r.summary.finite);
    for (const Sample& s : r.samples) {
        REQUIRE(std::isfinite(s.ship.x_nm));
        REQUIRE(std::isfinite(s.ship.y_nm));
        REQUIRE(std::isfinite(s.ship.heading_rad));
        REQUIRE(std::isfinite(s.psi_d_rad));
        REQUIRE(std::isfinite(s.psi_ca_rad));
    }
    CHECK(std::isfinite(r.summary.path_length_nm));
    CHECK(std::isfinite(r.summary.max_cross_track_nm));
    if (r.summary.min_distance_nm) CHECK(std::isfinite(*r.summary.min_distance_nm));
}

}  // namespace

TEST_CASE("zero-length legs are refused with the waypoint's JSON pointer", "[marine][degenerate]") {
    CHECK_THAT(load_message(scenario_json(R"("x": 0, "y": 0)", "[[0, 0], [5, 0], [5, 0], [10, 0]]", "")),
               Catch::StartsWith("degenerate.json:/waypoints/2: repeats the previous point"));
    // One waypoint means a track from the start to it: a waypoint on the start is a zero leg.
    CHECK_THAT(load_message(scenario_json(R"("x": 3, "y": 4)", "[[3, 4]]", "")),
               Catch::StartsWith("degenerate.json:/waypoints/0: repeats the previous point"));
}

TEST_CASE("a first waypoint at the ship's start: the run follows the track to the goal", "[marine][degenerate]") {
    const SimulationResult r = run(scenario_json(R"("x": 0, "y": 0)", "[[0, 0], [10, 0]]", ""));
    check_clear(r);
    CHECK(r.summary.reached_goal);
    CHECK_FALSE(r.summary.circling);
    // Straight along the track: about 10 nm less the acceptance radius, never far off it.
    CHECK(r.summary.path_length_nm < 10.0 + 1e-6);
    CHECK(r.summary.path_length_nm > 10.0 - 2 * r.scenario.track.acceptance_radius_nm);
    CHECK(r.summary.max_cross_track_nm < 1e-6);
}

TEST_CASE("a goal within the acceptance radius of the start: finished at t = 0", "[marine][degenerate]") {
    const SimulationResult r = run(scenario_json(R"("x": 0, "y": 0)", "[[0.05, 0]]", ""));
    check_clear(r);
    CHECK(r.summary.reached_goal);
    CHECK(r.summary.time_min == 0.0);
    CHECK(r.summary.path_length_nm == 0.0);
}

TEST_CASE("an obstacle starting on the own ship is a collision at t = 0, and the run goes on",
          "[marine][degenerate]") {
    for (const std::string velocity : {R"("vx": 0, "vy": 0)", R"("vx": -0.2, "vy": 0.1)"}) {
        INFO("obstacle " << velocity);
        const SimulationResult r = run(scenario_json(
            R"("x": 0, "y": 0)", "[[0, 0], [10, 0]]", R"(, "obstacles": [{"x": 0, "y": 0, )" + velocity + "}]"));
        check_clear(r);
        REQUIRE(r.summary.min_distance_nm);
        CHECK(*r.summary.min_distance_nm == 0.0);
        CHECK(r.summary.obstacles.at(0).time_of_min_min == 0.0);
        CHECK(r.summary.collision);
        CHECK_FALSE(r.summary.clear_of_safety_radius);
        CHECK(r.samples.size() > 2);  // it did not stop at the collision
    }
}

TEST_CASE("obstacles four times faster than the ship: finite, with a clear verdict", "[marine][degenerate]") {
    // One overtaking from behind along the track, one crossing from starboard, both at
    // 1.1 nm/min against the ship's 0.275 nm/min.
    const SimulationResult r = run(scenario_json(R"("x": 0, "y": 0)", "[[0, 0], [10, 0]]", R"(,
        "obstacles": [{"x": -5, "y": 0, "vx": 1.1, "vy": 0}, {"x": 4, "y": -11, "vx": 0, "vy": 1.1}])"));
    check_clear(r);
    REQUIRE(r.summary.obstacles.size() == 2);
    REQUIRE(r.summary.min_distance_nm);
    // The verdict agrees with the distances it summarises.
    const double closest = std::min(r.summary.obstacles[0].min_distance_nm, r.summary.obstacles[1].min_distance_nm);
    CHECK(*r.summary.min_distance_nm == closest);
    CHECK(r.summary.collision == (closest < r.scenario.collision_radius_nm));
    // The overtaking obstacle catches up whatever the ship does: at t = 0 it is 5 nm behind.
    CHECK(r.summary.obstacles[0].min_distance_nm < 5.0);
}

TEST_CASE("100 obstacles: every one is summarised, the state stays finite", "[marine][degenerate]") {
    // Ten columns of ten, static and moving, around and on the track.
    std::string obstacles;
    for (int i = 0; i < 100; ++i) {
        const double x = 1.0 + (i % 10);
        const double y = -4.5 + (i / 10);
        obstacles += std::string(i ? ", " : "") + R"({"x": )" + std::to_string(x) + R"(, "y": )" +
                     std::to_string(y) + R"(, "vx": )" + std::to_string((i % 3) * 0.05) + R"(, "vy": )" +
                     std::to_string((i % 5 - 2) * 0.04) + "}";
    }
    const SimulationResult r =
        run(scenario_json(R"("x": 0, "y": 0)", "[[0, 0], [10, 0]]", R"(, "obstacles": [)" + obstacles + "]"));
    check_clear(r);
    REQUIRE(r.summary.obstacles.size() == 100);
    for (const ObstacleSummary& o : r.summary.obstacles) CHECK(std::isfinite(o.min_distance_nm));
    CHECK(r.summary.avoidance_time_min > 0.0);
}

TEST_CASE("the watchdog reports a ship that circles", "[marine][degenerate][watchdog]") {
    // A derivative gain with the wrong sign feeds the yaw rate back into the rudder: once the
    // ship, started 30 deg off the track's course, turns, the rudder saturates and it circles
    // (a full turn in about 6.6 min, on the spot).
    const std::string json = scenario_json(R"("x": 0, "y": 0, "heading_deg": 30)", "[[0, 0], [10, 0]]",
                                           R"(, "controller": {"kd": -20})");
    const SimulationResult r = run(json);
    check_clear(r);
    CHECK_FALSE(r.summary.reached_goal);
    REQUIRE(r.summary.circling);
    const CirclingReport& c = *r.summary.circling;
    CHECK(std::abs(c.heading_change_deg) >= 360.0);
    CHECK(c.progress_nm < r.scenario.watchdog.min_progress_nm);
    CHECK(c.since_min < c.detected_min);
    CHECK(c.detected_min - c.since_min <= r.scenario.watchdog.window_min);
    CHECK(r.summary.heading_span_deg >= 360.0);
    CHECK_THAT(summary_json(r), Catch::Contains("\"circling\": {"));
    CHECK_THAT(circling_warning(r.summary), Catch::StartsWith("the ship circled: heading changed"));

    SECTION("a bound above what the ship turns in the window is not reached") {
        Scenario loose = parse_scenario(json, "degenerate.json");
        loose.watchdog.window_min = 1.0;  // a full turn takes longer than a minute
        CHECK_FALSE(simulate(loose).summary.circling);
    }
    SECTION("mvff simulate prints the warning") {
        const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mvff_circling_test";
        std::filesystem::create_directories(dir);
        {
            std::ofstream file(dir / "circling.json");
            file << json;
        }
        const std::string command = std::string("'") + MVFF_EXECUTABLE + "' simulate '" +
                                    (dir / "circling.json").string() + "' --out '" + (dir / "out").string() +
                                    "' 2>&1";
        std::string output;
        if (FILE* pipe = ::popen(command.c_str(), "r")) {
            char buffer[512];
            while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) output += buffer;
            CHECK(::pclose(pipe) == 0);
        }
        CHECK_THAT(output, Catch::Contains("degenerate: warning: the ship circled: heading changed"));
        std::filesystem::remove_all(dir);
    }
}

TEST_CASE("watchdog settings are read and checked", "[marine][degenerate][watchdog]") {
    const Scenario s = parse_scenario(
        scenario_json(R"("x": 0, "y": 0)", "[[0, 0], [10, 0]]",
                      R"(, "watchdog": {"window_min": 12, "turn_deg": 720, "min_progress_nm": 0})"),
        "degenerate.json");
    CHECK(s.watchdog.window_min == 12.0);
    CHECK(s.watchdog.turn_deg == 720.0);
    CHECK(s.watchdog.min_progress_nm == 0.0);
    CHECK_THAT(load_message(scenario_json(R"("x": 0, "y": 0)", "[[0, 0], [10, 0]]",
                                          R"(, "watchdog": {"window_min": -1})")),
               Catch::StartsWith("degenerate.json:/watchdog/window_min: expected a positive number, got -1"));
}
