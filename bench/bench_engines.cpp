// Our engine against fuzzylite on the same rule bases (see docs/benchmarks.md).
//
// fuzzylite's engine is built from `fuzzy::to_fll(ours)`, so both sides evaluate the very same
// definition. Before any timing, the outputs of both sides are compared on every benchmark
// input; the program stops if they differ by more than the bound stated for the rule base.
//
// Rule files are read from FUZZY_RULES_DIR when that environment variable is set, otherwise
// from the source tree (FUZZY_BENCH_RULES_DIR, set by bench/CMakeLists.txt). Diagnostics go
// to stderr so that --benchmark_format=json leaves stdout as pure JSON.

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <random>
#include <span>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "fuzzy/engine.hpp"
#include "fuzzy/io/fll_writer.hpp"
#include "fuzzy/io/json_loader.hpp"

#ifdef FUZZY_BENCH_WITH_FUZZYLITE
#include <fl/Headers.h>
#endif

namespace {

/// Input rows per rule base; a power of two so the row index wraps with a mask.
constexpr std::size_t kRows = 1024;
constexpr std::uint64_t kSeed = 20240611;

std::filesystem::path rules_dir() {
    if (const char* dir = std::getenv("FUZZY_RULES_DIR"); dir != nullptr && *dir != '\0') {
        return dir;
    }
    return FUZZY_BENCH_RULES_DIR;
}

/// One rule base with its benchmark inputs and, when available, fuzzylite's copy of it.
struct Case {
    std::string name;    // benchmark family, e.g. "BM_CollisionAvoidance210"
    std::string file;    // rule file name inside rules_dir()
    double max_abs_diff_bound = 0.0;  // largest accepted |ours - fuzzylite| over all outputs
    fuzzy::Engine ours;
    std::size_t input_count = 0;
    std::size_t output_count = 0;
    std::vector<double> rows{};  // kRows x input_count, row-major
#ifdef FUZZY_BENCH_WITH_FUZZYLITE
    std::unique_ptr<fl::Engine> theirs{};
    std::vector<fl::InputVariable*> their_inputs{};  // non-owning, into *theirs
    std::vector<fl::OutputVariable*> their_outputs{};  // non-owning, into *theirs
#endif

    [[nodiscard]] std::span<const double> row(std::size_t index) const noexcept {
        return std::span<const double>(rows).subspan(index * input_count, input_count);
    }
};

/// Uniform in [0, 1) from the top 53 bits; std::mt19937_64's sequence is fixed by the
/// standard, unlike std::uniform_real_distribution's, so the inputs are the same everywhere.
double unit_uniform(std::mt19937_64& generator) {
    return static_cast<double>(generator() >> 11) * 0x1.0p-53;
}

[[noreturn]] void fail(const std::string& message) {
    std::fprintf(stderr, "bench_engines: %s\n", message.c_str());
    std::exit(EXIT_FAILURE);
}

Case complete_case(Case c, const fuzzy::Engine& fll_source, int their_resolution, bool same_resolution);

/// Our engine from a rule file; with `resolution` >= 0 every integrating defuzzifier is
/// rebuilt with that resolution (0: exact).
fuzzy::Engine load_ours(const std::filesystem::path& path, int resolution) {
    try {
        if (resolution < 0) return fuzzy::load_engine(path);
        std::ifstream in(path);
        std::stringstream text;
        text << in.rdbuf();
        fuzzy::EngineDefinition definition = fuzzy::read_engine_definition(text.str(), path.string());
        for (fuzzy::OutputVariable& output : definition.outputs) {
            if (!output.defuzzifier->is_weighted()) {
                output.defuzzifier = fuzzy::make_defuzzifier(output.defuzzifier->type_name(), resolution);
            }
        }
        return fuzzy::Engine(std::move(definition));
    } catch (const std::exception& error) {
        fail(std::string("cannot load ") + path.string() + ": " + error.what() +
             " (set FUZZY_RULES_DIR to the folder of the rule files)");
    }
}

/// `ours_resolution` / `their_resolution` >= 0 override the file's resolution on one side
/// (0 = exact, ours only); fuzzylite's engine is always imported from the file's own FLL.
Case load_case(std::string name, std::string file, double bound, int ours_resolution = -1,
               int their_resolution = -1) {
    const std::filesystem::path path = rules_dir() / file;
    std::fprintf(stderr, "%s: %s\n", name.c_str(), path.string().c_str());
    Case c{std::move(name), std::move(file), bound, load_ours(path, ours_resolution)};
    const fuzzy::Engine fll_source = ours_resolution < 0 ? c.ours : load_ours(path, -1);  // shares the plan
    return complete_case(std::move(c), fll_source, their_resolution, ours_resolution < 0 && their_resolution < 0);
}

/// Draws the benchmark rows and builds fuzzylite's copy of `fll_source` (our engine, or the
/// same one at the file's resolution).
Case complete_case(Case c, const fuzzy::Engine& fll_source, int their_resolution, bool same_resolution) {
    c.input_count = c.ours.inputs().size();
    c.output_count = c.ours.outputs().size();

    std::mt19937_64 generator(kSeed);
    c.rows.reserve(kRows * c.input_count);
    for (std::size_t r = 0; r < kRows; ++r) {
        for (const fuzzy::InputVariable& input : c.ours.inputs()) {
            c.rows.push_back(input.range.min +
                             unit_uniform(generator) * (input.range.max - input.range.min));
        }
    }

#ifdef FUZZY_BENCH_WITH_FUZZYLITE
    const std::string fll = fuzzy::to_fll(fll_source);
    try {
        c.theirs.reset(fl::FllImporter().fromString(fll));
    } catch (const std::exception& error) {
        fail("fuzzylite cannot import the FLL of " + c.file + ": " + error.what() + "\n" + fll);
    }
    std::string status;
    if (!c.theirs->isReady(&status)) {
        fail("fuzzylite engine of " + c.file + " is not ready:\n" + status);
    }
    if (c.theirs->numberOfInputVariables() != c.input_count ||
        c.theirs->numberOfOutputVariables() != c.output_count) {
        fail("fuzzylite engine of " + c.file + " has a different number of variables");
    }
    for (std::size_t i = 0; i < c.input_count; ++i) {
        c.their_inputs.push_back(c.theirs->getInputVariable(i));
    }
    for (std::size_t j = 0; j < c.output_count; ++j) {
        c.their_outputs.push_back(c.theirs->getOutputVariable(j));
        auto* integral = dynamic_cast<fl::IntegralDefuzzifier*>(c.their_outputs[j]->getDefuzzifier());
        if (integral != nullptr && their_resolution >= 0) integral->setResolution(their_resolution);
        // Unless overridden, both sides sample integrating defuzzifiers at the same resolution.
        const int ours = c.ours.outputs()[j].defuzzifier->resolution();
        if (integral != nullptr && same_resolution && integral->getResolution() != ours) {
            fail("output " + c.ours.outputs()[j].name + " of " + c.file + ": resolution " +
                 std::to_string(ours) + " here, " + std::to_string(integral->getResolution()) +
                 " in fuzzylite");
        }
    }
#endif
    return c;
}

#ifdef FUZZY_BENCH_WITH_FUZZYLITE
/// Evaluates every row on both sides; returns max |ours - fuzzylite| over rows and outputs,
/// counting two NaNs as equal and one NaN as an infinite difference.
double max_abs_difference(Case& c) {
    fuzzy::Workspace workspace = c.ours.make_workspace();
    std::vector<double> ours(c.output_count);
    double worst = 0.0;
    for (std::size_t r = 0; r < kRows; ++r) {
        const std::span<const double> in = c.row(r);
        c.ours.evaluate(in, ours, workspace);
        for (std::size_t i = 0; i < c.input_count; ++i) {
            c.their_inputs[i]->setValue(in[i]);
        }
        c.theirs->process();
        for (std::size_t j = 0; j < c.output_count; ++j) {
            const double theirs = c.their_outputs[j]->getValue();
            const bool ours_nan = std::isnan(ours[j]);
            const bool theirs_nan = std::isnan(theirs);
            const double diff = (ours_nan && theirs_nan) ? 0.0
                                : (ours_nan || theirs_nan)
                                    ? std::numeric_limits<double>::infinity()
                                    : std::abs(ours[j] - theirs);
            worst = std::max(worst, diff);
        }
    }
    return worst;
}
#endif

void bench_ours(benchmark::State& state, const Case& c) {
    fuzzy::Workspace workspace = c.ours.make_workspace();
    std::vector<double> outputs(c.output_count);
    std::size_t row = 0;
    for (auto _ : state) {
        c.ours.evaluate(c.row(row), outputs, workspace);
        for (double& value : outputs) {
            benchmark::DoNotOptimize(value);
        }
        row = (row + 1) & (kRows - 1);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

/// Rows per batch: large enough that starting the threads is noise.
constexpr std::size_t kBatchRows = 100'000;

/// kBatchRows fresh rows per iteration through Engine::evaluate_batch on state.range(0)
/// threads; items are evaluations, so items_per_second / threads is the rate per core.
void bench_batch(benchmark::State& state, const Case& c) {
    const auto threads = static_cast<unsigned>(state.range(0));
    std::mt19937_64 generator(kSeed + 1);
    std::vector<double> inputs;
    inputs.reserve(kBatchRows * c.input_count);
    for (std::size_t r = 0; r < kBatchRows; ++r) {
        for (const fuzzy::InputVariable& input : c.ours.inputs()) {
            inputs.push_back(input.range.min + unit_uniform(generator) * (input.range.max - input.range.min));
        }
    }
    std::vector<double> outputs(kBatchRows * c.output_count);
    for (auto _ : state) {
        c.ours.evaluate_batch(inputs, outputs, threads);
        benchmark::DoNotOptimize(outputs.data());
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kBatchRows));
    state.counters["per_core"] = benchmark::Counter(
        static_cast<double>(state.iterations() * kBatchRows) / threads, benchmark::Counter::kIsRate);
}

#ifdef FUZZY_BENCH_WITH_FUZZYLITE
void bench_fuzzylite(benchmark::State& state, Case& c) {
    std::size_t row = 0;
    for (auto _ : state) {
        const std::span<const double> in = c.row(row);
        for (std::size_t i = 0; i < c.input_count; ++i) {
            c.their_inputs[i]->setValue(in[i]);
        }
        c.theirs->process();
        for (fl::OutputVariable* output : c.their_outputs) {
            double value = output->getValue();
            benchmark::DoNotOptimize(value);
        }
        row = (row + 1) & (kRows - 1);
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
#endif

/// Fixed-count loops for instruction counting under callgrind (`--evaluations=N`), where the
/// iteration counts of the timed loops vary; same work per evaluation as the benchmarks.
[[gnu::noinline]] double evaluate_ours_n(const Case& c, std::size_t evaluations) {
    fuzzy::Workspace workspace = c.ours.make_workspace();
    std::vector<double> outputs(c.output_count);
    double sum = 0.0;
    for (std::size_t n = 0; n < evaluations; ++n) {
        c.ours.evaluate(c.row(n & (kRows - 1)), outputs, workspace);
        for (const double value : outputs) {
            sum += value;
        }
    }
    return sum;
}

#ifdef FUZZY_BENCH_WITH_FUZZYLITE
[[gnu::noinline]] double evaluate_fuzzylite_n(Case& c, std::size_t evaluations) {
    double sum = 0.0;
    for (std::size_t n = 0; n < evaluations; ++n) {
        const std::span<const double> in = c.row(n & (kRows - 1));
        for (std::size_t i = 0; i < c.input_count; ++i) {
            c.their_inputs[i]->setValue(in[i]);
        }
        c.theirs->process();
        for (fl::OutputVariable* output : c.their_outputs) {
            sum += output->getValue();
        }
    }
    return sum;
}
#endif

/// A grid rule base for the scaling family: `inputs` inputs on [0, 1], each with `terms`
/// triangles that overlap only their neighbours (a partition of unity), every combination of
/// terms a rule, zero-order Sugeno with 7 constants, Minimum conjunction, WeightedAverage.
std::string scaling_json(std::size_t inputs, std::size_t terms) {
    std::mt19937_64 generator(kSeed + inputs * 100 + terms);
    std::string json = R"({"name": "scaling", "inputs": [)";
    const double h = 1.0 / static_cast<double>(terms - 1);
    for (std::size_t i = 0; i < inputs; ++i) {
        json += (i ? ", " : "") + std::string(R"({"name": "x)") + std::to_string(i) +
                R"(", "range": [0, 1], "lock_range": true, "terms": [)";
        for (std::size_t t = 0; t < terms; ++t) {
            const double center = static_cast<double>(t) * h;
            json += (t ? ", " : "") + std::string(R"({"name": "t)") + std::to_string(t) +
                    R"(", "type": "Triangle", "parameters": [)" + std::to_string(center - h) + ", " +
                    std::to_string(center) + ", " + std::to_string(center + h) + "]}";
        }
        json += "]}";
    }
    json += R"(], "outputs": [{"name": "y", "range": [-1, 1], "default": 0, "defuzzifier": "WeightedAverage", "terms": [)";
    for (int k = 0; k < 7; ++k) {
        json += (k ? ", " : "") + std::string(R"({"name": "c)") + std::to_string(k) +
                R"(", "type": "Constant", "parameters": [)" + std::to_string((k - 3) / 3.0) + "]}";
    }
    json += R"(]}], "rule_blocks": [{"conjunction": "Minimum", "implication": "Minimum", "rules": [)";
    std::size_t rules = 1;
    for (std::size_t i = 0; i < inputs; ++i) rules *= terms;
    for (std::size_t r = 0; r < rules; ++r) {
        std::string rule = "if ";
        std::size_t rest = r;
        for (std::size_t i = 0; i < inputs; ++i) {
            rule += (i ? " and x" : "x") + std::to_string(i) + " is t" + std::to_string(rest % terms);
            rest /= terms;
        }
        json += (r ? ", \"" : "\"") + rule + " then y is c" + std::to_string(generator() % 7) + "\"";
    }
    return json + "]}]}";
}

#ifdef FUZZY_BENCH_WITH_FUZZYLITE
/// Exact and sampled centroids of the track-keeping base against a 10^6-sample reference,
/// over the first rows of the benchmark inputs; a Markdown table on stderr.
void print_centroid_errors(const Case& exact, const Case& sampled, Case& fuzzylite_default) {
    constexpr std::size_t kErrorRows = 64;
    const fuzzy::Engine reference = load_ours(rules_dir() / exact.file, 1'000'000);
    const auto their = [](Case& c, std::span<const double> in, std::vector<double>& out) {
        for (std::size_t i = 0; i < c.input_count; ++i) c.their_inputs[i]->setValue(in[i]);
        c.theirs->process();
        for (std::size_t j = 0; j < c.output_count; ++j) out[j] = c.their_outputs[j]->getValue();
    };
    double worst[4] = {0, 0, 0, 0};
    std::vector<double> ref(exact.output_count), value(exact.output_count);
    for (std::size_t r = 0; r < kErrorRows; ++r) {
        const std::span<const double> in = exact.row(r);
        ref = reference.evaluate(in);
        const auto track = [&](int k) {
            for (std::size_t j = 0; j < ref.size(); ++j) worst[k] = std::max(worst[k], std::abs(value[j] - ref[j]));
        };
        value = exact.ours.evaluate(in);
        track(0);
        value = sampled.ours.evaluate(in);
        track(1);
        their(fuzzylite_default, in, value);
        track(2);
        their(const_cast<Case&>(sampled), in, value);
        track(3);
    }
    const int their_default = dynamic_cast<const fl::IntegralDefuzzifier*>(
                                  fuzzylite_default.their_outputs[0]->getDefuzzifier())->getResolution();
    std::fprintf(stderr, "centroid-errors-begin\n");
    std::fprintf(stderr, "| track-keeping centroid (alpha, beta) | max abs error vs 10^6 samples (%zu rows) |\n", kErrorRows);
    std::fprintf(stderr, "|---|---:|\n");
    std::fprintf(stderr, "| ours, exact (no resolution) | %.2g |\n", worst[0]);
    std::fprintf(stderr, "| ours, resolution 1000 | %.2g |\n", worst[1]);
    std::fprintf(stderr, "| fuzzylite, default resolution (%d) | %.2g |\n", their_default, worst[2]);
    std::fprintf(stderr, "| fuzzylite, resolution 1000 | %.2g |\n", worst[3]);
    std::fprintf(stderr, "centroid-errors-end\n");
}
#endif

/// Removes `--evaluations=N` from argv and returns N, or 0 when absent.
std::size_t take_evaluations_flag(int& argc, char** argv) {
    constexpr const char* kFlag = "--evaluations=";
    std::size_t evaluations = 0;
    int kept = 1;
    for (int i = 1; i < argc; ++i) {
        if (std::strncmp(argv[i], kFlag, std::strlen(kFlag)) == 0) {
            evaluations = std::strtoull(argv[i] + std::strlen(kFlag), nullptr, 10);
        } else {
            argv[kept++] = argv[i];
        }
    }
    argc = kept;
    return evaluations;
}

}  // namespace

int main(int argc, char** argv) {
    // --evaluations=N: run N untimed evaluations per side of each benchmark selected by
    // --benchmark_filter (a substring here), then exit; for callgrind, see docs/benchmarks.md.
    const std::size_t evaluations = take_evaluations_flag(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
        return EXIT_FAILURE;
    }

    // The Sugeno base is a weighted average of constants: the two sides may differ only by
    // rounding. The Mamdani base integrates by the same midpoint rule on both sides, so the
    // bound is again rounding-sized (the sums run in a different order).
    std::vector<std::unique_ptr<Case>> cases;
    cases.push_back(std::make_unique<Case>(
        load_case("BM_CollisionAvoidance210", "collision_avoidance_paper.json", 1e-6)));
    // The shipped track-keeping base integrates exactly; this pair samples 1000 midpoints on
    // both sides (fuzzy::kDefaultResolution, what our FLL writer gives fuzzylite), so that both
    // run the same computation.
    cases.push_back(std::make_unique<Case>(load_case("BM_TrackKeeping3", "track_keeping.json", 1e-6,
                                                     fuzzy::kDefaultResolution, fuzzy::kDefaultResolution)));
    // Exact centroid (ours, no sampling) against fuzzylite's Centroid at its default
    // resolution: different computations, so no output check; the errors of both against a
    // 10^6-sample reference are printed instead.
    cases.push_back(std::make_unique<Case>(load_case(
        "BM_TrackKeepingExact", "track_keeping.json", std::numeric_limits<double>::infinity(), 0,
#ifdef FUZZY_BENCH_WITH_FUZZYLITE
        fl::IntegralDefuzzifier::defaultResolution()
#else
        -1
#endif
        )));
    const std::size_t main_cases = cases.size();
    // The scaling family: (inputs, terms per input), rules = terms^inputs.
    const std::pair<std::size_t, std::size_t> shapes[] = {{1, 3}, {3, 3}, {2, 10}, {8, 2}, {3, 10}, {4, 10}};
    for (const auto& [inputs, terms] : shapes) {
        std::size_t rules = 1;
        for (std::size_t i = 0; i < inputs; ++i) rules *= terms;
        const std::string name = "BM_Scaling/rules:" + std::to_string(rules) + "/inputs:" + std::to_string(inputs);
        Case c{name, "<generated>", 1e-6, fuzzy::load_engine_from_string(scaling_json(inputs, terms))};
        const fuzzy::Engine fll_source = c.ours;
        cases.push_back(std::make_unique<Case>(complete_case(std::move(c), fll_source, -1, true)));
    }
    {
        // The 210-rule MVFF base in the same family (4 inputs of 2, 3, 7 and 5 terms).
        Case c = load_case("BM_Scaling/rules:210/inputs:4", "collision_avoidance_paper.json", 1e-6);
        cases.insert(cases.begin() + static_cast<std::ptrdiff_t>(main_cases) + 3, std::make_unique<Case>(std::move(c)));
    }

    for (const std::unique_ptr<Case>& c : cases) {
#ifdef FUZZY_BENCH_WITH_FUZZYLITE
        const double diff = max_abs_difference(*c);
        std::fprintf(stderr,
                     "%s: %zu rules, %zu inputs x %zu rows, max |ours - fuzzylite| = %.3g "
                     "(bound %.3g)\n",
                     c->name.c_str(), c->ours.rule_count(), c->input_count, kRows, diff,
                     c->max_abs_diff_bound);
        if (!(diff <= c->max_abs_diff_bound)) {
            fail(c->name + ": our outputs differ from fuzzylite's by " + std::to_string(diff) +
                 ", more than the bound; not benchmarking different computations");
        }
#else
        std::fprintf(stderr, "%s: %zu rules (fuzzylite not built in; no comparison)\n",
                     c->name.c_str(), c->ours.rule_count());
#endif
    }

#ifdef FUZZY_BENCH_WITH_FUZZYLITE
    if (evaluations == 0) print_centroid_errors(*cases[2], *cases[1], *cases[2]);
#endif

    if (evaluations > 0) {
        const std::string filter = benchmark::GetBenchmarkFilter();
        const auto selected = [&](const std::string& name) {
            return filter.empty() || filter == "." || filter == "all" ||
                   name.find(filter) != std::string::npos;
        };
        for (const std::unique_ptr<Case>& c : cases) {
            if (selected(c->name + "/ours")) {
                std::fprintf(stderr, "%s/ours: %zu evaluations, checksum %.17g\n",
                             c->name.c_str(), evaluations, evaluate_ours_n(*c, evaluations));
            }
#ifdef FUZZY_BENCH_WITH_FUZZYLITE
            if (selected(c->name + "/fuzzylite")) {
                std::fprintf(stderr, "%s/fuzzylite: %zu evaluations, checksum %.17g\n",
                             c->name.c_str(), evaluations, evaluate_fuzzylite_n(*c, evaluations));
            }
#endif
        }
        return EXIT_SUCCESS;
    }

    for (const std::unique_ptr<Case>& c : cases) {
        Case* raw = c.get();
        benchmark::RegisterBenchmark((c->name + "/ours").c_str(),
                                     [raw](benchmark::State& state) { bench_ours(state, *raw); });
        if (c->name == "BM_CollisionAvoidance210" || c->name == "BM_TrackKeeping3") {
            benchmark::RegisterBenchmark((c->name + "/ours_batch").c_str(),
                                         [raw](benchmark::State& state) { bench_batch(state, *raw); })
                ->ArgName("threads")
                ->Arg(1)
                ->Arg(2)
                ->UseRealTime();
        }
#ifdef FUZZY_BENCH_WITH_FUZZYLITE
        benchmark::RegisterBenchmark(
            (c->name + "/fuzzylite").c_str(),
            [raw](benchmark::State& state) { bench_fuzzylite(state, *raw); });
#endif
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return EXIT_SUCCESS;
}
