#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "marine/encounter.hpp"
#include "marine/avoidability_oracle.hpp"
#include "marine/scenario.hpp"
#include "marine/simulator.hpp"

namespace marine {

/// The own ship's set-up of a random encounter: a straight track along +x from the origin.
struct EncounterSettings {
    double track_length_nm = 18.0;     ///< the goal is at (track_length_nm, 0)
    double duration_min = 150.0;       ///< simulated time cap
    double dt_min = 0.02;              ///< inner step
    int outer_every = 5;               ///< navigator every 0.1 min
    std::filesystem::path track_keeping_rules;        ///< resolved rule files
    std::filesystem::path collision_avoidance_rules;
    /// The helm (the paper's P loop by default); `mvff sweep --helm-kp/--helm-kd` set it, to
    /// measure a harder heading loop on the same encounters (docs/marine.md, Imazu 6, 12, 14).
    CourseControllerSettings controller{};
    /// Unset: the navigator's default turn prediction (`--predicted-turn-rate`).
    std::optional<double> predicted_turn_rate_deg_per_min{};
};

/// The scenario every random encounter starts from (no obstacles yet).
[[nodiscard]] Scenario encounter_base(const EncounterSettings& settings);

/// Adds one to three obstacles to `base`, each on a straight course that meets the own ship's
/// straight course at a random time of 10-40 min within the safety radius (a collision course
/// if nobody manoeuvred); a quarter of them are static. No obstacle starts within 1.5 nm of
/// the own ship. Draws from `rng`, so a seeded generator gives the same encounters everywhere
/// (the "random encounters" test and `mvff sweep` use this).
[[nodiscard]] Scenario random_encounter(const Scenario& base, std::mt19937& rng);

/// What `run_sweep` runs.
struct SweepOptions {
    std::size_t scenarios = 1000;  ///< how many encounters
    std::uint64_t seed = 1;        ///< scenario i draws from a generator seeded by (seed, i)
    /// The first scenario index: the sweep runs indices first .. first + scenarios - 1, so a
    /// shard of a larger sweep (`sweep_shard`) gives exactly that sweep's rows.
    std::size_t first = 0;
    /// One simulated hour on a 13 nm track: about four runs in five reach the goal within the
    /// hour (the ship slows in turns), the others are cut off at 60 min.
    EncounterSettings encounter{13.0, 60.0, 0.02, 5, {}, {}};
    unsigned threads = 0;          ///< 0: std::thread::hardware_concurrency()
    /// Called on the calling thread about every `progress_interval_s` with the number of
    /// finished scenarios, never decreasing, the last call with the total; may be empty.
    std::function<void(std::size_t done)> progress;
    double progress_interval_s = 0.2;
    /// Set: one-on-one encounters of this situation (`one_on_one_encounter`) instead of
    /// `random_encounter`.
    std::optional<Situation> family;
    /// Also run the avoidability oracle on every encounter (about 20x the navigator's cost).
    bool oracle = false;
    OracleSettings oracle_settings;
};

/// Scenario `index` of a sweep: `random_encounter` drawn from std::mt19937 seeded with
/// std::seed_seq{seed (low, high 32 bits), index (low, high)}, independent of thread count.
[[nodiscard]] Scenario sweep_scenario(const SweepOptions& options, std::size_t index);

/// One scenario's figures (a row of the per-scenario table).
struct SweepRow {
    std::size_t index = 0;
    std::size_t obstacles = 0;
    double min_distance_nm = 0.0;
    bool collision = false;
    bool clear_of_safety_radius = true;
    bool reached_goal = false;
    double time_min = 0.0;
    double path_length_nm = 0.0;
    double max_cross_track_nm = 0.0;
    double avoidance_time_min = 0.0;
    double heading_span_deg = 0.0;
    bool finite = true;
    double max_port_alteration_deg = 0.0;       ///< largest avoidance offset to port
    /// Largest offset to port for a target for which COLREG rules it out (`TurnVerdict`).
    double forbidden_port_alteration_deg = 0.0;
    double max_starboard_alteration_deg = 0.0;  ///< largest avoidance offset to starboard
    /// Largest port offset made as a last resort / while ruled out (`TurnVerdict`).
    double last_resort_port_alteration_deg = 0.0;
    double ruled_out_port_alteration_deg = 0.0;
    /// The avoidability oracle's figures, when the sweep ran it (`SweepOptions::oracle`).
    std::optional<OracleResult> oracle;
};

/// The figures of a whole sweep.
struct SweepAggregate {
    std::size_t scenarios = 0;
    double collision_share = 0.0;        ///< min distance < collision radius
    double clear_share = 0.0;            ///< every pass at or beyond the safety radius
    double goal_share = 0.0;             ///< reached the last waypoint within the duration
    std::size_t not_finite = 0;          ///< runs whose state became NaN or infinite
    std::size_t full_circles = 0;        ///< runs whose heading span reached 360 degrees
    std::size_t port_alterations = 0;    ///< runs whose avoidance offset went beyond 1 deg to port
    /// Runs with an alteration beyond 1 deg to port for a head-on, give-way or stand-on target.
    std::size_t forbidden_port_alterations = 0;
    /// Of those, runs whose port alteration (beyond 1 deg) was a last resort with a head-on or
    /// give-way target ahead, and runs that turned to port while a target ahead ruled it out.
    std::size_t last_resort_port_alterations = 0;
    std::size_t ruled_out_port_alterations = 0;
    /// Closest pass (nm): minimum, percentiles 1, 5, 10, 25, 50, 75, 90 and maximum.
    std::vector<std::pair<double, double>> min_distance_percentiles;  ///< (percent, nm)
    /// Histogram of the closest pass: counts in [0, 0.1), [0.1, 0.2), ... [0.9, 1.0), >= 1.0 nm.
    std::vector<std::size_t> min_distance_histogram;
    double mean_time_min = 0.0;          ///< mean simulated time per run
    double max_time_min = 0.0;
    double simulated_hours = 0.0;        ///< sum over the runs
    /// Among the rows with an oracle result (0 when the oracle did not run): how many
    /// encounters it calls avoidable / with the safety radius achievable, and the navigator's
    /// failures among those.
    std::size_t oracle_rows = 0;
    std::size_t avoidable = 0;
    std::size_t collisions_among_avoidable = 0;
    std::size_t unclear_among_avoidable = 0;       ///< passes inside the safety radius
    std::size_t safety_achievable = 0;
    std::size_t unclear_among_safety_achievable = 0;
};

/// A finished sweep.
struct SweepResult {
    std::vector<SweepRow> rows;  ///< in scenario order
    SweepAggregate aggregate;
    unsigned threads = 1;
    double wall_seconds = 0.0;
    double oracle_cpu_seconds = 0.0;     ///< CPU time, summed over the threads; 0 without the oracle
    double navigator_cpu_seconds = 0.0;  ///< CPU time of the runs themselves, summed over the threads
    [[nodiscard]] double scenarios_per_second() const noexcept {
        return wall_seconds > 0.0 ? static_cast<double>(rows.size()) / wall_seconds : 0.0;
    }
};

/// The row of one finished run.
[[nodiscard]] SweepRow sweep_row(std::size_t index, const SimulationResult& result);

/// Whether a row counts as failing for `--export --failing`: a pass inside the safety radius
/// (collisions included) or a run that became non-finite.
[[nodiscard]] bool sweep_row_failing(const SweepRow& row) noexcept;

/// The aggregate of a set of rows.
[[nodiscard]] SweepAggregate aggregate_sweep(const std::vector<SweepRow>& rows);

/// Runs `options.scenarios` encounters on `options.threads` threads with the given engines
/// (shared, read-only). The rows do not depend on the thread count. Throws `fuzzy::Error`
/// when an engine lacks a variable the navigator needs.
[[nodiscard]] SweepResult run_sweep(const SweepOptions& options, const RuleEngines& engines);

/// The rows as CSV (header line first; columns documented in docs/marine.md). The oracle's
/// columns are appended when the first row has an oracle result.
[[nodiscard]] std::string sweep_rows_csv(const std::vector<SweepRow>& rows);

/// The aggregate as pretty-printed JSON, with the timing of `result`.
[[nodiscard]] std::string sweep_summary_json(const SweepResult& result);

/// The aggregate as a few lines of text for a terminal.
[[nodiscard]] std::string sweep_summary_text(const SweepResult& result);

}  // namespace marine
