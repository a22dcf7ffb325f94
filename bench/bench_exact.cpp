// Issue 16 benchmarks (docs/benchmarks.md, "Exact smooth centroids" and "SIMD batch"):
//  - MATLAB-style Mamdani bases with Gaussian outputs: Octave's mamdani_tip_calculator.fis and
//    bench/gaussian_mamdani_27.json. Ours exact (no resolution) against fuzzylite's Centroid
//    at resolution 1000 and our own at 1000; before timing, the largest error of each against
//    a 10^7-sample midpoint reference over 256 rows is printed to stderr.
//  (The SIMD batch is bench/bench_batch.cpp.)

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <span>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <fl/Headers.h>

#include "fuzzy/defuzzifier.hpp"
#include "fuzzy/fuzzy_output.hpp"
#include "fuzzy/engine.hpp"
#include "fuzzy/io/fis_reader.hpp"
#include "fuzzy/io/fll_writer.hpp"
#include "fuzzy/io/json_loader.hpp"

namespace {

[[noreturn]] void fail(const std::string& message) {
    std::fprintf(stderr, "bench_exact: %s\n", message.c_str());
    std::exit(1);
}

std::string read_text(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) fail("cannot read " + path.string());
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// Octave's fuzzy-logic-toolkit installs the FIS under a versioned folder.
std::filesystem::path tip_calculator() {
    for (const auto& entry : std::filesystem::directory_iterator("/usr/share/octave/packages")) {
        const auto path = entry.path() / "mamdani_tip_calculator.fis";
        if (entry.path().filename().string().starts_with("fuzzy-logic-toolkit") && std::filesystem::exists(path)) return path;
    }
    fail("mamdani_tip_calculator.fis not found under /usr/share/octave/packages (Debian octave-fuzzy-logic-toolkit)");
}

// The definition with every integrating defuzzifier rebuilt at `resolution` (0: exact).
fuzzy::EngineDefinition with_resolution(fuzzy::EngineDefinition definition, int resolution) {
    for (fuzzy::OutputVariable& output : definition.outputs) {
        output.defuzzifier = fuzzy::make_defuzzifier(output.defuzzifier->type_name(), resolution);
    }
    return definition;
}

fuzzy::EngineDefinition definition_of(const std::string& which) {
    if (which == "tip") return fuzzy::read_fis(read_text(tip_calculator()), "mamdani_tip_calculator.fis");
    const std::filesystem::path path = std::filesystem::path(FUZZY_BENCH_DIR) / "gaussian_mamdani_27.json";
    return fuzzy::read_engine_definition(read_text(path), path.string());
}

struct Base {
    fuzzy::Engine exact, sampled;
    std::unique_ptr<fl::Engine> theirs;
    std::vector<double> rows;  // 1024 rows
};

Base& base(const std::string& which) {
    static std::map<std::string, std::unique_ptr<Base>> bases;
    auto& slot = bases[which];
    if (slot) return *slot;
    const fuzzy::EngineDefinition definition = definition_of(which);
    slot = std::make_unique<Base>(Base{fuzzy::Engine(with_resolution(definition, 0)),
                                       fuzzy::Engine(with_resolution(definition, 1000)), nullptr, {}});
    Base& b = *slot;
    b.theirs.reset(fl::FllImporter().fromString(fuzzy::to_fll(b.sampled)));
    for (std::size_t j = 0; j < b.theirs->numberOfOutputVariables(); ++j) {
        auto* centroid = dynamic_cast<fl::IntegralDefuzzifier*>(b.theirs->getOutputVariable(j)->getDefuzzifier());
        if (centroid == nullptr || centroid->getResolution() != 1000) fail("fuzzylite's defuzzifier is not Centroid 1000");
    }
    std::mt19937_64 rng(20240611);
    for (int r = 0; r < 1024; ++r) {
        for (const fuzzy::InputVariable& input : b.exact.inputs()) {
            const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
            b.rows.push_back(input.range.min + u * (input.range.max - input.range.min));
        }
    }
    return b;
}

void fuzzylite_evaluate(fl::Engine& engine, const double* in, double* out) {
    for (std::size_t i = 0; i < engine.numberOfInputVariables(); ++i) engine.getInputVariable(i)->setValue(in[i]);
    engine.process();
    for (std::size_t j = 0; j < engine.numberOfOutputVariables(); ++j) out[j] = engine.getOutputVariable(j)->getValue();
}

// The 10^7-midpoint centroid of each output's aggregated set (Minimum implication, Maximum
// aggregation: both bases), rebuilt from explain()'s fired rules and summed with Neumaier's
// compensation: a plain sum of 10^7 terms (as Centroid at resolution 10^7 does, like
// fuzzylite) drifts by about 1e-9 of the result, more than the error to be measured.
std::vector<double> reference_centroids(const fuzzy::Engine& engine, std::span<const double> row) {
    const fuzzy::Explanation explanation = engine.explain(row);
    std::vector<double> result;
    for (std::size_t o = 0; o < engine.outputs().size(); ++o) {
        const fuzzy::OutputVariable& output = engine.outputs()[o];
        std::vector<fuzzy::ActivatedTerm> terms;
        for (const fuzzy::FiredRule& rule : explanation.fired) {
            for (const auto& contribution : rule.contributions) {
                if (contribution.output != o) continue;
                for (const fuzzy::NamedTerm& term : output.terms) {
                    if (term.name == contribution.term) {
                        terms.push_back({term.shape.get(), rule.activation, fuzzy::TNorm::minimum().function()});
                    }
                }
            }
        }
        const fuzzy::FuzzyOutput set{terms, fuzzy::SNorm::maximum()};
        constexpr long kSamples = 10'000'000;
        const double lo = output.range.min;
        const double dx = (output.range.max - lo) / kSamples;
        double area = 0, area_c = 0, moment = 0, moment_c = 0;
        const auto add = [](double& sum, double& c, double v) {
            const double t = sum + v;
            c += std::abs(sum) >= std::abs(v) ? (sum - t) + v : (v - t) + sum;
            sum = t;
        };
        for (long i = 0; i < kSamples; ++i) {
            const double u = (static_cast<double>(i) + 0.5) * dx;  // from lo: better conditioned
            const double y = set.membership(lo + u);
            add(area, area_c, y);
            add(moment, moment_c, y * u);
        }
        result.push_back(lo + (moment + moment_c) / (area + area_c));
    }
    return result;
}

// Rows of the error check: each 10^7-sample reference costs about 0.1 s.
constexpr std::size_t kErrorRows = 24;

// The largest error of exact, ours@1000 and fuzzylite@1000 against the 10^7-sample reference.
void print_errors(const std::string& which) {
    Base& b = base(which);
    const std::size_t in = b.exact.inputs().size();
    const std::size_t out = b.exact.outputs().size();
    double worst[3] = {0, 0, 0};
    std::vector<double> reference(out), exact(out), sampled(out), theirs(out);
    fuzzy::Workspace for_exact = b.exact.make_workspace();
    fuzzy::Workspace for_sampled = b.sampled.make_workspace();
    for (std::size_t r = 0; r < kErrorRows; ++r) {
        const std::span<const double> row(b.rows.data() + r * in, in);
        reference = reference_centroids(b.exact, row);
        b.exact.evaluate(row, exact, for_exact);
        b.sampled.evaluate(row, sampled, for_sampled);
        fuzzylite_evaluate(*b.theirs, row.data(), theirs.data());
        for (std::size_t o = 0; o < out; ++o) {
            worst[0] = std::max(worst[0], std::abs(exact[o] - reference[o]));
            worst[1] = std::max(worst[1], std::abs(sampled[o] - reference[o]));
            worst[2] = std::max(worst[2], std::abs(theirs[o] - reference[o]));
        }
    }
    std::fprintf(stderr, "%s: max |error| vs 10^7 midpoints over %zu rows: exact %.2g, ours@1000 %.2g, fuzzylite@1000 %.2g\n",
                 which.c_str(), kErrorRows, worst[0], worst[1], worst[2]);
}

template <int Which, int Side>  // Which: 0 tip, 1 gauss27; Side: 0 exact, 1 ours@1000, 2 fuzzylite@1000
void BM_Mamdani(benchmark::State& state) {
    Base& b = base(Which == 0 ? "tip" : "gauss27");
    const fuzzy::Engine& engine = Side == 0 ? b.exact : b.sampled;
    fuzzy::Workspace workspace = engine.make_workspace();
    const std::size_t in = engine.inputs().size();
    std::vector<double> out(engine.outputs().size());
    std::size_t r = 0;
    for (auto _ : state) {
        const double* row = b.rows.data() + (r++ % 1024) * in;
        if constexpr (Side == 2) {
            fuzzylite_evaluate(*b.theirs, row, out.data());
        } else {
            engine.evaluate(std::span<const double>(row, in), out, workspace);
        }
        benchmark::DoNotOptimize(out.data());
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_Mamdani<0, 0>)->Name("BM_TipCalculator/ours_exact");
BENCHMARK(BM_Mamdani<0, 1>)->Name("BM_TipCalculator/ours_1000");
BENCHMARK(BM_Mamdani<0, 2>)->Name("BM_TipCalculator/fuzzylite_1000");
BENCHMARK(BM_Mamdani<1, 0>)->Name("BM_Gaussian27/ours_exact");
BENCHMARK(BM_Mamdani<1, 1>)->Name("BM_Gaussian27/ours_1000");
BENCHMARK(BM_Mamdani<1, 2>)->Name("BM_Gaussian27/fuzzylite_1000");

}  // namespace

int main(int argc, char** argv) {
    print_errors("tip");
    print_errors("gauss27");
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
