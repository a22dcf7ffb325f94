#pragma once

// A tiny XML reader for tests: enough of XML 1.0 to check that the SVG we write is well formed
// (tags nest and match, attributes are quoted and unique, entities are known) and to query
// elements by tag and class. No DTDs, no namespaces beyond keeping prefixes in names.

#include <cctype>
#include <cstdlib>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace fuzzy::test {

struct XmlElement {
    std::string tag;
    std::map<std::string, std::string> attributes;
    std::string text;  ///< concatenated character data directly inside this element
    std::vector<std::unique_ptr<XmlElement>> children;

    [[nodiscard]] std::string attribute(const std::string& name) const {
        const auto found = attributes.find(name);
        return found == attributes.end() ? std::string() : found->second;
    }
    [[nodiscard]] bool has_class(std::string_view name) const {
        std::istringstream classes(attribute("class"));
        for (std::string word; classes >> word;) {
            if (word == name) return true;
        }
        return false;
    }
    /// Every descendant (this element included) with `tag` ("" for any) and class `cls` ("" for
    /// any), in document order.
    void find_all(std::string_view tag_name, std::string_view cls, std::vector<const XmlElement*>& out) const {
        if ((tag_name.empty() || tag == tag_name) && (cls.empty() || has_class(cls))) out.push_back(this);
        for (const auto& child : children) child->find_all(tag_name, cls, out);
    }
    [[nodiscard]] std::vector<const XmlElement*> all(std::string_view tag_name, std::string_view cls = "") const {
        std::vector<const XmlElement*> out;
        find_all(tag_name, cls, out);
        return out;
    }
};

class XmlParser {
public:
    explicit XmlParser(std::string_view text) : s_(text) {}

    /// The root element; throws std::runtime_error with the offset of the first problem.
    std::unique_ptr<XmlElement> parse() {
        if (s_.substr(0, 5) == "<?xml") {
            const std::size_t end = s_.find("?>");
            if (end == std::string_view::npos) fail("unterminated XML declaration");
            i_ = end + 2;
        }
        skip_misc();
        auto root = element();
        skip_misc();
        if (i_ != s_.size()) fail("content after the root element");
        return root;
    }

private:
    [[noreturn]] void fail(const std::string& what) const {
        throw std::runtime_error("XML error at offset " + std::to_string(i_) + ": " + what);
    }
    void skip_space() {
        while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
    }
    void skip_misc() {
        for (;;) {
            skip_space();
            if (s_.substr(i_, 4) == "<!--") {
                const std::size_t end = s_.find("-->", i_);
                if (end == std::string_view::npos) fail("unterminated comment");
                i_ = end + 3;
            } else {
                return;
            }
        }
    }
    std::string name() {
        const std::size_t start = i_;
        while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '-' ||
                                  s_[i_] == '_' || s_[i_] == ':' || s_[i_] == '.')) {
            ++i_;
        }
        if (i_ == start || std::isdigit(static_cast<unsigned char>(s_[start])) || s_[start] == '-') fail("expected a name");
        return std::string(s_.substr(start, i_ - start));
    }
    std::string decode(std::string_view raw) {
        std::string out;
        for (std::size_t k = 0; k < raw.size(); ++k) {
            if (raw[k] == '<') fail("'<' in character data or attribute value");
            if (raw[k] != '&') {
                if (static_cast<unsigned char>(raw[k]) < 0x20 && raw[k] != '\t' && raw[k] != '\n' && raw[k] != '\r') {
                    fail("control character");
                }
                out += raw[k];
                continue;
            }
            const std::size_t semi = raw.find(';', k);
            if (semi == std::string_view::npos) fail("unterminated entity");
            const std::string_view entity = raw.substr(k + 1, semi - k - 1);
            if (entity == "amp") out += '&';
            else if (entity == "lt") out += '<';
            else if (entity == "gt") out += '>';
            else if (entity == "quot") out += '"';
            else if (entity == "apos") out += '\'';
            else if (!entity.empty() && entity[0] == '#') out += '?';
            else fail("unknown entity &" + std::string(entity) + ";");
            k = semi;
        }
        return out;
    }
    std::unique_ptr<XmlElement> element() {
        if (i_ >= s_.size() || s_[i_] != '<') fail("expected '<'");
        ++i_;
        auto node = std::make_unique<XmlElement>();
        node->tag = name();
        for (;;) {
            const std::size_t before = i_;
            skip_space();
            if (i_ >= s_.size()) fail("unterminated start tag");
            if (s_.substr(i_, 2) == "/>") {
                i_ += 2;
                return node;
            }
            if (s_[i_] == '>') {
                ++i_;
                break;
            }
            if (i_ == before) fail("expected whitespace before an attribute");
            const std::string key = name();
            skip_space();
            if (i_ >= s_.size() || s_[i_] != '=') fail("expected '=' after attribute " + key);
            ++i_;
            skip_space();
            if (i_ >= s_.size() || (s_[i_] != '"' && s_[i_] != '\'')) fail("unquoted attribute " + key);
            const char quote = s_[i_++];
            const std::size_t end = s_.find(quote, i_);
            if (end == std::string_view::npos) fail("unterminated attribute " + key);
            if (!node->attributes.emplace(key, decode(s_.substr(i_, end - i_))).second) fail("duplicate attribute " + key);
            i_ = end + 1;
        }
        for (;;) {
            const std::size_t lt = s_.find('<', i_);
            if (lt == std::string_view::npos) fail("unterminated element " + node->tag);
            node->text += decode(s_.substr(i_, lt - i_));
            i_ = lt;
            if (s_.substr(i_, 4) == "<!--") {
                skip_misc();
            } else if (s_.substr(i_, 2) == "</") {
                i_ += 2;
                if (name() != node->tag) fail("mismatched end tag for " + node->tag);
                skip_space();
                if (i_ >= s_.size() || s_[i_] != '>') fail("expected '>'");
                ++i_;
                return node;
            } else {
                node->children.push_back(element());
            }
        }
    }

    std::string_view s_;
    std::size_t i_ = 0;
};

inline std::unique_ptr<XmlElement> parse_xml(std::string_view text) { return XmlParser(text).parse(); }

/// Two numbers from an attribute such as data-x-domain="0 5".
inline std::pair<double, double> number_pair(const std::string& text) {
    std::istringstream in(text);
    double a = 0, b = 0;
    if (!(in >> a >> b)) throw std::runtime_error("expected two numbers, got '" + text + "'");
    return {a, b};
}

/// The pixel column of data value `x` in a panel, from the panel's own data-x-* mapping.
inline double panel_x_px(const XmlElement& panel, double x) {
    const auto [d0, d1] = number_pair(panel.attribute("data-x-domain"));
    const auto [p0, p1] = number_pair(panel.attribute("data-x-px"));
    return p0 + (x - d0) / (d1 - d0) * (p1 - p0);
}

/// The pixel row of data value `y` in a panel, from the panel's own data-y-* mapping.
inline double panel_y_px(const XmlElement& panel, double y) {
    const auto [d0, d1] = number_pair(panel.attribute("data-y-domain"));
    const auto [p0, p1] = number_pair(panel.attribute("data-y-px"));
    return p0 + (y - d0) / (d1 - d0) * (p1 - p0);
}

}  // namespace fuzzy::test
