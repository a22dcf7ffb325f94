#include "marine/output.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "marine/angles.hpp"
#include "marine/svg_plot.hpp"

namespace marine {

namespace {

nlohmann::json optional_number(const std::optional<double>& v) {
    return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace

std::string trajectory_csv(const SimulationResult& result) {
    std::ostringstream out;
    out << std::setprecision(10);
    out << "time_min,x_nm,y_nm,heading_deg,yaw_rate_deg_per_min,surge_nm_per_min,sway_nm_per_min,"
           "rudder_deg,psi_d_deg,psi_tk_deg,psi_ca_deg,cross_track_nm,region,mode,target_obstacle,leg";
    const auto& obstacles = result.scenario.obstacles;
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
        out << ",obs" << i + 1 << "_x_nm,obs" << i + 1 << "_y_nm";
    }
    out << '\n';
    for (const Sample& s : result.samples) {
        out << s.time_min << ',' << s.ship.x_nm << ',' << s.ship.y_nm << ','
            << rad_to_deg(s.ship.heading_rad) << ',' << rad_to_deg(s.ship.yaw_rate_rad_per_min)
            << ',' << s.ship.surge_nm_per_min << ',' << s.sway_nm_per_min << ','
            << rad_to_deg(s.ship.rudder_rad) << ',' << rad_to_deg(s.psi_d_rad) << ','
            << rad_to_deg(s.psi_tk_rad) << ',' << rad_to_deg(s.psi_ca_rad) << ','
            << s.cross_track_nm << ',' << to_string(s.region) << ','
            << (s.avoiding ? "collision_avoidance" : "track_keeping") << ','
            << s.target_obstacle << ',' << s.leg;
        for (const ObstacleSpec& o : obstacles) {
            const Eigen::Vector2d q = o.position_at(s.time_min);
            out << ',' << q.x() << ',' << q.y();
        }
        out << '\n';
    }
    return out.str();
}

std::string summary_json(const SimulationResult& result) {
    const Summary& s = result.summary;
    const Scenario& sc = result.scenario;
    nlohmann::json j;
    j["name"] = sc.name;
    j["min_distance_nm"] = optional_number(s.min_distance_nm);
    j["collision"] = s.collision;
    j["clear_of_safety_radius"] = s.clear_of_safety_radius;
    j["reached_goal"] = s.reached_goal;
    j["time_min"] = s.time_min;
    j["max_cross_track_nm"] = s.max_cross_track_nm;
    j["final_cross_track_nm"] = s.final_cross_track_nm;
    j["path_length_nm"] = s.path_length_nm;
    j["rejoin_along_track_nm"] = optional_number(s.rejoin_along_track_nm);
    j["rejoin_time_min"] = optional_number(s.rejoin_time_min);
    j["heading_span_deg"] = s.heading_span_deg;
    j["max_abs_rudder_deg"] = s.max_abs_rudder_deg;
    j["avoidance_time_min"] = s.avoidance_time_min;
    j["finite"] = s.finite;
    if (s.circling) {
        const CirclingReport& c = *s.circling;
        j["circling"] = {{"detected_min", c.detected_min},
                         {"since_min", c.since_min},
                         {"heading_change_deg", c.heading_change_deg},
                         {"progress_nm", c.progress_nm},
                         {"position_nm", {c.position_nm.x(), c.position_nm.y()}},
                         {"leg", c.leg}};
    } else {
        j["circling"] = nullptr;
    }
    j["safety_radius_nm"] = sc.safety_radius_nm;
    j["collision_radius_nm"] = sc.collision_radius_nm;
    j["mode"] = {{"S", sc.track.mode_s}, {"max", sc.track.mode_max}};
    j["rules"] = {{"track_keeping", sc.track_keeping_rules.generic_string()},
                  {"collision_avoidance", sc.collision_avoidance_rules.generic_string()}};
    j["phi_reading"] = std::string(to_string(sc.avoidance.phi_reading));
    j["obstacles"] = nlohmann::json::array();
    for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
        const ObstacleSummary& o = s.obstacles[i];
        j["obstacles"].push_back({{"name", sc.obstacles[i].name},
                                  {"min_distance_nm", o.min_distance_nm},
                                  {"time_of_min_min", o.time_of_min_min},
                                  {"own_at_min", {o.own_at_min.x(), o.own_at_min.y()}},
                                  {"obstacle_at_min", {o.obstacle_at_min.x(), o.obstacle_at_min.y()}}});
    }
    return j.dump(2) + "\n";
}

std::string circling_warning(const Summary& summary) {
    if (!summary.circling) return "";
    const CirclingReport& c = *summary.circling;
    std::ostringstream out;
    out << std::setprecision(4) << "the ship circled: heading changed " << c.heading_change_deg
        << " deg between t = " << c.since_min << " and " << c.detected_min << " min with "
        << c.progress_nm << " nm of progress along the track (leg " << c.leg << ", at ("
        << c.position_nm.x() << ", " << c.position_nm.y() << ") nm)";
    return out.str();
}

void write_text_file(const std::filesystem::path& path, const std::string& text) {
    std::error_code ec;
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
    std::ofstream out(path, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + path.string());
}

void write_run(const SimulationResult& result, const std::filesystem::path& dir) {
    write_text_file(dir / "trajectory.csv", trajectory_csv(result));
    write_text_file(dir / "summary.json", summary_json(result));
    write_text_file(dir / "trajectory.svg", render_svg(std::span(&result, 1)));
    write_text_file(dir / "headings.svg", render_time_series_svg(result));
}

}  // namespace marine
