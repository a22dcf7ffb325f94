#include "marine/encounter_family.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "marine/angles.hpp"

namespace marine {

Scenario one_on_one_encounter(const Scenario& base, Situation situation, std::mt19937& rng) {
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    Scenario sc = base;
    const double own_speed = base.speed_nm_per_min;
    const double own_heading = deg_to_rad(base.heading_deg);
    const Eigen::Vector2d vo(own_speed * std::cos(own_heading), own_speed * std::sin(own_heading));
    const Kinematics own{base.start_nm, vo};
    ClassificationSettings settings;
    settings.risk_tcpa_min = 1e9;  // the situation, whenever the target comes into range
    // Bounded: a situation that cannot be drawn (no_risk, static_obstacle) yields no target.
    for (int attempt = 0; attempt < 100000; ++attempt) {
        const double ratio = 0.5 + uni(rng);
        const double course = own_heading + 2.0 * pi * (uni(rng) - 0.5);
        const double miss = 0.3 * (2.0 * uni(rng) - 1.0);
        const double start_range = 5.5 + uni(rng);
        const Eigen::Vector2d vt = ratio * own_speed * Eigen::Vector2d(std::cos(course), std::sin(course));
        const Eigen::Vector2d w = vt - vo;  // target relative to own ship
        const double closing = w.norm();
        if (closing < 1e-6) continue;
        const double range = std::min(start_range, 40.0 * closing);
        if (range < 2.0) continue;
        const Eigen::Vector2d along = -w / closing;             // from own ship towards the target
        const Eigen::Vector2d across(-along.y(), along.x());
        const Eigen::Vector2d rel = range * along + miss * across;
        const Kinematics target{base.start_nm + rel, vt};
        if (classify(own, own_heading, target, settings) != situation) continue;
        sc.obstacles.push_back({"O1", target.position_nm, vt});
        return sc;
    }
    return sc;
}

TurnVerdict turn_verdict(const SimulationResult& result) noexcept {
    TurnVerdict v;
    for (const Sample& s : result.samples) {
        // The return to the track after the target is past is a turn the other way, allowed.
        if (s.returning) continue;
        const double deg = rad_to_deg(s.psi_ca_rad);
        v.max_port_deg = std::max(v.max_port_deg, deg);
        if (s.situation == Situation::head_on || s.situation == Situation::crossing_give_way ||
            s.situation == Situation::crossing_stand_on) {
            v.max_forbidden_port_deg = std::max(v.max_forbidden_port_deg, deg);
        }
        if (s.port_reason == PortReason::last_resort) {
            v.max_last_resort_port_deg = std::max(v.max_last_resort_port_deg, deg);
        } else if (s.port_reason == PortReason::ruled_out) {
            v.max_ruled_out_port_deg = std::max(v.max_ruled_out_port_deg, deg);
        }
        v.max_starboard_deg = std::max(v.max_starboard_deg, -deg);
        if (v.first_side == 0 && std::abs(deg) > 1.0) v.first_side = deg > 0.0 ? 1 : -1;
    }
    return v;
}

std::string colreg_verdict(const SimulationResult& result) {
    const Scenario& sc = result.scenario;
    std::string text;
    for (std::size_t k = 0; k < sc.obstacles.size(); ++k) {
        const ObstacleSpec& ob = sc.obstacles[k];
        Situation situation = Situation::no_risk;
        for (const Sample& s : result.samples) {
            const Eigen::Vector2d v(s.ship.surge_nm_per_min * std::cos(s.ship.heading_rad),
                                    s.ship.surge_nm_per_min * std::sin(s.ship.heading_rad));
            const Kinematics own{{s.ship.x_nm, s.ship.y_nm}, v};
            const RelativeGeometry g = relative_geometry(
                own, s.ship.heading_rad, {ob.position_at(s.time_min), ob.velocity_nm_per_min});
            if (g.range_nm > sc.avoidance.detection_range_nm) continue;
            situation = classify(g);
            if (situation != Situation::no_risk) break;
        }
        const double t_cpa = k < result.summary.obstacles.size()
                                 ? result.summary.obstacles[k].time_of_min_min
                                 : result.summary.time_min;
        double port = 0.0, starboard = 0.0;
        int first = 0;
        for (const Sample& s : result.samples) {
            if (s.time_min > t_cpa || s.returning) continue;
            const double deg = rad_to_deg(s.psi_ca_rad);
            port = std::max(port, deg);
            starboard = std::max(starboard, -deg);
            if (first == 0 && std::abs(deg) > 1.0) first = deg > 0.0 ? 1 : -1;
        }
        bool ok = true;
        if (situation == Situation::head_on || situation == Situation::crossing_give_way) {
            ok = port <= 1.0 && starboard >= 29.9;
        } else if (situation == Situation::crossing_stand_on) {
            ok = port <= 1.0;
        }
        const auto deg_text = [](double d) { return std::to_string(static_cast<int>(std::lround(d))); };
        std::string action = first == 0 ? "no alteration"
                             : first < 0 ? "starboard " + deg_text(starboard) + " deg"
                                         : "port " + deg_text(port) + " deg";
        if (first != 0 && port > 1.0 && starboard > 1.0) {
            action += first < 0 ? ", then port " + deg_text(port) : ", then starboard " + deg_text(starboard);
        }
        if (!text.empty()) text += "; ";
        text += std::string(to_string(situation)) + ": " + action + (ok ? ", ok" : ", violation");
    }
    return text.empty() ? "-" : text;
}

}  // namespace marine
