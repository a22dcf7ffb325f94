// fuzzy eval ENGINE.json NAME=VALUE ...   one evaluation, "name = value" per output
// fuzzy eval ENGINE.json --data FILE      a table of inputs in fuzzylite's FLD layout

#include <cstddef>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cli_common.hpp"
#include "fuzzy/engine.hpp"

namespace fuzzy::cli {
namespace {

struct EvalOptions {
    std::string engine_path;
    std::string input_format;  ///< empty: by extension
    std::vector<std::string> assignments;
    std::string data_path;
    NumberFormat format;
};

std::vector<std::string_view> split_fields(std::string_view line) {
    std::vector<std::string_view> fields;
    std::size_t position = 0;
    while (position < line.size()) {
        const std::size_t start = line.find_first_not_of(" \t\r", position);
        if (start == std::string_view::npos) break;
        const std::size_t end = std::min(line.find_first_of(" \t\r", start), line.size());
        fields.push_back(line.substr(start, end - start));
        position = end;
    }
    return fields;
}

/// Rows of input values (in engine input order) read from an FLD table.
///
/// The header names the columns; it may order them freely and may carry output columns
/// (as fuzzylite writes them), which are ignored, but it must name every input. The whole
/// table is read before anything is evaluated so that an error leaves no partial output.
std::vector<std::vector<double>> read_data(const Engine& engine, const std::string& path) {
    const std::string text = read_input_file(path);
    const std::string where = path == "-" ? "<stdin>" : path;

    // column -> input index, or nullopt for an output column that is skipped
    std::vector<std::optional<std::size_t>> columns;
    bool have_header = false;
    std::vector<std::vector<double>> rows;

    std::size_t line_number = 0;
    std::size_t position = 0;
    while (position < text.size()) {
        std::size_t end = text.find('\n', position);
        if (end == std::string::npos) end = text.size();
        const std::string_view line(text.data() + position, end - position);
        position = end + 1;
        ++line_number;

        const std::vector<std::string_view> fields = split_fields(line);
        if (fields.empty() || fields.front().front() == '#') continue;
        const std::string at = cat({where, ":", std::to_string(line_number), ": "});

        if (!have_header) {
            std::vector<bool> seen(engine.inputs().size(), false);
            std::vector<bool> seen_output(engine.outputs().size(), false);
            for (const std::string_view field : fields) {
                if (const auto input = engine.find_input(field)) {
                    if (seen[*input]) throw UsageError(cat({at, "column '", field, "' appears twice"}));
                    seen[*input] = true;
                    columns.emplace_back(*input);
                } else if (const auto output = engine.find_output(field)) {
                    if (seen_output[*output]) throw UsageError(cat({at, "column '", field, "' appears twice"}));
                    seen_output[*output] = true;
                    columns.emplace_back(std::nullopt);
                } else {
                    throw UsageError(cat({at, "header names unknown column '", field,
                                          "' (inputs: ", join_input_names(engine), ")"}));
                }
            }
            for (std::size_t i = 0; i < seen.size(); ++i) {
                if (!seen[i]) {
                    throw UsageError(cat({at, "header lacks input '", engine.inputs()[i].name,
                                          "' (the header must name every input: ",
                                          join_input_names(engine), ")"}));
                }
            }
            have_header = true;
            continue;
        }

        if (fields.size() != columns.size()) {
            throw UsageError(cat({at, "malformed data row: expected ", std::to_string(columns.size()),
                                  " values, got ", std::to_string(fields.size())}));
        }
        std::vector<double> row(engine.inputs().size(), 0.0);
        for (std::size_t c = 0; c < fields.size(); ++c) {
            const std::optional<double> value = parse_number(fields[c]);
            if (!value) {
                throw UsageError(cat({at, "malformed data row: '", fields[c],
                                      "' is not a number (column ", std::to_string(c + 1), ")"}));
            }
            if (columns[c]) row[*columns[c]] = *value;
        }
        rows.push_back(std::move(row));
    }
    if (!have_header) {
        throw UsageError(cat({where, ": no header line (expected the input names: ",
                              join_input_names(engine), ")"}));
    }
    return rows;
}

void evaluate_table(const Engine& engine, const EvalOptions& options) {
    const std::vector<std::vector<double>> rows = read_data(engine, options.data_path);

    std::string header;
    for (const InputVariable& input : engine.inputs()) {
        header.append(header.empty() ? "" : " ").append(input.name);
    }
    for (const OutputVariable& output : engine.outputs()) header.append(" ").append(output.name);
    std::cout << header << '\n';

    Workspace workspace = engine.make_workspace();
    std::vector<double> outputs(engine.outputs().size());
    std::string line;
    for (const std::vector<double>& row : rows) {
        engine.evaluate(row, outputs, workspace);
        line.clear();
        for (const double value : row) {
            line.append(line.empty() ? "" : " ").append(format_number(value, options.format));
        }
        for (const double value : outputs) line.append(" ").append(format_number(value, options.format));
        std::cout << line << '\n';
    }
}

void evaluate_once(const Engine& engine, const EvalOptions& options) {
    const std::vector<double> inputs = parse_assignments(engine, options.assignments);
    const std::vector<double> outputs = engine.evaluate(inputs);
    for (std::size_t i = 0; i < outputs.size(); ++i) {
        std::cout << engine.outputs()[i].name << " = " << format_number(outputs[i], options.format)
                  << '\n';
    }
}

}  // namespace

Command add_eval_command(CLI::App& parent) {
    auto options = std::make_shared<EvalOptions>();
    CLI::App* command = parent.add_subcommand(
        "eval", "Evaluate the engine for NAME=VALUE inputs, or for each row of a data table");
    command->add_option("engine", options->engine_path, "Rule file (JSON or FLL), or - for stdin")
        ->type_name("ENGINE.json")
        ->required();
    command->add_option("inputs", options->assignments, "One NAME=VALUE per input variable")
        ->type_name("NAME=VALUE");
    command
        ->add_option("-d,--data", options->data_path,
                     "Whitespace-separated table whose header names the inputs (fuzzylite FLD); "
                     "- for stdin. Writes the inputs and outputs of each row")
        ->type_name("FILE");
    add_decimals_option(*command, options->format);
    add_format_option(*command, options->input_format);
    return {command, [options] {
                if (!options->data_path.empty() && !options->assignments.empty()) {
                    throw UsageError("give either NAME=VALUE inputs or --data, not both");
                }
                if (options->data_path == "-" && options->engine_path == "-") {
                    throw UsageError("the engine and --data cannot both be read from stdin");
                }
                const Engine engine = load_any(options->engine_path, options->input_format);
                if (options->data_path.empty()) {
                    evaluate_once(engine, *options);
                } else {
                    evaluate_table(engine, *options);
                }
            }};
}

}  // namespace fuzzy::cli
