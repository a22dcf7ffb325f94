#include "fuzzy/io/fcl_writer.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fuzzy/defuzzifier.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/io/fll_reader.hpp"
#include "fuzzy/rule.hpp"
#include "fuzzy/term.hpp"
#include "fuzzy/term/function.hpp"
#include "fuzzy/variable.hpp"
#include "io/fuzzylite_rules.hpp"
#include "number_text.hpp"

namespace fuzzy {
namespace {

// The FCL that fuzzylite 6 writes and reads (FclExporter / FclImporter), with full-precision
// numbers: fuzzylite's own writer rounds to 3 decimals.
constexpr std::string_view kIndent = "  ";

/// Our name and the FCL keyword fuzzylite uses for it; fuzzylite reads its class names too,
/// which is what we write for a norm without an abbreviation.
struct Keyword {
    std::string_view ours;
    std::string_view fcl;
};

constexpr std::array<Keyword, 16> kNorms = {{{"Minimum", "MIN"},
                                             {"AlgebraicProduct", "PROD"},
                                             {"BoundedDifference", "BDIF"},
                                             {"DrasticProduct", "DPROD"},
                                             {"EinsteinProduct", "EPROD"},
                                             {"HamacherProduct", "HPROD"},
                                             {"NilpotentMinimum", "NMIN"},
                                             {"Maximum", "MAX"},
                                             {"AlgebraicSum", "ASUM"},
                                             {"BoundedSum", "BSUM"},
                                             {"DrasticSum", "DSUM"},
                                             {"EinsteinSum", "ESUM"},
                                             {"HamacherSum", "HSUM"},
                                             {"NilpotentMaximum", "NMAX"},
                                             {"NormalizedSum", "NSUM"},
                                             {"UnboundedSum", "UnboundedSum"}}};
constexpr std::array<Keyword, 7> kMethods = {{{"Centroid", "COG"},
                                              {"Bisector", "COA"},
                                              {"MeanOfMaximum", "MM"},
                                              {"SmallestOfMaximum", "LM"},
                                              {"LargestOfMaximum", "RM"},
                                              {"WeightedAverage", "COGS"},
                                              {"WeightedSum", "COGSS"}}};
constexpr std::array<std::string_view, 20> kTerms = {
    "Bell",      "Binary",    "Concave",  "Constant", "Cosine",   "Discrete",          "Gaussian",
    "GaussianProduct", "Linear", "PiShape", "Ramp",   "Rectangle", "SShape",           "Sigmoid",
    "SigmoidDifference", "SigmoidProduct", "Spike", "Trapezoid", "Triangle", "ZShape"};

template <std::size_t N>
std::string keyword(const std::array<Keyword, N>& table, std::string_view ours, std::string_view what,
                    const std::string& source) {
    for (const Keyword& entry : table) {
        if (entry.ours == ours) return std::string(entry.fcl);
    }
    throw Error(source, "", "cannot write " + std::string(what) + " '" + std::string(ours) +
                                "' as FCL: fuzzylite 6 has no such class");
}

/// Free text as a comment; "*)" would end it early.
std::string comment(std::string_view text) {
    std::string result;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '*' && i + 1 < text.size() && text[i + 1] == ')') {
            result += "* ";
        } else {
            result += (c == '\n' || c == '\r') ? ' ' : c;
        }
    }
    return "(* " + result + " *)";
}

void line(std::string& out, std::string_view text) { out.append(kIndent).append(text).append("\n"); }

void write_terms(std::string& out, const std::vector<NamedTerm>& terms, const std::string& source,
                 std::span<const std::string> input_names, std::span<const std::string> output_names) {
    for (const NamedTerm& named : terms) {
        const Term& term = *named.shape;
        if (const auto* function = dynamic_cast<const FunctionTerm*>(&term)) {
            line(out, "TERM " + named.name + " := Function " + function->canonical_formula(input_names, output_names) + ";");
            continue;
        }
        const std::string_view type = term.type_name();
        bool known = false;
        for (const std::string_view name : kTerms) known = known || name == type;
        if (!known) {
            throw Error(source, "", "cannot write term type '" + std::string(type) + "' as FCL: fuzzylite 6 has no such class");
        }
        const std::vector<double> parameters = term.parameters();
        std::string text = "TERM " + named.name + " := ";
        if (type == "Constant") {
            text += detail::shortest_text(parameters.at(0));  // the standard's singleton
        } else if (type == "Discrete" && term.height() == 1.0) {
            for (std::size_t i = 0; i + 1 < parameters.size(); i += 2) {
                if (i > 0) text += ' ';
                text += "(" + detail::shortest_text(parameters[i]) + ", " + detail::shortest_text(parameters[i + 1]) + ")";
            }
        } else {
            text += type;
            for (const double value : parameters) text += " " + detail::shortest_text(value);
            // Linear has no height: an extra number would be another coefficient.
            if (!term.is_sugeno() && term.height() != 1.0) text += " " + detail::shortest_text(term.height());
        }
        line(out, text + ";");
    }
}

std::string method(const Defuzzifier& defuzzifier, const std::string& name, const std::string& source) {
    std::string fcl = keyword(kMethods, defuzzifier.type_name(), "defuzzifier", source);
    if (!defuzzifier.is_weighted() && defuzzifier.resolution() != kFuzzyliteDefaultResolution) {
        const std::string resolution =
            defuzzifier.resolution() == 0 ? "exact integration (resolution 0)"
                                          : "resolution " + std::to_string(defuzzifier.resolution());
        throw Error(source, "",
                    "cannot write output '" + name + "' as FCL: its " + std::string(defuzzifier.type_name()) + " uses " +
                        resolution + ", but FCL has no resolution and its readers sample " +
                        std::to_string(kFuzzyliteDefaultResolution) + " points (use resolution " +
                        std::to_string(kFuzzyliteDefaultResolution) + ", or write FLL or JSON)");
    }
    return fcl;
}

}  // namespace

std::string to_fcl(const Engine& engine) {
    const std::string& source = engine.source();
    detail::check_rules_for_fuzzylite(engine, "FCL");
    const std::vector<InputVariable>& inputs = engine.inputs();
    const std::vector<OutputVariable>& outputs = engine.outputs();
    std::vector<std::string> input_names;
    for (const InputVariable& input : inputs) input_names.push_back(input.name);
    std::vector<std::string> output_names;
    for (const OutputVariable& output : outputs) output_names.push_back(output.name);
    std::string out;
    out += "FUNCTION_BLOCK " + engine.name() + "\n";
    if (!engine.description().empty()) out += comment(engine.description()) + "\n";

    out += "\nVAR_INPUT\n";
    for (const InputVariable& input : inputs) line(out, input.name + ": REAL;");
    out += "END_VAR\n\nVAR_OUTPUT\n";
    for (const OutputVariable& output : outputs) line(out, output.name + ": REAL;");
    out += "END_VAR\n";

    for (const InputVariable& input : inputs) {
        out += "\nFUZZIFY " + input.name + "\n";
        if (!input.description.empty()) line(out, comment(input.description));
        line(out, "RANGE := (" + detail::shortest_text(input.range.min) + " .. " + detail::shortest_text(input.range.max) + ");");
        write_terms(out, input.terms, source, input_names, output_names);
        // Not in fuzzylite 6's FCL (it rejects LOCK here), but dropping it would change the outputs.
        if (input.lock_range) line(out, "LOCK : RANGE;");
        out += "END_FUZZIFY\n";
    }

    for (const OutputVariable& output : outputs) {
        out += "\nDEFUZZIFY " + output.name + "\n";
        if (!output.description.empty()) line(out, comment(output.description));
        line(out, "RANGE := (" + detail::shortest_text(output.range.min) + " .. " + detail::shortest_text(output.range.max) + ");");
        write_terms(out, output.terms, source, input_names, output_names);
        if (!output.defuzzifier) throw Error(source, "", "cannot write output '" + output.name + "' as FCL: no defuzzifier");
        if (const auto* weighted = dynamic_cast<const WeightedDefuzzifier*>(output.defuzzifier.get());
            weighted != nullptr && weighted->merge()) {
            throw Error(source, "",
                        "cannot write output '" + output.name + "' as FCL: its " + std::string(weighted->type_name()) +
                            " merges equal values by " + std::string(weighted->merge()->name()) +
                            " (Octave's Sugeno aggregation), which FCL readers do not");
        }
        line(out, "METHOD : " + method(*output.defuzzifier, output.name, source) + ";");
        // Sugeno outputs have no fuzzy set to aggregate; fuzzylite writes no ACCU for them.
        if (!output.defuzzifier->is_weighted()) {
            line(out, "ACCU : " + keyword(kNorms, output.aggregation.name(), "aggregation", source) + ";");
        }
        // fuzzylite writes keep-the-previous-value as "| NC" after the default.
        line(out, "DEFAULT := " + detail::shortest_text(output.default_value) + (output.lock_previous ? " | NC;" : ";"));
        if (output.lock_range) line(out, "LOCK : RANGE;");
        out += "END_DEFUZZIFY\n";
    }

    for (const RuleBlock& block : engine.rule_blocks()) {
        out += "\nRULEBLOCK " + block.name + "\n";
        if (!block.description.empty()) line(out, comment(block.description));
        line(out, "AND : " + keyword(kNorms, block.conjunction.name(), "conjunction", source) + ";");
        line(out, "OR : " + keyword(kNorms, block.disjunction.name(), "disjunction", source) + ";");
        line(out, "ACT : " + keyword(kNorms, block.implication.name(), "implication", source) + ";");
        std::size_t number = 0;
        for (const Rule& rule : block.rules) {
            line(out, "RULE " + std::to_string(++number) + " : " + to_string(rule, inputs, outputs) + ";");
        }
        out += "END_RULEBLOCK\n";
    }
    out += "\nEND_FUNCTION_BLOCK\n";
    return out;
}

}  // namespace fuzzy
