#include "marine/colreg_navigator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "fuzzy/error.hpp"
#include "marine/angles.hpp"
#include "own_path.hpp"

namespace marine {

namespace {

using detail::OwnPath;
using detail::rotate;
using detail::unit;

// The arc model from the present heading to `heading_rad`.
OwnPath arc_path(const OwnShipState& own, double speed, double heading_rad,
                 double turn_rate_deg_per_min, double horizon_min) noexcept {
    return OwnPath(speed, unit(own.heading_rad), angle_diff_rad(heading_rad, own.heading_rad),
                   unit(heading_rad), turn_rate_deg_per_min, horizon_min);
}

constexpr double kScoreTolerance = 0.05;
// An alteration keeps its side while it scores within this of the best (one alteration, held).
constexpr double kSideTolerance = 0.15;
// Below this best score no candidate passes beyond 0.6 nm (with the default pass distance
// and safety radius): the navigator then maximises the predicted pass.
constexpr double kSafeEnough = 0.2;
// The return's ordered heading leads the present heading by at most this (rad), on the side
// the blend turns.
constexpr double kReturnLead = deg_to_rad(150.0);

// The blend's turn from the track-keeping heading to the reference (rad). After an
// alteration of more than 90 deg the track-keeping heading may lie nearly astern of the
// reference; the blend then goes back the way the ship turned (through the original course),
// not on round the other side, which made a full circle.
double return_diff_rad(double reference_rad, double psi_tk_rad, double release_side) noexcept {
    double diff = angle_diff_rad(reference_rad, psi_tk_rad);
    if (release_side < 0.0 && diff > deg_to_rad(150.0)) diff -= 2.0 * pi;
    if (release_side > 0.0 && diff < -deg_to_rad(150.0)) diff += 2.0 * pi;
    return diff;
}

}  // namespace

bool ColregNavigator::is_colreg_engine(const fuzzy::Engine& engine) noexcept {
    return engine.find_input("situation").has_value();
}

// Settings by value, as declared in the header (plain settings structs); copied once.
// cppcheck-suppress passedByValue
ColregNavigator::ColregNavigator(fuzzy::Engine engine, CollisionAvoidanceSettings settings,
                                 std::size_t target_count, double safety_radius_nm,
                                 std::shared_ptr<const CloseQuartersHelm> helm)
    : engine_(std::move(engine)), settings_(settings), safety_radius_nm_(safety_radius_nm),
      helm_(helm ? std::move(helm)
                 : std::make_shared<const CloseQuartersHelm>(ShipParameters{}, settings.close_quarters_helm)) {
    if (settings_.combination == Combination::weighted) {
        throw fuzzy::Error(engine_.source(), "",
                           "combination weighted is defined for the eq. (4) rule bases only; the "
                           "COLREG navigator takes all_targets or most_threatening");
    }
    situation_in_ = engine_.input_index("situation");
    tcpa_in_ = engine_.input_index("tcpa");
    range_in_ = engine_.input_index("range");
    dcpa_in_ = engine_.input_index("dcpa");
    act_out_ = engine_.output_index("act");
    alteration_out_ = engine_.output_index("alteration");
    starboard_out_ = engine_.output_index("starboard");
    port_out_ = engine_.output_index("port");
    workspace_ = engine_.make_workspace();
    inputs_.assign(engine_.inputs().size(), 0.0);
    outputs_.assign(engine_.outputs().size(), 0.0);
    targets_.resize(target_count);
    classification_.risk_dcpa_nm = settings_.activation_dcpa_nm;
    classification_.risk_tcpa_min = settings_.prediction_horizon_min;
    const double step = settings_.candidate_step_deg;
    const int half = static_cast<int>(std::floor(settings_.max_alteration_deg / step + 1e-9));
    for (int k = -half; k <= half; ++k) candidates_deg_.push_back(k * step);
    scan_deg_.reserve(candidates_deg_.size() + 1);
    scan_figures_.reserve(candidates_deg_.size() + 1);
}

ColregDecision ColregNavigator::decide(Situation situation, double tcpa_min, double range_nm,
                                       double dcpa_nm) noexcept {
    inputs_[range_in_] = range_nm;
    inputs_[situation_in_] = static_cast<double>(static_cast<int>(situation));
    inputs_[tcpa_in_] = tcpa_min;
    inputs_[dcpa_in_] = dcpa_nm;
    engine_.evaluate(inputs_, outputs_, workspace_);
    const auto finite_or = [](double v, double fallback) { return std::isfinite(v) ? v : fallback; };
    ColregDecision d;
    d.act = finite_or(outputs_[act_out_], 0.0);
    d.alteration_deg = std::abs(finite_or(outputs_[alteration_out_], 30.0));
    d.starboard = std::clamp(finite_or(outputs_[starboard_out_], 1.0), 0.0, 1.0);
    d.port = std::clamp(finite_or(outputs_[port_out_], 1.0), 0.0, 1.0);
    return d;
}

double ColregNavigator::predicted_pass_nm(const OwnShipState& own, double speed_nm_per_min,
                                          double heading_rad, const Kinematics& target,
                                          double turn_rate_deg_per_min,
                                          double horizon_min) noexcept {
    return arc_path(own, speed_nm_per_min, heading_rad, turn_rate_deg_per_min, horizon_min)
        .pass_nm(target.position_nm - own.kinematics.position_nm, target.velocity_nm_per_min);
}

double ColregNavigator::close_quarters_rudder_rad(double desired_heading_rad, double heading_rad,
                                                  double yaw_rate_rad_per_min) const noexcept {
    return helm_->rudder_command_rad(desired_heading_rad, heading_rad, yaw_rate_rad_per_min);
}

double ColregNavigator::base_heading_rad(double psi_tk_rad, double heading_rad) const noexcept {
    const double diff = return_diff_rad(reference_rad_, psi_tk_rad, release_side_);
    const double base = wrap_rad(psi_tk_rad + engagement_ * diff);
    if (return_turn_ == 0.0) return base;
    // The blend (engagement weight 0.5/min) may swing the heading faster than the helm turns
    // the ship (20-35 deg/min): the ordered heading is kept within kReturnLead of the present
    // heading on the side the blend turns, so that the heading error never passes 180 deg and
    // the course controller turns the way the blend chose, not round the other side.
    const double lead = return_turn_ * angle_diff_rad(base, heading_rad);
    if (lead <= kReturnLead && lead >= -kReturnLead) return base;
    return wrap_rad(heading_rad + return_turn_ * kReturnLead);
}

// The fuzzy conjunction (minimum) of a candidate's side acceptability, safety and resolution.
double ColregNavigator::Figures::score() const noexcept {
    return std::min({acceptable, safe, resolves});
}

double ColregNavigator::danger(double pass_nm) const noexcept {
    const double span = settings_.pass_distance_nm - safety_radius_nm_;
    if (span <= 0.0) return pass_nm < safety_radius_nm_ ? 1.0 : 0.0;
    return std::clamp((settings_.pass_distance_nm - pass_nm) / span, 0.0, 1.0);
}

AvoidanceOutput ColregNavigator::update(const OwnShipState& own,
                                        std::span<const Kinematics> targets,
                                        double dt_min) noexcept {
    AvoidanceOutput out;
    const std::size_t n = std::min(targets.size(), targets_.size());
    const double speed = own.kinematics.velocity_nm_per_min.norm();
    const double horizon = settings_.prediction_horizon_min;
    const double turn_rate = settings_.predicted_turn_rate_deg_per_min;
    const bool all_targets =
        settings_.combination.value_or(Combination::all_targets) == Combination::all_targets;

    // The return heading must clear every target in range before any is released: it passes
    // each (or the range keeps opening) beyond the engagement distance with a margin, so that
    // steering it does not engage the target again at once.
    const double clear_nm =
        std::max(settings_.pass_distance_nm, settings_.activation_dcpa_nm) + 0.5;
    const OwnPath return_path = arc_path(own, speed, own.return_heading_rad, turn_rate, horizon);
    const auto return_pass_nm = [&](std::size_t i) {
        return return_path.pass_nm(targets[i].position_nm - own.kinematics.position_nm,
                                   targets[i].velocity_nm_per_min);
    };
    bool return_clear = true;
    for (std::size_t i = 0; i < n && return_clear; ++i) {
        const Eigen::Vector2d rel = targets[i].position_nm - own.kinematics.position_nm;
        if (rel.norm() > settings_.detection_range_nm) continue;
        return_clear = return_pass_nm(i) >= clear_nm;
    }

    bool any_engaged = false, any_acting = false;
    double best_tcpa = std::numeric_limits<double>::infinity(), best_range = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        ColregTarget& t = targets_[i];
        t.geometry = relative_geometry(own.kinematics, own.heading_rad, targets[i], classification_);
        const RelativeGeometry& g = t.geometry;
        const bool in_range = g.range_nm <= settings_.detection_range_nm;
        if (!t.engaged && in_range) {
            // A target released once engages again only for a closer CPA than the first
            // time: the return heading was checked to clear it, and a small prediction error
            // must not start a new encounter.
            // It is judged on the heading the ship returns on (turning included), not on the
            // straight line of a velocity that is still turning.
            ClassificationSettings cls = classification_;
            bool candidate = true;
            if (t.released) {
                cls.risk_dcpa_nm = std::numeric_limits<double>::infinity();
                candidate = return_pass_nm(i) < settings_.pass_distance_nm;
            }
            const Situation s = candidate ? classify(g, cls) : Situation::no_risk;
            if (s != Situation::no_risk) {
                t.engaged = true;
                t.acting = false;
                t.situation = s;  // Rule 13(d): fixed until released
            }
        } else if (t.engaged && (!in_range || (g.tcpa_min <= 0.0 && return_clear))) {
            t = ColregTarget{g, Situation::no_risk, false, false, false, {}, true};
        }
        if (!t.engaged) continue;
        t.decision = decide(t.situation, g.tcpa_min, g.range_nm, g.dcpa_nm);
        if (t.decision.act >= act_threshold) t.acting = true;
        any_engaged = true;
        any_acting = any_acting || t.acting;
        // The most urgent engaged target: the one closing soonest (ties: the nearer).
        const double urgency = g.tcpa_min > 0.0 ? g.tcpa_min : std::numeric_limits<double>::max();
        if (out.selected < 0 || urgency < best_tcpa ||
            (urgency == best_tcpa && g.range_nm < best_range)) {
            out.selected = static_cast<int>(i);
            best_tcpa = urgency;
            best_range = g.range_nm;
        }
    }

    if (any_engaged && !was_engaged_) {
        // A new encounter: alterations count from the ship's present heading, taken over at
        // once (the engagement weight jumps to 1), so that the alteration ramps from where the
        // ship points, even in the middle of a turn back to the track.
        reference_rad_ = wrap_rad(own.heading_rad - offset_rad_);
        engagement_ = 1.0;
        return_turn_ = 0.0;
    } else if (!any_engaged && was_engaged_) {
        // Released: the offset in force joins the reference, which the engagement weight
        // then blends back into the track-keeping heading, without a jump.
        release_side_ = offset_rad_ < 0.0 ? -1.0 : offset_rad_ > 0.0 ? 1.0 : 0.0;
        reference_rad_ = wrap_rad(reference_rad_ + offset_rad_);
        offset_rad_ = 0.0;
        // The blend turns from the reference towards the track-keeping heading.
        const double diff = return_diff_rad(reference_rad_, own.return_heading_rad, release_side_);
        return_turn_ = diff > 0.0 ? -1.0 : diff < 0.0 ? 1.0 : 0.0;
    }
    was_engaged_ = any_engaged;
    for (std::size_t i = 0; i < n; ++i) {
        ColregTarget& t = targets_[i];
        if (t.engaged && std::isnan(t.origin_deg)) {
            t.origin_deg = rad_to_deg(angle_diff_rad(own.heading_rad, reference_rad_));
        }
    }
    // The side of alteration `a_deg` for target `t` (-1 starboard, +1 port, 0 within a degree
    // of the heading it engaged on), and the rule base's acceptability of it.
    const auto side_of = [](const ColregTarget& t, double a_deg) {
        const double d = a_deg - t.origin_deg;
        return d < -1.0 ? -1 : d > 1.0 ? 1 : 0;
    };
    const auto acceptability = [&](const ColregTarget& t, double a_deg) {
        const int side = side_of(t, a_deg);
        return side < 0 ? t.decision.starboard : side > 0 ? t.decision.port : 1.0;
    };

    // Returning: every target acted for is past (range opening); the ship heads back
    // towards the track-keeping heading as far as the targets in range allow.
    // Once past, a target stays past until released (the return may close the range again,
    // at a safe distance).
    bool returning = any_acting;
    for (std::size_t i = 0; i < n; ++i) {
        ColregTarget& t = targets_[i];
        if (t.engaged && !t.past && t.geometry.tcpa_min <= 0.0) {
            // Past: the range opens, and (for a target acted for) the return heading would
            // pass it safely. Latched, so that a target on a nearly parallel course, whose
            // range opens and closes by turns, does not switch a side on and off.
            t.past = !t.acting || return_pass_nm(i) >= settings_.pass_distance_nm;
        }
        if (t.acting && !t.past) returning = false;
    }

    // Close quarters: a target acted for, not yet past, within `close_quarters_nm`.
    bool close_quarters = false;
    for (std::size_t i = 0; i < n; ++i) {
        const ColregTarget& t = targets_[i];
        close_quarters = close_quarters || (t.acting && !t.past &&
                                            t.geometry.range_nm <= settings_.close_quarters_nm);
    }
    const double close_quarters_turn_rad = deg_to_rad(settings_.close_quarters_turn_deg);

    if (!any_acting) {
        alteration_deg_ = 0.0;
    } else {
        const auto considered = [&](std::size_t i) {
            return all_targets || static_cast<int>(i) == out.selected;
        };
        double min_size = 0.0;
        for (std::size_t i = 0; i < n && !returning; ++i) {
            if (targets_[i].acting && considered(i)) {
                min_size = std::max(min_size, targets_[i].decision.alteration_deg);
            }
        }
        // One path per candidate; the trigonometry of the reference and the present heading
        // is shared by all of them.
        const Eigen::Vector2d own_dir = unit(own.heading_rad), reference_dir = unit(reference_rad_);
        const double reference_turn = angle_diff_rad(reference_rad_, own.heading_rad);
        // A candidate is predicted as the helm will fly it: hard over under the close-quarters
        // order (in force, or given for it), else the course controller's arc.
        const auto path_for = [&](double a_deg) {
            const double a = deg_to_rad(a_deg);
            double turn = reference_turn + a;  // both in [-pi, pi]: one wrap suffices
            if (turn > pi) turn -= 2.0 * pi;
            if (turn <= -pi) turn += 2.0 * pi;
            if (!returning && (close_quarters_order_ ||
                               (close_quarters && std::abs(turn) >= close_quarters_turn_rad))) {
                OwnPath path;
                helm_->predict(own.heading_rad, own.yaw_rate_rad_per_min, turn, horizon, path);
                return path;
            }
            return OwnPath(speed, own_dir, turn, rotate(reference_dir, unit(a)), turn_rate, horizon);
        };
        const auto figures = [&](double a_deg) {
            Figures f;
            const Eigen::Vector2d v = speed * rotate(reference_dir, unit(deg_to_rad(a_deg)));
            const OwnPath path = path_for(a_deg);
            for (std::size_t i = 0; i < n; ++i) {
                if (!considered(i)) continue;
                const ColregTarget& t = targets_[i];
                // A target that is past no longer constrains the side or the size.
                if (t.engaged && !t.past) {
                    f.acceptable = std::min(f.acceptable, acceptability(t, a_deg));
                    const double closing = (targets[i].velocity_nm_per_min - v).norm();
                    f.resolves = std::min(f.resolves, 0.8 + 0.2 * std::clamp((closing - 0.05) / 0.1, 0.0, 1.0));
                }
                if (t.geometry.range_nm > settings_.detection_range_nm) continue;
                f.pass_nm = std::min(f.pass_nm, path.pass_nm(targets[i].position_nm -
                                                                 own.kinematics.position_nm,
                                                             targets[i].velocity_nm_per_min));
            }
            f.safe = 1.0 - danger(f.pass_nm);
            return f;
        };
        // Clears: on heading reference + a every target in range passes beyond the engagement
        // distance with a margin.
        const auto clears = [&](double a_deg) {
            const OwnPath path = path_for(a_deg);
            for (std::size_t i = 0; i < n; ++i) {
                const Eigen::Vector2d rel = targets[i].position_nm - own.kinematics.position_nm;
                if (rel.norm() > settings_.detection_range_nm) continue;
                if (path.pass_nm(rel, targets[i].velocity_nm_per_min) < clear_nm) {
                    return false;
                }
            }
            return true;
        };
        // The return may not take a side that an engaged target not yet past rules out (a
        // stand-on target on the port side: Rule 17(c), keep course rather than turn to port
        // back towards the track).
        const auto return_allowed = [&](double a_deg) {
            for (std::size_t i = 0; i < n; ++i) {
                const ColregTarget& t = targets_[i];
                if (t.engaged && !t.past && considered(i) &&
                    acceptability(t, a_deg) <= 0.0) {
                    return false;
                }
            }
            return true;
        };
        const bool in_force = alteration_deg_ != 0.0 && std::abs(alteration_deg_) + 1e-9 >= min_size;
        const Figures current = in_force ? figures(alteration_deg_) : Figures{0.0, 0.0, 0.0, 0.0};
        bool decided = false;
        if (returning) {
            // Back towards the track-keeping heading as far as clears every target; else hold
            // the alteration while it stays safe.
            const double back_deg = rad_to_deg(angle_diff_rad(own.return_heading_rad, reference_rad_));
            if (clears(back_deg) && return_allowed(back_deg)) {
                alteration_deg_ = back_deg;
                decided = true;
            } else {
                const double step = settings_.candidate_step_deg * (back_deg > alteration_deg_ ? 1.0 : -1.0);
                for (double a = back_deg - step; (a - alteration_deg_) * step > 0.0; a -= step) {
                    if (clears(a) && return_allowed(a)) {
                        alteration_deg_ = a;
                        decided = true;
                        break;
                    }
                }
            }
            if (!decided && current.score() >= 1.0) decided = true;
        } else if (in_force && current.score() >= 1.0) {
            decided = true;  // the alteration in force scoring 1 cannot be bettered
        }
        if (!decided) {
            std::vector<double>& cand = scan_deg_;
            cand.clear();
            for (const double a : candidates_deg_) {
                if (std::abs(a) + 1e-9 >= min_size) cand.push_back(a);
            }
            std::vector<Figures>& figs = scan_figures_;
            figs.clear();
            double best = -1.0;
            for (const double a : cand) {
                figs.push_back(figures(a));
                // A side the rule base rules out (acceptability 0) is never taken.
                if (figs.back().acceptable > 0.0) best = std::max(best, figs.back().score());
            }
            const double side = alteration_deg_ > 0.0 ? 1.0 : alteration_deg_ < 0.0 ? -1.0 : 0.0;
            // When no candidate is safe enough, the side already taken is kept while some
            // alteration on it still passes at the safety radius: swapping sides in the middle
            // of a turn costs the turn made so far, and a ship swinging from one side to the
            // other (Rule 8: one alteration, readily apparent) is what puts it across a bow.
            bool hold_side = false;
            if (best < kSafeEnough && side != 0.0) {
                for (std::size_t k = 0; k < cand.size() && !hold_side; ++k) {
                    hold_side = cand[k] * side > 0.0 && figs[k].acceptable > 0.0 &&
                                figs[k].pass_nm >= safety_radius_nm_;
                }
            }
            double chosen = alteration_deg_, chosen_key = std::numeric_limits<double>::infinity();
            const bool keep = in_force && current.score() >= best - kSideTolerance && best >= kSafeEnough;
            for (std::size_t k = 0; k < cand.size() && !keep; ++k) {
                const Figures& f = figs[k];
                if (f.acceptable <= 0.0) continue;
                const double a = cand[k];
                double key = 0.0;
                if (best < kSafeEnough) {
                    // No candidate is safe enough: get as far off as possible, changing side
                    // only for a clearly wider pass, and not while the side taken still clears.
                    if (hold_side && a * side <= 0.0) continue;
                    key = -f.pass_nm + (side != 0.0 && a * side < 0.0 ? 0.2 : 0.0);
                } else if (f.score() < best - (a * side > 0.0 ? kSideTolerance : kScoreTolerance)) {
                    continue;
                } else {
                    // Smallest alteration, on the side already taken if any, starboard on a tie.
                    key = (side != 0.0 && a * side < 0.0 ? 1000.0 : 0.0) + std::abs(a) +
                          (a > 0.0 ? 0.5 : 0.0);
                }
                if (key < chosen_key) {
                    chosen_key = key;
                    chosen = a;
                }
            }
            alteration_deg_ = chosen;
        }
    }

    out.returning = returning;
    if (out.selected >= 0) out.situation = targets_[static_cast<std::size_t>(out.selected)].situation;
    out.target_deg = alteration_deg_;
    const double target_rad = deg_to_rad(alteration_deg_);
    // The close-quarters order: given for a large alteration at close quarters, it holds
    // until the ship has steadied on the ordered heading (the helm then hands back to the
    // course controller); a return to the track is never one.
    const double ordered_turn = angle_diff_rad(wrap_rad(reference_rad_ + target_rad), own.heading_rad);
    if (!any_acting || returning ||
        (close_quarters_order_ && helm_->settled(ordered_turn, own.yaw_rate_rad_per_min))) {
        close_quarters_order_ = false;
    } else if (!close_quarters_order_) {
        close_quarters_order_ = close_quarters && std::abs(ordered_turn) >= close_quarters_turn_rad;
    }
    out.close_quarters_helm = close_quarters_order_;
    if (close_quarters_order_) {
        // The helm steers to the ordered heading itself: a ramped heading would keep the
        // rudder off the stop, and the prediction flew it hard over.
        offset_rad_ = target_rad;
    } else {
        const double max_step = deg_to_rad(settings_.colreg_offset_rate_deg_per_min) * dt_min;
        offset_rad_ += std::clamp(target_rad - offset_rad_, -max_step, max_step);
    }
    out.offset_rad = offset_rad_;
    // Why the applied offset points to port, for the sweep's account of port alterations: the
    // worst acceptability, among the engaged targets still ahead, of the offset's side seen
    // from each target's own origin.
    const double offset_deg = rad_to_deg(offset_rad_);
    if (!returning && offset_deg > 0.0) {
        double port_ok = 1.0, commanded_ok = 1.0;
        for (std::size_t i = 0; i < n; ++i) {
            const ColregTarget& t = targets_[i];
            if (!t.engaged || t.past || !(all_targets || static_cast<int>(i) == out.selected)) continue;
            if (side_of(t, offset_deg) > 0) port_ok = std::min(port_ok, t.decision.port);
            commanded_ok = std::min(commanded_ok, acceptability(t, alteration_deg_));
        }
        out.port_reason = port_ok >= 0.5            ? PortReason::allowed
                          : commanded_ok >= 0.5     ? PortReason::ramping
                          : port_ok <= 0.0          ? PortReason::ruled_out
                                                    : PortReason::last_resort;
    }
    const double max_w = settings_.engagement_rate_per_min * dt_min;
    engagement_ += std::clamp((any_engaged ? 1.0 : 0.0) - engagement_, -max_w, max_w);
    out.engagement = engagement_;
    // The return ends once the blend is out and the ship heads within 90 deg of the track.
    if (!any_engaged && engagement_ <= 0.0 &&
        std::abs(angle_diff_rad(own.return_heading_rad, own.heading_rad)) < 0.5 * pi) {
        return_turn_ = 0.0;
    }
    out.active = any_engaged || std::abs(offset_rad_) > 1e-9 || engagement_ > 1e-9;
    return out;
}

}  // namespace marine
