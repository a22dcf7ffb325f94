// fuzzylite's 18 example engines (FLL) and their FIS and FCL twins, each read by this library
// in fuzzylite's dialect and evaluated by the fuzzylite tool on the same file, on the same
// rows: seeded random ones and ones at every term parameter +- 1e-7, 5e-7 and 2e-6 (inside
// and outside fuzzylite's 1e-6 comparisons). Agreement within 1e-9 (absolute or relative,
// whichever is larger), NaN only where fuzzylite gives NaN. Not the rounded .fld tables:
// fuzzylite itself, at 17 decimals.

#include <catch2/catch.hpp>

#include <filesystem>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "fuzzy/engine.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/io/fcl_reader.hpp"
#include "fuzzy/io/fis_reader.hpp"
#include "fuzzy/io/fll_reader.hpp"
#include "fuzzylite_tool.hpp"

namespace {

std::vector<std::filesystem::path> example_engines() {
    std::vector<std::filesystem::path> paths;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(FUZZY_FUZZYLITE_EXAMPLES_DIR)) {
        const std::filesystem::path& path = entry.path();
        // examples/original/ holds fuzzylite 5's versions of some of the same engines.
        if (path.extension() == ".fll" && path.string().find("/original/") == std::string::npos) paths.push_back(path);
    }
    std::sort(paths.begin(), paths.end());
    return paths;
}

std::vector<std::vector<double>> rows_for(const fuzzy::Engine& engine, unsigned seed) {
    std::mt19937_64 random(seed);
    std::vector<std::vector<double>> rows;
    for (int r = 0; r < 300; ++r) {
        std::vector<double> row;
        for (const fuzzy::InputVariable& input : engine.inputs()) {
            row.push_back(std::uniform_real_distribution<double>(input.range.min, input.range.max)(random));
        }
        rows.push_back(row);
    }
    const std::size_t base = rows.size();
    for (std::size_t i = 0; i < engine.inputs().size(); ++i) {
        for (const fuzzy::NamedTerm& term : engine.inputs()[i].terms) {
            for (const double parameter : term.shape->parameters()) {
                for (const double offset : {0.0, 1e-7, -1e-7, 5e-7, -5e-7, 2e-6, -2e-6}) {
                    std::vector<double> row = rows[rows.size() % base];
                    row[i] = parameter + offset;
                    rows.push_back(row);
                }
            }
        }
    }
    return rows;
}

fuzzy::Engine load_as(const std::filesystem::path& path, const std::string& format) {
    const std::string text = fuzzy::test::read_file(path);
    if (format == "fis") {
        fuzzy::FisOptions options{fuzzy::kFuzzyliteDefaultResolution, fuzzy::Sampling::midpoints};
        options.fuzzylite_dialect = true;
        return fuzzy::load_fis_from_string(text, path.string(), options);
    }
    if (format == "fcl") return fuzzy::load_fcl_from_string(text, path.string());
    return fuzzy::load_fll_from_string(text, path.string());
}

}  // namespace

TEST_CASE("fuzzylite's examples agree with the fuzzylite tool within 1e-9, in FLL, FIS and FCL",
          "[semantics][oracle][examples]") {
    const std::vector<std::filesystem::path> engines = example_engines();
    REQUIRE(engines.size() == 18);
    std::size_t compared = 0;
    std::vector<std::string> refused, differing;
    for (const std::filesystem::path& fll : engines) {
        for (const std::string format : {"fll", "fis", "fcl"}) {
            std::filesystem::path path = fll;
            path.replace_extension("." + format);
            if (!std::filesystem::exists(path)) continue;
            INFO(path.string());
            const std::string relative = std::filesystem::relative(path, FUZZY_FUZZYLITE_EXAMPLES_DIR).string();
            std::optional<fuzzy::Engine> loaded;
            try {
                loaded.emplace(load_as(path, format));
            } catch (const fuzzy::Error& error) {
                refused.push_back(relative);
                WARN(relative << " refused: " << error.what());
                continue;
            }
            const fuzzy::Engine& engine = *loaded;
            CHECK(engine.semantics() == fuzzy::Semantics::fuzzylite);
            const std::vector<std::vector<double>> rows = rows_for(engine, 20261218);
            const std::size_t outputs = engine.outputs().size();
            const fuzzy::test::FuzzyliteRun theirs = fuzzy::test::run_fuzzylite(
                FUZZY_FUZZYLITE_PATH, fuzzy::test::read_file(path), rows, outputs, fll.stem().string(), format);
            INFO(theirs.error);
            REQUIRE(theirs.ok);
            fuzzy::Workspace workspace = engine.make_workspace();
            std::vector<double> ours(outputs);
            std::size_t disagreements = 0;
            std::string first;
            for (std::size_t r = 0; r < rows.size(); ++r) {
                engine.evaluate(rows[r], ours, workspace);
                for (std::size_t o = 0; o < outputs; ++o) {
                    if (fuzzy::test::agree(ours[o], theirs.outputs[r][o])) continue;
                    if (disagreements++ == 0) {
                        first = "row " + std::to_string(r) + " output " + std::to_string(o) + ": ours " +
                                fuzzy::test::exact_text(ours[o]) + ", fuzzylite " +
                                fuzzy::test::exact_text(theirs.outputs[r][o]);
                    }
                }
            }
            if (disagreements != 0) {
                differing.push_back(relative);
                WARN(relative << ": " << disagreements << " disagreements, first " << first);
            }
            ++compared;
        }
    }
    // Every file agrees, the FIS twins read as fuzzylite's importer reads them: the hybrid ones'
    // Sugeno outputs take the file's DefuzzMethod (Centroid over flat Constant sets, not their
    // FLL twins' weighted average), and the rules that fuzzylite's FIS export of a chained
    // engine writes without antecedents are dropped, as fuzzylite drops them (docs/formats.md).
    CHECK(differing.empty());
    CHECK(refused.empty());
    CHECK(compared == 18 + 18 + 18);
}
