#pragma once

#include <optional>
#include <string_view>

#include <Eigen/Core>

namespace marine {

/// How the premise variable phi ("moving direction of the obstacle measured with respect to
/// the local coordinate system attached to the ship") is read; the paper is ambiguous
/// (docs/marine.md, "phi").
enum class PhiReading {
    course,           ///< direction the obstacle moves towards, relative to own heading
    from,             ///< direction the obstacle comes from (course + 180 deg)
    relative_course,  ///< direction of the obstacle's velocity relative to own ship
    relative_from,    ///< relative velocity, direction it comes from (+180 deg)
};

/// "course", "from", "relative_course" or "relative_from".
[[nodiscard]] std::string_view to_string(PhiReading reading) noexcept;
/// The reading named `name`, if any.
[[nodiscard]] std::optional<PhiReading> phi_reading_from_string(std::string_view name) noexcept;

/// Position and velocity of a vessel in the global frame.
struct Kinematics {
    Eigen::Vector2d position_nm{0.0, 0.0};
    Eigen::Vector2d velocity_nm_per_min{0.0, 0.0};
};

/// The premise variables of the collision-avoidance base plus the closest point of approach
/// (CPA) of the straight-line extrapolation, for one obstacle.
///
/// Angles are in degrees in (-180, 180], measured from own bow, positive to port
/// (counter-clockwise), like the heading. theta = 90 is an obstacle abeam to port; phi = 0
/// (course reading) is an obstacle moving the same way as own ship.
struct Encounter {
    double range_nm = 0.0;                    ///< d_obs
    double relative_speed_nm_per_min = 0.0;   ///< v_rel = |v_obs - v_own|
    double theta_deg = 0.0;                   ///< bearing of the obstacle from own bow
    double phi_deg = 0.0;                     ///< obstacle motion direction (see PhiReading)
    /// Time until the CPA (min); <= 0 when the range is opening or constant.
    double tcpa_min = 0.0;
    /// Distance at the CPA (nm); the current range when tcpa <= 0.
    double dcpa_nm = 0.0;
};

/// Speeds below this (nm/min) count as a static obstacle: its course is undefined, so the
/// course-based phi readings fall back to their relative counterparts.
inline constexpr double static_speed_nm_per_min = 1e-6;

/// The encounter geometry of `obstacle` seen from `own` sailing with heading `heading_rad`.
[[nodiscard]] Encounter encounter_geometry(const Kinematics& own, double heading_rad,
                                           const Kinematics& obstacle,
                                           PhiReading reading) noexcept;

}  // namespace marine
