#pragma once

#include <cmath>
#include <span>
#include <string>
#include <string_view>

#include "fuzzy/error.hpp"

namespace fuzzy::detail {

/// Throws a location-less Error; the loader adds the file and JSON pointer.
[[noreturn]] inline void parameter_error(std::string detail) {
    throw Error("", "", std::move(detail));
}

/// Checks that a term got exactly `count` finite parameters named `names` ("a b c").
inline void expect_parameters(std::string_view type, std::span<const double> parameters,
                              std::size_t count, std::string_view names) {
    if (parameters.size() != count) {
        parameter_error(std::string(type) + " expects " + std::to_string(count) +
                        " parameters (" + std::string(names) + "), got " +
                        std::to_string(parameters.size()));
    }
    for (double p : parameters) {
        if (!std::isfinite(p)) {
            parameter_error(std::string(type) + " parameters must be finite numbers");
        }
    }
}

}  // namespace fuzzy::detail
