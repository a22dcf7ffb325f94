// Hostile inputs (docs/reliability.md): every file of tests/hostile/ listed in expected.tsv must
// fail with its documented message (or load, where that is the documented outcome) within a
// time bound; large inputs are generated here; and the inputs the fuzzers found stay fixed.
// The marine scenario files of the same manifest are checked in tests/marine.

#include <catch2/catch.hpp>

#include <algorithm>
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

#include <unistd.h>
#ifdef FUZZY_CLI_PATH
#include <sys/wait.h>
#endif

#include "fuzzy/engine_definition.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/io/fld_reader.hpp"
#include "fuzzy/io/fll_reader.hpp"
#include "fuzzy/io/json_loader.hpp"
#include "fuzzy/rule.hpp"

#include "support/hostile_manifest.hpp"

// The large inputs: 100 MB, but 25 MB under AddressSanitizer, whose shadow memory and quarantine
// would take a few GB for several such tests running in parallel on a CI machine.
#ifdef FUZZY_TEST_ASAN
constexpr std::size_t kLargeBytes = 25'000'000;
#else
constexpr std::size_t kLargeBytes = 100'000'000;
#endif

namespace {

// Generous: the suite also runs under ASan + UBSan in a Debug build. A true hang is stopped by
// ctest's --timeout; this bound catches inputs that are merely far too slow.
constexpr double kFileSeconds = 10.0;
constexpr double kLargeSeconds = 120.0;

using fuzzy_test::kHostileDir;
using fuzzy_test::manifest;
using fuzzy_test::peak_rss_mb;
using fuzzy_test::seconds_since;
using Case = fuzzy_test::HostileCase;

std::string read_file(const std::filesystem::path& path) { return fuzzy_test::read_bytes(path); }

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

// Like load_message, for FLL text. The whole message (Error::message(), not what()), so
// that a NUL byte quoted in it is checked too.
std::string load_fll_message(const std::string& fll, const std::string& name) {
    try {
        const fuzzy::Engine engine = fuzzy::load_fll_from_string(fll, name);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const double inf = std::numeric_limits<double>::infinity();
        for (const double value : {0.0, nan, inf, -inf, 5e-324, -1e308}) {
            (void)engine.evaluate(std::vector<double>(engine.inputs().size(), value));
        }
        return "";
    } catch (const fuzzy::Error& error) {
        return error.message();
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
#ifndef FUZZY_TEST_ASAN
    // Every file is a few KB: a reader whose memory grows far past that on one of them is
    // blowing up on it (not checked under AddressSanitizer, whose shadow memory dominates).
    CHECK(peak_rss_mb() < fuzzy_test::kManifestPeakRssMb);
#endif
}

TEST_CASE("every hostile FLL file gives its documented outcome in bounded time", "[hostile][fll]") {
    const std::vector<Case> cases = manifest("fll");
    REQUIRE(cases.size() >= 20);
    for (const Case& c : cases) {
        INFO(c.file << " (" << c.kind << "): expected '" << c.expected << "'");
        const std::string fll = read_file(kHostileDir / c.file);
        const auto start = std::chrono::steady_clock::now();
        const std::string message = load_fll_message(fll, c.file);
        CHECK(seconds_since(start) < kFileSeconds);
        if (c.kind == "fll-loads") {
            CHECK(message.empty());
        } else {
            INFO("got '" << message << "'");
            CHECK(message.find(c.expected) != std::string::npos);
            CHECK(message.rfind(c.file + ":", 0) == 0);
        }
    }
#ifndef FUZZY_TEST_ASAN
    // Every file is a few KB: a reader whose memory grows far past that on one of them is
    // blowing up on it (not checked under AddressSanitizer, whose shadow memory dominates).
    CHECK(peak_rss_mb() < fuzzy_test::kManifestPeakRssMb);
#endif
}

TEST_CASE("the hostile corpus: every file is listed with its outcome, and every listed file exists",
          "[hostile]") {
    std::vector<std::string> listed;
    for (const std::string kind : {"engine", "scenario", "fld", "fll", "fis", "fcl"}) {
        for (const Case& c : manifest(kind)) {
            CHECK(std::filesystem::is_regular_file(kHostileDir / c.file));
            CHECK_FALSE(c.expected.empty());
            listed.push_back(c.file);
        }
    }
    std::vector<std::string> present;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(kHostileDir)) {
        if (!entry.is_regular_file() || entry.path().filename() == "expected.tsv") continue;
        present.push_back(std::filesystem::relative(entry.path(), kHostileDir).generic_string());
    }
    std::sort(listed.begin(), listed.end());
    std::sort(present.begin(), present.end());
    CHECK(std::adjacent_find(listed.begin(), listed.end()) == listed.end());  // no file twice
    CHECK(listed == present);
    // docs/reliability.md quotes this count.
    CHECK(present.size() == 206);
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
#ifndef FUZZY_TEST_ASAN
    // Each table ran in a `fuzzy eval` process of its own (through the shell).
    CHECK(fuzzy_test::peak_children_rss_mb() < fuzzy_test::kManifestPeakRssMb);
#endif
#else
    WARN("FUZZY_CLI_PATH is not defined for this test binary; the FLD cases are not run");
#endif
}


namespace {

// A Takagi-Sugeno table over four inputs of `terms` Triangles each, `rows` two of them and
// `columns` the other two; cell (r, c) is the constant (r * c) % 7.
std::string table_engine(int terms) {
    std::string term_list;
    for (int t = 0; t < terms; ++t) {
        term_list += std::string(t ? "," : "") + R"({"name": "t)" + std::to_string(t) +
                     R"(", "type": "Triangle", "parameters": [)" + std::to_string(t - 1) + "," +
                     std::to_string(t) + "," + std::to_string(t + 1) + "]}";
    }
    std::string json = R"({"name": "table", "inputs": [)";
    for (const char* name : {"a", "b", "c", "d"}) {
        json += std::string(name[0] == 'a' ? "" : ",") + R"({"name": ")" + name + R"(", "range": [0, )" +
                std::to_string(terms) + R"(], "terms": [)" + term_list + "]}";
    }
    json += R"(], "outputs": [{"name": "y", "range": [0, 10], "defuzzifier": "WeightedAverage",
               "terms": [{"name": "k", "type": "Constant", "parameters": [1]}]}],
               "rule_blocks": [{"table": {"rows": ["a", "b"], "columns": ["c", "d"], "output": "y", "cells": [)";
    for (int r = 0; r < terms * terms; ++r) {
        json += r ? ",[" : "[";
        for (int c = 0; c < terms * terms; ++c) json += (c ? "," : "") + std::to_string((r * c) % 7);
        json += "]";
    }
    return json + "]}}]}";
}

}  // namespace

TEST_CASE("a table of a million cells is refused before its cells are read", "[hostile][io][large]") {
    // Loading 1024 x 1024 cells took about 45 s and 1.4 GB in a Debug build before the limit;
    // now the sizes of the axes decide, before any cell becomes a rule.
    const std::string json = table_engine(32);
    const auto start = std::chrono::steady_clock::now();
    CHECK_THAT(load_message(json, "million"),
               Catch::StartsWith("million:/rule_blocks/0/table: a table of 1024 x 1024 = 1048576 cells "
                                 "(a x b = 32 x 32; c x d = 32 x 32) exceeds the limit of 100000 rules"));
    WARN("refused a " << json.size() / 1000000.0 << " MB table in " << seconds_since(start) << " s");
}

TEST_CASE("a table just under the rule limit loads and evaluates", "[hostile][io][large]") {
    // 17^4 = 83521 cells, the largest four-input square table under kMaxRules.
    constexpr int kTerms = 17;
    constexpr std::size_t kCells = std::size_t{kTerms} * kTerms * kTerms * kTerms;
    static_assert(kCells <= fuzzy::kMaxRules);
    const std::string json = table_engine(kTerms);
    const auto start = std::chrono::steady_clock::now();
    const fuzzy::Engine engine = fuzzy::load_engine_from_string(json, "table");
    WARN(engine.rule_count() << "-cell table (" << json.size() / 1000000.0 << " MB): loaded in "
                             << seconds_since(start) << " s, peak RSS " << peak_rss_mb() << " MB");
    CHECK(engine.rule_count() == kCells);
    // Rule (a, b, c, d) = (1, 2, 3, 4) sits in row 1 * kTerms + 2, column 3 * kTerms + 4.
    const std::vector<double> outputs = engine.evaluate(std::vector<double>{1, 2, 3, 4});
    CHECK(outputs[0] == Approx(((1 * kTerms + 2) * (3 * kTerms + 4)) % 7));
}

TEST_CASE("more rules than the limit are refused before any is parsed", "[hostile][io][large]") {
    // Two blocks of plain rules, 100001 in all: only the total is over the limit.
    fuzzy::EngineDefinition definition = fuzzy::read_engine_definition(engine_with_rule("if x is lo then y is small"));
    definition.rule_blocks.push_back(definition.rule_blocks.front());
    definition.rule_blocks[0].rules.assign(fuzzy::kMaxRules / 2 + 1, "if x is lo then y is small");
    definition.rule_blocks[0].rule_locations.clear();
    definition.rule_blocks[1].rules.assign(fuzzy::kMaxRules / 2, "if x is lo then y is small");
    definition.rule_blocks[1].rule_locations.clear();
    try {
        const fuzzy::Engine engine(definition);
        FAIL("an engine of " << fuzzy::kMaxRules + 1 << " rules was built");
    } catch (const fuzzy::Error& error) {
        CHECK(error.location() == "/rule_blocks");
        CHECK(error.detail() == "an engine holds at most 100000 rules, this one has 100001");
    }
    // At the limit it builds.
    definition.rule_blocks[0].rules.pop_back();
    CHECK(fuzzy::Engine(definition).rule_count() == fuzzy::kMaxRules);
}

TEST_CASE("a 100 MB rule file on disk loads, or fails, in bounded time and memory", "[hostile][io][large]") {
    constexpr std::size_t kBytes = kLargeBytes;
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("fuzzy_hostile_100mb_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::filesystem::path path = dir / "large.json";
    const auto write = [&](const std::string& text) {
        std::ofstream file(path, std::ios::binary | std::ios::trunc);
        file << text;
        REQUIRE(file);
    };
    SECTION("valid: a 100 MB description") {
        write(engine_with_description(kBytes));
        const auto start = std::chrono::steady_clock::now();
        const fuzzy::Engine engine = fuzzy::load_engine(path);
        CHECK(engine.description().size() == kBytes);
        CHECK(engine.evaluate(std::vector<double>{0.5}).size() == 1);
        WARN("100 MB rule file loaded in " << seconds_since(start) << " s, peak RSS " << peak_rss_mb() << " MB");
    }
    SECTION("truncated: the error names the file and the last line") {
        write(engine_with_description(kBytes).substr(0, kBytes + 100));
        try {
            (void)fuzzy::load_engine(path);
            FAIL("a truncated file loaded");
        } catch (const fuzzy::Error& error) {
            CHECK(error.source() == path.string());
            CHECK_THAT(error.message(), Catch::Contains(":2:") && Catch::Contains("invalid JSON: syntax error"));
        }
    }
#ifndef FUZZY_TEST_ASAN
    // The file is read once and parsed once: a few times its size, never more. (Not under
    // AddressSanitizer, whose shadow memory and quarantine change the figure.)
    CHECK(peak_rss_mb() < 1000.0);
#endif
    std::filesystem::remove_all(dir);
}

TEST_CASE("a 100 MB FLD table fails at its last line, with no output", "[hostile][io][large]") {
    const fuzzy::Engine engine = fuzzy::load_engine(std::string(FUZZY_RULES_DIR) + "/track_keeping.json");
    std::string text = "d\n";
    text.reserve(kLargeBytes + 10);
    while (text.size() < kLargeBytes) text += "0.5\n";
    const std::size_t rows = (text.size() - 2) / 4;  // the header is 2 bytes, each row 4
    text += "abc\n";
    const auto start = std::chrono::steady_clock::now();
    try {
        (void)fuzzy::read_fld(engine, text, "large.fld");
        FAIL("a table with a bad last row was read");
    } catch (const fuzzy::Error& error) {
        CHECK(error.location() == std::to_string(rows + 2));  // the header is line 1
        CHECK(error.detail() == "malformed data row: 'abc' is not a number (column 1)");
    }
    WARN("100 MB FLD table (" << rows << " rows) refused in " << seconds_since(start) << " s, peak RSS "
                              << peak_rss_mb() << " MB");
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
