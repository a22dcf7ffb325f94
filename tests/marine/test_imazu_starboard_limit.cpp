// Imazu cases 6, 12 and 14 (a same-speed give-way target 1.04 nm abeam to starboard at the
// start, and one on the starboard bow): what alteration to starboard could pass every target
// at the 0.5 nm safety radius (docs/marine.md, "Imazu 6, 12, 14: the starboard alteration
// the navigator misses"). The reference is the avoidability oracle's turn-and-hold family
// restricted to starboard turns, flown from the first detection (t = 0 here) by the
// scenario's ship model, once with the oracle's hard heading loop (rudder saturating) and
// once with the scenario's own P helm (Kp 0.08), both with the turn ordered at once.

#include <catch2/catch.hpp>

#include <algorithm>
#include <limits>
#include <optional>
#include <string>

#include "marine/avoidability_oracle.hpp"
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
