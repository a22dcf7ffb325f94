// Hostile inputs (docs/reliability.md): every file of tests/hostile/ listed in expected.tsv must
// fail with its documented message (or load, where that is the documented outcome) within a
// time bound; large inputs are generated here; and the inputs the fuzzers found stay fixed.
// The marine scenario files of the same manifest are checked in tests/marine.

#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#ifdef FUZZY_CLI_PATH
#include <sys/wait.h>
#include <unistd.h>
#endif

#include "fuzzy/error.hpp"
#include "fuzzy/io/json_loader.hpp"
#include "fuzzy/rule.hpp"

namespace {

const std::filesystem::path kHostileDir = std::filesystem::path(FUZZY_TESTS_DIR) / "hostile";

// Generous: the suite also runs under ASan + UBSan in a Debug build. A true hang is stopped by
// ctest's --timeout; this bound catches inputs that are merely far too slow.
constexpr double kFileSeconds = 10.0;
constexpr double kLargeSeconds = 120.0;

struct Case {
    std::string file;
    std::string kind;
    std::string expected;
};

// "\xHH" in the manifest stands for one byte, so that invalid UTF-8 can be written down.
std::string unescape(const std::string& text) {
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '\\' && i + 3 < text.size() && text[i + 1] == 'x') {
            out += static_cast<char>(std::stoi(text.substr(i + 2, 2), nullptr, 16));
            i += 3;
        } else {
            out += text[i];
        }
    }
    return out;
}

std::vector<Case> manifest(const std::string& kind_prefix) {
    std::ifstream file(kHostileDir / "expected.tsv");
    REQUIRE(file);
    std::vector<Case> cases;
    std::string line;
    while (std::getline(file, line)) {
        if (line.empty() || line[0] == '#') continue;
        const auto tab1 = line.find('\t');
        const auto tab2 = line.find('\t', tab1 + 1);
        REQUIRE(tab2 != std::string::npos);
        Case c{line.substr(0, tab1), line.substr(tab1 + 1, tab2 - tab1 - 1), unescape(line.substr(tab2 + 1))};
        if (c.kind.rfind(kind_prefix, 0) == 0) cases.push_back(std::move(c));
    }
    return cases;
}

std::string read_file(const std::filesystem::path& path) {
    std::ifstream file(path, std::ios::binary);
    std::ostringstream text;
    text << file.rdbuf();
    return text.str();
}

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Loads `json`; returns the error message, or "" when it loads (then also evaluates it on
// hostile doubles: every output must be its default or a number, never a crash).
std::string load_message(const std::string& json, const std::string& name) {
    try {
        const fuzzy::Engine engine = fuzzy::load_engine_from_string(json, name);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const double inf = std::numeric_limits<double>::infinity();
        for (const double value : {0.0, -0.0, nan, inf, -inf, 5e-324, 1e308, -1e308}) {
            const std::vector<double> inputs(engine.inputs().size(), value);
            const std::vector<double> outputs = engine.evaluate(inputs);
            for (std::size_t o = 0; o < outputs.size(); ++o) {
                const double fallback = engine.outputs()[o].default_value;
                CHECK((std::isnan(outputs[o]) ? std::isnan(fallback) : true));
            }
        }
        return "";
    } catch (const fuzzy::Error& error) {
        return error.what();
    }
}

// Text of a small valid engine whose description is `description_bytes` long.
std::string engine_with_description(std::size_t description_bytes) {
    return R"({"name": "large", "description": ")" + std::string(description_bytes, 'x') + R"(",
      "inputs": [{"name": "x", "range": [0, 1], "terms": [{"name": "lo", "type": "Ramp", "parameters": [1, 0]}]}],
      "outputs": [{"name": "y", "range": [0, 1], "defuzzifier": "Centroid",
                   "terms": [{"name": "small", "type": "Triangle", "parameters": [0, 0, 1]}]}],
      "rule_blocks": [{"rules": ["if x is lo then y is small"]}]})";
}

// A small engine whose one rule is `rule`.
std::string engine_with_rule(const std::string& rule) {
    return R"({"inputs": [{"name": "x", "range": [0, 1], "terms": [{"name": "lo", "type": "Ramp", "parameters": [1, 0]}]}],
      "outputs": [{"name": "y", "range": [0, 1], "defuzzifier": "Centroid",
                   "terms": [{"name": "small", "type": "Triangle", "parameters": [0, 0, 1]}]}],
      "rule_blocks": [{"rules": [")" + rule + R"("]}]})";
}

std::string repeat(const std::string& text, std::size_t times) {
    std::string out;
    out.reserve(text.size() * times);
    for (std::size_t i = 0; i < times; ++i) out += text;
    return out;
}

}  // namespace

TEST_CASE("every hostile rule file gives its documented outcome in bounded time", "[hostile][io]") {
    const std::vector<Case> cases = manifest("engine");
    REQUIRE(cases.size() >= 60);
    for (const Case& c : cases) {
        INFO(c.file << " (" << c.kind << "): expected '" << c.expected << "'");
        const std::string json = read_file(kHostileDir / c.file);
        const auto start = std::chrono::steady_clock::now();
        const std::string message = load_message(json, c.file);
        CHECK(seconds_since(start) < kFileSeconds);
        if (c.kind == "engine-loads") {
            CHECK(message.empty());
        } else {
            INFO("got '" << message << "'");
            CHECK(message.find(c.expected) != std::string::npos);
            // Errors name the file first, as "file:location: detail" or "file: detail".
            CHECK(message.rfind(c.file + ":", 0) == 0);
        }
    }
}

TEST_CASE("every hostile FLD table gives its documented outcome", "[hostile][cli]") {
#ifdef FUZZY_CLI_PATH
    const std::vector<Case> cases = manifest("fld");
    const std::filesystem::path tmp = std::filesystem::temp_directory_path();
    for (const Case& c : cases) {
        INFO(c.file << " (" << c.kind << "): expected '" << c.expected << "'");
        const std::string out = (tmp / ("hostile_fld_out_" + std::to_string(::getpid()))).string();
        const std::string err = out + ".err";
        const std::string command = std::string("'") + FUZZY_CLI_PATH + "' eval '" + FUZZY_RULES_DIR +
                                    "/track_keeping.json' --data '" + (kHostileDir / c.file).string() +
                                    "' >'" + out + "' 2>'" + err + "'";
        const auto start = std::chrono::steady_clock::now();
        const int raw = std::system(command.c_str());
        CHECK(seconds_since(start) < kFileSeconds);
        const int status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
        const std::string stdout_text = read_file(out);
        const std::string stderr_text = read_file(err);
        INFO("status " << status << ", stdout '" << stdout_text << "', stderr '" << stderr_text << "'");
        if (c.kind == "fld-ok") {
            CHECK(status == 0);
            CHECK(stdout_text.find(c.expected) != std::string::npos);
        } else {
            CHECK(status == 2);
            CHECK(stderr_text.find(c.expected) != std::string::npos);
        }
        std::filesystem::remove(out);
        std::filesystem::remove(err);
    }
#else
    WARN("FUZZY_CLI_PATH is not defined for this test binary; the FLD cases are not run");
#endif
}

#if defined(__SANITIZE_ADDRESS__)
#define FUZZY_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FUZZY_TEST_ASAN 1
#endif
#endif

TEST_CASE("a table of a million cells loads in bounded time", "[hostile][io][large]") {
    // 1024 x 1024 cells over four inputs of 32 terms, Takagi-Sugeno constants 0..6. Loading
    // costs about 1.4 KB and, in a Debug build, 45 us per cell (docs/reliability.md); under
    // AddressSanitizer, which multiplies both, the table is 512 x 512 so that the sanitizer job
    // stays within the memory of a CI machine.
#ifdef FUZZY_TEST_ASAN
    constexpr int kTerms = 16;
#else
    constexpr int kTerms = 32;
#endif
    std::string terms;
    for (int t = 0; t < kTerms; ++t) {
        terms += std::string(t ? "," : "") + R"({"name": "t)" + std::to_string(t) +
                 R"(", "type": "Triangle", "parameters": [)" + std::to_string(t - 1) + "," +
                 std::to_string(t) + "," + std::to_string(t + 1) + "]}";
    }
    std::string json = R"({"name": "million", "inputs": [)";
    for (const char* name : {"a", "b", "c", "d"}) {
        json += std::string(name[0] == 'a' ? "" : ",") + R"({"name": ")" + name + R"(", "range": [0, )" +
                std::to_string(kTerms) + R"(], "terms": [)" + terms + "]}";
    }
    json += R"(], "outputs": [{"name": "y", "range": [0, 10], "defuzzifier": "WeightedAverage",
               "terms": [{"name": "k", "type": "Constant", "parameters": [1]}]}],
               "rule_blocks": [{"table": {"rows": ["a", "b"], "columns": ["c", "d"], "output": "y", "cells": [)";
    for (int r = 0; r < kTerms * kTerms; ++r) {
        json += r ? ",[" : "[";
        for (int c = 0; c < kTerms * kTerms; ++c) {
            json += (c ? "," : "") + std::to_string((r * c) % 7);
        }
        json += "]";
    }
    json += "]}}]}";

    const auto start = std::chrono::steady_clock::now();
    const fuzzy::Engine engine = fuzzy::load_engine_from_string(json, "million");
    const double load_seconds = seconds_since(start);
    WARN(engine.rule_count() << "-cell table (" << json.size() / 1000000.0 << " MB): loaded in "
                             << load_seconds << " s");
    CHECK(load_seconds < kLargeSeconds);
    CHECK(engine.rule_count() == std::size_t{kTerms * kTerms} * (kTerms * kTerms));
    // Rule (a, b, c, d) = (1, 2, 3, 4) sits in row 1 * kTerms + 2, column 3 * kTerms + 4.
    const std::vector<double> outputs = engine.evaluate(std::vector<double>{1, 2, 3, 4});
    CHECK(outputs[0] == Approx(((1 * kTerms + 2) * (3 * kTerms + 4)) % 7));
}

TEST_CASE("a 20 MB rule file loads, or fails, in bounded time", "[hostile][io][large]") {
    constexpr std::size_t kBytes = 20'000'000;
    SECTION("valid, with a 20 MB description") {
        const std::string json = engine_with_description(kBytes);
        const auto start = std::chrono::steady_clock::now();
        CHECK(load_message(json, "large").empty());
        CHECK(seconds_since(start) < kLargeSeconds);
    }
    SECTION("truncated at the end: the error points at the last line") {
        const std::string json = engine_with_description(kBytes).substr(0, kBytes + 100);
        const auto start = std::chrono::steady_clock::now();
        CHECK_THAT(load_message(json, "large"), Catch::Contains("large:2:") &&
                                                    Catch::Contains("invalid JSON: syntax error"));
        CHECK(seconds_since(start) < kLargeSeconds);
    }
    SECTION("20 MB of opening brackets") {
        const auto start = std::chrono::steady_clock::now();
        CHECK_THAT(load_message(std::string(kBytes, '['), "large"),
                   Catch::Contains("large:1:201: nesting deeper than 200 levels"));
        CHECK(seconds_since(start) < kLargeSeconds);
    }
    SECTION("20 MB of bytes that are not JSON") {
        std::string junk(kBytes, '\0');
        for (std::size_t i = 0; i < junk.size(); ++i) junk[i] = static_cast<char>((i * 2654435761u) >> 24);
        const auto start = std::chrono::steady_clock::now();
        // A syntax error or the nesting bound, whichever the bytes hit first.
        CHECK_THAT(load_message(junk, "large"), Catch::StartsWith("large:"));
        CHECK(seconds_since(start) < kLargeSeconds);
    }
}

// Regression: a rule nested 200000 parentheses deep overflowed the stack of the recursive
// descent parser (found by fuzz_rule_parser; AddressSanitizer: stack-overflow).
TEST_CASE("deeply parenthesised rules fail with a message, not a stack overflow", "[hostile][rule]") {
    const std::string deep = "if " + std::string(200000, '(') + "x is lo" + std::string(200000, ')') +
                             " then y is small";
    CHECK_THAT(load_message(engine_with_rule(deep), "deep"),
               Catch::Contains("column 68: expected at most 64 nested parentheses, found '('"));
    // At the limit it still parses.
    const std::string ok = "if " + std::string(64, '(') + "x is lo" + std::string(64, ')') + " then y is small";
    CHECK(load_message(engine_with_rule(ok), "ok").empty());
}

// Regression: "if x is lo and x is lo and ... (200000 times)" built a tree 200000 levels deep
// whose recursive printing, compiling and destruction overflowed the stack (found by
// fuzz_rule_parser; AddressSanitizer: stack-overflow in fuzzy::to_string).
TEST_CASE("rules with huge and/or chains fail with a message, not a stack overflow", "[hostile][rule]") {
    for (const std::string op : {" and ", " or "}) {
        INFO("operator '" << op << "'");
        const std::string chain = "if x is lo" + repeat(op + "x is lo", 200000) + " then y is small";
        CHECK_THAT(load_message(engine_with_rule(chain), "chain"),
                   Catch::Contains("expected at most 1024 propositions in an antecedent"));
        const std::string ok = "if x is lo" + repeat(op + "x is lo", 1023) + " then y is small";
        CHECK(load_message(engine_with_rule(ok), "ok").empty());
    }
}
