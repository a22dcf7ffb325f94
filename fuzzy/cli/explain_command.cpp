// fuzzy explain ENGINE.json NAME=VALUE ...: which rules fired, how strongly, and what each
// contributed to each output.

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "fuzzy/engine.hpp"

namespace fuzzy::cli {
namespace {

struct ExplainOptions {
    std::string engine_path;
    std::vector<std::string> assignments;
    NumberFormat format;
};

void print_explanation(std::ostream& out, const Engine& engine, const std::vector<double>& given,
                       const Explanation& explanation, const NumberFormat& format) {
    out << "inputs:\n";
    for (std::size_t i = 0; i < engine.inputs().size(); ++i) {
        out << "  " << engine.inputs()[i].name << " = " << format_number(given[i], format);
        // Say so when range locking or infinity handling changed what the rules saw.
        if (i < explanation.inputs.size()) {
            const double used = explanation.inputs[i];
            const bool same = used == given[i] || (used != used && given[i] != given[i]);
            if (!same) out << " (used as " << format_number(used, format) << ")";
        }
        out << '\n';
    }

    out << "fired rules: " << explanation.fired.size() << " of " << engine.rule_count() << '\n';
    for (const FiredRule& fired : explanation.fired) {
        const RuleBlock& block = engine.rule_blocks().at(fired.block);
        const std::string block_name =
            block.name.empty() ? cat({"block ", std::to_string(fired.block + 1)}) : block.name;
        out << "  " << block_name << " rule " << fired.rule + 1 << ": " << fired.text << '\n';
        out << "    activation " << format_number(fired.activation, format) << '\n';
        for (const FiredRule::Contribution& contribution : fired.contributions) {
            out << "    " << engine.outputs().at(contribution.output).name << " is "
                << contribution.term << ": value " << format_number(contribution.value, format)
                << ", share " << format_number(contribution.share, format) << '\n';
        }
    }

    out << "outputs:\n";
    for (std::size_t i = 0; i < explanation.outputs.size(); ++i) {
        out << "  " << engine.outputs()[i].name << " = "
            << format_number(explanation.outputs[i], format) << '\n';
    }
}

}  // namespace

Command add_explain_command(CLI::App& parent) {
    auto options = std::make_shared<ExplainOptions>();
    CLI::App* command = parent.add_subcommand(
        "explain", "Evaluate once and list the fired rules with their activation and contributions");
    command->add_option("engine", options->engine_path, "Rule file (JSON), or - for stdin")
        ->type_name("ENGINE.json")
        ->required();
    command->add_option("inputs", options->assignments, "One NAME=VALUE per input variable")
        ->type_name("NAME=VALUE");
    add_decimals_option(*command, options->format);
    return {command, [options] {
                const Engine engine = load_engine_file(options->engine_path);
                const std::vector<double> inputs = parse_assignments(engine, options->assignments);
                const Explanation explanation = engine.explain(inputs);
                print_explanation(std::cout, engine, inputs, explanation, options->format);
            }};
}

}  // namespace fuzzy::cli
