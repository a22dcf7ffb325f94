#pragma once
// Shared by the reference suites (tests/fll, tests/fcl, tests/fis): reading a results table
// (fuzzylite's .fld, or our Octave reference TSVs: a header of variable names, then one row of
// numbers per line) and replaying it through an engine. Kept independent of the library's own
// FLD reader (fuzzy/io/fld_reader.hpp) so the references do not depend on the code under test.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fuzzy/engine.hpp"

namespace fuzzy_test {

inline std::string read_text(const std::filesystem::path& path) {
    std::ifstream file(path, std::ios::binary);
    REQUIRE(file);
    std::ostringstream text;
    text << file.rdbuf();
    return text.str();
}

/// A .fld table: a header of variable names, then one row of numbers per line.
struct Table {
    std::vector<std::string> names;
    std::vector<std::vector<double>> rows;
};

inline Table read_fld(const std::filesystem::path& path) {
    std::istringstream text(read_text(path));
    Table table;
    std::string line;
    std::getline(text, line);
    std::istringstream header(line);
    for (std::string name; header >> name;) table.names.push_back(name);
    while (std::getline(text, line)) {
        std::istringstream fields(line);
        std::vector<double> row;
        for (std::string field; fields >> field;) {
            row.push_back(field == "nan" || field == "-nan" || field == "NaN" ? std::nan("") : std::stod(field));
        }
        if (row.empty()) continue;
        REQUIRE(row.size() == table.names.size());
        table.rows.push_back(std::move(row));
    }
    return table;
}

/// Equal, or both NaN.
inline bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

/// Inputs for `engine`, in input order, taken from the .fld columns of the same names.
inline std::vector<double> inputs_of(const fuzzy::Engine& engine, const Table& table, const std::vector<double>& row) {
    std::vector<double> inputs;
    for (const fuzzy::InputVariable& input : engine.inputs()) {
        const auto it = std::find(table.names.begin(), table.names.end(), input.name);
        REQUIRE(it != table.names.end());
        inputs.push_back(row[static_cast<std::size_t>(it - table.names.begin())]);
    }
    return inputs;
}

struct Replay {
    double max_difference = 0.0;
    std::size_t rows = 0;
    std::size_t mismatched_nan = 0;
};

/// Evaluates `engine` on every row of `table` and compares each output with its column.
inline Replay replay(const fuzzy::Engine& engine, const Table& table) {
    Replay result;
    // One workspace for the whole table, in row order: fuzzylite wrote the .fld with one
    // engine, so lock-previous outputs carry their value from row to row.
    fuzzy::Workspace workspace = engine.make_workspace();
    std::vector<double> outputs(engine.outputs().size());
    for (const std::vector<double>& row : table.rows) {
        engine.evaluate(inputs_of(engine, table, row), outputs, workspace);
        for (std::size_t o = 0; o < engine.outputs().size(); ++o) {
            const auto it = std::find(table.names.begin(), table.names.end(), engine.outputs()[o].name);
            REQUIRE(it != table.names.end());
            const double expected = row[static_cast<std::size_t>(it - table.names.begin())];
            if (std::isnan(expected) || std::isnan(outputs[o])) {
                if (std::isnan(expected) != std::isnan(outputs[o])) ++result.mismatched_nan;
                continue;
            }
            result.max_difference = std::max(result.max_difference, std::abs(expected - outputs[o]));
        }
        ++result.rows;
    }
    return result;
}

}  // namespace fuzzy_test
