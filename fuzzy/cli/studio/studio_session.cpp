#include "studio_session.hpp"

#include <cmath>
#include <utility>
#include <vector>

#include "../cli_common.hpp"
#include "atomic_file.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/io/fcl_reader.hpp"
#include "fuzzy/io/fis_reader.hpp"
#include "fuzzy/io/fll_reader.hpp"
#include "fuzzy/io/json_loader.hpp"
#include "fuzzy/plot/svg.hpp"
#include "fuzzy/term.hpp"
#include "text_patch.hpp"

namespace fuzzy::cli::studio {
namespace {

using nlohmann::json;

json error_json(const Error& error) {
    return {{"message", error.message()}, {"source", error.source()}, {"location", error.location()},
            {"detail", error.detail()}};
}

json failure(const Error& error) { return {{"ok", false}, {"error", error_json(error)}}; }

const json& field(const json& request, const char* name) {
    if (!request.is_object() || !request.contains(name)) throw BadRequest(cat({"missing field '", name, "'"}));
    return request.at(name);
}

std::string string_field(const json& request, const char* name) {
    const json& value = field(request, name);
    if (!value.is_string()) throw BadRequest(cat({"field '", name, "' must be a string"}));
    return value.get<std::string>();
}

std::size_t index_field(const json& request, const char* name, std::size_t count) {
    const json& value = field(request, name);
    if (!value.is_number_unsigned() || value.get<std::size_t>() >= count) {
        throw BadRequest(cat({"field '", name, "' must be an index below ", std::to_string(count)}));
    }
    return value.get<std::size_t>();
}

// Numbers, or null for NaN (JSON has no NaN).
std::vector<double> numbers_field(const json& request, const char* name, std::optional<std::size_t> count) {
    const json& value = field(request, name);
    if (!value.is_array() || (count && value.size() != *count)) {
        throw BadRequest(cat({"field '", name, "' must be an array of ",
                              count ? std::to_string(*count) : std::string("any number of"), " numbers"}));
    }
    std::vector<double> numbers;
    for (const json& item : value) {
        if (item.is_null()) {
            numbers.push_back(std::nan(""));
        } else if (item.is_number()) {
            numbers.push_back(item.get<double>());
        } else {
            throw BadRequest(cat({"field '", name, "' must hold numbers only"}));
        }
    }
    return numbers;
}

FisOptions fis_options(const std::string& format) {
    if (format == "fis-fuzzylite") return fuzzylite_fis_options();
    // The same reading as `fuzzy eval --format fis-octave` (it once set only the aggregation).
    if (format == "fis-octave") return fuzzy::octave_fis_options();
    return {};
}

EngineDefinition read_definition(const std::string& text, const std::string& source, const std::string& format) {
    if (format == "fll") return read_fll(text, source);
    if (format == "fcl") return read_fcl(text, source);
    if (format.starts_with("fis")) return read_fis(text, source, fis_options(format));
    return read_engine_definition(text, source);
}

template <class Variable>
json variable_json(const Variable& variable) {
    json terms = json::array();
    for (const NamedTerm& term : variable.terms) {
        json vertices = json::array();
        for (const Vertex& vertex : term.shape->vertices()) vertices.push_back({vertex.x, vertex.y});
        terms.push_back({{"name", term.name},
                         {"type", term.shape->type_name()},
                         {"parameters", term.shape->parameters()},
                         {"height", term.shape->height()},
                         {"sugeno", term.shape->is_sugeno()},
                         {"vertices", std::move(vertices)}});
    }
    return {{"name", variable.name}, {"unit", variable.unit}, {"min", variable.range.min},
            {"max", variable.range.max}, {"terms", std::move(terms)}};
}

json model_json(const Engine& engine, const std::string& text, const std::string& format) {
    json inputs = json::array();
    json outputs = json::array();
    for (const InputVariable& input : engine.inputs()) inputs.push_back(variable_json(input));
    for (const OutputVariable& output : engine.outputs()) outputs.push_back(variable_json(output));
    // A JSON file's rules may come from table cells: the page edits each where it is written.
    std::vector<std::vector<std::string>> locations;
    if (format == "json") {
        for (const RuleBlockDefinition& block : read_engine_definition(text).rule_blocks) {
            locations.push_back(block.rule_locations);
        }
    }
    json blocks = json::array();
    for (std::size_t b = 0; b < engine.rule_blocks().size(); ++b) {
        const RuleBlock& block = engine.rule_blocks()[b];
        json rules = json::array();
        for (std::size_t r = 0; r < block.rules.size(); ++r) {
            std::string location;
            if (format == "json") {
                location = b < locations.size() && r < locations[b].size()
                               ? locations[b][r]
                               : cat({"/rule_blocks/", std::to_string(b), "/rules/", std::to_string(r)});
            }
            rules.push_back({{"text", block.rules[r].text}, {"location", location}});
        }
        blocks.push_back({{"name", block.name}, {"rules", std::move(rules)}});
    }
    return {{"name", engine.name()}, {"type", to_string(engine.type())}, {"inputs", std::move(inputs)},
            {"outputs", std::move(outputs)}, {"blocks", std::move(blocks)}};
}

json pictures_json(const Engine& engine) {
    json inputs = json::array();
    json outputs = json::array();
    for (const InputVariable& input : engine.inputs()) inputs.push_back(plot::plot_variable(engine, input.name));
    for (const OutputVariable& output : engine.outputs()) outputs.push_back(plot::plot_variable(engine, output.name));
    return {{"inputs", std::move(inputs)}, {"outputs", std::move(outputs)}};
}

Error located(const Error& error, const std::string& source, const std::string& location) {
    return {error.source().empty() ? source : error.source(),
            error.location().empty() ? location : error.location(), error.detail()};
}

}  // namespace

Session::Session(std::filesystem::path path, const std::string& input_format)
    : path_(std::move(path)), input_format_(input_format_of(path_.string(), input_format)) {
    const std::optional<std::string> text = read_file_if_exists(path_);
    if (!text) throw UsageError(cat({"cannot read '", path_.string(), "': no such file"}));
    loaded_text_ = *text;
    (void)compile_locked(loaded_text_);  // the API works before the page asks for the state
}

std::string Session::output_format() const {
    if (input_format_ == "fis-octave") return "fis";
    return input_format_;
}

json Session::compile_locked(const std::string& text) {
    try {
        Engine engine = load_any_from_string(text, path_.string(), input_format_);
        json reply = {{"ok", true}, {"model", model_json(engine, text, input_format_)},
                      {"pictures", pictures_json(engine)}};
        live_.emplace(std::move(engine));
        reply["revision"] = ++revision_;
        return reply;
    } catch (const Error& error) {
        return failure(error);
    }
}

Reply Session::state() {
    const std::lock_guard lock(mutex_);
    return {200, {{"file", path_.filename().string()}, {"path", path_.string()}, {"format", input_format_},
                  {"text", loaded_text_}, {"compile", compile_locked(loaded_text_)}}};
}

Reply Session::compile(const json& request) {
    const std::string text = string_field(request, "text");
    const json dry_run = request.value("dry_run", json(false));
    if (!dry_run.is_boolean()) throw BadRequest("field 'dry_run' must be true or false");
    const std::lock_guard lock(mutex_);
    if (!dry_run.get<bool>()) return {200, compile_locked(text)};
    // Only the verdict: for a direct edit checked as it is typed, before it is taken.
    try {
        (void)load_any_from_string(text, path_.string(), input_format_);
        return {200, {{"ok", true}}};
    } catch (const Error& error) {
        return {200, failure(error)};
    }
}

Reply Session::explain(const json& request) {
    const std::lock_guard lock(mutex_);
    if (!live_) return {409, {{"message", "no valid engine yet: fix the file's errors first"}}};
    const Engine& engine = *live_;
    const std::vector<double> inputs = numbers_field(request, "inputs", engine.inputs().size());
    const std::string picture = request.contains("picture") ? string_field(request, "picture") : "all";
    if (picture != "all" && picture != "result" && picture != "rules" && picture != "none") {
        throw BadRequest("field 'picture' must be \"all\", \"result\", \"rules\" or \"none\"");
    }
    const Explanation explanation = engine.explain(inputs);
    json fired = json::array();
    for (const FiredRule& rule : explanation.fired) {
        json contributions = json::array();
        for (const FiredRule::Contribution& contribution : rule.contributions) {
            contributions.push_back({{"output", contribution.output}, {"term", contribution.term},
                                     {"value", contribution.value}, {"share", contribution.share}});
        }
        fired.push_back({{"block", rule.block}, {"rule", rule.rule}, {"text", rule.text},
                         {"activation", rule.activation}, {"contributions", std::move(contributions)}});
    }
    json reply = {{"revision", revision_}, {"inputs_used", explanation.inputs}, {"outputs", explanation.outputs},
                  {"fired", std::move(fired)}};
    if (picture != "none") {
        reply["picture"] = plot::plot_inference(engine, inputs, {.rule_rows = picture != "result",
                                                                 .result_row = picture != "rules"});
    }
    return {200, std::move(reply)};
}

Reply Session::surface(const json& request) {
    const std::lock_guard lock(mutex_);
    if (!live_) return {409, {{"message", "no valid engine yet: fix the file's errors first"}}};
    const Engine& engine = *live_;
    const std::vector<double> inputs = numbers_field(request, "inputs", engine.inputs().size());
    plot::SurfaceOptions options;
    if (request.contains("grid")) {
        const json& grid = request.at("grid");
        if (!grid.is_number_integer() || grid.get<int>() < 2 || grid.get<int>() > 101) {
            throw BadRequest("field 'grid' must be an integer from 2 to 101");
        }
        options.grid = grid.get<int>();
    }
    try {
        return {200, {{"revision", revision_},
                      {"picture", plot::plot_surface(engine, string_field(request, "x"), string_field(request, "y"),
                                                     string_field(request, "output"), inputs, options)}}};
    } catch (const Error& error) {
        throw BadRequest(error.message());  // unknown names, x == y: the request is wrong
    }
}

Reply Session::edit(const json& request) {
    const std::string text = string_field(request, "text");
    const std::string kind = string_field(request, "kind");
    const std::lock_guard lock(mutex_);
    const std::string source = path_.string();
    EngineDefinition definition;
    try {
        definition = read_definition(text, source, input_format_);
    } catch (const Error& error) {
        return {200, failure(error)};
    }
    try {
        if (kind == "term") {
            const bool output = string_field(request, "io") == "output";
            const std::size_t variable =
                index_field(request, "variable", output ? definition.outputs.size() : definition.inputs.size());
            std::vector<NamedTerm>& terms =
                output ? definition.outputs[variable].terms : definition.inputs[variable].terms;
            const std::size_t term = index_field(request, "term", terms.size());
            const std::vector<double> parameters = numbers_field(request, "parameters", std::nullopt);
            const std::string location = cat({output ? "/outputs/" : "/inputs/", std::to_string(variable), "/terms/",
                                              std::to_string(term), "/parameters"});
            const Term& old = *terms[term].shape;
            if (old.type_name() == "Function") {
                return {200, failure(Error(source, location, "a Function's formula is edited in the text"))};
            }
            std::vector<std::string> input_names;
            std::vector<std::string> output_names;
            for (const InputVariable& input : definition.inputs) input_names.push_back(input.name);
            for (const OutputVariable& out : definition.outputs) output_names.push_back(out.name);
            try {
                terms[term].shape = make_term(old.type_name(), parameters, old.height(),
                                              TermContext{input_names, output_names, input_names.size(), {}});
            } catch (const Error& error) {
                return {200, failure(located(error, source, location))};
            }
        } else if (kind == "rule" || kind == "add_rule") {
            const std::size_t block = index_field(request, "block", definition.rule_blocks.size());
            RuleBlockDefinition& rules = definition.rule_blocks[block];
            const std::string rule_text = string_field(request, "rule_text");
            if (kind == "rule") {
                rules.rules[index_field(request, "rule", rules.rules.size())] = rule_text;
            } else {
                if (!rules.rule_locations.empty()) {
                    rules.rule_locations.push_back(
                        cat({"/rule_blocks/", std::to_string(block), "/rules/", std::to_string(rules.rules.size())}));
                }
                rules.rules.push_back(rule_text);
            }
        } else {
            throw BadRequest("field 'kind' must be 'term', 'rule' or 'add_rule'");
        }
        const Engine engine(std::move(definition));
        const std::string written = write_any(engine, output_format());
        const std::optional<std::string> kept = in_place(text, written);
        return {200, {{"ok", true}, {"text", kept ? *kept : written}, {"layout_kept", kept.has_value()}}};
    } catch (const Error& error) {
        return {200, failure(error)};
    }
}

std::optional<std::string> Session::in_place(const std::string& text, const std::string& written) const {
    const std::string source = path_.string();
    const std::string format = output_format();
    try {
        const std::string before = write_any(Engine(read_definition(text, source, input_format_)), format);
        std::optional<std::string> patched = patch_in_place(text, before, written, format);
        // Only a text that means the edited engine, as the writer sees it, is offered.
        if (patched && write_any(Engine(read_definition(*patched, source, input_format_)), format) == written) {
            return patched;
        }
    } catch (const Error&) {
    }
    return std::nullopt;
}

Reply Session::save(const json& request) {
    const std::string text = string_field(request, "text");
    const std::lock_guard lock(mutex_);
    try {
        (void)load_any_from_string(text, path_.string(), input_format_);
    } catch (const Error& error) {
        return {422, failure(error)};
    }
    const std::optional<std::string> disk = read_file_if_exists(path_);
    if (disk != loaded_text_) {
        return {409, {{"ok", false}, {"conflict", true}, {"disk_text", disk ? json(*disk) : json(nullptr)},
                      {"message", cat({"'", path_.string(), "' ",
                                       disk ? "changed on disk" : "was deleted", " since it was loaded; not saved"})}}};
    }
    replace_file(path_, text, disk);
    loaded_text_ = text;
    return {200, {{"ok", true}, {"file", path_.string()}, {"backup", path_.string() + "~"}}};
}

Reply Session::save_as(const json& request) {
    const std::string text = string_field(request, "text");
    const std::string name = string_field(request, "name");
    const std::lock_guard lock(mutex_);
    // Only a plain name in the file's own folder: the studio serves and writes nothing else.
    const bool plain = !name.empty() && name.size() <= 255 && name.front() != '.' &&
                       name.find_first_of(std::string("/\\\0", 3)) == std::string::npos;
    if (!plain || std::filesystem::path(name).extension() != path_.extension()) {
        throw BadRequest(cat({"a new name is a plain file name ending in '", path_.extension().string(),
                              "' (the file's folder and format stay)"}));
    }
    const std::filesystem::path target = path_.parent_path() / name;
    try {
        (void)load_any_from_string(text, target.string(), input_format_);
    } catch (const Error& error) {
        return {422, failure(error)};
    }
    try {
        create_file(target, text);
    } catch (const UsageError& error) {
        return {409, {{"ok", false}, {"message", error.message()}}};
    }
    path_ = target;
    loaded_text_ = text;
    return {200, {{"ok", true}, {"file", path_.string()}, {"name", path_.filename().string()}}};
}

Reply Session::reload() {
    const std::lock_guard lock(mutex_);
    const std::optional<std::string> disk = read_file_if_exists(path_);
    if (!disk) return {404, {{"ok", false}, {"message", cat({"'", path_.string(), "' no longer exists"})}}};
    loaded_text_ = *disk;
    return {200, {{"ok", true}, {"text", loaded_text_}, {"compile", compile_locked(loaded_text_)}}};
}

}  // namespace fuzzy::cli::studio
