#include "fuzzy/defuzzifier/weighted.hpp"

#include <limits>

namespace fuzzy {

double WeightedDefuzzifier::defuzzify(const FuzzyOutput& output, double minimum, double maximum) const noexcept {
    double weighted_sum = 0.0;
    double weight_sum = 0.0;
    for (const ActivatedTerm& activated : output.terms) {
        const double z = mode_ == WeightedMode::tsukamoto
                             ? activated.term->tsukamoto(activated.degree, minimum, maximum)
                             : activated.term->membership(0.0);
        weighted_sum += activated.degree * z;
        weight_sum += activated.degree;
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
