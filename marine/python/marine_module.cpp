// fuzzyengine._marine: the MVFF simulator and sweeps for Python (fuzzyengine.marine wraps it).
// A thin layer: runs are marine::simulate and marine::run_sweep, summaries are the JSON that
// `mvff simulate` writes, rows are SweepRow fields; the GIL is released while they run.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "fuzzy/error.hpp"
#include "python_error.hpp"
#include "fuzzy/io/json_loader.hpp"
#include "marine/angles.hpp"
#include "marine/encounter_json.hpp"
#include "marine/output.hpp"
#include "marine/scenario.hpp"
#include "marine/simulator.hpp"
#include "marine/sweep.hpp"
#include "marine/sweep_shard.hpp"

namespace py = pybind11;

namespace {

template <typename T, typename F>
py::array_t<T> column(std::size_t n, F value) {
    py::array_t<T> a(static_cast<py::ssize_t>(n));
    T* data = a.mutable_data();
    for (std::size_t i = 0; i < n; ++i) data[i] = value(i);
    return a;
}

// The trajectory's columns, named and computed as trajectory_csv writes them.
py::dict trajectory(const marine::SimulationResult& r) {
    const auto& s = r.samples;
    const std::size_t n = s.size();
    py::dict d;
    d["time_min"] = column<double>(n, [&](std::size_t i) { return s[i].time_min; });
    d["x_nm"] = column<double>(n, [&](std::size_t i) { return s[i].ship.x_nm; });
    d["y_nm"] = column<double>(n, [&](std::size_t i) { return s[i].ship.y_nm; });
    d["heading_deg"] = column<double>(n, [&](std::size_t i) { return marine::rad_to_deg(s[i].ship.heading_rad); });
    d["yaw_rate_deg_per_min"] =
        column<double>(n, [&](std::size_t i) { return marine::rad_to_deg(s[i].ship.yaw_rate_rad_per_min); });
    d["surge_nm_per_min"] = column<double>(n, [&](std::size_t i) { return s[i].ship.surge_nm_per_min; });
    d["sway_nm_per_min"] = column<double>(n, [&](std::size_t i) { return s[i].sway_nm_per_min; });
    d["rudder_deg"] = column<double>(n, [&](std::size_t i) { return marine::rad_to_deg(s[i].ship.rudder_rad); });
    d["psi_d_deg"] = column<double>(n, [&](std::size_t i) { return marine::rad_to_deg(s[i].psi_d_rad); });
    d["psi_tk_deg"] = column<double>(n, [&](std::size_t i) { return marine::rad_to_deg(s[i].psi_tk_rad); });
    d["psi_ca_deg"] = column<double>(n, [&](std::size_t i) { return marine::rad_to_deg(s[i].psi_ca_rad); });
    d["cross_track_nm"] = column<double>(n, [&](std::size_t i) { return s[i].cross_track_nm; });
    py::list region, mode;
    for (const marine::Sample& sample : s) {
        region.append(std::string(marine::to_string(sample.region)));
        mode.append(sample.avoiding ? "collision_avoidance" : "track_keeping");
    }
    d["region"] = region;
    d["mode"] = mode;
    d["target_obstacle"] = column<std::int64_t>(n, [&](std::size_t i) { return s[i].target_obstacle; });
    d["leg"] = column<std::int64_t>(n, [&](std::size_t i) { return static_cast<std::int64_t>(s[i].leg); });
    const auto& obstacles = r.scenario.obstacles;
    for (std::size_t k = 0; k < obstacles.size(); ++k) {
        const std::string prefix = "obs" + std::to_string(k + 1);
        d[py::str(prefix + "_x_nm")] =
            column<double>(n, [&](std::size_t i) { return obstacles[k].position_at(s[i].time_min).x(); });
        d[py::str(prefix + "_y_nm")] =
            column<double>(n, [&](std::size_t i) { return obstacles[k].position_at(s[i].time_min).y(); });
    }
    return d;
}

py::tuple run(const marine::Scenario& scenario) {
    marine::SimulationResult result;
    {
        const py::gil_scoped_release release;
        result = marine::simulate(scenario);
    }
    return py::make_tuple(marine::summary_json(result), trajectory(result));
}

py::dict rows_dict(const std::vector<marine::SweepRow>& rows) {
    const std::size_t n = rows.size();
    py::dict d;
    d["index"] = column<std::int64_t>(n, [&](std::size_t i) { return static_cast<std::int64_t>(rows[i].index); });
    d["obstacles"] = column<std::int64_t>(n, [&](std::size_t i) { return static_cast<std::int64_t>(rows[i].obstacles); });
    d["min_distance_nm"] = column<double>(n, [&](std::size_t i) { return rows[i].min_distance_nm; });
    d["collision"] = column<bool>(n, [&](std::size_t i) { return rows[i].collision; });
    d["clear_of_safety_radius"] = column<bool>(n, [&](std::size_t i) { return rows[i].clear_of_safety_radius; });
    d["reached_goal"] = column<bool>(n, [&](std::size_t i) { return rows[i].reached_goal; });
    d["time_min"] = column<double>(n, [&](std::size_t i) { return rows[i].time_min; });
    d["path_length_nm"] = column<double>(n, [&](std::size_t i) { return rows[i].path_length_nm; });
    d["max_cross_track_nm"] = column<double>(n, [&](std::size_t i) { return rows[i].max_cross_track_nm; });
    d["avoidance_time_min"] = column<double>(n, [&](std::size_t i) { return rows[i].avoidance_time_min; });
    d["heading_span_deg"] = column<double>(n, [&](std::size_t i) { return rows[i].heading_span_deg; });
    d["finite"] = column<bool>(n, [&](std::size_t i) { return rows[i].finite; });
    d["max_port_alteration_deg"] = column<double>(n, [&](std::size_t i) { return rows[i].max_port_alteration_deg; });
    d["max_starboard_alteration_deg"] =
        column<double>(n, [&](std::size_t i) { return rows[i].max_starboard_alteration_deg; });
    d["forbidden_port_alteration_deg"] =
        column<double>(n, [&](std::size_t i) { return rows[i].forbidden_port_alteration_deg; });
    d["last_resort_port_alteration_deg"] =
        column<double>(n, [&](std::size_t i) { return rows[i].last_resort_port_alteration_deg; });
    d["ruled_out_port_alteration_deg"] =
        column<double>(n, [&](std::size_t i) { return rows[i].ruled_out_port_alteration_deg; });
    if (n != 0 && rows.front().oracle) {
        // The oracle's columns of the CSV (every row has a result when the first has).
        const auto o = [&](std::size_t i) { return rows[i].oracle.value_or(marine::OracleResult{}); };
        d["oracle_best_cpa_nm"] = column<double>(n, [&](std::size_t i) { return o(i).best_cpa_nm; });
        d["oracle_avoidable"] = column<bool>(n, [&](std::size_t i) { return o(i).avoidable; });
        d["oracle_safety_achievable"] = column<bool>(n, [&](std::size_t i) { return o(i).safety_achievable; });
        d["oracle_no_manoeuvre_cpa_nm"] = column<double>(n, [&](std::size_t i) { return o(i).no_manoeuvre_cpa_nm; });
        d["oracle_detection_min"] = column<double>(n, [&](std::size_t i) { return o(i).detection_min; });
        d["oracle_turn_deg"] = column<double>(n, [&](std::size_t i) { return o(i).heading_change_deg; });
        d["oracle_hold_min"] = column<double>(n, [&](std::size_t i) { return o(i).hold_min; });
    }
    return d;
}

template <typename T>
py::array_t<T, py::array::c_style | py::array::forcecast> field(const py::dict& rows, const char* name, std::size_t n) {
    if (!rows.contains(name)) throw py::value_error(std::string("rows lack the column '") + name + "'");
    auto a = py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(rows[name]);
    if (!a || a.ndim() != 1 || static_cast<std::size_t>(a.size()) != n) {
        throw py::value_error(std::string("column '") + name + "' is not a 1-D array as long as 'index'");
    }
    return a;
}

std::vector<marine::SweepRow> rows_of(const py::dict& rows) {
    if (!rows.contains("index")) throw py::value_error("rows lack the column 'index'");
    const auto n = static_cast<std::size_t>(py::len(rows["index"]));
    const auto index = field<std::int64_t>(rows, "index", n);
    const auto obstacles = field<std::int64_t>(rows, "obstacles", n);
    const auto min_distance = field<double>(rows, "min_distance_nm", n);
    const auto collision = field<bool>(rows, "collision", n);
    const auto clear = field<bool>(rows, "clear_of_safety_radius", n);
    const auto goal = field<bool>(rows, "reached_goal", n);
    const auto time = field<double>(rows, "time_min", n);
    const auto path = field<double>(rows, "path_length_nm", n);
    const auto cross = field<double>(rows, "max_cross_track_nm", n);
    const auto avoidance = field<double>(rows, "avoidance_time_min", n);
    const auto span = field<double>(rows, "heading_span_deg", n);
    const auto finite = field<bool>(rows, "finite", n);
    const auto port = field<double>(rows, "max_port_alteration_deg", n);
    const auto starboard = field<double>(rows, "max_starboard_alteration_deg", n);
    const auto forbidden = field<double>(rows, "forbidden_port_alteration_deg", n);
    const auto last_resort = field<double>(rows, "last_resort_port_alteration_deg", n);
    const auto ruled_out = field<double>(rows, "ruled_out_port_alteration_deg", n);
    std::vector<marine::SweepRow> out(n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto j = static_cast<py::ssize_t>(i);
        if (index.at(j) < 0 || obstacles.at(j) < 0) throw py::value_error("index and obstacles must be >= 0");
        marine::SweepRow& r = out[i];
        r.index = static_cast<std::size_t>(index.at(j));
        r.obstacles = static_cast<std::size_t>(obstacles.at(j));
        r.min_distance_nm = min_distance.at(j);
        r.collision = collision.at(j);
        r.clear_of_safety_radius = clear.at(j);
        r.reached_goal = goal.at(j);
        r.time_min = time.at(j);
        r.path_length_nm = path.at(j);
        r.max_cross_track_nm = cross.at(j);
        r.avoidance_time_min = avoidance.at(j);
        r.heading_span_deg = span.at(j);
        r.finite = finite.at(j);
        r.max_port_alteration_deg = port.at(j);
        r.max_starboard_alteration_deg = starboard.at(j);
        r.forbidden_port_alteration_deg = forbidden.at(j);
        r.last_resort_port_alteration_deg = last_resort.at(j);
        r.ruled_out_port_alteration_deg = ruled_out.at(j);
    }
    if (rows.contains("oracle_best_cpa_nm")) {
        const auto best = field<double>(rows, "oracle_best_cpa_nm", n);
        const auto avoidable = field<bool>(rows, "oracle_avoidable", n);
        const auto safety = field<bool>(rows, "oracle_safety_achievable", n);
        const auto none = field<double>(rows, "oracle_no_manoeuvre_cpa_nm", n);
        const auto detection = field<double>(rows, "oracle_detection_min", n);
        const auto turn = field<double>(rows, "oracle_turn_deg", n);
        const auto hold = field<double>(rows, "oracle_hold_min", n);
        for (std::size_t i = 0; i < n; ++i) {
            const auto j = static_cast<py::ssize_t>(i);
            marine::OracleResult o;
            o.best_cpa_nm = best.at(j);
            o.avoidable = avoidable.at(j);
            o.safety_achievable = safety.at(j);
            o.no_manoeuvre_cpa_nm = none.at(j);
            o.detection_min = detection.at(j);
            o.heading_change_deg = turn.at(j);
            o.hold_min = hold.at(j);
            out[i].oracle = o;
        }
    }
    return out;
}

marine::SweepOptions sweep_options(std::size_t scenarios, std::uint64_t seed, std::size_t first, double duration_min,
                                   double track_length_nm, const std::string& track_keeping,
                                   const std::string& collision_avoidance) {
    marine::SweepOptions options;
    options.scenarios = scenarios;
    options.seed = seed;
    options.first = first;
    options.encounter.duration_min = duration_min;
    options.encounter.track_length_nm = track_length_nm;
    // Resolved as `mvff sweep` resolves them.
    options.encounter.track_keeping_rules = marine::resolve_rule_file(track_keeping, {});
    options.encounter.collision_avoidance_rules = marine::resolve_rule_file(collision_avoidance, {});
    return options;
}

}  // namespace

PYBIND11_MODULE(_marine, m) {
    m.doc() = "Compiled core of fuzzyengine.marine (use fuzzyengine.marine, not this module).";
    // fuzzy::Error (and marine::ScenarioError) become fuzzyengine.FuzzyError, registered by _core.
    const py::object core = py::module_::import("fuzzyengine._core");
    // Leaked on purpose: a static py::object would be released after the interpreter is gone.
    static const py::handle error = py::object(core.attr("FuzzyError")).release();
    fuzzy::python::translate_errors_to(error);

    m.def("simulate_text", [](const std::string& text, const std::string& source, const std::string& base_dir) {
        return run(marine::parse_scenario(text, source, base_dir));
    }, py::arg("text"), py::arg("source"), py::arg("base_dir"),
          "Run scenario JSON text; (summary JSON text, trajectory columns).");
    m.def("simulate_file", [](const std::string& path) { return run(marine::load_scenario(path)); }, py::arg("path"),
          "Run a scenario file; (summary JSON text, trajectory columns).");
    m.def("random_encounter", [](std::uint64_t seed, std::size_t index, double duration_min, double track_length_nm,
                                 const std::string& track_keeping, const std::string& collision_avoidance) {
        const marine::SweepOptions o =
            sweep_options(1, seed, 0, duration_min, track_length_nm, track_keeping, collision_avoidance);
        return marine::encounter_json(marine::sweep_scenario(o, index));
    }, py::arg("seed"), py::arg("index"), py::arg("duration_min"), py::arg("track_length_nm"),
          py::arg("track_keeping_rules"), py::arg("collision_avoidance_rules"),
          "Encounter INDEX of the sweep with SEED, as scenario JSON text.");
    m.def("sweep", [](std::size_t scenarios, std::uint64_t seed, unsigned threads, std::size_t first,
                      double duration_min, double track_length_nm, const std::string& track_keeping,
                      const std::string& collision_avoidance, bool oracle,
                      const std::function<void(std::size_t)>& progress) {
        marine::SweepOptions o = sweep_options(scenarios, seed, first, duration_min, track_length_nm, track_keeping,
                                               collision_avoidance);
        o.threads = threads;
        o.oracle = oracle;
        const marine::RuleEngines engines{fuzzy::load_engine(o.encounter.track_keeping_rules),
                                          fuzzy::load_engine(o.encounter.collision_avoidance_rules)};
        if (progress) {
            o.progress = [&progress](std::size_t done) {
                const py::gil_scoped_acquire acquire;
                progress(done);
            };
        }
        marine::SweepResult result;
        {
            const py::gil_scoped_release release;
            result = marine::run_sweep(o, engines);
        }
        return py::make_tuple(rows_dict(result.rows), result.wall_seconds, result.threads,
                              result.navigator_cpu_seconds, result.oracle_cpu_seconds);
    }, py::arg("scenarios"), py::arg("seed"), py::arg("threads"), py::arg("first"), py::arg("duration_min"),
          py::arg("track_length_nm"), py::arg("track_keeping_rules"), py::arg("collision_avoidance_rules"),
          py::arg("oracle"), py::arg("progress"),
          "Run encounters first .. first + scenarios - 1; (rows, wall s, threads, navigator CPU s, oracle CPU s).");
    m.def("sweep_csv", [](const py::dict& rows) { return marine::sweep_rows_csv(rows_of(rows)); }, py::arg("rows"),
          "The rows as `mvff sweep --out` writes them.");
    m.def("read_sweep_csv", [](const std::string& text, const std::string& source) {
        return rows_dict(marine::read_sweep_rows_csv(text, source));
    }, py::arg("text"), py::arg("source"), "Rows from `mvff sweep --out` CSV text.");
    m.def("merge_rows", [](const py::dict& rows, std::size_t scenarios) {
        return rows_dict(marine::merge_sweep_rows(rows_of(rows), scenarios));
    }, py::arg("rows"), py::arg("scenarios"), "Shards' rows as one sweep: sorted, every index once.");
    m.def("sweep_summary", [](const py::dict& rows, double wall_seconds, unsigned threads, double navigator_cpu_seconds,
                              double oracle_cpu_seconds) {
        marine::SweepResult result;
        result.rows = rows_of(rows);
        result.aggregate = marine::aggregate_sweep(result.rows);
        result.wall_seconds = wall_seconds;
        result.threads = threads;
        result.navigator_cpu_seconds = navigator_cpu_seconds;
        result.oracle_cpu_seconds = oracle_cpu_seconds;
        return py::make_tuple(marine::sweep_summary_json(result), marine::sweep_summary_text(result));
    }, py::arg("rows"), py::arg("wall_seconds"), py::arg("threads"), py::arg("navigator_cpu_seconds"),
          py::arg("oracle_cpu_seconds"), "The aggregate as `mvff sweep --summary` writes it, and as it prints it.");
    m.def("sweep_shard", [](std::size_t scenarios, std::size_t k, std::size_t n) {
        const marine::ShardRange r = marine::sweep_shard(scenarios, k, n);
        return py::make_tuple(r.first, r.count);
    }, py::arg("scenarios"), py::arg("k"), py::arg("n"), "(first, count) of shard K (1-based) of N.");
}
