// The COLREG navigator (rules/collision_avoidance_colreg.json + ColregNavigator): the rule
// base's decision per situation, one-on-one sweeps per situation on a seeded sample (no
// collision, every pass >= 0.5 nm, no port turn where COLREG rules it out, the stand-on ship
// keeps its course until the documented action point), and multi-target encounters in which
// the eq. (4) base with `most_threatening` steers from one target into another.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "fuzzy/io/json_loader.hpp"
#include "marine/angles.hpp"
#include "marine/colreg_navigator.hpp"
#include "marine/encounter_family.hpp"
#include "marine/sweep.hpp"

using namespace marine;

namespace {

const char* const kColreg = MARINE_TEST_RULES_DIR "/collision_avoidance_colreg.json";
const char* const kTable = MARINE_TEST_RULES_DIR "/collision_avoidance.json";

SweepOptions options_for(const char* rules, std::uint64_t seed) {
    SweepOptions o;
    o.seed = seed;
    o.encounter.track_keeping_rules = MARINE_TEST_RULES_DIR "/track_keeping.json";
    o.encounter.collision_avoidance_rules = rules;
    return o;
}

RuleEngines engines_for(const char* rules) {
    return {fuzzy::load_engine(MARINE_TEST_RULES_DIR "/track_keeping.json"),
            fuzzy::load_engine(rules)};
}

}  // namespace

TEST_CASE("COLREG rule base: turn side and action per situation", "[marine][colreg]") {
    ColregNavigator nav(fuzzy::load_engine(kColreg), {}, 1, 0.5);
    SECTION("give-way (head-on, crossing from starboard): act now, >= 30 deg, starboard only") {
        for (Situation s : {Situation::head_on, Situation::crossing_give_way}) {
            const ColregDecision d = nav.decide(s, 20.0, 4.5, 0.2);
            CHECK(d.act == Approx(1.0));
            CHECK(d.alteration_deg >= 30.0);
            CHECK(d.starboard == Approx(1.0));
            CHECK(d.port <= 0.1);
        }
    }
    SECTION("stand-on (crossing from port): keep course until the action point, never to port") {
        // Far and late: keep course and speed (Rule 17(a)(i)).
        CHECK(nav.decide(Situation::crossing_stand_on, 20.0, 4.5, 0.2).act == Approx(0.0));
        CHECK(nav.decide(Situation::crossing_stand_on, 10.0, 3.0, 0.2).act == Approx(0.0));
        // Close in time or range with a close CPA: act (Rule 17(a)(ii), (b)).
        CHECK(nav.decide(Situation::crossing_stand_on, 6.0, 4.0, 0.2).act == Approx(1.0));
        CHECK(nav.decide(Situation::crossing_stand_on, 20.0, 2.0, 0.2).act == Approx(1.0));
        // A wide CPA needs no action even when near.
        CHECK(nav.decide(Situation::crossing_stand_on, 5.0, 1.9, 1.3).act == Approx(0.0));
        const ColregDecision d = nav.decide(Situation::crossing_stand_on, 5.0, 2.0, 0.2);
        CHECK(d.port == Approx(0.0));  // Rule 17(c)
        CHECK(d.starboard == Approx(1.0));
        CHECK(d.alteration_deg >= 30.0);
    }
    SECTION("overtaking: either side; overtaken: stands on, starboard preferred") {
        const ColregDecision d = nav.decide(Situation::overtaking, 20.0, 3.0, 0.2);
        CHECK(d.act == Approx(1.0));
        CHECK(d.port == Approx(1.0));
        CHECK(d.starboard == Approx(1.0));
        const ColregDecision e = nav.decide(Situation::overtaken, 20.0, 4.0, 0.2);
        CHECK(e.act == Approx(0.0));
        CHECK(e.starboard > e.port);
    }
    SECTION("no risk: no action") {
        CHECK(nav.decide(Situation::no_risk, 20.0, 4.0, 2.5).act == Approx(0.0));
    }
}

TEST_CASE("one-on-one sweeps: no collision, passes >= 0.5 nm, COLREG turn sides",
          "[marine][colreg][sweep]") {
    const RuleEngines engines = engines_for(kColreg);
    // Tuned on seeds 3 and 11 (docs/marine.md); this seed was not used for tuning.
    SweepOptions o = options_for(kColreg, 20261218);
    for (Situation family : {Situation::head_on, Situation::crossing_give_way,
                             Situation::crossing_stand_on, Situation::overtaking,
                             Situation::overtaken}) {
        o.family = family;
        int runs = 0, stand_on_checked = 0;
        for (std::size_t i = 0; i < 60; ++i) {
            const Scenario sc = sweep_scenario(o, i);
            REQUIRE(sc.obstacles.size() == 1);
            const SimulationResult r = simulate(sc, engines);
            INFO(to_string(family) << " encounter " << i);
            REQUIRE(r.summary.min_distance_nm.has_value());
            CHECK(*r.summary.min_distance_nm >= 0.5);
            const TurnVerdict v = turn_verdict(r);
            CHECK(v.max_forbidden_port_deg <= 1.0);
            CHECK(v.max_ruled_out_port_deg <= 1.0);
            CHECK(v.max_last_resort_port_deg <= 1.0);
            if (family != Situation::overtaking && family != Situation::overtaken && v.first_side != 0) {
                CHECK(v.first_side == -1);  // the first alteration is to starboard
            }
            if (family == Situation::crossing_give_way || family == Situation::head_on) {
                // Rule 8: readily apparent.
                CHECK(v.max_starboard_deg >= 29.9);
            }
            if (family == Situation::crossing_stand_on) {
                // Until the first alteration the target was far (range > 3 nm) or late (more
                // than 10 min to the CPA): the documented action point.
                const auto first = std::find_if(r.samples.begin(), r.samples.end(), [](const Sample& s) {
                    return std::abs(rad_to_deg(s.psi_ca_rad)) > 1.0;
                });
                if (first != r.samples.end() && first != r.samples.begin()) {
                    const Sample& s = *std::prev(first);
                    const Kinematics own{{s.ship.x_nm, s.ship.y_nm},
                                         {s.ship.surge_nm_per_min * std::cos(s.ship.heading_rad),
                                          s.ship.surge_nm_per_min * std::sin(s.ship.heading_rad)}};
                    const ObstacleSpec& ob = sc.obstacles[0];
                    const RelativeGeometry g = relative_geometry(
                        own, s.ship.heading_rad, {ob.position_at(s.time_min), ob.velocity_nm_per_min});
                    CHECK((g.tcpa_min <= 10.0 + 1e-9 || g.range_nm <= 3.0 + 1e-9));
                    CHECK(g.range_nm < 5.0);
                    ++stand_on_checked;
                }
            }
            ++runs;
        }
        CHECK(runs == 60);
        if (family == Situation::crossing_stand_on) CHECK(stand_on_checked >= 50);
    }
}

TEST_CASE("several targets: the table base steers from one into another, the COLREG one does not",
          "[marine][colreg][multi]") {
    const RuleEngines table = engines_for(kTable);
    const RuleEngines colreg = engines_for(kColreg);
    const SweepOptions o = options_for(kTable, 7);
    int steered_into_another = 0;
    for (std::size_t i = 0; i < 1200; ++i) {
        const Scenario sc = sweep_scenario(o, i);
        if (sc.obstacles.size() < 2) continue;
        const SimulationResult t = simulate(sc, table);
        if (!t.summary.collision) continue;
        // The obstacle hit, and the one the table navigator was following 3 min before.
        std::size_t hit = 0;
        for (std::size_t k = 1; k < t.summary.obstacles.size(); ++k) {
            if (t.summary.obstacles[k].min_distance_nm < t.summary.obstacles[hit].min_distance_nm) hit = k;
        }
        const double t_hit = t.summary.obstacles[hit].time_of_min_min;
        int followed = -1;
        for (const Sample& s : t.samples) {
            if (s.time_min <= t_hit - 3.0 && s.target_obstacle >= 0) followed = s.target_obstacle;
        }
        if (followed < 0 || static_cast<std::size_t>(followed) == hit) continue;
        ++steered_into_another;
        Scenario c = sc;
        c.collision_avoidance_rules = kColreg;
        const SimulationResult r = simulate(c, colreg);
        INFO("seed 7 encounter " << i << ": table base hit O" << hit + 1 << " while following O"
                                  << followed + 1 << "; COLREG base min " << *r.summary.min_distance_nm);
        CHECK_FALSE(r.summary.collision);
        CHECK(r.summary.clear_of_safety_radius);
    }
    // The family is not empty: the comparison means something.
    CHECK(steered_into_another >= 3);
}

TEST_CASE("COLREG navigator: a candidate's pass is predicted along the turning arc",
          "[marine][colreg][prediction]") {
    // Own ship at the origin heading 0 at 0.3 nm/min turns to -90 deg at 30 deg/min: a quarter
    // circle of radius R = 0.3 / (pi / 6) = 0.573 nm about (0, -R), then south along x = R.
    const double speed = 0.3, rate = 30.0, radius = speed / deg_to_rad(rate);
    OwnShipState own;
    own.kinematics = {{0.0, 0.0}, {speed, 0.0}};
    own.heading_rad = 0.0;
    const auto pass = [&](const Eigen::Vector2d& at) {
        return ColregNavigator::predicted_pass_nm(own, speed, deg_to_rad(-90.0), {at, {0.0, 0.0}}, rate, 30.0);
    };
    // A still target at the centre: R all through the turn (the chords of at most 20 deg
    // cut inside the arc by at most R (1 - cos 10 deg)), more afterwards.
    CHECK(pass({0.0, -radius}) <= radius + 1e-9);
    CHECK(pass({0.0, -radius}) >= radius * std::cos(deg_to_rad(10.0)) - 1e-9);
    // A target on the arc, 45 deg into the turn: the turn runs into it. Keeping the old
    // velocity through the 3 min turn would predict 0.17 nm, jumping to the new one 0.41.
    const Eigen::Vector2d on_arc(radius * std::sin(deg_to_rad(45.0)), -radius * (1.0 - std::cos(deg_to_rad(45.0))));
    CHECK(pass(on_arc) <= radius * (1.0 - std::cos(deg_to_rad(10.0))) + 1e-9);
    // No turn: the straight line's CPA.
    CHECK(ColregNavigator::predicted_pass_nm(own, speed, 0.0, {{2.0, 0.5}, {0.0, 0.0}}, rate, 30.0) ==
          Approx(0.5).margin(1e-12));
}

TEST_CASE("COLREG navigator: the alteration ramps, psi_d has no jump beyond the ramp",
          "[marine][colreg][gate]") {
    const Scenario sc = load_scenario(std::string(MARINE_TEST_SCENARIO_DIR) + "/C1-head-on.json");
    REQUIRE(sc.collision_avoidance_rules.filename() == "collision_avoidance_colreg.json");
    const SimulationResult r = simulate(sc);
    const double dt_outer = sc.dt_min * sc.outer_every;
    bool altered = false;
    for (std::size_t i = 1; i < r.samples.size(); ++i) {
        const Sample& a = r.samples[i - 1];
        const Sample& b = r.samples[i];
        if (b.time_min - a.time_min > dt_outer * 1.01) continue;  // the final sample
        const double step = sc.avoidance.colreg_offset_rate_deg_per_min * dt_outer;
        // A release hands the offset to the reference course: psi_ca drops to 0 there, psi_d
        // does not move.
        if (!(a.avoiding && b.psi_ca_rad == 0.0 && !b.returning)) {
            CHECK(std::abs(rad_to_deg(b.psi_ca_rad - a.psi_ca_rad)) <= step + 1e-9);
        }
        const double dpsi_d = std::abs(rad_to_deg(angle_diff_rad(b.psi_d_rad, a.psi_d_rad)));
        const double dpsi_tk = std::abs(rad_to_deg(angle_diff_rad(b.psi_tk_rad, a.psi_tk_rad)));
        CHECK(dpsi_d <= dpsi_tk + step + 10.0);
        if (rad_to_deg(b.psi_ca_rad) < -29.0) altered = true;
    }
    CHECK(altered);  // C1 head-on: at least 30 deg to starboard
    CHECK(*r.summary.min_distance_nm >= 0.5);
}

TEST_CASE("COLREG navigator: the return after a large alteration turns back the way it chose",
          "[marine][colreg][return]") {
    // Encounter 7436 of `mvff sweep --seed 1` (exported with --export --index 7436): released
    // after alterations of 105-120 deg to starboard, the blend took the desired heading round
    // by port faster than the helm turns the ship; the heading error passed 180 deg and the
    // course controller turned to starboard instead, a full circle (heading span 390 deg).
    const Scenario sc = load_scenario(std::string(MARINE_TEST_DATA_DIR) + "/sweep-1-7436.json");
    const SimulationResult r = simulate(sc);
    CHECK(r.summary.heading_span_deg < 360.0);
    CHECK(*r.summary.min_distance_nm >= sc.safety_radius_nm);
}
