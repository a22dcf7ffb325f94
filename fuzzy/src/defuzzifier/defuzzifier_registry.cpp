#include <array>
#include <string>

#include "fuzzy/defuzzifier.hpp"
#include "fuzzy/defuzzifier/bisector.hpp"
#include "fuzzy/defuzzifier/centroid.hpp"
#include "fuzzy/defuzzifier/of_maximum.hpp"
#include "fuzzy/defuzzifier/weighted.hpp"
#include "fuzzy/error.hpp"

namespace fuzzy {
namespace {

using Factory = std::shared_ptr<const Defuzzifier> (*)(int resolution, Sampling sampling);

struct DefuzzifierType {
    std::string_view name;
    Factory create;
};

// Adding a defuzzifier: one header and source in defuzzifier/, and one line here.
constexpr std::array kDefuzzifiers{
    DefuzzifierType{"Centroid", [](int r, Sampling s) -> std::shared_ptr<const Defuzzifier> { return std::make_shared<Centroid>(r, s); }},
    DefuzzifierType{"Bisector", [](int r, Sampling s) -> std::shared_ptr<const Defuzzifier> { return std::make_shared<Bisector>(r, s); }},
    DefuzzifierType{"MeanOfMaximum", [](int r, Sampling s) -> std::shared_ptr<const Defuzzifier> { return std::make_shared<OfMaximum>(MaximumPoint::mean, r, s); }},
    DefuzzifierType{"SmallestOfMaximum", [](int r, Sampling s) -> std::shared_ptr<const Defuzzifier> { return std::make_shared<OfMaximum>(MaximumPoint::smallest, r, s); }},
    DefuzzifierType{"LargestOfMaximum", [](int r, Sampling s) -> std::shared_ptr<const Defuzzifier> { return std::make_shared<OfMaximum>(MaximumPoint::largest, r, s); }},
    DefuzzifierType{"WeightedAverage", [](int, Sampling) -> std::shared_ptr<const Defuzzifier> { return std::make_shared<WeightedAverage>(); }},
    DefuzzifierType{"WeightedSum", [](int, Sampling) -> std::shared_ptr<const Defuzzifier> { return std::make_shared<WeightedSum>(); }},
};

}  // namespace

std::shared_ptr<const Defuzzifier> make_defuzzifier(std::string_view type, int resolution) {
    return make_defuzzifier(type, resolution, Sampling::midpoints);
}

std::shared_ptr<const Defuzzifier> make_defuzzifier(std::string_view type, int resolution, Sampling sampling) {
    if (resolution < 0 || resolution > 10'000'000) {
        throw Error("", "", "defuzzifier resolution must be an integer in [0, 10000000] (0: exact), got " +
                                std::to_string(resolution));
    }
    for (const DefuzzifierType& entry : kDefuzzifiers) {
        if (entry.name != type) continue;
        if (sampling == Sampling::endpoints && resolution < 2 && !entry.name.starts_with("Weighted")) {
            throw Error("", "", "endpoints sampling needs a resolution of at least 2, got " +
                                    std::to_string(resolution));
        }
        return entry.create(resolution, sampling);
    }
    std::string known;
    for (const DefuzzifierType& entry : kDefuzzifiers) {
        known += (known.empty() ? "" : ", ") + std::string(entry.name);
    }
    throw Error("", "", "unknown defuzzifier '" + std::string(type) + "' (known: " + known + ")");
}

std::vector<std::string_view> defuzzifier_names() {
    std::vector<std::string_view> names;
    for (const DefuzzifierType& entry : kDefuzzifiers) names.push_back(entry.name);
    return names;
}

}  // namespace fuzzy
