#pragma once

// Shared pieces of the `fuzzy` command-line tool: loading, number parsing and formatting,
// and the error type that main() turns into "fuzzy: ..." on stderr and exit status 2.

#include <algorithm>
#include <functional>
#include <initializer_list>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "fuzzy/engine.hpp"
#include "fuzzy/io/any_format.hpp"
#include "fuzzy/io/fis_reader.hpp"

namespace fuzzy::cli {

/// Exit status for usage and input errors (CLI11's own codes are remapped to it too).
inline constexpr int kExitUsage = 2;

/// A usage or input error; its message becomes the single stderr line "fuzzy: <message>".
class UsageError : public std::runtime_error {
public:
    explicit UsageError(const std::string& message) : std::runtime_error(message), message_(message) {}
    /// The whole message; what() ends at a NUL byte.
    [[nodiscard]] const std::string& message() const noexcept { return message_; }

private:
    std::string message_;
};

/// A subcommand: its CLI11 node and what to do when it was given.
struct Command {
    CLI::App* app = nullptr;
    std::function<void()> run;
};

Command add_check_command(CLI::App& parent);
Command add_eval_command(CLI::App& parent);
Command add_explain_command(CLI::App& parent);
Command add_export_command(CLI::App& parent);
Command add_convert_command(CLI::App& parent);

/// How numbers are printed: `decimals` < 0 means "%.9g" (nine significant digits, enough for
/// any output of a rule base), otherwise fixed-point with that many decimals, like
/// fuzzylite's -decimals.
struct NumberFormat {
    int decimals = -1;
};

/// Adds the shared --decimals option to a subcommand.
void add_decimals_option(CLI::App& command, NumberFormat& format);

[[nodiscard]] std::string format_number(double value, const NumberFormat& format);

/// Parses a whole token as a double ("1.5", "-2e3", "nan", "inf", "+4"); nullopt otherwise.
[[nodiscard]] std::optional<double> parse_number(std::string_view text) noexcept;

/// The whole content of `path`, or of stdin when `path` is "-". Throws UsageError naming the
/// file and the system's reason when it cannot be read.
[[nodiscard]] std::string read_input_file(const std::string& path);

/// The formats `--format` (and convert's `--from`) accept: "fis-octave" and "fis-fuzzylite"
/// read a FIS file as Octave's toolkit and fuzzylite do (FisOptions).
inline const std::vector<std::string> kInputFormats = fuzzy::input_formats();

/// The rule-file format to read `path` in: `format` when given (one of kInputFormats),
/// otherwise by extension: ".fll" is fuzzylite's FLL, ".fcl" is IEC 61131-7 FCL,
/// ".fis" MATLAB's FIS, anything else (stdin too) the project's JSON.
[[nodiscard]] std::string input_format_of(const std::string& path, const std::string& format);

/// How "fis-fuzzylite" reads (and writes) FIS: fuzzylite's dialect, sampling as fuzzylite does.
[[nodiscard]] FisOptions fuzzylite_fis_options();

/// The formats `convert --to` and `export --to` write.
inline const std::vector<std::string> kOutputFormats = fuzzy::output_formats();

/// The engine as text in `format` (one of kOutputFormats), whole, so that a writer's refusal
/// never leaves a truncated file; the one place that dispatches on the output format.
[[nodiscard]] std::string write_any(const Engine& engine, const std::string& format);

/// Reads and compiles a rule file in either format (see input_format_of); the one place that
/// dispatches on the format, so every subcommand reads the same files.
[[nodiscard]] Engine load_any(const std::string& path, const std::string& format,
                              const std::string& semantics = "");
/// Adds --semantics own|fuzzylite|octave (empty: the file's own choice) to a subcommand.
void add_semantics_option(CLI::App& command, std::string& semantics);

// load_any_from_string (the same from text already read) is the library's, fuzzy/io/any_format.hpp.

/// Adds the shared --format option (kInputFormats), which overrides the file's extension.
void add_format_option(CLI::App& command, std::string& format);

/// Writes `text` to `path`, or to stdout when `path` is empty or "-"; UsageError on failure.
void write_output_file(const std::string& text, const std::string& path);

/// Turns NAME=VALUE arguments into one value per engine input, in input order. Throws
/// UsageError for a malformed argument, an unknown or repeated name, a value that is not a
/// number, and a missing input.
[[nodiscard]] std::vector<double> parse_assignments(const Engine& engine,
                                                    std::span<const std::string> assignments);

/// The parts joined into one string. Messages are built with this rather than chains of
/// operator+, which GCC 12 misreports under -Wrestrict when a literal comes first.
[[nodiscard]] std::string cat(std::initializer_list<std::string_view> parts);

/// The name the tool shows for a variable: the rule file's own (`original_name`, a FIS file's
/// 'LDL-Level') when it has one that stays one field of an FLD table and one NAME=VALUE (no
/// blank or other control byte, no '=', no leading '#'), otherwise `name`. Either is accepted
/// wherever a variable is named.
template <class Variable>
[[nodiscard]] const std::string& display_name(const Variable& variable) {
    const std::string& original = variable.original_name;
    const bool usable = !original.empty() && original.front() != '#' &&
                        std::none_of(original.begin(), original.end(), [](char c) {
                            const auto byte = static_cast<unsigned char>(c);
                            return byte <= 0x20 || byte == 0x7f || c == '=';
                        });
    return usable ? original : variable.name;
}

/// "a, b, c": for messages that list what would have been accepted.
[[nodiscard]] std::string join_input_names(const Engine& engine);

/// Replaces line breaks so that every diagnostic stays on one line, and writes other control
/// bytes (NUL, ESC, ...) as "\\xHH" so that a message quoting a file shows them instead of
/// being cut or garbling the terminal.
[[nodiscard]] std::string one_line(std::string_view text);

/// "[0, 5]"
[[nodiscard]] std::string format_range(double min, double max);

}  // namespace fuzzy::cli
