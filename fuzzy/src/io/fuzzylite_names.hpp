#pragma once

#include <array>
#include <cstddef>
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

// fuzzylite's activation classes besides General, its defuzzifiers by kind, and its 21 term
// classes, shared by the FLL and FCL readers.
inline constexpr std::array<std::string_view, 6> kFuzzyliteActivations = {
    "First", "Last", "Highest", "Lowest", "Proportional", "Threshold"};
inline constexpr std::array<std::string_view, 5> kIntegralDefuzzifiers = {
    "Centroid", "Bisector", "MeanOfMaximum", "SmallestOfMaximum", "LargestOfMaximum"};
inline constexpr std::array<std::string_view, 2> kWeightedDefuzzifiers = {"WeightedAverage",
                                                                   "WeightedSum"};

/// A fuzzylite term class and how its FLL parameters split into shape and height.
struct FuzzyliteTerm {
    std::string_view name;
    /// Shape parameters; an extra one is the height. 0: any count (Discrete, Linear, Function).
    std::size_t parameters;
    std::string_view meaning;
};

inline constexpr std::array<FuzzyliteTerm, 21> kFuzzyliteTerms = {{
    {"Bell", 3, "center width slope"},
    {"Binary", 2, "start direction"},
    {"Concave", 2, "inflection end"},
    {"Constant", 1, "value"},
    {"Cosine", 2, "center width"},
    {"Discrete", 0, "x y pairs"},
    {"Function", 0, "a formula"},
    {"Gaussian", 2, "mean standardDeviation"},
    {"GaussianProduct", 4, "meanA standardDeviationA meanB standardDeviationB"},
    {"Linear", 0, "one coefficient per input, then a constant"},
    {"PiShape", 4, "bottomLeft topLeft topRight bottomRight"},
    {"Ramp", 2, "start end"},
    {"Rectangle", 2, "start end"},
    {"SShape", 2, "start end"},
    {"Sigmoid", 2, "inflection slope"},
    {"SigmoidDifference", 4, "left rising falling right"},
    {"SigmoidProduct", 4, "left rising falling right"},
    {"Spike", 2, "center width"},
    {"Trapezoid", 4, "vertexA vertexB vertexC vertexD"},
    {"Triangle", 3, "vertexA vertexB vertexC"},
    {"ZShape", 2, "start end"},
}};

}  // namespace fuzzy::detail
