#include "marine/ship_model.hpp"

#include <algorithm>
#include <cmath>

#include "marine/angles.hpp"
#include "marine/integrator.hpp"

namespace marine {

ShipVector ShipModel::derivative(const ShipVector& s, double rudder_rad) const noexcept {
    const ShipParameters& p = parameters_;
    const double psi = s[2];
    const double r = s[3];
    const double u = s[4];
    const double v = sway_nm_per_min(r);
    ShipVector d;
    d[0] = u * std::cos(psi) - v * std::sin(psi);
    d[1] = u * std::sin(psi) + v * std::cos(psi);
    d[2] = r;
    d[3] = -p.a_per_min * r - p.b_min * r * r * r + p.c_per_min2 * rudder_rad;
    d[4] = -p.f_per_min * u - p.w_nm_per_rad2 * r * r + p.s_nm_per_min2;
    return d;
}

double ShipModel::sway_nm_per_min(double yaw_rate_rad_per_min) const noexcept {
    const double r = yaw_rate_rad_per_min;
    // The printed sway line v' = -g1 u - g2 v^3 grows without bound at constant u; the
    // algebraic law keeps the paper's g1 but ties the drift to the turn: v < 0 (to starboard)
    // in a port turn (r > 0) for g1 < 0, i.e. the hull slides out of the turn.
    return parameters_.g1_nm_per_rad * r + parameters_.g2_nm_min2_per_rad3 * r * r * r;
}

Eigen::Vector2d ShipModel::velocity_nm_per_min(const ShipState& state) const noexcept {
    const double u = state.surge_nm_per_min;
    const double v = sway_nm_per_min(state.yaw_rate_rad_per_min);
    const double c = std::cos(state.heading_rad);
    const double s = std::sin(state.heading_rad);
    return {u * c - v * s, u * s + v * c};
}

double ShipModel::actuate_rudder(double current_rad, double command_rad,
                                 double dt_min) const noexcept {
    const double max_rad = deg_to_rad(parameters_.max_rudder_deg);
    const double max_step = deg_to_rad(parameters_.max_rudder_rate_deg_per_min) * dt_min;
    // Clamp the command first so the actuator never travels towards an angle it cannot reach.
    const double target = std::isfinite(command_rad) ? std::clamp(command_rad, -max_rad, max_rad)
                                                     : current_rad;
    const double moved = current_rad + std::clamp(target - current_rad, -max_step, max_step);
    return std::clamp(moved, -max_rad, max_rad);
}

void ShipModel::step(ShipState& state, double rudder_command_rad, double dt_min) const noexcept {
    state.rudder_rad = actuate_rudder(state.rudder_rad, rudder_command_rad, dt_min);
    const double delta = state.rudder_rad;
    const ShipVector next = rk4_step(to_vector(state), 0.0, dt_min,
                                     [this, delta](double, const ShipVector& x) {
                                         return derivative(x, delta);
                                     });
    from_vector(next, state);
}

ShipVector ShipModel::to_vector(const ShipState& s) noexcept {
    ShipVector v;
    v << s.x_nm, s.y_nm, s.heading_rad, s.yaw_rate_rad_per_min, s.surge_nm_per_min;
    return v;
}

void ShipModel::from_vector(const ShipVector& v, ShipState& s) noexcept {
    s.x_nm = v[0];
    s.y_nm = v[1];
    // Keep the heading bounded over long runs; the wrap is harmless since every consumer
    // works with angle differences.
    s.heading_rad = wrap_rad(v[2]);
    s.yaw_rate_rad_per_min = v[3];
    s.surge_nm_per_min = v[4];
}

}  // namespace marine
