#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "fuzzy/io/json_loader.hpp"
#include "marine/angles.hpp"
#include "marine/collision_geometry.hpp"
#include "marine/course_controller.hpp"
#include "marine/track_keeping.hpp"

using namespace marine;
using Eigen::Vector2d;

TEST_CASE("angle wrapping and the smallest signed difference", "[marine][angles]") {
    CHECK(wrap_deg(190.0) == Approx(-170.0));
    CHECK(wrap_deg(-180.0) == Approx(180.0));
    CHECK(wrap_deg(540.0) == Approx(180.0));
    CHECK(rad_to_deg(angle_diff_rad(deg_to_rad(179.0), deg_to_rad(-179.0))) == Approx(-2.0));
    CHECK(rad_to_deg(angle_diff_rad(deg_to_rad(-179.0), deg_to_rad(179.0))) == Approx(2.0));
    CHECK(deg_to_rad(180.0) == Approx(pi));
}

TEST_CASE("the wraps' shortcuts give std::remainder's result bit for bit", "[marine][angles]") {
    // The reference: what the wraps computed before the shortcuts.
    const auto reference = [](double x, double turn) {
        double w = std::remainder(x, turn);
        if (w <= -turn / 2) w += turn;
        return w;
    };
    for (const double turn : {360.0, 2.0 * pi}) {
        std::vector<double> angles;
        for (const double k : {-3.0, -2.0, -1.5, -1.0, -0.5, 0.0, 0.5, 1.0, 1.5, 2.0, 3.0}) {
            const double x = k * turn;
            angles.insert(angles.end(), {x, std::nextafter(x, -1e300), std::nextafter(x, 1e300)});
        }
        std::mt19937_64 random(42);
        std::uniform_real_distribution<double> uniform(-3.5 * turn, 3.5 * turn);
        for (int i = 0; i < 200000; ++i) angles.push_back(uniform(random));
        for (const double x : angles) {
            INFO("x = " << x << ", turn " << turn);
            const double got = turn == 360.0 ? wrap_deg(x) : wrap_rad(x);
            const double expected = reference(x, turn);
            REQUIRE(std::memcmp(&got, &expected, sizeof got) == 0);
        }
    }
}

TEST_CASE("course controller: P law, wrap-around, PID extension", "[marine][controller]") {
    CourseController p;
    // 10 deg error to port -> 0.08 * 10 deg = 0.8 deg of port rudder.
    CHECK(rad_to_deg(p.rudder_command_rad(deg_to_rad(10.0), 0.0, 0.0, 0.01)) == Approx(0.8));
    // Desired 179, heading -179: 2 deg clockwise... i.e. -2 deg, not +358.
    CHECK(rad_to_deg(p.rudder_command_rad(deg_to_rad(179.0), deg_to_rad(-179.0), 0.0, 0.01)) ==
          Approx(-0.16));
    CourseControllerSettings s;
    s.kp = 0.0;
    s.ki_per_min = 1.0;
    s.kd_min = 0.25;
    CourseController pid(s);
    double cmd = 0.0;
    for (int i = 0; i < 10; ++i) cmd = pid.rudder_command_rad(0.1, 0.0, 0.2, 0.1);
    CHECK(cmd == Approx(1.0 * 0.1 * 0.1 * 10 - 0.25 * 0.2));  // integral 0.1 minus derivative 0.05
}

TEST_CASE("leg geometry: signed cross-track positive to the left", "[marine][track]") {
    const LegGeometry g = leg_geometry({10, 10}, {60, 60}, {15, 25});
    CHECK(g.cross_track_nm == Approx(10.0 / std::sqrt(2.0)));  // (15,25) is left of y = x
    CHECK(g.along_track_nm == Approx(20.0 / std::sqrt(2.0)));
    CHECK(g.length_nm == Approx(50.0 * std::sqrt(2.0)));
    CHECK(leg_geometry({10, 10}, {60, 10}, {40, 9}).cross_track_nm == Approx(-1.0));
}

TEST_CASE("encounter geometry and sign conventions on the paper's cases", "[marine][geometry]") {
    const Kinematics own{{37, 10}, {0.275, 0}};
    SECTION("C1 head-on: dead ahead, coming towards us") {
        const Kinematics obs{{40, 10}, {-0.13, 0}};
        const Encounter e = encounter_geometry(own, 0.0, obs, PhiReading::course);
        CHECK(e.range_nm == Approx(3.0));
        CHECK(e.relative_speed_nm_per_min == Approx(0.405));
        CHECK(e.theta_deg == Approx(0.0));
        CHECK(std::abs(e.phi_deg) == Approx(180.0));  // moving towards -x
        CHECK(encounter_geometry(own, 0.0, obs, PhiReading::from).phi_deg == Approx(0.0).margin(1e-9));
        CHECK(e.tcpa_min == Approx(3.0 / 0.405));
        CHECK(e.dcpa_nm == Approx(0.0).margin(1e-9));
    }
    SECTION("C2 right front: theta negative (starboard)") {
        const Kinematics obs{{42, 9}, {-0.01, 0.02}};
        const Encounter e = encounter_geometry(own, 0.0, obs, PhiReading::course);
        CHECK(e.theta_deg == Approx(-rad_to_deg(std::atan2(1.0, 5.0))));
    }
    SECTION("C7 left side: theta positive, moving to starboard") {
        const Kinematics obs{{40, 12}, {0, -0.08}};
        const Encounter e = encounter_geometry(own, 0.0, obs, PhiReading::course);
        CHECK(e.theta_deg == Approx(rad_to_deg(std::atan2(2.0, 3.0))));
        CHECK(e.phi_deg == Approx(-90.0));
        CHECK(encounter_geometry(own, 0.0, obs, PhiReading::from).phi_deg == Approx(90.0));
    }
    SECTION("bearing is relative to the heading") {
        const Kinematics obs{{37, 12}, {0, 0}};
        // Heading north (90 deg), an obstacle to the north is dead ahead.
        const Kinematics own_n{{37, 10}, {0, 0.275}};
        CHECK(encounter_geometry(own_n, deg_to_rad(90), obs, PhiReading::course).theta_deg ==
              Approx(0.0).margin(1e-9));
        // Static obstacle: course readings use the relative motion (towards the stern).
        CHECK(std::abs(encounter_geometry(own_n, deg_to_rad(90), obs, PhiReading::course).phi_deg) ==
              Approx(180.0));
    }
    SECTION("CPA of a crossing obstacle") {
        // Obstacle 2 nm ahead, 1 nm to port, same velocity: no relative motion.
        const Kinematics obs{{39, 11}, {0.275, 0}};
        const Encounter e = encounter_geometry(own, 0.0, obs, PhiReading::course);
        CHECK(e.tcpa_min == 0.0);
        CHECK(e.dcpa_nm == Approx(std::sqrt(5.0)));
        // Obstacle crossing at right angles: own reaches (41,10) at t = 4/0.275.
        const double t = 4.0 / 0.275;
        const Kinematics cross{{41, 10 - 0.1 * t}, {0, 0.1}};
        const Encounter c = encounter_geometry(own, 0.0, cross, PhiReading::course);
        CHECK(c.tcpa_min == Approx(t));
        CHECK(c.dcpa_nm == Approx(0.0).margin(1e-9));
    }
}

TEST_CASE("track keeping: danger escape, modes and waypoint switching", "[marine][track]") {
    TrackKeeper keeper(fuzzy::load_engine(MARINE_TEST_RULES_DIR "/track_keeping.json"), {});
    SECTION("danger region: straight at the track, whatever S") {
        const TrackKeepingOutput out = keeper.evaluate({15, 25}, {10, 10}, {60, 60});
        CHECK(out.region == Region::danger);
        CHECK(out.alpha == 0.0);
        CHECK(out.beta == 1.0);
        CHECK(rad_to_deg(out.heading_rad) == Approx(-45.0));
    }
    SECTION("safe region: S = Max heads for the waypoint, S = 0 for the track") {
        TrackKeepingSettings s;
        s.mode_s = 10;
        TrackKeeper to_wp(fuzzy::load_engine(MARINE_TEST_RULES_DIR "/track_keeping.json"), s);
        const TrackKeepingOutput a = to_wp.evaluate({20, 13}, {10, 10}, {60, 10});
        CHECK(a.region == Region::safe);
        CHECK(rad_to_deg(a.heading_rad) == Approx(-rad_to_deg(std::atan2(3.0, 40.0))));
        s.mode_s = 0;
        TrackKeeper to_track(fuzzy::load_engine(MARINE_TEST_RULES_DIR "/track_keeping.json"), s);
        CHECK(rad_to_deg(to_track.evaluate({20, 13}, {10, 10}, {60, 10}).heading_rad) == Approx(-90.0));
        // Far from the track beta is large and alpha medium: the fuzzy base orders them.
        const TrackKeepingOutput far = to_track.evaluate({20, 14.9}, {10, 10}, {60, 10});
        CHECK(far.beta > far.alpha);
        const TrackKeepingOutput near = to_track.evaluate({20, 10.1}, {10, 10}, {60, 10});
        CHECK(near.alpha > near.beta);
    }
    SECTION("on the track the heading is the leg's course") {
        CHECK(rad_to_deg(keeper.evaluate({20, 10}, {10, 10}, {60, 10}).heading_rad) ==
              Approx(0.0).margin(1e-9));
    }
    SECTION("route: switch at the perpendicular or inside the acceptance radius") {
        Route r({{10, 10}, {60, 60}, {50, 50}});
        CHECK_FALSE(r.update({30, 30}, 0.5));
        CHECK(r.leg() == 0);
        CHECK(r.update({59.8, 59.8}, 0.5));  // within 0.5 nm of WP2
        CHECK(r.leg() == 1);
        CHECK_FALSE(r.finished());
        CHECK(r.update({48, 49}, 0.5));  // past the perpendicular through WP3
        CHECK(r.finished());
    }
}
