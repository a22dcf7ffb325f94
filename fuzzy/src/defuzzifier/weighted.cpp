#include "fuzzy/defuzzifier/weighted.hpp"

#include <cmath>
#include <limits>
#include <span>

namespace fuzzy {

double WeightedDefuzzifier::defuzzify(const FuzzyOutput& output, double minimum, double maximum) const noexcept {
    double weighted_sum = 0.0;
    double weight_sum = 0.0;
    const auto value_of = [&](const ActivatedTerm& activated) {
        return mode_ == WeightedMode::tsukamoto ? activated.term->tsukamoto(activated.degree, minimum, maximum)
                                                : activated.term->membership(0.0);
    };
    if (!merge_) {
        for (const ActivatedTerm& activated : output.terms) {
            weighted_sum += activated.degree * value_of(activated);
            weight_sum += activated.degree;
        }
        return combine(weighted_sum, weight_sum);
    }
    // Off the engine's path (which sorts in its workspace): quadratic, but allocation-free.
    const std::span<const ActivatedTerm> terms = output.terms;
    for (std::size_t i = 0; i < terms.size(); ++i) {
        const double z = value_of(terms[i]);
        if (std::isnan(z)) return z;
        bool seen = false;
        for (std::size_t j = 0; j < i && !seen; ++j) seen = value_of(terms[j]) == z;
        if (seen) continue;
        double weight = terms[i].degree;
        for (std::size_t j = i + 1; j < terms.size(); ++j) {
            if (value_of(terms[j]) == z) weight = (*merge_)(weight, terms[j].degree);
        }
        weighted_sum += z * weight;
        weight_sum += weight;
    }
    return combine(weighted_sum, weight_sum);
}

double WeightedAverage::combine(double weighted_sum, double weight_sum) const noexcept {
    if (!(weight_sum > 0.0)) return std::numeric_limits<double>::quiet_NaN();
    return weighted_sum / weight_sum;
}

double WeightedSum::combine(double weighted_sum, double weight_sum) const noexcept {
    if (!(weight_sum > 0.0)) return std::numeric_limits<double>::quiet_NaN();
    return weighted_sum;
}

}  // namespace fuzzy
