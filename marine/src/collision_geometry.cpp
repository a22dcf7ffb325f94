#include "marine/collision_geometry.hpp"

#include <cmath>

#include "marine/angles.hpp"

namespace marine {

std::string_view to_string(PhiReading reading) noexcept {
    switch (reading) {
        case PhiReading::course: return "course";
        case PhiReading::from: return "from";
        case PhiReading::relative_course: return "relative_course";
        case PhiReading::relative_from: return "relative_from";
    }
    return "course";
}

std::optional<PhiReading> phi_reading_from_string(std::string_view name) noexcept {
    for (PhiReading r : {PhiReading::course, PhiReading::from, PhiReading::relative_course,
                         PhiReading::relative_from}) {
        if (to_string(r) == name) return r;
    }
    return std::nullopt;
}

namespace {
double direction_rad(const Eigen::Vector2d& v) noexcept { return std::atan2(v.y(), v.x()); }
}  // namespace

Encounter encounter_geometry(const Kinematics& own, double heading_rad, const Kinematics& obstacle,
                             PhiReading reading) noexcept {
    Encounter e;
    const Eigen::Vector2d rel_pos = obstacle.position_nm - own.position_nm;
    const Eigen::Vector2d rel_vel = obstacle.velocity_nm_per_min - own.velocity_nm_per_min;
    e.range_nm = rel_pos.norm();
    e.relative_speed_nm_per_min = rel_vel.norm();
    e.theta_deg = e.range_nm > 0.0 ? rad_to_deg(angle_diff_rad(direction_rad(rel_pos), heading_rad))
                                   : 0.0;

    const bool is_static = obstacle.velocity_nm_per_min.norm() < static_speed_nm_per_min;
    const bool relative = reading == PhiReading::relative_course ||
                          reading == PhiReading::relative_from || is_static;
    const bool from = reading == PhiReading::from || reading == PhiReading::relative_from;
    const Eigen::Vector2d motion = relative ? rel_vel : obstacle.velocity_nm_per_min;
    double phi = motion.norm() > 0.0 ? direction_rad(motion) - heading_rad : 0.0;
    if (from) phi += pi;
    e.phi_deg = rad_to_deg(wrap_rad(phi));

    const double v2 = rel_vel.squaredNorm();
    e.tcpa_min = v2 > 1e-18 ? -rel_pos.dot(rel_vel) / v2 : 0.0;
    e.dcpa_nm = e.tcpa_min > 0.0 ? (rel_pos + e.tcpa_min * rel_vel).norm() : e.range_nm;
    if (e.tcpa_min < 0.0) e.tcpa_min = 0.0;
    return e;
}

}  // namespace marine
