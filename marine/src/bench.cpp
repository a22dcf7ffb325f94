#include "marine/bench.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>

#include "fuzzy/io/json_loader.hpp"
#include "marine/angles.hpp"
#include "marine/colreg_navigator.hpp"
#include "marine/output.hpp"
#include "marine/scenario.hpp"
#include "marine/track_keeping.hpp"
#include "svg_text.hpp"

namespace marine {

namespace {

bool stands_on(Situation s) noexcept {
    return s == Situation::crossing_stand_on || s == Situation::overtaken;
}

std::string fixed(double v, int digits) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(digits) << v;
    return s.str();
}

// "stbd 35" / "port 12" for a signed alteration (positive to port).
std::string side_text(double deg) {
    return (deg > 0.0 ? "port " : "stbd ") + fixed(std::abs(deg), 0);
}

// "T1 head_on", or "T1 head_on, then crossing_give_way" when the tracked situation differs.
std::string target_label(const TargetVerdict& t) {
    std::string label = t.name + " " + std::string(to_string(t.initial_situation));
    if (t.engaged_min && t.situation != t.initial_situation) label += ", then " + std::string(to_string(t.situation));
    return label;
}

std::vector<Kinematics> targets_at(const Scenario& sc, double t) {
    std::vector<Kinematics> k;
    k.reserve(sc.obstacles.size());
    for (const ObstacleSpec& o : sc.obstacles) k.push_back({o.position_at(t), o.velocity_at(t)});
    return k;
}

// The stand-on action point's criterion (BenchSettings): the crisp one, or the rule base's.
class ActionPoint {
public:
    ActionPoint(const SimulationResult& run, const BenchSettings& settings) {
        if (settings.stand_on_action_tcpa_min || settings.stand_on_action_dcpa_nm) {
            tcpa_min_ = settings.stand_on_action_tcpa_min.value_or(12.0);
            dcpa_nm_ = settings.stand_on_action_dcpa_nm.value_or(1.0);
            return;
        }
        const Scenario& sc = run.scenario;
        std::optional<fuzzy::Engine> engine;
        if (!sc.collision_avoidance_rules.empty()) {
            fuzzy::Engine own = fuzzy::load_engine(sc.collision_avoidance_rules);
            if (ColregNavigator::is_colreg_engine(own)) engine = std::move(own);
        }
        if (!engine) engine = fuzzy::load_engine(resolve_rule_file(settings.stand_on_rules, {}));
        rules_.emplace(std::move(*engine), CollisionAvoidanceSettings{}, 0, sc.safety_radius_nm);
    }

    [[nodiscard]] bool reached(Situation situation, const RelativeGeometry& g) {
        if (rules_) {
            return g.tcpa_min > 0.0 &&
                   rules_->decide(situation, g.tcpa_min, g.range_nm, g.dcpa_nm).act >=
                       ColregNavigator::act_threshold;
        }
        return g.tcpa_min > 0.0 && g.tcpa_min <= tcpa_min_ && g.dcpa_nm < dcpa_nm_;
    }

private:
    std::optional<ColregNavigator> rules_;
    double tcpa_min_ = 0.0, dcpa_nm_ = 0.0;
};

TargetVerdict judge(const SimulationResult& run, std::size_t index, const BenchSettings& settings,
                    ActionPoint& action_point);

}  // namespace

TargetVerdict judge_target(const SimulationResult& run, std::size_t index, const BenchSettings& settings) {
    ActionPoint action_point(run, settings);
    return judge(run, index, settings, action_point);
}

namespace {

TargetVerdict judge(const SimulationResult& run, std::size_t index, const BenchSettings& settings,
                    ActionPoint& action_point) {
    const Scenario& sc = run.scenario;
    const ShipModel model(sc.ship);
    TargetVerdict v;
    v.name = sc.obstacles.at(index).name;
    if (index < run.summary.obstacles.size()) {
        v.min_distance_nm = run.summary.obstacles[index].min_distance_nm;
        v.time_of_min_min = run.summary.obstacles[index].time_of_min_min;
    }
    v.collision = v.min_distance_nm < sc.collision_radius_nm;
    v.clear_of_safety_radius = v.min_distance_nm >= sc.safety_radius_nm;

    // The nominal situation, from the geometry at the start whatever the range.
    if (!run.samples.empty()) {
        const Sample& s0 = run.samples.front();
        const Kinematics own{{s0.ship.x_nm, s0.ship.y_nm}, model.velocity_nm_per_min(s0.ship)};
        v.initial_situation = classify(own, s0.ship.heading_rad, targets_at(sc, s0.time_min)[index],
                                       settings.classification);
    }
    // Every target's first assigned situation and when (the tracker holds it per Rule 13(d)).
    EncounterTracker tracker(sc.obstacles.size(), settings.classification, sc.avoidance.detection_range_nm);
    std::vector<Situation> assigned(sc.obstacles.size(), Situation::no_risk);
    std::vector<double> assigned_at(sc.obstacles.size(), 0.0);
    std::vector<std::size_t> assigned_sample(sc.obstacles.size(), run.samples.size());
    for (std::size_t i = 0; i < run.samples.size(); ++i) {
        const Sample& s = run.samples[i];
        const Kinematics own{{s.ship.x_nm, s.ship.y_nm}, model.velocity_nm_per_min(s.ship)};
        const std::vector<Situation>& now = tracker.update(own, s.ship.heading_rad, targets_at(sc, s.time_min));
        for (std::size_t k = 0; k < now.size(); ++k) {
            if (assigned[k] == Situation::no_risk && now[k] != Situation::no_risk) {
                assigned[k] = now[k];
                assigned_at[k] = s.time_min;
                assigned_sample[k] = i;
            }
        }
    }
    // Whether the own ship was giving way to another target at `t` (engaged, before its CPA).
    const auto giving_way_to_another = [&](double t) {
        for (std::size_t k = 0; k < sc.obstacles.size(); ++k) {
            if (k == index || !own_ship_gives_way(assigned[k])) continue;
            const double cpa = k < run.summary.obstacles.size() ? run.summary.obstacles[k].time_of_min_min : 0.0;
            if (assigned_at[k] <= t && t <= cpa) return true;
        }
        return false;
    };
    const std::size_t first = assigned_sample[index];
    if (assigned[index] != Situation::no_risk) {
        v.situation = assigned[index];
        v.engaged_min = assigned_at[index];
    }
    if (!v.engaged_min) {
        v.verdict = v.initial_situation == Situation::no_risk ? "-" : "- (no risk once in range)";
        return v;
    }

    // What a mariner judges is the alteration ORDERED for the target: the desired heading
    // relative to the ship's heading when the target became a risk (the sample of the
    // engagement, whose order already answers the target). The residual swing of a manoeuvre
    // begun before (e.g. the return to the track) carries the ship on past that heading, but
    // it is not an alteration for this target. Judged while the target is engaged: from the engagement to
    // the instant the navigator itself found it past and clearing (`ObstacleSummary::past_min`,
    // one definition for both), or to the CPA for navigators that do not say; resuming the
    // track after that is not action to avoid collision (Rules 8, 16, 17 govern action while
    // risk of collision exists).
    const double reference = run.samples[first].ship.heading_rad;
    const std::optional<double> past_min =
        index < run.summary.obstacles.size() ? run.summary.obstacles[index].past_min : std::nullopt;
    const double judged_until = past_min && *past_min >= v.engaged_min.value() ? *past_min : v.time_of_min_min;
    double offset_rad = 0.0, previous = reference;
    int excursion_sign = 0;  // of the first alteration, while it lasts
    bool first_done = false;
    bool early_for_another = false;  // the stand-on ship left its course while giving way to another target
    for (std::size_t i = first; i < run.samples.size(); ++i) {
        const Sample& s = run.samples[i];
        if (s.time_min > judged_until + 1e-9) break;
        offset_rad += angle_diff_rad(s.psi_d_rad, previous);
        previous = s.psi_d_rad;
        const double deg = rad_to_deg(offset_rad);
        if (stands_on(v.situation) && !v.action_point_min) {
            const Kinematics own{{s.ship.x_nm, s.ship.y_nm}, model.velocity_nm_per_min(s.ship)};
            const RelativeGeometry g = relative_geometry(own, s.ship.heading_rad, targets_at(sc, s.time_min)[index],
                                                         settings.classification);
            if (action_point.reached(v.situation, g)) v.action_point_min = s.time_min;
        }
        const bool altered = std::abs(deg) >= settings.alteration_threshold_deg;
        if (altered && deg > 0.0) v.port_turn = true;
        if (altered && stands_on(v.situation) && !v.action_point_min && v.stand_on_kept) {
            v.stand_on_kept = false;
            // Giving way to another target, or acting for another whose action point came
            // first (the run records which target the navigator decided for; that target's
            // own verdict judges whether the action was due).
            early_for_another = giving_way_to_another(s.time_min) ||
                                (s.target_obstacle >= 0 && static_cast<std::size_t>(s.target_obstacle) != index);
        }
        if (!first_done) {
            if (excursion_sign == 0 && altered) {
                excursion_sign = deg > 0.0 ? 1 : -1;
                v.first_alteration_min = s.time_min;
                v.first_alteration_deg = deg;
            } else if (excursion_sign != 0) {
                if (deg * excursion_sign > std::abs(*v.first_alteration_deg)) v.first_alteration_deg = deg;
                // The first excursion ends when the heading comes back through the reference.
                if (deg * excursion_sign <= 0.0) first_done = true;
            }
        }
    }

    switch (v.situation) {
        case Situation::head_on:
        case Situation::crossing_give_way:
            if (!v.first_alteration_deg) {
                v.verdict = "no alteration";
            } else if (*v.first_alteration_deg > 0.0) {
                v.verdict = "first alteration to port";
            } else if (std::round(std::abs(*v.first_alteration_deg)) < settings.readily_apparent_deg) {
                v.verdict = "alteration too small (" + fixed(std::abs(*v.first_alteration_deg), 0) + " deg)";
            } else {
                v.verdict = "ok";
            }
            break;
        case Situation::crossing_stand_on:
            if (v.port_turn) {
                v.verdict = "port turn (Rule 17(c))";
            } else if (!v.stand_on_kept) {
                v.verdict = early_for_another ? "- (altered early, acting for another target)"
                                              : "course altered before the action point";
            } else {
                v.verdict = "ok";
            }
            break;
        case Situation::overtaken:
            if (!v.stand_on_kept) {
                v.verdict = early_for_another ? "- (altered early, acting for another target)"
                                              : "course altered before the action point";
            } else {
                v.verdict = "ok";
            }
            break;
        case Situation::overtaking:
        case Situation::static_obstacle:
            v.verdict = v.clear_of_safety_radius ? "ok" : "not kept clear";
            break;
        case Situation::no_risk:
            v.verdict = "-";
            break;
    }
    v.colreg_ok = v.verdict == "ok" || v.verdict[0] == '-';
    return v;
}

}  // namespace

BenchRow bench_row(const SimulationResult& run, const BenchSettings& settings) {
    const Scenario& sc = run.scenario;
    const Summary& s = run.summary;
    BenchRow row;
    row.scenario = sc.name;
    row.min_distance_nm = s.min_distance_nm;
    row.collision = s.collision;
    row.clear_of_safety_radius = s.clear_of_safety_radius;
    row.reached_goal = s.reached_goal;
    row.path_length_nm = s.path_length_nm;
    row.max_cross_track_nm = s.max_cross_track_nm;

    // Distance made good along the track, from the start's foot on the first leg.
    const auto& wp = sc.waypoints;
    double made_good = -leg_geometry(wp[0], wp[1], sc.start_nm).along_track_nm;
    if (!run.samples.empty()) {
        // The final state (the last sample): a run that reached the goal stops within the
        // acceptance radius of it, so the whole track length would overstate the progress.
        const Sample& last = run.samples.back();
        const std::size_t leg = std::min(last.leg, wp.size() - 2);
        for (std::size_t i = 0; i < leg; ++i) made_good += (wp[i + 1] - wp[i]).norm();
        made_good += leg_geometry(wp[leg], wp[leg + 1], {last.ship.x_nm, last.ship.y_nm}).along_track_nm;
    }
    row.extra_path_nm = s.path_length_nm - made_good;
    const double speed = sc.speed_nm_per_min > 0.0 ? sc.speed_nm_per_min : sc.ship.steady_speed_nm_per_min();
    row.time_lost_min = s.time_min - made_good / speed;
    for (std::size_t i = 1; i < run.samples.size(); ++i) {
        row.rudder_travel_deg += std::abs(rad_to_deg(run.samples[i].ship.rudder_rad - run.samples[i - 1].ship.rudder_rad));
    }
    ActionPoint action_point(run, settings);
    for (std::size_t k = 0; k < sc.obstacles.size(); ++k) {
        row.targets.push_back(judge(run, k, settings, action_point));
    }
    return row;
}

BenchReport run_bench(const std::filesystem::path& suite_dir, const BenchSettings& settings) {
    std::error_code ec;
    if (!std::filesystem::is_directory(suite_dir, ec)) {
        throw ScenarioError(suite_dir.string(), "", "not a folder of scenario files");
    }
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(suite_dir)) {
        if (entry.is_regular_file() && entry.path().extension() == ".json") files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) throw ScenarioError(suite_dir.string(), "", "no *.json scenario files in this folder");
    BenchReport report;
    for (const auto& file : files) {
        Scenario scenario = load_scenario(file);
        if (!settings.track_keeping_rules.empty()) scenario.track_keeping_rules = settings.track_keeping_rules;
        if (!settings.collision_avoidance_rules.empty()) {
            scenario.collision_avoidance_rules = settings.collision_avoidance_rules;
        }
        report.runs.push_back(simulate(scenario));
        report.rows.push_back(bench_row(report.runs.back(), settings));
    }
    return report;
}

std::string bench_csv(const std::vector<BenchRow>& rows) {
    std::ostringstream out;
    out << std::setprecision(6);
    out << "scenario,min_distance_nm,collision,clear_of_safety_radius,reached_goal,extra_path_nm,"
           "max_cross_track_nm,time_lost_min,rudder_travel_deg,target,initial_situation,situation,target_min_distance_nm,"
           "target_collision,target_clear,first_alteration_deg,first_alteration_min,port_turn,"
           "action_point_min,stand_on_kept,colreg_ok,verdict\n";
    const auto opt = [](const std::optional<double>& v) {
        std::ostringstream s;
        s << std::setprecision(6);
        if (v) s << *v;
        return s.str();
    };
    for (const BenchRow& r : rows) {
        std::ostringstream head;
        head << std::setprecision(6) << r.scenario << ',' << opt(r.min_distance_nm) << ',' << r.collision << ','
             << r.clear_of_safety_radius << ',' << r.reached_goal << ',' << r.extra_path_nm << ','
             << r.max_cross_track_nm << ',' << r.time_lost_min << ',' << r.rudder_travel_deg;
        if (r.targets.empty()) out << head.str() << ",,,,,,,,,,,,,\n";
        for (const TargetVerdict& t : r.targets) {
            out << head.str() << ',' << t.name << ',' << to_string(t.initial_situation) << ','
                << to_string(t.situation) << ',' << t.min_distance_nm << ','
                << t.collision << ',' << t.clear_of_safety_radius << ',' << opt(t.first_alteration_deg) << ','
                << opt(t.first_alteration_min) << ',' << t.port_turn << ',' << opt(t.action_point_min) << ','
                << t.stand_on_kept << ',' << t.colreg_ok << ",\"" << t.verdict << "\"\n";
        }
    }
    return out.str();
}

std::string bench_markdown(const std::vector<BenchRow>& rows) {
    std::ostringstream out;
    out << "| scenario | targets: situation, first alteration, verdict | min distance (nm) | >= safety | "
           "collision | extra path (nm) | max cross-track (nm) | time lost (min) | rudder travel (deg) |\n"
           "|---|---|---|---|---|---|---|---|---|\n";
    std::size_t clear = 0, collisions = 0, colreg_ok = 0, judged = 0;
    for (const BenchRow& r : rows) {
        std::string cell;
        for (const TargetVerdict& t : r.targets) {
            if (!cell.empty()) cell += "; ";
            cell += target_label(t);
            if (t.first_alteration_deg) cell += " (" + side_text(*t.first_alteration_deg) + ")";
            cell += ": " + t.verdict;
            if (t.situation != Situation::no_risk) {
                ++judged;
                colreg_ok += t.colreg_ok ? 1 : 0;
            }
        }
        clear += r.clear_of_safety_radius ? 1 : 0;
        collisions += r.collision ? 1 : 0;
        out << "| " << r.scenario << " | " << cell << " | "
            << (r.min_distance_nm ? fixed(*r.min_distance_nm, 2) : std::string("-")) << " | "
            << (r.clear_of_safety_radius ? "yes" : "**no**") << " | " << (r.collision ? "**yes**" : "no") << " | "
            << fixed(r.extra_path_nm, 2) << " | " << fixed(r.max_cross_track_nm, 2) << " | "
            << fixed(r.time_lost_min, 1) << " | " << fixed(r.rudder_travel_deg, 0) << " |\n";
    }
    out << "\n" << rows.size() << " scenarios: " << clear << " clear of the safety radius, " << collisions
        << " with a collision; COLREG verdict ok for " << colreg_ok << " of " << judged << " judged targets.\n";
    return out.str();
}

void write_bench(const BenchReport& report, const std::filesystem::path& dir) {
    write_text_file(dir / "results.csv", bench_csv(report.rows));
    const std::string md = bench_markdown(report.rows);
    write_text_file(dir / "results.md", md);
    std::ostringstream html;
    html << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>mvff bench</title>\n"
            "<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}"
            "td,th{border:1px solid #bbb;padding:3px 6px;font-size:13px}img{max-width:640px}</style>"
            "</head><body>\n<h1>mvff bench</h1>\n<p>Verdict logic and columns: docs/marine.md, "
            "\"Benchmark suite\". Each scenario's folder holds trajectory.csv, summary.json, "
            "trajectory.svg and headings.svg.</p>\n<table>\n<tr><th>scenario</th><th>targets</th>"
            "<th>min distance (nm)</th><th>&gt;= safety</th><th>collision</th><th>extra path (nm)</th>"
            "<th>max cross-track (nm)</th><th>time lost (min)</th><th>rudder travel (deg)</th></tr>\n";
    for (const BenchRow& r : report.rows) {
        std::string cell;
        for (const TargetVerdict& t : r.targets) {
            if (!cell.empty()) cell += "<br>";
            cell += detail::escape(target_label(t) +
                                   (t.first_alteration_deg ? " (" + side_text(*t.first_alteration_deg) + ")" : "") +
                                   ": " + t.verdict);
        }
        html << "<tr><td><a href=\"#" << detail::escape(r.scenario) << "\">" << detail::escape(r.scenario)
             << "</a></td><td>" << cell << "</td><td>"
             << (r.min_distance_nm ? fixed(*r.min_distance_nm, 2) : std::string("-")) << "</td><td>"
             << (r.clear_of_safety_radius ? "yes" : "<b>no</b>") << "</td><td>"
             << (r.collision ? "<b>yes</b>" : "no") << "</td><td>" << fixed(r.extra_path_nm, 2) << "</td><td>"
             << fixed(r.max_cross_track_nm, 2) << "</td><td>" << fixed(r.time_lost_min, 1) << "</td><td>"
             << fixed(r.rudder_travel_deg, 0) << "</td></tr>\n";
    }
    html << "</table>\n";
    for (const SimulationResult& run : report.runs) {
        const std::string name = detail::escape(run.scenario.name);
        html << "<h2 id=\"" << name << "\">" << name << "</h2>\n<img src=\"" << name << "/trajectory.svg\" alt=\""
             << name << "\">\n<img src=\"" << name << "/headings.svg\" alt=\"" << name << " headings\">\n";
        write_run(run, dir / run.scenario.name);
    }
    html << "</body></html>\n";
    write_text_file(dir / "index.html", html.str());
}

}  // namespace marine
