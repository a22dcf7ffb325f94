// Fuzz target: arbitrary bytes as an MATLAB/Octave FIS file (fuzzy::load_fis_from_string, what `fuzzy eval
// x.fis` and `fuzzy convert` read). A fuzzy::Error is the expected outcome for bad input; any
// other exception, a crash, a sanitizer report, a leak or a hang is a bug. An engine that
// loads must evaluate, and what the FIS and JSON writers make of it must load again.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/error.hpp"
#include "fuzzy/io/fis_reader.hpp"
#include "fuzzy/io/fis_writer.hpp"
#include "fuzzy/io/json_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const fuzzy::Engine engine = fuzzy::load_fis_from_string(text, "fuzz");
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
            written = fuzzy::to_fis(engine);
        } catch (const fuzzy::Error&) {
            return 0;  // the writer refuses what FIS cannot express (documented)
        }
        try {
            (void)fuzzy::load_fis_from_string(written, "fuzz-roundtrip");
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
