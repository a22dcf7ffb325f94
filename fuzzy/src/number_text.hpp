#pragma once

#include <span>
#include <string>

namespace fuzzy::detail {

/// The shortest text that parses back to exactly `value` (at most 17 significant digits), so
/// that a written file holds the very doubles of the engine; non-finite values are spelled
/// nan, inf and -inf, as fuzzylite and our readers read them.
[[nodiscard]] std::string shortest_text(double value);

/// The values' shortest texts, separated by single spaces.
[[nodiscard]] std::string shortest_texts(std::span<const double> values);

}  // namespace fuzzy::detail
