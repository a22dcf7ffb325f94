#include "fuzzy/engine.hpp"

#include <cctype>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

#include "engine/plan.hpp"
#include "fuzzy/error.hpp"

namespace fuzzy {
namespace {

const char* const kKeywords[] = {"if", "then", "and", "or", "is", "with"};

bool is_identifier(const std::string& name) {
    if (name.empty()) return false;
    if (!(std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_')) return false;
    for (char c : name) {
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
    }
    return true;
}

bool is_reserved(const std::string& name) {
    for (const char* keyword : kKeywords) {
        if (name == keyword) return true;
    }
    return find_hedge(name).has_value();
}

std::string format_number(double value) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.17g", value);
    return buffer;
}

// Offset of the first byte that is not part of well-formed UTF-8 (no overlong forms, no
// surrogates, nothing above U+10FFFF), or npos. The JSON writer, plots and terminals all need
// UTF-8; the JSON reader enforces it, but an FLL file or a caller's EngineDefinition may not.
std::size_t invalid_utf8_offset(const std::string& text) noexcept {
    const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
    std::size_t i = 0;
    while (i < text.size()) {
        const unsigned char lead = byte(i);
        std::size_t length = 0;
        unsigned char low = 0x80, high = 0xbf;  // allowed range of the second byte
        if (lead < 0x80) {
            ++i;
            continue;
        }
        if (lead >= 0xc2 && lead <= 0xdf) {
            length = 2;
        } else if (lead >= 0xe0 && lead <= 0xef) {
            length = 3;
            if (lead == 0xe0) low = 0xa0;
            if (lead == 0xed) high = 0x9f;
        } else if (lead >= 0xf0 && lead <= 0xf4) {
            length = 4;
            if (lead == 0xf0) low = 0x90;
            if (lead == 0xf4) high = 0x8f;
        } else {
            return i;
        }
        if (i + length > text.size()) return i;
        if (byte(i + 1) < low || byte(i + 1) > high) return i;
        for (std::size_t k = 2; k < length; ++k) {
            if (byte(i + k) < 0x80 || byte(i + k) > 0xbf) return i;
        }
        i += length;
    }
    return std::string::npos;
}

class Validator {
public:
    explicit Validator(const EngineDefinition& definition) : definition_(definition) {}

    [[noreturn]] void fail(const std::string& pointer, const std::string& detail) const {
        throw Error(definition_.source, pointer, detail);
    }

    void check_text(const std::string& text, const std::string& pointer) const {
        const std::size_t offset = invalid_utf8_offset(text);
        if (offset == std::string::npos) return;
        char hex[8];
        std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned>(static_cast<unsigned char>(text[offset])));
        fail(pointer, "expected UTF-8 text, found the byte " + std::string(hex) + " at offset " +
                          std::to_string(offset) + " that is not part of a UTF-8 character");
    }

    void check_name(const std::string& name, const std::string& pointer, const char* what) const {
        if (!is_identifier(name)) {
            fail(pointer, std::string("expected a ") + what +
                              " name made of letters, digits and '_' (not starting with a digit), got '" +
                              name + "'");
        }
        if (is_reserved(name)) {
            fail(pointer, "'" + name + "' is a keyword or hedge of the rule language and cannot name a " + what);
        }
    }

    void check_range(const Range& range, const std::string& pointer) const {
        if (!std::isfinite(range.min) || !std::isfinite(range.max)) {
            fail(pointer, "range bounds must be finite numbers");
        }
        if (range.min == range.max) {
            fail(pointer, "empty range: min == max == " + format_number(range.min));
        }
        if (range.min > range.max) {
            fail(pointer, "reversed range: min " + format_number(range.min) + " > max " +
                              format_number(range.max) + " (expected [min, max] with min < max)");
        }
    }

    template <class Variable>
    void check_terms(const Variable& variable, const std::string& pointer, bool input) const {
        std::map<std::string, std::size_t> seen;
        for (std::size_t t = 0; t < variable.terms.size(); ++t) {
            const NamedTerm& term = variable.terms[t];
            const std::string term_pointer = pointer + "/terms/" + std::to_string(t);
            check_name(term.name, term_pointer + "/name", "term");
            if (!term.shape) fail(term_pointer, "term '" + term.name + "' has no shape");
            if (auto [it, fresh] = seen.emplace(term.name, t); !fresh) {
                fail(term_pointer + "/name", "duplicate term name '" + term.name + "' in variable '" +
                                                 variable.name + "' (first at " + pointer +
                                                 "/terms/" + std::to_string(it->second) + ")");
            }
            if (input && term.shape->is_sugeno()) {
                fail(term_pointer + "/type", std::string(term.shape->type_name()) +
                                                 " is a Takagi-Sugeno consequent and cannot be a term of input '" +
                                                 variable.name + "'");
            }
        }
    }

    void run() const {
        if (definition_.inputs.empty()) fail("/inputs", "an engine needs at least one input variable");
        if (definition_.outputs.empty()) fail("/outputs", "an engine needs at least one output variable");
        std::map<std::string, std::string> names;
        const auto check_unique = [&](const std::string& name, const std::string& pointer) {
            if (auto [it, fresh] = names.emplace(name, pointer); !fresh) {
                fail(pointer + "/name", "duplicate variable name '" + name + "' (first at " + it->second + ")");
            }
        };
        check_text(definition_.name, "/name");
        check_text(definition_.description, "/description");
        for (std::size_t i = 0; i < definition_.inputs.size(); ++i) {
            const InputVariable& input = definition_.inputs[i];
            const std::string pointer = "/inputs/" + std::to_string(i);
            check_text(input.unit, pointer + "/unit");
            check_text(input.description, pointer + "/description");
            check_name(input.name, pointer + "/name", "variable");
            check_unique(input.name, pointer);
            check_range(input.range, pointer + "/range");
            if (input.terms.empty()) fail(pointer + "/terms", "input '" + input.name + "' has no terms");
            check_terms(input, pointer, true);
        }
        for (std::size_t o = 0; o < definition_.outputs.size(); ++o) {
            const OutputVariable& output = definition_.outputs[o];
            const std::string pointer = "/outputs/" + std::to_string(o);
            check_text(output.unit, pointer + "/unit");
            check_text(output.description, pointer + "/description");
            check_name(output.name, pointer + "/name", "variable");
            check_unique(output.name, pointer);
            check_range(output.range, pointer + "/range");
            if (output.terms.empty()) fail(pointer + "/terms", "output '" + output.name + "' has no terms");
            check_terms(output, pointer, false);
            if (!output.defuzzifier) fail(pointer + "/defuzzifier", "output '" + output.name + "' has no defuzzifier");
            if (std::isinf(output.default_value)) {
                fail(pointer + "/default", "default must be a finite number or null (NaN)");
            }
            const bool weighted = output.defuzzifier->is_weighted();
            const bool tsukamoto =
                weighted && static_cast<const WeightedDefuzzifier&>(*output.defuzzifier).mode() == WeightedMode::tsukamoto;
            // fuzzylite integrates a Constant term as the flat set at its value (its FIS
            // importer gives a 'hybrid' file's Sugeno outputs the file's DefuzzMethod), so a
            // fuzzylite-semantics engine may have them; the library's own refuses them.
            const bool fuzzylite_constant_set = !weighted && definition_.semantics == Semantics::fuzzylite;
            for (std::size_t t = 0; t < output.terms.size(); ++t) {
                if (tsukamoto) {
                    if (!output.terms[t].shape->is_monotonic()) {
                        fail(pointer + "/terms/" + std::to_string(t),
                             "term '" + output.terms[t].name + "' is a " +
                                 std::string(output.terms[t].shape->type_name()) + " but output '" + output.name +
                                 "' uses Tsukamoto inference, which needs monotonic terms (Concave, Ramp, Sigmoid, SShape, ZShape)");
                    }
                } else if (output.terms[t].shape->is_sugeno() != weighted &&
                           !(fuzzylite_constant_set && output.terms[t].shape->type_name() == "Constant")) {
                    fail(pointer + "/terms/" + std::to_string(t),
                         "term '" + output.terms[t].name + "' is a " +
                             std::string(output.terms[t].shape->type_name()) + " but output '" +
                             output.name + "' uses " + std::string(output.defuzzifier->type_name()) +
                             (weighted ? ", which needs Constant or Linear terms"
                                       : ", which needs membership functions (Constant and Linear need WeightedAverage or WeightedSum)"));
                }
            }
        }
        std::size_t rules = 0;
        for (std::size_t b = 0; b < definition_.rule_blocks.size(); ++b) {
            const RuleBlockDefinition& block = definition_.rule_blocks[b];
            check_text(block.name, "/rule_blocks/" + std::to_string(b) + "/name");
            check_text(block.description, "/rule_blocks/" + std::to_string(b) + "/description");
            if (block.rules.empty()) {
                fail("/rule_blocks/" + std::to_string(b), "a rule block needs at least one rule");
            }
            if (!block.rule_locations.empty() && block.rule_locations.size() != block.rules.size()) {
                fail("/rule_blocks/" + std::to_string(b), "rule_locations must parallel rules");
            }
            const Activation& activation = block.activation;
            const std::string pointer = "/rule_blocks/" + std::to_string(b) + "/activation";
            if (activation.rules < 0) {
                fail(pointer, "the number of rules to activate must be >= 0, got " + std::to_string(activation.rules));
            }
            if (!std::isfinite(activation.threshold)) {
                fail(pointer, "the activation threshold must be a finite number");
            }
            rules += block.rules.size();
        }
        if (rules == 0) fail("/rule_blocks", "an engine needs at least one rule");
        if (rules > kMaxRules) {
            fail("/rule_blocks", "an engine holds at most " + std::to_string(kMaxRules) +
                                     " rules, this one has " + std::to_string(rules));
        }
    }

private:
    const EngineDefinition& definition_;
};

std::vector<RuleBlock> parse_blocks(const EngineDefinition& definition) {
    std::vector<RuleBlock> blocks;
    for (std::size_t b = 0; b < definition.rule_blocks.size(); ++b) {
        const RuleBlockDefinition& source = definition.rule_blocks[b];
        RuleBlock block;
        block.name = source.name;
        block.description = source.description;
        block.conjunction = source.conjunction;
        block.disjunction = source.disjunction;
        block.implication = source.implication;
        block.activation = source.activation;
        for (std::size_t r = 0; r < source.rules.size(); ++r) {
            try {
                block.rules.push_back(parse_rule(source.rules[r], definition.inputs, definition.outputs));
            } catch (const Error& error) {
                const std::string location = source.rule_locations.empty()
                                                 ? "/rule_blocks/" + std::to_string(b) + "/rules/" + std::to_string(r)
                                                 : source.rule_locations[r];
                throw Error(definition.source, location,
                            "in rule '" + source.rules[r] + "': " + error.detail());
            }
        }
        blocks.push_back(std::move(block));
    }
    return blocks;
}

EngineType infer_type(const EngineDefinition& definition) {
    std::size_t weighted = 0;
    for (const OutputVariable& output : definition.outputs) weighted += output.defuzzifier->is_weighted();
    if (weighted == 0) {
        // fuzzylite's Larsen: Mamdani whose every rule block implies by AlgebraicProduct.
        bool larsen = !definition.rule_blocks.empty();
        for (const RuleBlockDefinition& block : definition.rule_blocks) {
            larsen = larsen && block.implication == TNorm::algebraic_product();
        }
        return larsen ? EngineType::larsen : EngineType::mamdani;
    }
    if (weighted == definition.outputs.size()) {
        // fuzzylite's order: Takagi-Sugeno when every output has only Sugeno terms, Tsukamoto
        // when every output has only monotonic ones, and for a mix of both InverseTsukamoto
        // (what fuzzylite infers when the Tsukamoto outputs say Automatic, as our FLL does).
        std::size_t tsukamoto = 0;
        for (const OutputVariable& output : definition.outputs) {
            tsukamoto += static_cast<const WeightedDefuzzifier&>(*output.defuzzifier).mode() == WeightedMode::tsukamoto;
        }
        if (tsukamoto == 0) return EngineType::takagi_sugeno;
        return tsukamoto == weighted ? EngineType::tsukamoto : EngineType::inverse_tsukamoto;
    }
    return EngineType::hybrid;
}

template <class Variables>
std::string list_names(const Variables& variables) {
    std::string names;
    for (const auto& v : variables) names += (names.empty() ? "" : ", ") + v.name;
    return names;
}

}  // namespace

std::string_view to_string(EngineType type) noexcept {
    switch (type) {
        case EngineType::larsen: return "Larsen";
        case EngineType::takagi_sugeno: return "Takagi-Sugeno";
        case EngineType::tsukamoto: return "Tsukamoto";
        case EngineType::inverse_tsukamoto: return "Inverse Tsukamoto";
        case EngineType::hybrid: return "Hybrid";
        case EngineType::mamdani: break;
    }
    return "Mamdani";
}

Engine::Engine(EngineDefinition definition) {
    Validator(definition).run();
    auto blocks = std::make_shared<std::vector<RuleBlock>>(parse_blocks(definition));
    type_ = infer_type(definition);
    plan_ = std::make_shared<const Plan>(compile_plan(definition, *blocks));
    rule_blocks_ = std::move(blocks);
    definition_ = std::make_shared<const EngineDefinition>(std::move(definition));
}

const std::string& Engine::name() const noexcept { return definition_->name; }
const std::string& Engine::description() const noexcept { return definition_->description; }
EngineType Engine::type() const noexcept { return type_; }
const std::vector<InputVariable>& Engine::inputs() const noexcept { return definition_->inputs; }
const std::vector<OutputVariable>& Engine::outputs() const noexcept { return definition_->outputs; }
const std::vector<RuleBlock>& Engine::rule_blocks() const noexcept { return *rule_blocks_; }
const std::string& Engine::source() const noexcept { return definition_->source; }

std::size_t Engine::rule_count() const noexcept { return plan_->rules.size(); }

ConsequentHedging Engine::consequent_hedging() const noexcept { return definition_->consequent_hedging; }
Semantics Engine::semantics() const noexcept { return definition_->semantics; }

Engine Engine::with_semantics(Semantics semantics) const {
    EngineDefinition definition = *definition_;
    definition.semantics = semantics;
    return Engine(std::move(definition));
}

bool Engine::consequent_hedging_matters() const noexcept {
    for (const RuleBlock& block : *rule_blocks_) {
        for (const Rule& rule : block.rules) {
            if (fuzzy::consequent_hedging_matters(rule)) return true;
        }
    }
    return false;
}

namespace {

// By `name` first, then by the file's own name (a FIS file's 'LDL-Level').
template <class Variables>
std::optional<std::size_t> find_variable(const Variables& variables, std::string_view name) noexcept {
    for (std::size_t i = 0; i < variables.size(); ++i) {
        if (variables[i].name == name) return i;
    }
    for (std::size_t i = 0; i < variables.size(); ++i) {
        if (!variables[i].original_name.empty() && variables[i].original_name == name) return i;
    }
    return std::nullopt;
}

}  // namespace

std::optional<std::size_t> Engine::find_input(std::string_view name) const noexcept {
    return find_variable(inputs(), name);
}

std::optional<std::size_t> Engine::find_output(std::string_view name) const noexcept {
    return find_variable(outputs(), name);
}

std::size_t Engine::input_index(std::string_view name) const {
    if (auto index = find_input(name)) return *index;
    throw Error(source(), "", "unknown input '" + std::string(name) + "' (known inputs: " +
                                  list_names(inputs()) + ")");
}

std::size_t Engine::output_index(std::string_view name) const {
    if (auto index = find_output(name)) return *index;
    throw Error(source(), "", "unknown output '" + std::string(name) + "' (known outputs: " +
                                  list_names(outputs()) + ")");
}

Workspace Engine::make_workspace() const {
    const Plan& plan = *plan_;
    Workspace workspace;
    workspace.plan_ = &plan;
    workspace.variables_.assign(plan.inputs.size() + plan.outputs.size(), std::numeric_limits<double>::quiet_NaN());
    std::fill_n(workspace.variables_.begin(), plan.inputs.size(), 0.0);
    workspace.memberships_.assign(plan.input_terms.size(), 0.0);
    workspace.stack_.assign(plan.max_stack, 0.0);
    workspace.term_degrees_.assign(plan.output_terms.size(), 0.0);
    workspace.weighted_sums_.assign(plan.outputs.size(), 0.0);
    workspace.weight_sums_.assign(plan.outputs.size(), 0.0);
    workspace.activated_.assign(plan.activated_capacity, ActivatedTerm{});
    workspace.activated_counts_.assign(plan.outputs.size(), 0);
    workspace.active_terms_.assign(plan.inputs.size() * plan.max_terms_per_input, 0);
    workspace.active_degrees_.assign(plan.inputs.size() * plan.max_terms_per_input, 0.0);
    workspace.rule_degrees_.assign(plan.max_block_rules, 0.0);
    workspace.rule_order_.assign(plan.max_block_rules, 0);
    if (plan.chained) workspace.term_activation_.assign(plan.output_terms.size(), 0.0);
    workspace.previous_.assign(plan.outputs.size(), std::numeric_limits<double>::quiet_NaN());
    workspace.active_counts_.assign(plan.inputs.size(), 0);
    if (plan.merges) workspace.merge_pairs_.assign(plan.activated_capacity, {0.0, 0.0});
    return workspace;
}

void Workspace::reset_state() noexcept {
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    std::fill(previous_.begin(), previous_.end(), kNaN);
    // The outputs' part of variables_ (its inputs' part is rewritten by every evaluation).
    std::fill(variables_.end() - static_cast<std::ptrdiff_t>(previous_.size()), variables_.end(), kNaN);
}

std::vector<double> Engine::evaluate(std::span<const double> inputs) const {
    Workspace workspace = make_workspace();
    std::vector<double> outputs(this->outputs().size());
    evaluate(inputs, outputs, workspace);
    return outputs;
}

std::map<std::string, double, std::less<>> Engine::evaluate(
    const std::map<std::string, double, std::less<>>& by_name) const {
    std::vector<double> values(inputs().size());
    std::vector<bool> given(inputs().size(), false);
    for (const auto& [name, value] : by_name) {
        const std::size_t index = input_index(name);
        values[index] = value;
        given[index] = true;
    }
    for (std::size_t i = 0; i < given.size(); ++i) {
        if (!given[i]) throw Error(source(), "", "missing value for input '" + inputs()[i].name + "'");
    }
    const std::vector<double> results = evaluate(std::span<const double>(values));
    std::map<std::string, double, std::less<>> named;
    for (std::size_t o = 0; o < results.size(); ++o) named.emplace(outputs()[o].name, results[o]);
    return named;
}

}  // namespace fuzzy
