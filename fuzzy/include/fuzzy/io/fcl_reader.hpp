#pragma once

#include <filesystem>
#include <string_view>

#include "fuzzy/engine.hpp"
#include "fuzzy/engine_definition.hpp"

namespace fuzzy {

/// Reads an engine in IEC 61131-7 FCL (Fuzzy Control Language), as fuzzylite 6 and
/// jFuzzyLogic write it: FUNCTION_BLOCK, VAR_INPUT / VAR_OUTPUT, FUZZIFY, DEFUZZIFY and
/// RULEBLOCK, keywords in any case, comments `(* *)` and `//`. docs/formats.md lists what maps
/// to what. Terms are the standard's singletons (`TERM t := 5;`, a Constant) and point lists
/// (`TERM t := (0, 0) (1, 1);`, a Discrete), and fuzzylite's `TERM t := Triangle 0 1 2;` for
/// its term classes. An integrating METHOD (COG, COA, MM, LM, RM) samples 100 points, as in
/// fuzzylite, since FCL has no resolution.
///
/// Throws `fuzzy::Error` whose source is `source`, whose location is "line:column" (or
/// "line N" for a rule) and whose detail says what was expected. What FCL can express but this
/// library cannot (a term type, norm or activation we lack, ENABLED : FALSE) is an error
/// naming the place, never silently dropped. An output in an antecedent makes a chained engine,
/// as in FLL (docs/formats.md). Outside comments the text must be ASCII.
[[nodiscard]] EngineDefinition read_fcl(std::string_view text, std::string_view source = "<string>");

/// Reads FCL text and builds the engine; every error names a line of the text.
[[nodiscard]] Engine load_fcl_from_string(std::string_view text, std::string_view source = "<string>");

/// Reads an FCL file and builds the engine; every error names the file and a line.
[[nodiscard]] Engine load_fcl(const std::filesystem::path& path);

}  // namespace fuzzy
