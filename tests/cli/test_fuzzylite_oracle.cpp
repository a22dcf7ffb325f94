// The fuzzylite oracle: export each rule base to FLL, let fuzzylite 6's own tool evaluate it
// on seeded random inputs, and compare with Engine::evaluate on the same rows.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "fuzzy/defuzzifier.hpp"
#include "fuzzy/engine.hpp"
#include "fuzzy/io/fll_writer.hpp"
#include "fuzzy/io/json_loader.hpp"
#include "test_support.hpp"

namespace {

using fuzzy::test::fields_of;
using fuzzy::test::lines_of;

std::string exact(double value) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.17g", value);
    return buffer;
}

/// Seeded random points over every input's range, plus the corners of the input box and
/// every term parameter that lies in range (the vertices, where piecewise terms switch).
std::vector<std::vector<double>> sample_inputs(const fuzzy::Engine& engine, std::size_t count,
                                               unsigned seed) {
    std::mt19937_64 generator(seed);
    const auto& inputs = engine.inputs();
    std::vector<std::vector<double>> rows;
    for (std::size_t r = 0; r < count; ++r) {
        std::vector<double> row;
        for (const fuzzy::InputVariable& input : inputs) {
            std::uniform_real_distribution<double> uniform(input.range.min, input.range.max);
            row.push_back(uniform(generator));
        }
        rows.push_back(std::move(row));
    }
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        for (const fuzzy::NamedTerm& term : inputs[i].terms) {
            for (const double parameter : term.shape->parameters()) {
                if (parameter < inputs[i].range.min || parameter > inputs[i].range.max) continue;
                std::vector<double> row = rows[rows.size() % count];  // vary the other inputs
                row[i] = parameter;
                rows.push_back(std::move(row));
            }
        }
    }
    std::vector<double> low, high;
    for (const fuzzy::InputVariable& input : inputs) {
        low.push_back(input.range.min);
        high.push_back(input.range.max);
    }
    rows.push_back(low);
    rows.push_back(high);
    return rows;
}

/// Rows with one input 4e-7 either side of a term vertex: inside the 1e-6 tolerance with
/// which fuzzylite compares x to vertices (Op::isEq), so fuzzylite snaps the membership
/// there (to 1 on a peak, to 0 at a foot) where we compute the exact line.
std::vector<std::vector<double>> near_vertex_inputs(const fuzzy::Engine& engine,
                                                    const std::vector<std::vector<double>>& base) {
    const auto& inputs = engine.inputs();
    std::vector<std::vector<double>> rows;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        for (const fuzzy::NamedTerm& term : inputs[i].terms) {
            for (const double parameter : term.shape->parameters()) {
                for (const double offset : {-4e-7, 4e-7}) {
                    const double x = parameter + offset;
                    if (x < inputs[i].range.min || x > inputs[i].range.max) continue;
                    std::vector<double> row = base[rows.size() % base.size()];
                    row[i] = x;
                    rows.push_back(std::move(row));
                }
            }
        }
    }
    return rows;
}

struct Comparison {
    std::size_t rows = 0;
    double max_difference = 0.0;
    std::string worst;  ///< the row with the largest difference, for the report
};

/// Writes the FLL and FLD files, runs fuzzylite, and compares every output of every row.
/// fuzzylite evaluates `fll_text`: by default our export of `engine`.
Comparison compare_with_fuzzylite(const fuzzy::Engine& engine,
                                  const std::vector<std::vector<double>>& rows,
                                  const std::string& stem, const std::string& fll_text = "") {
    const std::filesystem::path fll = fuzzy::test::temp_path(stem, ".fll");
    const std::filesystem::path in = fuzzy::test::temp_path(stem + "_in", ".fld");
    const std::filesystem::path out = fuzzy::test::temp_path(stem + "_out", ".fld");
    fuzzy::test::write_file(fll, fll_text.empty() ? fuzzy::to_fll(engine) : fll_text);

    // fuzzylite reads the columns in input order; the header is for people.
    std::string table;
    for (const fuzzy::InputVariable& input : engine.inputs()) {
        table.append(table.empty() ? "" : " ").append(input.name);
    }
    table += '\n';
    for (const std::vector<double>& row : rows) {
        for (std::size_t i = 0; i < row.size(); ++i) table.append(i ? " " : "").append(exact(row[i]));
        table += '\n';
    }
    fuzzy::test::write_file(in, table);

    const fuzzy::test::RunResult run = fuzzy::test::run(
        FUZZY_FUZZYLITE_PATH, {"-i", fll.string(), "-of", "fld", "-d", in.string(), "-o",
                               out.string(), "-decimals", "12"});
    INFO("fuzzylite stdout: " << run.out << "\nstderr: " << run.err);
    REQUIRE(run.status == 0);
    const std::vector<std::string> lines = lines_of(fuzzy::test::read_file(out));
    std::filesystem::remove(fll);
    std::filesystem::remove(in);
    std::filesystem::remove(out);

    const std::size_t input_count = engine.inputs().size();
    const std::size_t output_count = engine.outputs().size();
    // Header first: inputs then outputs, as fuzzylite writes them.
    REQUIRE(lines.size() == rows.size() + 1);
    REQUIRE(fields_of(lines[0]).size() == input_count + output_count);

    Comparison comparison;
    fuzzy::Workspace workspace = engine.make_workspace();
    std::vector<double> ours(output_count);
    for (std::size_t r = 0; r < rows.size(); ++r) {
        const std::vector<std::string> fields = fields_of(lines[r + 1]);
        REQUIRE(fields.size() == input_count + output_count);
        engine.evaluate(rows[r], ours, workspace);
        for (std::size_t o = 0; o < output_count; ++o) {
            const double theirs = std::stod(fields[input_count + o]);
            INFO("row " << r << ": " << lines[r + 1] << ", ours " << exact(ours[o]));
            // Both NaN (nothing fired, default NaN) counts as agreement.
            REQUIRE(std::isnan(theirs) == std::isnan(ours[o]));
            if (std::isnan(theirs)) continue;
            const double difference = std::abs(theirs - ours[o]);
            if (difference > comparison.max_difference) {
                comparison.max_difference = difference;
                comparison.worst = lines[r + 1];
                comparison.worst.append(" (ours ").append(exact(ours[o])).append(")");
            }
        }
        ++comparison.rows;
    }
    return comparison;
}

constexpr std::size_t kRandomRows = 2000;

}  // namespace

TEST_CASE("oracle: the Takagi-Sugeno collision-avoidance base agrees with fuzzylite",
          "[oracle][fll][sugeno]") {
    const fuzzy::Engine engine =
        fuzzy::load_engine(std::string(FUZZY_RULES_DIR) + "/collision_avoidance_paper.json");
    const std::vector<std::vector<double>> rows = sample_inputs(engine, kRandomRows, 20240611);
    const Comparison random = compare_with_fuzzylite(engine, rows, "collision");
    WARN("collision_avoidance_paper: " << random.rows << " rows, max |ours - fuzzylite| = "
                                       << random.max_difference << " at " << random.worst);
    CHECK(random.rows >= 1000);
    // A weighted average of table cells: only rounding, and fuzzylite's 12 printed decimals.
    CHECK(random.max_difference <= 1e-6);

    const Comparison near = compare_with_fuzzylite(engine, near_vertex_inputs(engine, rows), "collision_near");
    WARN("collision_avoidance_paper near vertices: " << near.rows << " rows, max |ours - fuzzylite| = "
                                                     << near.max_difference << " at " << near.worst);
    // fuzzylite's snapping changes a membership by up to 1e-6 / 0.3 (v_rel's narrowest
    // slope): a rule at weight ~3e-6 fires in one engine and not in the other, and its cell
    // (up to 90 deg away from the output) moves the weighted average by ~1e-4 per such rule;
    // measured 1.9e-4 here (3.3e-4 with other seeds). 1e-3 tolerates that and still fails
    // any real disagreement, which would show at ~1 deg.
    CHECK(near.max_difference <= 1e-3);
}

namespace {

/// The rule file with every integrating defuzzifier sampling `resolution` midpoints.
fuzzy::Engine sampled_copy(const std::filesystem::path& path, int resolution) {
    fuzzy::EngineDefinition definition =
        fuzzy::read_engine_definition(fuzzy::test::read_file(path), path.string());
    for (fuzzy::OutputVariable& output : definition.outputs) {
        if (!output.defuzzifier->is_weighted()) {
            output.defuzzifier = fuzzy::make_defuzzifier(output.defuzzifier->type_name(), resolution);
        }
    }
    return fuzzy::Engine(std::move(definition));
}

}  // namespace

TEST_CASE("oracle: the Mamdani track-keeping base agrees with fuzzylite", "[oracle][fll][mamdani]") {
    const std::filesystem::path path = std::string(FUZZY_RULES_DIR) + "/track_keeping.json";
    // The shipped file integrates exactly; fuzzylite only samples (our FLL writer gives it
    // kDefaultResolution = 1000 midpoints), so the two differ by fuzzylite's sampling error.
    const fuzzy::Engine shipped = fuzzy::load_engine(path);
    REQUIRE(shipped.outputs()[0].defuzzifier->resolution() == 0);
    const Comparison exact = compare_with_fuzzylite(shipped, sample_inputs(shipped, kRandomRows, 19970101), "track_exact");
    WARN("track_keeping (exact): max |ours - fuzzylite@1000| = " << exact.max_difference << " at " << exact.worst);
    // A midpoint sum of 1000 samples of these triangles is off by up to ~7e-7 (measured
    // 6.5e-7), inside fuzzylite's own 1e-6; a wrong clip or envelope would show at 1e-2.
    CHECK(exact.max_difference <= 1e-6);
    CHECK(exact.max_difference > 0.0);  // really the exact integral, not the same samples

    // Sampled at the same resolution, both must agree to rounding.
    const fuzzy::Engine engine = sampled_copy(path, fuzzy::kDefaultResolution);
    const std::vector<std::vector<double>> rows = sample_inputs(engine, kRandomRows, 19970101);
    const Comparison random = compare_with_fuzzylite(engine, rows, "track");
    WARN("track_keeping: " << random.rows << " rows, max |ours - fuzzylite| = "
                           << random.max_difference << " at " << random.worst);
    CHECK(random.rows >= 1000);
    // Both Centroids sum the same 1000 midpoint samples of the same memberships in the same
    // order, so away from the vertices only fuzzylite's 12 printed decimals (5e-13) separate
    // them; 1e-9 leaves room for a different summation order, not for a different sampling.
    CHECK(random.max_difference <= 1e-9);

    const Comparison near = compare_with_fuzzylite(engine, near_vertex_inputs(engine, rows), "track_near");
    WARN("track_keeping near vertices: " << near.rows << " rows, max |ours - fuzzylite| = "
                                         << near.max_difference << " at " << near.worst);
    // Within 1e-6 of a vertex fuzzylite's membership differs from ours by up to 1e-6 / 2.5
    // (the slope of d's terms), which clips the output sets and moves a centroid by less
    // than that: 1e-6 bounds it (measured 1.9e-7).
    CHECK(near.max_difference <= 1e-6);
}

#ifdef FUZZY_FUZZYLITE_EXAMPLES_DIR
TEST_CASE("oracle: fuzzylite's hybrid tipper example, from its own FLL and from ours",
          "[oracle][fll][hybrid]") {
    // data/tipper.json transcribes examples/hybrid/tipper.fll: a Mamdani and a Takagi-Sugeno
    // output, AlgebraicProduct/AlgebraicSum, "or", and rule weights. Evaluating fuzzylite's
    // own file checks our loader and engine independently of our FLL writer.
    const fuzzy::Engine engine = fuzzy::load_engine(std::string(FUZZY_TESTS_CLI_DIR) + "/data/tipper.json");
    const std::vector<std::vector<double>> rows = sample_inputs(engine, kRandomRows, 4242);
    const std::string original =
        fuzzy::test::read_file(std::string(FUZZY_FUZZYLITE_EXAMPLES_DIR) + "/hybrid/tipper.fll");
    const Comparison theirs = compare_with_fuzzylite(engine, rows, "tipper_original", original);
    const Comparison ours = compare_with_fuzzylite(engine, rows, "tipper_export");
    WARN("tipper: " << theirs.rows << " rows, max |ours - fuzzylite| = " << theirs.max_difference
                    << " (fuzzylite's FLL), " << ours.max_difference << " (our FLL) at "
                    << theirs.worst);
    CHECK(theirs.rows >= 1000);
    // Centroid 100 samples the same midpoints in both, rows exactly on a vertex agree, and
    // no row of this seed falls within fuzzylite's 1e-6 of one: rounding only.
    CHECK(theirs.max_difference <= 1e-9);
    CHECK(ours.max_difference <= 1e-9);
}
#endif
