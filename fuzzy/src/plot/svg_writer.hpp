#pragma once

// Builds SVG text element by element; escapes text and attribute values, formats numbers.

#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace fuzzy::plot {

/// One attribute: name="value" (the value is escaped when written).
struct Attribute {
    std::string_view name;
    std::string value;
};

/// `text` with &, <, >, " and ' replaced by entities; control characters other than tab and
/// line feed (not allowed in XML 1.0) replaced by '?'.
[[nodiscard]] std::string escape_xml(std::string_view text);

/// A pixel coordinate or data value for an attribute: at most 3 decimals, no trailing zeros,
/// "0" for negative zero. Non-finite values give "0" (SVG has no NaN).
[[nodiscard]] std::string num(double value);

/// A data value for a data-* attribute: 9 significant digits, "nan"/"inf"/"-inf" as such.
[[nodiscard]] std::string precise(double value);

/// Writes one SVG document. Elements are closed in reverse order of opening; `finish()`
/// closes whatever is still open.
class SvgWriter {
public:
    SvgWriter(double width_px, double height_px, std::string_view title);

    void open(std::string_view tag, std::initializer_list<Attribute> attributes = {});
    void close();
    /// A self-closing element.
    void element(std::string_view tag, std::initializer_list<Attribute> attributes);
    /// An element with text content.
    void text_element(std::string_view tag, std::initializer_list<Attribute> attributes,
                      std::string_view content);
    /// Shorthand for `<text x y ...>content</text>`.
    void text(double x_px, double y_px, std::string_view content,
              std::initializer_list<Attribute> attributes = {});

    [[nodiscard]] std::string finish();

private:
    void start_tag(std::string_view tag, std::initializer_list<Attribute> attributes);
    std::string out_;
    std::vector<std::string> open_;
};

}  // namespace fuzzy::plot
