#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "marine/encounter.hpp"
#include "marine/simulator.hpp"

namespace marine {

/// How `mvff bench` judges a run (docs/marine.md, "Benchmark suite").
struct BenchSettings {
    /// A heading more than this off the reference heading counts as an alteration of course.
    double alteration_threshold_deg = 5.0;
    /// Rule 8(b): an alteration "large enough to be readily apparent"; 30 deg is the figure
    /// most guidance and published evaluations use.
    double readily_apparent_deg = 30.0;
    /// The stand-on ship's action point (Rule 17(a)(ii)/(b)); before it the stand-on ship
    /// keeps course. Unset (the default): the COLREG rule base's own criterion, the first
    /// instant at which its `act` output for the target's stand-on situation reaches
    /// `ColregNavigator::act_threshold` on the recorded geometry (tcpa, range, dcpa), so the
    /// verdict and the navigator read one criterion from one file: the run's
    /// collision-avoidance file when it is a COLREG base, else `stand_on_rules`. Set either
    /// figure to judge by a crisp criterion instead: the straight-line CPA closer than
    /// `stand_on_action_dcpa_nm` (1 nm when unset) within `stand_on_action_tcpa_min` (12 min
    /// when unset).
    std::optional<double> stand_on_action_tcpa_min;
    std::optional<double> stand_on_action_dcpa_nm;
    /// The COLREG rule base whose criterion judges runs made with another (e.g. the table base).
    std::filesystem::path stand_on_rules = "collision_avoidance_colreg.json";
    ClassificationSettings classification;
    /// When set, every scenario of the suite runs with these rule files instead of its own
    /// (`mvff bench --collision-avoidance-rules`, to compare navigators on one suite).
    std::filesystem::path track_keeping_rules;
    std::filesystem::path collision_avoidance_rules;
};

/// The COLREG verdict on one target of a run.
struct TargetVerdict {
    std::string name;
    /// The situation the start geometry gives (range ignored): what the suite sets up.
    Situation initial_situation = Situation::no_risk;
    /// The first situation the tracker assigns in the run (within detection range, with the
    /// own ship's actual motion; held per Rule 13(d)); the verdict is on this one. no_risk if
    /// the target never became a risk (e.g. an earlier alteration took it out of danger).
    Situation situation = Situation::no_risk;
    std::optional<double> engaged_min;         ///< when that situation was first assigned
    double min_distance_nm = 0.0;
    double time_of_min_min = 0.0;
    bool collision = false;
    bool clear_of_safety_radius = true;
    /// The first alteration ordered for the target while it is engaged (from `engaged_min`
    /// to the navigator's `ObstacleSummary::past_min`, else to the CPA): signed peak of the
    /// first excursion of the desired heading, relative to the heading at `engaged_min`,
    /// beyond the threshold (deg, positive to port), and when it began.
    std::optional<double> first_alteration_deg;
    std::optional<double> first_alteration_min;
    bool port_turn = false;                    ///< some ordered excursion to port beyond the threshold, while engaged
    std::optional<double> action_point_min;    ///< stand-on situations: the action point
    bool stand_on_kept = true;                 ///< stand-on: no alteration before the action point
    bool colreg_ok = true;                     ///< the verdict below is "ok" or starts with "-"
    std::string verdict;                       ///< "ok", "-..." (no obligation) or what was wrong
};

/// One scenario of a suite: the run's figures and a verdict per target.
struct BenchRow {
    std::string scenario;
    std::optional<double> min_distance_nm;
    bool collision = false;
    bool clear_of_safety_radius = true;
    bool reached_goal = false;
    double path_length_nm = 0.0;
    double extra_path_nm = 0.0;        ///< path length minus the along-track distance made good
    double max_cross_track_nm = 0.0;
    double time_lost_min = 0.0;        ///< time minus (distance made good) / the start speed
    double rudder_travel_deg = 0.0;    ///< sum of |rudder change| over the recorded steps
    std::vector<TargetVerdict> targets;
};

/// The verdict on target `index` of `run` (docs/marine.md gives the logic).
[[nodiscard]] TargetVerdict judge_target(const SimulationResult& run, std::size_t index,
                                         const BenchSettings& settings = {});

/// The row of one finished run.
[[nodiscard]] BenchRow bench_row(const SimulationResult& run, const BenchSettings& settings = {});

/// A finished suite: the runs (in file-name order) and their rows.
struct BenchReport {
    std::vector<SimulationResult> runs;
    std::vector<BenchRow> rows;
};

/// Loads every `*.json` scenario in `suite_dir` (sorted by file name) and runs it. Throws
/// `ScenarioError`/`fuzzy::Error` naming the first bad file.
[[nodiscard]] BenchReport run_bench(const std::filesystem::path& suite_dir,
                                    const BenchSettings& settings = {});

/// One CSV line per target (scenario figures repeated), header first.
[[nodiscard]] std::string bench_csv(const std::vector<BenchRow>& rows);
/// One Markdown table row per scenario, the targets' verdicts in one cell.
[[nodiscard]] std::string bench_markdown(const std::vector<BenchRow>& rows);

/// Writes results.csv, results.md, index.html and one folder per run (write_run) into `dir`.
void write_bench(const BenchReport& report, const std::filesystem::path& dir);

}  // namespace marine
