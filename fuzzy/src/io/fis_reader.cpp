#include "fuzzy/io/fis_reader.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "fuzzy/defuzzifier/weighted.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/norm.hpp"
#include "fuzzy/term.hpp"
#include "io/fis_names.hpp"
#include "io/text_file.hpp"
#include "number_text.hpp"

namespace fuzzy {
namespace {

// The format is MATLAB's FIS file as Octave's readfis and fuzzylite's FisImporter read it:
// "[Section]" headers, "Key=Value" lines (spaces around '=' allowed), strings in single
// quotes, numbers and [bracketed] vectors; a line whose first character is '#' or '%' is a
// comment (Octave's own examples use both).

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

std::string at(std::size_t line, std::size_t column) {
    return std::to_string(line) + ":" + std::to_string(column);
}

struct Located {
    std::size_t line = 0;
    std::size_t column = 0;
};

struct RawMf {
    Located where;          ///< the MFn key
    std::size_t index = 0;  ///< n
    std::string name;
    std::string type;
    Located type_at;
    std::vector<double> parameters;
    std::string formula;  ///< fuzzylite's 'function' MF: the text between its brackets
    Located parameters_at;
};

struct RawVariable {
    bool output = false;
    std::size_t index = 0;  ///< N of [InputN]
    Located header;
    std::optional<std::string> name;
    Located name_at;
    std::optional<Range> range;
    Located range_at;
    std::optional<std::size_t> mf_count;
    Located mf_count_at;
    double default_value = std::numeric_limits<double>::quiet_NaN();
    bool lock_range = false;
    std::vector<RawMf> mfs;
    std::map<std::string, std::size_t, std::less<>> keys;
};

struct RawRule {
    Located where;
    std::vector<double> antecedents;
    std::vector<Located> antecedent_at;
    std::vector<double> consequents;
    std::vector<Located> consequent_at;
    double weight = 1.0;
    Located weight_at;
    int connection = 1;
};

/// A System key with its value and where it was.
struct Setting {
    std::string value;
    Located where;  ///< of the value
};

class Reader {
public:
    Reader(std::string_view text, std::string_view source, const FisOptions& options)
        : text_(text), source_(source), options_(options) {}

    EngineDefinition read() {
        parse_lines();
        return build();
    }

private:
    enum class Section { none, system, variable, rules };

    [[noreturn]] void fail(Located where, const std::string& detail) const {
        throw Error(source_, at(where.line, where.column), detail);
    }
    [[noreturn]] void fail(std::size_t line, std::size_t column, const std::string& detail) const {
        throw Error(source_, at(line, column), detail);
    }

    // ---- lines -------------------------------------------------------------------------

    void parse_lines() {
        std::size_t number = 0;
        std::size_t start = 0;
        while (start <= text_.size()) {
            std::size_t end = text_.find('\n', start);
            if (end == std::string_view::npos) end = text_.size();
            std::string_view line = text_.substr(start, end - start);
            ++number;
            start = end + 1;
            last_line_ = number;
            for (std::size_t i = 0; i < line.size(); ++i) {
                if (line[i] == '\0') fail(number, i + 1, "unexpected NUL character (is this a text file?)");
            }
            std::size_t first = 0;
            while (first < line.size() && is_space(line[first])) ++first;
            while (!line.empty() && is_space(line.back())) line.remove_suffix(1);
            if (first >= line.size()) continue;
            if (line[first] == '#' || line[first] == '%') continue;
            if (line[first] == '[') {
                section(number, line, first);
            } else if (section_ == Section::rules) {
                rule(number, line, first);
            } else {
                entry(number, line, first);
            }
        }
    }

    void section(std::size_t number, std::string_view line, std::size_t first) {
        const std::size_t close = line.find(']', first);
        if (close == std::string_view::npos) fail(number, line.size() + 1, "expected ']' to close the section name");
        if (close + 1 != line.size()) fail(number, close + 2, "expected nothing after ']'");
        const std::string name(line.substr(first + 1, close - first - 1));
        const Located where{number, first + 1};
        if (name == "System") {
            if (system_line_ != 0) fail(where, "[System] appears twice (first at line " + std::to_string(system_line_) + ")");
            system_line_ = number;
            section_ = Section::system;
            return;
        }
        if (system_line_ == 0) fail(where, "expected [System] first, got [" + name + "]");
        if (name == "Rules") {
            if (rules_line_ != 0) fail(where, "[Rules] appears twice (first at line " + std::to_string(rules_line_) + ")");
            rules_line_ = number;
            section_ = Section::rules;
            return;
        }
        for (const std::string_view prefix : {std::string_view("Input"), std::string_view("Output")}) {
            if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) continue;
            const std::string digits = name.substr(prefix.size());
            std::size_t index = 0;
            const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
            if (ec != std::errc{} || end != digits.data() + digits.size() || index == 0) break;
            const bool output = prefix == "Output";
            auto& variables = output ? outputs_ : inputs_;
            if (index != variables.size() + 1) {
                fail(where, "expected [" + std::string(prefix) + std::to_string(variables.size() + 1) + "], got [" + name + "]");
            }
            if (rules_line_ != 0) fail(where, "[" + name + "] after [Rules]: variables must come before the rules");
            RawVariable variable;
            variable.output = output;
            variable.index = index;
            variable.header = where;
            variables.push_back(std::move(variable));
            section_ = Section::variable;
            current_ = &variables.back();
            return;
        }
        fail(where, "unknown section [" + name + "] (expected [System], [InputN], [OutputN] or [Rules])");
    }

    void entry(std::size_t number, std::string_view line, std::size_t first) {
        if (section_ == Section::none) fail(number, first + 1, "expected [System] before any setting");
        const std::size_t equals = line.find('=', first);
        if (equals == std::string_view::npos) {
            fail(number, first + 1, "expected 'Key=Value', got '" + std::string(line.substr(first)) + "'");
        }
        std::string_view key = line.substr(first, equals - first);
        while (!key.empty() && is_space(key.back())) key.remove_suffix(1);
        if (key.empty()) fail(number, first + 1, "expected a key before '='");
        std::size_t value_start = equals + 1;
        while (value_start < line.size() && is_space(line[value_start])) ++value_start;
        const std::string_view value = line.substr(value_start);
        const Located key_at{number, first + 1};
        const Located value_at{number, value_start + 1};
        if (value.empty()) fail(value_at, "expected a value after '" + std::string(key) + "='");
        if (section_ == Section::system) {
            system_entry(std::string(key), value, key_at, value_at);
        } else {
            variable_entry(std::string(key), value, key_at, value_at);
        }
    }

    // ---- values ------------------------------------------------------------------------

    /// 'text' at the start of `value`; sets `length` to the characters used.
    std::string quoted(std::string_view value, Located where, std::size_t& length) const {
        if (value.empty() || value.front() != '\'') fail(where, "expected a string in single quotes, got '" + std::string(value) + "'");
        const std::size_t close = value.find('\'', 1);
        if (close == std::string_view::npos) fail(where, "expected ' to close the string that starts here");
        length = close + 1;
        return std::string(value.substr(1, close - 1));
    }

    std::string whole_string(std::string_view value, Located where) const {
        std::size_t length = 0;
        std::string text = quoted(value, where, length);
        if (length != value.size()) fail(where.line, where.column + length, "expected nothing after the string");
        return text;
    }

    /// What a value that should be a number was, for an error: a quoted string as it is, any
    /// other text in quotes.
    static std::string shown(std::string_view text) {
        if (text.size() >= 2 && text.front() == '\'' && text.back() == '\'') return "the string " + std::string(text);
        return "'" + std::string(text) + "'";
    }

    double number(std::string_view text, Located where, std::string_view what) const {
        double value = 0.0;
        const char* begin = text.data();
        if (!text.empty() && text.front() == '+') ++begin;
        const auto [end, ec] = std::from_chars(begin, text.data() + text.size(), value);
        if (text.empty() || ec != std::errc{} || end != text.data() + text.size()) {
            fail(where, "expected " + std::string(what) + ", got " + shown(text));
        }
        return value;
    }

    std::size_t count(std::string_view text, Located where) const {
        std::size_t value = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (text.empty() || ec != std::errc{} || end != text.data() + text.size()) {
            fail(where, "expected a non-negative integer, got " + shown(text));
        }
        return value;
    }

    /// "[a b c]" (spaces or commas between numbers), the whole of `value`.
    std::vector<double> numbers(std::string_view value, Located where) const {
        if (value.empty() || value.front() != '[') fail(where, "expected '[' to start a list of numbers, got '" + std::string(value) + "'");
        const std::size_t close = value.find(']');
        if (close == std::string_view::npos) fail(where.line, where.column + value.size(), "expected ']' to close the list of numbers");
        if (close + 1 != value.size()) fail(where.line, where.column + close + 1, "expected nothing after ']'");
        std::vector<double> values;
        std::size_t i = 1;
        while (i < close) {
            while (i < close && (is_space(value[i]) || value[i] == ',')) ++i;
            const std::size_t start = i;
            while (i < close && !is_space(value[i]) && value[i] != ',') ++i;
            if (i > start) {
                values.push_back(number(value.substr(start, i - start), {where.line, where.column + start}, "a number"));
            }
        }
        return values;
    }

    // ---- [System] ----------------------------------------------------------------------

    void system_entry(const std::string& key, std::string_view value, Located key_at, Located value_at) {
        static constexpr std::array<std::string_view, 11> kKeys = {
            "Name", "Type", "Version", "NumInputs", "NumOutputs", "NumRules",
            "AndMethod", "OrMethod", "ImpMethod", "AggMethod", "DefuzzMethod"};
        if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end()) {
            std::string known;
            for (const std::string_view k : kKeys) known += (known.empty() ? "" : ", ") + std::string(k);
            fail(key_at, "unknown [System] key '" + key + "' (expected one of " + known + ")");
        }
        if (const auto it = system_.find(key); it != system_.end()) {
            fail(key_at, "'" + key + "' appears twice in [System] (first at line " + std::to_string(it->second.where.line) + ")");
        }
        std::string text;
        if (key == "Version" || key.starts_with("Num")) {
            text = std::string(value);
        } else {
            text = whole_string(value, value_at);
        }
        system_.emplace(key, Setting{text, value_at});
    }

    // ---- [InputN] / [OutputN] ----------------------------------------------------------

    void variable_entry(const std::string& key, std::string_view value, Located key_at, Located value_at) {
        RawVariable& variable = *current_;
        const std::string what = std::string(variable.output ? "[Output" : "[Input") + std::to_string(variable.index) + "]";
        if (const auto it = variable.keys.find(key); it != variable.keys.end()) {
            fail(key_at, "'" + key + "' appears twice in " + what + " (first at line " + std::to_string(it->second) + ")");
        }
        variable.keys.emplace(key, key_at.line);
        if (key == "Name") {
            variable.name = whole_string(value, value_at);
            variable.name_at = value_at;
        } else if (key == "Range") {
            const std::vector<double> bounds = numbers(value, value_at);
            if (bounds.size() != 2) fail(value_at, "expected Range=[min max], got " + std::to_string(bounds.size()) + " numbers");
            variable.range = Range{bounds[0], bounds[1]};
            variable.range_at = value_at;
        } else if (key == "NumMFs") {
            variable.mf_count = count(value, value_at);
            variable.mf_count_at = value_at;
        } else if (key == "Default" && variable.output) {
            variable.default_value = number(value, value_at, "a number or nan");
        } else if (key == "LockRange") {
            variable.lock_range = flag(value, value_at, key);
        } else if (key == "LockPrevious" && variable.output) {
            if (flag(value, value_at, key)) fail(value_at, "LockPrevious=1 is not supported yet (outputs do not keep their previous value)");
        } else if (key == "Enabled") {
            if (!flag(value, value_at, key)) fail(value_at, "Enabled=0 is not supported (a disabled variable cannot be represented; remove it)");
        } else if (key.size() > 2 && key.compare(0, 2, "MF") == 0) {
            membership_function(variable, key, value, key_at, value_at);
        } else {
            fail(key_at, "unknown " + what + " key '" + key + "' (expected Name, Range, NumMFs or MFn" +
                             (variable.output ? ", or fuzzylite's Default, LockRange, LockPrevious, Enabled)" : ", or fuzzylite's LockRange, Enabled)"));
        }
    }

    bool flag(std::string_view value, Located where, const std::string& key) const {
        if (value == "0") return false;
        if (value == "1") return true;
        fail(where, "expected " + key + "=0 or " + key + "=1, got '" + std::string(value) + "'");
    }

    /// MFn='name':'type',[parameters]
    void membership_function(RawVariable& variable, const std::string& key, std::string_view value, Located key_at,
                             Located value_at) {
        RawMf mf;
        mf.where = key_at;
        const std::string digits = key.substr(2);
        const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), mf.index);
        if (ec != std::errc{} || end != digits.data() + digits.size() || mf.index == 0) {
            fail(key_at, "expected MF followed by a number from 1, got '" + key + "'");
        }
        if (mf.index != variable.mfs.size() + 1) {
            fail(key_at, "expected MF" + std::to_string(variable.mfs.size() + 1) + ", got " + key);
        }
        std::size_t used = 0;
        mf.name = quoted(value, value_at, used);
        std::size_t i = used;
        while (i < value.size() && is_space(value[i])) ++i;
        if (i >= value.size() || value[i] != ':') fail(value_at.line, value_at.column + i, "expected ':' after the MF name, then 'type'");
        ++i;
        while (i < value.size() && is_space(value[i])) ++i;
        mf.type_at = {value_at.line, value_at.column + i};
        mf.type = quoted(value.substr(i), mf.type_at, used);
        // Before the parameters, which for fuzzylite's 'function' are no numbers.
        const std::optional<detail::FisMf> known = detail::fis_mf(mf.type);
        if (!known) fail(mf.type_at, "unknown MF type '" + mf.type + "' (expected " + detail::fis_mf_list() + ")");
        const bool function = known->ours == "Function";
        if (function && !options_.fuzzylite_dialect) {
            fail(mf.type_at, "the 'function' MF is fuzzylite's extension of FIS; read the file in fuzzylite's dialect "
                             "(FisOptions::fuzzylite_dialect, fuzzy --format fis-fuzzylite)");
        }
        i += used;
        while (i < value.size() && is_space(value[i])) ++i;
        if (i >= value.size() || value[i] != ',') fail(value_at.line, value_at.column + i, "expected ',' after the MF type, then [parameters]");
        ++i;
        while (i < value.size() && is_space(value[i])) ++i;
        mf.parameters_at = {value_at.line, value_at.column + i};
        if (function) {
            // "[sin(x)/x]": the formula is all between the first '[' and the last ']'.
            const std::string_view rest = value.substr(i);
            if (rest.empty() || rest.front() != '[') fail(mf.parameters_at, "expected '[' to start the function's formula");
            const std::size_t close = rest.rfind(']');
            if (close == std::string_view::npos) {
                fail(value_at.line, value_at.column + value.size(), "expected ']' to close the function's formula");
            }
            if (close + 1 != rest.size()) fail(value_at.line, value_at.column + i + close + 1, "expected nothing after ']'");
            mf.parameters_at.column += 1;
            mf.formula = std::string(rest.substr(1, close - 1));
        } else {
            mf.parameters = numbers(value.substr(i), mf.parameters_at);
        }
        variable.mfs.push_back(std::move(mf));
    }

    // ---- [Rules] -----------------------------------------------------------------------

    /// "a1 a2 ..., c1 c2 ... (weight) : connection"
    void rule(std::size_t line_number, std::string_view line, std::size_t first) {
        // Counted as read: Engine's own count would come after every rule, and by pointer.
        if (rules_.size() == kMaxRules) fail(line_number, first + 1, detail::too_many_rules());
        RawRule raw;
        raw.where = {line_number, first + 1};
        const std::size_t comma = line.find(',', first);
        if (comma == std::string_view::npos) {
            fail(line_number, line.size() + 1, "expected a rule 'antecedents, consequents (weight) : connection', such as '1 2, 1 (1) : 1'");
        }
        const std::size_t open = line.find('(', comma);
        if (open == std::string_view::npos) fail(line_number, line.size() + 1, "expected '(weight)' after the consequents");
        const std::size_t close = line.find(')', open);
        if (close == std::string_view::npos) fail(line_number, line.size() + 1, "expected ')' after the rule weight");
        const std::size_t colon = line.find(':', close);
        if (colon == std::string_view::npos) fail(line_number, line.size() + 1, "expected ': 1' (and) or ': 2' (or) after the weight");
        words(line, first, comma, line_number, raw.antecedents, raw.antecedent_at);
        words(line, comma + 1, open, line_number, raw.consequents, raw.consequent_at);
        {
            std::vector<double> weight;
            std::vector<Located> weight_at;
            words(line, open + 1, close, line_number, weight, weight_at);
            if (weight.size() != 1) fail(line_number, open + 2, "expected one weight between '(' and ')'");
            raw.weight = weight[0];
            raw.weight_at = weight_at[0];
            if (!(raw.weight >= 0.0 && raw.weight <= 1.0)) fail(raw.weight_at, "expected a rule weight in [0, 1]");
        }
        for (std::size_t i = close + 1; i < colon; ++i) {
            if (!is_space(line[i])) fail(line_number, i + 1, "expected ':' after the weight");
        }
        std::vector<double> connection;
        std::vector<Located> connection_at;
        words(line, colon + 1, line.size(), line_number, connection, connection_at);
        if (connection.size() != 1 || (connection[0] != 1.0 && connection[0] != 2.0)) {
            if (connection_at.empty()) fail(line_number, colon + 2, "expected the connection 1 (and) or 2 (or) after ':'");
            fail(connection_at.front(), "expected the connection 1 (and) or 2 (or) after ':'");
        }
        raw.connection = static_cast<int>(connection[0]);
        rules_.push_back(std::move(raw));
    }

    void words(std::string_view line, std::size_t from, std::size_t to, std::size_t line_number, std::vector<double>& values,
               std::vector<Located>& where) const {
        std::size_t i = from;
        while (i < to) {
            while (i < to && is_space(line[i])) ++i;
            const std::size_t start = i;
            while (i < to && !is_space(line[i])) ++i;
            if (i > start) {
                const Located at_{line_number, start + 1};
                values.push_back(number(line.substr(start, i - start), at_, "a number"));
                where.push_back(at_);
            }
        }
    }

    // ---- building ----------------------------------------------------------------------

    const Setting& required(const std::string& key) const {
        const auto it = system_.find(key);
        if (it == system_.end()) fail(system_line_, 1, "[System] has no " + key + "=");
        return it->second;
    }

    std::size_t required_count(const std::string& key) const {
        const Setting& setting = required(key);
        return count(setting.value, setting.where);
    }

    /// How an output is defuzzified. MATLAB's FIS says it once for all outputs (Type); in
    /// fuzzylite's dialect a 'hybrid' file mixes Mamdani and Sugeno outputs, and a weighted
    /// output whose MFs are no Sugeno consequents is Tsukamoto (fuzzylite's
    /// WeightedAverage Automatic).
    enum class OutputKind { integrating, takagi_sugeno, tsukamoto };

    /// The variables' names as the engine's identifiers: inputs then outputs, each in file order.
    struct Names {
        std::vector<std::string> inputs, outputs;
    };

    /// A Sugeno consequent: constant, linear, or a function formula that does not use x.
    static bool is_sugeno_mf(const RawMf& mf, const Names& names) {
        if (mf.type != "function") return mf.type == "constant" || mf.type == "linear";
        TermContext context;
        context.input_names = names.inputs;
        context.output_names = names.outputs;
        context.formula = mf.formula;
        try {
            return make_term("Function", {}, 1.0, context)->is_sugeno();
        } catch (const Error&) {
            return true;  // make_function() reports the formula's error where it is
        }
    }

    OutputKind output_kind(const RawVariable& raw, const std::string& type, const Names& names) const {
        if (!options_.fuzzylite_dialect) return type == "sugeno" ? OutputKind::takagi_sugeno : OutputKind::integrating;
        if (type == "mamdani") return OutputKind::integrating;
        const bool sugeno_mfs =
            std::any_of(raw.mfs.begin(), raw.mfs.end(), [&](const RawMf& mf) { return is_sugeno_mf(mf, names); });
        if (type == "hybrid") return sugeno_mfs ? OutputKind::takagi_sugeno : OutputKind::integrating;
        return sugeno_mfs || raw.mfs.empty() ? OutputKind::takagi_sugeno : OutputKind::tsukamoto;
    }

    EngineDefinition build() {
        if (system_line_ == 0) fail(1, 1, "expected a [System] section (is this a FIS file?)");
        const Setting& type_setting = required("Type");
        const std::string type = type_setting.value;
        const bool extension = type == "hybrid" || type == "tsukamoto";
        if (extension && !options_.fuzzylite_dialect) {
            fail(type_setting.where, "Type='" + type + "' is fuzzylite's extension of FIS; read the file in fuzzylite's dialect "
                                     "(FisOptions::fuzzylite_dialect, fuzzy --format fis-fuzzylite)");
        }
        if (!extension && type != "mamdani" && type != "sugeno") {
            fail(type_setting.where, std::string("expected Type='mamdani' or Type='sugeno'") +
                                         (options_.fuzzylite_dialect ? " (or fuzzylite's 'tsukamoto' or 'hybrid')" : "") +
                                         ", got '" + type + "'");
        }
        // DefuzzMethod names a weighted method in Sugeno and Tsukamoto files, an integrating
        // one in Mamdani and hybrid files (whose Sugeno outputs fuzzylite's exporter cannot name).
        const bool weighted_type = type == "sugeno" || type == "tsukamoto";
        const std::size_t input_count = required_count("NumInputs");
        const std::size_t output_count = required_count("NumOutputs");
        const std::size_t rule_count = required_count("NumRules");
        if (const auto it = system_.find("Version"); it != system_.end()) {
            (void)number(it->second.value, it->second.where, "a version number");
        }
        if (inputs_.size() != input_count) {
            fail(system_.at("NumInputs").where, "NumInputs=" + std::to_string(input_count) + " but the file has " +
                                                    std::to_string(inputs_.size()) + " [InputN] sections");
        }
        if (outputs_.size() != output_count) {
            fail(system_.at("NumOutputs").where, "NumOutputs=" + std::to_string(output_count) + " but the file has " +
                                                     std::to_string(outputs_.size()) + " [OutputN] sections");
        }
        if (output_count == 0) fail(system_.at("NumOutputs").where, "expected at least one output");
        if (rules_line_ == 0) fail(last_line_ + 1, 1, "expected a [Rules] section (the file ends without one)");
        if (rules_.size() != rule_count) {
            fail(system_.at("NumRules").where, "NumRules=" + std::to_string(rule_count) + " but [Rules] (line " +
                                                   std::to_string(rules_line_) + ") has " + std::to_string(rules_.size()) + " rules");
        }

        EngineDefinition definition;
        definition.source = source_;
        if (const auto it = system_.find("Name"); it != system_.end()) definition.name = identifier(it->second.value);
        RuleBlockDefinition block;
        block.conjunction = tnorm("AndMethod", "min");
        block.disjunction = snorm("OrMethod", "max");
        block.implication = tnorm("ImpMethod", "min");
        const SNorm aggregation = snorm("AggMethod", "max");
        std::shared_ptr<const Defuzzifier> defuzzifier = make_defuzzifier_for(weighted_type);
        if (type == "sugeno" && options_.octave_sugeno_aggregation) {
            if (defuzzifier->type_name() == "WeightedSum") {
                defuzzifier = std::make_shared<WeightedSum>(WeightedMode::takagi_sugeno, aggregation);
            } else {
                defuzzifier = std::make_shared<WeightedAverage>(WeightedMode::takagi_sugeno, aggregation);
            }
        }

        // Every name first: a function MF may name any variable.
        // A file's names that already are identifiers keep them, so that no renamed name
        // ('a-b' -> a_b) is another variable's own name ('a_b'): either finds its variable.
        std::set<std::string> taken;
        for (const std::vector<RawVariable>* group : {&inputs_, &outputs_}) {
            for (const RawVariable& raw : *group) {
                if (raw.name && identifier(*raw.name) == *raw.name) taken.insert(*raw.name);
            }
        }
        Names names;
        std::set<std::string> claimed;
        for (const RawVariable& raw : inputs_) names.inputs.push_back(variable_name(raw, taken, claimed));
        for (const RawVariable& raw : outputs_) names.outputs.push_back(variable_name(raw, taken, claimed));
        for (std::size_t i = 0; i < inputs_.size(); ++i) {
            InputVariable input;
            fill(inputs_[i], input, names.inputs[i], OutputKind::integrating, names);
            definition.inputs.push_back(std::move(input));
        }
        for (std::size_t o = 0; o < outputs_.size(); ++o) {
            const RawVariable& raw = outputs_[o];
            const OutputKind kind = output_kind(raw, type, names);
            OutputVariable output;
            fill(raw, output, names.outputs[o], kind, names);
            output.default_value = raw.default_value;
            output.aggregation = aggregation;
            const bool sum = defuzzifier->type_name() == "WeightedSum";
            if (kind == OutputKind::tsukamoto) {
                output.defuzzifier = sum ? std::shared_ptr<const Defuzzifier>(std::make_shared<WeightedSum>(WeightedMode::tsukamoto))
                                         : std::make_shared<WeightedAverage>(WeightedMode::tsukamoto);
            } else if (kind == OutputKind::takagi_sugeno && !weighted_type) {
                // A hybrid file's Sugeno output. fuzzylite's importer gives every output the
                // file's DefuzzMethod and AggMethod, so it integrates Constant terms as flat
                // sets at their values (fuzzylite semantics allows that). It would integrate
                // Linear and Function terms at their crisp values too, which no membership
                // function of x here is: refused rather than given another meaning.
                for (const RawMf& mf : raw.mfs) {
                    if (mf.type == "constant") continue;
                    fail(mf.type_at, "'" + mf.type + "' MFs are Sugeno consequents, and fuzzylite's importer gives a 'hybrid' "
                                     "file's outputs its DefuzzMethod: it integrates them as flat sets at their crisp "
                                     "values, which this library does not (write the engine as FLL)");
                }
                output.defuzzifier = defuzzifier;
            } else {
                output.defuzzifier = defuzzifier;
            }
            if (options_.octave_empty_sets && kind == OutputKind::integrating && std::isnan(output.default_value)) {
                output.default_value = octave_empty_set_value(*output.defuzzifier, output.range);
            }
            definition.outputs.push_back(std::move(output));
        }
        const auto all_zero = [](const std::vector<double>& codes) {
            return std::all_of(codes.begin(), codes.end(), [](double code) { return code == 0.0; });
        };
        for (const RawRule& raw : rules_) {
            // fuzzylite's importer cannot load a rule without antecedent (its exporter writes
            // rules on chained outputs so) or consequent, keeps it unloaded, and never fires it.
            if (options_.fuzzylite_dialect && raw.antecedents.size() == definition.inputs.size() &&
                raw.consequents.size() == definition.outputs.size() &&
                (all_zero(raw.antecedents) || all_zero(raw.consequents))) {
                continue;
            }
            block.rules.push_back(rule_text(raw, definition, weighted_type));
            block.rule_locations.push_back("line " + std::to_string(raw.where.line));
        }
        definition.rule_blocks.push_back(std::move(block));
        if (options_.octave_semantics) definition.semantics = Semantics::octave;
        // fuzzylite hedges a rule's degree in place, consequent after consequent.
        if (options_.fuzzylite_dialect) {
            definition.consequent_hedging = ConsequentHedging::cumulative;
            definition.semantics = Semantics::fuzzylite;  // the dialect means fuzzylite's numbers
        }
        return definition;
    }

    /// What Octave's defuzz makes of a set that is zero everywhere: every sample is at the
    /// maximum, so mom is the middle, som the minimum, lom the maximum; centroid's 0/0 is NaN.
    static double octave_empty_set_value(const Defuzzifier& defuzzifier, Range range) {
        const std::string_view type = defuzzifier.type_name();
        if (type == "MeanOfMaximum") return 0.5 * (range.min + range.max);
        if (type == "SmallestOfMaximum") return range.min;
        if (type == "LargestOfMaximum") return range.max;
        return std::numeric_limits<double>::quiet_NaN();
    }

    std::shared_ptr<const Defuzzifier> make_defuzzifier_for(bool sugeno) const {
        const Setting& setting = required("DefuzzMethod");
        const std::optional<std::string_view> ours = detail::fis_defuzzifier(setting.value);
        if (!ours) {
            fail(setting.where, "unknown DefuzzMethod '" + setting.value +
                                    "' (expected centroid, bisector, mom, lom, som, wtaver or wtsum)");
        }
        const bool weighted = ours->starts_with("Weighted");
        if (sugeno && !weighted) {
            fail(setting.where, "Type='" + required("Type").value + "' needs DefuzzMethod='wtaver' or 'wtsum', got '" + setting.value + "'");
        }
        if (!sugeno && weighted) {
            fail(setting.where, "Type='" + required("Type").value + "' needs an integrating DefuzzMethod (centroid, bisector, mom, lom, som), got '" +
                                    setting.value + "'");
        }
        try {
            return weighted ? make_defuzzifier(*ours, 0) : make_defuzzifier(*ours, options_.resolution, options_.sampling);
        } catch (const Error& error) {
            fail(setting.where, error.detail());
        }
    }

    TNorm tnorm(const std::string& key, std::string_view fallback) const {
        const auto it = system_.find(key);
        const std::string value = it == system_.end() ? std::string(fallback) : it->second.value;
        if (const std::optional<std::string_view> ours = detail::fis_tnorm(value)) return find_tnorm(*ours);
        const Located where = it == system_.end() ? Located{system_line_, 1} : it->second.where;
        if (detail::fis_snorm(value)) {
            fail(where, key + "='" + value + "' is an s-norm; " + key + " needs a t-norm (min, prod, or " + detail::fis_tnorm_list() + ")");
        }
        fail(where, "unknown " + key + " '" + value + "' (expected min, prod, or " + detail::fis_tnorm_list() + ")");
    }

    SNorm snorm(const std::string& key, std::string_view fallback) const {
        const auto it = system_.find(key);
        const std::string value = it == system_.end() ? std::string(fallback) : it->second.value;
        if (const std::optional<std::string_view> ours = detail::fis_snorm(value)) return find_snorm(*ours);
        const Located where = it == system_.end() ? Located{system_line_, 1} : it->second.where;
        if (detail::fis_tnorm(value)) {
            fail(where, key + "='" + value + "' is a t-norm; " + key + " needs an s-norm (max, probor, sum, or " + detail::fis_snorm_list() + ")");
        }
        fail(where, "unknown " + key + " '" + value + "' (expected max, probor, sum, or " + detail::fis_snorm_list() + ")");
    }

    /// FIS names are free text ('Food-Quality'); ours are identifiers that are no keyword.
    static std::string identifier(const std::string& name) {
        std::string result;
        for (const char c : name) result += std::isalnum(static_cast<unsigned char>(c)) != 0 ? c : '_';
        if (result.empty() || std::isdigit(static_cast<unsigned char>(result.front())) != 0) result.insert(0, "_");
        static constexpr std::array<std::string_view, 14> kReserved = {
            "if", "then", "and", "or", "is", "with", "not", "very", "somewhat", "extremely", "seldom", "any", "cubed", "cube_root"};
        if (std::find(kReserved.begin(), kReserved.end(), result) != kReserved.end()) result += '_';
        return result;
    }

    static std::string unique(std::string name, std::set<std::string>& taken) {
        if (taken.contains(name)) {
            for (int suffix = 2;; ++suffix) {
                std::string candidate = name + "_" + std::to_string(suffix);
                if (!taken.contains(candidate)) {
                    name = std::move(candidate);
                    break;
                }
            }
        }
        taken.insert(name);
        return name;
    }

    /// `taken` holds every name given so far and the file's names that are identifiers;
    /// `claimed` those of the latter already given to their variable (the first of equal names).
    std::string variable_name(const RawVariable& raw, std::set<std::string>& taken, std::set<std::string>& claimed) const {
        if (!raw.name) fail(raw.header, what(raw) + " has no Name=");
        std::string name = identifier(*raw.name);
        if (name == *raw.name && claimed.insert(name).second) return name;
        return unique(std::move(name), taken);
    }

    static std::string what(const RawVariable& raw) {
        return std::string(raw.output ? "[Output" : "[Input") + std::to_string(raw.index) + "]";
    }

    template <class Variable>
    void fill(const RawVariable& raw, Variable& variable, const std::string& name, OutputKind kind, const Names& names) const {
        if (!raw.range) fail(raw.header, what(raw) + " has no Range=[min max]");
        if (!raw.mf_count) fail(raw.header, what(raw) + " has no NumMFs=");
        if (*raw.mf_count != raw.mfs.size()) {
            fail(raw.mf_count_at, "NumMFs=" + std::to_string(*raw.mf_count) + " but " + what(raw) + " has " +
                                      std::to_string(raw.mfs.size()) + " MF lines");
        }
        if (!(raw.range->min < raw.range->max) || !std::isfinite(raw.range->min) || !std::isfinite(raw.range->max)) {
            fail(raw.range_at, "expected Range=[min max] with finite min < max");
        }
        variable.name = name;
        if (variable.name != *raw.name) {
            variable.description = "FIS name '" + *raw.name + "'";
            variable.original_name = *raw.name;
        }
        variable.range = *raw.range;
        variable.lock_range = raw.lock_range;
        std::set<std::string> term_names;
        for (const RawMf& mf : raw.mfs) {
            NamedTerm term;
            term.name = unique(identifier(mf.name), term_names);
            term.shape = make_mf(mf, raw.output, kind, names);
            variable.terms.push_back(std::move(term));
        }
    }

    std::shared_ptr<const Term> make_mf(const RawMf& mf, bool output, OutputKind kind, const Names& names) const {
        const std::optional<detail::FisMf> known = detail::fis_mf(mf.type);
        if (!known) fail(mf.type_at, "unknown MF type '" + mf.type + "' (expected " + detail::fis_mf_list() + ")");
        const std::size_t input_count = names.inputs.size();
        const bool sugeno_term = known->ours == "Constant" || known->ours == "Linear";
        const bool sugeno_output = output && kind == OutputKind::takagi_sugeno;
        // fuzzylite's importer ignores Type: an integrating output may have 'constant' MFs,
        // which it integrates as flat sets at their values (fuzzylite semantics does the same).
        const bool flat_set = options_.fuzzylite_dialect && output && known->ours == "Constant";
        if (sugeno_term && !sugeno_output && !flat_set) {
            fail(mf.type_at, "'" + mf.type + "' MFs are Sugeno consequents: they belong to outputs of Type='sugeno' only");
        }
        if (!sugeno_term && known->ours != "Function" && sugeno_output) {
            fail(mf.type_at, std::string("outputs of Type='sugeno' need 'constant' or 'linear' MFs") +
                                 (options_.fuzzylite_dialect ? " (or fuzzylite's 'function'), or all monotonic ones (Tsukamoto)" : "") +
                                 ", got '" + mf.type + "'");
        }
        if (known->ours == "Function") return make_function(mf, output, kind, names);
        std::vector<double> values = mf.parameters;
        if (known->ours == "Linear") {
            if (values.size() != input_count + 1) {
                fail(mf.parameters_at, "'linear' expects " + std::to_string(input_count + 1) +
                                           " parameters (one coefficient per input, then a constant), got " +
                                           std::to_string(values.size()));
            }
        } else if (known->ours != "Discrete" && values.size() != known->parameters) {
            fail(mf.parameters_at, "'" + mf.type + "' expects " + std::to_string(known->parameters) + " parameters [" +
                                       std::string(known->meaning) + "], got " + std::to_string(values.size()));
        }
        if (mf.type == "dsigmf" && !options_.fuzzylite_dialect) {
            // Octave clips s1 - s2 to [0, 1]; our SigmoidDifference is |s1 - s2| (fuzzylite's).
            // They agree where s1 >= s2 everywhere: equal slopes with the rising one first.
            const bool rising_first = values[0] == values[2] && ((values[0] > 0.0 && values[1] <= values[3]) ||
                                                                 (values[0] < 0.0 && values[1] >= values[3]));
            if (!rising_first) {
                fail(mf.parameters_at, "'dsigmf' is max(0, min(1, s1 - s2)) in MATLAB and Octave, our SigmoidDifference "
                                       "is |s1 - s2|: they agree only for equal slopes a1 = a2 with s1 >= s2 "
                                       "(c1 <= c2 for a1 > 0), which these parameters are not");
            }
        }
        values = detail::fis_to_ours(mf.type, values);
        std::shared_ptr<const Term> term;
        try {
            term = make_term(known->ours, values, 1.0, input_count);
        } catch (const Error& error) {
            fail(mf.parameters_at, "'" + mf.type + "' as " + std::string(known->ours) + ": " + error.detail());
        }
        if (output && kind == OutputKind::tsukamoto && !term->is_monotonic()) not_monotonic(mf);
        return term;
    }

    [[noreturn]] void not_monotonic(const RawMf& mf) const {
        fail(mf.type_at, "in fuzzylite's reading, a weighted output whose MFs are no Sugeno consequents is Tsukamoto, "
                         "which needs monotonic MFs (rampmf, linsmf, linzmf, sigmf, smf, zmf, concavemf), got '" +
                             mf.type + "'");
    }

    /// fuzzylite's 'function' MF: a formula of x (a membership function) or, in a Sugeno
    /// output, of the variables (a consequent; it may read outputs, as in fuzzylite).
    std::shared_ptr<const Term> make_function(const RawMf& mf, bool output, OutputKind kind, const Names& names) const {
        TermContext context;
        context.input_names = names.inputs;
        context.output_names = names.outputs;
        context.formula = mf.formula;
        std::shared_ptr<const Term> term;
        try {
            term = make_term("Function", {}, 1.0, context);
        } catch (const Error& error) {
            // The detail's "column N" counts from the formula's first character.
            fail(mf.parameters_at, "in the function's formula: " + error.detail());
        }
        if (output && kind == OutputKind::tsukamoto) not_monotonic(mf);
        const bool sugeno_output = output && kind == OutputKind::takagi_sugeno;
        if (term->is_sugeno() != sugeno_output) {
            fail(mf.parameters_at, term->is_sugeno()
                                       ? "a formula without x is a Sugeno consequent, which only a Sugeno output can have"
                                       : "a formula of x is a membership function, which a Sugeno output cannot have");
        }
        return term;
    }

    /// The rule in our rule language, checked against the FIS indices.
    std::string rule_text(const RawRule& raw, const EngineDefinition& definition, bool sugeno) const {
        if (raw.antecedents.size() != definition.inputs.size()) {
            fail(raw.where, "expected " + std::to_string(definition.inputs.size()) + " antecedent indices (one per input) before ',', got " +
                                std::to_string(raw.antecedents.size()));
        }
        if (raw.consequents.size() != definition.outputs.size()) {
            fail(raw.consequent_at.empty() ? raw.where : raw.consequent_at.front(),
                 "expected " + std::to_string(definition.outputs.size()) + " consequent indices (one per output) after ',', got " +
                     std::to_string(raw.consequents.size()));
        }
        std::string text = "if";
        bool any = false;
        for (std::size_t i = 0; i < raw.antecedents.size(); ++i) {
            const double code = raw.antecedents[i];
            if (code == 0.0) continue;
            const InputVariable& input = definition.inputs[i];
            const std::string term = proposition(code, raw.antecedent_at[i], input.terms, input.name, false, sugeno);
            if (!any && raw.connection == 1 && options_.octave_semantics && folds_from_one_inexactly()) {
                // The toolkit's n-ary AndMethod starts from 1 (FisOptions::octave_semantics).
                text += " " + input.name + " is any and";
            }
            if (any) text += raw.connection == 1 ? " and" : " or";
            text += " " + input.name + " is " + term;
            any = true;
        }
        if (!any) {
            // fuzzylite's exporter writes a rule whose antecedent tests outputs (a chained
            // engine) this way: the antecedent is lost, and no reading can bring it back.
            fail(raw.where, std::string("a rule needs at least one nonzero antecedent index (0 means 'any term')") +
                                (options_.fuzzylite_dialect ? "; fuzzylite's FIS export writes rules on chained outputs so, "
                                                              "without their antecedents: read its FLL or FCL twin instead"
                                                            : ""));
        }
        text += " then";
        any = false;
        for (std::size_t o = 0; o < raw.consequents.size(); ++o) {
            const double code = raw.consequents[o];
            if (code == 0.0) continue;
            const OutputVariable& output = definition.outputs[o];
            const std::string term = proposition(code, raw.consequent_at[o], output.terms, output.name, true, sugeno);
            if (any) text += " and";
            text += " " + output.name + " is " + term;
            any = true;
        }
        if (!any) fail(raw.consequent_at.front(), "a rule needs at least one nonzero consequent index");
        if (raw.weight != 1.0) text += " with " + detail::shortest_text(raw.weight);
        return text;
    }

    /// Whether AndMethod's T(1, mu) can differ from mu in floating point (the toolkit's n-ary
    /// forms start from 1): 1 + mu - 1, mu / (2 - (1 + mu - mu)), mu / (1 + mu - mu).
    bool folds_from_one_inexactly() const {
        const auto it = system_.find("AndMethod");
        if (it == system_.end()) return false;
        const std::string& method = it->second.value;
        return method == "bounded_difference" || method == "einstein_product" || method == "hamacher_product";
    }

    /// "[not] [hedge] term" for an index such as 2, -2 or 2.05 (Octave's hedge encoding:
    /// the fraction times 10 is the power the membership is raised to).
    std::string proposition(double code, Located where, const std::vector<NamedTerm>& terms, const std::string& variable,
                            bool consequent, bool sugeno) const {
        const bool negated = code < 0.0;
        const double magnitude = std::fabs(code);
        const double whole = std::trunc(magnitude);
        // fuzzylite writes "x is any" as the index 0.99 (FisExporter), MATLAB has no such code.
        if (options_.fuzzylite_dialect && whole == 0.0 && std::round(100.0 * magnitude) == 99.0) {
            if (consequent) fail(where, "'any' (the code 0.99) can only be an antecedent");
            return negated ? "not any" : "any";
        }
        // Checked before the cast: converting NaN or a value beyond size_t is undefined.
        if (!(whole >= 1.0 && whole <= 1e9)) fail(where, "expected a term index from 1 (or 0 for none), got " + format(code));
        const auto index = static_cast<std::size_t>(whole);
        // Octave's get_mf_index_and_hedge: round(100 * fraction) / 10.
        const double hedge = std::round(100.0 * (magnitude - whole)) / 10.0;
        if (index > terms.size()) {
            fail(where, "'" + variable + "' has " + std::to_string(terms.size()) + " MFs, so index " + std::to_string(index) +
                            " refers to no MF");
        }
        std::string prefix;
        if (options_.fuzzylite_dialect) {
            if (hedge != 0.0) {
                prefix = fuzzylite_hedge(hedge);
                if (prefix.empty()) {
                    fail(where, "fuzzylite's FIS reading has no hedge for ." + hedge_digits(hedge) +
                                    "; it knows .01 (seldom), .05 (somewhat), .20 (very), .30 (extremely), .40 (very very) "
                                    "and 0.99 (any)");
                }
            }
            if (negated) prefix = "not " + prefix;
            return prefix + terms[index - 1].name;
        }
        if (consequent && !sugeno && (negated || hedge != 0.0)) {
            // Octave hedges and negates the consequent MF itself before implication
            // (min(w, 1 - mu(x))); our consequent hedges reshape the rule's activation.
            fail(where, "a negated or hedged Mamdani consequent (" + format(code) +
                            ") hedges the output MF itself in Octave, which this library cannot represent");
        }
        if (hedge != 0.0) {
            // Antecedent: mu^h. Sugeno consequent (Octave's eval_rules_sugeno): the firing
            // strength w^(1/h). Either way the negation comes after the hedge: 1 - mu^h.
            const double power = consequent ? 1.0 / hedge : hedge;
            prefix = hedges_for_power(power);
            if (prefix.empty()) {
                fail(where, "Octave's hedge ." + hedge_digits(hedge) + " (" + (consequent ? "w^(1/" : "mu^(") + format(hedge) +
                                ")) has no equivalent here; supported: " +
                                (consequent ? ".05 (w^2), .20 (w^(1/2)), .30 (w^(1/3)) and .40 (w^(1/4))"
                                            : ".05 (mu^0.5), .20 (mu^2), .30 (mu^3) and .40 (mu^4)"));
            }
        }
        if (negated) prefix = "not " + prefix;
        return prefix + terms[index - 1].name;
    }

    /// fuzzylite's hedge names for an index's fraction (FisImporter); empty if none.
    static std::string fuzzylite_hedge(double hedge) {
        if (hedge == 0.1) return "seldom ";
        if (hedge == 0.5) return "somewhat ";
        if (hedge == 2.0) return "very ";
        if (hedge == 3.0) return "extremely ";
        if (hedge == 4.0) return "very very ";
        return {};
    }

    /// Our hedges, as rule text, that raise a degree to `power`; empty if none do.
    static std::string hedges_for_power(double power) {
        if (power == 2.0) return "very ";
        if (power == 0.5) return "somewhat ";
        if (power == 3.0) return "cubed ";
        if (power == 1.0 / 3.0) return "cube_root ";
        if (power == 4.0) return "very very ";
        if (power == 0.25) return "somewhat somewhat ";
        return {};
    }

    static std::string hedge_digits(double hedge) {
        const int digits = static_cast<int>(std::lround(hedge * 10.0));
        return (digits < 10 ? "0" : "") + std::to_string(digits);
    }

    static std::string format(double value) { return detail::shortest_text(value); }

    std::string_view text_;
    std::string source_;
    FisOptions options_;
    Section section_ = Section::none;
    std::size_t system_line_ = 0;
    std::size_t rules_line_ = 0;
    std::size_t last_line_ = 0;
    std::map<std::string, Setting, std::less<>> system_;
    std::vector<RawVariable> inputs_;
    std::vector<RawVariable> outputs_;
    RawVariable* current_ = nullptr;
    std::vector<RawRule> rules_;
};

}  // namespace

EngineDefinition read_fis(std::string_view text, std::string_view source, const FisOptions& options) {
    return Reader(text, source, options).read();
}

Engine load_fis_from_string(std::string_view text, std::string_view source, const FisOptions& options) {
    return Engine(read_fis(text, source, options));
}

Engine load_fis(const std::filesystem::path& path, const FisOptions& options) {
    return load_fis_from_string(detail::read_text_file(path), path.string(), options);
}

}  // namespace fuzzy
