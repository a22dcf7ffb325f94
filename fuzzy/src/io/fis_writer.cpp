#include "fuzzy/io/fis_writer.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "fuzzy/defuzzifier.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/io/fis_reader.hpp"
#include "fuzzy/rule.hpp"
#include "fuzzy/term.hpp"
#include "fuzzy/variable.hpp"
#include "io/fis_names.hpp"

namespace fuzzy {
namespace {

/// Shortest text that reads back as the same double, so a round trip keeps every bit.
std::string format_number(double value) {
    std::array<char, 64> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    if (result.ec != std::errc{}) return "nan";  // cannot happen: 64 chars always suffice
    return {buffer.data(), result.ptr};
}

std::string format_numbers(std::span<const double> values) {
    std::string text;
    for (const double value : values) {
        if (!text.empty()) text += ' ';
        text += format_number(value);
    }
    return text;
}

class Writer {
public:
    explicit Writer(const Engine& engine) : engine_(engine), source_(engine.source()) {}

    std::string write() {
        const std::vector<OutputVariable>& outputs = engine_.outputs();
        if (outputs.empty()) refuse("an engine without outputs");
        const OutputVariable& first = outputs.front();
        const bool sugeno = first.defuzzifier->is_weighted();
        for (const OutputVariable& output : outputs) {
            if (const auto* weighted = dynamic_cast<const WeightedDefuzzifier*>(output.defuzzifier.get());
                weighted != nullptr && weighted->mode() == WeightedMode::tsukamoto) {
                refuse("Tsukamoto output '" + output.name + "': MATLAB's FIS has no Tsukamoto inference");
            }
            if (output.defuzzifier->is_weighted() != sugeno) {
                refuse("Mamdani and Sugeno outputs in one engine ('" + first.name + "' and '" + output.name +
                       "'): a FIS has one Type");
            }
            if (output.defuzzifier->type_name() != first.defuzzifier->type_name()) {
                refuse("outputs with different defuzzifiers ('" + first.name + "' " +
                       std::string(first.defuzzifier->type_name()) + ", '" + output.name + "' " +
                       std::string(output.defuzzifier->type_name()) + "): a FIS has one DefuzzMethod");
            }
            if (!(output.aggregation == first.aggregation)) {
                refuse("outputs with different aggregations ('" + first.name + "' and '" + output.name +
                       "'): a FIS has one AggMethod");
            }
            if (!sugeno && (output.defuzzifier->resolution() != kMatlabDefaultResolution ||
                            output.defuzzifier->sampling() != Sampling::endpoints)) {
                refuse("output '" + output.name + "' with " + describe(*output.defuzzifier) +
                       ": FIS cannot record a resolution, and MATLAB and Octave sample 101 endpoints; use "
                       "{\"type\": \"" + std::string(output.defuzzifier->type_name()) +
                       "\", \"resolution\": 101, \"sampling\": \"endpoints\"} to convert with that meaning");
            }
            if (output.lock_range) refuse("lock_range on output '" + output.name + "' (FIS has no such setting)");
            if (!std::isnan(output.default_value)) {
                refuse("a default value on output '" + output.name + "' (FIS outputs are NaN when no rule fires)");
            }
        }
        for (const InputVariable& input : engine_.inputs()) {
            if (input.lock_range) refuse("lock_range on input '" + input.name + "' (FIS has no such setting)");
        }
        const std::vector<RuleBlock>& blocks = engine_.rule_blocks();
        if (blocks.empty()) refuse("an engine without rule blocks");
        const RuleBlock& block = blocks.front();
        for (const RuleBlock& other : blocks) {
            if (!(other.conjunction == block.conjunction) || !(other.disjunction == block.disjunction) ||
                (!sugeno && !(other.implication == block.implication))) {
                refuse("rule blocks with different operators ('" + block.name + "' and '" + other.name +
                       "'): a FIS has one AndMethod, OrMethod and ImpMethod");
            }
        }

        if (engine_.consequent_hedging() == ConsequentHedging::cumulative) {
            for (const RuleBlock& each : blocks) {
                for (const Rule& rule : each.rules) {
                    if (consequent_hedging_matters(rule)) {
                        refuse("rule '" + rule.text + "': cumulative consequent hedging (fuzzylite's) passes its hedged "
                               "consequent's degree on to the next consequent, and Octave hedges each on its own");
                    }
                }
            }
        }
        std::size_t rule_count = 0;
        for (const RuleBlock& each : blocks) rule_count += each.rules.size();
        std::string out;
        out += "[System]\n";
        out += "Name='" + engine_.name() + "'\n";
        out += std::string("Type='") + (sugeno ? "sugeno" : "mamdani") + "'\n";
        out += "Version=2.0\n";
        out += "NumInputs=" + std::to_string(engine_.inputs().size()) + "\n";
        out += "NumOutputs=" + std::to_string(outputs.size()) + "\n";
        out += "NumRules=" + std::to_string(rule_count) + "\n";
        out += "AndMethod='" + spelling(detail::kFisTNorms, block.conjunction.name(), "conjunction") + "'\n";
        out += "OrMethod='" + spelling(detail::kFisSNorms, block.disjunction.name(), "disjunction") + "'\n";
        out += "ImpMethod='" + spelling(detail::kFisTNorms, block.implication.name(), "implication") + "'\n";
        // A Sugeno output that merges equal values (Octave's reading of AggMethod) says so there.
        const auto* merging = dynamic_cast<const WeightedDefuzzifier*>(first.defuzzifier.get());
        const SNorm aggregation = merging != nullptr && merging->merge() ? *merging->merge() : first.aggregation;
        out += "AggMethod='" + spelling(detail::kFisSNorms, aggregation.name(), "aggregation") + "'\n";
        out += "DefuzzMethod='" + spelling(detail::kFisDefuzzifiers, first.defuzzifier->type_name(), "defuzzifier") + "'\n";
        std::size_t index = 0;
        for (const InputVariable& input : engine_.inputs()) {
            out += "\n[Input" + std::to_string(++index) + "]\n";
            variable(out, input.name, input.range, input.terms);
        }
        index = 0;
        for (const OutputVariable& output : outputs) {
            out += "\n[Output" + std::to_string(++index) + "]\n";
            variable(out, output.name, output.range, output.terms);
        }
        out += "\n[Rules]\n";
        for (const RuleBlock& each : blocks) {
            for (const Rule& rule : each.rules) out += rule_line(rule, sugeno) + "\n";
        }
        return out;
    }

private:
    [[noreturn]] void refuse(const std::string& what) const {
        throw Error(source_, "", "cannot write as FIS: " + what);
    }

    static std::string describe(const Defuzzifier& defuzzifier) {
        if (defuzzifier.resolution() == 0) return "exact " + std::string(defuzzifier.type_name());
        return std::string(defuzzifier.type_name()) + " sampling " + std::to_string(defuzzifier.resolution()) +
               (defuzzifier.sampling() == Sampling::endpoints ? " endpoints" : " midpoints");
    }

    template <std::size_t N>
    std::string spelling(const std::array<detail::FisNorm, N>& table, std::string_view ours, std::string_view what) const {
        const std::optional<std::string_view> fis = detail::fis_spelling(table, ours);
        if (!fis) refuse(std::string(what) + " '" + std::string(ours) + "' (FIS has no name for it)");
        return std::string(*fis);
    }

    void variable(std::string& out, const std::string& name, Range range, const std::vector<NamedTerm>& terms) const {
        out += "Name='" + name + "'\n";
        out += "Range=[" + format_number(range.min) + " " + format_number(range.max) + "]\n";
        out += "NumMFs=" + std::to_string(terms.size()) + "\n";
        std::size_t index = 0;
        for (const NamedTerm& term : terms) {
            const Term& shape = *term.shape;
            if (!shape.is_sugeno() && shape.height() != 1.0) {
                refuse("term '" + name + "." + term.name + "' with height " + format_number(shape.height()) +
                       " (FIS MFs have no height)");
            }
            const detail::FisTerm fis = detail::ours_to_fis(shape.type_name(), shape.parameters());
            if (fis.type.empty()) {
                refuse("term '" + name + "." + term.name + "' of type " + std::string(shape.type_name()) +
                       " (FIS has no such MF)");
            }
            out += "MF" + std::to_string(++index) + "='" + term.name + "':'" + fis.type + "',[" +
                   format_numbers(fis.parameters) + "]\n";
        }
    }

    /// Collects the propositions of a flat conjunction or disjunction; false if mixed.
    static bool flatten(const Expression& expression, Expression::Kind& connective, std::vector<const Proposition*>& out) {
        if (expression.kind == Expression::Kind::proposition) {
            out.push_back(&expression.proposition);
            return true;
        }
        if (connective != Expression::Kind::proposition && connective != expression.kind) return false;
        connective = expression.kind;
        return flatten(*expression.left, connective, out) && flatten(*expression.right, connective, out);
    }

    /// The FIS code of a proposition: the 1-based term index, Octave's hedge in the fraction,
    /// negative for not. Octave negates after hedging (1 - mu^h), so "not" may only come last.
    std::string code(const Proposition& proposition, const Rule& rule, bool consequent, bool sugeno) const {
        std::vector<Hedge> hedges = proposition.hedges;  // in the order they apply
        const bool negated = !hedges.empty() && hedges.back().name() == "not";
        if (negated) hedges.pop_back();
        // The power the remaining hedges raise the degree to (very very = 4).
        double power = 1.0;
        for (const Hedge& hedge : hedges) {
            const std::string_view name = hedge.name();
            if (name == "very") {
                power *= 2.0;
            } else if (name == "somewhat") {
                power *= 0.5;
            } else if (name == "cubed") {
                power *= 3.0;
            } else if (name == "cube_root") {
                power /= 3.0;
            } else {
                refuse("rule '" + rule.text + "': the hedge '" + std::string(name) + "' has no FIS code" +
                       (name == "not" ? " where it stands (Octave negates last: 'not' must come first)" : ""));
            }
        }
        // Antecedents raise mu to the code's power h; Octave's Sugeno consequents take w^(1/h).
        const double h = consequent ? 1.0 / power : power;
        std::string hedge;
        if (hedges.empty()) {
        } else if (h == 0.5) {
            hedge = ".05";
        } else if (h == 2.0) {
            hedge = ".2";
        } else if (h == 3.0) {
            hedge = ".3";
        } else if (h == 4.0) {
            hedge = ".4";
        } else {
            refuse("rule '" + rule.text + "': FIS hedge codes raise a degree to the power 1/2, 2, 3 or 4 (" +
                   (consequent ? "w^(1/h) in a Sugeno consequent" : "mu^h") + "), and these hedges do not");
        }
        if (consequent && !sugeno && (negated || !hedge.empty())) {
            refuse("rule '" + rule.text + "': a hedged Mamdani consequent means another thing in Octave (it hedges the MF)");
        }
        return (negated ? "-" : "") + std::to_string(proposition.term + 1) + hedge;
    }

    std::string rule_line(const Rule& rule, bool sugeno) const {
        Expression::Kind connective = Expression::Kind::proposition;
        std::vector<const Proposition*> propositions;
        if (!flatten(*rule.antecedent, connective, propositions)) {
            refuse("rule '" + rule.text + "': it mixes 'and' and 'or', and a FIS rule is one or the other");
        }
        std::vector<std::string> antecedents(engine_.inputs().size(), "0");
        for (const Proposition* proposition : propositions) {
            if (antecedents[proposition->variable] != "0") {
                refuse("rule '" + rule.text + "': it tests input '" + engine_.inputs()[proposition->variable].name +
                       "' twice, and a FIS rule has one index per input");
            }
            antecedents[proposition->variable] = code(*proposition, rule, false, sugeno);
        }
        std::vector<std::string> consequents(engine_.outputs().size(), "0");
        for (const Proposition& proposition : rule.consequents) {
            if (consequents[proposition.variable] != "0") {
                refuse("rule '" + rule.text + "': it sets output '" + engine_.outputs()[proposition.variable].name +
                       "' twice, and a FIS rule has one index per output");
            }
            consequents[proposition.variable] = code(proposition, rule, true, sugeno);
        }
        std::string line;
        for (const std::string& each : antecedents) line += (line.empty() ? "" : " ") + each;
        line += ",";
        for (const std::string& each : consequents) line += " " + each;
        line += " (" + format_number(rule.weight) + ") : ";
        line += connective == Expression::Kind::disjunction ? "2" : "1";
        return line;
    }

    const Engine& engine_;
    std::string source_;
};

}  // namespace

std::string to_fis(const Engine& engine) { return Writer(engine).write(); }

}  // namespace fuzzy
