// mvff bench: the COLREG verdicts on hand-made trajectories (a port turn for a give-way
// target, stand-on kept or left early, an alteration too small, none at all), the scenario
// figures, and the Imazu suite's table structure.

#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "marine/angles.hpp"
#include "marine/bench.hpp"

using namespace marine;
namespace fs = std::filesystem;

namespace {

// A hand-made run: the own ship sails at 0.275 nm/min from (0, 0) with the heading profile
// `heading_deg(t)` (positions integrated from it), one target with the given start and
// velocity; summary.obstacles filled from the samples.
SimulationResult hand_run(const std::function<double(double)>& heading_deg, const Eigen::Vector2d& target_start,
                          const Eigen::Vector2d& target_velocity, double duration_min = 40.0,
                          const std::vector<ObstacleSpec>& more = {}) {
    SimulationResult run;
    Scenario& sc = run.scenario;
    sc.name = "hand";
    sc.start_nm = {0.0, 0.0};
    sc.waypoints = {{0.0, 0.0}, {20.0, 0.0}};
    sc.speed_nm_per_min = 0.275;
    sc.obstacles.push_back({"T1", target_start, target_velocity, {}});
    for (const ObstacleSpec& o : more) sc.obstacles.push_back(o);
    Eigen::Vector2d p(0.0, 0.0);
    std::vector<ObstacleSummary> closest(sc.obstacles.size());
    for (ObstacleSummary& c : closest) c.min_distance_nm = 1e9;
    double rudder = 0.0;
    for (int k = 0; k <= static_cast<int>(duration_min * 10.0); ++k) {
        const double t = 0.1 * k;
        Sample s;
        s.time_min = t;
        s.ship.x_nm = p.x();
        s.ship.y_nm = p.y();
        s.ship.heading_rad = wrap_rad(deg_to_rad(heading_deg(t)));
        s.psi_d_rad = s.ship.heading_rad;  // an ideal helm unless a test sets the orders
        s.ship.surge_nm_per_min = 0.275;
        rudder = k % 2 == 0 ? 0.01 : -0.01;  // 0.02 rad of rudder change per step
        s.ship.rudder_rad = rudder;
        run.samples.push_back(s);
        for (std::size_t i = 0; i < sc.obstacles.size(); ++i) {
            const double d = (sc.obstacles[i].position_at(t) - p).norm();
            if (d < closest[i].min_distance_nm) {
                closest[i].min_distance_nm = d;
                closest[i].time_of_min_min = t;
            }
        }
        p += 0.1 * 0.275 * Eigen::Vector2d(std::cos(s.ship.heading_rad), std::sin(s.ship.heading_rad));
    }
    run.summary.obstacles = closest;
    run.summary.min_distance_nm = closest[0].min_distance_nm;
    run.summary.time_min = duration_min;
    run.summary.path_length_nm = 0.275 * duration_min;
    return run;
}

// A heading that ramps at 20 deg/min from 0 to `to_deg` starting at `from_min`.
std::function<double(double)> turn(double from_min, double to_deg) {
    return [=](double t) {
        if (t <= from_min) return 0.0;
        const double ramp = 20.0 * (t - from_min);
        return to_deg > 0.0 ? std::min(ramp, to_deg) : std::max(-ramp, to_deg);
    };
}

// Both reach (5.5, 0) at t = 20 min unmanoeuvred; the target comes from the given side.
const Eigen::Vector2d kFromStarboard(5.5, -5.5), kNorthbound(0.0, 0.275);
const Eigen::Vector2d kFromPort(5.5, 5.5), kSouthbound(0.0, -0.275);

}  // namespace

TEST_CASE("give-way verdicts: a port turn, a small one, none, and a proper starboard alteration",
          "[marine][bench]") {
    SECTION("first alteration to port") {
        const TargetVerdict v = judge_target(hand_run(turn(9.0, 40.0), kFromStarboard, kNorthbound), 0);
        CHECK(v.initial_situation == Situation::crossing_give_way);
        CHECK(v.situation == Situation::crossing_give_way);
        // Engaged when the range first falls to 5 nm: sqrt(2) 0.275 (20 - t) = 5 at t = 7.14.
        REQUIRE(v.engaged_min);
        CHECK(*v.engaged_min == Approx(7.2).margin(0.11));
        REQUIRE(v.first_alteration_deg);
        CHECK(*v.first_alteration_deg == Approx(40.0).margin(1e-9));
        CHECK(*v.first_alteration_min == Approx(9.3).margin(0.051));  // 5 deg at 20 deg/min after 9.0
        CHECK(v.port_turn);
        CHECK(v.verdict == "first alteration to port");
        CHECK_FALSE(v.colreg_ok);
    }
    SECTION("starboard, large enough") {
        const TargetVerdict v = judge_target(hand_run(turn(9.0, -40.0), kFromStarboard, kNorthbound), 0);
        CHECK(*v.first_alteration_deg == Approx(-40.0).margin(1e-9));
        CHECK_FALSE(v.port_turn);
        CHECK(v.verdict == "ok");
        CHECK(v.colreg_ok);
    }
    SECTION("starboard but not readily apparent") {
        const TargetVerdict v = judge_target(hand_run(turn(9.0, -20.0), kFromStarboard, kNorthbound), 0);
        CHECK(v.verdict == "alteration too small (20 deg)");
    }
    SECTION("no alteration at all") {
        const TargetVerdict v = judge_target(hand_run(turn(99.0, -40.0), kFromStarboard, kNorthbound), 0);
        CHECK_FALSE(v.first_alteration_deg);
        CHECK(v.verdict == "no alteration");
        CHECK(v.collision == (v.min_distance_nm < 0.1));
        CHECK(v.min_distance_nm < 0.05);
    }
    SECTION("a zig-zag: the first excursion (10 deg to port) decides, not the later large one") {
        const auto zigzag = [](double t) {
            if (t < 9.0) return 0.0;
            if (t < 9.5) return 20.0 * (t - 9.0);            // to +10
            if (t < 11.0) return 10.0 - 20.0 * (t - 9.5);    // through 0 to -20
            return std::max(-20.0 - 20.0 * (t - 11.0), -45.0);
        };
        const TargetVerdict v = judge_target(hand_run(zigzag, kFromStarboard, kNorthbound), 0);
        REQUIRE(v.first_alteration_deg);
        CHECK(*v.first_alteration_deg == Approx(10.0).margin(1e-9));
        CHECK(v.port_turn);
        CHECK(v.verdict == "first alteration to port");
    }
}

TEST_CASE("the verdict judges the alteration ordered for the target, not the residual swing of an earlier one",
          "[marine][bench]") {
    // The ship swings to port at 3 deg/min (returning to its track after an earlier target,
    // the order 40 deg to port) when T1 becomes a risk (t = 8.2, heading 24.6); at that
    // instant the order becomes 40 deg to starboard, and the swing carries on to port until
    // t = 13 before the helm takes it round (20 deg/min). The actual heading goes 14.4 deg to
    // port of the one at engagement first; the order never does.
    const auto swing = [](double t) { return t <= 13.0 ? 3.0 * t : std::max(39.0 - 20.0 * (t - 13.0), -40.0); };
    SimulationResult run = hand_run(swing, kFromStarboard, kNorthbound);
    const TargetVerdict by_heading = judge_target(run, 0);  // orders = headings (the ideal helm)
    REQUIRE(by_heading.engaged_min);
    CHECK(by_heading.situation == Situation::crossing_give_way);
    const double engaged = *by_heading.engaged_min;
    INFO("engaged " << engaged << " first " << by_heading.first_alteration_deg.value_or(0.0));
    CHECK(engaged == Approx(8.2).margin(0.051));
    REQUIRE(by_heading.first_alteration_deg);
    CHECK(*by_heading.first_alteration_deg == Approx(14.4).margin(0.01));
    CHECK(by_heading.verdict == "first alteration to port");  // the swing, read as an alteration
    double heading_at_engagement = 0.0;
    for (Sample& s : run.samples) {
        if (std::abs(s.time_min - engaged) < 1e-9) heading_at_engagement = rad_to_deg(s.ship.heading_rad);
        s.psi_d_rad = deg_to_rad(s.time_min < engaged - 1e-9 ? 40.0 : -40.0);
    }
    const TargetVerdict v = judge_target(run, 0);
    CHECK(v.engaged_min == by_heading.engaged_min);
    REQUIRE(v.first_alteration_deg);
    CHECK(*v.first_alteration_deg == Approx(-40.0 - heading_at_engagement).margin(1e-9));
    CHECK(*v.first_alteration_min == Approx(engaged).margin(1e-9));
    CHECK_FALSE(v.port_turn);
    CHECK(v.verdict == "ok");
}

TEST_CASE("alterations are judged only while the target is engaged: resuming the track once it is past is none",
          "[marine][bench]") {
    // T1 crosses slowly from port (stand-on; straight CPA 0.94 nm at t = 21.2). The ship turns
    // 40 deg to starboard at t = 14 (after the action point, tcpa 8 min: t = 13.2), the range
    // opens after 1.87 nm at t = 18.4, and from t = 20 the ship swings to 40 deg port (back
    // towards its track, port of the engagement heading from t = 22.25), which closes the
    // range again to its minimum, 1.48 nm at t = 26.2 (computed with the same integration).
    BenchSettings settings;
    settings.stand_on_action_tcpa_min = 8.0;
    const auto manoeuvre = [](double t) {
        if (t <= 14.0) return 0.0;
        if (t <= 20.0) return std::max(-20.0 * (t - 14.0), -40.0);
        return std::min(-40.0 + 20.0 * (t - 20.0), 40.0);
    };
    SimulationResult run = hand_run(manoeuvre, {5.5, 3.0}, {0.0, -0.1});
    const TargetVerdict to_cpa = judge_target(run, 0, settings);
    CHECK(to_cpa.situation == Situation::crossing_stand_on);
    CHECK(to_cpa.time_of_min_min == Approx(26.2).margin(0.051));
    CHECK(to_cpa.min_distance_nm == Approx(1.48).margin(0.01));
    CHECK(to_cpa.stand_on_kept);
    CHECK(to_cpa.verdict == "port turn (Rule 17(c))");  // judged to the CPA: the return counts
    // The navigator found it past and clearing at 19 min: the return is no action for it.
    run.summary.obstacles[0].past_min = 19.0;
    const TargetVerdict v = judge_target(run, 0, settings);
    CHECK_FALSE(v.port_turn);
    REQUIRE(v.first_alteration_deg);
    CHECK(*v.first_alteration_deg == Approx(-40.0).margin(1e-9));
    CHECK(v.verdict == "ok");
    // Past only at 23 min, after the heading went 5 deg to port (22.25): a port turn while engaged.
    run.summary.obstacles[0].past_min = 23.0;
    CHECK(judge_target(run, 0, settings).verdict == "port turn (Rule 17(c))");
}

TEST_CASE("stand-on verdicts: course kept to the action point, left early, or a port turn (Rule 17(c))",
          "[marine][bench]") {
    BenchSettings settings;
    settings.stand_on_action_tcpa_min = 6.0;  // straight: tcpa = 20 - t, so the action point is t = 14
    SECTION("kept, then a starboard alteration after the action point") {
        const TargetVerdict v = judge_target(hand_run(turn(15.0, -40.0), kFromPort, kSouthbound), 0, settings);
        CHECK(v.situation == Situation::crossing_stand_on);
        REQUIRE(v.action_point_min);
        CHECK(*v.action_point_min == Approx(14.0).margin(0.11));
        CHECK(v.stand_on_kept);
        CHECK_FALSE(v.port_turn);
        CHECK(v.verdict == "ok");
    }
    SECTION("left course before the action point") {
        const TargetVerdict v = judge_target(hand_run(turn(10.0, -40.0), kFromPort, kSouthbound), 0, settings);
        CHECK_FALSE(v.stand_on_kept);
        CHECK(v.verdict == "course altered before the action point");
    }
    SECTION("a port turn after the action point, for a target on the port side") {
        const TargetVerdict v = judge_target(hand_run(turn(15.0, 40.0), kFromPort, kSouthbound), 0, settings);
        CHECK(v.stand_on_kept);
        CHECK(v.port_turn);
        CHECK(v.verdict == "port turn (Rule 17(c))");
        CHECK_FALSE(v.colreg_ok);
    }
    SECTION("leaving the course early while giving way to another target is no stand-on fault") {
        // T1 crosses from port (stand-on), T2 from starboard (give-way); a starboard turn at 10.
        const SimulationResult run = hand_run(turn(10.0, -40.0), kFromPort, kSouthbound, 40.0,
                                              {{"T2", kFromStarboard, kNorthbound, {}}});
        const TargetVerdict stand_on = judge_target(run, 0, settings);
        const TargetVerdict give_way = judge_target(run, 1, settings);
        CHECK(stand_on.situation == Situation::crossing_stand_on);
        CHECK(give_way.situation == Situation::crossing_give_way);
        CHECK_FALSE(stand_on.stand_on_kept);
        CHECK(stand_on.verdict == "- (altered early, acting for another target)");
        CHECK(stand_on.colreg_ok);
        CHECK(give_way.verdict == "ok");
        // Acting for another stand-on target (the run records the navigator's deciding
        // target) is no fault towards this one either.
        SimulationResult two = hand_run(turn(10.0, -40.0), kFromPort, kSouthbound, 40.0,
                                        {{"T2", {4.5, 5.5}, kSouthbound, {}}});
        for (Sample& s : two.samples) s.target_obstacle = 1;
        CHECK(judge_target(two, 1, settings).situation == Situation::crossing_stand_on);
        CHECK(judge_target(two, 0, settings).verdict == "- (altered early, acting for another target)");
        // Alone, the same trajectory is a stand-on fault.
        CHECK(judge_target(hand_run(turn(10.0, -40.0), kFromPort, kSouthbound), 0, settings).verdict ==
              "course altered before the action point");
    }
    SECTION("a target that never comes within detection range has no verdict") {
        const TargetVerdict v = judge_target(hand_run(turn(15.0, 40.0), {30.0, 30.0}, {0.0, 0.0}), 0, settings);
        CHECK(v.situation == Situation::no_risk);
        CHECK(v.verdict == "-");
        CHECK(v.colreg_ok);
    }
}

TEST_CASE("the stand-on action point is the COLREG rule base's own criterion, read from the rule file",
          "[marine][bench]") {
    // Hand-computed from rules/collision_avoidance_colreg.json for this collision course (dcpa 0,
    // so "dcpa is close" is 1 and "wide" 0; tcpa = 20 - t, range = sqrt(2) 0.275 tcpa): act is
    // the weighted average of yes = max(soon, near) and no = min(later, far), soon = Ramp 10 -> 6,
    // later = Ramp 6 -> 10 (min), near = Ramp 3 -> 2, far = Ramp 2 -> 3 (nm); the navigator acts
    // from act >= 0.5, i.e. from yes >= no.
    const auto ramp = [](double x, double from, double to) { return std::clamp((x - from) / (to - from), 0.0, 1.0); };
    double expected = -1.0;
    for (int k = 0; k <= 200 && expected < 0.0; ++k) {
        const double t = 0.1 * k, tcpa = 20.0 - t, range = std::sqrt(2.0) * 0.275 * tcpa;
        const double yes = std::max(ramp(tcpa, 10.0, 6.0), ramp(range, 3.0, 2.0));
        const double no = std::min(ramp(tcpa, 6.0, 10.0), ramp(range, 2.0, 3.0));
        if (yes >= no - 1e-12) expected = t;
    }
    REQUIRE(expected == Approx(12.0).margin(0.11));  // tcpa 8 min, range 3.1 nm
    SECTION("kept to the rule base's action point, then a starboard alteration") {
        const TargetVerdict v = judge_target(hand_run(turn(12.5, -40.0), kFromPort, kSouthbound), 0);
        REQUIRE(v.action_point_min);
        CHECK(*v.action_point_min == Approx(expected).margin(0.11));
        CHECK(v.stand_on_kept);
        CHECK(v.verdict == "ok");
    }
    SECTION("an alteration at t = 10 is early by the rule base, not by a crisp 12 min criterion") {
        const SimulationResult run = hand_run(turn(10.0, -40.0), kFromPort, kSouthbound);
        CHECK(judge_target(run, 0).verdict == "course altered before the action point");
        BenchSettings crisp;
        crisp.stand_on_action_tcpa_min = 12.0;  // tcpa <= 12: from t = 8
        const TargetVerdict v = judge_target(run, 0, crisp);
        REQUIRE(v.action_point_min);
        CHECK(*v.action_point_min == Approx(8.0).margin(0.11));
        CHECK(v.verdict == "ok");
    }
}

TEST_CASE("bench figures of a hand-made run: extra path, time lost, rudder travel", "[marine][bench]") {
    // Straight along the track: 11 nm in 40 min, path = distance made good.
    const SimulationResult run = hand_run(turn(99.0, 0.0), {30.0, 30.0}, {0.0, 0.0});
    const BenchRow row = bench_row(run);
    CHECK(row.extra_path_nm == Approx(0.0).margin(1e-9));
    CHECK(row.time_lost_min == Approx(0.0).margin(1e-9));
    // 400 steps of 0.02 rad.
    CHECK(row.rudder_travel_deg == Approx(400 * rad_to_deg(0.02)).epsilon(1e-9));
    REQUIRE(row.targets.size() == 1);
}

TEST_CASE("the Imazu suite: 22 cases with 1-3 targets, the nominal situations of cases 1-4, and the table files",
          "[marine][bench][imazu]") {
    const BenchReport report = run_bench(MARINE_TEST_SCENARIO_DIR "/imazu");
    REQUIRE(report.rows.size() == 22);
    std::size_t targets = 0;
    for (std::size_t i = 0; i < 22; ++i) {
        std::ostringstream name;
        name << "imazu-" << (i < 9 ? "0" : "") << i + 1;
        CHECK(report.rows[i].scenario == name.str());
        const std::size_t expected = i < 4 ? 1 : i < 11 ? 2 : 3;
        CHECK(report.rows[i].targets.size() == expected);
        targets += report.rows[i].targets.size();
        // Every target is on a collision course at the start: a risk, whatever its situation.
        for (const TargetVerdict& t : report.rows[i].targets) CHECK(t.initial_situation != Situation::no_risk);
    }
    CHECK(report.rows[0].targets[0].initial_situation == Situation::head_on);
    CHECK(report.rows[1].targets[0].initial_situation == Situation::crossing_give_way);
    CHECK(report.rows[2].targets[0].initial_situation == Situation::overtaking);
    CHECK(report.rows[3].targets[0].initial_situation == Situation::crossing_stand_on);
    // The figures docs/marine.md gives (measured with the default COLREG navigator, which
    // was not tuned on these cases): no collision and every pass at or beyond the 0.5 nm
    // safety radius in all 22; a COLREG-correct verdict on the one-on-one cases 1-4.
    for (const BenchRow& r : report.rows) {
        INFO(r.scenario << " min distance " << r.min_distance_nm.value_or(-1.0));
        CHECK_FALSE(r.collision);
        CHECK(r.clear_of_safety_radius);
    }
    for (std::size_t i = 0; i < 4; ++i) CHECK(report.rows[i].targets[0].verdict == "ok");
    // Every judged target ok, and in particular the give-way targets of 6, 12 and 14,
    // which met the starboard side only once the close-quarters helm order and its
    // prediction came in (docs/marine.md, "Imazu 6, 12, 14"): a first alteration of 100 deg
    // or more to starboard, where before it was 40 deg to port.
    std::size_t judged = 0, ok = 0;
    for (const BenchRow& r : report.rows) {
        for (const TargetVerdict& t : r.targets) {
            INFO(r.scenario << " " << t.name << ": " << t.verdict);
            if (t.verdict[0] == '-') continue;
            ++judged;
            ok += t.verdict == "ok" ? 1 : 0;
            CHECK(t.verdict == "ok");
        }
    }
    // 44 with a verdict of their own; the bench summary counts 47, adding 3 stand-on targets
    // "- (altered early, acting for another target)".
    CHECK(judged == 44);
    CHECK(ok == judged);
    std::size_t give_way = 0;
    for (std::size_t i : {5U, 11U, 13U}) {
        for (const TargetVerdict& t : report.rows[i].targets) {
            if (t.situation != Situation::crossing_give_way) continue;
            INFO(report.rows[i].scenario << " " << t.name);
            ++give_way;
            CHECK(t.verdict == "ok");
            CHECK_FALSE(t.port_turn);
            REQUIRE(t.first_alteration_deg);
            if (t.engaged_min == 0.0) CHECK(*t.first_alteration_deg <= -100.0);
        }
    }
    CHECK(give_way == 2 + 3 + 3);

    const fs::path dir = fs::path(MARINE_TEST_TMP_DIR) / "bench_imazu";
    fs::remove_all(dir);
    write_bench(report, dir);
    std::ifstream csv(dir / "results.csv");
    std::string line;
    std::getline(csv, line);
    CHECK(line.rfind("scenario,min_distance_nm,collision,clear_of_safety_radius,", 0) == 0);
    CHECK(line.find(",initial_situation,situation,") != std::string::npos);
    std::size_t lines = 0;
    while (std::getline(csv, line)) ++lines;
    CHECK(lines == targets);
    CHECK(targets == 4 * 1 + 7 * 2 + 11 * 3);
    std::stringstream md;
    md << std::ifstream(dir / "results.md").rdbuf();
    CHECK(md.str().find("| imazu-22 |") != std::string::npos);
    CHECK(md.str().find("22 scenarios: ") != std::string::npos);
    std::stringstream html;
    html << std::ifstream(dir / "index.html").rdbuf();
    for (const BenchRow& r : report.rows) {
        CHECK(html.str().find("src=\"" + r.scenario + "/trajectory.svg\"") != std::string::npos);
        CHECK(fs::exists(dir / r.scenario / "trajectory.svg"));
        CHECK(fs::exists(dir / r.scenario / "summary.json"));
    }
    fs::remove_all(dir);
}

TEST_CASE("bench rule overrides replace every scenario's rule file", "[marine][bench]") {
    BenchSettings settings;
    settings.collision_avoidance_rules = MARINE_TEST_RULES_DIR "/collision_avoidance_paper.json";
    const BenchReport paper = run_bench(MARINE_TEST_SCENARIO_DIR "/imazu", settings);
    const BenchReport own = run_bench(MARINE_TEST_SCENARIO_DIR "/imazu");
    REQUIRE(paper.runs.size() == 22);
    CHECK(paper.runs[0].scenario.collision_avoidance_rules == settings.collision_avoidance_rules);
    CHECK(own.runs[0].scenario.collision_avoidance_rules.filename() == "collision_avoidance_colreg.json");
    // Table 1 as printed does not avoid the head-on case (docs: C1 collides with it).
    CHECK(*paper.rows[0].min_distance_nm < *own.rows[0].min_distance_nm);
}

TEST_CASE("mvff bench names a bad suite folder and a bad scenario file", "[marine][bench][cli]") {
    const fs::path dir = fs::path(MARINE_TEST_TMP_DIR) / "bench_bad";
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "a.json") << R"({"own_ship": {"x": 0, "y": 0}, "waypoints": [[5, 0]],
        "obstacles": [{"x": 3, "y": 0, "legs": [{"from_min": -1, "vx": 0}]}]})";
    const std::string cmd = std::string("\"") + MVFF_EXECUTABLE + "\" bench \"" + dir.string() + "\" --out \"" +
                            (dir / "out").string() + "\" > \"" + (dir / "log").string() + "\" 2>&1";
    const int status = std::system(cmd.c_str());
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 2);
    std::stringstream log;
    log << std::ifstream(dir / "log").rdbuf();
    CHECK(log.str().find("a.json:/obstacles/0/legs/0/from_min: expected a time after 0 min") != std::string::npos);
    const std::string missing = std::string("\"") + MVFF_EXECUTABLE + "\" bench \"" + (dir / "nope").string() +
                                "\" --out \"" + (dir / "out").string() + "\" > /dev/null 2>&1";
    const int status2 = std::system(missing.c_str());
    REQUIRE(WIFEXITED(status2));
    CHECK(WEXITSTATUS(status2) == 2);
    fs::remove_all(dir);
}
