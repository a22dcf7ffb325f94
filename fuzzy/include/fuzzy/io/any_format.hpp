#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/engine.hpp"
#include "fuzzy/io/fis_reader.hpp"

namespace fuzzy {

/// The rule-file formats `load_any_from_string` reads: "json", "fll", "fcl", "fis" (MATLAB's
/// meaning), "fis-octave" (what Octave's toolkit computes, `octave_fis_options()`) and
/// "fis-fuzzylite" (fuzzylite's dialect, `fuzzylite_fis_options()`).
[[nodiscard]] const std::vector<std::string>& input_formats();

/// The formats `write_any` writes: "json", "fll", "fcl", "fis", "fis-fuzzylite".
[[nodiscard]] const std::vector<std::string>& output_formats();

/// The format to read `path` in: `format` when not empty, otherwise by extension (".fll" FLL,
/// ".fcl" FCL, ".fis" FIS as MATLAB reads it, anything else the project's JSON).
[[nodiscard]] std::string input_format_of(const std::filesystem::path& path, std::string_view format);

/// How "fis-fuzzylite" reads and writes FIS: fuzzylite's dialect, 100 samples at midpoints.
[[nodiscard]] FisOptions fuzzylite_fis_options();

/// How "fis-octave" reads FIS: what Octave fuzzy-logic-toolkit 0.4.6's evalfis computes
/// (octave_sugeno_aggregation, octave_empty_sets, octave_semantics).
[[nodiscard]] FisOptions octave_fis_options();

/// Reads and compiles `text` in `format` (one of input_formats()); `source` names it in
/// errors. The one dispatch on the input format, shared by the `fuzzy` tool and the Python
/// module. Throws `fuzzy::Error` for a bad file, and for an unknown format (listing the
/// known ones).
[[nodiscard]] Engine load_any_from_string(std::string_view text, std::string_view source,
                                          std::string_view format);

/// The engine as text in `format` (one of output_formats()). Throws `fuzzy::Error` for an
/// unknown format or what the format cannot express.
[[nodiscard]] std::string write_any(const Engine& engine, std::string_view format);

}  // namespace fuzzy
