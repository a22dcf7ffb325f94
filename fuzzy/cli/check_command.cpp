// fuzzy check ENGINE.json: loading validates everything; then print what was loaded.

#include <iostream>
#include <memory>
#include <string>

#include "cli_common.hpp"
#include "fuzzy/defuzzifier/exact.hpp"
#include "fuzzy/defuzzifier/integral.hpp"
#include "fuzzy/engine.hpp"

namespace fuzzy::cli {
namespace {

struct CheckOptions {
    std::string engine_path;
    std::string input_format;  ///< empty: by extension
};

std::string describe_term(const NamedTerm& term) {
    const NumberFormat format;
    std::string text = cat({term.name, ": ", term.shape->type_name()});
    for (const double parameter : term.shape->parameters()) {
        text.append(" ").append(format_number(parameter, format));
    }
    if (term.shape->height() != 1.0) {
        text.append(" (height ").append(format_number(term.shape->height(), format)).append(")");
    }
    return text;
}

std::string describe_defuzzifier(const OutputVariable& output) {
    if (!output.defuzzifier) return "none";
    std::string text(output.defuzzifier->type_name());
    if (output.defuzzifier->resolution() > 0) {
        text.append(cat({" (resolution ", std::to_string(output.defuzzifier->resolution()), ")"}));
    } else if (const auto* integral = dynamic_cast<const IntegralDefuzzifier*>(output.defuzzifier.get());
               integral != nullptr && integral->exact()) {
        // Say so: "Centroid" alone reads as fuzzylite's default of 100 samples to its users.
        // Only Centroid and Bisector integrate; sets of a term exact integration cannot bound
        // (Function, a Discrete of many points) are sampled, and the user should know.
        std::string sampled;
        const bool integrates = text == "Centroid" || text == "Bisector";
        for (const NamedTerm& term : output.terms) {
            if (integrates && !exact_integration_supported(*term.shape)) sampled.append(sampled.empty() ? "" : ", ").append(term.name);
        }
        if (sampled.empty()) {
            text.append(" (exact)");
        } else {
            text.append(cat({" (exact; sampled at ", std::to_string(kDefaultResolution),
                             " points where these terms are implied: ", sampled, ")"}));
        }
    }
    return text;
}

template <typename Variable>
void print_variable_header(std::ostream& out, const Variable& variable) {
    out << "  " << variable.name << ' ' << format_range(variable.range.min, variable.range.max);
    if (!variable.unit.empty()) out << ' ' << variable.unit;
    if (variable.lock_range) out << ", lock-range";
}

template <typename Variable>
void print_terms(std::ostream& out, const Variable& variable) {
    for (const NamedTerm& term : variable.terms) out << "    " << describe_term(term) << '\n';
}

bool is_weighted(const OutputVariable& output) {
    return output.defuzzifier && output.defuzzifier->is_weighted();
}

/// Implication only clips fuzzy sets; a block whose consequents are all crisp ignores it.
bool uses_implication(const RuleBlock& block, const std::vector<OutputVariable>& outputs) {
    for (const Rule& rule : block.rules) {
        for (const Proposition& consequent : rule.consequents) {
            if (!is_weighted(outputs.at(consequent.variable))) return true;
        }
    }
    return false;
}

void print_summary(std::ostream& out, const Engine& engine) {
    const NumberFormat format;
    out << "engine: " << engine.name() << '\n';
    out << "type: " << to_string(engine.type()) << '\n';
    out << "source: " << engine.source() << '\n';
    if (!engine.description().empty()) out << "description: " << one_line(engine.description()) << '\n';

    out << "inputs: " << engine.inputs().size() << '\n';
    for (const InputVariable& input : engine.inputs()) {
        print_variable_header(out, input);
        out << ", " << input.terms.size() << " terms\n";
        print_terms(out, input);
    }

    out << "outputs: " << engine.outputs().size() << '\n';
    for (const OutputVariable& output : engine.outputs()) {
        print_variable_header(out, output);
        // Aggregation only matters for Mamdani outputs; a Sugeno output never aggregates sets.
        if (!is_weighted(output)) out << ", aggregation " << output.aggregation.name();
        if (output.lock_previous) out << ", lock-previous";
        out << ", defuzzifier " << describe_defuzzifier(output) << ", default "
            << format_number(output.default_value, format) << ", " << output.terms.size()
            << " terms\n";
        print_terms(out, output);
    }

    out << "rule blocks: " << engine.rule_blocks().size() << '\n';
    for (std::size_t b = 0; b < engine.rule_blocks().size(); ++b) {
        const RuleBlock& block = engine.rule_blocks()[b];
        out << "  " << (block.name.empty() ? cat({"block ", std::to_string(b + 1)}) : block.name) << ": "
            << block.rules.size() << " rules, conjunction " << block.conjunction.name()
            << ", disjunction " << block.disjunction.name();
        if (uses_implication(block, engine.outputs())) out << ", implication " << block.implication.name();
        if (block.activation != Activation{}) out << ", activation " << to_fll(block.activation);
        out << '\n';
    }
    out << "batch: " << engine.batch_path() << '\n';
    out << "ok: " << engine.inputs().size() << " inputs, " << engine.outputs().size()
        << " outputs, " << engine.rule_count() << " rules\n";
}

}  // namespace

Command add_check_command(CLI::App& parent) {
    auto options = std::make_shared<CheckOptions>();
    CLI::App* command = parent.add_subcommand("check", "Validate a rule file and print a summary");
    command->add_option("engine", options->engine_path, "Rule file (JSON, FLL, FCL or FIS), or - for stdin")
        ->type_name("ENGINE.json")
        ->required();
    add_format_option(*command, options->input_format);
    return {command, [options] {
                const Engine engine = load_any(options->engine_path, options->input_format);
                print_summary(std::cout, engine);
            }};
}

}  // namespace fuzzy::cli
