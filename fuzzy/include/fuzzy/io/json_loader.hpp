#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "fuzzy/engine.hpp"
#include "fuzzy/engine_definition.hpp"

namespace fuzzy {

/// Reads a rule file in the project's JSON format (docs/rule-format.md) and builds the engine.
/// Throws `fuzzy::Error` naming the file, the line:column of a syntax error or the JSON
/// pointer of a semantic one, and what was expected.
[[nodiscard]] Engine load_engine(const std::filesystem::path& path);

/// Same, from JSON text in memory; `source_name` is used in error messages.
[[nodiscard]] Engine load_engine_from_string(std::string_view json,
                                             std::string_view source_name = "<string>");

/// Only the parsing step, for callers that want to edit the definition before compiling.
[[nodiscard]] EngineDefinition read_engine_definition(std::string_view json,
                                                      std::string_view source_name = "<string>");

/// Writes an engine as JSON in the project's format (rules as text, one per line).
[[nodiscard]] std::string to_json(const Engine& engine);

}  // namespace fuzzy
