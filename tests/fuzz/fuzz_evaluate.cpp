// Fuzz target: Engine::evaluate() on arbitrary doubles. The first byte picks an engine (the
// project's rule files, or one of two built-in ones that between them use every term type,
// hedge, defuzzifier and defuzzifier option); the rest are raw IEEE-754 doubles, so NaN,
// infinities, denormals and huge values all occur.
// Property: no crash, no sanitizer report, and every output is its default or, when the output
// is locked or Mamdani (integrating over its range), within its range; the allocating
// overload and evaluate_batch() agree with the fast path exactly, and explain() up to rounding.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <span>
#include <string>
#include <vector>

#include "fuzzy/io/json_loader.hpp"

namespace {

// The first ten membership terms, Constant and Linear, every hedge and defuzzifier, locked and
// unlocked ranges, NaN and finite defaults, weights, and a mix of grid-able and general blocks.
constexpr const char* kZoo = R"({
  "name": "zoo",
  "inputs": [
    {"name": "x", "range": [-1, 1], "terms": [
      {"name": "tri", "type": "Triangle", "parameters": [-1, -0.5, 0]},
      {"name": "trap", "type": "Trapezoid", "parameters": [-0.8, -0.2, 0.2, 0.8], "height": 0.7},
      {"name": "rect", "type": "Rectangle", "parameters": [0.1, 0.3]},
      {"name": "rampup", "type": "Ramp", "parameters": [0, 1]},
      {"name": "rampdown", "type": "Ramp", "parameters": [0, -1]},
      {"name": "gauss", "type": "Gaussian", "parameters": [0.2, 0.1]},
      {"name": "gprod", "type": "GaussianProduct", "parameters": [-0.3, 0.1, 0.3, 0.2]},
      {"name": "bell", "type": "Bell", "parameters": [0, 0.25, 2]},
      {"name": "sig", "type": "Sigmoid", "parameters": [0.5, 20]},
      {"name": "disc", "type": "Discrete", "parameters": [-1, 0, 0, 1, 1, 0.2]}
    ]},
    {"name": "y", "range": [0, 10], "lock_range": true, "terms": [
      {"name": "lo", "type": "Ramp", "parameters": [5, 0]},
      {"name": "hi", "type": "Ramp", "parameters": [5, 10]}
    ]}
  ],
  "outputs": [
    {"name": "centroid", "range": [0, 1], "defuzzifier": "Centroid", "terms": [
      {"name": "a", "type": "Triangle", "parameters": [0, 0, 0.5]},
      {"name": "b", "type": "Gaussian", "parameters": [0.5, 0.2]},
      {"name": "c", "type": "Trapezoid", "parameters": [0.5, 0.8, 1, 1]}
    ]},
    {"name": "bisector", "range": [-5, 5], "default": 0, "lock_range": true, "aggregation": "AlgebraicSum",
     "defuzzifier": {"type": "Bisector", "resolution": 200}, "terms": [
      {"name": "a", "type": "Ramp", "parameters": [0, -5]},
      {"name": "b", "type": "Bell", "parameters": [0, 1, 3]},
      {"name": "c", "type": "Sigmoid", "parameters": [2, 4]}
    ]},
    {"name": "mom", "range": [0, 1], "default": 0.25, "defuzzifier": "MeanOfMaximum", "terms": [
      {"name": "a", "type": "Rectangle", "parameters": [0, 0.4]},
      {"name": "b", "type": "Discrete", "parameters": [0.2, 0, 0.6, 1, 1, 0]}
    ]},
    {"name": "som", "range": [0, 1], "defuzzifier": "SmallestOfMaximum", "terms": [
      {"name": "a", "type": "Triangle", "parameters": [0, 0.3, 0.6]},
      {"name": "b", "type": "Triangle", "parameters": [0.4, 0.7, 1]}
    ]},
    {"name": "lom", "range": [0, 1], "defuzzifier": {"type": "LargestOfMaximum", "resolution": 50}, "terms": [
      {"name": "a", "type": "Triangle", "parameters": [0, 0.3, 0.6]},
      {"name": "b", "type": "GaussianProduct", "parameters": [0.6, 0.1, 0.8, 0.1]}
    ]},
    {"name": "wavg", "range": [-10, 10], "defuzzifier": "WeightedAverage", "terms": [
      {"name": "k", "type": "Constant", "parameters": [3]},
      {"name": "lin", "type": "Linear", "parameters": [2, -0.5, 1]}
    ]},
    {"name": "wsum", "range": [-10, 10], "lock_range": true, "default": 1, "defuzzifier": "WeightedSum", "terms": [
      {"name": "k", "type": "Constant", "parameters": [-2]},
      {"name": "lin", "type": "Linear", "parameters": [1e3, 1e3, 0]}
    ]}
  ],
  "rule_blocks": [
    {"name": "grid", "conjunction": "AlgebraicProduct", "rules": [
      "if x is tri and y is lo then centroid is a and wavg is k",
      "if x is trap and y is hi then centroid is b and wavg is lin",
      "if x is rect and y is lo then centroid is c with 0.5",
      "if x is gauss and y is hi then wsum is k and som is a",
      "if x is gprod and y is lo then wsum is lin and lom is b"
    ]},
    {"name": "general", "conjunction": "Minimum", "disjunction": "AlgebraicSum", "implication": "AlgebraicProduct", "rules": [
      "if x is very bell or y is not hi then bisector is a and mom is a",
      "if (x is somewhat sig and y is extremely lo) or x is seldom disc then bisector is very c and mom is b",
      "if x is rampup then bisector is b and som is b and lom is a with 0.75",
      "if x is rampdown then centroid is not b and wsum is k"
    ]}
  ]
})";

// The other nine membership terms and Function (as a membership term, as a Takagi-Sugeno
// consequent of the inputs, and as one reading an earlier output), Tsukamoto outputs,
// lock_previous, a merging WeightedAverage, endpoint sampling, and cumulative consequent
// hedging (a hedged consequent followed by another). Together with kZoo: all 21 term types.
constexpr const char* kZoo2 = R"({
  "name": "zoo2",
  "consequent_hedging": "cumulative",
  "inputs": [
    {"name": "u", "range": [0, 1], "terms": [
      {"name": "z", "type": "ZShape", "parameters": [0.2, 0.6]},
      {"name": "s", "type": "SShape", "parameters": [0.4, 0.8], "height": 0.9},
      {"name": "pi", "type": "PiShape", "parameters": [0.1, 0.3, 0.5, 0.9]},
      {"name": "cc", "type": "Concave", "parameters": [0.5, 0.7]},
      {"name": "cos", "type": "Cosine", "parameters": [0.5, 0.6]},
      {"name": "sp", "type": "Spike", "parameters": [0.3, 0.4]},
      {"name": "bin", "type": "Binary", "parameters": [0.5, 1]},
      {"name": "sd", "type": "SigmoidDifference", "parameters": [0.25, 20, 30, 0.75]},
      {"name": "spr", "type": "SigmoidProduct", "parameters": [0.25, 20, -30, 0.75]},
      {"name": "fm", "type": "Function", "formula": "x * x"}
    ]},
    {"name": "v", "range": [-2, 2], "terms": [
      {"name": "neg", "type": "Concave", "parameters": [0, -1]},
      {"name": "pos", "type": "Binary", "parameters": [0, 1]}
    ]}
  ],
  "outputs": [
    {"name": "tsu", "range": [0, 1], "default": 0.5,
     "defuzzifier": {"type": "WeightedAverage", "mode": "Tsukamoto"}, "terms": [
      {"name": "up", "type": "SShape", "parameters": [0, 1]},
      {"name": "down", "type": "ZShape", "parameters": [0, 1]},
      {"name": "cv", "type": "Concave", "parameters": [0.6, 1]},
      {"name": "rp", "type": "Ramp", "parameters": [1, 0]},
      {"name": "sg", "type": "Sigmoid", "parameters": [0.5, -8]}
    ]},
    {"name": "tsum", "range": [-1, 1], "lock_range": true,
     "defuzzifier": {"type": "WeightedSum", "mode": "Tsukamoto"}, "terms": [
      {"name": "up", "type": "Concave", "parameters": [0, 1]}
    ]},
    {"name": "ts", "range": [-5, 5], "defuzzifier": {"type": "WeightedAverage", "merge": "Maximum"}, "terms": [
      {"name": "f", "type": "Function", "formula": "u * v - 1"},
      {"name": "k", "type": "Constant", "parameters": [2]},
      {"name": "k2", "type": "Constant", "parameters": [2]}
    ]},
    {"name": "chained", "range": [-10, 10], "lock_previous": true, "default": 0,
     "defuzzifier": {"type": "WeightedSum", "merge": "AlgebraicSum"}, "terms": [
      {"name": "g", "type": "Function", "formula": "ts + tsu"}
    ]},
    {"name": "mam", "range": [0, 1], "lock_previous": true,
     "defuzzifier": {"type": "Centroid", "resolution": 64, "sampling": "endpoints"}, "terms": [
      {"name": "a", "type": "Cosine", "parameters": [0.3, 0.5]},
      {"name": "b", "type": "PiShape", "parameters": [0.4, 0.6, 0.7, 1]},
      {"name": "c", "type": "SigmoidProduct", "parameters": [0.5, 10, -10, 0.9]}
    ]},
    {"name": "bis", "range": [0, 1], "aggregation": "BoundedSum",
     "defuzzifier": {"type": "Bisector", "resolution": 33, "sampling": "endpoints"}, "terms": [
      {"name": "a", "type": "Spike", "parameters": [0.5, 0.5]},
      {"name": "b", "type": "SigmoidDifference", "parameters": [0.2, 15, 15, 0.8]}
    ]}
  ],
  "rule_blocks": [
    {"name": "sugeno", "conjunction": "AlgebraicProduct", "disjunction": "Maximum", "rules": [
      "if u is z and v is neg then tsu is up and ts is f and tsum is up",
      "if u is s or v is pos then tsu is down and ts is k",
      "if u is pi then tsu is cv and ts is k2 with 0.5",
      "if u is very cc and v is not neg then tsu is rp and chained is g",
      "if u is somewhat cos then tsu is sg and chained is g"
    ]},
    {"name": "mamdani", "conjunction": "Minimum", "disjunction": "Maximum", "implication": "Minimum", "rules": [
      "if u is sp then mam is very a and bis is b",
      "if u is bin and v is pos then mam is extremely b and bis is seldom a and mam is c",
      "if (u is sd or u is spr) and v is any then bis is a",
      "if u is fm then mam is somewhat c"
    ]}
  ]
})";

struct Engines {
    std::vector<fuzzy::Engine> engines;
    Engines() {
        engines.push_back(fuzzy::load_engine_from_string(kZoo, "zoo"));
        engines.push_back(fuzzy::load_engine_from_string(kZoo2, "zoo2"));
        for (const char* name : {"track_keeping.json", "collision_avoidance.json", "collision_avoidance_paper.json"}) {
            engines.push_back(fuzzy::load_engine(std::string(FUZZY_RULES_DIR) + "/" + name));
        }
    }
};

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

[[noreturn]] void fail(const fuzzy::Engine& engine, std::size_t o, double value, const char* why) {
    std::fprintf(stderr, "engine %s output %s = %.17g: %s\n", engine.name().c_str(),
                 engine.outputs()[o].name.c_str(), value, why);
    std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const Engines all;
    if (size == 0) return 0;
    const fuzzy::Engine& engine = all.engines[data[0] % all.engines.size()];
    ++data;
    --size;

    std::vector<double> inputs(engine.inputs().size(), 0.0);
    for (std::size_t i = 0; i < inputs.size() && (i + 1) * sizeof(double) <= size; ++i) {
        std::memcpy(&inputs[i], data + i * sizeof(double), sizeof(double));
    }
    fuzzy::Workspace workspace = engine.make_workspace();
    std::vector<double> outputs(engine.outputs().size(), 0.0);
    engine.evaluate(inputs, outputs, workspace);

    bool any_nan_input = false;
    for (const double value : inputs) any_nan_input = any_nan_input || std::isnan(value);
    for (std::size_t o = 0; o < outputs.size(); ++o) {
        const fuzzy::OutputVariable& output = engine.outputs()[o];
        const double value = outputs[o];
        if (same(value, output.default_value)) continue;
        if (any_nan_input) fail(engine, o, value, "a NaN input must give the default");
        if (std::isnan(value)) fail(engine, o, value, "NaN although the default is not NaN");
        const bool bounded = output.lock_range || !output.defuzzifier->is_weighted();
        // Integrating defuzzifiers may land a rounding error outside the range.
        const double slack = 1e-9 * (output.range.max - output.range.min);
        if (bounded && !(value >= output.range.min - slack && value <= output.range.max + slack)) {
            fail(engine, o, value, "outside the output range");
        }
    }

    // The same inputs again in the same workspace give the same outputs: lock_previous keeps
    // the previous value only when no rule fires, and then that value was the default already.
    std::vector<double> twice(outputs.size(), 0.0);
    engine.evaluate(inputs, twice, workspace);
    for (std::size_t o = 0; o < outputs.size(); ++o) {
        if (!same(twice[o], outputs[o])) fail(engine, o, twice[o], "a second evaluation in the same workspace differs");
    }

    // The convenience overload and explain() go the same way as the fast path.
    const std::vector<double> again = engine.evaluate(inputs);
    const fuzzy::Explanation explanation = engine.explain(inputs);
    for (std::size_t o = 0; o < outputs.size(); ++o) {
        if (!same(again[o], outputs[o])) fail(engine, o, again[o], "evaluate(span) differs from evaluate(span, span, ws)");
        // explain() walks the rules in order while evaluate() may take the grid path, so a
        // Takagi-Sugeno sum can differ in its last bits; anything more is a bug.
        const double e = explanation.outputs[o];
        const double tolerance = 1e-12 * std::max(1.0, std::abs(outputs[o]));
        if (!same(e, outputs[o]) && !(std::abs(e - outputs[o]) <= tolerance)) {
            fail(engine, o, e, "explain() differs from evaluate()");
        }
    }

    // evaluate_batch() over 19 rows made of the same bytes (a vector path takes whole vectors
    // of them, the rest go row by row) equals evaluate() row after row, bit for bit.
    const std::size_t width = inputs.size();
    const std::size_t doubles = size / sizeof(double);
    if (width > 0 && doubles > 0) {
        constexpr std::size_t kRows = 19;
        std::vector<double> rows(kRows * width);
        for (std::size_t k = 0; k < rows.size(); ++k) {
            std::memcpy(&rows[k], data + (k % doubles) * sizeof(double), sizeof(double));
        }
        std::vector<double> batch(kRows * outputs.size());
        engine.evaluate_batch(rows, batch, 1);
        fuzzy::Workspace in_order = engine.make_workspace();
        std::vector<double> one(outputs.size());
        for (std::size_t r = 0; r < kRows; ++r) {
            engine.evaluate(std::span<const double>(rows).subspan(r * width, width), one, in_order);
            for (std::size_t o = 0; o < outputs.size(); ++o) {
                if (!same(batch[r * outputs.size() + o], one[o])) {
                    fail(engine, o, batch[r * outputs.size() + o], "evaluate_batch() differs from evaluate()");
                }
            }
        }
    }
    return 0;
}
