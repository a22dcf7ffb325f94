#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace fuzzy {

/// A binary fuzzy operator (t-norm or s-norm) as a small value type: a name plus a function.
///
/// Norms are plain function pointers so that evaluation can call them without virtual dispatch
/// and engines stay cheap to copy. Add a new one with one function and one registry line in
/// `src/norm.cpp`.
class Norm {
public:
    using Function = double (*)(double, double) noexcept;

    constexpr Norm(std::string_view name, Function function) noexcept
        : name_(name), function_(function) {}

    [[nodiscard]] constexpr std::string_view name() const noexcept { return name_; }
    [[nodiscard]] double operator()(double a, double b) const noexcept { return function_(a, b); }
    [[nodiscard]] constexpr Function function() const noexcept { return function_; }
    friend bool operator==(const Norm& a, const Norm& b) noexcept {
        return a.function_ == b.function_;
    }

private:
    std::string_view name_;
    Function function_;
};

/// A t-norm: used for conjunction ("and") and implication.
struct TNorm : Norm {
    using Norm::Norm;
    /// min(a, b)
    [[nodiscard]] static TNorm minimum() noexcept;
    /// a * b
    [[nodiscard]] static TNorm algebraic_product() noexcept;
};

/// An s-norm: used for disjunction ("or") and aggregation.
struct SNorm : Norm {
    using Norm::Norm;
    /// max(a, b)
    [[nodiscard]] static SNorm maximum() noexcept;
    /// a + b - a * b
    [[nodiscard]] static SNorm algebraic_sum() noexcept;
};

/// Looks up a t-norm by its rule-file name ("Minimum", "AlgebraicProduct", ...).
/// Throws `fuzzy::Error` listing the known names when there is none.
[[nodiscard]] TNorm find_tnorm(std::string_view name);
/// Looks up an s-norm by its rule-file name ("Maximum", "AlgebraicSum", ...).
[[nodiscard]] SNorm find_snorm(std::string_view name);
[[nodiscard]] std::vector<std::string_view> tnorm_names();
[[nodiscard]] std::vector<std::string_view> snorm_names();

}  // namespace fuzzy
