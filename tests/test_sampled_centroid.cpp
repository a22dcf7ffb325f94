// The sampled Centroid reads each output term's membership from a table built at compile
// time (engine/plan.cpp). Its results must be bitwise those of Centroid::defuzzify's plain
// loop over the aggregated set, on random engines and random inputs.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "fuzzy/defuzzifier/centroid.hpp"
#include "fuzzy/fuzzy_output.hpp"
#include "fuzzy/io/json_loader.hpp"

namespace {

struct RandomEngine {
    std::string json;
    std::vector<std::size_t> rule_output_term;  // rule i: "if x is T<i> then y is O<rule_output_term[i]>"
};

RandomEngine random_engine(std::mt19937& rng, int resolution) {
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    const int inputs = 2 + static_cast<int>(uni(rng) * 4);
    const int outputs = 2 + static_cast<int>(uni(rng) * 3);
    const double lo = -5.0 + 10.0 * uni(rng);
    const double hi = lo + 0.5 + 20.0 * uni(rng);
    auto triangle = [&](const std::string& name) {
        double p[3] = {lo + (hi - lo) * uni(rng), lo + (hi - lo) * uni(rng), lo + (hi - lo) * uni(rng)};
        std::sort(p, p + 3);
        p[2] += 0.01;  // never zero width
        std::ostringstream t;
        t.precision(17);
        t << R"({"name": ")" << name << R"(", "type": "Triangle", "parameters": [)" << p[0] << ", " << p[1]
          << ", " << p[2] << "]}";
        return t.str();
    };
    RandomEngine e;
    std::ostringstream j;
    j.precision(17);
    j << R"({"name": "random", "inputs": [{"name": "x", "range": [)" << lo << ", " << hi << R"(], "terms": [)";
    for (int i = 0; i < inputs; ++i) j << (i ? ", " : "") << triangle("T" + std::to_string(i));
    // An unused smooth term keeps x on the terms' own membership() (engine/fuzzification.cpp
    // interpolates piecewise-linear inputs, equal only within 1e-15), so the degrees fed to both
    // centroids are the same bits and the comparison below can be bitwise.
    j << R"(, {"name": "G", "type": "Gaussian", "parameters": [0, 1]})";
    j << R"(]}], "outputs": [{"name": "y", "range": [)" << lo << ", " << hi
      << R"(], "aggregation": "Maximum", "defuzzifier": {"type": "Centroid", "resolution": )" << resolution
      << R"(}, "terms": [)";
    for (int i = 0; i < outputs; ++i) j << (i ? ", " : "") << triangle("O" + std::to_string(i));
    j << R"(]}], "rule_blocks": [{"implication": "Minimum", "rules": [)";
    for (int i = 0; i < inputs; ++i) {
        const auto o = static_cast<std::size_t>(uni(rng) * outputs);
        e.rule_output_term.push_back(o);
        j << (i ? ", " : "") << "\"if x is T" << i << " then y is O" << o << "\"";
    }
    j << "]}]}";
    e.json = j.str();
    return e;
}

}  // namespace

TEST_CASE("the tabled sampled centroid equals the plain sampling loop bit for bit", "[engine][centroid][fast]") {
    std::mt19937 rng(424242);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    int compared = 0;
    for (int engine_index = 0; engine_index < 60; ++engine_index) {
        const int resolution = engine_index % 3 == 0 ? 1000 : 1 + static_cast<int>(uni(rng) * 300);
        const RandomEngine random = random_engine(rng, resolution);
        const fuzzy::Engine engine = fuzzy::load_engine_from_string(random.json);
        const fuzzy::InputVariable& x = engine.inputs()[0];
        const fuzzy::OutputVariable& y = engine.outputs()[0];
        const fuzzy::Centroid plain(resolution);
        for (int k = 0; k < 50; ++k) {
            const double value = x.range.min + (x.range.max - x.range.min) * (1.2 * uni(rng) - 0.1);
            // The aggregated set by hand: each output term at the highest degree implying it.
            std::vector<double> degree(y.terms.size(), 0.0);
            for (std::size_t r = 0; r < random.rule_output_term.size(); ++r) {
                const double mu = x.terms[r].shape->membership(value);
                degree[random.rule_output_term[r]] = std::max(degree[random.rule_output_term[r]], mu);
            }
            std::vector<fuzzy::ActivatedTerm> activated;
            for (std::size_t t = 0; t < y.terms.size(); ++t) {
                if (degree[t] > 0.0) {
                    activated.push_back({y.terms[t].shape.get(), degree[t], fuzzy::TNorm::minimum().function()});
                }
            }
            const std::vector<double> out = engine.evaluate(std::vector<double>{value});
            INFO(random.json << "\nx = " << value);
            if (activated.empty()) {
                CHECK(std::isnan(out[0]));
                continue;
            }
            const double expected = plain.defuzzify(
                fuzzy::FuzzyOutput{activated, fuzzy::SNorm::maximum()}, y.range.min, y.range.max);
            if (std::isnan(expected)) {
                CHECK(std::isnan(out[0]));
            } else {
                CHECK(out[0] == expected);  // bitwise, not approximately
                ++compared;
            }
        }
    }
    CHECK(compared > 1000);
}
