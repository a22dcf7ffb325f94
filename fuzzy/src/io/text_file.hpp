#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "fuzzy/engine.hpp"
#include "fuzzy/engine_definition.hpp"

namespace fuzzy::detail {

/// What a text-format reader (FLL, FCL) records while reading: for each JSON pointer into the
/// definition it built ("/outputs/0/terms/2"), the "line:column" in the file it came from.
using SourceLocations = std::vector<std::pair<std::string, std::string>>;

/// The whole file as bytes; fuzzy::Error ("cannot open file" / "cannot read file") otherwise.
[[nodiscard]] std::string read_text_file(const std::filesystem::path& path);

/// The detail for a text format's rule number kMaxRules + 1. The readers count rules as they
/// read them and stop there, naming that rule's line: a million-rule file is then refused
/// after a tenth of it, where keeping every rule text until `Engine` counted them took up to
/// 830 MB for a 44 MB FCL file (each rule character keeps its line and column).
[[nodiscard]] std::string too_many_rules();

/// Compiles `definition`. The Engine reports problems by JSON pointer; those are translated
/// to the file's "line:column" of the longest recorded prefix, so a text format's errors name
/// lines, never pointers into a JSON document the user never wrote.
[[nodiscard]] Engine compile_with_locations(EngineDefinition definition, const SourceLocations& locations);

}  // namespace fuzzy::detail
