// fuzzy explain ENGINE.json NAME=VALUE ...: which rules fired, how strongly, and what each
// contributed to each output.

#include <algorithm>
#include <iostream>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "cli_common.hpp"
#include "fuzzy/engine.hpp"
#include "fuzzy/plot/svg.hpp"
#include "plot_command.hpp"

namespace fuzzy::cli {
namespace {

struct ExplainOptions {
    std::string engine_path;
    std::string input_format;  ///< empty: by extension
    std::string semantics;     ///< empty: the file's own (--semantics)
    std::vector<std::string> assignments;
    NumberFormat format;
    std::string svg_path;  ///< empty: no picture
};

/// A rule's text with each renamed variable shown by the file's own name (display_name: a
/// FIS file's '1in' rather than the identifier _1in the rule language needs). Rule text puts
/// blanks between words, parentheses aside. Term names are the engine's (a FIS term's own
/// name is not kept).
std::string display_rule(const Engine& engine, const std::string& text) {
    std::string shown;
    std::size_t at = 0;
    while (at < text.size()) {
        const std::size_t end = std::min(text.find(' ', at), text.size());
        std::string_view word(text.data() + at, end - at);
        std::size_t open = 0;
        while (open < word.size() && word[open] == '(') ++open;
        std::size_t close = word.size();
        while (close > open && word[close - 1] == ')') --close;
        const std::string core(word.substr(open, close - open));
        const std::string* replacement = nullptr;
        // A variable is the word before "is" (a term may share a variable's name).
        const bool variable = text.compare(end, 4, " is ") == 0;
        for (const InputVariable& input : engine.inputs()) {
            if (!variable) break;
            if (input.name == core) replacement = &display_name(input);
        }
        for (const OutputVariable& output : engine.outputs()) {
            if (!variable) break;
            if (output.name == core) replacement = &display_name(output);
        }
        shown.append(word.substr(0, open));
        shown.append(replacement != nullptr ? *replacement : core);
        shown.append(word.substr(close));
        if (end < text.size()) shown.push_back(' ');
        at = end + 1;
    }
    return shown;
}

void print_explanation(std::ostream& out, const Engine& engine, const std::vector<double>& given,
                       const Explanation& explanation, const NumberFormat& format) {
    out << "inputs:\n";
    for (std::size_t i = 0; i < engine.inputs().size(); ++i) {
        out << "  " << display_name(engine.inputs()[i]) << " = " << format_number(given[i], format);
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
        out << "  " << block_name << " rule " << fired.rule + 1 << ": " << display_rule(engine, fired.text) << '\n';
        out << "    activation " << format_number(fired.activation, format) << '\n';
        for (const FiredRule::Contribution& contribution : fired.contributions) {
            out << "    " << display_name(engine.outputs().at(contribution.output)) << " is "
                << contribution.term << ": value " << format_number(contribution.value, format)
                << ", share " << format_number(contribution.share, format) << '\n';
        }
    }

    out << "outputs:\n";
    for (std::size_t i = 0; i < explanation.outputs.size(); ++i) {
        out << "  " << display_name(engine.outputs()[i]) << " = "
            << format_number(explanation.outputs[i], format) << '\n';
    }
}

}  // namespace

Command add_explain_command(CLI::App& parent) {
    auto options = std::make_shared<ExplainOptions>();
    CLI::App* command = parent.add_subcommand(
        "explain", "Evaluate once and list the fired rules with their activation and contributions");
    command->add_option("engine", options->engine_path, "Rule file (JSON, FLL, FCL or FIS), or - for stdin")
        ->type_name("ENGINE.json")
        ->required();
    command->add_option("inputs", options->assignments, "One NAME=VALUE per input variable")
        ->type_name("NAME=VALUE");
    add_decimals_option(*command, options->format);
    add_format_option(*command, options->input_format);
    add_semantics_option(*command, options->semantics);
    command->add_option("--svg", options->svg_path, "Also write the inference as an SVG rule viewer")
        ->type_name("FILE");
    return {command, [options] {
                const Engine engine = load_any(options->engine_path, options->input_format, options->semantics);
                const std::vector<double> inputs = parse_assignments(engine, options->assignments);
                const Explanation explanation = engine.explain(inputs);
                // Written first: if it fails, nothing has gone to standard output.
                if (!options->svg_path.empty()) {
                    write_text_file(options->svg_path, plot::plot_inference(engine, inputs));
                }
                print_explanation(std::cout, engine, inputs, explanation, options->format);
            }};
}

}  // namespace fuzzy::cli
