// Every engine on which a long differential run disagreed with fuzzylite (the minimised FLL
// files in long_run_disagreements/), replayed: the .fld beside each holds its input rows and
// fuzzylite 6.0's outputs for them (written by the fuzzylite tool at 17 decimals), and this
// library reading the FLL must give the same within 1e-9 (absolute or relative, whichever is
// larger), NaN exactly where fuzzylite gives NaN. When the tool is installed it is also run on
// the same files, so the stored values are checked to be fuzzylite's. Each .txt says what
// differed before the fix and why.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "fuzzy/engine.hpp"
#include "fuzzy/io/fll_reader.hpp"
#include "fuzzylite_tool.hpp"

namespace {

struct Replay {
    std::vector<std::vector<double>> inputs;    ///< per row, in the engine's input order
    std::vector<std::vector<double>> expected;  ///< per row, fuzzylite's outputs in output order
};

// The .fld as fuzzylite writes it: a header naming the inputs then the outputs, then rows.
Replay read_replay(const std::filesystem::path& path, std::size_t input_count, std::size_t output_count) {
    Replay replay;
    const std::vector<std::string> lines = fuzzy::test::lines_of(fuzzy::test::read_file(path));
    REQUIRE(!lines.empty());
    REQUIRE(fuzzy::test::fields_of(lines.front()).size() == input_count + output_count);
    for (std::size_t l = 1; l < lines.size(); ++l) {
        const std::vector<std::string> fields = fuzzy::test::fields_of(lines[l]);
        if (fields.empty()) continue;
        REQUIRE(fields.size() == input_count + output_count);
        std::vector<double> values;
        for (const std::string& field : fields) values.push_back(std::strtod(field.c_str(), nullptr));
        replay.inputs.emplace_back(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(input_count));
        replay.expected.emplace_back(values.begin() + static_cast<std::ptrdiff_t>(input_count), values.end());
    }
    REQUIRE(!replay.inputs.empty());
    return replay;
}

std::vector<std::filesystem::path> disagreement_files() {
    std::vector<std::filesystem::path> paths;
    for (const auto& entry : std::filesystem::directory_iterator(FUZZY_LONG_RUN_DISAGREEMENTS_DIR)) {
        if (entry.path().extension() == ".fll") paths.push_back(entry.path());
    }
    std::sort(paths.begin(), paths.end());
    return paths;
}

}  // namespace

TEST_CASE("the long differential run's disagreements agree with fuzzylite's stored outputs",
          "[semantics][differential][long_run]") {
    const std::vector<std::filesystem::path> files = disagreement_files();
    REQUIRE(files.size() >= 17);  // the 17 of long-20261218 (docs/reliability.md)
    for (const std::filesystem::path& fll : files) {
        INFO(fll.filename().string());
        const fuzzy::Engine engine = fuzzy::load_fll_from_string(fuzzy::test::read_file(fll), fll.string());
        CHECK(engine.semantics() == fuzzy::Semantics::fuzzylite);
        std::filesystem::path fld = fll;
        fld.replace_extension(".fld");
        const Replay replay = read_replay(fld, engine.inputs().size(), engine.outputs().size());
        fuzzy::Workspace workspace = engine.make_workspace();
        std::vector<double> ours(engine.outputs().size());
        for (std::size_t r = 0; r < replay.inputs.size(); ++r) {
            engine.evaluate(replay.inputs[r], ours, workspace);
            for (std::size_t o = 0; o < ours.size(); ++o) {
                INFO("row " << r << " output " << engine.outputs()[o].name << ": ours "
                            << fuzzy::test::exact_text(ours[o]) << ", fuzzylite "
                            << fuzzy::test::exact_text(replay.expected[r][o]));
                CHECK(fuzzy::test::agree(ours[o], replay.expected[r][o]));
            }
        }
    }
}

#ifdef FUZZY_FUZZYLITE_PATH
TEST_CASE("the stored outputs of the long run's disagreements are what the fuzzylite tool computes",
          "[semantics][differential][long_run][oracle]") {
    for (const std::filesystem::path& fll : disagreement_files()) {
        INFO(fll.filename().string());
        const std::string text = fuzzy::test::read_file(fll);
        const fuzzy::Engine engine = fuzzy::load_fll_from_string(text, fll.string());
        std::filesystem::path fld = fll;
        fld.replace_extension(".fld");
        const Replay replay = read_replay(fld, engine.inputs().size(), engine.outputs().size());
        const fuzzy::test::FuzzyliteRun theirs = fuzzy::test::run_fuzzylite(
            FUZZY_FUZZYLITE_PATH, text, replay.inputs, engine.outputs().size(), "long_run_replay", "fll", 60);
        INFO(theirs.error);
        REQUIRE(theirs.ok);
        for (std::size_t r = 0; r < replay.inputs.size(); ++r) {
            for (std::size_t o = 0; o < engine.outputs().size(); ++o) {
                INFO("row " << r << " output " << o);
                CHECK(fuzzy::test::agree(theirs.outputs[r][o], replay.expected[r][o]));
            }
        }
    }
}
#endif
