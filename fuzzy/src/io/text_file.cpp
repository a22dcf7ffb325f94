#include "io/text_file.hpp"

#include <fstream>
#include <optional>
#include <sstream>

#include "fuzzy/error.hpp"

namespace fuzzy::detail {
namespace {

/// The "line:column" registered for the longest prefix of `pointer`, if any.
std::optional<std::string> line_of(const SourceLocations& locations, const std::string& pointer) {
    std::optional<std::string> best;
    std::size_t best_length = 0;
    for (const auto& [prefix, location] : locations) {
        const bool matches = pointer == prefix ||
                             (pointer.size() > prefix.size() && pointer.compare(0, prefix.size(), prefix) == 0 &&
                              pointer[prefix.size()] == '/');
        if (matches && (!best || prefix.size() > best_length)) {
            best = location;
            best_length = prefix.size();
        }
    }
    return best;
}

}  // namespace

std::string read_text_file(const std::filesystem::path& path) {
    std::ifstream file(path, std::ios::binary);
    if (!file) throw Error(path.string(), "", "cannot open file");
    std::ostringstream text;
    text << file.rdbuf();
    if (file.bad()) throw Error(path.string(), "", "cannot read file");
    return text.str();
}

std::string too_many_rules() {
    return "an engine holds at most " + std::to_string(kMaxRules) + " rules; this is rule " +
           std::to_string(kMaxRules + 1);
}

Engine compile_with_locations(EngineDefinition definition, const SourceLocations& locations) {
    try {
        return Engine(std::move(definition));
    } catch (const Error& error) {
        if (error.location().empty() || error.location().front() != '/') throw;
        const std::optional<std::string> location = line_of(locations, error.location());
        if (!location) throw;
        throw Error(error.source(), *location, error.detail());
    }
}

}  // namespace fuzzy::detail
