#pragma once
// Shared by the hostile-input suites (tests/test_hostile_inputs.cpp, test_hostile_formats.cpp):
// the manifest tests/hostile/expected.tsv, the time and memory measures, and whether this is an
// AddressSanitizer build (whose shadow memory and quarantine make RSS figures meaningless).

#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/resource.h>

#if defined(__SANITIZE_ADDRESS__)
#define FUZZY_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define FUZZY_TEST_ASAN 1
#endif
#endif

namespace fuzzy_test {

inline const std::filesystem::path kHostileDir = std::filesystem::path(FUZZY_TESTS_DIR) / "hostile";

/// Peak RSS allowed for a whole manifest loop: the files are a few KB and a loop peaks at about
/// 6 MB (Release), so a reader that needs this much for one of them is blowing up on it.
/// Checked outside AddressSanitizer only.
constexpr double kManifestPeakRssMb = 256.0;

struct HostileCase {
    std::string file;
    std::string kind;
    std::string expected;
};

/// "\xHH" in the manifest stands for one byte, so that invalid UTF-8 can be written down.
inline std::string unescape(const std::string& text) {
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

/// The manifest rows whose kind starts with `kind_prefix` ("fll" gives fll and fll-loads).
inline std::vector<HostileCase> manifest(const std::string& kind_prefix) {
    std::ifstream file(kHostileDir / "expected.tsv");
    REQUIRE(file);
    std::vector<HostileCase> cases;
    std::string line;
    while (std::getline(file, line)) {
        if (line.empty() || line[0] == '#') continue;
        const auto tab1 = line.find('\t');
        const auto tab2 = line.find('\t', tab1 + 1);
        REQUIRE(tab2 != std::string::npos);
        HostileCase c{line.substr(0, tab1), line.substr(tab1 + 1, tab2 - tab1 - 1), unescape(line.substr(tab2 + 1))};
        if (c.kind.rfind(kind_prefix, 0) == 0) cases.push_back(std::move(c));
    }
    return cases;
}

inline std::string read_bytes(const std::filesystem::path& path) {
    std::ifstream file(path, std::ios::binary);
    std::ostringstream text;
    text << file.rdbuf();
    return text.str();
}

inline double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Peak resident memory of this process so far, in MB (ctest runs each test case in a process
/// of its own, so this is the test's own peak).
inline double peak_rss_mb() {
    rusage usage{};
    ::getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

/// The largest peak resident memory of the child processes waited for so far, in MB.
inline double peak_children_rss_mb() {
    rusage usage{};
    ::getrusage(RUSAGE_CHILDREN, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

}  // namespace fuzzy_test
