#include "marine/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <exception>
#include <iomanip>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "marine/angles.hpp"
#include "marine/encounter_family.hpp"

namespace marine {

Scenario encounter_base(const EncounterSettings& settings) {
    Scenario base;
    base.name = "random";
    base.start_nm = {0, 0};
    base.heading_deg = 0.0;
    base.speed_nm_per_min = 0.275;
    base.waypoints = {{0, 0}, {settings.track_length_nm, 0}};
    base.duration_min = settings.duration_min;
    base.dt_min = settings.dt_min;
    base.outer_every = settings.outer_every;
    base.track_keeping_rules = settings.track_keeping_rules;
    base.collision_avoidance_rules = settings.collision_avoidance_rules;
    base.controller = settings.controller;
    if (settings.predicted_turn_rate_deg_per_min) {
        base.avoidance.predicted_turn_rate_deg_per_min = *settings.predicted_turn_rate_deg_per_min;
    }
    return base;
}

Scenario random_encounter(const Scenario& base, std::mt19937& rng) {
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    Scenario sc = base;
    const int n = 1 + static_cast<int>(uni(rng) * 3.0);
    for (int k = 0; k < n;) {
        const double t_meet = 10.0 + 30.0 * uni(rng);
        const Eigen::Vector2d own_at_meet(base.speed_nm_per_min * t_meet, 0.0);
        const double miss = sc.safety_radius_nm * std::sqrt(uni(rng));
        const double miss_dir = 2.0 * pi * uni(rng);
        const bool is_static = uni(rng) < 0.25;
        const double speed = is_static ? 0.0 : 0.05 + 0.3 * uni(rng);
        const double course = 2.0 * pi * uni(rng);
        const Eigen::Vector2d v(speed * std::cos(course), speed * std::sin(course));
        const Eigen::Vector2d meet =
            own_at_meet + miss * Eigen::Vector2d(std::cos(miss_dir), std::sin(miss_dir));
        ObstacleSpec o{"O" + std::to_string(k + 1), meet - t_meet * v, v, {}};
        // Keep the set-up fair: redraw an obstacle that would start within 1.5 nm.
        if (o.position_nm.norm() < 1.5) continue;
        sc.obstacles.push_back(o);
        ++k;
    }
    return sc;
}

Scenario sweep_scenario(const SweepOptions& options, std::size_t index) {
    const auto lo = [](std::uint64_t v) { return static_cast<std::uint32_t>(v & 0xffffffffU); };
    const auto hi = [](std::uint64_t v) { return static_cast<std::uint32_t>(v >> 32U); };
    const auto i = static_cast<std::uint64_t>(index);
    std::seed_seq seq{lo(options.seed), hi(options.seed), lo(i), hi(i)};
    std::mt19937 rng(seq);
    Scenario sc = options.family
                      ? one_on_one_encounter(encounter_base(options.encounter), *options.family, rng)
                      : random_encounter(encounter_base(options.encounter), rng);
    sc.name = "sweep-" + std::to_string(index);
    return sc;
}

SweepRow sweep_row(std::size_t index, const SimulationResult& result) {
    const Summary& s = result.summary;
    SweepRow row;
    row.index = index;
    row.obstacles = result.scenario.obstacles.size();
    row.min_distance_nm = s.min_distance_nm.value_or(std::numeric_limits<double>::infinity());
    row.collision = s.collision;
    row.clear_of_safety_radius = s.clear_of_safety_radius;
    row.reached_goal = s.reached_goal;
    row.time_min = s.time_min;
    row.path_length_nm = s.path_length_nm;
    row.max_cross_track_nm = s.max_cross_track_nm;
    row.avoidance_time_min = s.avoidance_time_min;
    row.heading_span_deg = s.heading_span_deg;
    row.finite = s.finite;
    const TurnVerdict turns = turn_verdict(result);
    row.max_port_alteration_deg = turns.max_port_deg;
    row.max_starboard_alteration_deg = turns.max_starboard_deg;
    row.forbidden_port_alteration_deg = turns.max_forbidden_port_deg;
    row.last_resort_port_alteration_deg = turns.max_last_resort_port_deg;
    row.ruled_out_port_alteration_deg = turns.max_ruled_out_port_deg;
    return row;
}

bool sweep_row_failing(const SweepRow& row) noexcept {
    return !row.clear_of_safety_radius || row.collision || !row.finite;
}

namespace {

// Nearest-rank percentile of sorted values.
double percentile(const std::vector<double>& sorted, double percent) {
    if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
    const double rank = std::ceil(percent / 100.0 * static_cast<double>(sorted.size()));
    const auto i = static_cast<std::size_t>(std::clamp(rank, 1.0, static_cast<double>(sorted.size())));
    return sorted[i - 1];
}

// CPU time of the calling thread: on a shared machine wall time per call would count the
// time other processes held the core.
double thread_cpu_seconds() noexcept {
    timespec ts{};
    if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) != 0) return 0.0;
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

SweepAggregate aggregate_sweep(const std::vector<SweepRow>& rows) {
    SweepAggregate a;
    a.scenarios = rows.size();
    a.min_distance_histogram.assign(11, 0);
    if (rows.empty()) return a;
    std::vector<double> distances;
    distances.reserve(rows.size());
    std::size_t collisions = 0, clear = 0, goal = 0;
    double time_sum = 0.0;
    for (const SweepRow& r : rows) {
        collisions += r.collision ? 1 : 0;
        clear += r.clear_of_safety_radius ? 1 : 0;
        goal += r.reached_goal ? 1 : 0;
        a.not_finite += r.finite ? 0 : 1;
        a.full_circles += r.heading_span_deg >= 360.0 ? 1 : 0;
        a.port_alterations += r.max_port_alteration_deg > 1.0 ? 1 : 0;
        a.forbidden_port_alterations += r.forbidden_port_alteration_deg > 1.0 ? 1 : 0;
        a.last_resort_port_alterations += r.last_resort_port_alteration_deg > 1.0 ? 1 : 0;
        a.ruled_out_port_alterations += r.ruled_out_port_alteration_deg > 1.0 ? 1 : 0;
        time_sum += r.time_min;
        a.max_time_min = std::max(a.max_time_min, r.time_min);
        distances.push_back(r.min_distance_nm);
        if (r.oracle) {
            ++a.oracle_rows;
            if (r.oracle->avoidable) {
                ++a.avoidable;
                a.collisions_among_avoidable += r.collision ? 1 : 0;
                a.unclear_among_avoidable += r.clear_of_safety_radius ? 0 : 1;
            }
            if (r.oracle->safety_achievable) {
                ++a.safety_achievable;
                a.unclear_among_safety_achievable += r.clear_of_safety_radius ? 0 : 1;
            }
        }
        const double bin = std::floor(r.min_distance_nm / 0.1);
        a.min_distance_histogram[static_cast<std::size_t>(std::clamp(bin, 0.0, 10.0))] += 1;
    }
    const auto n = static_cast<double>(rows.size());
    a.collision_share = static_cast<double>(collisions) / n;
    a.clear_share = static_cast<double>(clear) / n;
    a.goal_share = static_cast<double>(goal) / n;
    a.mean_time_min = time_sum / n;
    a.simulated_hours = time_sum / 60.0;
    std::sort(distances.begin(), distances.end());
    a.min_distance_percentiles.emplace_back(0.0, distances.front());
    for (double p : {1.0, 5.0, 10.0, 25.0, 50.0, 75.0, 90.0}) {
        a.min_distance_percentiles.emplace_back(p, percentile(distances, p));
    }
    a.min_distance_percentiles.emplace_back(100.0, distances.back());
    return a;
}

SweepResult run_sweep(const SweepOptions& options, const RuleEngines& engines) {
    SweepResult result;
    result.rows.resize(options.scenarios);
    unsigned threads = options.threads != 0 ? options.threads : std::thread::hardware_concurrency();
    threads = std::max(1U, threads);
    if (options.scenarios < threads) threads = static_cast<unsigned>(std::max<std::size_t>(1, options.scenarios));
    result.threads = threads;

    std::atomic<std::size_t> next{0};
    std::atomic<std::size_t> done{0};
    std::atomic<bool> failed{false};
    // CPU time per scenario, so that the oracle's cost can be stated beside the navigator's.
    std::vector<double> navigator_s(options.scenarios, 0.0), oracle_s(options.scenarios, 0.0);
    std::exception_ptr error;
    std::mutex error_mutex;
    // Every encounter has the same own ship: its close-quarters turns are flown once.
    const Scenario first = sweep_scenario(options, options.first);
    const auto helm = std::make_shared<const CloseQuartersHelm>(first.ship, first.avoidance.close_quarters_helm);
    // Each worker takes the next unclaimed index, so the rows land in scenario order whatever
    // the interleaving; the engines are immutable and shared.
    auto work = [&] {
        try {
            for (std::size_t i = next++; i < options.scenarios && !failed; i = next++) {
                const double t0 = thread_cpu_seconds();
                const SimulationResult r = simulate(sweep_scenario(options, options.first + i), engines, helm);
                result.rows[i] = sweep_row(options.first + i, r);
                const double t1 = thread_cpu_seconds();
                navigator_s[i] = t1 - t0;
                if (options.oracle) {
                    result.rows[i].oracle = avoidability_oracle(r, options.oracle_settings);
                    oracle_s[i] = thread_cpu_seconds() - t1;
                }
                ++done;
            }
        } catch (...) {
            const std::lock_guard<std::mutex> lock(error_mutex);
            if (!error) error = std::current_exception();
            failed = true;
        }
    };

    const auto start = std::chrono::steady_clock::now();
    std::vector<std::thread> pool;
    pool.reserve(threads);
    for (unsigned t = 0; t < threads; ++t) pool.emplace_back(work);
    // The count last reported, so that the final report is made exactly once.
    std::size_t reported = options.scenarios + 1;
    if (options.progress) {
        const auto interval = std::chrono::duration<double>(options.progress_interval_s);
        while (done.load() < options.scenarios && !failed.load()) {
            std::this_thread::sleep_for(interval);
            reported = done.load();
            options.progress(reported);
        }
    }
    for (std::thread& t : pool) t.join();
    result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (error) std::rethrow_exception(error);
    if (options.progress && reported != done.load()) options.progress(done.load());
    result.aggregate = aggregate_sweep(result.rows);
    for (std::size_t i = 0; i < options.scenarios; ++i) {
        result.navigator_cpu_seconds += navigator_s[i];
        result.oracle_cpu_seconds += oracle_s[i];
    }
    return result;
}

std::string sweep_rows_csv(const std::vector<SweepRow>& rows) {
    std::ostringstream out;
    // Every digit a double needs, so that merged shards (sweep_shard.hpp) lose nothing.
    out << std::setprecision(std::numeric_limits<double>::max_digits10);
    out << "index,obstacles,min_distance_nm,collision,clear_of_safety_radius,reached_goal,time_min,"
           "path_length_nm,max_cross_track_nm,avoidance_time_min,heading_span_deg,finite,"
           "max_port_alteration_deg,max_starboard_alteration_deg,forbidden_port_alteration_deg,"
           "last_resort_port_alteration_deg,ruled_out_port_alteration_deg";
    const bool oracle = !rows.empty() && rows.front().oracle.has_value();
    if (oracle) {
        out << ",oracle_best_cpa_nm,oracle_avoidable,oracle_safety_achievable,oracle_no_manoeuvre_cpa_nm,"
               "oracle_detection_min,oracle_turn_deg,oracle_hold_min";
    }
    out << '\n';
    for (const SweepRow& r : rows) {
        out << r.index << ',' << r.obstacles << ',' << r.min_distance_nm << ',' << r.collision << ','
            << r.clear_of_safety_radius << ',' << r.reached_goal << ',' << r.time_min << ','
            << r.path_length_nm << ',' << r.max_cross_track_nm << ',' << r.avoidance_time_min << ','
            << r.heading_span_deg << ',' << r.finite << ',' << r.max_port_alteration_deg << ','
            << r.max_starboard_alteration_deg << ',' << r.forbidden_port_alteration_deg << ','
            << r.last_resort_port_alteration_deg << ',' << r.ruled_out_port_alteration_deg;
        if (oracle) {
            const OracleResult o = r.oracle.value_or(OracleResult{});
            out << ',' << o.best_cpa_nm << ',' << o.avoidable << ',' << o.safety_achievable << ','
                << o.no_manoeuvre_cpa_nm << ',' << o.detection_min << ',' << o.heading_change_deg << ','
                << o.hold_min;
        }
        out << '\n';
    }
    return out.str();
}

std::string sweep_summary_json(const SweepResult& result) {
    const SweepAggregate& a = result.aggregate;
    nlohmann::json j;
    j["scenarios"] = a.scenarios;
    j["collision_share"] = a.collision_share;
    j["clear_of_safety_radius_share"] = a.clear_share;
    j["reached_goal_share"] = a.goal_share;
    j["not_finite"] = a.not_finite;
    j["full_circles"] = a.full_circles;
    j["port_alterations"] = a.port_alterations;
    j["forbidden_port_alterations"] = a.forbidden_port_alterations;
    j["last_resort_port_alterations"] = a.last_resort_port_alterations;
    j["ruled_out_port_alterations"] = a.ruled_out_port_alterations;
    nlohmann::json percentiles = nlohmann::json::object();
    for (const auto& [p, v] : a.min_distance_percentiles) {
        std::ostringstream key;
        key << 'p' << p;
        percentiles[key.str()] = v;
    }
    j["min_distance_nm_percentiles"] = percentiles;
    j["min_distance_nm_histogram"] = {{"bin_width_nm", 0.1}, {"counts", a.min_distance_histogram}};
    j["mean_time_min"] = a.mean_time_min;
    j["max_time_min"] = a.max_time_min;
    j["simulated_hours"] = a.simulated_hours;
    if (a.oracle_rows != 0) {
        const auto share = [](std::size_t k, std::size_t n) {
            return n == 0 ? 0.0 : static_cast<double>(k) / static_cast<double>(n);
        };
        j["oracle"] = {
            {"encounters", a.oracle_rows},
            {"avoidable", a.avoidable},
            {"unavoidable_share", share(a.oracle_rows - a.avoidable, a.oracle_rows)},
            {"collisions_among_avoidable", a.collisions_among_avoidable},
            {"collision_share_among_avoidable", share(a.collisions_among_avoidable, a.avoidable)},
            {"inside_safety_radius_among_avoidable", a.unclear_among_avoidable},
            {"clear_share_among_avoidable", 1.0 - share(a.unclear_among_avoidable, a.avoidable)},
            {"safety_radius_achievable", a.safety_achievable},
            {"inside_safety_radius_among_achievable", a.unclear_among_safety_achievable},
            {"clear_share_among_achievable",
             1.0 - share(a.unclear_among_safety_achievable, a.safety_achievable)},
            {"cpu_seconds", result.oracle_cpu_seconds},
            {"cpu_ms_per_encounter", 1000.0 * result.oracle_cpu_seconds / static_cast<double>(a.oracle_rows)},
        };
    }
    j["navigator_cpu_seconds"] = result.navigator_cpu_seconds;
    j["threads"] = result.threads;
    j["wall_seconds"] = result.wall_seconds;
    j["scenarios_per_second"] = result.scenarios_per_second();
    return j.dump(2) + "\n";
}

std::string sweep_summary_text(const SweepResult& result) {
    const SweepAggregate& a = result.aggregate;
    std::ostringstream out;
    out << std::fixed << std::setprecision(1);
    out << "scenarios: " << a.scenarios << " (" << a.simulated_hours << " simulated hours, mean "
        << a.mean_time_min << " min per run)\n";
    out << "collisions: " << 100.0 * a.collision_share << " %; all passes >= safety radius: "
        << 100.0 * a.clear_share << " %; goal reached: " << 100.0 * a.goal_share << " %\n";
    out << "runs with an alteration to port: " << a.port_alterations
        << "; for a head-on, give-way or stand-on target: " << a.forbidden_port_alterations
        << " (last resort: " << a.last_resort_port_alterations
        << "; port ruled out: " << a.ruled_out_port_alterations << "; the rest allowed)\n";
    if (a.not_finite != 0 || a.full_circles != 0) {
        out << "not finite: " << a.not_finite << "; full circles: " << a.full_circles << "\n";
    }
    out << std::setprecision(3) << "closest pass (nm):";
    for (const auto& [p, v] : a.min_distance_percentiles) {
        out << (p == 0.0 ? " min " : p == 100.0 ? ", max " : ", p" + std::to_string(static_cast<int>(p)) + " ")
            << v;
    }
    out << "\nclosest pass histogram (0.1 nm bins from 0, last >= 1 nm):";
    for (std::size_t c : a.min_distance_histogram) out << ' ' << c;
    if (a.oracle_rows != 0) {
        const auto pct = [](std::size_t k, std::size_t n) {
            return n == 0 ? 0.0 : 100.0 * static_cast<double>(k) / static_cast<double>(n);
        };
        out << std::setprecision(1) << "\noracle: " << a.avoidable << " avoidable ("
            << pct(a.oracle_rows - a.avoidable, a.oracle_rows) << " % unavoidable), safety radius achievable in "
            << a.safety_achievable << " (" << pct(a.safety_achievable, a.oracle_rows) << " %)";
        out << "\namong avoidable: collisions " << a.collisions_among_avoidable << " ("
            << std::setprecision(2) << pct(a.collisions_among_avoidable, a.avoidable)
            << " %), inside the safety radius " << a.unclear_among_avoidable << " ("
            << pct(a.unclear_among_avoidable, a.avoidable) << " %)";
        out << "\namong safety radius achievable: inside the safety radius "
            << a.unclear_among_safety_achievable << " (" << pct(a.unclear_among_safety_achievable, a.safety_achievable)
            << " %)";
        out << "\noracle cost: " << std::setprecision(2) << 1000.0 * result.oracle_cpu_seconds / static_cast<double>(a.oracle_rows)
            << " ms CPU per encounter (navigator: "
            << 1000.0 * result.navigator_cpu_seconds / static_cast<double>(a.scenarios) << " ms)";
    }
    out << "\n" << std::setprecision(2) << "time: " << result.wall_seconds << " s on " << result.threads
        << " threads, " << std::setprecision(0) << result.scenarios_per_second() << " scenarios/s\n";
    return out.str();
}

}  // namespace marine
