// fuzzy plot ENGINE --out DIR [--format F] [--at NAME=VALUE ...] [--grid N]: one SVG per variable, one
// response surface per pair of inputs and output, and an index.html that shows them all.

#include "plot_command.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <system_error>
#include <vector>

#include "fuzzy/engine.hpp"
#include "fuzzy/plot/svg.hpp"

namespace fuzzy::cli {
namespace {

struct PlotOptions {
    std::string engine_path;
    std::string input_format;  ///< empty: by extension
    std::string out_dir;
    std::vector<std::string> at;
    int grid = 41;
};

// A file-name-safe form of a variable name: letters, digits, '-' and '_' kept, others '_'.
std::string file_stem(std::string_view name) {
    std::string stem;
    for (const char c : name) {
        const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
        stem += safe ? c : '_';
    }
    return stem;
}

// --at values for some inputs; the others sit at the middle of their range.
std::vector<double> held_inputs(const Engine& engine, const std::vector<std::string>& assignments) {
    std::vector<double> values;
    for (const InputVariable& input : engine.inputs()) values.push_back((input.range.min + input.range.max) / 2);
    std::vector<bool> given(values.size(), false);
    for (const std::string& assignment : assignments) {
        const std::size_t equals = assignment.find('=');
        if (equals == std::string::npos || equals == 0) {
            throw UsageError(cat({"--at: expected NAME=VALUE, got '", assignment, "'"}));
        }
        const std::string name = assignment.substr(0, equals);
        const std::optional<std::size_t> index = engine.find_input(name);
        if (!index) throw UsageError(cat({"--at: unknown input '", name, "' (inputs: ", join_input_names(engine), ")"}));
        if (given[*index]) throw UsageError(cat({"--at: input '", name, "' is given twice"}));
        const std::optional<double> value = parse_number(assignment.substr(equals + 1));
        if (!value || !std::isfinite(*value)) {
            throw UsageError(cat({"--at: malformed value '", assignment.substr(equals + 1), "' for input '", name,
                                  "' (expected a finite number)"}));
        }
        // Allowed, since the rules are defined beyond the range too, but likely a slip (a unit,
        // a sign): say so on stderr and go on.
        const Range& range = engine.inputs()[*index].range;
        if (*value < range.min || *value > range.max) {
            std::cerr << "fuzzy: warning: --at: " << name << " = " << format_number(*value, {})
                      << " is outside the range " << format_range(range.min, range.max) << " of input '" << name
                      << "'\n";
        }
        values[*index] = *value;
        given[*index] = true;
    }
    return values;
}

// Picture file names, made unique: "surface_o__x__y__z.svg" is both (x__y, z) and (x, y__z), and
// "input_A.svg" and "input_a.svg" are one file on case-insensitive file systems. A repeated
// name gets "_2", "_3", ... before its extension, in the order the pictures are made.
class UniqueNames {
public:
    std::string take(const std::string& stem, std::string_view extension) {
        std::string name = cat({stem, extension});
        for (int k = 2; !taken_.insert(folded(name)).second; ++k) {
            name = cat({stem, "_", std::to_string(k), extension});
        }
        return name;
    }

private:
    static std::string folded(std::string text) {
        for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        return text;
    }
    std::set<std::string> taken_{"index.html"};
};

std::string html_escape(std::string_view text) {
    std::string result;
    for (const char c : text) {
        switch (c) {
            case '&': result += "&amp;"; break;
            case '<': result += "&lt;"; break;
            case '>': result += "&gt;"; break;
            case '"': result += "&quot;"; break;
            default: result += c;
        }
    }
    return result;
}

struct Picture {
    std::string file;
    std::string caption;
};

std::string index_html(const Engine& engine, const std::vector<Picture>& variables, const std::vector<Picture>& surfaces) {
    std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>";
    html.append(html_escape(engine.name())).append("</title>\n");
    html.append("<style>body{font-family:sans-serif;margin:1em 2em}figure{display:inline-block;margin:0.5em}"
                "figcaption{text-align:center}</style>\n</head>\n<body>\n<h1>");
    html.append(html_escape(engine.name())).append("</h1>\n");
    if (!engine.description().empty()) html.append("<p>").append(html_escape(engine.description())).append("</p>\n");
    const auto section = [&html](std::string_view title, const std::vector<Picture>& pictures) {
        if (pictures.empty()) return;
        html.append("<h2>").append(title).append("</h2>\n");
        for (const Picture& picture : pictures) {
            html.append("<figure><a href=\"").append(html_escape(picture.file)).append("\"><img src=\"");
            html.append(html_escape(picture.file)).append("\" alt=\"").append(html_escape(picture.caption));
            html.append("\"></a><figcaption>").append(html_escape(picture.caption)).append("</figcaption></figure>\n");
        }
    };
    section("Variables", variables);
    section("Surfaces", surfaces);
    html.append("</body>\n</html>\n");
    return html;
}

void run_plot(const PlotOptions& options) {
    const Engine engine = load_any(options.engine_path, options.input_format);
    const std::vector<double> held = held_inputs(engine, options.at);

    // Everything is rendered before anything is written, so a failure leaves no partial set.
    std::vector<std::pair<Picture, std::string>> files;
    std::vector<Picture> variables, surfaces;
    const auto add = [&files](std::vector<Picture>& list, Picture picture, std::string svg) {
        list.push_back(picture);
        files.emplace_back(std::move(picture), std::move(svg));
    };
    UniqueNames names;
    for (const InputVariable& input : engine.inputs()) {
        add(variables, {names.take(cat({"input_", file_stem(input.name)}), ".svg"), cat({"input ", input.name})},
            plot::plot_variable(engine, input.name));
    }
    for (const OutputVariable& output : engine.outputs()) {
        add(variables, {names.take(cat({"output_", file_stem(output.name)}), ".svg"), cat({"output ", output.name})},
            plot::plot_variable(engine, output.name));
    }
    const plot::SurfaceOptions surface_options{options.grid};
    for (const OutputVariable& output : engine.outputs()) {
        for (std::size_t a = 0; a < engine.inputs().size(); ++a) {
            for (std::size_t b = a + 1; b < engine.inputs().size(); ++b) {
                const std::string& name_a = engine.inputs()[a].name;
                const std::string& name_b = engine.inputs()[b].name;
                add(surfaces,
                    {names.take(cat({"surface_", file_stem(output.name), "__", file_stem(name_a), "__", file_stem(name_b)}),
                                ".svg"),
                     cat({output.name, " over ", name_a, " and ", name_b})},
                    plot::plot_surface(engine, name_a, name_b, output.name, held, surface_options));
            }
        }
    }

    std::error_code error;
    std::filesystem::create_directories(options.out_dir, error);
    if (error || !std::filesystem::is_directory(options.out_dir)) {
        throw UsageError(cat({"cannot create directory '", options.out_dir, "': ",
                              error ? error.message() : std::strerror(ENOTDIR)}));
    }
    const std::filesystem::path dir = options.out_dir;
    for (const auto& [picture, svg] : files) write_text_file((dir / picture.file).string(), svg);
    write_text_file((dir / "index.html").string(), index_html(engine, variables, surfaces));
}

}  // namespace

void write_text_file(const std::string& path, std::string_view text) {
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    if (!file) throw UsageError(cat({"cannot write '", path, "': ", std::strerror(errno)}));
    file.write(text.data(), static_cast<std::streamsize>(text.size()));
    file.close();
    if (!file) throw UsageError(cat({"cannot write '", path, "': ", std::strerror(EIO)}));
}

Command add_plot_command(CLI::App& parent) {
    auto options = std::make_shared<PlotOptions>();
    CLI::App* command = parent.add_subcommand(
        "plot", "Write SVG plots of every variable and response surface, and an index.html, into a folder");
    command->add_option("engine", options->engine_path, "Rule file (JSON, FLL, FCL or FIS), or - for stdin")
        ->type_name("ENGINE.json")
        ->required();
    command->add_option("--out", options->out_dir, "Folder to write into (created if missing)")
        ->type_name("DIR")
        ->required();
    add_format_option(*command, options->input_format);
    command->add_option("--at", options->at,
                        "Value of an input held fixed in the surfaces (default: the middle of its range)")
        ->type_name("NAME=VALUE");
    command->add_option("--grid", options->grid, "Cells per axis of each surface")
        ->type_name("N")
        ->check(CLI::Range(2, 400));
    return {command, [options] { run_plot(*options); }};
}

}  // namespace fuzzy::cli
