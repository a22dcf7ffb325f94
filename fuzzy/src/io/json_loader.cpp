#include "fuzzy/io/json_loader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <span>
#include <sstream>
#include <string>

#include "fuzzy/defuzzifier/weighted.hpp"
#include "fuzzy/term/constant.hpp"
#include "io/json_reader.hpp"
#include "io/text_file.hpp"

namespace fuzzy {
namespace {

using detail::JsonNode;

// Rethrows a location-less registry error (bad parameters, unknown type) at `node`.
template <class Function>
auto at_node(const JsonNode& node, Function&& function) {
    try {
        return function();
    } catch (const Error& error) {
        if (!error.location().empty()) throw;
        node.fail(error.detail());
    }
}

Range read_range(const JsonNode& node) {
    if (node.array_size() != 2) node.fail("expected [min, max]");
    return Range{node.at(std::size_t{0}).as_number(), node.at(std::size_t{1}).as_number()};
}

/// The engine's variable names, inputs and outputs each in declaration order (a Function may
/// name any of them, also ones declared after its own variable).
struct VariableNames {
    std::vector<std::string> inputs, outputs;
};

std::vector<NamedTerm> read_terms(const JsonNode& node, const VariableNames& names) {
    std::vector<NamedTerm> terms;
    const std::size_t count = node.array_size();
    for (std::size_t t = 0; t < count; ++t) {
        const JsonNode term = node.at(t);
        term.expect_object({"name", "type", "parameters", "height", "formula"});
        NamedTerm named;
        named.name = term.at("name").as_string();
        const JsonNode type = term.at("type");
        const std::string type_name = type.as_string();
        // A Function is defined by its formula; every other type by its parameters.
        const bool function = type_name == "Function";
        std::vector<double> values;
        if (!function || term.has("parameters")) {
            const JsonNode parameters = term.at("parameters");
            const std::size_t n = parameters.array_size();
            for (std::size_t p = 0; p < n; ++p) values.push_back(parameters.at(p).as_number());
        }
        double height = 1.0;
        if (term.has("height")) {
            const JsonNode height_node = term.at("height");
            height = height_node.as_number();
            if (!(height >= 0.0 && height <= 1.0)) height_node.fail("term height must lie in [0, 1]");
        }
        std::string formula;
        if (function) {
            formula = term.at("formula").as_string();
        } else if (term.has("formula")) {
            term.at("formula").fail("only a Function term has a formula");
        }
        TermContext context;
        context.input_names = names.inputs;
        context.output_names = names.outputs;
        context.formula = formula;
        const auto build = [&] { return make_term(type_name, values, height, context); };
        // Unknown types point at "type", bad parameters at "parameters" (a Function's at "formula").
        const auto known_types = term_type_names();
        if (std::find(known_types.begin(), known_types.end(), type_name) == known_types.end()) {
            at_node(type, build);
        }
        if (function && !term.has("parameters")) {
            named.shape = at_node(term.at("formula"), build);
        } else {
            named.shape = at_node(term.at("parameters"), build);
        }
        terms.push_back(std::move(named));
    }
    return terms;
}

std::shared_ptr<const Defuzzifier> read_defuzzifier(const JsonNode& node) {
    // Without a resolution, integrating defuzzifiers are exact where the set allows it.
    if (node.value().is_string()) {
        return at_node(node, [&] { return make_defuzzifier(node.as_string(), 0); });
    }
    node.expect_object({"type", "resolution", "sampling", "mode", "merge"});
    const int resolution = node.has("resolution") ? node.at("resolution").as_int(1, 10'000'000) : 0;
    Sampling sampling = Sampling::midpoints;
    if (node.has("sampling")) {
        const JsonNode mode = node.at("sampling");
        const std::string name = mode.as_string();
        if (name == "endpoints") {
            sampling = Sampling::endpoints;
        } else if (name != "midpoints") {
            mode.fail("expected \"midpoints\" or \"endpoints\", got \"" + name + "\"");
        }
        if (!node.has("resolution")) {
            mode.fail("\"sampling\" needs a \"resolution\" (exact integration does not sample)");
        }
    }
    const JsonNode type = node.at("type");
    auto defuzzifier = at_node(type, [&] { return make_defuzzifier(type.as_string(), resolution, sampling); });
    WeightedMode weighted_mode = WeightedMode::takagi_sugeno;
    if (node.has("mode")) {
        const JsonNode mode = node.at("mode");
        const std::string name = mode.as_string();
        if (!defuzzifier->is_weighted()) {
            mode.fail("\"mode\" applies to WeightedAverage and WeightedSum only, not " + type.as_string());
        }
        if (name == "Tsukamoto") {
            weighted_mode = WeightedMode::tsukamoto;
        } else if (name != "TakagiSugeno") {
            mode.fail("expected \"TakagiSugeno\" or \"Tsukamoto\", got \"" + name + "\"");
        }
    }
    std::optional<SNorm> merge;
    if (node.has("merge")) {
        const JsonNode norm = node.at("merge");
        if (!defuzzifier->is_weighted()) {
            norm.fail("\"merge\" applies to WeightedAverage and WeightedSum only, not " + type.as_string());
        }
        merge = at_node(norm, [&] { return find_snorm(norm.as_string()); });
    }
    if (weighted_mode != WeightedMode::takagi_sugeno || merge.has_value()) {
        if (defuzzifier->type_name() == "WeightedSum") return std::make_shared<WeightedSum>(weighted_mode, merge);
        return std::make_shared<WeightedAverage>(weighted_mode, merge);
    }
    return defuzzifier;
}

InputVariable read_input(const JsonNode& node, const VariableNames& names) {
    node.expect_object({"name", "unit", "range", "lock_range", "terms"});
    InputVariable input;
    input.name = node.at("name").as_string();
    input.unit = node.string_or("unit", "");
    input.description = node.string_or("description", "");
    input.range = read_range(node.at("range"));
    input.lock_range = node.bool_or("lock_range", false);
    input.terms = read_terms(node.at("terms"), names);
    return input;
}

OutputVariable read_output(const JsonNode& node, const VariableNames& names) {
    node.expect_object({"name", "unit", "range", "lock_range", "lock_previous", "default", "aggregation", "defuzzifier", "terms"});
    OutputVariable output;
    output.name = node.at("name").as_string();
    output.unit = node.string_or("unit", "");
    output.description = node.string_or("description", "");
    output.range = read_range(node.at("range"));
    output.lock_range = node.bool_or("lock_range", false);
    output.lock_previous = node.bool_or("lock_previous", false);
    if (node.has("default") && !node.at("default").value().is_null()) {
        output.default_value = node.at("default").as_number();
    }
    if (node.has("aggregation")) {
        const JsonNode aggregation = node.at("aggregation");
        output.aggregation = at_node(aggregation, [&] { return find_snorm(aggregation.as_string()); });
    }
    output.defuzzifier = read_defuzzifier(node.at("defuzzifier"));
    output.terms = node.has("terms") ? read_terms(node.at("terms"), names) : std::vector<NamedTerm>{};
    return output;
}

// A name for the Constant term a numeric table cell stands for: -22.5 -> "c_m22_5".
std::string constant_term_name(double value) {
    char buffer[64];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    std::string name = "c_";
    for (const char* c = buffer; c != (ec == std::errc() ? end : buffer); ++c) {
        if (*c == '-') name += 'm';
        else if (*c == '.') name += '_';
        else if (*c == '+') continue;
        else name += *c;
    }
    return name;
}

struct TableAxis {
    std::vector<std::size_t> variables;           // input indices, slowest first
    std::vector<std::vector<std::string>> terms;  // per variable
    std::size_t size = 1;
    std::string description;                      // "d_obs x phi = 2 x 5"
};

TableAxis read_axis(const JsonNode& node, const std::vector<InputVariable>& inputs,
                    std::vector<bool>& used) {
    TableAxis axis;
    const std::size_t count = node.array_size();
    if (count == 0) node.fail("expected at least one variable");
    std::string names;
    std::string sizes;
    for (std::size_t i = 0; i < count; ++i) {
        const JsonNode spec = node.at(i);
        JsonNode variable_node = spec;
        std::optional<JsonNode> terms_node;
        if (spec.value().is_object()) {
            spec.expect_object({"variable", "terms"});
            variable_node = spec.at("variable");
            if (spec.has("terms")) terms_node = spec.at("terms");
        }
        const std::string name = variable_node.as_string();
        std::size_t index = inputs.size();
        for (std::size_t v = 0; v < inputs.size(); ++v) {
            if (inputs[v].name == name) index = v;
        }
        if (index == inputs.size()) {
            std::string known;
            for (const auto& input : inputs) known += (known.empty() ? "" : ", ") + input.name;
            variable_node.fail("unknown input '" + name + "' (known inputs: " + known + ")");
        }
        if (used[index]) variable_node.fail("input '" + name + "' appears twice in the table");
        used[index] = true;
        std::vector<std::string> terms;
        if (terms_node) {
            const std::size_t n = terms_node->array_size();
            for (std::size_t t = 0; t < n; ++t) {
                const JsonNode term = terms_node->at(t);
                const std::string term_name = term.as_string();
                if (!inputs[index].find_term(term_name)) {
                    std::string known;
                    for (const auto& named : inputs[index].terms) known += (known.empty() ? "" : ", ") + named.name;
                    term.fail("unknown term '" + term_name + "' of input '" + name + "' (known: " + known + ")");
                }
                terms.push_back(term_name);
            }
            if (terms.empty()) terms_node->fail("expected at least one term");
        } else {
            for (const auto& named : inputs[index].terms) terms.push_back(named.name);
        }
        // Checked here, before any cell is read or the product can overflow.
        if (axis.size > kMaxRules / terms.size()) {
            node.fail("the table would have more than " + std::to_string(kMaxRules) +
                      " cells along this axis alone (an engine holds at most " +
                      std::to_string(kMaxRules) + " rules)");
        }
        axis.size *= terms.size();
        names += (names.empty() ? "" : " x ") + name;
        sizes += (sizes.empty() ? "" : " x ") + std::to_string(terms.size());
        axis.variables.push_back(index);
        axis.terms.push_back(std::move(terms));
    }
    axis.description = names + " = " + sizes;
    return axis;
}

// Decodes a flat position along an axis into one term per variable (slowest first).
std::vector<std::pair<std::size_t, std::string>> axis_terms(const TableAxis& axis, std::size_t position) {
    std::vector<std::pair<std::size_t, std::string>> result(axis.variables.size());
    for (std::size_t k = axis.variables.size(); k-- > 0;) {
        const std::size_t n = axis.terms[k].size();
        result[k] = {axis.variables[k], axis.terms[k][position % n]};
        position /= n;
    }
    return result;
}

void read_table(const JsonNode& node, EngineDefinition& definition, RuleBlockDefinition& block) {
    node.expect_object({"rows", "columns", "output", "cells"});
    std::vector<bool> used(definition.inputs.size(), false);
    const TableAxis rows = read_axis(node.at("rows"), definition.inputs, used);
    const TableAxis columns = read_axis(node.at("columns"), definition.inputs, used);
    const JsonNode output_node = node.at("output");
    const std::string output_name = output_node.as_string();
    OutputVariable* output = nullptr;
    for (auto& candidate : definition.outputs) {
        if (candidate.name == output_name) output = &candidate;
    }
    if (output == nullptr) {
        std::string known;
        for (const auto& o : definition.outputs) known += (known.empty() ? "" : ", ") + o.name;
        output_node.fail("unknown output '" + output_name + "' (known outputs: " + known + ")");
    }
    const JsonNode cells = node.at("cells");
    // Both sizes are at most kMaxRules, so the product fits; refusing before expanding the
    // cells into rules is what keeps a huge table cheap to reject.
    if (rows.size * columns.size > kMaxRules) {
        node.fail("a table of " + std::to_string(rows.size) + " x " + std::to_string(columns.size) +
                  " = " + std::to_string(rows.size * columns.size) + " cells (" + rows.description +
                  "; " + columns.description + ") exceeds the limit of " + std::to_string(kMaxRules) +
                  " rules an engine holds");
    }
    if (cells.array_size() != rows.size) {
        cells.fail("expected " + std::to_string(rows.size) + " rows (" + rows.description + "), got " +
                   std::to_string(cells.array_size()));
    }
    for (std::size_t r = 0; r < rows.size; ++r) {
        const JsonNode row = cells.at(r);
        if (row.array_size() != columns.size) {
            row.fail("expected " + std::to_string(columns.size) + " cells (" + columns.description +
                     "), got " + std::to_string(row.array_size()));
        }
        for (std::size_t c = 0; c < columns.size; ++c) {
            const JsonNode cell = row.at(c);
            std::string term;
            if (cell.value().is_null()) continue;  // no rule for this combination
            if (cell.value().is_number()) {
                if (!output->defuzzifier || !output->defuzzifier->is_weighted()) {
                    cell.fail("a numeric cell is a Takagi-Sugeno constant, but output '" + output_name +
                              "' does not use WeightedAverage or WeightedSum; name a term instead");
                }
                const double value = cell.as_number();
                for (const NamedTerm& named : output->terms) {
                    const auto* constant = dynamic_cast<const ConstantTerm*>(named.shape.get());
                    if (constant != nullptr && constant->constant() == value) term = named.name;
                }
                if (term.empty()) {
                    term = constant_term_name(value);
                    // Never collide with a term the file declares itself.
                    while (output->find_term(term)) term += "_";
                    output->terms.push_back({term, std::make_shared<ConstantTerm>(value)});
                }
            } else if (cell.value().is_string()) {
                term = cell.as_string();
            } else {
                cell.fail("expected a number, a term name or null, got " + detail::describe_type(cell.value()));
            }
            auto propositions = axis_terms(rows, r);
            const auto column_terms = axis_terms(columns, c);
            propositions.insert(propositions.end(), column_terms.begin(), column_terms.end());
            // Written in input declaration order, whatever the table's nesting.
            std::sort(propositions.begin(), propositions.end());
            std::string text = "if ";
            for (std::size_t p = 0; p < propositions.size(); ++p) {
                if (p > 0) text += " and ";
                text += definition.inputs[propositions[p].first].name + " is " + propositions[p].second;
            }
            text += " then " + output_name + " is " + term;
            block.rules.push_back(std::move(text));
            block.rule_locations.push_back(cell.pointer());
        }
    }
}

// "activation": "Proportional", or {"type": "First", "rules": 2, "threshold": 0.5}, or
// {"type": "Threshold", "comparison": ">=", "threshold": 0.3}; omitted fields take
// fuzzylite's defaults (1 rule, threshold 0, comparison >=).
Activation read_activation(const JsonNode& node) {
    const bool object = node.value().is_object();
    const JsonNode type = object ? node.at("type") : node;
    const std::string name = type.as_string();
    const auto method = find_activation_method(name);
    if (!method) {
        type.fail("unknown activation '" + name +
                  "' (known: General, First, Last, Highest, Lowest, Proportional, Threshold)");
    }
    Activation activation;
    activation.method = *method;
    if (!object) return activation;
    switch (*method) {
        case Activation::Method::first:
        case Activation::Method::last:
            node.expect_object({"type", "rules", "threshold"});
            break;
        case Activation::Method::highest:
        case Activation::Method::lowest:
            node.expect_object({"type", "rules"});
            break;
        case Activation::Method::threshold:
            node.expect_object({"type", "comparison", "threshold"});
            break;
        case Activation::Method::general:
        case Activation::Method::proportional:
            node.expect_object({"type"});
            break;
    }
    if (node.has("rules")) activation.rules = node.at("rules").as_int(0, 1 << 30);
    if (node.has("threshold")) activation.threshold = node.at("threshold").as_number();
    if (node.has("comparison")) {
        const JsonNode n = node.at("comparison");
        const auto comparison = find_comparison(n.as_string());
        if (!comparison) n.fail("unknown comparison '" + n.as_string() + "' (known: <, <=, ==, !=, >=, >)");
        activation.comparison = *comparison;
    }
    return activation;
}

RuleBlockDefinition read_block(const JsonNode& node, EngineDefinition& definition) {
    node.expect_object({"name", "conjunction", "disjunction", "implication", "activation", "rules", "table"});
    RuleBlockDefinition block;
    block.name = node.string_or("name", "");
    block.description = node.string_or("description", "");
    if (node.has("conjunction")) {
        const JsonNode n = node.at("conjunction");
        block.conjunction = at_node(n, [&] { return find_tnorm(n.as_string()); });
    }
    if (node.has("disjunction")) {
        const JsonNode n = node.at("disjunction");
        block.disjunction = at_node(n, [&] { return find_snorm(n.as_string()); });
    }
    if (node.has("implication")) {
        const JsonNode n = node.at("implication");
        block.implication = at_node(n, [&] { return find_tnorm(n.as_string()); });
    }
    if (node.has("activation")) block.activation = read_activation(node.at("activation"));
    if (!node.has("rules") && !node.has("table")) node.fail("a rule block needs \"rules\" or \"table\"");
    if (node.has("rules")) {
        const JsonNode rules = node.at("rules");
        const std::size_t n = rules.array_size();
        for (std::size_t r = 0; r < n; ++r) {
            const JsonNode rule = rules.at(r);
            block.rules.push_back(rule.as_string());
            block.rule_locations.push_back(rule.pointer());
        }
    }
    if (node.has("table")) read_table(node.at("table"), definition, block);
    return block;
}

EngineDefinition read_definition(const nlohmann::json& document, const std::string& source) {
    const JsonNode root(document, "", source);
    root.expect_object({"name", "type", "inputs", "outputs", "rule_blocks", "consequent_hedging", "semantics"});
    EngineDefinition definition;
    definition.source = source;
    definition.name = root.string_or("name", "");
    definition.description = root.string_or("description", "");
    if (root.has("consequent_hedging")) {
        const JsonNode hedging = root.at("consequent_hedging");
        const std::string mode = hedging.as_string();
        if (mode == "independent") {
            definition.consequent_hedging = ConsequentHedging::independent;
        } else if (mode == "cumulative") {
            definition.consequent_hedging = ConsequentHedging::cumulative;
        } else {
            hedging.fail("expected \"independent\" or \"cumulative\" (fuzzylite 6's), got \"" + mode + "\"");
        }
    }
    if (root.has("semantics")) {
        const JsonNode semantics = root.at("semantics");
        const std::string name = semantics.as_string();
        const std::optional<Semantics> found = find_semantics(name);
        if (!found) semantics.fail("expected \"own\", \"fuzzylite\" or \"octave\", got \"" + name + "\"");
        definition.semantics = *found;
    }
    const JsonNode inputs = root.at("inputs");
    const std::size_t input_count = inputs.array_size();
    // Names first: a Function term may refer to any variable, also to later ones.
    VariableNames names;
    for (std::size_t i = 0; i < input_count; ++i) {
        const JsonNode input = inputs.at(i);
        names.inputs.push_back(input.has("name") ? input.at("name").as_string() : std::string());
    }
    // Leniently: the outputs are checked when they are read, after the inputs.
    if (root.has("outputs") && root.value().at("outputs").is_array()) {
        for (const nlohmann::json& output : root.value().at("outputs")) {
            const bool named = output.is_object() && output.contains("name") && output.at("name").is_string();
            names.outputs.push_back(named ? output.at("name").get<std::string>() : std::string());
        }
    }
    for (std::size_t i = 0; i < input_count; ++i) definition.inputs.push_back(read_input(inputs.at(i), names));
    const JsonNode outputs = root.at("outputs");
    const std::size_t output_count = outputs.array_size();
    for (std::size_t o = 0; o < output_count; ++o) definition.outputs.push_back(read_output(outputs.at(o), names));
    const JsonNode blocks = root.at("rule_blocks");
    const std::size_t block_count = blocks.array_size();
    for (std::size_t b = 0; b < block_count; ++b) definition.rule_blocks.push_back(read_block(blocks.at(b), definition));
    return definition;
}

}  // namespace

EngineDefinition read_engine_definition(std::string_view json, std::string_view source_name) {
    const std::string source(source_name);
    return read_definition(detail::parse_json(json, source), source);
}

Engine load_engine_from_string(std::string_view json, std::string_view source_name) {
    const std::string source(source_name);
    const nlohmann::json document = detail::parse_json(json, source);
    Engine engine(read_definition(document, source));
    // The optional "type" is a check on what the outputs imply, not a setting.
    if (document.contains("type")) {
        const JsonNode type(document.at("type"), "/type", source);
        const std::string declared = type.as_string();
        const std::string_view actual = to_string(engine.type());
        std::string normalized;
        for (char c : actual) normalized += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        std::string declared_lower;
        for (char c : declared) declared_lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        if (declared_lower != normalized) {
            type.fail("declared type '" + declared + "' but the outputs make a " + std::string(actual) +
                      " engine (expected one of: mamdani, larsen, takagi-sugeno, tsukamoto, inverse tsukamoto, hybrid)");
        }
    }
    return engine;
}

Engine load_engine(const std::filesystem::path& path) {
    return load_engine_from_string(detail::read_text_file(path), path.string());
}

}  // namespace fuzzy
