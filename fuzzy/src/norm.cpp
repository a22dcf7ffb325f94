#include "fuzzy/norm.hpp"

#include <algorithm>
#include <array>
#include <string>

#include "fuzzy/error.hpp"

namespace fuzzy {
namespace {

double minimum(double a, double b) noexcept { return std::min(a, b); }
double algebraic_product(double a, double b) noexcept { return a * b; }
double maximum(double a, double b) noexcept { return std::max(a, b); }
double algebraic_sum(double a, double b) noexcept { return a + b - a * b; }

// Adding a norm: one function above and one line in a table below.
constexpr std::array kTNorms{
    TNorm{"Minimum", &minimum},
    TNorm{"AlgebraicProduct", &algebraic_product},
};
constexpr std::array kSNorms{
    SNorm{"Maximum", &maximum},
    SNorm{"AlgebraicSum", &algebraic_sum},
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
