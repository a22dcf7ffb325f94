// The evaluation of an engine with fuzzylite semantics (fuzzy/semantics.hpp): fuzzylite 6's
// Engine::process() step by step over the compiled plan, whose norms and hedges are already
// fuzzylite's (compile_plan). Written from fuzzylite's documented algorithms; it shares the
// antecedent code, consequent hedging and Sugeno values with the library's own path, and
// nothing of the own path depends on it (Engine::evaluate branches once, before any loop).

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/evaluation.hpp"
#include "term/fuzzylite_epsilon.hpp"

namespace fuzzy {

using Plan = Engine::Plan;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// fl::Op::bound: NaN passes.
double bound(double x, double minimum, double maximum) noexcept {
    if (x > maximum) return maximum;
    if (x < minimum) return minimum;
    return x;
}

bool passes(Activation::Comparison comparison, double degree, double threshold) noexcept {
    using detail::fuzzylite_equal;
    switch (comparison) {
        case Activation::Comparison::less: return detail::fuzzylite_less(degree, threshold);
        case Activation::Comparison::less_or_equal: return detail::fuzzylite_less_equal(degree, threshold);
        case Activation::Comparison::equal: return fuzzylite_equal(degree, threshold);
        case Activation::Comparison::not_equal: return !fuzzylite_equal(degree, threshold);
        case Activation::Comparison::greater_or_equal: return detail::fuzzylite_greater_equal(degree, threshold);
        case Activation::Comparison::greater: return detail::fuzzylite_greater(degree, threshold);
    }
    return false;
}

// The aggregated fuzzy set of a Mamdani output as fuzzylite's Aggregated::membership: from 0,
// every fired consequent in firing order, implication(term(x), degree).
struct AggregatedSet {
    const ActivatedTerm* terms;
    std::size_t count;
    Norm::Function aggregation;
    double operator()(double x) const noexcept {
        double mu = 0.0;
        for (std::size_t k = 0; k < count; ++k) {
            mu = aggregation(mu, terms[k].implication(terms[k].term->fuzzylite_membership(x), terms[k].degree));
        }
        return mu;
    }
};

// fuzzylite's integral defuzzifiers over midpoint samples, with its 1e-6 comparisons.
template <class Set>
double centroid(const Set& set, double minimum, double maximum, int resolution) noexcept {
    const double dx = (maximum - minimum) / resolution;
    double area = 0.0;
    double moment = 0.0;
    for (int i = 0; i < resolution; ++i) {
        const double x = minimum + (i + 0.5) * dx;
        const double y = set(x);
        moment += y * x;
        area += y;
    }
    return moment / area;
}

// Samples are added from whichever end has the smaller area so far (the left one on a tie
// within 1e-6); the two last samples are then averaged, each weighted by the other side's area.
template <class Set>
double bisector(const Set& set, double minimum, double maximum, int resolution) noexcept {
    const double dx = (maximum - minimum) / resolution;
    int left = 0;
    int right = 0;
    double left_area = 0.0;
    double right_area = 0.0;
    double x_left = minimum;
    double x_right = maximum;
    for (int counter = resolution; counter-- > 0;) {
        if (detail::fuzzylite_less_equal(left_area, right_area)) {
            x_left = minimum + (left + 0.5) * dx;
            left_area += set(x_left);
            ++left;
        } else {
            x_right = maximum - (right + 0.5) * dx;
            right_area += set(x_right);
            ++right;
        }
    }
    return (left_area * x_right + right_area * x_left) / (left_area + right_area);
}

template <class Set>
double smallest_of_maximum(const Set& set, double minimum, double maximum, int resolution) noexcept {
    const double dx = (maximum - minimum) / resolution;
    double y_max = -1.0;
    double x_smallest = minimum;
    for (int i = 0; i < resolution; ++i) {
        const double x = minimum + (i + 0.5) * dx;
        const double y = set(x);
        if (detail::fuzzylite_greater(y, y_max)) {
            x_smallest = x;
            y_max = y;
        }
    }
    return x_smallest;
}

// The middle of the first plateau of the highest value (within 1e-6) met left to right.
template <class Set>
double mean_of_maximum(const Set& set, double minimum, double maximum, int resolution) noexcept {
    const double dx = (maximum - minimum) / resolution;
    double y_max = -1.0;
    double x_smallest = minimum;
    double x_largest = maximum;
    bool same_plateau = false;
    for (int i = 0; i < resolution; ++i) {
        const double x = minimum + (i + 0.5) * dx;
        const double y = set(x);
        if (detail::fuzzylite_greater(y, y_max)) {
            y_max = y;
            x_smallest = x;
            x_largest = x;
            same_plateau = true;
        } else if (same_plateau && detail::fuzzylite_equal(y, y_max)) {
            x_largest = x;
        } else if (detail::fuzzylite_less(y, y_max)) {
            same_plateau = false;
        }
    }
    return 0.5 * (x_largest + x_smallest);
}

// Every sample within 1e-6 of the highest so far becomes the new highest, so the answer
// drifts right along a top that rises or falls by less than 1e-6 per sample.
template <class Set>
double largest_of_maximum(const Set& set, double minimum, double maximum, int resolution) noexcept {
    const double dx = (maximum - minimum) / resolution;
    double y_max = -1.0;
    double x_largest = maximum;
    for (int i = 0; i < resolution; ++i) {
        const double x = minimum + (i + 0.5) * dx;
        const double y = set(x);
        if (detail::fuzzylite_greater_equal(y, y_max)) {
            y_max = y;
            x_largest = x;
        }
    }
    return x_largest;
}

}  // namespace

void Evaluation::fire_fuzzylite(const Plan::Block& block, const Plan::CompiledRule& rule,
                                double activation) const noexcept {
    // Rule::trigger: only a degree above 0 by more than 1e-6 fires, after the weight.
    if (!detail::fuzzylite_greater(activation, 0.0)) return;
    for (std::uint32_t c = rule.consequent_begin; c < rule.consequent_end; ++c) {
        const Plan::Consequent& consequent = plan.consequents[c];
        const double degree = consequent_degree(consequent, activation);
        const Plan::Output& output = plan.outputs[consequent.output];
        // Consequent::modify adds the term whatever its hedged degree, 0 and NaN included:
        // the output then counts as fired.
        std::size_t& count = workspace.activated_counts_[consequent.output];
        workspace.activated_[output.activated_begin + count++] = ActivatedTerm{consequent.term, degree, block.implication};
        if (!plan.chained) continue;
        // Aggregated::activationDegree: the output's aggregation over the term's activations
        // so far (a sum for weighted outputs, which aggregate with none).
        double& recorded = workspace.term_activation_[consequent.term_slot];
        recorded = output.weighted != nullptr ? recorded + degree : output.aggregation(recorded, degree);
    }
}

void Evaluation::run_fuzzylite_block(const Plan::Block& block, FiredCallback on_fired, void* context) const noexcept {
    const Activation& activation = block.activation;
    const auto degree_of = [&](std::uint32_t r) {
        const Plan::CompiledRule& rule = plan.rules[r];
        return rule.weight * antecedent(block, rule);
    };
    const auto fire = [&](std::uint32_t r, double degree) {
        // The same test as Rule::trigger in fire_fuzzylite(): only what fires is reported.
        if (on_fired != nullptr && detail::fuzzylite_greater(degree, 0.0)) on_fired(context, r, degree);
        fire_fuzzylite(block, plan.rules[r], degree);
    };
    switch (activation.method) {
        case Activation::Method::general:
            for (std::uint32_t r = block.rule_begin; r < block.rule_end; ++r) fire(r, degree_of(r));
            return;
        case Activation::Method::threshold:
            for (std::uint32_t r = block.rule_begin; r < block.rule_end; ++r) {
                const double degree = degree_of(r);
                if (passes(activation.comparison, degree, activation.threshold)) fire(r, degree);
            }
            return;
        case Activation::Method::first:
        case Activation::Method::last: {
            int fired = 0;
            const bool first = activation.method == Activation::Method::first;
            const std::uint32_t count = block.rule_end - block.rule_begin;
            for (std::uint32_t i = 0; i < count; ++i) {
                const std::uint32_t r = first ? block.rule_begin + i : block.rule_end - 1 - i;
                const double degree = degree_of(r);  // every rule, as fuzzylite (chaining sees it)
                if (fired < activation.rules && detail::fuzzylite_greater(degree, 0.0) &&
                    detail::fuzzylite_greater_equal(degree, activation.threshold)) {
                    fire(r, degree);
                    ++fired;
                }
            }
            return;
        }
        case Activation::Method::proportional: {
            double* degrees = workspace.rule_degrees_.data();
            const std::uint32_t count = block.rule_end - block.rule_begin;
            double sum = 0.0;
            for (std::uint32_t i = 0; i < count; ++i) {
                degrees[i] = degree_of(block.rule_begin + i);
                sum += degrees[i];
            }
            for (std::uint32_t i = 0; i < count; ++i) fire(block.rule_begin + i, degrees[i] / sum);
            return;
        }
        case Activation::Method::highest:
        case Activation::Method::lowest:
            break;
    }
    // Highest and Lowest: fuzzylite pushes the rules with a degree above 0 (by 1e-6) on a
    // std::priority_queue and fires from its top. The same heap operations on the same
    // comparisons pop ties in the same order.
    double* degrees = workspace.rule_degrees_.data();
    std::size_t* heap = workspace.rule_order_.data();
    const bool highest = activation.method == Activation::Method::highest;
    const auto below = [degrees, highest](std::size_t a, std::size_t b) {
        return highest ? degrees[a] < degrees[b] : degrees[a] > degrees[b];
    };
    std::size_t size = 0;
    const std::uint32_t count = block.rule_end - block.rule_begin;
    for (std::uint32_t i = 0; i < count; ++i) {
        degrees[i] = degree_of(block.rule_begin + i);
        if (detail::fuzzylite_greater(degrees[i], 0.0)) {
            heap[size++] = i;
            std::push_heap(heap, heap + size, below);
        }
    }
    for (int fired = 0; size > 0 && fired++ < activation.rules;) {
        const std::size_t i = heap[0];
        fire(block.rule_begin + static_cast<std::uint32_t>(i), degrees[i]);
        std::pop_heap(heap, heap + size, below);
        --size;
    }
}

double Evaluation::defuzzify_fuzzylite(std::size_t o) const noexcept {
    const Plan::Output& output = plan.outputs[o];
    const std::size_t count = workspace.activated_counts_[o];
    const ActivatedTerm* fired = workspace.activated_.data() + output.activated_begin;
    double value = kNaN;
    const double minimum = output.range.min;
    const double maximum = output.range.max;
    if (count == 0) {
        // Nothing fired: the previous value (lock-previous) or the default. Only here.
        value = output.lock_previous && !std::isnan(workspace.previous_[o]) ? workspace.previous_[o]
                                                                             : output.default_value;
    } else if (output.weighted != nullptr) {
        double sum = 0.0;
        double weights = 0.0;
        for (std::size_t k = 0; k < count; ++k) {
            const double w = fired[k].degree;
            const double z = output.tsukamoto ? fired[k].term->tsukamoto(w, minimum, maximum)
                                              : fired[k].term->value(workspace.variables_);
            sum += w * z;
            weights += w;
        }
        value = output.combine == Plan::WeightedCombine::sum ? sum : sum / weights;
    } else if (std::isfinite(minimum + maximum)) {
        const AggregatedSet set{fired, count, output.aggregation.function()};
        const int n = output.fuzzylite_resolution;
        switch (output.fuzzylite_integral) {
            case Plan::FuzzyliteIntegral::centroid: value = centroid(set, minimum, maximum, n); break;
            case Plan::FuzzyliteIntegral::bisector: value = bisector(set, minimum, maximum, n); break;
            case Plan::FuzzyliteIntegral::smallest_of_maximum: value = smallest_of_maximum(set, minimum, maximum, n); break;
            case Plan::FuzzyliteIntegral::mean_of_maximum: value = mean_of_maximum(set, minimum, maximum, n); break;
            case Plan::FuzzyliteIntegral::largest_of_maximum: value = largest_of_maximum(set, minimum, maximum, n); break;
        }
    }
    if (output.lock_range) value = bound(value, minimum, maximum);
    // As settle(): the previous value, and what Function consequents read from now on.
    if (output.lock_previous && std::isfinite(value)) workspace.previous_[o] = value;
    if (plan.reads_outputs) workspace.variables_[plan.inputs.size() + o] = value;
    return value;
}

void Evaluation::fuzzify_fuzzylite(std::span<const double> inputs) const noexcept {
    // InputVariable::setValue (bounded when lock-range) and every term's membership: a NaN or
    // infinite input goes to the terms as it is.
    for (std::size_t i = 0; i < plan.inputs.size(); ++i) {
        const Plan::Input& input = plan.inputs[i];
        double x = inputs[i];
        if (input.lock_range) x = bound(x, input.range.min, input.range.max);
        workspace.variables_[i] = x;
        for (std::size_t t = input.term_begin; t < input.term_end; ++t) {
            workspace.memberships_[t] = plan.input_terms[t]->fuzzylite_membership(x);
        }
    }
    std::fill(workspace.activated_counts_.begin(), workspace.activated_counts_.end(), 0);
    std::fill(workspace.term_activation_.begin(), workspace.term_activation_.end(), 0.0);
}

void Evaluation::run_fuzzylite(std::span<const double> inputs, std::span<double> outputs) const noexcept {
    fuzzify_fuzzylite(inputs);
    for (const Plan::Block& block : plan.blocks) run_fuzzylite_block(block);
    for (std::size_t o = 0; o < plan.outputs.size(); ++o) outputs[o] = defuzzify_fuzzylite(o);
}

}  // namespace fuzzy
