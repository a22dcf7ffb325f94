#pragma once

#include <cstddef>
#include <span>
#include <string_view>
#include <optional>
#include <vector>

#include "fuzzy/engine.hpp"
#include "marine/close_quarters_helm.hpp"
#include "marine/collision_geometry.hpp"
#include "marine/encounter.hpp"

namespace marine {

/// How the psi_ca of several engaged obstacles become one offset (the paper covers one).
enum class Combination {
    /// The engaged obstacle with the smallest time to CPA decides alone (ties: the nearer).
    most_threatening,
    /// Weighted average of the engaged obstacles' psi_ca, weight 1 / (1 + tcpa_min).
    weighted,
    /// COLREG navigator only: every target in range rules out or penalises candidate
    /// alterations (its default; see ColregNavigator).
    all_targets,
};

/// "most_threatening", "weighted" or "all_targets".
[[nodiscard]] std::string_view to_string(Combination combination) noexcept;
/// The combination named `name`, if any.
[[nodiscard]] std::optional<Combination> combination_from_string(std::string_view name) noexcept;

/// The gate and blending of the collision-avoidance mode (section 6 of reconstruction.md:
/// the paper does not say when the mode is active).
struct CollisionAvoidanceSettings {
    /// Obstacles beyond this range are ignored (also the d_obs universe of the rule files).
    double detection_range_nm = 5.0;
    /// An obstacle engages when it is in range, closing (tcpa > 0) and its straight-line
    /// CPA is closer than this.
    double activation_dcpa_nm = 1.5;
    /// An engaged obstacle stays engaged until the range opens (tcpa = 0), it leaves the
    /// detection range, or its predicted CPA exceeds this (hysteresis against chatter).
    double release_dcpa_nm = 3.0;
    /// The applied offset moves towards its target at most this fast, so engaging,
    /// releasing or switching obstacles never makes the desired heading jump.
    double offset_rate_deg_per_min = 30.0;
    /// +1 applies psi_ca as printed (positive to port); -1 flips it (for experiments).
    double psi_ca_sign = 1.0;
    /// While engaged in the safe region, the track-keeping heading is replaced by the leg's
    /// course, blended in and out at `engagement_rate_per_min`. Without this, the return
    /// pull of eq. (3) (up to ~70 deg for S = 1 half a mile off the track) cancels psi_ca.
    /// false gives the paper's literal eq. (5).
    bool hold_course_while_avoiding = true;
    /// How fast the engagement weight moves between 0 and 1 (1/min).
    double engagement_rate_per_min = 0.5;
    PhiReading phi_reading = PhiReading::course;
    /// Unset: each navigator's default (`most_threatening` for the eq. (4) table bases,
    /// `all_targets` for the COLREG base).
    std::optional<Combination> combination;

    // The COLREG navigator only (ColregNavigator):
    /// A predicted pass at this distance or more is fully safe; at the safety radius or less
    /// fully dangerous (linear between).
    double pass_distance_nm = 1.0;
    /// Candidate alterations from the leg's course go up to this size either side ...
    double max_alteration_deg = 120.0;
    /// ... in steps of this.
    double candidate_step_deg = 5.0;
    /// The prediction of a candidate's pass flies the turn from the present heading to the
    /// candidate at this rate along a circular arc (the present speed kept), then holds the
    /// candidate heading.
    double predicted_turn_rate_deg_per_min = 20.0;
    /// Passes predicted further ahead than this are not counted.
    double prediction_horizon_min = 30.0;
    /// The COLREG navigator's alteration moves at most this fast (its own rate: the eq. (4)
    /// bases keep `offset_rate_deg_per_min`); a Rule 8 alteration is made at once, the ramp
    /// only keeps the heading command continuous.
    double colreg_offset_rate_deg_per_min = 60.0;
    /// Close quarters: a target acted for and not yet past is within this range (nm). 2 nm
    /// is where the rule base's `range` becomes `near`, and about 4 min from a same-speed
    /// crossing target: too close for the course controller's slow turn (about 20 deg/min
    /// with Kp = 0.08) to make a large alteration in time.
    double close_quarters_nm = 2.0;
    /// At close quarters, an alteration that needs a heading change of at least this (deg)
    /// is ordered with the helm hard over (`CloseQuartersHelm`) and predicted so. Smaller
    /// ones are left to the course controller: a watch officer orders "hard over" for a
    /// large alteration in a hurry, not for every correction. Above 180 (or
    /// `close_quarters_nm` = 0) the order is never given.
    double close_quarters_turn_deg = 60.0;
    /// The close-quarters helm's loop and when it hands back to the course controller.
    CloseQuartersHelmSettings close_quarters_helm;
};

/// Why the applied avoidance offset points to port (the COLREG navigator's own account, per
/// outer step; docs/marine.md, "Port alterations"). The rule base's port acceptability is the
/// minimum over the engaged targets that are not yet past.
enum class PortReason {
    none,         ///< the offset is not to port (or the ship is returning to its track)
    allowed,      ///< port acceptability >= 0.5: no engaged target forbids it (overtaking,
                  ///< being overtaken, a static obstacle, or the forbidding targets are past)
    ramping,      ///< the alteration in force is no longer to port; the rate-limited offset is on its way
    last_resort,  ///< acceptability in (0, 0.5) (head-on, give-way): every candidate on the
                  ///< other side was predicted less safe (Rule 2(b))
    ruled_out,    ///< acceptability 0 (a stand-on target on the port side, Rule 17(c)): never chosen
};

/// One obstacle's contribution at the current outer step.
struct ObstacleAssessment {
    Encounter encounter;
    bool engaged = false;
    double psi_ca_deg = 0.0;   ///< the rule base's output (before the sign), 0 if not engaged
};

/// What the collision-avoidance mode commands at one outer step.
struct AvoidanceOutput {
    double offset_rad = 0.0;     ///< the applied (rate-limited) psi_ca, added to psi_tk
    double target_deg = 0.0;     ///< the combined psi_ca before rate limiting
    bool active = false;         ///< some obstacle is engaged, or the offset is still nonzero
    int selected = -1;           ///< index of the deciding obstacle, -1 if none / blended
    /// Rate-limited weight in [0, 1]: 1 while some obstacle is engaged, ramping to 0 after.
    double engagement = 0.0;
    /// COLREG navigator: the situation of the deciding target (no_risk if none, and always
    /// with the eq. (4) bases), and whether the ship is returning (every target acted for
    /// is past).
    Situation situation = Situation::no_risk;
    bool returning = false;
    /// COLREG navigator: why the offset points to port (none otherwise, and with the eq. (4) bases).
    PortReason port_reason = PortReason::none;
    /// COLREG navigator: the close-quarters helm order is in force; the inner steps then take
    /// the rudder from `ColregNavigator::close_quarters_rudder_rad`, not the course controller.
    bool close_quarters_helm = false;
};

/// Psi_ca from the 210-rule base (eq. 4-5) with a gate, hysteresis and a rate limit.
class CollisionAvoider {
public:
    /// Uses `engine` (inputs d_obs, v_rel, theta, phi; output psi_ca). Throws `fuzzy::Error`
    /// if the engine lacks those variables.
    CollisionAvoider(fuzzy::Engine engine, CollisionAvoidanceSettings settings,
                     std::size_t obstacle_count);

    /// The settings in use.
    [[nodiscard]] const CollisionAvoidanceSettings& settings() const noexcept {
        return settings_;
    }

    /// One outer step of `dt_min`: assesses every obstacle and returns the offset.
    AvoidanceOutput update(const Kinematics& own, double heading_rad,
                           std::span<const Kinematics> obstacles, double dt_min) noexcept;

    /// The assessments of the last `update`, one per obstacle.
    [[nodiscard]] const std::vector<ObstacleAssessment>& assessments() const noexcept {
        return assessments_;
    }

    /// Evaluates the rule base alone for one encounter (degrees, before the sign).
    [[nodiscard]] double psi_ca_deg(const Encounter& encounter) noexcept;

private:
    fuzzy::Engine engine_;
    fuzzy::Workspace workspace_;
    CollisionAvoidanceSettings settings_;
    std::size_t d_index_ = 0, v_index_ = 0, theta_index_ = 0, phi_index_ = 0, out_index_ = 0;
    std::vector<double> inputs_;
    std::vector<double> outputs_;
    std::vector<ObstacleAssessment> assessments_;
    double offset_rad_ = 0.0;
    double engagement_ = 0.0;
};

}  // namespace marine
