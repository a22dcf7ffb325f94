#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/fuzzylite_names.hpp"

namespace fuzzy::detail {

/// A term's parameters as fuzzylite reads them in FLL and FCL, split into its shape's and its
/// height; `error` is non-empty when their count does not fit the term.
struct FuzzyliteParameters {
    std::vector<double> shape;
    double height = 1.0;
    std::string error;
    /// The parameter the error is about; none: the list as a whole.
    std::optional<std::size_t> error_parameter;
};

/// fuzzylite's rule: one extra last parameter is the height, except for a Constant (which has
/// none); a Discrete's odd last value is its height; a Linear multiplies its first
/// coefficients with the inputs in order and adds the last one as a constant only when there
/// is one more than there are inputs, missing coefficients counting as 0 (the padding below).
inline FuzzyliteParameters split_fuzzylite_parameters(const FuzzyliteTerm& term, std::vector<double> values,
                                                      std::size_t input_count) {
    FuzzyliteParameters result;
    const std::string name(term.name);
    if (name == "Constant") {
        if (values.size() != 1) {
            result.error = "Constant expects one value (fuzzylite's Constant has no height), got " + std::to_string(values.size());
        }
    } else if (name == "Linear") {
        if (values.size() > input_count + 1) {
            result.error = "Linear expects at most " + std::to_string(input_count + 1) +
                           " coefficients (one per input, then a constant), got " + std::to_string(values.size());
            result.error_parameter = input_count + 1;
        } else if (values.size() <= input_count) {
            values.resize(input_count, 0.0);
            values.push_back(0.0);
        }
    } else if (name == "Discrete") {
        if (values.size() % 2 == 1) {
            result.height = values.back();
            values.pop_back();
        }
    } else if (values.size() == term.parameters + 1) {
        result.height = values.back();
        values.pop_back();
    } else if (values.size() != term.parameters) {
        result.error = name + " expects " + std::to_string(term.parameters) + " parameters (" + std::string(term.meaning) +
                       ") and an optional height, got " + std::to_string(values.size());
    }
    result.shape = std::move(values);
    return result;
}

}  // namespace fuzzy::detail
