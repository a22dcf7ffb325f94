#pragma once

#include <filesystem>
#include <string_view>

#include "fuzzy/engine.hpp"
#include "fuzzy/engine_definition.hpp"

namespace fuzzy {

/// The sample count fuzzylite 6 gives an integrating defuzzifier written without one
/// ("defuzzifier: Centroid"): `fl::IntegralDefuzzifier::defaultResolution()` returns 100.
/// The reader keeps it, so that results match fuzzylite's.
inline constexpr int kFuzzyliteDefaultResolution = 100;

/// Reads an engine in fuzzylite 6's FLL format (the inverse of `to_fll`; docs/formats.md
/// lists what maps to what). Rules stay text, as in any `EngineDefinition`.
///
/// Throws `fuzzy::Error` whose source is `source`, whose location is "line:column" (or
/// "line N" for a whole line) and whose detail says what was expected. What fuzzylite can
/// express but this library cannot yet (a term type or hedge we lack, Tsukamoto inference,
/// disabled variables or rule blocks) is an error naming the line, never silently dropped.
///
/// Checks that need the whole engine (valid names, duplicates, ranges, rule syntax) happen
/// when an `Engine` is built from the result; `load_fll` does that and reports those errors
/// at FLL lines too, whereas `Engine(read_fll(...))` reports them as JSON pointers.
[[nodiscard]] EngineDefinition read_fll(std::string_view text, std::string_view source = "<string>");

/// Reads FLL text and builds the engine; every error names a line of the text.
[[nodiscard]] Engine load_fll_from_string(std::string_view text, std::string_view source = "<string>");

/// Reads an FLL file and builds the engine; every error names the file and a line.
[[nodiscard]] Engine load_fll(const std::filesystem::path& path);

}  // namespace fuzzy
