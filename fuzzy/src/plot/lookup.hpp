#pragma once

// Finding variables by name for the plot functions, with errors that list what exists.

#include <cstddef>
#include <string_view>

#include "fuzzy/engine.hpp"

namespace fuzzy::plot {

/// The index of input `name`; throws `fuzzy::Error` listing the inputs when there is none.
[[nodiscard]] std::size_t require_input(const Engine& engine, std::string_view name);
/// The index of output `name`; throws `fuzzy::Error` listing the outputs when there is none.
[[nodiscard]] std::size_t require_output(const Engine& engine, std::string_view name);
/// Throws `fuzzy::Error` unless `count` equals the engine's number of inputs.
void require_input_count(const Engine& engine, std::size_t count);

}  // namespace fuzzy::plot
