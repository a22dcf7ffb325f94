#pragma once

namespace marine {

/// Gains of the course-keeping (heading) controller; the paper uses a P controller with
/// Kp = 0.08 (rudder radians per radian of heading error).
struct CourseControllerSettings {
    double kp = 0.08;               ///< proportional gain (rad rudder / rad error)
    double ki_per_min = 0.0;        ///< integral gain (rad rudder / (rad error * min))
    double kd_min = 0.0;            ///< derivative gain on the yaw rate (rad rudder / (rad/min))
    double integral_limit_rad = 0.6;  ///< anti-windup bound on ki * integral (rad of rudder)
};

/// The inner loop: a PID heading controller producing a rudder command.
///
/// The error is the smallest signed angle from the heading to the desired heading, so
/// wrap-around at +-180 deg never produces a long turn. The derivative acts on the measured
/// yaw rate, not on the error, so a step in the desired heading does not kick the rudder.
class CourseController {
public:
    /// A controller with the given gains.
    // Settings are plain structs taken by value, like every settings struct in the project; this
    // one is copied once, at construction.
    // cppcheck-suppress passedByValue
    explicit CourseController(CourseControllerSettings settings = {}) noexcept
        : settings_(settings) {}

    /// The gains in use.
    [[nodiscard]] const CourseControllerSettings& settings() const noexcept { return settings_; }

    /// The rudder command (rad, positive to port) for one inner step of `dt_min`.
    [[nodiscard]] double rudder_command_rad(double desired_heading_rad, double heading_rad,
                                            double yaw_rate_rad_per_min, double dt_min) noexcept;

    /// Clears the integral.
    void reset() noexcept { integral_rad_ = 0.0; }

private:
    CourseControllerSettings settings_;
    double integral_rad_ = 0.0;  ///< ki * integral of the error, already clamped
};

}  // namespace marine
