// Fuzz target: arbitrary bytes as an FLD table of inputs (fuzzy::read_fld, what `fuzzy eval
// ENGINE --data FILE` reads) for a fixed engine with inputs x, y and outputs z, w. Property:
// only fuzzy::Error escapes; a table that reads has whole rows of the engine's width, and
// every row evaluates.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <string_view>
#include <vector>

#include "fuzzy/error.hpp"
#include "fuzzy/io/fld_reader.hpp"
#include "fuzzy/io/json_loader.hpp"

namespace {

constexpr const char* kEngine = R"({
  "name": "fld",
  "inputs": [
    {"name": "x", "range": [0, 1], "terms": [{"name": "lo", "type": "Ramp", "parameters": [1, 0]},
                                            {"name": "hi", "type": "Ramp", "parameters": [0, 1]}]},
    {"name": "y", "range": [-5, 5], "lock_range": true,
     "terms": [{"name": "lo", "type": "Ramp", "parameters": [5, -5]}]}
  ],
  "outputs": [
    {"name": "z", "range": [0, 1], "defuzzifier": "Centroid",
     "terms": [{"name": "small", "type": "Triangle", "parameters": [0, 0, 1]}]},
    {"name": "w", "range": [-1, 1], "defuzzifier": "WeightedAverage",
     "terms": [{"name": "k", "type": "Constant", "parameters": [0.5]}]}
  ],
  "rule_blocks": [{"rules": ["if x is lo and y is lo then z is small and w is k",
                             "if x is hi then w is k"]}]
})";

const fuzzy::Engine& engine() {
    static const fuzzy::Engine instance = fuzzy::load_engine_from_string(kEngine, "fld-engine");
    return instance;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const fuzzy::FldTable table = fuzzy::read_fld(engine(), text, "fuzz");
        if (table.width != engine().inputs().size() || table.values.size() % table.width != 0) {
            std::fprintf(stderr, "table of %zu values is not whole rows of %zu\n", table.values.size(),
                         table.width);
            std::abort();
        }
        fuzzy::Workspace workspace = engine().make_workspace();
        std::vector<double> outputs(engine().outputs().size());
        for (std::size_t r = 0; r < table.rows(); ++r) engine().evaluate(table.row(r), outputs, workspace);
    } catch (const fuzzy::Error&) {
        // the documented failure mode
    }
    return 0;
}
