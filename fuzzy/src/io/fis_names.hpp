#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fuzzy::detail {

// The names MATLAB, Octave's fuzzy-logic-toolkit and fuzzylite's FIS exporter use, shared
// by the FIS reader and writer so that what one reads the other writes back.

/// A FIS membership function type and the term it becomes.
struct FisMf {
    std::string_view fis;
    std::string_view ours;
    std::size_t parameters;
    std::string_view meaning;
};

inline constexpr std::array<FisMf, 23> kFisMfs = {{
    {"trimf", "Triangle", 3, "a b c"},
    {"trapmf", "Trapezoid", 4, "a b c d"},
    {"gaussmf", "Gaussian", 2, "sigma c"},
    {"gauss2mf", "GaussianProduct", 4, "sigma1 c1 sigma2 c2"},
    {"gbellmf", "Bell", 3, "a b c"},
    {"sigmf", "Sigmoid", 2, "a c"},
    {"dsigmf", "SigmoidDifference", 4, "a1 c1 a2 c2"},
    {"psigmf", "SigmoidProduct", 4, "a1 c1 a2 c2"},
    {"pimf", "PiShape", 4, "a b c d"},
    {"smf", "SShape", 2, "a b"},
    {"zmf", "ZShape", 2, "a b"},
    {"linsmf", "Ramp", 2, "a b"},
    {"linzmf", "Ramp", 2, "a b"},
    {"constant", "Constant", 1, "c"},
    {"linear", "Linear", 0, ""},
    // fuzzylite's extensions of the format.
    {"rampmf", "Ramp", 2, "start end"},
    {"rectmf", "Rectangle", 2, "start end"},
    {"discretemf", "Discrete", 0, "x1 y1 x2 y2 ..."},
    {"spikemf", "Spike", 2, "center width"},
    {"cosinemf", "Cosine", 2, "center width"},
    {"concavemf", "Concave", 2, "inflection end"},
    {"binarymf", "Binary", 2, "start direction"},
    {"function", "Function", 0, "a formula"},
}};

inline std::optional<FisMf> fis_mf(std::string_view name) {
    for (const FisMf& mf : kFisMfs) {
        if (mf.fis == name) return mf;
    }
    return std::nullopt;
}

inline std::string fis_mf_list() {
    std::string text;
    for (const FisMf& mf : kFisMfs) text += (text.empty() ? "" : ", ") + std::string(mf.fis);
    return text;
}

/// FIS parameter order -> our (fuzzylite's) parameter order.
inline std::vector<double> fis_to_ours(std::string_view fis, const std::vector<double>& p) {
    if (fis == "gaussmf") return {p[1], p[0]};
    if (fis == "gauss2mf") return {p[1], p[0], p[3], p[2]};
    if (fis == "gbellmf") return {p[2], p[0], p[1]};
    if (fis == "sigmf") return {p[1], p[0]};
    if (fis == "dsigmf" || fis == "psigmf") return {p[1], p[0], p[2], p[3]};
    if (fis == "linzmf") return {p[1], p[0]};  // falls from 1 at a to 0 at b
    return p;
}

/// Our term type and parameters -> FIS type and parameter order; empty type when FIS has none.
struct FisTerm {
    std::string type;
    std::vector<double> parameters;
};

inline FisTerm ours_to_fis(std::string_view ours, const std::vector<double>& p) {
    if (ours == "Triangle") return {"trimf", p};
    if (ours == "Trapezoid") return {"trapmf", p};
    if (ours == "Gaussian") return {"gaussmf", {p[1], p[0]}};
    if (ours == "GaussianProduct") return {"gauss2mf", {p[1], p[0], p[3], p[2]}};
    if (ours == "Bell") return {"gbellmf", {p[1], p[2], p[0]}};
    if (ours == "Sigmoid") return {"sigmf", {p[1], p[0]}};
    if (ours == "SigmoidDifference") return {"dsigmf", {p[1], p[0], p[2], p[3]}};
    if (ours == "SigmoidProduct") return {"psigmf", {p[1], p[0], p[2], p[3]}};
    if (ours == "PiShape") return {"pimf", p};
    if (ours == "SShape") return {"smf", p};
    if (ours == "ZShape") return {"zmf", p};
    if (ours == "Ramp") {
        if (p[0] <= p[1]) return {"linsmf", p};
        return {"linzmf", {p[1], p[0]}};
    }
    if (ours == "Constant") return {"constant", p};
    if (ours == "Linear") return {"linear", p};
    return {};
}

/// The same in fuzzylite's dialect, which has MF types of its own (its FisExporter's names).
inline FisTerm ours_to_fuzzylite_fis(std::string_view ours, const std::vector<double>& p) {
    if (ours == "Ramp") return {"rampmf", p};
    if (ours == "Rectangle") return {"rectmf", p};
    if (ours == "Discrete") return {"discretemf", p};
    if (ours == "Spike") return {"spikemf", p};
    if (ours == "Cosine") return {"cosinemf", p};
    if (ours == "Concave") return {"concavemf", p};
    if (ours == "Binary") return {"binarymf", p};
    return ours_to_fis(ours, p);
}

struct FisNorm {
    std::string_view fis;
    std::string_view ours;
};

// The first spelling of each of ours is the one the writer uses.
inline constexpr std::array<FisNorm, 9> kFisTNorms = {{
    {"min", "Minimum"},
    {"prod", "AlgebraicProduct"},
    {"algebraic_product", "AlgebraicProduct"},
    {"bounded_difference", "BoundedDifference"},
    {"drastic_product", "DrasticProduct"},
    {"einstein_product", "EinsteinProduct"},
    {"hamacher_product", "HamacherProduct"},
    {"nilpotent_minimum", "NilpotentMinimum"},
    {"product", "AlgebraicProduct"},
}};
inline constexpr std::array<FisNorm, 10> kFisSNorms = {{
    {"max", "Maximum"},
    {"probor", "AlgebraicSum"},
    {"algebraic_sum", "AlgebraicSum"},
    {"bounded_sum", "BoundedSum"},
    {"drastic_sum", "DrasticSum"},
    {"einstein_sum", "EinsteinSum"},
    {"hamacher_sum", "HamacherSum"},
    {"nilpotent_maximum", "NilpotentMaximum"},
    {"normalized_sum", "NormalizedSum"},
    {"sum", "UnboundedSum"},
}};

template <std::size_t N>
std::optional<std::string_view> fis_lookup(const std::array<FisNorm, N>& table, std::string_view name) {
    for (const FisNorm& norm : table) {
        if (norm.fis == name) return norm.ours;
    }
    return std::nullopt;
}

template <std::size_t N>
std::optional<std::string_view> fis_spelling(const std::array<FisNorm, N>& table, std::string_view ours) {
    for (const FisNorm& norm : table) {
        if (norm.ours == ours) return norm.fis;
    }
    return std::nullopt;
}

template <std::size_t N>
std::string fis_list(const std::array<FisNorm, N>& table) {
    std::string text;
    for (std::size_t i = 2; i < N; ++i) {
        if (table[i].fis == "product" || table[i].fis == "sum") continue;
        text += (text.empty() ? "" : ", ") + std::string(table[i].fis);
    }
    return text;
}

inline std::optional<std::string_view> fis_tnorm(std::string_view name) { return fis_lookup(kFisTNorms, name); }
inline std::optional<std::string_view> fis_snorm(std::string_view name) { return fis_lookup(kFisSNorms, name); }
inline std::string fis_tnorm_list() { return fis_list(kFisTNorms); }
inline std::string fis_snorm_list() { return fis_list(kFisSNorms); }

inline constexpr std::array<FisNorm, 7> kFisDefuzzifiers = {{
    {"centroid", "Centroid"},
    {"bisector", "Bisector"},
    {"mom", "MeanOfMaximum"},
    {"lom", "LargestOfMaximum"},
    {"som", "SmallestOfMaximum"},
    {"wtaver", "WeightedAverage"},
    {"wtsum", "WeightedSum"},
}};

inline std::optional<std::string_view> fis_defuzzifier(std::string_view name) {
    return fis_lookup(kFisDefuzzifiers, name);
}

}  // namespace fuzzy::detail
