// Fuzz target: arbitrary bytes as a rule file. A fuzzy::Error is the expected outcome for bad
// input; any other exception, a crash, a sanitizer report, a leak or a hang is a bug.
// A file that loads must also survive a round trip through to_json() and one evaluation.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/error.hpp"
#include "fuzzy/io/json_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const fuzzy::Engine engine = fuzzy::load_engine_from_string(text, "fuzz");
        std::vector<double> inputs;
        for (const fuzzy::InputVariable& input : engine.inputs()) {
            inputs.push_back(input.range.min / 2 + input.range.max / 2);
        }
        (void)engine.evaluate(inputs);
        const std::string written = fuzzy::to_json(engine);
        try {
            (void)fuzzy::load_engine_from_string(written, "fuzz-roundtrip");
        } catch (const fuzzy::Error& error) {
            // What the writer produces, the loader must read back.
            std::fprintf(stderr, "round trip failed: %s\n--- written:\n%s\n", error.what(), written.c_str());
            std::abort();
        }
    } catch (const fuzzy::Error&) {
        // the documented failure mode
    }
    return 0;
}
