#pragma once

#include <cmath>
#include <numbers>

/// \file
/// The one place that converts between degrees and radians and wraps angles.
///
/// Convention (paper, eq. 8): headings and bearings are measured from the +x axis,
/// counter-clockwise positive. With x east and y north, positive means "to port" (left) and
/// negative "to starboard" (right).

namespace marine {

/// pi, for readability.
inline constexpr double pi = std::numbers::pi;

/// Degrees to radians.
[[nodiscard]] constexpr double deg_to_rad(double deg) noexcept { return deg * (pi / 180.0); }

/// Radians to degrees.
[[nodiscard]] constexpr double rad_to_deg(double rad) noexcept { return rad * (180.0 / pi); }

// The wraps below return what std::remainder gives, bit for bit, but skip it for the angles
// met nearly always (within one turn of the range): it was a tenth of a sweep's time. One
// subtraction of a turn is exact there (Sterbenz), as remainder's result always is.

/// Wraps an angle in radians into (-pi, pi].
[[nodiscard]] inline double wrap_rad(double rad) noexcept {
    if (rad > -pi && rad <= pi) return rad;
    if (rad > pi && rad <= 2.0 * pi) return rad - 2.0 * pi;
    // remainder's zero has the sign of its argument: -2 pi wraps to -0.
    if (rad >= -2.0 * pi && rad <= -pi) return rad == -2.0 * pi ? -0.0 : rad + 2.0 * pi;
    if (!std::isfinite(rad)) return rad;
    double w = std::remainder(rad, 2.0 * pi);  // in [-pi, pi]
    if (w <= -pi) w += 2.0 * pi;
    return w;
}

/// Wraps an angle in degrees into (-180, 180].
[[nodiscard]] inline double wrap_deg(double deg) noexcept {
    if (deg > -180.0 && deg <= 180.0) return deg;
    if (deg > 180.0 && deg <= 540.0) return deg - 360.0;
    if (deg > -540.0 && deg <= -180.0) return deg == -360.0 ? -0.0 : deg + 360.0;
    if (!std::isfinite(deg)) return deg;
    double w = std::remainder(deg, 360.0);
    if (w <= -180.0) w += 360.0;
    return w;
}

/// The smallest signed rotation (radians, in (-pi, pi]) that takes `from_rad` to `to_rad`;
/// positive is counter-clockwise. Used by the course controller so that a command of 179 deg
/// from a heading of -179 deg is a 2 deg turn, not a 358 deg one.
[[nodiscard]] inline double angle_diff_rad(double to_rad, double from_rad) noexcept {
    return wrap_rad(to_rad - from_rad);
}

}  // namespace marine
