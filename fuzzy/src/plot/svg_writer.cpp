#include "plot/svg_writer.hpp"

#include <cmath>
#include <cstdio>

namespace fuzzy::plot {

std::string escape_xml(std::string_view text) {
    std::string result;
    result.reserve(text.size());
    for (const char c : text) {
        switch (c) {
            case '&': result += "&amp;"; break;
            case '<': result += "&lt;"; break;
            case '>': result += "&gt;"; break;
            case '"': result += "&quot;"; break;
            case '\'': result += "&apos;"; break;
            default:
                if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n') {
                    result += '?';
                } else {
                    result += c;
                }
        }
    }
    return result;
}

std::string num(double value) {
    if (!std::isfinite(value)) return "0";
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.3f", value);
    std::string text = buffer;
    while (text.back() == '0') text.pop_back();
    if (text.back() == '.') text.pop_back();
    if (text == "-0") text = "0";
    return text;
}

std::string precise(double value) {
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.9g", value);
    return buffer;
}

SvgWriter::SvgWriter(double width_px, double height_px, std::string_view title) {
    const std::string w = num(width_px);
    const std::string h = num(height_px);
    out_ = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    start_tag("svg", {{"xmlns", "http://www.w3.org/2000/svg"},
                      {"width", w},
                      {"height", h},
                      {"viewBox", "0 0 " + w + " " + h},
                      {"font-family", "sans-serif"},
                      {"font-size", "12"}});
    out_ += ">\n";
    open_.emplace_back("svg");
    text_element("title", {}, title);
    element("rect", {{"width", w}, {"height", h}, {"fill", "#ffffff"}});
}

void SvgWriter::start_tag(std::string_view tag, std::initializer_list<Attribute> attributes) {
    out_.append(open_.size() * 1, ' ').append("<").append(tag);
    for (const Attribute& attribute : attributes) {
        out_.append(" ").append(attribute.name).append("=\"");
        out_.append(escape_xml(attribute.value)).append("\"");
    }
}

void SvgWriter::open(std::string_view tag, std::initializer_list<Attribute> attributes) {
    start_tag(tag, attributes);
    out_ += ">\n";
    open_.emplace_back(tag);
}

void SvgWriter::close() {
    if (open_.empty()) return;
    out_.append((open_.size() - 1) * 1, ' ').append("</").append(open_.back()).append(">\n");
    open_.pop_back();
}

void SvgWriter::element(std::string_view tag, std::initializer_list<Attribute> attributes) {
    start_tag(tag, attributes);
    out_ += "/>\n";
}

void SvgWriter::text_element(std::string_view tag, std::initializer_list<Attribute> attributes,
                             std::string_view content) {
    start_tag(tag, attributes);
    out_.append(">").append(escape_xml(content)).append("</").append(tag).append(">\n");
}

void SvgWriter::text(double x_px, double y_px, std::string_view content,
                     std::initializer_list<Attribute> attributes) {
    start_tag("text", {{"x", num(x_px)}, {"y", num(y_px)}});
    for (const Attribute& attribute : attributes) {
        out_.append(" ").append(attribute.name).append("=\"");
        out_.append(escape_xml(attribute.value)).append("\"");
    }
    out_.append(">").append(escape_xml(content)).append("</text>\n");
}

std::string SvgWriter::finish() {
    while (!open_.empty()) close();
    return std::move(out_);
}

}  // namespace fuzzy::plot
