// The differential fuzzer: random FLL engines over fuzzylite 6's whole catalogue
// (fll_generator.hpp), each evaluated on many rows by the fuzzylite tool in one process and by
// this library reading the same file (fuzzylite semantics), compared row by row: within 1e-9
// absolute or relative, whichever is larger, and NaN exactly where fuzzylite gives NaN.
//
//   fuzzy_fuzzylite_differential --seed S [--engines N] [--first F] [--rows R] [--engine K] [--out DIR]
//                                [--semantics own]  (the library's own: shows what it catches)
//
// Engine k of seed S is generated from (S, k) alone, so `--seed S --engine K` replays one
// engine. A disagreement is minimised (rules, blocks and rows dropped while it persists) and
// written to DIR as disagreement_<seed>_<k>.fll and .fld (the rows with fuzzylite's outputs, as
// long_run_disagreements/ keeps them), with a .txt saying what differed.

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "fll_generator.hpp"
#include "fuzzy/engine.hpp"
#include "fuzzy/io/fll_reader.hpp"

namespace {

using fuzzy::test::GeneratedEngine;

struct Options {
    std::string seed = "1";
    std::size_t engines = 500;
    std::size_t rows = 200;
    std::optional<std::size_t> only;
    std::size_t first = 0;  ///< engines first .. first + engines - 1 (to split a long run)
    std::string out = ".";
    std::string fuzzylite = "fuzzylite";
    /// "own" evaluates the engines with the library's own semantics instead: a check that the
    /// fuzzer sees the differences it exists to catch (most engines then disagree).
    fuzzy::Semantics semantics = fuzzy::Semantics::fuzzylite;
};

std::uint64_t fnv1a(const std::string& text, std::uint64_t k) {
    std::uint64_t h = 1469598103934665603ULL;
    for (const char c : text + "#" + std::to_string(k)) {
        h ^= static_cast<unsigned char>(c);
        h *= 1099511628211ULL;
    }
    return h;
}

struct Outcome {
    bool loaded = true;         ///< our FLL reader accepted the file
    bool fuzzylite_ok = true;   ///< the fuzzylite tool ran
    std::string message;        ///< what differed first
    std::size_t row = 0;        ///< the first row that differed
    bool differs = false;
    std::vector<std::vector<double>> theirs;  ///< fuzzylite's outputs per row, when it ran
};

Outcome compare(const GeneratedEngine& generated, const std::vector<std::vector<double>>& rows, const Options& options) {
    Outcome outcome;
    const std::string fll = generated.fll();
    std::optional<fuzzy::Engine> engine;
    try {
        engine.emplace(fuzzy::load_fll_from_string(fll, "generated.fll"));
        if (options.semantics != engine->semantics()) engine.emplace(engine->with_semantics(options.semantics));
    } catch (const std::exception& error) {
        outcome.loaded = false;
        outcome.differs = true;
        outcome.message = std::string("our FLL reader refused it: ") + error.what();
        return outcome;
    }
    const std::size_t outputs = generated.outputs.size();
    const fuzzy::test::FuzzyliteRun theirs =
        fuzzy::test::run_fuzzylite(options.fuzzylite, fll, rows, outputs, "differential", "fll", 60);
    if (!theirs.ok) {
        outcome.fuzzylite_ok = false;
        outcome.differs = true;
        outcome.message = "fuzzylite failed: " + theirs.error;
        return outcome;
    }
    outcome.theirs = theirs.outputs;
    fuzzy::Workspace workspace = engine->make_workspace();
    std::vector<double> ours(outputs);
    for (std::size_t r = 0; r < rows.size(); ++r) {
        engine->evaluate(rows[r], ours, workspace);
        for (std::size_t o = 0; o < outputs; ++o) {
            if (fuzzy::test::agree(ours[o], theirs.outputs[r][o])) continue;
            outcome.differs = true;
            outcome.row = r;
            outcome.message = "row " + std::to_string(r) + " output " + generated.outputs[o].name + ": ours " +
                              fuzzy::test::exact_text(ours[o]) + ", fuzzylite " +
                              fuzzy::test::exact_text(theirs.outputs[r][o]);
            return outcome;
        }
    }
    return outcome;
}

// Drops rules, blocks and rows while the engine still disagrees the same way (ours refusing it,
// fuzzylite failing, or a value differing).
void minimise(GeneratedEngine& engine, std::vector<std::vector<double>>& rows, Outcome& outcome, const Options& options) {
    const auto same_kind = [&](const Outcome& o) {
        return o.differs && o.loaded == outcome.loaded && o.fuzzylite_ok == outcome.fuzzylite_ok;
    };
    // Rows: the failing one alone if it fails alone (no lock-previous history needed), else
    // the rows up to it.
    if (outcome.loaded && outcome.fuzzylite_ok) {
        std::vector<std::vector<double>> single{rows[outcome.row]};
        const Outcome alone = compare(engine, single, options);
        if (same_kind(alone)) {
            rows = single;
            outcome = alone;
        } else {
            rows.resize(outcome.row + 1);
        }
    }
    for (bool changed = true; changed;) {
        changed = false;
        for (std::size_t b = 0; b < engine.blocks.size() && engine.blocks.size() > 1; ++b) {
            GeneratedEngine trial = engine;
            trial.blocks.erase(trial.blocks.begin() + static_cast<std::ptrdiff_t>(b));
            const Outcome o = compare(trial, rows, options);
            if (same_kind(o)) {
                engine = trial;
                outcome = o;
                changed = true;
                break;
            }
        }
        for (std::size_t b = 0; b < engine.blocks.size() && !changed; ++b) {
            for (std::size_t r = 0; r < engine.blocks[b].rules.size() && engine.blocks[b].rules.size() > 1; ++r) {
                GeneratedEngine trial = engine;
                trial.blocks[b].rules.erase(trial.blocks[b].rules.begin() + static_cast<std::ptrdiff_t>(r));
                const Outcome o = compare(trial, rows, options);
                if (same_kind(o)) {
                    engine = trial;
                    outcome = o;
                    changed = true;
                    break;
                }
            }
        }
    }
}

void write_disagreement(const GeneratedEngine& engine, const std::vector<std::vector<double>>& rows,
                        const Outcome& outcome, const Options& options, std::size_t k) {
    std::filesystem::create_directories(options.out);
    const std::string stem = options.out + "/disagreement_" + options.seed + "_" + std::to_string(k);
    fuzzy::test::write_file(stem + ".fll", engine.fll());
    // As fuzzylite writes an FLD: a header naming the inputs and outputs, then each row's
    // inputs (exact) and fuzzylite's outputs, which test_long_run_disagreements.cpp replays.
    // Without fuzzylite's outputs (it failed, or our reader refused the file), inputs only.
    const bool with_outputs = outcome.theirs.size() >= rows.size();
    std::string table;
    for (const auto& v : engine.inputs) table.append(table.empty() ? "" : " ").append(v.name);
    if (with_outputs) {
        for (const auto& v : engine.outputs) table.append(" ").append(v.name);
    }
    table += '\n';
    for (std::size_t r = 0; r < rows.size(); ++r) {
        const auto& row = rows[r];
        for (std::size_t i = 0; i < row.size(); ++i) table.append(i ? " " : "").append(fuzzy::test::exact_text(row[i]));
        if (with_outputs) {
            for (const double value : outcome.theirs[r]) table.append(" ").append(fuzzy::test::exact_text(value));
        }
        table += '\n';
    }
    fuzzy::test::write_file(stem + ".fld", table);
    fuzzy::test::write_file(stem + ".txt", outcome.message + "\nreplay: fuzzy_fuzzylite_differential --seed " +
                                               options.seed + " --engine " + std::to_string(k) + "\n");
    std::cout << "  minimised: " << stem << ".fll (" << rows.size() << " rows): " << outcome.message << "\n";
}

int usage() {
    std::cerr << "usage: fuzzy_fuzzylite_differential [--seed S] [--engines N] [--first F] [--rows R] [--engine K] "
                 "[--out DIR] [--fuzzylite PATH] [--semantics own|fuzzylite]\n";
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    Options options;
    if (const char* seed = std::getenv("FUZZY_DIFFERENTIAL_SEED"); seed != nullptr && *seed != '\0') options.seed = seed;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (i + 1 >= argc) return usage();
        const std::string value = argv[++i];
        if (arg == "--seed") options.seed = value;
        else if (arg == "--engines") options.engines = std::stoul(value);
        else if (arg == "--rows") options.rows = std::stoul(value);
        else if (arg == "--engine") options.only = std::stoul(value);
        else if (arg == "--first") options.first = std::stoul(value);
        else if (arg == "--out") options.out = value;
        else if (arg == "--fuzzylite") options.fuzzylite = value;
        else if (arg == "--semantics" && fuzzy::find_semantics(value)) options.semantics = *fuzzy::find_semantics(value);
        else return usage();
    }
    std::cout << "fuzzylite differential: seed " << options.seed << ", " << options.engines << " engines x "
              << options.rows << " rows\nreplay one engine: fuzzy_fuzzylite_differential --seed " << options.seed
              << " --rows " << options.rows << " --engine K\n"
              << std::flush;
    const auto start = std::chrono::steady_clock::now();
    std::size_t tested = 0, rows_compared = 0, disagreements = 0;
    const std::size_t first = options.only.value_or(options.first);
    const std::size_t last = options.only ? first + 1 : first + options.engines;
    for (std::size_t k = first; k < last; ++k) {
        fuzzy::test::FllGenerator generator(fnv1a(options.seed, k));
        GeneratedEngine engine = generator.engine();
        std::vector<std::vector<double>> rows = generator.rows(engine, options.rows);
        Outcome outcome = compare(engine, rows, options);
        ++tested;
        rows_compared += rows.size();
        if (tested % 500 == 0) {  // a long run that is stopped still says how far it got
            std::cout << "... engines " << first << ".." << k << " done, disagreements " << disagreements << "\n"
                      << std::flush;
        }
        if (!outcome.differs) continue;
        ++disagreements;
        std::cout << "engine " << k << ": " << outcome.message << "\n";
        minimise(engine, rows, outcome, options);
        write_disagreement(engine, rows, outcome, options, k);
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "engines " << tested << ", rows " << rows_compared << ", disagreements " << disagreements
              << ", " << seconds << " s\n";
    return disagreements == 0 ? 0 : 1;
}
