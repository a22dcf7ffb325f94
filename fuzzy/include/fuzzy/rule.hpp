#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "fuzzy/activation.hpp"
#include "fuzzy/hedge.hpp"
#include "fuzzy/norm.hpp"

namespace fuzzy {

struct InputVariable;
struct OutputVariable;

/// "variable is [hedges] term", with variable and term as indices into the engine.
/// Hedges apply innermost last: "not very T" is not(very(T)).
struct Proposition {
    std::size_t variable = 0;
    std::size_t term = 0;
    std::vector<Hedge> hedges;
    /// In an antecedent, whether `variable` indexes the outputs (a chained engine: the degree
    /// is that of the term in the output's fuzzy set so far, see docs/engine.md). Consequents
    /// always index the outputs and leave this false.
    bool output = false;
};

/// A node of a rule's antecedent: a proposition, or "and"/"or" of two sub-expressions.
struct Expression {
    enum class Kind { proposition, conjunction, disjunction };
    Kind kind = Kind::proposition;
    Proposition proposition;                 ///< when kind == proposition
    std::unique_ptr<Expression> left, right; ///< when kind != proposition
};

/// One parsed rule: "if <antecedent> then <consequents> [with <weight>]".
struct Rule {
    std::string text;  ///< the rule as written in the file
    std::shared_ptr<const Expression> antecedent;
    std::vector<Proposition> consequents;  ///< variable indexes outputs
    double weight = 1.0;
};

/// A set of rules that share their operators.
struct RuleBlock {
    std::string name;
    std::string description;
    TNorm conjunction = TNorm::minimum();
    SNorm disjunction = SNorm::maximum();
    TNorm implication = TNorm::minimum();
    Activation activation;
    std::vector<Rule> rules;
};

/// Parses one rule against the engine's variables. Throws `fuzzy::Error` whose location is
/// "column N" (1-based, into `text`) and whose detail says what was expected.
/// Grammar (keywords case-sensitive, as in fuzzylite):
///   rule        := "if" antecedent "then" consequent ("and" consequent)* ["with" number]
///   antecedent  := conjunction ("or" conjunction)*
///   conjunction := primary ("and" primary)*
///   primary     := "(" antecedent ")" | variable "is" hedge* (term | "any")   (an input or an output)
///   consequent  := variable "is" hedge* term
/// Limits, so that no rule can exhaust the stack: at most 64 nested parentheses and at most
/// 1024 propositions in an antecedent.
[[nodiscard]] Rule parse_rule(const std::string& text, const std::vector<InputVariable>& inputs,
                              const std::vector<OutputVariable>& outputs);

/// True if a hedged consequent of the rule is followed by another consequent: only then do
/// `ConsequentHedging::independent` and `cumulative` (fuzzylite 6) give the rule different
/// meanings.
[[nodiscard]] bool consequent_hedging_matters(const Rule& rule) noexcept;

/// The antecedent written back as text, fully parenthesised where operators mix, so that any
/// reader (fuzzylite included) gives it the same meaning.
[[nodiscard]] std::string to_string(const Expression& expression,
                                    const std::vector<InputVariable>& inputs);
/// The same, for antecedents that may test output variables (chained engines).
[[nodiscard]] std::string to_string(const Expression& expression,
                                    const std::vector<InputVariable>& inputs,
                                    const std::vector<OutputVariable>& outputs);
/// The whole rule written back in canonical form.
[[nodiscard]] std::string to_string(const Rule& rule, const std::vector<InputVariable>& inputs,
                                    const std::vector<OutputVariable>& outputs);

}  // namespace fuzzy
