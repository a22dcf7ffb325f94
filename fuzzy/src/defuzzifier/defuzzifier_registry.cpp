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

using Factory = std::shared_ptr<const Defuzzifier> (*)(int resolution);

struct DefuzzifierType {
    std::string_view name;
    Factory create;
};

// Adding a defuzzifier: one header and source in defuzzifier/, and one line here.
constexpr std::array kDefuzzifiers{
    DefuzzifierType{"Centroid", [](int r) -> std::shared_ptr<const Defuzzifier> { return std::make_shared<Centroid>(r); }},
    DefuzzifierType{"Bisector", [](int r) -> std::shared_ptr<const Defuzzifier> { return std::make_shared<Bisector>(r); }},
    DefuzzifierType{"MeanOfMaximum", [](int r) -> std::shared_ptr<const Defuzzifier> { return std::make_shared<OfMaximum>(MaximumPoint::mean, r); }},
    DefuzzifierType{"SmallestOfMaximum", [](int r) -> std::shared_ptr<const Defuzzifier> { return std::make_shared<OfMaximum>(MaximumPoint::smallest, r); }},
    DefuzzifierType{"LargestOfMaximum", [](int r) -> std::shared_ptr<const Defuzzifier> { return std::make_shared<OfMaximum>(MaximumPoint::largest, r); }},
    DefuzzifierType{"WeightedAverage", [](int) -> std::shared_ptr<const Defuzzifier> { return std::make_shared<WeightedAverage>(); }},
    DefuzzifierType{"WeightedSum", [](int) -> std::shared_ptr<const Defuzzifier> { return std::make_shared<WeightedSum>(); }},
};

}  // namespace

std::shared_ptr<const Defuzzifier> make_defuzzifier(std::string_view type, int resolution) {
    if (resolution < 0 || resolution > 10'000'000) {
        throw Error("", "", "defuzzifier resolution must be an integer in [0, 10000000] (0: exact), got " +
                                std::to_string(resolution));
    }
    for (const DefuzzifierType& entry : kDefuzzifiers) {
        if (entry.name == type) return entry.create(resolution);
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
