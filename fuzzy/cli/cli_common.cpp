#include "cli_common.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <system_error>

#include "fuzzy/io/any_format.hpp"
#include "fuzzy/io/fcl_reader.hpp"
#include "fuzzy/io/fcl_writer.hpp"
#include "fuzzy/io/fis_reader.hpp"
#include "fuzzy/io/fis_writer.hpp"
#include "fuzzy/io/fll_reader.hpp"
#include "fuzzy/io/fll_writer.hpp"
#include "fuzzy/io/json_loader.hpp"

namespace fuzzy::cli {

void add_decimals_option(CLI::App& command, NumberFormat& format) {
    command
        .add_option("--decimals", format.decimals,
                    "Print numbers fixed-point with N decimals (default: 9 significant digits)")
        ->type_name("N")
        ->check(CLI::Range(0, 17));
}

std::string cat(std::initializer_list<std::string_view> parts) {
    std::string text;
    for (const std::string_view part : parts) text.append(part);
    return text;
}

std::string format_number(double value, const NumberFormat& format) {
    // printf would write "-nan" for a NaN with the sign bit set; readers expect "nan".
    if (std::isnan(value)) return "nan";
    char buffer[64];
    if (format.decimals < 0) {
        std::snprintf(buffer, sizeof buffer, "%.9g", value);
    } else {
        std::snprintf(buffer, sizeof buffer, "%.*f", format.decimals, value);
    }
    return buffer;
}

std::optional<double> parse_number(std::string_view text) noexcept {
    // from_chars accepts no leading '+', which people do write.
    if (text.size() > 1 && text.front() == '+' && text[1] != '-') text.remove_prefix(1);
    if (text.empty()) return std::nullopt;
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc{} || end != text.data() + text.size()) return std::nullopt;
    return value;
}

std::string read_input_file(const std::string& path) {
    if (path == "-") {
        std::string text{std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>()};
        if (std::cin.bad()) throw UsageError("cannot read standard input");
        return text;
    }
    // A directory opens fine as a stream and then reads as empty; say what it is instead.
    std::error_code ignored;
    if (std::filesystem::is_directory(path, ignored)) {
        throw UsageError(cat({"cannot read '", path, "': ", std::strerror(EISDIR)}));
    }
    std::ifstream file(path, std::ios::binary);
    if (!file) throw UsageError(cat({"cannot read '", path, "': ", std::strerror(errno)}));
    std::string text{std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
    if (file.bad()) throw UsageError(cat({"cannot read '", path, "': ", std::strerror(EIO)}));
    return text;
}

std::string input_format_of(const std::string& path, const std::string& format) {
    return fuzzy::input_format_of(path, format);
}

FisOptions fuzzylite_fis_options() { return fuzzy::fuzzylite_fis_options(); }

namespace {

Engine load_by_format(const std::string& path, const std::string& format) {
    const std::string text = read_input_file(path);
    const std::string source = path == "-" ? "<stdin>" : path;
    return load_any_from_string(text, source, input_format_of(path, format));
}

}  // namespace

Engine load_any(const std::string& path, const std::string& format, const std::string& semantics) {
    Engine engine = load_by_format(path, format);
    if (semantics.empty()) return engine;
    const std::optional<Semantics> chosen = find_semantics(semantics);
    if (!chosen) throw UsageError(cat({"unknown semantics '", semantics, "' (expected own, fuzzylite or octave)"}));
    return engine.semantics() == *chosen ? engine : engine.with_semantics(*chosen);
}

void add_semantics_option(CLI::App& command, std::string& semantics) {
    command
        .add_option("--semantics", semantics,
                    "Whose meaning the engine's numbers have: own (exact comparisons, the default for "
                    "JSON and MATLAB FIS) or fuzzylite (fuzzylite 6's, the default for FLL, FCL and "
                    "fis-fuzzylite) or octave (Octave's fuzzy-logic-toolkit's, the default for fis-octave); "
                    "see docs/engine.md#semantics")
        ->type_name("own|fuzzylite|octave")
        ->check(CLI::IsMember({"own", "fuzzylite", "octave"}));
}


std::string write_any(const Engine& engine, const std::string& format) {
    return fuzzy::write_any(engine, format);
}

void add_format_option(CLI::App& command, std::string& format) {
    command
        .add_option("--format", format,
                    "Rule file format: json, fll, fcl or fis (default: by extension, .fll is "
                    "FLL, .fcl is FCL, .fis is FIS as MATLAB reads it, else JSON); fis-octave: "
                    "what Octave's fuzzy-logic-toolkit computes (--semantics octave: each rule implied on its own, "
                    "its n-ary AndMethod, negative Sugeno weights, its Sugeno AggMethod and empty sets); "
                    "fis-fuzzylite: FIS as fuzzylite "
                    "means it (its hedge codes, dsigmf, 'function' MFs, Type='tsukamoto' and "
                    "'hybrid', 100 midpoint samples)")
        ->type_name("FORMAT")
        ->check(CLI::IsMember(kInputFormats));
}

void write_output_file(const std::string& text, const std::string& path) {
    if (path.empty() || path == "-") {
        std::cout << text;
        return;
    }
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    if (!file) throw UsageError(cat({"cannot write '", path, "': ", std::strerror(errno)}));
    file << text;
    file.close();
    if (!file) throw UsageError(cat({"cannot write '", path, "': ", std::strerror(errno ? errno : EIO)}));
}

std::string join_input_names(const Engine& engine) {
    std::string names;
    for (const InputVariable& input : engine.inputs()) {
        names += (names.empty() ? "" : ", ") + display_name(input);
    }
    return names;
}

std::vector<double> parse_assignments(const Engine& engine,
                                      std::span<const std::string> assignments) {
    const std::size_t count = engine.inputs().size();
    std::vector<double> values(count, 0.0);
    std::vector<bool> given(count, false);
    for (const std::string& assignment : assignments) {
        const std::size_t equals = assignment.find('=');
        if (equals == std::string::npos || equals == 0) {
            throw UsageError(cat({"expected NAME=VALUE, got '", assignment, "'"}));
        }
        const std::string name = assignment.substr(0, equals);
        const std::string text = assignment.substr(equals + 1);
        const std::optional<std::size_t> index = engine.find_input(name);
        if (!index) {
            throw UsageError(cat({"unknown input '", name, "' (inputs: ", join_input_names(engine), ")"}));
        }
        if (given[*index]) throw UsageError(cat({"input '", name, "' is given twice"}));
        const std::optional<double> value = parse_number(text);
        if (!value) {
            throw UsageError(cat({"malformed value '", text, "' for input '", name, "' (expected a number)"}));
        }
        values[*index] = *value;
        given[*index] = true;
    }
    for (std::size_t i = 0; i < count; ++i) {
        if (!given[i]) {
            throw UsageError(cat({"missing input '", display_name(engine.inputs()[i]),
                                  "' (give NAME=VALUE for each of: ", join_input_names(engine), ")"}));
        }
    }
    return values;
}

std::string one_line(std::string_view text) {
    std::string result;
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (c == '\r') continue;
        if (c == '\n') {
            result += ' ';
        } else if (byte < 0x20 || byte == 0x7f) {
            char escaped[5];
            std::snprintf(escaped, sizeof escaped, "\\x%02x", static_cast<unsigned>(byte));
            result += escaped;
        } else {
            result += c;
        }
    }
    while (!result.empty() && result.back() == ' ') result.pop_back();
    return result;
}

std::string format_range(double min, double max) {
    const NumberFormat format;
    return cat({"[", format_number(min, format), ", ", format_number(max, format), "]"});
}

}  // namespace fuzzy::cli
