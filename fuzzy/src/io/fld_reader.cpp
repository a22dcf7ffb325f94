#include "fuzzy/io/fld_reader.hpp"

#include <charconv>
#include <optional>
#include <string>
#include <system_error>

#include "fuzzy/error.hpp"

namespace fuzzy {
namespace {

constexpr std::string_view kSeparators = " \t\r";

// Into `fields`, reused from line to line so that a table of millions of rows does not
// allocate once per row.
void split_fields(std::string_view line, std::vector<std::string_view>& fields) {
    fields.clear();
    std::size_t position = 0;
    while (position < line.size()) {
        const std::size_t start = line.find_first_not_of(kSeparators, position);
        if (start == std::string_view::npos) break;
        const std::size_t end = std::min(line.find_first_of(kSeparators, start), line.size());
        fields.push_back(line.substr(start, end - start));
        position = end;
    }
}

std::optional<double> parse_field(std::string_view text) noexcept {
    // from_chars accepts no leading '+', which people do write.
    if (text.size() > 1 && text.front() == '+' && text[1] != '-') text.remove_prefix(1);
    if (text.empty()) return std::nullopt;
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc{} || end != text.data() + text.size()) return std::nullopt;
    return value;
}

std::string input_names(const Engine& engine) {
    std::string names;
    for (const InputVariable& input : engine.inputs()) names.append(names.empty() ? "" : ", ").append(input.name);
    return names;
}

std::string quoted(std::string_view field) { return "'" + std::string(field) + "'"; }

}  // namespace

FldTable read_fld(const Engine& engine, std::string_view text, std::string_view source) {
    const std::string where(source);
    FldTable table;
    table.width = engine.inputs().size();

    // column -> input index, or nullopt for an output column that is skipped
    std::vector<std::optional<std::size_t>> columns;
    bool have_header = false;

    std::vector<std::string_view> fields;
    std::size_t line_number = 0;
    std::size_t position = 0;
    while (position < text.size()) {
        std::size_t end = text.find('\n', position);
        if (end == std::string_view::npos) end = text.size();
        const std::string_view line = text.substr(position, end - position);
        position = end + 1;
        ++line_number;

        split_fields(line, fields);
        if (fields.empty() || fields.front().front() == '#') continue;
        const std::string at = std::to_string(line_number);

        if (!have_header) {
            std::vector<bool> seen(engine.inputs().size(), false);
            std::vector<bool> seen_output(engine.outputs().size(), false);
            for (const std::string_view field : fields) {
                if (const auto input = engine.find_input(field)) {
                    if (seen[*input]) throw Error(where, at, "column " + quoted(field) + " appears twice");
                    seen[*input] = true;
                    columns.emplace_back(*input);
                } else if (const auto output = engine.find_output(field)) {
                    if (seen_output[*output]) throw Error(where, at, "column " + quoted(field) + " appears twice");
                    seen_output[*output] = true;
                    columns.emplace_back(std::nullopt);
                } else {
                    throw Error(where, at, "header names unknown column " + quoted(field) +
                                               " (inputs: " + input_names(engine) + ")");
                }
            }
            for (std::size_t i = 0; i < seen.size(); ++i) {
                if (!seen[i]) {
                    throw Error(where, at, "header lacks input '" + engine.inputs()[i].name +
                                               "' (the header must name every input: " +
                                               input_names(engine) + ")");
                }
            }
            have_header = true;
            continue;
        }

        if (fields.size() != columns.size()) {
            throw Error(where, at, "malformed data row: expected " + std::to_string(columns.size()) +
                                       " values, got " + std::to_string(fields.size()));
        }
        const std::size_t first = table.values.size();
        table.values.resize(first + table.width, 0.0);
        for (std::size_t c = 0; c < fields.size(); ++c) {
            const std::optional<double> value = parse_field(fields[c]);
            if (!value) {
                throw Error(where, at, "malformed data row: " + quoted(fields[c]) +
                                           " is not a number (column " + std::to_string(c + 1) + ")");
            }
            if (columns[c]) table.values[first + *columns[c]] = *value;
        }
    }
    if (!have_header) {
        throw Error(where, "", "no header line (expected the input names: " + input_names(engine) + ")");
    }
    return table;
}

}  // namespace fuzzy
