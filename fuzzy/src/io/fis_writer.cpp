#include "fuzzy/io/fis_writer.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/defuzzifier.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/io/fis_reader.hpp"
#include "fuzzy/io/fll_reader.hpp"
#include "fuzzy/rule.hpp"
#include "fuzzy/term.hpp"
#include "fuzzy/term/function.hpp"
#include "fuzzy/variable.hpp"
#include "io/fis_names.hpp"
#include "number_text.hpp"

namespace fuzzy {
namespace {

class Writer {
public:
    Writer(const Engine& engine, const FisOptions& reading)
        : engine_(engine), source_(engine.source()), reading_(reading), fuzzylite_(reading.fuzzylite_dialect) {}

    std::string write() {
        const std::vector<OutputVariable>& outputs = engine_.outputs();
        if (outputs.empty()) refuse("an engine without outputs");
        const std::string type = system_type();
        const bool sugeno = type == "sugeno" || type == "tsukamoto";
        // The outputs DefuzzMethod and AggMethod speak for: all, but in a hybrid file the
        // integrating ones only (its Sugeno outputs are WeightedAverage by the reader's rule).
        std::vector<const OutputVariable*> named;
        for (const OutputVariable& output : outputs) {
            if (type != "hybrid" || !output.defuzzifier->is_weighted()) named.push_back(&output);
        }
        const OutputVariable& first = *named.front();
        const int resolution = reading_.resolution;
        const Sampling sampling = reading_.sampling;
        for (const OutputVariable* each : named) {
            const OutputVariable& output = *each;
            if (output.defuzzifier->type_name() != first.defuzzifier->type_name()) {
                refuse("outputs with different defuzzifiers ('" + first.name + "' " +
                       std::string(first.defuzzifier->type_name()) + ", '" + output.name + "' " +
                       std::string(output.defuzzifier->type_name()) + "): a FIS has one DefuzzMethod");
            }
            if (!(output.aggregation == first.aggregation)) {
                refuse("outputs with different aggregations ('" + first.name + "' and '" + output.name +
                       "'): a FIS has one AggMethod");
            }
            if (!output.defuzzifier->is_weighted() &&
                (output.defuzzifier->resolution() != resolution || output.defuzzifier->sampling() != sampling)) {
                const std::string samples = std::to_string(resolution) + (sampling == Sampling::endpoints ? " endpoints" : " midpoints");
                const std::string who = resolution == kMatlabDefaultResolution && sampling == Sampling::endpoints
                                            ? "MATLAB and Octave sample 101 endpoints"
                                        : resolution == kFuzzyliteDefaultResolution && sampling == Sampling::midpoints
                                            ? "fuzzylite samples 100 midpoints"
                                            : "the reader is to sample " + samples;
                refuse("output '" + output.name + "' with " + describe(*output.defuzzifier) + ": FIS cannot record a resolution, and " +
                       who + "; use {\"type\": \"" + std::string(output.defuzzifier->type_name()) + "\", \"resolution\": " +
                       std::to_string(resolution) + ", \"sampling\": \"" +
                       (sampling == Sampling::endpoints ? "endpoints" : "midpoints") + "\"} to convert with that meaning");
            }
        }
        for (const OutputVariable& output : outputs) {
            const auto* weighted = dynamic_cast<const WeightedDefuzzifier*>(output.defuzzifier.get());
            if (weighted != nullptr && fuzzylite_ && weighted->merge()) {
                refuse("output '" + output.name + "' merges equal Sugeno values (Octave's reading of AggMethod), which "
                       "fuzzylite does not do");
            }
            if (type == "hybrid" && weighted != nullptr &&
                (weighted->type_name() != "WeightedAverage" || weighted->mode() == WeightedMode::tsukamoto)) {
                refuse("output '" + output.name + "' (" + std::string(weighted->type_name()) +
                       (weighted->mode() == WeightedMode::tsukamoto ? " Tsukamoto" : "") +
                       ") beside integrating outputs: a hybrid FIS file's weighted outputs are Takagi-Sugeno WeightedAverage");
            }
            if (output.lock_range) refuse("lock_range on output '" + output.name + "' (FIS has no such setting)");
            if (output.lock_previous) refuse("lock_previous on output '" + output.name + "' (FIS has no such setting)");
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

        // fuzzylite's reading hedges cumulatively, Octave's independently.
        const ConsequentHedging reading = fuzzylite_ ? ConsequentHedging::cumulative : ConsequentHedging::independent;
        if (engine_.consequent_hedging() != reading) {
            for (const RuleBlock& each : blocks) {
                for (const Rule& rule : each.rules) {
                    if (!consequent_hedging_matters(rule)) continue;
                    if (fuzzylite_) {
                        refuse("rule '" + rule.text + "': independent consequent hedging, and fuzzylite passes a hedged "
                               "consequent's degree on to the next consequent");
                    }
                    refuse("rule '" + rule.text + "': cumulative consequent hedging (fuzzylite's) passes its hedged "
                           "consequent's degree on to the next consequent, and Octave hedges each on its own");
                }
            }
        }
        std::size_t rule_count = 0;
        for (const RuleBlock& each : blocks) rule_count += each.rules.size();
        std::string out;
        out += "[System]\n";
        out += "Name='" + engine_.name() + "'\n";
        out += "Type='" + type + "'\n";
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
            variable(out, file_name(input), input.range, input.terms);
        }
        index = 0;
        for (const OutputVariable& output : outputs) {
            out += "\n[Output" + std::to_string(++index) + "]\n";
            variable(out, file_name(output), output.range, output.terms);
        }
        out += "\n[Rules]\n";
        for (const RuleBlock& each : blocks) {
            for (const Rule& rule : each.rules) out += rule_line(rule, sugeno) + "\n";
        }
        return out;
    }

private:
    /// The file's Type, from its outputs' kinds; refuses what the dialect has no Type for.
    std::string system_type() const {
        const std::vector<OutputVariable>& outputs = engine_.outputs();
        const OutputVariable* weighted = nullptr;
        const OutputVariable* integrating = nullptr;
        const OutputVariable* tsukamoto = nullptr;
        for (const OutputVariable& output : outputs) {
            const auto* each = dynamic_cast<const WeightedDefuzzifier*>(output.defuzzifier.get());
            if (each == nullptr) {
                if (integrating == nullptr) integrating = &output;
                continue;
            }
            if (weighted == nullptr) weighted = &output;
            if (each->mode() == WeightedMode::tsukamoto && tsukamoto == nullptr) tsukamoto = &output;
        }
        if (!fuzzylite_) {
            if (tsukamoto != nullptr) {
                refuse("Tsukamoto output '" + tsukamoto->name + "': MATLAB's FIS has no Tsukamoto inference "
                       "(fuzzylite's dialect has)");
            }
            if (weighted != nullptr && integrating != nullptr) {
                refuse("Mamdani and Sugeno outputs in one engine ('" + integrating->name + "' and '" + weighted->name +
                       "'): a FIS has one Type (fuzzylite's dialect has 'hybrid')");
            }
        }
        if (weighted == nullptr) return "mamdani";
        if (integrating != nullptr) {
            // fuzzylite's FIS importer gives every output the file's DefuzzMethod: beside an
            // integrating output, a weighted one would be read back as another engine.
            refuse("Mamdani and Sugeno outputs in one engine ('" + integrating->name + "' and '" + weighted->name +
                   "'): fuzzylite's FIS importer gives every output the file's DefuzzMethod, so its 'hybrid' FIS "
                   "integrates Sugeno outputs (write FLL to keep them weighted)");
        }
        return tsukamoto != nullptr && fuzzylite_ ? "tsukamoto" : "sugeno";
    }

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

    /// The name a FIS file gave the variable ('LDL-Level'), so that FIS -> engine -> FIS keeps
    /// it; fuzzylite's importer would rename it, so its dialect gets our identifier.
    template <class Variable>
    std::string file_name(const Variable& variable) const {
        const bool original = !variable.original_name.empty() && !fuzzylite_ &&
                              variable.original_name.find('\'') == std::string::npos;
        return original ? variable.original_name : variable.name;
    }

    void variable(std::string& out, const std::string& name, Range range, const std::vector<NamedTerm>& terms) const {
        out += "Name='" + name + "'\n";
        out += "Range=[" + detail::shortest_text(range.min) + " " + detail::shortest_text(range.max) + "]\n";
        out += "NumMFs=" + std::to_string(terms.size()) + "\n";
        std::size_t index = 0;
        for (const NamedTerm& term : terms) {
            const Term& shape = *term.shape;
            if (!shape.is_sugeno() && shape.height() != 1.0) {
                refuse("term '" + name + "." + term.name + "' with height " + detail::shortest_text(shape.height()) +
                       " (FIS MFs have no height)");
            }
            out += "MF" + std::to_string(++index) + "='" + term.name + "':'";
            if (const auto* function = dynamic_cast<const FunctionTerm*>(&shape); function != nullptr && fuzzylite_) {
                out += "function',[" + function->canonical_formula(input_names_, output_names_) + "]\n";
                continue;
            }
            const detail::FisTerm fis = fuzzylite_ ? detail::ours_to_fuzzylite_fis(shape.type_name(), shape.parameters())
                                                   : detail::ours_to_fis(shape.type_name(), shape.parameters());
            if (fis.type.empty()) {
                const detail::FisTerm extension = detail::ours_to_fuzzylite_fis(shape.type_name(), shape.parameters());
                const bool function = shape.type_name() == "Function";
                refuse("term '" + name + "." + term.name + "' of type " + std::string(shape.type_name()) + " (FIS has no such MF" +
                       (!fuzzylite_ && (function || !extension.type.empty())
                            ? "; fuzzylite's dialect has '" + (function ? std::string("function") : extension.type) + "')"
                            : ")"));
            }
            out += fis.type + "',[" + detail::shortest_texts(fis.parameters) + "]\n";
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
        if (fuzzylite_) return (negated ? "-" : "") + fuzzylite_code(proposition, hedges, rule);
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

    /// fuzzylite's FisExporter codes: the term index with one hedge's fraction, or 0.99 for any.
    std::string fuzzylite_code(const Proposition& proposition, const std::vector<Hedge>& hedges, const Rule& rule) const {
        std::string names;
        for (const Hedge& hedge : hedges) names += (names.empty() ? "" : " ") + std::string(hedge.name());
        std::string index = std::to_string(proposition.term + 1);
        if (names.empty()) return index;
        if (names == "any") return "0.99";
        if (names == "seldom") return index + ".01";
        if (names == "somewhat") return index + ".05";
        if (names == "very") return index + ".2";
        if (names == "extremely") return index + ".3";
        if (names == "very very") return index + ".4";
        refuse("rule '" + rule.text + "': fuzzylite's FIS codes are one of seldom, somewhat, very, extremely, "
               "very very or any (then 'not' outermost), not '" + names + "'");
    }

    std::string rule_line(const Rule& rule, bool sugeno) const {
        Expression::Kind connective = Expression::Kind::proposition;
        std::vector<const Proposition*> propositions;
        if (!flatten(*rule.antecedent, connective, propositions)) {
            refuse("rule '" + rule.text + "': it mixes 'and' and 'or', and a FIS rule is one or the other");
        }
        std::vector<std::string> antecedents(engine_.inputs().size(), "0");
        for (const Proposition* proposition : propositions) {
            if (proposition->output) {
                // fuzzylite's exporter writes such rules without their antecedent; we refuse.
                refuse("rule '" + rule.text + "': it tests output '" + engine_.outputs()[proposition->variable].name +
                       "' (a chained engine), and a FIS rule's antecedent indices are the inputs'");
            }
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
        line += " (" + detail::shortest_text(rule.weight) + ") : ";
        line += connective == Expression::Kind::disjunction ? "2" : "1";
        return line;
    }

    static std::vector<std::string> names_of(const auto& variables) {
        std::vector<std::string> names;
        for (const auto& variable : variables) names.push_back(variable.name);
        return names;
    }

    const Engine& engine_;
    std::string source_;
    FisOptions reading_;
    bool fuzzylite_;
    std::vector<std::string> input_names_ = names_of(engine_.inputs());
    std::vector<std::string> output_names_ = names_of(engine_.outputs());
};

}  // namespace

std::string to_fis(const Engine& engine, const FisOptions& reading) { return Writer(engine, reading).write(); }

}  // namespace fuzzy
