#include "fuzzy/defuzzifier/weighted.hpp"

#include <limits>

namespace fuzzy {

double WeightedDefuzzifier::defuzzify(const FuzzyOutput& output, double, double) const noexcept {
    double weighted_sum = 0.0;
    double weight_sum = 0.0;
    for (const ActivatedTerm& activated : output.terms) {
        weighted_sum += activated.degree * activated.term->membership(0.0);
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
