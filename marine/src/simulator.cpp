#include "marine/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

#include "fuzzy/io/json_loader.hpp"
#include "marine/angles.hpp"
#include "marine/collision_avoidance.hpp"
#include "marine/colreg_navigator.hpp"
#include "marine/course_controller.hpp"

namespace marine {

RuleEngines load_rule_engines(const Scenario& scenario) {
    RuleEngines engines{fuzzy::load_engine(scenario.track_keeping_rules), std::nullopt};
    if (!scenario.obstacles.empty() && scenario.avoidance_enabled) {
        engines.collision_avoidance = fuzzy::load_engine(scenario.collision_avoidance_rules);
    }
    return engines;
}

SimulationResult simulate(const Scenario& scenario) {
    return simulate(scenario, load_rule_engines(scenario));
}

SimulationResult simulate(const Scenario& sc, const RuleEngines& engines) {
    return simulate(sc, engines, nullptr);
}

SimulationResult simulate(const Scenario& sc, const RuleEngines& engines,
                          const std::shared_ptr<const CloseQuartersHelm>& helm) {
    SimulationResult result;
    result.scenario = sc;
    Summary& sum = result.summary;

    const ShipModel model(sc.ship);
    CourseController controller(sc.controller);
    TrackKeeper keeper(engines.track_keeping, sc.track);
    Route route(sc.waypoints);
    const bool avoid = sc.avoidance_enabled && !sc.obstacles.empty() &&
                       engines.collision_avoidance.has_value();
    // The rule file says which navigator it drives: a COLREG base has an input "situation".
    std::optional<CollisionAvoider> avoider;
    std::optional<ColregNavigator> colreg;
    if (avoid && ColregNavigator::is_colreg_engine(*engines.collision_avoidance)) {
        const bool fits = helm && helm->ship() == sc.ship &&
                          helm->settings() == sc.avoidance.close_quarters_helm;
        colreg.emplace(*engines.collision_avoidance, sc.avoidance, sc.obstacles.size(),
                       sc.safety_radius_nm,
                       fits ? helm
                            : std::make_shared<const CloseQuartersHelm>(sc.ship, sc.avoidance.close_quarters_helm));
    } else if (avoid) {
        avoider.emplace(*engines.collision_avoidance, sc.avoidance, sc.obstacles.size());
    }

    ShipState ship;
    ship.x_nm = sc.start_nm.x();
    ship.y_nm = sc.start_nm.y();
    ship.heading_rad = wrap_rad(deg_to_rad(sc.heading_deg));
    ship.surge_nm_per_min = sc.speed_nm_per_min;

    const double dt = sc.dt_min;
    const double dt_outer = dt * sc.outer_every;
    const auto steps = static_cast<long long>(std::ceil(sc.duration_min / dt - 1e-9));

    std::vector<Kinematics> obstacles(sc.obstacles.size());
    sum.obstacles.assign(sc.obstacles.size(), ObstacleSummary{});
    for (auto& o : sum.obstacles) o.min_distance_nm = std::numeric_limits<double>::infinity();

    // Both headings start at the ship's own: no command yet.
    // cppcheck-suppress duplicateAssignExpression
    double psi_d = ship.heading_rad, psi_tk = ship.heading_rad;
    TrackKeepingOutput tk;
    AvoidanceOutput av;
    double unwrapped = ship.heading_rad, min_unwrapped = unwrapped, max_unwrapped = unwrapped;
    bool left_tolerance = false;  // the rejoin metric needs the ship to have been away first

    // Watchdog: at every outer step, the unwrapped heading and the progress along the whole
    // track (finished legs plus the along-track position on the current one), kept for
    // `watchdog.window_min`.
    struct Mark {
        double time_min;
        double heading_rad;
        double progress_nm;
    };
    std::deque<Mark> marks;
    std::vector<double> leg_offset_nm(sc.waypoints.size(), 0.0);
    for (std::size_t i = 1; i < sc.waypoints.size(); ++i) {
        leg_offset_nm[i] = leg_offset_nm[i - 1] + (sc.waypoints[i] - sc.waypoints[i - 1]).norm();
    }
    const double turn_rad = deg_to_rad(sc.watchdog.turn_deg);
    auto watch = [&](double now, const Eigen::Vector2d& pos) {
        const double progress =
            leg_offset_nm[route.leg()] +
            leg_geometry(route.leg_start(), route.leg_end(), pos).along_track_nm;
        while (!marks.empty() && now - marks.front().time_min > sc.watchdog.window_min) marks.pop_front();
        marks.push_back({now, unwrapped, progress});
        if (sum.circling) return;
        for (const Mark& m : marks) {
            if (std::abs(unwrapped - m.heading_rad) >= turn_rad &&
                progress - m.progress_nm < sc.watchdog.min_progress_nm) {
                sum.circling = CirclingReport{now,  m.time_min, rad_to_deg(unwrapped - m.heading_rad),
                                              progress - m.progress_nm, pos, route.leg()};
                return;
            }
        }
    };

    auto track_distances = [&](double t) {
        const Eigen::Vector2d own(ship.x_nm, ship.y_nm);
        for (std::size_t i = 0; i < sc.obstacles.size(); ++i) {
            const Eigen::Vector2d q = sc.obstacles[i].position_at(t);
            const double d = (q - own).norm();
            ObstacleSummary& o = sum.obstacles[i];
            if (d < o.min_distance_nm) {
                o.min_distance_nm = d;
                o.time_of_min_min = t;
                o.own_at_min = own;
                o.obstacle_at_min = q;
            }
        }
    };

    auto record = [&](double t) {
        Sample s;
        s.time_min = t;
        s.ship = ship;
        s.sway_nm_per_min = model.sway_nm_per_min(ship.yaw_rate_rad_per_min);
        s.psi_d_rad = psi_d;
        s.psi_tk_rad = psi_tk;
        s.psi_ca_rad = av.offset_rad;
        s.cross_track_nm = tk.cross_track_nm;
        s.region = tk.region;
        s.avoiding = av.active;
        s.target_obstacle = av.selected;
        s.situation = av.situation;
        s.returning = av.returning;
        s.port_reason = av.port_reason;
        s.close_quarters_helm = av.close_quarters_helm;
        s.leg = route.leg();
        result.samples.push_back(s);
    };

    // One allocation instead of a doubling series: in a sweep every run would otherwise
    // hand its grown buffers back to the allocator, whose trimming (madvise) cost more than
    // the navigation itself on two threads.
    result.samples.reserve(static_cast<std::size_t>(steps / std::max(1, sc.outer_every)) + 2);
    track_distances(0.0);
    double t = 0.0;
    long long k = 0;
    for (; k < steps; ++k) {
        t = static_cast<double>(k) * dt;
        const Eigen::Vector2d pos(ship.x_nm, ship.y_nm);
        if (k % sc.outer_every == 0) {
            route.update(pos, sc.track.acceptance_radius_nm);
            if (route.finished()) break;
            tk = keeper.evaluate(pos, route.leg_start(), route.leg_end());
            psi_tk = tk.heading_rad;
            const Eigen::Vector2d leg = route.leg_end() - route.leg_start();
            const double course = std::atan2(leg.y(), leg.x());
            if (avoider || colreg) {
                for (std::size_t i = 0; i < sc.obstacles.size(); ++i) {
                    obstacles[i] = {sc.obstacles[i].position_at(t),
                                    sc.obstacles[i].velocity_at(t)};
                }
            }
            if (avoider) {
                av = avoider->update({pos, model.velocity_nm_per_min(ship)}, ship.heading_rad,
                                     obstacles, dt_outer);
            } else if (colreg) {
                const OwnShipState own{{pos, model.velocity_nm_per_min(ship)},
                                       ship.heading_rad, ship.yaw_rate_rad_per_min, psi_tk};
                av = colreg->update(own, obstacles, dt_outer);
                for (std::size_t i = 0; i < sc.obstacles.size(); ++i) {
                    if (colreg->targets()[i].past && !sum.obstacles[i].past_min) sum.obstacles[i].past_min = t;
                }
            }
            double base = psi_tk;
            if (colreg) {
                base = colreg->base_heading_rad(psi_tk, ship.heading_rad);
            } else if (sc.avoidance.hold_course_while_avoiding && tk.region == Region::safe) {
                base = psi_tk + av.engagement * angle_diff_rad(course, psi_tk);
            }
            psi_d = wrap_rad(base + av.offset_rad);
            if (av.active) sum.avoidance_time_min += dt_outer;
            record(t);
            watch(t, pos);

            const double abs_d = std::abs(tk.cross_track_nm);
            if (route.leg() == 0 && !sum.rejoin_along_track_nm) {
                if (abs_d > sc.rejoin_tolerance_nm) {
                    left_tolerance = true;
                } else if (left_tolerance) {
                    sum.rejoin_along_track_nm =
                        leg_geometry(route.leg_start(), route.leg_end(), pos).along_track_nm;
                    sum.rejoin_time_min = t;
                }
            }
            sum.max_cross_track_nm = std::max(sum.max_cross_track_nm, abs_d);
        }

        const double command =
            colreg && av.close_quarters_helm
                ? colreg->close_quarters_rudder_rad(psi_d, ship.heading_rad, ship.yaw_rate_rad_per_min)
                : controller.rudder_command_rad(psi_d, ship.heading_rad, ship.yaw_rate_rad_per_min, dt);
        const double old_heading = ship.heading_rad;
        model.step(ship, command, dt);
        if (!std::isfinite(ship.x_nm) || !std::isfinite(ship.y_nm) ||
            !std::isfinite(ship.heading_rad) || !std::isfinite(ship.yaw_rate_rad_per_min) ||
            !std::isfinite(ship.surge_nm_per_min)) {
            sum.finite = false;
            t = static_cast<double>(k + 1) * dt;
            break;
        }
        sum.path_length_nm += (Eigen::Vector2d(ship.x_nm, ship.y_nm) - pos).norm();
        unwrapped += angle_diff_rad(ship.heading_rad, old_heading);
        min_unwrapped = std::min(min_unwrapped, unwrapped);
        max_unwrapped = std::max(max_unwrapped, unwrapped);
        sum.max_abs_rudder_deg = std::max(sum.max_abs_rudder_deg, std::abs(rad_to_deg(ship.rudder_rad)));
        t = static_cast<double>(k + 1) * dt;
        track_distances(t);
    }
    if (k == steps) {
        route.update(Eigen::Vector2d(ship.x_nm, ship.y_nm), sc.track.acceptance_radius_nm);
    }

    const Eigen::Vector2d final_pos(ship.x_nm, ship.y_nm);
    const std::size_t leg = std::min(route.leg(), sc.waypoints.size() - 2);
    tk.cross_track_nm =
        leg_geometry(sc.waypoints[leg], sc.waypoints[leg + 1], final_pos).cross_track_nm;
    record(t);

    sum.reached_goal = route.finished();
    sum.time_min = t;
    sum.final_cross_track_nm = std::abs(tk.cross_track_nm);
    sum.heading_span_deg = rad_to_deg(max_unwrapped - min_unwrapped);
    for (const ObstacleSummary& o : sum.obstacles) {
        if (!sum.min_distance_nm || o.min_distance_nm < *sum.min_distance_nm) {
            sum.min_distance_nm = o.min_distance_nm;
        }
    }
    if (sum.min_distance_nm) {
        sum.collision = *sum.min_distance_nm < sc.collision_radius_nm;
        sum.clear_of_safety_radius = *sum.min_distance_nm >= sc.safety_radius_nm;
    }
    return result;
}

}  // namespace marine
