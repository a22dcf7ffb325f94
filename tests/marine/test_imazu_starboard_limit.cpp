// Imazu cases 6, 12 and 14 (a same-speed give-way target 1.04 nm abeam to starboard at the
// start, and one on the starboard bow): what alteration to starboard could pass every target
// at the 0.5 nm safety radius (docs/marine.md, "Imazu 6, 12, 14: the starboard alteration
// that needs the helm hard over"). The reference is the avoidability oracle's turn-and-hold family
// restricted to starboard turns, flown from the first detection (t = 0 here) by the
// scenario's ship model, once with the oracle's hard heading loop (rudder saturating) and
// once with the scenario's own P helm (Kp 0.08), both with the turn ordered at once.

#include <catch2/catch.hpp>

#include <algorithm>
#include <limits>
#include <optional>
#include <string>

#include "marine/avoidability_oracle.hpp"
#include "marine/bench.hpp"
#include "marine/scenario.hpp"
#include "marine/simulator.hpp"

using namespace marine;

namespace {

struct SideFigures {
    double starboard_best_nm = 0.0, starboard_best_turn_deg = 0.0;
    std::optional<double> smallest_starboard_clear_deg;  ///< least |turn| held to the end reaching 0.5 nm
    double port_best_nm = 0.0;
};

SideFigures by_side(const SimulationResult& run, const OracleSettings& settings, double safety_nm) {
    SideFigures f;
    for (double turn = -settings.heading_step_deg; turn >= -180.0 - 1e-9; turn -= settings.heading_step_deg) {
        for (double hold : settings.holds_min) {
            const double cpa = oracle_manoeuvre_cpa_nm(run, turn, hold, settings);
            if (cpa > f.starboard_best_nm) {
                f.starboard_best_nm = cpa;
                f.starboard_best_turn_deg = turn;
            }
            if (cpa >= safety_nm && !f.smallest_starboard_clear_deg) f.smallest_starboard_clear_deg = -turn;
        }
    }
    for (double turn = settings.heading_step_deg; turn <= 180.0 + 1e-9; turn += settings.heading_step_deg) {
        for (double hold : settings.holds_min) f.port_best_nm = std::max(f.port_best_nm, oracle_manoeuvre_cpa_nm(run, turn, hold, settings));
    }
    return f;
}

}  // namespace

TEST_CASE("Imazu 6, 12, 14: a starboard alteration reaches the safety radius only if large and at once",
          "[marine][oracle][imazu]") {
    for (const std::string name : {"imazu-06", "imazu-12", "imazu-14"}) {
        INFO(name);
        const Scenario sc = load_scenario(MARINE_TEST_SCENARIO_DIR "/imazu/" + name + ".json");
        const SimulationResult run = simulate(sc);
        const OracleResult oracle = avoidability_oracle(run);
        CHECK(oracle.detection_min == 0.0);

        // Hard helm: starboard works from 65 deg on, best 0.73 nm (165 deg); port 1.02 nm.
        const SideFigures hard = by_side(run, OracleSettings{}, sc.safety_radius_nm);
        CHECK(oracle.best_cpa_nm == Approx(std::max(hard.starboard_best_nm, hard.port_best_nm)).margin(1e-12));
        CHECK(hard.starboard_best_nm == Approx(0.727).margin(0.005));
        CHECK(hard.starboard_best_turn_deg == -165.0);
        REQUIRE(hard.smallest_starboard_clear_deg);
        CHECK(*hard.smallest_starboard_clear_deg == 65.0);
        CHECK(hard.port_best_nm == Approx(1.023).margin(0.005));

        // The scenario's own helm: only 110 deg or more to starboard, ordered at t = 0, gets
        // to 0.5 nm (0.52 at the navigator's largest alteration, 120 deg; 0.59 nm at 180).
        OracleSettings own_helm;
        own_helm.kp = sc.controller.kp;
        own_helm.kd_min = sc.controller.kd_min;
        const SideFigures helm = by_side(run, own_helm, sc.safety_radius_nm);
        CHECK(helm.starboard_best_nm == Approx(0.590).margin(0.005));
        REQUIRE(helm.smallest_starboard_clear_deg);
        CHECK(*helm.smallest_starboard_clear_deg == 110.0);
        CHECK(oracle_manoeuvre_cpa_nm(run, -120.0, std::numeric_limits<double>::infinity(), own_helm) ==
              Approx(0.518).margin(0.005));
        CHECK(oracle_manoeuvre_cpa_nm(run, -40.0, std::numeric_limits<double>::infinity(), own_helm) <
              sc.safety_radius_nm);
    }
}

TEST_CASE("the hard-helm Imazu variant: same encounters, 22 of 22 clear and every judged target COLREG-ok",
          "[marine][bench][imazu]") {
    // marine/scenarios/imazu-hard-helm/: the standard suite with the oracle's heading loop
    // (kp 1.0, kd 0.45 min) and the navigator's turn prediction at 60 deg/min, about the
    // 57 deg/min this ship reaches hard over. Nothing else may differ.
    const BenchReport hard = run_bench(MARINE_TEST_SCENARIO_DIR "/imazu-hard-helm");
    const BenchReport standard = run_bench(MARINE_TEST_SCENARIO_DIR "/imazu");
    REQUIRE(hard.runs.size() == 22);
    REQUIRE(standard.runs.size() == 22);
    std::size_t judged = 0;
    for (std::size_t i = 0; i < 22; ++i) {
        const Scenario& h = hard.runs[i].scenario;
        const Scenario& s = standard.runs[i].scenario;
        INFO(h.name);
        CHECK(h.name == s.name);
        CHECK(h.start_nm == s.start_nm);
        CHECK(h.waypoints == s.waypoints);
        CHECK(h.speed_nm_per_min == s.speed_nm_per_min);
        CHECK(h.safety_radius_nm == s.safety_radius_nm);
        REQUIRE(h.obstacles.size() == s.obstacles.size());
        for (std::size_t k = 0; k < h.obstacles.size(); ++k) {
            CHECK(h.obstacles[k].position_nm == s.obstacles[k].position_nm);
            CHECK(h.obstacles[k].velocity_nm_per_min == s.obstacles[k].velocity_nm_per_min);
        }
        CHECK(h.controller.kp == 1.0);
        CHECK(h.controller.kd_min == 0.45);
        CHECK(s.controller.kp == 0.08);
        CHECK(h.avoidance.predicted_turn_rate_deg_per_min == 60.0);

        const BenchRow& row = hard.rows[i];
        CHECK_FALSE(row.collision);
        CHECK(row.clear_of_safety_radius);
        for (const TargetVerdict& t : row.targets) {
            INFO(t.name << ": " << t.verdict);
            if (t.verdict[0] != '-') ++judged;
            CHECK(t.verdict == (t.verdict[0] == '-' ? t.verdict : std::string("ok")));
        }
    }
    // 41 with a verdict of their own; the bench summary counts 44, adding 3 stand-on targets
    // "- (altered early, acting for another target)". (42 before the navigator's
    // close-quarters order: case 14's T3 no longer becomes a risk.)
    CHECK(judged == 41);
    // The standard suite (the P helm, with the navigator's close-quarters helm order) now
    // takes starboard in the three cases too; before that order it took 40 deg to port.
    for (std::size_t i : {5u, 11u, 13u}) {
        for (const TargetVerdict& t : standard.rows[i].targets) {
            if (t.situation == Situation::crossing_give_way) CHECK(t.verdict == "ok");
        }
    }
}
