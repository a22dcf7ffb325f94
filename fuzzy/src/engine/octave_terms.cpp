// Octave's MF arithmetic (octave_terms.hpp). Each formula is the toolkit's .m file's
// expression in its order of operations; the comments quote them.

#include "engine/octave_terms.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>
#include <vector>

#include "io/fis_names.hpp"

namespace fuzzy::detail {
namespace {

// std::pow called as Octave's `^` and `.^` call it, with the exponent as a run-time value:
// with a constant 2.0 the compiler writes mu * mu, which is not always pow's result. A
// volatile copy keeps any compiler from folding it (GCC's noipa attribute did that for GCC
// only; clang ignored it with a warning).
double octave_pow(double mu, double exponent) noexcept {
    const volatile double run_time_exponent = exponent;
    return std::pow(mu, run_time_exponent);
}
double pow_half(double mu) noexcept { return octave_pow(mu, 0.5); }
double pow_two(double mu) noexcept { return octave_pow(mu, 2.0); }
double pow_three(double mu) noexcept { return octave_pow(mu, 3.0); }
double pow_four(double mu) noexcept { return octave_pow(mu, 4.0); }
double pow_quarter(double mu) noexcept { return octave_pow(mu, 0.25); }
double pow_third(double mu) noexcept { return octave_pow(mu, 1.0 / 3.0); }

enum class Kind { trimf, trapmf, gaussmf, gauss2mf, gbellmf, sigmf, dsigmf, psigmf, pimf, smf, zmf };

// 1 / (1 + exp (-a * (x - c))): sigmf.m, and the halves of dsigmf.m and psigmf.m.
double sigmoid(double a, double c, double x) noexcept { return 1.0 / (1.0 + std::exp(-a * (x - c))); }

class OctaveTerm final : public Term {
public:
    OctaveTerm(std::shared_ptr<const Term> inner, Kind kind, const std::vector<double>& fis) noexcept
        : inner_(std::move(inner)), kind_(kind) {
        std::copy_n(fis.begin(), std::min(fis.size(), p_.size()), p_.begin());
    }

    std::string_view type_name() const noexcept override { return inner_->type_name(); }
    std::vector<double> parameters() const override { return inner_->parameters(); }
    double fuzzylite_membership(double x) const noexcept override { return inner_->fuzzylite_membership(x); }
    bool is_monotonic() const noexcept override { return inner_->is_monotonic(); }
    double tsukamoto(double degree, double minimum, double maximum) const noexcept override {
        return inner_->tsukamoto(degree, minimum, maximum);
    }

    double membership(double x) const noexcept override {
        const auto& p = p_;
        switch (kind_) {
            case Kind::trimf:  // max (0, min (min (1, (x - a) / b_minus_a), (c - x) / c_minus_b))
                return std::max(0.0, std::min(std::min(1.0, (x - p[0]) / (p[1] - p[0])), (p[2] - x) / (p[2] - p[1])));
            case Kind::trapmf:  // max (0, min (min (1, (x - a) / b_minus_a), (d - x) / d_minus_c))
                return std::max(0.0, std::min(std::min(1.0, (x - p[0]) / (p[1] - p[0])), (p[3] - x) / (p[3] - p[2])));
            case Kind::gaussmf:  // exp ((-(x - c)^2) / (2 * sig^2))
                return gauss(p[0], p[1], x);
            case Kind::gauss2mf: {  // f1 .* f2, f1 = exp(...) left of c1 else 1, f2 = 1 left of c2 else exp(...)
                const double f1 = x <= p[1] ? gauss(p[0], p[1], x) : 1.0;
                const double f2 = x <= p[3] ? 1.0 : gauss(p[2], p[3], x);
                return f1 * f2;
            }
            case Kind::gbellmf:  // 1 / (1 + (abs ((x - c) / a))^(2 * b))
                return 1.0 / (1.0 + octave_pow(std::abs((x - p[2]) / p[0]), 2.0 * p[1]));
            case Kind::sigmf:
                return sigmoid(p[0], p[1], x);
            case Kind::dsigmf:  // max (0, min (1, s1 - s2))
                return std::max(0.0, std::min(1.0, sigmoid(p[0], p[1], x) - sigmoid(p[2], p[3], x)));
            case Kind::psigmf:  // 1 / (1 + exp (...)) * 1 / (1 + exp (...)), left to right: (s1 * 1) / (1 + e2)
                return sigmoid(p[0], p[1], x) * 1.0 / (1.0 + std::exp(-p[2] * (x - p[3])));
            case Kind::pimf:
                return pi_shape(x);
            case Kind::smf:
                return s_shape(p[0], p[1], x);
            case Kind::zmf: {
                const double a = p[0], b = p[1], ave = (a + b) / 2.0, width = b - a;
                if (x <= a) return 1.0;
                if (x <= ave) return 1.0 - 2.0 * square((x - a) / width);
                if (x < b) return 2.0 * square((x - b) / width);
                return 0.0;
            }
        }
        return inner_->membership(x);
    }

private:
    static double square(double v) noexcept { return pow_two(v); }  // Octave's v^2
    static double gauss(double sig, double c, double x) noexcept {
        return std::exp((-square(x - c)) / (2.0 * square(sig)));
    }
    static double s_shape(double a, double b, double x) noexcept {
        const double ave = (a + b) / 2.0, width = b - a;
        if (x <= a) return 0.0;
        if (x <= ave) return 2.0 * square((x - a) / width);
        if (x < b) return 1.0 - 2.0 * square((x - b) / width);
        return 1.0;
    }
    double pi_shape(double x) const noexcept {
        const double a = p_[0], b = p_[1], c = p_[2], d = p_[3];
        const double ab = (a + b) / 2.0, ba = b - a, cd = (c + d) / 2.0, dc = d - c;
        if (x <= a) return 0.0;
        if (x <= ab) return 2.0 * square((x - a) / ba);
        if (x < b) return 1.0 - 2.0 * square((x - b) / ba);
        if (x <= c) return 1.0;
        if (x <= cd) return 1.0 - 2.0 * square((x - c) / dc);
        if (x < d) return 2.0 * square((x - d) / dc);
        return 0.0;
    }

    std::shared_ptr<const Term> inner_;
    Kind kind_;
    std::array<double, 4> p_{};  // the FIS parameters, in the FIS file's order
};

}  // namespace

std::vector<Hedge::Function> octave_hedges(const std::vector<Hedge>& hedges) {
    // Powers as (numerator, denominator) so that products stay exact: very 2/1, somewhat 1/2,
    // cubed 3/1, cube_root 1/3.
    int numerator = 1, denominator = 1;
    std::size_t powers = 0;
    for (const Hedge& hedge : hedges) {
        const std::string_view name = hedge.name();
        if (name == "very") numerator *= 2;
        else if (name == "somewhat") denominator *= 2;
        else if (name == "cubed") numerator *= 3;
        else if (name == "cube_root") denominator *= 3;
        else break;
        ++powers;
    }
    std::vector<Hedge::Function> functions;
    Hedge::Function power = nullptr;
    if (powers > 0) {
        if (numerator == 1 && denominator == 2) power = &pow_half;
        else if (numerator == 2 && denominator == 1) power = &pow_two;
        else if (numerator == 3 && denominator == 1) power = &pow_three;
        else if (numerator == 4 && denominator == 1) power = &pow_four;
        else if (numerator == 1 && denominator == 4) power = &pow_quarter;
        else if (numerator == 1 && denominator == 3) power = &pow_third;
    }
    std::size_t k = 0;
    if (power != nullptr) {
        functions.push_back(power);
        k = powers;
    }
    for (; k < hedges.size(); ++k) functions.push_back(hedges[k].function());
    return functions;
}

std::shared_ptr<const Term> octave_term(const std::shared_ptr<const Term>& term) {
    if (!term || term->is_sugeno() || term->height() != 1.0) return term;
    const FisTerm fis = ours_to_fis(term->type_name(), term->parameters());
    static constexpr std::array<std::pair<std::string_view, Kind>, 11> kKinds{{
        {"trimf", Kind::trimf}, {"trapmf", Kind::trapmf}, {"gaussmf", Kind::gaussmf},
        {"gauss2mf", Kind::gauss2mf}, {"gbellmf", Kind::gbellmf}, {"sigmf", Kind::sigmf},
        {"dsigmf", Kind::dsigmf}, {"psigmf", Kind::psigmf}, {"pimf", Kind::pimf},
        {"smf", Kind::smf}, {"zmf", Kind::zmf},
    }};
    for (const auto& [name, kind] : kKinds) {
        if (fis.type == name) return std::make_shared<OctaveTerm>(term, kind, fis.parameters);
    }
    return term;
}

}  // namespace fuzzy::detail
