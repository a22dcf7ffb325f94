#pragma once

#include <cstddef>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "fuzzy/engine.hpp"
#include "marine/close_quarters_helm.hpp"
#include "marine/collision_avoidance.hpp"
#include "marine/encounter.hpp"

namespace marine {

/// What the COLREG rule base decides for one engaged target (outputs of
/// rules/collision_avoidance_colreg.json).
struct ColregDecision {
    double act = 0.0;             ///< >= 0.5: alter course now; below: keep course and speed
    double alteration_deg = 0.0;  ///< least size of the alteration
    double starboard = 1.0;       ///< acceptability of an alteration to starboard, [0, 1]
    double port = 1.0;            ///< acceptability of an alteration to port, [0, 1]
};

/// One target as the COLREG navigator sees it.
struct ColregTarget {
    RelativeGeometry geometry;               ///< at the last update
    Situation situation = Situation::no_risk;  ///< fixed from engagement to release
    bool engaged = false;                    ///< classified with a risk of collision, not yet released
    bool acting = false;                     ///< the rule base said act (latched until release)
    bool past = false;                       ///< the range opened (and, if acted for, the return heading clears it); latched
    ColregDecision decision;                 ///< the rule base's last output
    bool released = false;                   ///< released at least once (it engages again only closer)
    /// The own heading when the target engaged, relative to the reference course (deg,
    /// positive to port; NaN until set): the target's sides count from it, so that a target
    /// engaging while an alteration is in force sees a turn back towards the track as the
    /// turn to port (or starboard) that it is.
    double origin_deg = std::numeric_limits<double>::quiet_NaN();
};

/// What the navigator needs besides the targets at one outer step.
struct OwnShipState {
    Kinematics kinematics;             ///< position and velocity over ground
    double heading_rad = 0.0;          ///< present heading
    double yaw_rate_rad_per_min = 0.0; ///< present rate of turn (positive to port)
    double return_heading_rad = 0.0;   ///< the track-keeping heading it would steer without targets
};

/// The COLREG navigator (docs/marine.md, "The COLREG navigator"): classifies every target,
/// asks the rule base per engaged target whether to act, how much and to which side, and
/// picks one course alteration that every target in range allows.
///
/// Alterations are measured from the reference course: the heading the own ship steered when
/// the first target of an encounter engaged (held, in either track-keeping region, until every
/// target is released and the blend back to track keeping is over). Candidate alterations a
/// (every `candidate_step_deg` up to +-`max_alteration_deg`) are scored with the fuzzy conjunction (minimum) of
/// - safe(a) = 1 - max over all targets in range of the danger of the predicted closest pass
///   (1 at or inside the safety radius, 0 at `pass_distance_nm` or beyond), the own ship first
///   turning along a circular arc at `predicted_turn_rate_deg_per_min`, then holding a; at
///   close quarters (a target acted for within `close_quarters_nm`), a turn of at least
///   `close_quarters_turn_deg` is predicted as the close-quarters helm flies it
///   (`CloseQuartersHelm`: the ship model, rudder hard over), and is then flown so;
/// - acceptable(a) = min over engaged targets not yet past of the rule base's acceptability
///   of a's side, seen from the heading the ship had when the target engaged (its origin)
///   (the `all_targets` combination; `most_threatening` counts only the most urgent target);
/// - resolves(a) = 0.8 + 0.2 ramp(|relative velocity after the turn|, 0.05 -> 0.15 nm/min) for
///   each engaged target (minimum): an alteration that runs parallel to a target of the same
///   speed never ends the encounter, so a larger one that lets it pass is preferred;
/// and the smallest alteration of at least the largest required size whose score is within
/// 0.05 of the best (0.15 on the side already taken) is taken. The alteration in force is
/// kept while it scores within 0.15 of the best, so the own ship makes one alteration and
/// holds it. A target is released when it
/// is past (range opening) and the return heading passes it at `pass_distance_nm` or more.
class ColregNavigator {
public:
    /// Uses `engine` (inputs situation, tcpa, range, dcpa; outputs act, alteration, starboard, port).
    /// Throws `fuzzy::Error` if the engine lacks one of them.
    /// `helm` is the close-quarters helm of the own ship (its prediction flies the ship's
    /// model); empty: one for the default ship and `settings.close_quarters_helm`.
    ColregNavigator(fuzzy::Engine engine, CollisionAvoidanceSettings settings,
                    std::size_t target_count, double safety_radius_nm,
                    std::shared_ptr<const CloseQuartersHelm> helm = {});

    /// The rule base's `act` output at or above this means "alter course now" (and, for a
    /// stand-on target, marks the action point that `mvff bench` judges by).
    static constexpr double act_threshold = 0.5;

    /// True if `engine` has the variables of a COLREG rule base (an input "situation").
    [[nodiscard]] static bool is_colreg_engine(const fuzzy::Engine& engine) noexcept;

    /// One outer step of `dt_min`.
    AvoidanceOutput update(const OwnShipState& own, std::span<const Kinematics> targets,
                           double dt_min) noexcept;

    /// The rule base alone for one target.
    [[nodiscard]] ColregDecision decide(Situation situation, double tcpa_min, double range_nm,
                                        double dcpa_nm) noexcept;

    /// The heading to steer before the avoidance offset: the track-keeping heading
    /// `psi_tk_rad` blended towards the reference course by the engagement weight; during the
    /// return after a release, kept within 150 deg of the own heading `heading_rad` on the
    /// side the blend turns (so the heading error never wraps past 180 deg).
    [[nodiscard]] double base_heading_rad(double psi_tk_rad, double heading_rad) const noexcept;

    /// The close-quarters helm's rudder command (rad, positive to port), for the inner steps
    /// while the last update's `AvoidanceOutput::close_quarters_helm` is set.
    [[nodiscard]] double close_quarters_rudder_rad(double desired_heading_rad, double heading_rad,
                                                   double yaw_rate_rad_per_min) const noexcept;

    /// The close-quarters helm (its prediction flies the own ship's model).
    [[nodiscard]] const CloseQuartersHelm& close_quarters_helm() const noexcept { return *helm_; }

    /// The targets after the last update.
    [[nodiscard]] const std::vector<ColregTarget>& targets() const noexcept { return targets_; }

    /// The alteration in force (deg from the leg's course, positive to port, before the
    /// rate limit); 0 when none.
    [[nodiscard]] double alteration_deg() const noexcept { return alteration_deg_; }

    /// Closest predicted distance (nm) to `target` (straight motion) if the own ship, from
    /// `own`, turns to `heading_rad` at `turn_rate_deg_per_min` along a circular arc at
    /// `speed_nm_per_min` (flown as chords of at most 20 deg) and then holds it, within
    /// `horizon_min`.
    [[nodiscard]] static double predicted_pass_nm(const OwnShipState& own, double speed_nm_per_min,
                                                  double heading_rad, const Kinematics& target,
                                                  double turn_rate_deg_per_min,
                                                  double horizon_min) noexcept;

private:
    [[nodiscard]] double danger(double pass_nm) const noexcept;

    fuzzy::Engine engine_;
    fuzzy::Workspace workspace_;
    CollisionAvoidanceSettings settings_;
    ClassificationSettings classification_;
    double safety_radius_nm_;
    std::size_t situation_in_ = 0, tcpa_in_ = 0, range_in_ = 0, dcpa_in_ = 0;
    std::size_t act_out_ = 0, alteration_out_ = 0, starboard_out_ = 0, port_out_ = 0;
    std::vector<double> inputs_, outputs_;
    std::vector<ColregTarget> targets_;
    std::vector<double> candidates_deg_;
    /// One candidate's fuzzy figures.
    struct Figures {
        double acceptable = 1.0, safe = 1.0, resolves = 1.0, pass_nm = 1e9;
        [[nodiscard]] double score() const noexcept;
    };
    std::vector<double> scan_deg_;
    std::vector<Figures> scan_figures_;
    double alteration_deg_ = 0.0;
    double reference_rad_ = 0.0;
    double release_side_ = 0.0;  ///< side of the alteration at the last release (-1 starboard)
    double return_turn_ = 0.0;   ///< side the return blend turns (-1 starboard), 0 when none
    std::shared_ptr<const CloseQuartersHelm> helm_;
    bool close_quarters_order_ = false;  ///< the close-quarters helm order is in force
    bool was_engaged_ = false;
    double offset_rad_ = 0.0;
    double engagement_ = 0.0;
};

}  // namespace marine
