#include "io/json_reader.hpp"

#include <cmath>

namespace fuzzy::detail {
namespace {

// nlohmann's parser recurses once per nesting level; refuse absurd depths before it does.
constexpr int kMaxDepth = 200;

std::string escape_pointer_token(std::string_view key) {
    std::string token;
    for (char c : key) {
        if (c == '~') token += "~0";
        else if (c == '/') token += "~1";
        else token += c;
    }
    return token;
}

std::string line_column(std::string_view text, std::size_t offset) {
    std::size_t line = 1;
    std::size_t column = 1;
    for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return std::to_string(line) + ":" + std::to_string(column);
}

void check_depth(std::string_view text, const std::string& source) {
    int depth = 0;
    bool in_string = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (c == '\\') ++i;
            else if (c == '"') in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > kMaxDepth) {
                throw Error(source, line_column(text, i),
                            "nesting deeper than " + std::to_string(kMaxDepth) + " levels");
            }
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
}

}  // namespace

nlohmann::json parse_json(std::string_view text, const std::string& source) {
    check_depth(text, source);
    try {
        return nlohmann::json::parse(text.begin(), text.end());
    } catch (const nlohmann::json::parse_error& error) {
        // nlohmann reports "[json.exception.parse_error.101] parse error at line L, column C:
        // <what>"; keep <what> and compute the position ourselves from the byte offset.
        std::string what = error.what();
        if (const auto colon = what.find(": "); colon != std::string::npos) what = what.substr(colon + 2);
        const std::size_t offset = error.byte > 0 ? error.byte - 1 : 0;
        throw Error(source, line_column(text, offset), "invalid JSON: " + what);
    } catch (const nlohmann::json::exception& error) {
        // e.g. out_of_range.406 for a number like 1e400 that no double can hold
        std::string what = error.what();
        if (const auto bracket = what.find("] "); bracket != std::string::npos) what = what.substr(bracket + 2);
        throw Error(source, "", "invalid JSON: " + what);
    }
}

std::string describe_type(const nlohmann::json& value) {
    switch (value.type()) {
        case nlohmann::json::value_t::null: return "null";
        case nlohmann::json::value_t::object: return "an object";
        case nlohmann::json::value_t::array: return "an array";
        case nlohmann::json::value_t::string: return "a string";
        case nlohmann::json::value_t::boolean: return "a boolean";
        case nlohmann::json::value_t::number_integer:
        case nlohmann::json::value_t::number_unsigned:
        case nlohmann::json::value_t::number_float: return "a number";
        default: return "an unsupported value";
    }
}

void JsonNode::expect_object(std::initializer_list<std::string_view> allowed) const {
    if (!value_->is_object()) fail("expected an object, got " + describe_type(*value_));
    for (const auto& [key, member] : value_->items()) {
        if (key == "description" || (!key.empty() && key[0] == '$')) continue;
        bool known = false;
        for (std::string_view name : allowed) known = known || name == key;
        if (!known) {
            std::string names;
            for (std::string_view name : allowed) names += (names.empty() ? "" : ", ") + std::string(name);
            throw Error(*source_, pointer_ + "/" + escape_pointer_token(key),
                        "unknown key '" + key + "' (expected one of: " + names + ", description)");
        }
    }
}

bool JsonNode::has(std::string_view key) const {
    return value_->is_object() && value_->contains(key);
}

JsonNode JsonNode::at(std::string_view key) const {
    if (!value_->is_object()) fail("expected an object, got " + describe_type(*value_));
    const auto it = value_->find(key);
    if (it == value_->end()) fail("missing required key '" + std::string(key) + "'");
    return JsonNode(*it, pointer_ + "/" + escape_pointer_token(key), *source_);
}

JsonNode JsonNode::at(std::size_t index) const {
    return JsonNode(value_->at(index), pointer_ + "/" + std::to_string(index), *source_);
}

std::size_t JsonNode::array_size() const {
    if (!value_->is_array()) fail("expected an array, got " + describe_type(*value_));
    return value_->size();
}

std::string JsonNode::as_string() const {
    if (!value_->is_string()) fail("expected a string, got " + describe_type(*value_));
    return value_->get<std::string>();
}

double JsonNode::as_number() const {
    if (!value_->is_number()) fail("expected a number, got " + describe_type(*value_));
    const double number = value_->get<double>();
    if (!std::isfinite(number)) fail("number out of range");
    return number;
}

int JsonNode::as_int(int min, int max) const {
    const double number = as_number();
    if (number != std::floor(number) || number < min || number > max) {
        fail("expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
    }
    return static_cast<int>(number);
}

bool JsonNode::as_bool() const {
    if (!value_->is_boolean()) fail("expected true or false, got " + describe_type(*value_));
    return value_->get<bool>();
}

std::string JsonNode::string_or(std::string_view key, std::string fallback) const {
    return has(key) ? at(key).as_string() : std::move(fallback);
}

bool JsonNode::bool_or(std::string_view key, bool fallback) const {
    return has(key) ? at(key).as_bool() : fallback;
}

}  // namespace fuzzy::detail
