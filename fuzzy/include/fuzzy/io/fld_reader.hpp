#pragma once

#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include "fuzzy/engine.hpp"

namespace fuzzy {

/// Input rows read from a table in fuzzylite's FLD layout, one value per engine input per
/// row, in the engine's input order, stored row-major in one block.
struct FldTable {
    std::size_t width = 0;       ///< values per row: the engine's input count
    std::vector<double> values;  ///< rows() * width values

    /// Number of rows.
    [[nodiscard]] std::size_t rows() const noexcept { return width == 0 ? 0 : values.size() / width; }
    /// The inputs of row `r` (< rows()), in engine input order.
    [[nodiscard]] std::span<const double> row(std::size_t r) const noexcept {
        return std::span<const double>(values).subspan(r * width, width);
    }
};

/// Reads an FLD table of inputs for `engine` (what `fuzzy eval --data` reads).
///
/// Fields are separated by spaces, tabs or carriage returns; empty lines and lines whose first
/// field starts with '#' are skipped. The first other line is the header: it names every
/// input of the engine, in any order, and may also name outputs (as fuzzylite writes them),
/// whose columns are then ignored. Each further line is a row of numbers as `std::from_chars`
/// reads them, plus a leading '+' ("nan" and "inf" included, hexadecimal and "1,5" not).
///
/// Throws `fuzzy::Error` whose source is `source`, whose location is the line number, and
/// whose detail quotes the offending field. The whole text is read before anything is
/// returned, so an error never leaves a partial table behind.
[[nodiscard]] FldTable read_fld(const Engine& engine, std::string_view text,
                                std::string_view source = "<string>");

}  // namespace fuzzy
