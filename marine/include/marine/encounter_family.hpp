#pragma once

#include <optional>
#include <random>
#include <string>
#include <string_view>

#include "marine/encounter.hpp"
#include "marine/scenario.hpp"
#include "marine/simulator.hpp"

/// \file
/// One-on-one encounter families per COLREG situation, and the per-run COLREG checks that
/// the one-on-one sweeps report (docs/marine.md, "One-on-one sweeps").

namespace marine {

/// Adds one moving target to `base` (own ship at its start, heading along the first leg)
/// whose encounter is of `situation` (head_on, crossing_give_way, crossing_stand_on,
/// overtaking or overtaken): speed 0.5-1.5 times the own speed, course drawn uniformly over
/// every course that gives the situation on a collision course (so the crossing angles cover
/// each sector), passing the own ship's straight course within 0.3 nm of a collision,
/// first seen 5.5-6.5 nm away (nearer when the closing speed is too slow to meet within
/// 40 min; never nearer than 2 nm). Rejection sampling on `classify`.
[[nodiscard]] Scenario one_on_one_encounter(const Scenario& base, Situation situation,
                                            std::mt19937& rng);

/// What a run did relative to COLREG's turn directions.
struct TurnVerdict {
    /// Largest alteration to port (deg, >= 0) and to starboard (deg, >= 0) of the applied
    /// avoidance offset over the run, not counting the return after the target is past.
    double max_port_deg = 0.0;
    double max_starboard_deg = 0.0;
    /// Largest alteration to port while the deciding target was one for which COLREG rules a
    /// port turn out: head-on (Rule 14), crossing from starboard (Rule 15), crossing from port
    /// while standing on (Rule 17(c)). The turns for an overtaking or overtaken target, or for
    /// a later encounter with the same ship, are not counted.
    double max_forbidden_port_deg = 0.0;
    /// The navigator's own account of those port offsets (`PortReason`, COLREG navigator only):
    /// the largest port offset made as a last resort while a head-on or give-way target still
    /// ahead allowed port only as that (acceptability in (0, 0.5)), and the largest one while a
    /// target still ahead ruled port out (acceptability 0, a stand-on target on the port side).
    /// The rest of `max_forbidden_port_deg` is allowed: for an overtaking, overtaken or static
    /// target while the forbidding one is past, or a rate-limited offset on its way back.
    double max_last_resort_port_deg = 0.0;
    double max_ruled_out_port_deg = 0.0;
    /// The side of the first applied offset beyond 1 deg: +1 port, -1 starboard, 0 none.
    int first_side = 0;
};

/// The turn verdict of a finished run (from its recorded avoidance offsets).
[[nodiscard]] TurnVerdict turn_verdict(const SimulationResult& result) noexcept;

/// A one-line COLREG verdict per obstacle, for any rule base: the situation at first
/// detection (5 nm, the classification's risk criterion, on the recorded states), then the
/// applied alterations before the closest approach (the return after it not counted) and
/// "ok" or "violation" (a port alteration, or none of 30 deg, for a head-on or give-way
/// target; a port alteration for a stand-on one). Obstacles separated by "; ".
[[nodiscard]] std::string colreg_verdict(const SimulationResult& result);

}  // namespace marine
