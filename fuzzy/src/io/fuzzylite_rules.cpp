#include "io/fuzzylite_rules.hpp"

#include <string>

#include "fuzzy/error.hpp"

namespace fuzzy::detail {
namespace {

bool fuzzylite_has(const Hedge& hedge) {
    const std::string_view name = hedge.name();
    return name == "not" || name == "very" || name == "somewhat" || name == "extremely" || name == "seldom" ||
           name == "any";
}

[[noreturn]] void refuse(const Engine& engine, std::string_view format, const Rule& rule, const std::string& why) {
    throw Error(engine.source(), "",
                "cannot write rule '" + rule.text + "' as " + std::string(format) + ": " + why);
}

void check_hedges(const Engine& engine, std::string_view format, const Rule& rule, const Proposition& proposition) {
    for (const Hedge& hedge : proposition.hedges) {
        if (!fuzzylite_has(hedge)) {
            refuse(engine, format, rule,
                   "fuzzylite 6 has no hedge '" + std::string(hedge.name()) + "' (its 'extremely' is not mu^3)");
        }
    }
}

void check_antecedent(const Engine& engine, std::string_view format, const Rule& rule, const Expression& expression) {
    if (expression.kind == Expression::Kind::proposition) {
        check_hedges(engine, format, rule, expression.proposition);
        return;
    }
    check_antecedent(engine, format, rule, *expression.left);
    check_antecedent(engine, format, rule, *expression.right);
}

}  // namespace

void check_rules_for_fuzzylite(const Engine& engine, std::string_view format) {
    const bool independent = engine.consequent_hedging() == ConsequentHedging::independent;
    for (const RuleBlock& block : engine.rule_blocks()) {
        for (const Rule& rule : block.rules) {
            check_antecedent(engine, format, rule, *rule.antecedent);
            for (const Proposition& consequent : rule.consequents) check_hedges(engine, format, rule, consequent);
            if (independent && consequent_hedging_matters(rule)) {
                refuse(engine, format, rule,
                       "the engine hedges each consequent on its own (consequent hedging 'independent'), but "
                       "fuzzylite 6 passes a hedged consequent's degree on to the consequents after it");
            }
        }
    }
}

}  // namespace fuzzy::detail
