#pragma once

#include <filesystem>
#include <string>

#include "marine/simulator.hpp"

namespace marine {

/// The trajectory as CSV: time, own ship state, rudder, psi_d, psi_tk, psi_ca, mode, and
/// each obstacle's position (columns documented in docs/marine.md).
[[nodiscard]] std::string trajectory_csv(const SimulationResult& result);

/// The summary as pretty-printed JSON (fields documented in docs/marine.md).
[[nodiscard]] std::string summary_json(const SimulationResult& result);

/// One line describing the watchdog's circling report ("the ship circled: ..."), or "" when
/// the ship did not circle; `mvff simulate` prints it as a warning.
[[nodiscard]] std::string circling_warning(const Summary& summary);

/// Writes trajectory.csv, summary.json, trajectory.svg and headings.svg (psi_tk, psi_ca,
/// psi_d and the rudder over time) into `dir` (created if needed).
/// Throws std::runtime_error if a file cannot be written.
void write_run(const SimulationResult& result, const std::filesystem::path& dir);

/// Writes `text` to `path`, creating parent folders; throws std::runtime_error on failure.
void write_text_file(const std::filesystem::path& path, const std::string& text);

}  // namespace marine
