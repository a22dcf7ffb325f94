// Fuzz target: arbitrary text as one rule, parsed against a fixed small engine's variables.
// fuzzy::Error is the expected outcome for bad text. A rule that parses must print back
// (to_string) as text that parses to the same canonical form.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "fuzzy/error.hpp"
#include "fuzzy/rule.hpp"
#include "fuzzy/term/constant.hpp"
#include "fuzzy/term/triangle.hpp"
#include "fuzzy/variable.hpp"

namespace {

std::vector<fuzzy::NamedTerm> three_terms(const char* a, const char* b, const char* c) {
    return {{a, std::make_shared<fuzzy::TriangleTerm>(0.0, 0.0, 0.5)},
            {b, std::make_shared<fuzzy::TriangleTerm>(0.0, 0.5, 1.0)},
            {c, std::make_shared<fuzzy::TriangleTerm>(0.5, 1.0, 1.0)}};
}

struct Variables {
    std::vector<fuzzy::InputVariable> inputs;
    std::vector<fuzzy::OutputVariable> outputs;
    Variables() {
        inputs.resize(2);
        inputs[0].name = "distance";
        inputs[0].terms = three_terms("near", "mid", "far");
        inputs[1].name = "bearing";
        inputs[1].terms = three_terms("left", "ahead", "right");
        outputs.resize(2);
        outputs[0].name = "turn";
        outputs[0].terms = three_terms("port", "none", "starboard");
        outputs[1].name = "speed";
        outputs[1].terms = {{"slow", std::make_shared<fuzzy::ConstantTerm>(0.1)},
                            {"fast", std::make_shared<fuzzy::ConstantTerm>(0.9)}};
    }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const Variables variables;
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const fuzzy::Rule rule = fuzzy::parse_rule(text, variables.inputs, variables.outputs);
        const std::string canonical = fuzzy::to_string(rule, variables.inputs, variables.outputs);
        try {
            const fuzzy::Rule again = fuzzy::parse_rule(canonical, variables.inputs, variables.outputs);
            const std::string twice = fuzzy::to_string(again, variables.inputs, variables.outputs);
            if (twice != canonical) {
                std::fprintf(stderr, "canonical form not stable:\n%s\n%s\n", canonical.c_str(), twice.c_str());
                std::abort();
            }
        } catch (const fuzzy::Error& error) {
            std::fprintf(stderr, "canonical form does not parse: %s\n%s\n", error.what(), canonical.c_str());
            std::abort();
        }
    } catch (const fuzzy::Error&) {
        // the documented failure mode
    }
    return 0;
}
