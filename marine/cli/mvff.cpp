// mvff: simulate MVFF encounter scenarios and reproduce the paper's simulations.
//
// Exit codes: 0 success, 1 other failure (e.g. cannot write), 2 bad scenario or rule file
// (one line naming the file and the JSON pointer), 3 bad command line (CLI11's own codes
// are mapped here too, except --help which exits 0).

#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "fuzzy/error.hpp"
#include "marine/output.hpp"
#include "marine/paper.hpp"
#include "marine/scenario.hpp"
#include "marine/simulator.hpp"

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
              << (out / "summary.json").string() << ", " << (out / "trajectory.svg").string()
              << "\n";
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
    sim->add_option("--out,-o", sim_out, "Output folder (trajectory.csv, summary.json, trajectory.svg)")
        ->required();

    std::filesystem::path paper_out, paper_scenarios;
    bool no_compare = false;
    CLI::App* paper = app.add_subcommand("paper", "Run the paper's simulations A, B and C1-C8");
    paper->add_option("--out,-o", paper_out, "Output folder for the gallery (index.html)")->required();
    paper->add_option("--scenarios", paper_scenarios, "Folder with the paper's scenario files");
    paper->add_flag("--no-paper-base", no_compare, "Skip the runs with the paper-faithful base");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 3;
    }

    try {
        if (*sim) return simulate_command(scenario_file, sim_out);
        if (*paper) return paper_command(paper_out, paper_scenarios, !no_compare);
    } catch (const fuzzy::Error& e) {
        std::cerr << "mvff: error: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "mvff: error: " << e.what() << "\n";
        return 1;
    }
    return 1;
}
