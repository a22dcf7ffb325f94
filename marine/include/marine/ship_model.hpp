#pragma once

#include <Eigen/Core>

namespace marine {

/// Parameters of the ship model of eq. (8) in the paper, in its units (nm, min, rad).
///
/// The paper gives a, W, S and g1; b, c and f are missing and the sway line is garbled.
/// The defaults below are the reconstruction of docs/marine.md (section "Ship model"):
/// f makes the steady speed S/f = 0.275 nm/min, c gives the P course loop (Kp = 0.08) a
/// damping of about 0.72, b gives a hard-over turn of about 1 rad/min, and the sway
/// velocity follows the yaw rate algebraically, v = g1 r + g2 r^3.
struct ShipParameters {
    double a_per_min = 1.084;        ///< yaw damping a (1/min), paper
    double b_min = 3.19;             ///< cubic yaw damping b (min/rad^2), reconstructed
    double c_per_min2 = 7.0;         ///< rudder effectiveness c (1/min^2), reconstructed
    double f_per_min = 0.782;        ///< surge damping f (1/min), reconstructed: S/f = 0.275
    double w_nm_per_rad2 = 0.067;    ///< surge loss in turns W (nm/rad^2), paper
    double s_nm_per_min2 = 0.215;    ///< surge thrust S (nm/min^2), paper
    double g1_nm_per_rad = -0.0375;  ///< sway per yaw rate g1 (nm/rad), paper value, new law
    double g2_nm_min2_per_rad3 = 0.0;  ///< cubic sway term g2, paper value (0)
    double max_rudder_deg = 35.0;              ///< |delta| limit, paper
    double max_rudder_rate_deg_per_min = 120.0;  ///< |delta'| limit, paper

    /// The speed the ship settles at on a straight course, S / f (nm/min).
    [[nodiscard]] double steady_speed_nm_per_min() const noexcept {
        return s_nm_per_min2 / f_per_min;
    }

    bool operator==(const ShipParameters&) const = default;
};

/// The integrated state of the ship. Sway is algebraic (see `ShipParameters`), so it is not
/// part of the state; `ShipModel::sway_nm_per_min()` gives it.
struct ShipState {
    double x_nm = 0.0;
    double y_nm = 0.0;
    double heading_rad = 0.0;             ///< psi, from +x, counter-clockwise
    double yaw_rate_rad_per_min = 0.0;    ///< r
    double surge_nm_per_min = 0.0;        ///< u, along the bow
    double rudder_rad = 0.0;              ///< delta, positive turns the ship to port (r' > 0)
};

/// The state vector the integrator works on: (x, y, psi, r, u).
using ShipVector = Eigen::Matrix<double, 5, 1>;

/// The ship dynamics of eq. (8) and the rudder actuator.
///
/// The rudder is a rate-limited, saturated actuator: in each step it moves towards the
/// commanded angle by at most `max_rudder_rate` * dt and is then clamped to
/// +-`max_rudder`; during the step it is held constant (zero-order hold), so the
/// integration of the rest of the state keeps RK4's fourth order.
class ShipModel {
public:
    /// A model with the given parameters (the defaults by default).
    // Plain parameters taken by value, like every settings struct; copied once, at construction.
    // cppcheck-suppress passedByValue
    explicit ShipModel(ShipParameters parameters = {}) noexcept : parameters_(parameters) {}

    /// The parameters in use.
    [[nodiscard]] const ShipParameters& parameters() const noexcept { return parameters_; }

    /// d/dt of (x, y, psi, r, u) for a fixed rudder angle.
    [[nodiscard]] ShipVector derivative(const ShipVector& state, double rudder_rad) const noexcept;

    /// The sway velocity v (nm/min, positive to port) at yaw rate r.
    [[nodiscard]] double sway_nm_per_min(double yaw_rate_rad_per_min) const noexcept;

    /// The ship's velocity over ground in the global frame (nm/min).
    [[nodiscard]] Eigen::Vector2d velocity_nm_per_min(const ShipState& state) const noexcept;

    /// The rudder angle after one step of the actuator towards `command_rad`.
    [[nodiscard]] double actuate_rudder(double current_rad, double command_rad,
                                        double dt_min) const noexcept;

    /// Advances `state` by `dt_min`: rudder actuator, then one RK4 step of eq. (8).
    void step(ShipState& state, double rudder_command_rad, double dt_min) const noexcept;

    /// Packs the integrated part of a state.
    [[nodiscard]] static ShipVector to_vector(const ShipState& state) noexcept;
    /// Unpacks into `state`, leaving its rudder unchanged.
    static void from_vector(const ShipVector& vector, ShipState& state) noexcept;

private:
    ShipParameters parameters_;
};

}  // namespace marine
