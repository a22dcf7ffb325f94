// The COLREG navigator's close-quarters helm order (docs/marine.md, "The close-quarters helm
// order"): its turn prediction against the ship model flown under it, and when the order is
// given, held and handed back.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "marine/angles.hpp"
#include "marine/close_quarters_helm.hpp"
#include "marine/colreg_navigator.hpp"
#include "marine/scenario.hpp"
#include "marine/ship_model.hpp"
#include "marine/simulator.hpp"

using namespace marine;

namespace {

// The ship flown as the simulator flies it under the order: the helm's command at every
// inner step of 0.01 min, from straight running at the steady speed; positions every 0.1 min.
struct Flown {
    std::vector<Eigen::Vector2d> track;
    std::vector<ShipState> states;
};

Flown fly(const CloseQuartersHelm& helm, double turn_deg, double minutes) {
    const ShipModel model(helm.ship());
    ShipState s;
    s.surge_nm_per_min = helm.ship().steady_speed_nm_per_min();
    const double desired = deg_to_rad(turn_deg);
    Flown f;
    const int samples = static_cast<int>(std::lround(minutes / 0.1));
    for (int j = 0; j <= samples; ++j) {
        f.track.emplace_back(s.x_nm, s.y_nm);
        f.states.push_back(s);
        for (int i = 0; i < 10; ++i) {
            model.step(s, helm.rudder_command_rad(desired, s.heading_rad, s.yaw_rate_rad_per_min), 0.01);
        }
    }
    return f;
}

double max_gap_nm(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b,
                  std::size_t offset = 0) {
    double gap = 0.0;
    for (std::size_t j = 0; j < a.size() && j + offset < b.size(); ++j) {
        gap = std::max(gap, (a[j] - (b[j + offset] - b[offset])).norm());
    }
    return gap;
}

}  // namespace

TEST_CASE("close-quarters helm: the predicted turn is the ship's own under the order",
          "[marine][colreg][close_quarters]") {
    const CloseQuartersHelm helm(ShipParameters{}, CloseQuartersHelmSettings{});
    for (const double turn : {-60.0, -95.0, -120.0, -165.0, 75.0}) {
        INFO("turn " << turn);
        const Flown flown = fly(helm, turn, 10.0);
        const std::vector<Eigen::Vector2d> predicted = helm.predicted_track_nm(0.0, 0.0, deg_to_rad(turn), 10.0);
        REQUIRE(predicted.size() == flown.track.size());
        // Over 10 min (2.7 nm sailed), within 0.01 nm (measured 0.003-0.007): the profiles
        // are flown by the same model and helm, at twice the step and 10 deg apart.
        CHECK(max_gap_nm(predicted, flown.track) < 0.01);
        // The arc at the navigator's 20 deg/min is far off: the prediction this replaces.
        OwnShipState own;
        own.kinematics = {{0.0, 0.0}, {helm.ship().steady_speed_nm_per_min(), 0.0}};
        const Eigen::Vector2d at_2_min = flown.track[20];
        CHECK(ColregNavigator::predicted_pass_nm(own, own.kinematics.velocity_nm_per_min.norm(),
                                                 deg_to_rad(turn), {at_2_min, {0.0, 0.0}}, 20.0, 30.0) > 0.05);
    }
    // Ordered in the middle of the swing (1 min into a 120 deg turn to starboard, 50 deg
    // made): the prediction picks the swing up where it is (within 0.01 nm; measured 0.004),
    // where one from rest would be 0.1 nm off.
    const Flown whole = fly(helm, -120.0, 10.0);
    const ShipState& mid = whole.states[10];
    const double remaining = deg_to_rad(-120.0) - mid.heading_rad;
    CHECK(rad_to_deg(mid.yaw_rate_rad_per_min) < -40.0);
    const std::vector<Eigen::Vector2d> rest =
        helm.predicted_track_nm(mid.heading_rad, mid.yaw_rate_rad_per_min, remaining, 9.0);
    CHECK(max_gap_nm(rest, whole.track, 10) < 0.01);
    const std::vector<Eigen::Vector2d> from_rest = helm.predicted_track_nm(mid.heading_rad, 0.0, remaining, 9.0);
    CHECK(max_gap_nm(from_rest, whole.track, 10) > 0.05);
}

TEST_CASE("close-quarters helm: hard over, met without overshoot, handed back once steady",
          "[marine][colreg][close_quarters]") {
    const CloseQuartersHelm helm(ShipParameters{}, CloseQuartersHelmSettings{});
    const double max_rudder = deg_to_rad(helm.ship().max_rudder_deg);
    CHECK(helm.rudder_command_rad(deg_to_rad(-100.0), 0.0, 0.0) == Approx(-max_rudder));
    CHECK(helm.rudder_command_rad(deg_to_rad(100.0), 0.0, 0.0) == Approx(max_rudder));
    // Swinging at 57 deg/min with 20 deg to go: the loop already meets the swing.
    CHECK(helm.rudder_command_rad(deg_to_rad(-20.0), 0.0, deg_to_rad(-57.0)) > 0.0);
    const Flown flown = fly(helm, -120.0, 8.0);
    double least = 0.0;
    for (const ShipState& s : flown.states) least = std::min(least, rad_to_deg(s.heading_rad));
    CHECK(least > -121.0);
    CHECK(helm.settled(deg_to_rad(-120.0) - flown.states.back().heading_rad, flown.states.back().yaw_rate_rad_per_min));
    CHECK_FALSE(helm.settled(deg_to_rad(3.0), 0.0));
    CHECK_FALSE(helm.settled(0.0, deg_to_rad(3.0)));
}

TEST_CASE("close-quarters helm order: given only for a large alteration at close quarters",
          "[marine][colreg][close_quarters]") {
    const auto scenario = [](const std::string& name) {
        return load_scenario(std::string(MARINE_TEST_SCENARIO_DIR) + "/imazu/" + name + ".json");
    };
    SECTION("Imazu 6: 1.04 nm abeam at the start, ordered hard a-starboard at once, handed back once steady") {
        const Scenario sc = scenario("imazu-06");
        const SimulationResult r = simulate(sc);
        REQUIRE(r.samples.size() > 100);
        const Sample& first = r.samples.front();
        CHECK(first.close_quarters_helm);
        CHECK(rad_to_deg(first.psi_ca_rad) <= -100.0);
        std::size_t end = 0;
        while (end < r.samples.size() && r.samples[end].close_quarters_helm) ++end;
        REQUIRE(end < r.samples.size());
        double hardest = 0.0;
        for (std::size_t k = 0; k < end; ++k) hardest = std::min(hardest, r.samples[k].ship.rudder_rad);
        CHECK(rad_to_deg(hardest) == Approx(-sc.ship.max_rudder_deg));
        // Handed back steady on the ordered heading; the course controller steers from there.
        const Sample& back = r.samples[end];
        CHECK(std::abs(rad_to_deg(angle_diff_rad(back.psi_d_rad, back.ship.heading_rad))) < 2.5);
        CHECK(std::abs(rad_to_deg(back.ship.yaw_rate_rad_per_min)) < 2.5);
        for (std::size_t k = end; k < r.samples.size(); ++k) CHECK_FALSE(r.samples[k].close_quarters_helm);
        CHECK(r.summary.clear_of_safety_radius);
    }
    SECTION("Imazu 2: a give-way crossing met at 8.5 nm, an ordinary 30 deg alteration: no order") {
        const SimulationResult r = simulate(scenario("imazu-02"));
        for (const Sample& s : r.samples) CHECK_FALSE(s.close_quarters_helm);
        CHECK(r.summary.clear_of_safety_radius);
    }
    SECTION("without the order (close quarters set below the range, or turns above 180 deg) case 6 goes to port") {
        for (const bool by_range : {true, false}) {
            Scenario sc = scenario("imazu-06");
            if (by_range) {
                sc.avoidance.close_quarters_nm = 0.5;
            } else {
                sc.avoidance.close_quarters_turn_deg = 181.0;
            }
            const SimulationResult r = simulate(sc);
            bool ordered = false;
            for (const Sample& s : r.samples) ordered = ordered || s.close_quarters_helm;
            CHECK_FALSE(ordered);
            CHECK(rad_to_deg(r.samples[1].psi_ca_rad) > 0.0);  // the port alteration of before
        }
    }
}

TEST_CASE("close-quarters helm: a sweep's shared helm is used only for the ship it was built for",
          "[marine][colreg][close_quarters]") {
    const Scenario sc = load_scenario(std::string(MARINE_TEST_SCENARIO_DIR) + "/imazu/imazu-06.json");
    const RuleEngines engines = load_rule_engines(sc);
    const SimulationResult own = simulate(sc, engines);
    const auto same = std::make_shared<const CloseQuartersHelm>(sc.ship, sc.avoidance.close_quarters_helm);
    // A helm for a ship with a 20 deg rudder would predict (and fly) slower turns: were it
    // used, the run would differ.
    ShipParameters small_rudder = sc.ship;
    small_rudder.max_rudder_deg = 20.0;
    const auto other = std::make_shared<const CloseQuartersHelm>(small_rudder, sc.avoidance.close_quarters_helm);
    for (const auto& helm : {same, other}) {
        const SimulationResult r = simulate(sc, engines, helm);
        REQUIRE(r.samples.size() == own.samples.size());
        bool equal = true;
        for (std::size_t k = 0; k < r.samples.size(); ++k) {
            equal = equal && r.samples[k].ship.x_nm == own.samples[k].ship.x_nm &&
                    r.samples[k].ship.y_nm == own.samples[k].ship.y_nm;
        }
        CHECK(equal);
    }
    const auto predicted = [](const CloseQuartersHelm& h) { return h.predicted_track_nm(0.0, 0.0, deg_to_rad(-105.0), 3.0).back(); };
    CHECK((predicted(*same) - predicted(*other)).norm() > 0.05);
}
