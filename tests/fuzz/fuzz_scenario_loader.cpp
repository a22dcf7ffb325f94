// Fuzz target: arbitrary bytes as a marine scenario file (marine::parse_scenario). A
// marine::ScenarioError (a fuzzy::Error) is the expected outcome for bad input; anything else
// is a bug. Rule files are only resolved by name, never loaded, so the target stays fast.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "marine/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        (void)marine::parse_scenario(text, "fuzz");
    } catch (const fuzzy::Error&) {
        // the documented failure mode
    }
    return 0;
}
