#include "fuzzy/norm.hpp"

#include <algorithm>
#include <array>
#include <string>

#include "fuzzy/error.hpp"

namespace fuzzy {
namespace {

double minimum(double a, double b) noexcept { return std::min(a, b); }
double algebraic_product(double a, double b) noexcept { return a * b; }
double bounded_difference(double a, double b) noexcept { return std::max(0.0, a + b - 1.0); }
double drastic_product(double a, double b) noexcept { return std::max(a, b) == 1.0 ? std::min(a, b) : 0.0; }
double einstein_product(double a, double b) noexcept { return (a * b) / (2.0 - (a + b - a * b)); }
double hamacher_product(double a, double b) noexcept {
    return a + b == 0.0 ? 0.0 : (a * b) / (a + b - a * b);
}
double nilpotent_minimum(double a, double b) noexcept { return a + b > 1.0 ? std::min(a, b) : 0.0; }

double maximum(double a, double b) noexcept { return std::max(a, b); }
double algebraic_sum(double a, double b) noexcept { return a + b - a * b; }
double bounded_sum(double a, double b) noexcept { return std::min(1.0, a + b); }
double drastic_sum(double a, double b) noexcept { return std::min(a, b) == 0.0 ? std::max(a, b) : 1.0; }
double einstein_sum(double a, double b) noexcept { return (a + b) / (1.0 + a * b); }
double hamacher_sum(double a, double b) noexcept {
    return a * b == 1.0 ? 1.0 : (a + b - 2.0 * a * b) / (1.0 - a * b);
}
double nilpotent_maximum(double a, double b) noexcept { return a + b < 1.0 ? std::max(a, b) : 1.0; }
double normalized_sum(double a, double b) noexcept { return (a + b) / std::max(1.0, std::max(a, b)); }
double unbounded_sum(double a, double b) noexcept { return a + b; }

// Adding a norm: one function above and one line in a table below.
// Formulas and names as in fuzzylite 6 (and, for the common ones, MATLAB).
constexpr std::array kTNorms{
    TNorm{"Minimum", &minimum},
    TNorm{"AlgebraicProduct", &algebraic_product},
    TNorm{"BoundedDifference", &bounded_difference},
    TNorm{"DrasticProduct", &drastic_product},
    TNorm{"EinsteinProduct", &einstein_product},
    TNorm{"HamacherProduct", &hamacher_product},
    TNorm{"NilpotentMinimum", &nilpotent_minimum},
};
constexpr std::array kSNorms{
    SNorm{"Maximum", &maximum},
    SNorm{"AlgebraicSum", &algebraic_sum},
    SNorm{"BoundedSum", &bounded_sum},
    SNorm{"DrasticSum", &drastic_sum},
    SNorm{"EinsteinSum", &einstein_sum},
    SNorm{"HamacherSum", &hamacher_sum},
    SNorm{"NilpotentMaximum", &nilpotent_maximum},
    SNorm{"NormalizedSum", &normalized_sum},
    SNorm{"UnboundedSum", &unbounded_sum},
};

template <class Table>
auto find_in(const Table& table, std::string_view name, std::string_view what) {
    for (const auto& norm : table) {
        if (norm.name() == name) return norm;
    }
    std::string known;
    for (const auto& norm : table) known += (known.empty() ? "" : ", ") + std::string(norm.name());
    throw Error("", "", "unknown " + std::string(what) + " '" + std::string(name) +
                            "' (known: " + known + ")");
}

template <class Table>
std::vector<std::string_view> names_of(const Table& table) {
    std::vector<std::string_view> names;
    for (const auto& norm : table) names.push_back(norm.name());
    return names;
}

}  // namespace

TNorm TNorm::minimum() noexcept { return kTNorms[0]; }
TNorm TNorm::algebraic_product() noexcept { return kTNorms[1]; }
SNorm SNorm::maximum() noexcept { return kSNorms[0]; }
SNorm SNorm::algebraic_sum() noexcept { return kSNorms[1]; }

TNorm find_tnorm(std::string_view name) { return find_in(kTNorms, name, "t-norm"); }
SNorm find_snorm(std::string_view name) { return find_in(kSNorms, name, "s-norm"); }
std::vector<std::string_view> tnorm_names() { return names_of(kTNorms); }
std::vector<std::string_view> snorm_names() { return names_of(kSNorms); }

}  // namespace fuzzy
