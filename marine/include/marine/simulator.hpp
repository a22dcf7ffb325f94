#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "fuzzy/engine.hpp"
#include "marine/close_quarters_helm.hpp"
#include "marine/scenario.hpp"
#include "marine/ship_model.hpp"
#include "marine/track_keeping.hpp"

namespace marine {

/// One recorded instant (recorded at every outer step and at the end).
struct Sample {
    double time_min = 0.0;
    ShipState ship;
    double sway_nm_per_min = 0.0;
    double psi_d_rad = 0.0;       ///< desired heading, eq. (5)
    double psi_tk_rad = 0.0;      ///< track-keeping heading, eq. (3)
    double psi_ca_rad = 0.0;      ///< applied collision-avoidance offset
    double cross_track_nm = 0.0;  ///< signed, to the current leg, positive to the left
    Region region = Region::safe;
    bool avoiding = false;        ///< collision-avoidance mode active
    int target_obstacle = -1;     ///< the deciding obstacle, -1 if none
    /// COLREG navigator: the deciding obstacle's situation, and whether it is past and the
    /// ship returning; no_risk / false otherwise.
    Situation situation = Situation::no_risk;
    bool returning = false;
    PortReason port_reason = PortReason::none;  ///< COLREG navigator: why the offset is to port
    bool close_quarters_helm = false;  ///< COLREG navigator: the close-quarters helm order steers
    std::size_t leg = 0;          ///< index of the current leg's start waypoint
};

/// Per-obstacle figures of a run.
struct ObstacleSummary {
    double min_distance_nm = 0.0;
    double time_of_min_min = 0.0;
    Eigen::Vector2d own_at_min{0.0, 0.0};       ///< own position at the CPA
    Eigen::Vector2d obstacle_at_min{0.0, 0.0};  ///< obstacle position at the CPA
    /// COLREG navigator: when it first found the target past and clearing (`ColregTarget::past`),
    /// so that `mvff bench` judges alterations by the navigator's own definition; empty for
    /// other navigators or a target never past.
    std::optional<double> past_min;
};

/// What the watchdog saw when it first found the ship circling (see `WatchdogSettings`).
struct CirclingReport {
    double detected_min = 0.0;          ///< when the circle was complete
    double since_min = 0.0;             ///< start of the window in which it turned
    double heading_change_deg = 0.0;    ///< net (signed) heading change since `since_min`
    double progress_nm = 0.0;           ///< along-track progress since `since_min` (may be < 0)
    Eigen::Vector2d position_nm{0.0, 0.0};  ///< own ship at `detected_min`
    std::size_t leg = 0;                ///< the leg it was on
};

/// The figures `summary.json` reports.
struct Summary {
    /// Own ship to any obstacle over the run, nm; empty without obstacles.
    std::optional<double> min_distance_nm;
    bool collision = false;                 ///< min distance < collision_radius_nm
    bool clear_of_safety_radius = true;     ///< every pass at or beyond safety_radius_nm
    bool reached_goal = false;              ///< the last waypoint was reached
    double time_min = 0.0;                  ///< simulated time
    double max_cross_track_nm = 0.0;
    double final_cross_track_nm = 0.0;
    double path_length_nm = 0.0;
    /// Along-track position on the first leg where |cross-track| first fell below the rejoin
    /// tolerance after the start; empty if it never did on that leg.
    std::optional<double> rejoin_along_track_nm;
    std::optional<double> rejoin_time_min;
    /// Range of the unwrapped heading over the run; >= 360 means the ship turned a full circle.
    double heading_span_deg = 0.0;
    double max_abs_rudder_deg = 0.0;
    bool finite = true;                     ///< no NaN or infinity appeared in the state
    double avoidance_time_min = 0.0;        ///< time with the avoidance mode active
    /// Set when the watchdog found the ship circling (turning a full circle without getting
    /// anywhere along the track); the run still goes on to its end, so the trajectory shows it.
    std::optional<CirclingReport> circling;
    std::vector<ObstacleSummary> obstacles;
};

/// A finished run.
struct SimulationResult {
    Scenario scenario;
    std::vector<Sample> samples;
    Summary summary;
};

/// The rule engines a run needs; load once and reuse for many runs.
struct RuleEngines {
    fuzzy::Engine track_keeping;
    std::optional<fuzzy::Engine> collision_avoidance;  ///< may be empty if no obstacles
};

/// Loads the engines a scenario names. Throws `fuzzy::Error` naming the bad file.
[[nodiscard]] RuleEngines load_rule_engines(const Scenario& scenario);

/// Runs `scenario` with the given engines until `duration_min` or the last waypoint.
/// Never throws for a scenario that `parse_scenario` accepted, except `fuzzy::Error` when an
/// engine lacks a variable the navigator needs.
[[nodiscard]] SimulationResult simulate(const Scenario& scenario, const RuleEngines& engines);

/// The same, with the close-quarters helm of the COLREG navigator built once for many runs
/// (a sweep): used if it is for the scenario's ship and settings, else one is built.
[[nodiscard]] SimulationResult simulate(const Scenario& scenario, const RuleEngines& engines,
                                        const std::shared_ptr<const CloseQuartersHelm>& helm);

/// Loads the scenario's engines and runs it.
[[nodiscard]] SimulationResult simulate(const Scenario& scenario);

}  // namespace marine
