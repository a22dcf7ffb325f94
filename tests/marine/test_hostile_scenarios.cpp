// Hostile scenario files (docs/reliability.md): every "scenario" row of
// tests/hostile/expected.tsv must fail with its documented message, or load where that is the
// documented outcome, within a time bound; and a 20 MB scenario is read in bounded time.

#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "marine/scenario.hpp"

namespace {

// MARINE_TEST_DATA_DIR is tests/marine/data; the corpus is shared with the fuzzy tests.
const std::filesystem::path kHostileDir =
    std::filesystem::path(MARINE_TEST_DATA_DIR).parent_path().parent_path() / "hostile";

constexpr double kFileSeconds = 10.0;    // generous: the suite also runs under ASan + UBSan
constexpr double kLargeSeconds = 120.0;

std::string read_file(const std::filesystem::path& path) {
    std::ifstream file(path, std::ios::binary);
    std::ostringstream text;
    text << file.rdbuf();
    return text.str();
}

std::string load_message(const std::string& json, const std::string& name) {
    try {
        (void)marine::parse_scenario(json, name);
        return "";
    } catch (const fuzzy::Error& error) {  // ScenarioError is one
        return error.what();
    }
}

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

TEST_CASE("every hostile scenario file gives its documented outcome in bounded time",
          "[marine][scenario][hostile]") {
    std::ifstream manifest(kHostileDir / "expected.tsv");
    REQUIRE(manifest);
    std::size_t count = 0;
    std::string line;
    while (std::getline(manifest, line)) {
        if (line.empty() || line[0] == '#') continue;
        const auto tab1 = line.find('\t');
        const auto tab2 = line.find('\t', tab1 + 1);
        const std::string file = line.substr(0, tab1);
        const std::string kind = line.substr(tab1 + 1, tab2 - tab1 - 1);
        const std::string expected = line.substr(tab2 + 1);
        if (kind.rfind("scenario", 0) != 0) continue;
        ++count;
        INFO(file << " (" << kind << "): expected '" << expected << "'");
        const std::string json = read_file(kHostileDir / file);
        const auto start = std::chrono::steady_clock::now();
        const std::string message = load_message(json, file);
        CHECK(seconds_since(start) < kFileSeconds);
        INFO("got '" << message << "'");
        if (kind == "scenario-loads") {
            CHECK(message.empty());
        } else {
            CHECK(message.find(expected) != std::string::npos);
            CHECK(message.rfind(file + ":", 0) == 0);
        }
    }
    CHECK(count >= 25);
}

// Regression: a number no double can hold (1e400) escaped parse_scenario as a
// nlohmann::json::out_of_range instead of a ScenarioError, so `mvff` and any caller catching
// fuzzy::Error died on it (found by the hostile corpus).
TEST_CASE("a scenario with an out-of-range number fails with a ScenarioError", "[marine][scenario][hostile]") {
    const std::string json = R"({"own_ship": {"x": 0, "y": 0}, "waypoints": [[0, 0], [1e400, 0]]})";
    CHECK_THROWS_MATCHES(marine::parse_scenario(json, "huge.json"), marine::ScenarioError,
                         Catch::Matchers::Message("huge.json: number overflow parsing '1e400'"));
}

TEST_CASE("a 20 MB scenario file is read in bounded time", "[marine][scenario][hostile][large]") {
    const std::string json = R"({"description": ")" + std::string(20'000'000, 'x') +
                             R"(", "own_ship": {"x": 0, "y": 0}, "waypoints": [[0, 0], [10, 0]]})";
    const auto start = std::chrono::steady_clock::now();
    CHECK(load_message(json, "large.json").empty());
    CHECK_THAT(load_message(json.substr(0, json.size() - 1), "large.json"),
               Catch::StartsWith("large.json:1:") && Catch::Contains("unexpected end of input"));
    CHECK(seconds_since(start) < kLargeSeconds);
}
