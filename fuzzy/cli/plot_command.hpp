#pragma once

// The `fuzzy plot` subcommand, and the file writing it shares with `fuzzy explain --svg`.

#include <string>
#include <string_view>

#include "cli_common.hpp"

namespace fuzzy::cli {

Command add_plot_command(CLI::App& parent);

/// Writes `text` to `path` (replacing it). Throws UsageError naming the file and the system's
/// reason when it cannot be written.
void write_text_file(const std::string& path, std::string_view text);

}  // namespace fuzzy::cli
