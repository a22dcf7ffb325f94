#pragma once

#include <initializer_list>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "fuzzy/error.hpp"

namespace fuzzy::detail {

/// A JSON value together with its JSON pointer, so every read can report where it failed.
class JsonNode {
public:
    JsonNode(const nlohmann::json& value, std::string pointer, const std::string& source)
        : value_(&value), pointer_(std::move(pointer)), source_(&source) {}

    [[nodiscard]] const nlohmann::json& value() const noexcept { return *value_; }
    [[nodiscard]] const std::string& pointer() const noexcept { return pointer_; }
    [[nodiscard]] const std::string& source() const noexcept { return *source_; }

    [[noreturn]] void fail(const std::string& detail) const { throw Error(*source_, pointer_, detail); }

    /// Requires an object whose keys are all in `allowed` ("description" and keys starting
    /// with '$' are always allowed).
    void expect_object(std::initializer_list<std::string_view> allowed) const;
    [[nodiscard]] bool has(std::string_view key) const;
    /// The member `key`; fails naming the key when it is missing.
    [[nodiscard]] JsonNode at(std::string_view key) const;
    [[nodiscard]] JsonNode at(std::size_t index) const;
    [[nodiscard]] std::size_t array_size() const;  // fails unless an array

    [[nodiscard]] std::string as_string() const;
    [[nodiscard]] double as_number() const;      // finite
    [[nodiscard]] int as_int(int min, int max) const;
    [[nodiscard]] bool as_bool() const;

    [[nodiscard]] std::string string_or(std::string_view key, std::string fallback) const;
    [[nodiscard]] bool bool_or(std::string_view key, bool fallback) const;

private:
    const nlohmann::json* value_;  // pointers, not references, so nodes can be reassigned
    std::string pointer_;
    const std::string* source_;
};

/// Parses JSON text; syntax errors become `Error(source, "line:column", ...)`.
[[nodiscard]] nlohmann::json parse_json(std::string_view text, const std::string& source);

/// The JSON type name used in messages ("a string", "an array", ...).
[[nodiscard]] std::string describe_type(const nlohmann::json& value);

}  // namespace fuzzy::detail
