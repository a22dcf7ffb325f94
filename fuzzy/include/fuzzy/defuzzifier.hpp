#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "fuzzy/fuzzy_output.hpp"
#include "fuzzy/norm.hpp"

namespace fuzzy {

/// Where a sampling defuzzifier evaluates the aggregated set over [min, max] with N samples.
enum class Sampling {
    /// x_i = min + (i + 0.5)(max - min)/N, each sample weighing the same: fuzzylite's way.
    midpoints,
    /// x_i = min + i (max - min)/(N - 1), integrated by the trapezoid rule: MATLAB's and
    /// Octave's way (`linspace(min, max, N)` and `trapz`).
    endpoints,
};

/// Turns an aggregated fuzzy set (Mamdani) or a set of weighted crisp values (Sugeno) into
/// one crisp number.
class Defuzzifier {
public:
    Defuzzifier() = default;
    Defuzzifier(const Defuzzifier&) = delete;
    Defuzzifier& operator=(const Defuzzifier&) = delete;
    virtual ~Defuzzifier() = default;

    /// The type name used in rule files ("Centroid", "WeightedAverage", ...).
    [[nodiscard]] virtual std::string_view type_name() const noexcept = 0;
    /// True for WeightedAverage / WeightedSum, which combine Sugeno consequent values.
    [[nodiscard]] virtual bool is_weighted() const noexcept { return false; }
    /// Number of samples for integrating defuzzifiers; 0 for exact integration and for the
    /// weighted (Sugeno) ones.
    [[nodiscard]] virtual int resolution() const noexcept { return 0; }
    /// Where the samples lie when sampling (midpoints unless built with endpoints).
    [[nodiscard]] virtual Sampling sampling() const noexcept { return Sampling::midpoints; }

    /// Mamdani: the crisp value of `output` over [minimum, maximum]. NaN when the set is empty.
    [[nodiscard]] virtual double defuzzify(const FuzzyOutput& output, double minimum,
                                           double maximum) const noexcept = 0;
};

/// How a weighted defuzzifier turns a fired consequent into its crisp value z.
enum class WeightedMode {
    /// z is the Sugeno term's value (Constant, Linear, Function).
    takagi_sugeno,
    /// z is the x at which the monotonic term reaches the rule's degree (`Term::tsukamoto`).
    tsukamoto,
};

/// A weighted defuzzifier combines (weight, value) pairs of fired Sugeno or Tsukamoto rules.
class WeightedDefuzzifier : public Defuzzifier {
public:
    /// `merge`: see `merge()`.
    explicit WeightedDefuzzifier(WeightedMode mode = WeightedMode::takagi_sugeno,
                                 std::optional<SNorm> merge = std::nullopt) noexcept
        : mode_(mode), merge_(merge) {}
    /// Whether consequent values are Sugeno values or Tsukamoto inverses.
    [[nodiscard]] WeightedMode mode() const noexcept { return mode_; }
    /// When set, fired consequents with equal values z are merged before combining: their
    /// weights are combined with this s-norm into one (z, w) pair. This is how Octave's
    /// fuzzy-logic-toolkit applies a Sugeno FIS's AggMethod ('max' keeps the strongest of the
    /// rules that agree); MATLAB and fuzzylite do not merge (unset, the default).
    [[nodiscard]] const std::optional<SNorm>& merge() const noexcept { return merge_; }
    [[nodiscard]] bool is_weighted() const noexcept final { return true; }
    /// Combines sum(w * z) and sum(w) into the crisp value; NaN when nothing fired.
    [[nodiscard]] virtual double combine(double weighted_sum, double weight_sum) const noexcept = 0;
    /// Mamdani-style call: treats each activated term's membership(0) as its value z (exact
    /// for Constant terms), or its Tsukamoto inverse; the engine calls combine() directly instead.
    [[nodiscard]] double defuzzify(const FuzzyOutput& output, double minimum,
                                   double maximum) const noexcept override;

private:
    WeightedMode mode_;
    std::optional<SNorm> merge_;
};

/// Builds a defuzzifier from its rule-file name. `resolution` is used by the integrating
/// ones (Centroid, Bisector, *OfMaximum); 0 asks for exact integration where possible (see
/// IntegralDefuzzifier). Throws `fuzzy::Error` listing the known names.
[[nodiscard]] std::shared_ptr<const Defuzzifier> make_defuzzifier(std::string_view type,
                                                                  int resolution);
/// Same, with the sample placement of the integrating ones. Endpoints sampling needs a
/// resolution of at least 2 (it is a sampling mode, so it never integrates exactly).
[[nodiscard]] std::shared_ptr<const Defuzzifier> make_defuzzifier(std::string_view type,
                                                                  int resolution,
                                                                  Sampling sampling);
[[nodiscard]] std::vector<std::string_view> defuzzifier_names();

/// The sample count used when sampling is needed and none is given (fuzzylite's default is
/// 100; 1000 keeps the sampling error of a centroid near 1e-6 of the range for typical shapes).
inline constexpr int kDefaultResolution = 1000;

}  // namespace fuzzy
