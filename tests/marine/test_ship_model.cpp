#include <catch2/catch.hpp>

#include <cmath>

#include "marine/angles.hpp"
#include "marine/integrator.hpp"
#include "marine/ship_model.hpp"

using namespace marine;

namespace {
ShipState run(const ShipModel& m, ShipState s, double rudder_cmd, double dt, double t_end) {
    const auto n = static_cast<int>(std::lround(t_end / dt));
    for (int i = 0; i < n; ++i) m.step(s, rudder_cmd, dt);
    return s;
}

// Independent reference: bisection on a r + b r^3 = c delta (monotone in r for a, b > 0).
double steady_turn_rate(double a, double b, double c, double delta) {
    double lo = -10.0, hi = 10.0;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (a * mid + b * mid * mid * mid - c * delta < 0.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}
}  // namespace

TEST_CASE("straight course settles at the steady speed S/f", "[marine][ship]") {
    const ShipModel model;
    ShipState s;
    s.surge_nm_per_min = 0.0;
    s = run(model, s, 0.0, 0.01, 30.0);  // 30 min >> 1/f = 1.28 min
    CHECK(s.surge_nm_per_min == Approx(0.215 / 0.782).epsilon(1e-9));
    CHECK(s.y_nm == Approx(0.0).margin(1e-12));
    CHECK(s.heading_rad == Approx(0.0).margin(1e-12));
    // u(t) = S/f (1 - e^{-f t}): at t = 1 min from rest.
    ShipState s1;
    s1 = run(model, s1, 0.0, 0.001, 1.0);
    CHECK(s1.surge_nm_per_min == Approx(0.215 / 0.782 * (1.0 - std::exp(-0.782))).epsilon(1e-9));
}

TEST_CASE("steady turn rate solves a r + b r^3 = c delta", "[marine][ship]") {
    const ShipModel model;
    const auto& p = model.parameters();
    for (double delta_deg : {5.0, 15.0, -35.0}) {
        ShipState s;
        s.surge_nm_per_min = 0.275;
        s = run(model, s, deg_to_rad(delta_deg), 0.01, 20.0);
        const double expected = steady_turn_rate(p.a_per_min, p.b_min, p.c_per_min2, deg_to_rad(delta_deg));
        CHECK(s.yaw_rate_rad_per_min == Approx(expected).epsilon(1e-6));
        // and the speed drops to (S - W r^2) / f in the turn
        CHECK(s.surge_nm_per_min ==
              Approx((p.s_nm_per_min2 - p.w_nm_per_rad2 * expected * expected) / p.f_per_min).epsilon(1e-6));
    }
    // Hard over: about 1 rad/min, as the reconstruction intended.
    CHECK(steady_turn_rate(p.a_per_min, p.b_min, p.c_per_min2, deg_to_rad(35.0)) ==
          Approx(1.0).margin(0.05));
}

TEST_CASE("sway follows the yaw rate and points out of the turn", "[marine][ship]") {
    const ShipModel model;
    CHECK(model.sway_nm_per_min(0.5) == Approx(-0.0375 * 0.5));
    // Port turn (r > 0): the hull slides to starboard (v < 0).
    CHECK(model.sway_nm_per_min(1.0) < 0.0);
}

TEST_CASE("RK4 error shrinks at the fourth order", "[marine][rk4]") {
    // Linear yaw (b = 0) from rest with a constant rudder has the exact solution
    // r(t) = k (1 - e^{-a t}), psi(t) = k (t - (1 - e^{-a t}) / a), k = c delta / a.
    ShipParameters p;
    p.b_min = 0.0;
    p.max_rudder_rate_deg_per_min = 1e9;  // rudder reaches the command in the first step
    const double a = p.a_per_min, c = p.c_per_min2, delta = deg_to_rad(10.0), T = 4.0;
    const double k = c * delta / a;
    const double psi_exact = k * (T - (1.0 - std::exp(-a * T)) / a);
    auto error = [&](double dt) {
        const ShipModel model(p);
        ShipState s;
        s.rudder_rad = delta;
        s = run(model, s, delta, dt, T);
        return std::abs(s.heading_rad - wrap_rad(psi_exact));
    };
    const double e1 = error(0.2), e2 = error(0.1), e3 = error(0.05);
    CHECK(e1 / e2 == Approx(16.0).epsilon(0.1));
    CHECK(e2 / e3 == Approx(16.0).epsilon(0.1));

    // and on a scalar ODE, x' = -x: error ratio 16 per halving.
    auto scalar_error = [](double dt) {
        double x = 1.0;
        for (int i = 0; i < static_cast<int>(std::lround(1.0 / dt)); ++i) {
            x = rk4_step(x, 0.0, dt, [](double, double y) { return -y; });
        }
        return std::abs(x - std::exp(-1.0));
    };
    CHECK(scalar_error(0.1) / scalar_error(0.05) == Approx(16.0).epsilon(0.05));
}

TEST_CASE("rudder angle and rate limits", "[marine][rudder]") {
    const ShipModel model;
    double delta = 0.0;
    // Rate: 120 deg/min over 0.01 min is 1.2 deg per step.
    delta = model.actuate_rudder(delta, deg_to_rad(90.0), 0.01);
    CHECK(rad_to_deg(delta) == Approx(1.2));
    for (int i = 0; i < 100; ++i) {
        const double before = delta;
        delta = model.actuate_rudder(delta, deg_to_rad(90.0), 0.01);
        CHECK(rad_to_deg(delta - before) <= Approx(1.2));
    }
    CHECK(rad_to_deg(delta) == Approx(35.0));  // saturated
    delta = model.actuate_rudder(delta, deg_to_rad(-90.0), 0.01);
    CHECK(rad_to_deg(delta) == Approx(33.8));
    // A NaN command holds the rudder.
    CHECK(model.actuate_rudder(delta, std::nan(""), 0.01) == delta);
    // Through step(): the integrated state sees the limited rudder.
    ShipState s;
    s.surge_nm_per_min = 0.275;
    for (int i = 0; i < 1000; ++i) model.step(s, deg_to_rad(-80.0), 0.01);
    CHECK(rad_to_deg(s.rudder_rad) == Approx(-35.0));
}

TEST_CASE("overridden parameters are used", "[marine][ship]") {
    ShipParameters p;
    p.s_nm_per_min2 = 0.3;
    p.f_per_min = 1.0;
    p.max_rudder_deg = 20.0;
    const ShipModel model(p);
    ShipState s;
    s = run(model, s, 1.0, 0.01, 30.0);
    CHECK(rad_to_deg(s.rudder_rad) == Approx(20.0));
    CHECK(p.steady_speed_nm_per_min() == Approx(0.3));
}
