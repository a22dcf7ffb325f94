#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <string>
#include <vector>

#include "fuzzy/error.hpp"
#include "fuzzy/rule.hpp"
#include "fuzzy/variable.hpp"
#include "number_text.hpp"

namespace fuzzy {
namespace {

// Rule trees are walked recursively (printing, compiling, destroying), and "and"/"or" chains
// nest one level per operator, so both bounds keep every walk far from the stack's end.
constexpr std::size_t kMaxPropositions = 1024;  // per antecedent
constexpr std::size_t kMaxParenthesisDepth = 64;

struct Token {
    std::string text;
    std::size_t column = 0;  // 1-based
};

bool is_name_char(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-' ||
           c == '+';
}

std::vector<Token> tokenize(const std::string& text) {
    std::vector<Token> tokens;
    std::size_t i = 0;
    while (i < text.size()) {
        const char c = text[i];
        if (std::isspace(static_cast<unsigned char>(c))) {
            ++i;
        } else if (c == '(' || c == ')') {
            tokens.push_back({std::string(1, c), i + 1});
            ++i;
        } else if (is_name_char(c)) {
            const std::size_t start = i;
            while (i < text.size() && is_name_char(text[i])) ++i;
            tokens.push_back({text.substr(start, i - start), start + 1});
        } else {
            throw Error("", "", "column " + std::to_string(i + 1) + ": unexpected character '" +
                                    std::string(1, c) + "'");
        }
    }
    return tokens;
}

template <class Variables>
std::string known_names(const Variables& variables) {
    std::string names;
    for (const auto& v : variables) names += (names.empty() ? "" : ", ") + v.name;
    return names.empty() ? "none" : names;
}

std::string known_terms(const std::vector<NamedTerm>& terms) {
    std::string names;
    for (const auto& t : terms) names += (names.empty() ? "" : ", ") + t.name;
    return names.empty() ? "none" : names;
}

template <class Variables>
std::optional<std::size_t> find_variable(const Variables& variables, const std::string& name) {
    for (std::size_t i = 0; i < variables.size(); ++i) {
        if (variables[i].name == name) return i;
    }
    return std::nullopt;
}

class Parser {
public:
    Parser(const std::string& text, const std::vector<InputVariable>& inputs,
           const std::vector<OutputVariable>& outputs)
        : text_(text), tokens_(tokenize(text)), inputs_(inputs), outputs_(outputs) {}

    Rule parse() {
        Rule rule;
        rule.text = text_;
        expect("if", "'if' at the start of the rule");
        rule.antecedent = parse_disjunction();
        expect("then", "'and', 'or' or 'then' after a proposition");
        do {
            rule.consequents.push_back(parse_consequent());
        } while (accept("and"));
        if (accept("with")) rule.weight = parse_weight();
        if (!at_end()) fail(peek(), "end of rule, 'and' or 'with'");
        return rule;
    }

private:
    std::unique_ptr<Expression> parse_disjunction() {
        auto left = parse_conjunction();
        while (accept("or")) {
            auto node = std::make_unique<Expression>();
            node->kind = Expression::Kind::disjunction;
            node->left = std::move(left);
            node->right = parse_conjunction();
            left = std::move(node);
        }
        return left;
    }

    std::unique_ptr<Expression> parse_conjunction() {
        auto left = parse_primary();
        while (accept("and")) {
            auto node = std::make_unique<Expression>();
            node->kind = Expression::Kind::conjunction;
            node->left = std::move(left);
            node->right = parse_primary();
            left = std::move(node);
        }
        return left;
    }

    std::unique_ptr<Expression> parse_primary() {
        if (!at_end() && peek().text == "(") {
            if (++depth_ > kMaxParenthesisDepth) {
                fail(peek(), "at most " + std::to_string(kMaxParenthesisDepth) + " nested parentheses");
            }
            ++position_;
            auto inner = parse_disjunction();
            expect(")", "')'");
            --depth_;
            return inner;
        }
        const Token& name = next("an input or output variable, or '('");
        if (++propositions_ > kMaxPropositions) {
            fail(name, "at most " + std::to_string(kMaxPropositions) + " propositions in an antecedent");
        }
        auto node = std::make_unique<Expression>();
        if (const auto variable = find_variable(inputs_, name.text)) {
            node->proposition = parse_is_term(*variable, inputs_[*variable].terms, "input",
                                              inputs_[*variable].name);
            return node;
        }
        // An output in an antecedent chains the engine (fuzzylite's semantics, docs/engine.md).
        if (const auto variable = find_variable(outputs_, name.text)) {
            node->proposition = parse_is_term(*variable, outputs_[*variable].terms, "output",
                                              outputs_[*variable].name);
            node->proposition.output = true;
            return node;
        }
        fail(name, "an input or output variable (known inputs: " + known_names(inputs_) +
                       "; outputs: " + known_names(outputs_) + ")");
    }

    Proposition parse_consequent() {
        const Token& name = next("an output variable");
        const auto variable = find_variable(outputs_, name.text);
        if (!variable) {
            if (find_variable(inputs_, name.text)) {
                fail(name, "an output variable ('" + name.text +
                               "' is an input; consequents set outputs only; outputs: " +
                               known_names(outputs_) + ")");
            }
            fail(name, "an output variable (known outputs: " + known_names(outputs_) + ")");
        }
        return parse_is_term(*variable, outputs_[*variable].terms, "output",
                             outputs_[*variable].name);
    }

    Proposition parse_is_term(std::size_t variable, const std::vector<NamedTerm>& terms,
                              const char* kind, const std::string& variable_name) {
        expect("is", "'is' after the variable name");
        Proposition proposition;
        proposition.variable = variable;
        std::vector<Hedge> hedges;
        while (!at_end()) {
            const auto hedge = find_hedge(peek().text);
            if (!hedge) break;
            if (hedge->is_any()) {
                // As in fuzzylite, "any" ends the proposition: "x is any", "x is not any". The
                // term index stays 0 (every input has a term); the hedge makes its degree moot.
                if (std::string_view(kind) != "input") {
                    fail(peek(), "a hedge or a term of output '" + variable_name +
                                     "' ('any' applies to antecedents only)");
                }
                if (terms.empty()) fail(peek(), "a variable with terms before 'any'");
                hedges.push_back(*hedge);
                ++position_;
                proposition.term = 0;
                proposition.hedges.assign(hedges.rbegin(), hedges.rend());
                return proposition;
            }
            hedges.push_back(*hedge);
            ++position_;
        }
        const Token& term = next(std::string("a term of ") + kind + " '" + variable_name + "'");
        bool found = false;
        for (std::size_t i = 0; i < terms.size(); ++i) {
            if (terms[i].name == term.text) {
                proposition.term = i;
                found = true;
                break;
            }
        }
        if (!found) {
            // "x is vry Near": a misspelt hedge before a real term reads better as such.
            const bool term_follows = !at_end() && std::any_of(terms.begin(), terms.end(), [&](const NamedTerm& t) {
                return t.name == peek().text;
            });
            if (term_follows) {
                std::string hedges_known;
                for (std::string_view h : hedge_names()) hedges_known += (hedges_known.empty() ? "" : ", ") + std::string(h);
                fail(term, "a hedge (known hedges: " + hedges_known + ")");
            }
            fail(term, std::string("a term of ") + kind + " '" + variable_name +
                           "' (known: " + known_terms(terms) + ")");
        }
        // Written outermost first ("not very T"); stored in the order they apply.
        proposition.hedges.assign(hedges.rbegin(), hedges.rend());
        return proposition;
    }

    double parse_weight() {
        const Token& token = next("a weight in [0, 1] after 'with'");
        double weight = 0.0;
        const char* begin = token.text.data();
        const char* end = begin + token.text.size();
        const auto [ptr, ec] = std::from_chars(begin, end, weight);
        if (ec != std::errc() || ptr != end || !std::isfinite(weight) || weight < 0.0 ||
            weight > 1.0) {
            fail(token, "a weight in [0, 1] after 'with'");
        }
        return weight;
    }

    bool at_end() const { return position_ >= tokens_.size(); }
    const Token& peek() const { return tokens_[position_]; }

    const Token& next(const std::string& expected) {
        if (at_end()) fail_at_end(expected);
        return tokens_[position_++];
    }

    bool accept(const char* word) {
        if (!at_end() && tokens_[position_].text == word) {
            ++position_;
            return true;
        }
        return false;
    }

    void expect(const char* word, const std::string& expected) {
        if (at_end()) fail_at_end(expected);
        if (tokens_[position_].text != word) fail(tokens_[position_], expected);
        ++position_;
    }

    [[noreturn]] void fail(const Token& token, const std::string& expected) const {
        throw Error("", "", "column " + std::to_string(token.column) + ": expected " + expected +
                                ", found '" + token.text + "'");
    }

    [[noreturn]] void fail_at_end(const std::string& expected) const {
        throw Error("", "", "column " + std::to_string(text_.size() + 1) + ": expected " +
                                expected + ", found the end of the rule");
    }

    const std::string& text_;
    std::vector<Token> tokens_;
    std::size_t position_ = 0;
    std::size_t depth_ = 0;         // parentheses open at the current position
    std::size_t propositions_ = 0;  // in the antecedent so far
    const std::vector<InputVariable>& inputs_;
    const std::vector<OutputVariable>& outputs_;
};

template <class Variables>
std::string proposition_text(const Proposition& p, const Variables& variables) {
    std::string text = variables[p.variable].name + " is";
    for (auto it = p.hedges.rbegin(); it != p.hedges.rend(); ++it) {
        text += " " + std::string(it->name());
    }
    // Hedges are stored innermost first, so "any" (which takes no term) comes first.
    if (!p.hedges.empty() && p.hedges.front().is_any()) return text;
    return text + " " + variables[p.variable].terms[p.term].name;
}

}  // namespace

Rule parse_rule(const std::string& text, const std::vector<InputVariable>& inputs,
                const std::vector<OutputVariable>& outputs) {
    return Parser(text, inputs, outputs).parse();
}

std::string to_string(const Expression& expression, const std::vector<InputVariable>& inputs,
                      const std::vector<OutputVariable>& outputs) {
    if (expression.kind == Expression::Kind::proposition) {
        return expression.proposition.output ? proposition_text(expression.proposition, outputs)
                                             : proposition_text(expression.proposition, inputs);
    }
    const auto child = [&](const Expression& sub) {
        const std::string text = to_string(sub, inputs, outputs);
        const bool mixed = sub.kind != Expression::Kind::proposition && sub.kind != expression.kind;
        return mixed ? "(" + text + ")" : text;
    };
    const char* op = expression.kind == Expression::Kind::conjunction ? " and " : " or ";
    return child(*expression.left) + op + child(*expression.right);
}

std::string to_string(const Expression& expression, const std::vector<InputVariable>& inputs) {
    static const std::vector<OutputVariable> no_outputs;
    return to_string(expression, inputs, no_outputs);
}

std::string to_string(const Rule& rule, const std::vector<InputVariable>& inputs,
                      const std::vector<OutputVariable>& outputs) {
    std::string text = "if " + to_string(*rule.antecedent, inputs, outputs) + " then ";
    for (std::size_t i = 0; i < rule.consequents.size(); ++i) {
        if (i > 0) text += " and ";
        text += proposition_text(rule.consequents[i], outputs);
    }
    if (rule.weight != 1.0) text += " with " + detail::shortest_text(rule.weight);
    return text;
}

bool consequent_hedging_matters(const Rule& rule) noexcept {
    for (std::size_t c = 0; c + 1 < rule.consequents.size(); ++c) {
        if (!rule.consequents[c].hedges.empty()) return true;
    }
    return false;
}

}  // namespace fuzzy
