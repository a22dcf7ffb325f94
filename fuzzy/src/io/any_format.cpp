#include "fuzzy/io/any_format.hpp"

#include "fuzzy/error.hpp"
#include "fuzzy/io/fcl_reader.hpp"
#include "fuzzy/io/fcl_writer.hpp"
#include "fuzzy/io/fis_writer.hpp"
#include "fuzzy/io/fll_reader.hpp"
#include "fuzzy/io/fll_writer.hpp"
#include "fuzzy/io/json_loader.hpp"

namespace fuzzy {

namespace {

std::string known(const std::vector<std::string>& formats) {
    std::string list;
    for (const std::string& f : formats) list += (list.empty() ? "" : ", ") + f;
    return list;
}

Error unknown_format(std::string_view format, const std::vector<std::string>& formats) {
    return Error("", "", "unknown format '" + std::string(format) + "'; expected one of " + known(formats));
}

}  // namespace

const std::vector<std::string>& input_formats() {
    static const std::vector<std::string> formats{"json", "fll", "fcl", "fis", "fis-octave", "fis-fuzzylite"};
    return formats;
}

const std::vector<std::string>& output_formats() {
    static const std::vector<std::string> formats{"json", "fll", "fcl", "fis", "fis-fuzzylite"};
    return formats;
}

std::string input_format_of(const std::filesystem::path& path, std::string_view format) {
    if (!format.empty()) return std::string(format);
    const std::filesystem::path extension = path.extension();
    if (extension == ".fll") return "fll";
    if (extension == ".fcl") return "fcl";
    if (extension == ".fis") return "fis";
    return "json";
}

FisOptions fuzzylite_fis_options() {
    // fuzzylite reads DefuzzMethod as its own defuzzifier: 100 samples at midpoints.
    FisOptions fuzzylite{kFuzzyliteDefaultResolution, Sampling::midpoints};
    fuzzylite.fuzzylite_dialect = true;
    return fuzzylite;
}

FisOptions octave_fis_options() {
    FisOptions octave;
    octave.octave_sugeno_aggregation = true;
    octave.octave_empty_sets = true;
    octave.octave_semantics = true;
    return octave;
}

Engine load_any_from_string(std::string_view text, std::string_view source, std::string_view format) {
    if (format == "json") return load_engine_from_string(text, source);
    if (format == "fll") return load_fll_from_string(text, source);
    if (format == "fcl") return load_fcl_from_string(text, source);
    if (format == "fis") return load_fis_from_string(text, source);
    // FIS files as Octave's toolkit or fuzzylite mean them (fuzzy/io/fis_reader.hpp).
    if (format == "fis-octave") return load_fis_from_string(text, source, octave_fis_options());
    if (format == "fis-fuzzylite") return load_fis_from_string(text, source, fuzzylite_fis_options());
    throw unknown_format(format, input_formats());
}

std::string write_any(const Engine& engine, std::string_view format) {
    if (format == "json") return to_json(engine);
    if (format == "fll") return to_fll(engine);
    if (format == "fcl") return to_fcl(engine);
    if (format == "fis") return to_fis(engine);
    if (format == "fis-fuzzylite") return to_fis(engine, fuzzylite_fis_options());
    throw unknown_format(format, output_formats());
}

}  // namespace fuzzy
