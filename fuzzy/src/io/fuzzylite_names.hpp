#pragma once

#include <array>
#include <string_view>

namespace fuzzy::detail {

// fuzzylite 6's class names, shared by the FLL reader (to tell "not supported yet" from
// "unknown") and the FLL writer (to refuse writing what fuzzylite cannot read).
inline constexpr std::array<std::string_view, 7> kFuzzyliteTNorms = {
    "Minimum",         "AlgebraicProduct", "BoundedDifference", "DrasticProduct",
    "EinsteinProduct", "HamacherProduct",  "NilpotentMinimum"};
inline constexpr std::array<std::string_view, 9> kFuzzyliteSNorms = {
    "Maximum",     "AlgebraicSum",     "BoundedSum",    "DrasticSum",  "EinsteinSum",
    "HamacherSum", "NilpotentMaximum", "NormalizedSum", "UnboundedSum"};

}  // namespace fuzzy::detail
