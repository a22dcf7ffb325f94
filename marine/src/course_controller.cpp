#include "marine/course_controller.hpp"

#include <algorithm>
#include <cmath>

#include "marine/angles.hpp"

namespace marine {

double CourseController::rudder_command_rad(double desired_heading_rad, double heading_rad,
                                            double yaw_rate_rad_per_min, double dt_min) noexcept {
    const double error = angle_diff_rad(desired_heading_rad, heading_rad);
    if (!std::isfinite(error)) return 0.0;
    if (settings_.ki_per_min != 0.0) {
        integral_rad_ = std::clamp(integral_rad_ + settings_.ki_per_min * error * dt_min,
                                   -settings_.integral_limit_rad, settings_.integral_limit_rad);
    }
    return settings_.kp * error + integral_rad_ - settings_.kd_min * yaw_rate_rad_per_min;
}

}  // namespace marine
