#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <hwy/targets.h>

#include "fuzzy/engine.hpp"
#include "fuzzy/io/json_loader.hpp"
#include "support/random_mamdani.hpp"

// evaluate_batch() runs a sole Sugeno grid (the 210-rule MVFF base) several rows per vector
// instruction (src/engine/batch_simd.cpp, Highway's runtime dispatch). It must give, bit for
// bit, what evaluate() gives row by row: on the 210-rule base (AVX-512: the cube layout), and
// on random grids that take the other layouts (gathered cells for unequal weights or terms
// whose overlapping neighbours are not adjacent in the list, gathered piece tables beyond 16
// pieces, 1 to 6 levels, more than four inputs, inputs with and without lock_range).

namespace {

const std::string kRules = FUZZY_RULES_DIR;

bool same_bits(double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0 || (std::isnan(a) && std::isnan(b));
}

// Rows over and beyond every input's range, at exact breakpoints, infinities and NaN.
std::vector<double> random_rows(const fuzzy::Engine& engine, std::size_t rows, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    const std::size_t width = engine.inputs().size();
    std::vector<double> values(rows * width);
    for (std::size_t r = 0; r < rows; ++r) {
        for (std::size_t i = 0; i < width; ++i) {
            const fuzzy::Range range = engine.inputs()[i].range;
            const double span = range.max - range.min;
            double x = std::uniform_real_distribution<double>(range.min - 0.1 * span, range.max + 0.1 * span)(rng);
            switch (rng() % 64) {
                case 7: x = range.min; break;
                case 8: x = range.max; break;
                case 0: x = std::numeric_limits<double>::quiet_NaN(); break;
                case 1: x = std::numeric_limits<double>::infinity(); break;
                case 2: x = -std::numeric_limits<double>::infinity(); break;
                case 3: case 4: case 5: case 6: {  // a term's vertex (a breakpoint), or next to it
                    const auto& terms = engine.inputs()[i].terms;
                    const auto vertices = terms[rng() % terms.size()].shape->vertices();
                    if (!vertices.empty()) x = vertices[rng() % vertices.size()].x;
                    if (rng() % 2) x = std::nextafter(x, rng() % 2 ? 1e300 : -1e300);
                    break;
                }
                default: break;
            }
            values[r * width + i] = x;
        }
    }
    return values;
}

void check_batch_bitwise(const fuzzy::Engine& engine, std::size_t rows, std::uint64_t seed = 1616) {
    const std::vector<double> inputs = random_rows(engine, rows, seed);
    const std::size_t in = engine.inputs().size();
    const std::size_t out = engine.outputs().size();
    std::vector<double> batch(rows * out);
    engine.evaluate_batch(inputs, batch, 1);
    fuzzy::Workspace workspace = engine.make_workspace();
    std::vector<double> one(out);
    std::size_t different = 0;
    for (std::size_t r = 0; r < rows; ++r) {
        engine.evaluate(std::span(inputs).subspan(r * in, in), one, workspace);
        for (std::size_t o = 0; o < out; ++o) {
            if (!same_bits(one[o], batch[r * out + o]) && different < 5) {  // show the first few
                std::ostringstream message;
                message.precision(17);
                message << "row " << r << ": " << one[o] << " vs " << batch[r * out + o] << ", inputs";
                for (std::size_t i = 0; i < in; ++i) message << " " << inputs[r * in + i];
                WARN(message.str());
            }
            different += same_bits(one[o], batch[r * out + o]) ? 0 : 1;
        }
    }
    INFO(engine.name());
    CHECK(different == 0);
    // Odd row counts (a tail shorter than a vector) and two threads.
    for (const std::size_t count : {std::size_t{1}, std::size_t{3}, std::size_t{13}}) {
        std::vector<double> small(count * out);
        engine.evaluate_batch(std::span(inputs).first(count * in), small, 2);
        for (std::size_t r = 0; r < count; ++r) {
            engine.evaluate(std::span(inputs).subspan(r * in, in), one, workspace);
            for (std::size_t o = 0; o < out; ++o) CHECK(same_bits(one[o], small[r * out + o]));
        }
    }
}

// A random sole Sugeno grid over `levels` inputs: each a Ruspini partition of 2 to 9 terms
// (ramps at both ends, triangles between, at random knots), listed in order or shuffled (then
// the two terms that overlap on a piece are not neighbours in the list); a rule for every
// cell or most, of weight 1 or some of 0.5, with one of six constants.
std::string random_grid(std::mt19937_64& rng, std::size_t levels, bool shuffled, bool sparse, bool weighted) {
    std::vector<std::size_t> term_counts;
    std::string inputs;
    for (std::size_t i = 0; i < levels; ++i) {
        const std::size_t count = 2 + rng() % 8;
        term_counts.push_back(count);
        const double lo = std::uniform_real_distribution<double>(-100, 0)(rng);
        const double hi = lo + std::uniform_real_distribution<double>(1, 200)(rng);
        std::vector<std::string> terms = fuzzy_test::ruspini_terms(rng, count, lo, hi);
        if (shuffled) std::shuffle(terms.begin(), terms.end(), rng);
        std::string list;
        for (const std::string& term : terms) list += (list.empty() ? "" : ", ") + term;
        const double span = hi - lo;
        inputs += std::string(i ? ", " : "") + R"({"name": "x)" + std::to_string(i) + R"(", "range": [)" +
                  fuzzy_test::number_text(lo - (rng() % 2 ? 0.0 : 0.05 * span)) + ", " + fuzzy_test::number_text(hi) + R"(], "lock_range": )" +
                  (rng() % 2 ? "true" : "false") + R"(, "terms": [)" + list + "]}";
    }
    std::string constants;
    for (int c = 0; c < 6; ++c) {
        constants += std::string(c ? ", " : "") + R"({"name": "c)" + std::to_string(c) +
                     R"(", "type": "Constant", "parameters": [)" +
                     fuzzy_test::number_text(std::uniform_real_distribution<double>(-90, 90)(rng)) + "]}";
    }
    std::size_t cells = 1;
    for (const std::size_t count : term_counts) cells *= count;
    std::string rules;
    for (std::size_t cell = 0; cell < cells; ++cell) {
        if (sparse && rng() % 5 == 0) continue;
        std::string rule = "if ";
        std::size_t rest = cell;
        for (std::size_t i = 0; i < levels; ++i) {
            rule += (i ? " and x" : "x") + std::to_string(i) + " is t" + std::to_string(rest % term_counts[i]);
            rest /= term_counts[i];
        }
        rule += " then y is c" + std::to_string(rng() % 6) + (weighted && rng() % 3 == 0 ? " with 0.5" : "");
        rules += (rules.empty() ? "\"" : ", \"") + rule + "\"";
    }
    return R"({"name": "grid_)" + std::to_string(levels) + (shuffled ? "_shuffled" : "") + (sparse ? "_sparse" : "") +
           (weighted ? "_weighted" : "") + R"(", "inputs": [)" + inputs +
           R"(], "outputs": [{"name": "y", "range": [-90, 90], "default": 0.25, "defuzzifier": "WeightedAverage", "terms": [)" +
           constants + R"(]}], "rule_blocks": [{"conjunction": "Minimum", "rules": [)" + rules + "]}]}";
}

void check_random_grids(int count, std::size_t rows) {
    std::mt19937_64 rng(160016);
    for (int k = 0; k < count; ++k) {
        // Every layout: 4 levels, in order, full and of weight 1 takes the cube layout.
        const std::size_t levels = k < 16 ? 4 : 1 + rng() % 6;
        const bool shuffled = k % 4 == 1;
        const bool sparse = k % 4 == 2;
        const bool weighted = k % 4 == 3;
        const std::string json = random_grid(rng, levels, shuffled, sparse, weighted);
        check_batch_bitwise(fuzzy::load_engine_from_string(json, "random grid"), rows, 1616 + k);
    }
}

// Random piecewise-linear Mamdani engines (tests/support/random_mamdani.hpp): most take the
// vector path; those with hedges or product implication, or whose terms overlap more than
// the envelope takes, run row by row, and must equal evaluate() all the same.
void check_random_mamdani(int count, std::size_t rows) {
    std::mt19937_64 rng(20261219);
    int vector = 0;
    int plain = 0;
    for (int k = 0; k < count; ++k) {
        fuzzy_test::RandomMamdaniOptions options;
        options.hedges = k % 8 == 5;
        options.product = k % 8 == 6;
        const std::string json = fuzzy_test::random_mamdani(rng, options);
        const fuzzy::Engine engine = fuzzy::load_engine_from_string(json, "random");
        const bool vectorized = engine.batch_path().starts_with("vector, piecewise-linear Mamdani");
        vector += vectorized ? 1 : 0;
        if (!options.hedges && !options.product) {
            ++plain;
        } else if (options.product || json.find(" very ") != std::string::npos) {
            INFO(json);
            CHECK_FALSE(vectorized);  // what the vector code does not serve stays off it
        }
        check_batch_bitwise(engine, rows, 2026 + static_cast<std::uint64_t>(k));
    }
    // The family reaches the vector code: not a test that passes by never taking it.
    CHECK(vector >= plain / 2);
}

}  // namespace

TEST_CASE("SIMD batch of random piecewise-linear Mamdani engines equals evaluate() bitwise", "[batch][simd]") {
    check_random_mamdani(96, 10'000);
}

TEST_CASE("SIMD batch of the 210-rule Sugeno grid equals evaluate() bitwise on 10^6 rows", "[batch][simd]") {
    check_batch_bitwise(fuzzy::load_engine(kRules + "/collision_avoidance.json"), 1'000'000);
    check_batch_bitwise(fuzzy::load_engine(kRules + "/collision_avoidance_paper.json"), 100'000);
}

TEST_CASE("SIMD batch of random Sugeno grids equals evaluate() bitwise", "[batch][simd]") {
    check_random_grids(48, 20'000);
}

TEST_CASE("SIMD batch equals evaluate() bitwise on every instruction set this CPU runs", "[batch][simd]") {
    // The dispatch picks the best target; each other one (AVX2, SSE4, ... : other layouts,
    // other table lookups) is forced in turn through Highway's test hook.
    for (const std::int64_t target : hwy::SupportedAndGeneratedTargets()) {
        hwy::SetSupportedTargetsForTest(target);
        INFO(hwy::TargetName(target));
        check_batch_bitwise(fuzzy::load_engine(kRules + "/collision_avoidance.json"), 100'000);
        check_random_grids(16, 5'000);
        check_batch_bitwise(fuzzy::load_engine(kRules + "/track_keeping.json"), 100'000);
        check_random_mamdani(24, 2'000);
    }
    hwy::SetSupportedTargetsForTest(0);  // back to what the CPU supports
}

TEST_CASE("SIMD batch of the 3-rule piecewise-linear Mamdani base equals evaluate() bitwise on 10^6 rows", "[batch][simd]") {
    const fuzzy::Engine engine = fuzzy::load_engine(kRules + "/track_keeping.json");
    CHECK(engine.batch_path().starts_with("vector, piecewise-linear Mamdani"));
    check_batch_bitwise(engine, 1'000'000);
}
