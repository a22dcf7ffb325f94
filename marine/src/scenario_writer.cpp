#include "marine/scenario_writer.hpp"

#include <system_error>

#include <nlohmann/json.hpp>

namespace marine {

namespace {

using nlohmann::json;

json point(const Eigen::Vector2d& p) { return json::array({p.x(), p.y()}); }

std::string rule_reference(const std::filesystem::path& resolved) {
    std::error_code ec;
    const std::filesystem::path found = resolve_rule_file(resolved.filename(), {});
    if (std::filesystem::equivalent(found, resolved, ec) && !ec) return resolved.filename().string();
    const std::filesystem::path absolute = std::filesystem::absolute(resolved, ec);
    return (ec ? resolved : absolute).string();
}

}  // namespace

std::string scenario_json(const Scenario& s) {
    json j;
    j["name"] = s.name;
    j["own_ship"] = {{"x", s.start_nm.x()}, {"y", s.start_nm.y()}, {"heading_deg", s.heading_deg},
                     {"speed", s.speed_nm_per_min}};
    json waypoints = json::array();
    for (const Eigen::Vector2d& w : s.waypoints) waypoints.push_back(point(w));
    j["waypoints"] = waypoints;
    j["mode"] = {{"S", s.track.mode_s}, {"max", s.track.mode_max}};
    j["regions"] = {{"safe_half_width", s.track.safe_half_width_nm},
                    {"danger_width", s.track.danger_width_nm},
                    {"boundary_layer_nm", s.track.boundary_layer_nm}};
    json obstacles = json::array();
    for (const ObstacleSpec& o : s.obstacles) {
        json jo = {{"name", o.name}, {"x", o.position_nm.x()}, {"y", o.position_nm.y()},
                   {"vx", o.velocity_nm_per_min.x()}, {"vy", o.velocity_nm_per_min.y()}};
        if (!o.legs.empty()) {
            json legs = json::array();
            for (const ObstacleLeg& leg : o.legs) {
                legs.push_back({{"from_min", leg.start_min}, {"vx", leg.velocity_nm_per_min.x()},
                                {"vy", leg.velocity_nm_per_min.y()}});
            }
            jo["legs"] = legs;
        }
        obstacles.push_back(jo);
    }
    j["obstacles"] = obstacles;
    j["duration_min"] = s.duration_min;
    j["dt_min"] = s.dt_min;
    j["outer_every"] = s.outer_every;
    j["safety_radius_nm"] = s.safety_radius_nm;
    j["collision_radius_nm"] = s.collision_radius_nm;
    j["acceptance_radius_nm"] = s.track.acceptance_radius_nm;
    j["rejoin_tolerance_nm"] = s.rejoin_tolerance_nm;
    j["rules"] = {{"track_keeping", rule_reference(s.track_keeping_rules)},
                  {"collision_avoidance", rule_reference(s.collision_avoidance_rules)}};
    const ShipParameters& p = s.ship;
    j["ship"] = {{"a", p.a_per_min},
                 {"b", p.b_min},
                 {"c", p.c_per_min2},
                 {"f", p.f_per_min},
                 {"W", p.w_nm_per_rad2},
                 {"S", p.s_nm_per_min2},
                 {"g1", p.g1_nm_per_rad},
                 {"g2", p.g2_nm_min2_per_rad3},
                 {"max_rudder_deg", p.max_rudder_deg},
                 {"max_rudder_rate_deg_min", p.max_rudder_rate_deg_per_min}};
    j["controller"] = {{"kp", s.controller.kp}, {"ki", s.controller.ki_per_min}, {"kd", s.controller.kd_min}};
    const CollisionAvoidanceSettings& a = s.avoidance;
    j["avoidance"] = {{"enabled", s.avoidance_enabled},
                      {"detection_range_nm", a.detection_range_nm},
                      {"activation_dcpa_nm", a.activation_dcpa_nm},
                      {"release_dcpa_nm", a.release_dcpa_nm},
                      {"offset_rate_deg_min", a.offset_rate_deg_per_min},
                      {"psi_ca_sign", a.psi_ca_sign},
                      {"phi_reading", std::string(to_string(a.phi_reading))},
                      {"hold_course_while_avoiding", a.hold_course_while_avoiding},
                      {"engagement_rate_per_min", a.engagement_rate_per_min},
                      {"pass_distance_nm", a.pass_distance_nm},
                      {"max_alteration_deg", a.max_alteration_deg},
                      {"candidate_step_deg", a.candidate_step_deg},
                      {"predicted_turn_rate_deg_min", a.predicted_turn_rate_deg_per_min},
                      {"prediction_horizon_min", a.prediction_horizon_min},
                      {"colreg_offset_rate_deg_min", a.colreg_offset_rate_deg_per_min},
                      {"close_quarters_nm", a.close_quarters_nm},
                      {"close_quarters_turn_deg", a.close_quarters_turn_deg},
                      {"close_quarters_helm_kp", a.close_quarters_helm.kp},
                      {"close_quarters_helm_kd", a.close_quarters_helm.kd_min},
                      {"close_quarters_release_deg", a.close_quarters_helm.release_deg}};
    // Unset means each navigator's own default; written only when the scenario chose one.
    if (a.combination) j["avoidance"]["combination"] = std::string(to_string(*a.combination));
    j["watchdog"] = {{"window_min", s.watchdog.window_min},
                     {"turn_deg", s.watchdog.turn_deg},
                     {"min_progress_nm", s.watchdog.min_progress_nm}};
    return j.dump(2) + "\n";
}

}  // namespace marine
