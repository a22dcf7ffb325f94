// mvff: simulate MVFF encounter scenarios and reproduce the paper's simulations.
//
// Exit codes: 0 success, 1 other failure (e.g. cannot write), 2 bad scenario or rule file
// (one line naming the file and the JSON pointer), 3 bad command line (CLI11's own codes
// are mapped here too, except --help which exits 0).

#include <algorithm>
#include <cstdio>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <optional>
#include <fstream>
#include <iostream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "fuzzy/error.hpp"
#include "fuzzy/io/json_loader.hpp"
#include "marine/bench.hpp"
#include "marine/output.hpp"
#include "marine/paper.hpp"
#include "marine/scenario.hpp"
#include "marine/scenario_writer.hpp"
#include "marine/simulator.hpp"
#include "marine/sweep.hpp"
#include "marine/sweep_shard.hpp"

namespace {

int simulate_command(const std::filesystem::path& scenario_file, const std::filesystem::path& out) {
    const marine::Scenario scenario = marine::load_scenario(scenario_file);
    const marine::SimulationResult result = marine::simulate(scenario);
    marine::write_run(result, out);
    const auto& s = result.summary;
    std::cout << scenario.name << ": ";
    if (s.min_distance_nm) {
        std::cout << "min distance " << *s.min_distance_nm << " nm, "
                  << (s.collision ? "COLLISION, " : "no collision, ");
    }
    std::cout << (s.reached_goal ? "reached the goal" : "did not reach the goal") << " at t = "
              << s.time_min << " min; wrote " << (out / "trajectory.csv").string() << ", "
              << (out / "summary.json").string() << ", " << (out / "trajectory.svg").string() << ", "
              << (out / "headings.svg").string() << "\n";
    if (const std::string warning = marine::circling_warning(s); !warning.empty()) {
        std::cout << scenario.name << ": warning: " << warning << "\n";
    }
    return 0;
}

int paper_command(const std::filesystem::path& out, const std::filesystem::path& scenario_dir,
                  bool compare) {
    marine::PaperOptions options;
    if (!scenario_dir.empty()) options.scenario_dir = scenario_dir;
    options.compare_paper_base = compare;
    const marine::PaperReport report = marine::run_paper(options);
    marine::write_paper(report, out);
    std::cout << marine::paper_table_markdown(report) << "\nwrote " << (out / "index.html").string()
              << "\n";
    return 0;
}

int bench_command(const std::filesystem::path& suite, const std::filesystem::path& out,
                  const marine::BenchSettings& settings) {
    const marine::BenchReport report = marine::run_bench(suite, settings);
    marine::write_bench(report, out);
    std::cout << marine::bench_markdown(report.rows) << "\nwrote " << (out / "results.csv").string() << ", "
              << (out / "results.md").string() << ", " << (out / "index.html").string() << "\n";
    return 0;
}

struct SweepArguments {
    std::size_t scenarios = 1000;
    std::uint64_t seed = 1;
    unsigned threads = 0;
    double duration_min = 60.0;
    double track_nm = 13.0;
    std::string family;
    std::filesystem::path out, summary, track_keeping = "track_keeping.json",
                                   collision_avoidance = "collision_avoidance_colreg.json";
    std::string shard;  ///< "K/N": only that shard's encounters (sweep_shard.hpp)
    bool oracle = false;
    std::filesystem::path export_dir;
    std::vector<std::size_t> export_indices;
    bool export_failing = false;
    double helm_kp = marine::CourseControllerSettings{}.kp;
    double helm_kd = marine::CourseControllerSettings{}.kd_min;
    std::optional<double> predicted_turn_rate;
};

// Writes the chosen encounters as scenario files that `mvff simulate` replays exactly.
void export_scenarios(const SweepArguments& args, const marine::SweepOptions& options,
                      const marine::SweepResult& result) {
    std::vector<std::size_t> chosen = args.export_indices;
    if (args.export_failing) {
        for (const marine::SweepRow& row : result.rows) {
            if (marine::sweep_row_failing(row)) chosen.push_back(row.index);
        }
    }
    std::sort(chosen.begin(), chosen.end());
    chosen.erase(std::unique(chosen.begin(), chosen.end()), chosen.end());
    for (std::size_t i : chosen) {
        if (i >= args.scenarios) {
            throw std::runtime_error("--index " + std::to_string(i) + " is not below -n " +
                                     std::to_string(args.scenarios));
        }
    }
    for (std::size_t i : chosen) {
        const marine::Scenario sc = marine::sweep_scenario(options, i);
        marine::write_text_file(args.export_dir / (sc.name + ".json"), marine::scenario_json(sc));
    }
    std::cout << "exported " << chosen.size() << " scenario(s) to " << args.export_dir.string() << "\n";
}

int sweep_command(const SweepArguments& args) {
    marine::SweepOptions options;
    options.scenarios = args.scenarios;
    options.seed = args.seed;
    options.threads = args.threads;
    options.encounter.duration_min = args.duration_min;
    options.encounter.track_length_nm = args.track_nm;
    options.encounter.controller.kp = args.helm_kp;
    options.encounter.controller.kd_min = args.helm_kd;
    options.encounter.predicted_turn_rate_deg_per_min = args.predicted_turn_rate;
    if (!args.family.empty()) {
        options.family = marine::situation_from_string(args.family);  // checked by CLI11
    }
    options.encounter.track_keeping_rules = marine::resolve_rule_file(args.track_keeping, {});
    options.encounter.collision_avoidance_rules =
        marine::resolve_rule_file(args.collision_avoidance, {});
    if (!args.shard.empty()) {
        const marine::ShardRange range = marine::parse_shard(args.shard, args.scenarios);
        options.first = range.first;
        options.scenarios = range.count;
    }
    options.oracle = args.oracle;
    const marine::RuleEngines engines{fuzzy::load_engine(options.encounter.track_keeping_rules),
                                      fuzzy::load_engine(options.encounter.collision_avoidance_rules)};
    // Progress only for a person watching: never into a pipe or a log file.
    if (isatty(STDERR_FILENO) != 0) {
        const std::size_t total = options.scenarios;
        options.progress = [total](std::size_t done) {
            std::fprintf(stderr, "\rmvff sweep: %zu / %zu scenarios (%.0f %%)", done, total,
                         total == 0 ? 100.0 : 100.0 * static_cast<double>(done) / static_cast<double>(total));
            if (done == total) std::fputc('\n', stderr);
            std::fflush(stderr);
        };
    }
    const marine::SweepResult result = marine::run_sweep(options, engines);
    if (!args.out.empty()) marine::write_text_file(args.out, marine::sweep_rows_csv(result.rows));
    if (!args.summary.empty()) marine::write_text_file(args.summary, marine::sweep_summary_json(result));
    std::cout << marine::sweep_summary_text(result);
    if (!args.export_dir.empty()) export_scenarios(args, options, result);
    if (!args.out.empty()) std::cout << "wrote " << args.out.string() << "\n";
    if (!args.summary.empty()) std::cout << "wrote " << args.summary.string() << "\n";
    return 0;
}

// Shards' rows (--shard K/N) as the one sweep they split: the merged CSV is byte for byte
// that of an unsharded run, and the summary's figures are its figures (timing aside).
int sweep_merge_command(const std::vector<std::filesystem::path>& files, std::size_t scenarios,
                        const std::filesystem::path& out, const std::filesystem::path& summary) {
    std::vector<marine::SweepRow> rows;
    for (const std::filesystem::path& file : files) {
        std::ifstream in(file, std::ios::binary);
        if (!in) throw std::runtime_error("cannot read " + file.string());
        const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
        const std::vector<marine::SweepRow> shard = marine::read_sweep_rows_csv(text, file.string());
        rows.insert(rows.end(), shard.begin(), shard.end());
    }
    marine::SweepResult result;
    result.rows = marine::merge_sweep_rows(std::move(rows), scenarios);
    result.aggregate = marine::aggregate_sweep(result.rows);
    result.threads = 0;
    if (!out.empty()) marine::write_text_file(out, marine::sweep_rows_csv(result.rows));
    if (!summary.empty()) marine::write_text_file(summary, marine::sweep_summary_json(result));
    std::cout << marine::sweep_summary_text(result);
    if (!out.empty()) std::cout << "wrote " << out.string() << "\n";
    if (!summary.empty()) std::cout << "wrote " << summary.string() << "\n";
    return 0;
}

}  // namespace

// Only setup can throw outside the command's try (CLI11 definition errors, bad_alloc); ending
// in std::terminate with the exception's message is the right outcome for those.
int main(int argc, char** argv) {  // NOLINT(bugprone-exception-escape)
    CLI::App app{"mvff: MVFF collision-avoiding navigation (track keeping + fuzzy collision "
                 "avoidance) for marine vehicles"};
    app.require_subcommand(1);

    std::filesystem::path scenario_file, sim_out;
    CLI::App* sim = app.add_subcommand("simulate", "Simulate one scenario file");
    sim->add_option("scenario", scenario_file, "Scenario JSON file")->required();
    sim->add_option("--out,-o", sim_out, "Output folder (trajectory.csv, summary.json, trajectory.svg, headings.svg)")
        ->required();

    std::filesystem::path paper_out, paper_scenarios;
    bool no_compare = false;
    CLI::App* paper = app.add_subcommand("paper", "Run the paper's simulations A, B and C1-C8");
    paper->add_option("--out,-o", paper_out, "Output folder for the gallery (index.html)")->required();
    paper->add_option("--scenarios", paper_scenarios, "Folder with the paper's scenario files");
    paper->add_flag("--no-paper-base", no_compare, "Skip the runs with the paper-faithful base");

    std::filesystem::path bench_suite, bench_out;
    marine::BenchSettings bench_settings;
    CLI::App* bench = app.add_subcommand(
        "bench", "Run every scenario of a folder and tabulate distances, COLREG verdicts and costs");
    bench->add_option("suite", bench_suite, "Folder of scenario files (e.g. marine/scenarios/imazu)")->required();
    bench->add_option("--out,-o", bench_out, "Output folder (results.csv, results.md, index.html, one folder per run)")
        ->required();
    bench->add_option("--stand-on-tcpa", bench_settings.stand_on_action_tcpa_min,
                      "Judge the stand-on action point by a crisp criterion: time to CPA in min (default 12 when only --stand-on-dcpa is given; without either, the COLREG rule base's own act criterion)")
        ->check(CLI::Range(0.0, 1000.0));
    bench->add_option("--stand-on-dcpa", bench_settings.stand_on_action_dcpa_nm,
                      "Judge the stand-on action point by a crisp criterion: CPA distance in nm (default 1 when only --stand-on-tcpa is given)")
        ->check(CLI::Range(0.0, 100.0));
    std::filesystem::path bench_tk, bench_ca;
    bench->add_option("--track-keeping-rules", bench_tk, "Run every scenario with this track-keeping rule file");
    bench->add_option("--collision-avoidance-rules", bench_ca,
                      "Run every scenario with this collision-avoidance rule file (e.g. collision_avoidance_colreg.json)");

    SweepArguments sweep_args;
    CLI::App* sweep = app.add_subcommand(
        "sweep", "Run N seeded random encounters on all cores and report collision and closest-pass figures");
    sweep->add_option("--scenarios,-n", sweep_args.scenarios, "How many encounters (default 1000)")
        ->check(CLI::Range(std::size_t{1}, std::size_t{100000000}));
    sweep->add_option("--seed", sweep_args.seed, "Seed of the encounter generator (default 1)");
    sweep->add_option("--threads,-j", sweep_args.threads, "Worker threads (default: all cores)")
        ->check(CLI::Range(0U, 1024U));
    sweep->add_option("--duration", sweep_args.duration_min, "Simulated minutes per encounter (default 60)")
        ->check(CLI::Range(0.1, 100000.0));
    sweep->add_option("--track-length", sweep_args.track_nm, "Length of the own track in nm (default 13)")
        ->check(CLI::Range(1.0, 10000.0));
    sweep->add_option("--family", sweep_args.family,
                      "One-on-one encounters of one COLREG situation: head_on, crossing_give_way, "
                      "crossing_stand_on, overtaking or overtaken")
        ->check(CLI::IsMember({"head_on", "crossing_give_way", "crossing_stand_on", "overtaking",
                               "overtaken"}));
    sweep->add_option("--helm-kp", sweep_args.helm_kp, "Heading loop gain, rad rudder per rad of error (default 0.08)")
        ->check(CLI::Range(0.0, 100.0));
    sweep->add_option("--helm-kd", sweep_args.helm_kd, "Heading loop yaw-rate damping, rad rudder per rad/min (default 0)")
        ->check(CLI::Range(0.0, 100.0));
    sweep->add_option("--predicted-turn-rate", sweep_args.predicted_turn_rate,
                      "The navigator's predicted turn rate, deg/min (default 20)")
        ->check(CLI::Range(1.0, 1000.0));
    sweep->add_option("--out,-o", sweep_args.out, "Write one CSV row per encounter to this file");
    sweep->add_option("--summary", sweep_args.summary, "Write the aggregate as JSON to this file");
    sweep->add_option("--track-keeping-rules", sweep_args.track_keeping,
                      "Track-keeping rule file (default track_keeping.json)");
    sweep->add_option("--collision-avoidance-rules", sweep_args.collision_avoidance,
                      "Collision-avoidance rule file (default collision_avoidance_colreg.json; collision_avoidance.json is the eq. (4) table base, collision_avoidance_paper.json Table 1)");
    sweep->add_flag("--oracle", sweep_args.oracle,
                    "Also run the avoidability oracle (best single turn-and-hold) on every encounter "
                    "and report the failures among the avoidable ones");
    CLI::Option* export_opt = sweep->add_option(
        "--export", sweep_args.export_dir,
        "Write the encounters chosen by --index / --failing as scenario files into this folder");
    sweep->add_option("--index", sweep_args.export_indices, "Encounter index to export (repeatable)")
        ->needs(export_opt);
    sweep->add_flag("--failing", sweep_args.export_failing,
                    "Export every encounter that passed inside the safety radius (or collided)")
        ->needs(export_opt);

    sweep->add_option("--shard", sweep_args.shard,
                      "Run only shard K of N (K/N, 1-based) of the sweep's encounters; merge with sweep-merge");

    std::vector<std::filesystem::path> merge_files;
    std::size_t merge_scenarios = 0;
    std::filesystem::path merge_out, merge_summary;
    CLI::App* merge = app.add_subcommand("sweep-merge", "Merge the rows of sweep shards (--shard K/N) into one sweep");
    merge->add_option("rows", merge_files, "The shards' CSV files (--out of each shard)")->required();
    merge->add_option("--scenarios,-n", merge_scenarios, "The whole sweep's encounter count (checks every index is there)")
        ->required();
    merge->add_option("--out,-o", merge_out, "Write the merged CSV rows to this file");
    merge->add_option("--summary", merge_summary, "Write the aggregate as JSON to this file");

    try {
        app.parse(argc, argv);
        if (*sweep && !sweep_args.export_dir.empty() && sweep_args.export_indices.empty() &&
            !sweep_args.export_failing) {
            throw CLI::ValidationError("--export", "needs --index N or --failing to say which encounters");
        }
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 3;
    }

    try {
        if (*sim) return simulate_command(scenario_file, sim_out);
        if (*paper) return paper_command(paper_out, paper_scenarios, !no_compare);
        if (*sweep) return sweep_command(sweep_args);
        if (*merge) return sweep_merge_command(merge_files, merge_scenarios, merge_out, merge_summary);
        if (*bench) {
            if (!bench_tk.empty()) bench_settings.track_keeping_rules = marine::resolve_rule_file(bench_tk, {});
            if (!bench_ca.empty()) bench_settings.collision_avoidance_rules = marine::resolve_rule_file(bench_ca, {});
            return bench_command(bench_suite, bench_out, bench_settings);
        }
    } catch (const fuzzy::Error& e) {
        std::cerr << "mvff: error: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "mvff: error: " << e.what() << "\n";
        return 1;
    }
    return 1;
}
