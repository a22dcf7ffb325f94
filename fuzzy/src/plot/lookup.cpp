#include "plot/lookup.hpp"

#include <string>

#include "fuzzy/error.hpp"

namespace fuzzy::plot {
namespace {

template <typename Variables>
std::string names_of(const Variables& variables) {
    std::string names;
    for (const auto& variable : variables) names.append(names.empty() ? "" : ", ").append(variable.name);
    return names;
}

}  // namespace

std::size_t require_input(const Engine& engine, std::string_view name) {
    if (const auto index = engine.find_input(name)) return *index;
    throw Error("", "", "no input called '" + std::string(name) + "' (inputs: " + names_of(engine.inputs()) + ")");
}

std::size_t require_output(const Engine& engine, std::string_view name) {
    if (const auto index = engine.find_output(name)) return *index;
    throw Error("", "", "no output called '" + std::string(name) + "' (outputs: " + names_of(engine.outputs()) + ")");
}

void require_input_count(const Engine& engine, std::size_t count) {
    if (count == engine.inputs().size()) return;
    throw Error("", "", "expected " + std::to_string(engine.inputs().size()) + " input values, got " +
                            std::to_string(count));
}

}  // namespace fuzzy::plot
