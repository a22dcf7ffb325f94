#include "number_text.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <system_error>

namespace fuzzy::detail {

std::string shortest_text(double value) {
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    std::array<char, 64> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    if (result.ec != std::errc{}) return "nan";  // cannot happen: 64 characters always suffice
    return {buffer.data(), result.ptr};
}

std::string shortest_texts(std::span<const double> values) {
    std::string text;
    for (const double value : values) {
        if (!text.empty()) text += ' ';
        text += shortest_text(value);
    }
    return text;
}

}  // namespace fuzzy::detail
