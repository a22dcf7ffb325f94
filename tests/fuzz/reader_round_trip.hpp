#pragma once
// The property every rule-file reader's fuzz target checks (fuzz_fll_reader, fuzz_fcl_reader,
// fuzz_fis_reader): a fuzzy::Error is the expected outcome for bad input; any other exception,
// a crash, a sanitizer report, a leak or a hang is a bug. An engine that loads must evaluate,
// and what the JSON writer and the format's own writer make of it must load again (an engine
// read from FLL with non-UTF-8 text once made the JSON writer throw).

#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/engine.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/io/json_loader.hpp"

namespace fuzzy_fuzz {

/// `load(text, source)` reads the format, `write(engine)` writes it (and may refuse with
/// fuzzy::Error what the format cannot express, as documented).
template <class Load, class Write>
int check_reader(std::string_view text, Load load, Write write) {
    try {
        const fuzzy::Engine engine = load(text, "fuzz");
        std::vector<double> inputs;
        for (const fuzzy::InputVariable& input : engine.inputs()) {
            inputs.push_back(input.range.min / 2 + input.range.max / 2);
        }
        (void)engine.evaluate(inputs);
        const std::string json = fuzzy::to_json(engine);
        try {
            (void)fuzzy::load_engine_from_string(json, "fuzz-json");
        } catch (const fuzzy::Error& error) {
            std::fprintf(stderr, "JSON round trip failed: %s\n--- written:\n%s\n", error.message().c_str(),
                         json.c_str());
            std::abort();
        }
        std::string written;
        try {
            written = write(engine);
        } catch (const fuzzy::Error&) {
            return 0;  // the writer refuses what the format cannot express
        }
        try {
            (void)load(written, "fuzz-roundtrip");
        } catch (const fuzzy::Error& error) {
            // What the writer produces, the reader must read back.
            std::fprintf(stderr, "round trip failed: %s\n--- written:\n%s\n", error.message().c_str(),
                         written.c_str());
            std::abort();
        }
    } catch (const fuzzy::Error&) {
        // the documented failure mode
    }
    return 0;
}

}  // namespace fuzzy_fuzz
