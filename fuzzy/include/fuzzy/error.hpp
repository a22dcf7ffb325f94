#pragma once

#include <stdexcept>
#include <string>

namespace fuzzy {

/// The one exception type the library throws, at the loading boundary only.
///
/// `source()` names the file (or "<string>"), `location()` is either a JSON pointer
/// ("/rule_blocks/0/rules/3") for semantic errors or "line:column" for syntax errors, and
/// `detail()` says what was expected. `what()` joins them as "source:location: detail".
class Error : public std::runtime_error {
public:
    Error(std::string source, std::string location, std::string detail);

    /// The file the error was found in, or "<string>" for in-memory text; may be empty.
    [[nodiscard]] const std::string& source() const noexcept { return source_; }
    /// A JSON pointer, "line:column", or empty when the error has no position.
    [[nodiscard]] const std::string& location() const noexcept { return location_; }
    /// What was wrong and what was expected, without the source and location prefix.
    [[nodiscard]] const std::string& detail() const noexcept { return detail_; }
    /// The same text as `what()`, but whole: `what()` is a C string and ends at the first NUL
    /// byte, which a message quoting a file's content may contain.
    [[nodiscard]] std::string message() const;

private:
    std::string source_;
    std::string location_;
    std::string detail_;
};

}  // namespace fuzzy
