#include "fuzzy/variable.hpp"

namespace fuzzy {
namespace {

std::optional<std::size_t> find_in(const std::vector<NamedTerm>& terms, std::string_view name) noexcept {
    for (std::size_t i = 0; i < terms.size(); ++i) {
        if (terms[i].name == name) return i;
    }
    return std::nullopt;
}

}  // namespace

std::optional<std::size_t> InputVariable::find_term(std::string_view term_name) const noexcept {
    return find_in(terms, term_name);
}

std::optional<std::size_t> OutputVariable::find_term(std::string_view term_name) const noexcept {
    return find_in(terms, term_name);
}

}  // namespace fuzzy
