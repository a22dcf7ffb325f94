// Hostile inputs in the text formats of the other tools (docs/reliability.md): every FIS and FCL
// file of tests/hostile/ listed in expected.tsv gives its documented outcome within a time and
// memory bound. (The JSON, FLL and FLD cases are in test_hostile_inputs.cpp.)

#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "fuzzy/engine.hpp"
#include "fuzzy/engine_definition.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/io/fcl_reader.hpp"
#include "fuzzy/io/fis_reader.hpp"
#include "fuzzy/io/fll_reader.hpp"

#include "support/hostile_manifest.hpp"

namespace {

using fuzzy_test::HostileCase;
using fuzzy_test::kHostileDir;
using fuzzy_test::manifest;
using fuzzy_test::peak_rss_mb;
using fuzzy_test::seconds_since;

// Generous, for the ASan + UBSan Debug build; a true hang is stopped by ctest's --timeout.
constexpr double kFileSeconds = 10.0;

using Loader = std::function<fuzzy::Engine(const std::string& text, const std::string& source)>;

// Loads `text`; returns Error::message() (the whole message, so that a quoted NUL byte is
// checked too), or "" when it loads, after evaluating it on hostile doubles.
std::string message_of(const Loader& load, const std::string& text, const std::string& source) {
    try {
        const fuzzy::Engine engine = load(text, source);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const double inf = std::numeric_limits<double>::infinity();
        for (const double value : {0.0, 0.5, nan, inf, -inf, 5e-324, -1e308}) {
            const std::vector<double> outputs = engine.evaluate(std::vector<double>(engine.inputs().size(), value));
            for (std::size_t o = 0; o < outputs.size(); ++o) {
                // A NaN output is only ever the default (here nan) showing through.
                if (std::isnan(outputs[o])) CHECK(std::isnan(engine.outputs()[o].default_value));
            }
        }
        return "";
    } catch (const fuzzy::Error& error) {
        return error.message();
    }
}

// The manifest rows of `kind` (and `kind`-loads): each gives its outcome, in bounded time;
// errors start with "file:line:column: " or "file:line N: " (never a JSON pointer).
void check_manifest(const std::string& kind, const Loader& load, std::size_t at_least) {
    const std::vector<HostileCase> cases = manifest(kind);
    REQUIRE(cases.size() >= at_least);
    for (const HostileCase& c : cases) {
        INFO(c.file << " (" << c.kind << "): expected '" << c.expected << "'");
        const std::string text = fuzzy_test::read_bytes(kHostileDir / c.file);
        const auto start = std::chrono::steady_clock::now();
        const std::string message = message_of(load, text, c.file);
        CHECK(seconds_since(start) < kFileSeconds);
        INFO("got '" << message << "'");
        if (c.kind == kind + "-loads") {
            CHECK(message.empty());
        } else {
            REQUIRE(c.kind == kind);
            CHECK(message.find(c.expected) != std::string::npos);
            CHECK(message.rfind(c.file + ":", 0) == 0);
            const std::string location = message.substr(c.file.size() + 1, 1);
            CHECK(location.find_first_of("0123456789l") == 0);  // a line number, or "line N"
        }
    }
#ifndef FUZZY_TEST_ASAN
    CHECK(peak_rss_mb() < fuzzy_test::kManifestPeakRssMb);
#endif
}

}  // namespace

TEST_CASE("every hostile FIS file gives its documented outcome in bounded time", "[hostile][fis]") {
    check_manifest(
        "fis", [](const std::string& text, const std::string& source) { return fuzzy::load_fis_from_string(text, source); },
        12);
}

TEST_CASE("every hostile FCL file gives its documented outcome in bounded time", "[hostile][fcl]") {
    check_manifest(
        "fcl", [](const std::string& text, const std::string& source) { return fuzzy::load_fcl_from_string(text, source); },
        12);
}

// What the manifest only says loads: the name a non-UTF-8 FIS name becomes, and that FCL's
// rule reading an output is a chained engine (the rule sees what the earlier one implied).
TEST_CASE("hostile FIS and FCL files that load mean what the manifest says", "[hostile][fis][fcl]") {
    const fuzzy::Engine fis = fuzzy::load_fis_from_string(fuzzy_test::read_bytes(kHostileDir / "fis/invalid_utf8_name_loads.fis"));
    CHECK(fis.inputs()[0].terms[0].name == "d_rk");
    const fuzzy::Engine fcl = fuzzy::load_fcl_from_string(fuzzy_test::read_bytes(kHostileDir / "fcl/rule_reads_output.fcl"));
    // Rule 2, 'if ambient is bright and power is high then power is low', reads what rule 1
    // ('if ambient is dark then power is high') implied: nothing where ambient is bright, so
    // rule 2 does not fire there either and power is its default, nan. Were the output's
    // proposition ignored or read as 1, power would be low (0.25) at ambient 0.75.
    CHECK(fcl.rule_count() == 2);
    CHECK(fcl.evaluate(std::vector<double>{0.25})[0] == Approx(0.75).margin(0.01));
    CHECK(std::isnan(fcl.evaluate(std::vector<double>{0.75})[0]));
}
