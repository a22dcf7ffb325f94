#include <catch2/catch.hpp>

#include <string>

#include "fuzzy/fuzzy.hpp"

// One test per kind of malformed rule file: each asserts the location (JSON pointer or
// line:column) and the words of the message, since those are what a user sees.

namespace {

struct Failure {
    std::string location;
    std::string detail;
    std::string what;
};

Failure load_failure(const std::string& json) {
    try {
        (void)fuzzy::load_engine_from_string(json, "bad.json");
    } catch (const fuzzy::Error& error) {
        return {error.location(), error.detail(), error.what()};
    }
    FAIL("expected fuzzy::Error for: " << json);
    return {};
}

// A valid engine with placeholders to break one thing at a time.
std::string engine(const std::string& input_terms = R"([{"name": "low", "type": "Triangle", "parameters": [0, 1, 2]}, {"name": "high", "type": "Ramp", "parameters": [1, 2]}])",
                   const std::string& rules = R"(["if x is low then y is a"])",
                   const std::string& input_range = "[0, 2]",
                   const std::string& output_extra = "") {
    // append() rather than operator+: GCC 12 warns falsely (-Wrestrict) on literal + temporary.
    std::string json = R"({"name": "e", "inputs": [{"name": "x", "range": )";
    json.append(input_range).append(R"(, "terms": )").append(input_terms);
    json.append(R"(}], "outputs": [{"name": "y", "range": [0, 1], "defuzzifier": "Centroid")").append(output_extra);
    json.append(R"(, "terms": [{"name": "a", "type": "Triangle", "parameters": [0, 0.5, 1]}]}], "rule_blocks": [{"rules": )");
    return json.append(rules).append("}]}");
}

std::string with_rules(const std::string& rules) {
    return engine(R"([{"name": "low", "type": "Triangle", "parameters": [0, 1, 2]}, {"name": "high", "type": "Ramp", "parameters": [1, 2]}])", rules);
}

using Catch::Matchers::Contains;

}  // namespace

TEST_CASE("The placeholder engine itself is valid", "[errors]") {
    CHECK_NOTHROW(fuzzy::load_engine_from_string(engine()));
}

TEST_CASE("Syntax errors give line:column", "[errors][syntax]") {
    const Failure f = load_failure("{\n  \"inputs\": [\n    {\"name\": \"x\",,}\n");
    CHECK(f.location == "3:18");
    CHECK_THAT(f.detail, Contains("invalid JSON"));
    CHECK_THAT(f.what, Contains("bad.json:3:18: invalid JSON"));
    CHECK(load_failure("").location == "1:1");
    CHECK(load_failure(std::string(300, '[')).detail == "nesting deeper than 200 levels");
}

TEST_CASE("A missing file is reported by name", "[errors][io]") {
    CHECK_THROWS_WITH(fuzzy::load_engine("/nonexistent/rules.json"), "/nonexistent/rules.json: cannot open file");
}

TEST_CASE("Numbers no double can hold are an error, not a crash", "[errors][syntax]") {
    const Failure f = load_failure(R"({"inputs": [{"name": "x", "range": [0, 1e400]}]})");
    CHECK_THAT(f.detail, Contains("invalid JSON"));
    CHECK_THAT(f.detail, Contains("1e400"));
}

TEST_CASE("A height outside [0, 1] points at the height", "[errors][terms]") {
    const Failure f = load_failure(engine(R"([{"name": "low", "type": "Triangle", "parameters": [0, 1, 2], "height": 2}])"));
    CHECK(f.location == "/inputs/0/terms/0/height");
    CHECK(f.detail == "term height must lie in [0, 1]");
}

TEST_CASE("Wrong types and unknown or missing keys", "[errors][schema]") {
    Failure f = load_failure(R"({"inputs": {}, "outputs": [], "rule_blocks": []})");
    CHECK(f.location == "/inputs");
    CHECK(f.detail == "expected an array, got an object");
    f = load_failure(R"({"inputs": [], "outputs": [], "rule_block": []})");
    CHECK(f.location == "/rule_block");
    CHECK_THAT(f.detail, Contains("unknown key 'rule_block' (expected one of: name, type, inputs, outputs, rule_blocks"));
    f = load_failure(R"({"inputs": [], "outputs": []})");
    CHECK(f.location == "");
    CHECK(f.detail == "missing required key 'rule_blocks'");
    f = load_failure(engine(R"([{"name": "low", "type": "Triangle", "parameters": [0, "1", 2]}])"));
    CHECK(f.location == "/inputs/0/terms/0/parameters/1");
    CHECK(f.detail == "expected a number, got a string");
}

TEST_CASE("Unknown variable in a rule lists the known ones", "[errors][rules]") {
    const Failure f = load_failure(with_rules(R"(["if x is low then y is a", "if z is low then y is a"])"));
    CHECK(f.location == "/rule_blocks/0/rules/1");
    CHECK_THAT(f.detail, Contains("in rule 'if z is low then y is a': column 4: expected an input or output variable (known inputs: x; outputs: y), found 'z'"));
    const Failure output = load_failure(with_rules(R"(["if x is low then x is low"])"));
    CHECK_THAT(output.detail, Contains("'x' is an input; consequents set outputs only"));
    // An output in an antecedent chains the engine (docs/engine.md); a misspelt one is unknown.
    const Failure antecedent_output = load_failure(with_rules(R"(["if y is b then y is a"])"));
    CHECK_THAT(antecedent_output.detail, Contains("expected a term of output 'y'"));
}

TEST_CASE("Unknown term in a rule lists the known ones", "[errors][rules]") {
    const Failure f = load_failure(with_rules(R"(["if x is lo then y is a"])"));
    CHECK(f.location == "/rule_blocks/0/rules/0");
    CHECK_THAT(f.detail, Contains("column 9: expected a term of input 'x' (known: low, high), found 'lo'"));
}

TEST_CASE("Unknown hedge, bad syntax and bad weight in a rule", "[errors][rules]") {
    CHECK_THAT(load_failure(with_rules(R"(["if x is vry low then y is a"])")).detail,
               Contains("column 9: expected a hedge (known hedges: not, very, somewhat"));
    CHECK_THAT(load_failure(with_rules(R"(["x is low then y is a"])")).detail,
               Contains("column 1: expected 'if' at the start of the rule, found 'x'"));
    CHECK_THAT(load_failure(with_rules(R"(["if (x is low then y is a"])")).detail, Contains("expected ')'"));
    CHECK_THAT(load_failure(with_rules(R"(["if x is low then y is a with 2"])")).detail,
               Contains("expected a weight in [0, 1] after 'with', found '2'"));
    CHECK_THAT(load_failure(with_rules(R"(["if x is low then"])")).detail, Contains("found the end of the rule"));
    CHECK_THAT(load_failure(with_rules(R"(["if x is low then y is a; drop"])")).detail, Contains("unexpected character ';'"));
}

TEST_CASE("Duplicate names", "[errors][names]") {
    Failure f = load_failure(engine(R"([{"name": "low", "type": "Triangle", "parameters": [0, 1, 2]}, {"name": "low", "type": "Ramp", "parameters": [1, 2]}])"));
    CHECK(f.location == "/inputs/0/terms/1/name");
    CHECK(f.detail == "duplicate term name 'low' in variable 'x' (first at /inputs/0/terms/0)");
    f = load_failure(R"({"inputs": [{"name": "y", "range": [0, 1], "terms": [{"name": "t", "type": "Ramp", "parameters": [0, 1]}]}],
        "outputs": [{"name": "y", "range": [0, 1], "defuzzifier": "Centroid", "terms": [{"name": "t", "type": "Ramp", "parameters": [0, 1]}]}],
        "rule_blocks": [{"rules": ["if y is t then y is t"]}]})");
    CHECK(f.location == "/outputs/0/name");
    CHECK(f.detail == "duplicate variable name 'y' (first at /inputs/0)");
    f = load_failure(engine(R"([{"name": "very", "type": "Ramp", "parameters": [1, 2]}])"));
    CHECK_THAT(f.detail, Contains("'very' is a keyword or hedge of the rule language"));
}

TEST_CASE("Empty and reversed ranges", "[errors][range]") {
    Failure f = load_failure(engine(R"([{"name": "low", "type": "Ramp", "parameters": [0, 1]}])", R"(["if x is low then y is a"])", "[1, 1]"));
    CHECK(f.location == "/inputs/0/range");
    CHECK(f.detail == "empty range: min == max == 1");
    f = load_failure(engine(R"([{"name": "low", "type": "Ramp", "parameters": [0, 1]}])", R"(["if x is low then y is a"])", "[2, 0]"));
    CHECK(f.detail == "reversed range: min 2 > max 0 (expected [min, max] with min < max)");
    f = load_failure(engine(R"([{"name": "low", "type": "Ramp", "parameters": [0, 1]}])", R"(["if x is low then y is a"])", "[0]"));
    CHECK(f.detail == "expected [min, max]");
}

TEST_CASE("Unordered triangle vertices and bad term parameters", "[errors][terms]") {
    Failure f = load_failure(engine(R"([{"name": "low", "type": "Triangle", "parameters": [0, 3, 2]}])"));
    CHECK(f.location == "/inputs/0/terms/0/parameters");
    CHECK_THAT(f.detail, Contains("Triangle vertices must be ordered a <= b <= c, got 0.000000, 3.000000, 2.000000"));
    f = load_failure(engine(R"([{"name": "low", "type": "Triangle", "parameters": [0, 1]}])"));
    CHECK(f.detail == "Triangle expects 3 parameters (a b c), got 2");
}

TEST_CASE("A term, defuzzifier or norm type that does not exist", "[errors][types]") {
    Failure f = load_failure(engine(R"([{"name": "low", "type": "Triangel", "parameters": [0, 1, 2]}])"));
    CHECK(f.location == "/inputs/0/terms/0/type");
    CHECK_THAT(f.detail, Contains("unknown term type 'Triangel' (known: Triangle, Trapezoid, Rectangle, Ramp"));
    f = load_failure(R"({"inputs": [], "outputs": [{"name": "y", "range": [0, 1], "defuzzifier": "Centroyd", "terms": []}], "rule_blocks": []})");
    CHECK(f.location == "/outputs/0/defuzzifier");
    CHECK_THAT(f.detail, Contains("unknown defuzzifier 'Centroyd' (known: Centroid, Bisector"));
    f = load_failure(engine(R"([{"name": "low", "type": "Ramp", "parameters": [0, 1]}])", R"(["if x is low then y is a"], "conjunction": "Min")"));
    CHECK(f.location == "/rule_blocks/0/conjunction");
    CHECK(f.detail == "unknown t-norm 'Min' (known: Minimum, AlgebraicProduct, BoundedDifference, DrasticProduct, EinsteinProduct, HamacherProduct, NilpotentMinimum)");
    f = load_failure(engine(R"([{"name": "low", "type": "Ramp", "parameters": [0, 1]}])", R"(["if x is low then y is a"])", "[0, 2]", R"(, "aggregation": "Max")"));
    CHECK(f.location == "/outputs/0/aggregation");
    CHECK(f.detail == "unknown s-norm 'Max' (known: Maximum, AlgebraicSum, BoundedSum, DrasticSum, EinsteinSum, HamacherSum, NilpotentMaximum, NormalizedSum, UnboundedSum)");
}

TEST_CASE("Sugeno and Mamdani terms must match their defuzzifier", "[errors][types]") {
    const Failure f = load_failure(R"({"inputs": [{"name": "x", "range": [0, 1], "terms": [{"name": "t", "type": "Ramp", "parameters": [0, 1]}]}],
        "outputs": [{"name": "y", "range": [0, 1], "defuzzifier": "WeightedAverage", "terms": [{"name": "t", "type": "Ramp", "parameters": [0, 1]}]}],
        "rule_blocks": [{"rules": ["if x is t then y is t"]}]})");
    CHECK(f.location == "/outputs/0/terms/0");
    CHECK_THAT(f.detail, Contains("uses WeightedAverage, which needs Constant or Linear terms"));
}

TEST_CASE("A declared type that does not match the outputs", "[errors][types]") {
    std::string json = engine();
    json.insert(1, R"("type": "takagi-sugeno", )");
    const Failure f = load_failure(json);
    CHECK(f.location == "/type");
    CHECK_THAT(f.detail, Contains("declared type 'takagi-sugeno' but the outputs make a Mamdani engine"));
}

namespace {
std::string table_engine(const std::string& table) {
    std::string json = R"({"inputs": [
        {"name": "a", "range": [0, 1], "terms": [{"name": "lo", "type": "Ramp", "parameters": [1, 0]}, {"name": "hi", "type": "Ramp", "parameters": [0, 1]}]},
        {"name": "b", "range": [0, 1], "terms": [{"name": "lo", "type": "Ramp", "parameters": [1, 0]}, {"name": "mid", "type": "Triangle", "parameters": [0, 0.5, 1]}, {"name": "hi", "type": "Ramp", "parameters": [0, 1]}]}],
      "outputs": [{"name": "y", "range": [-10, 10], "defuzzifier": "WeightedAverage", "terms": []}],
      "rule_blocks": [{"table": )";
    return json.append(table).append("}]}");
}
}  // namespace

TEST_CASE("Compact tables: layout, numbering and size checks", "[errors][table]") {
    const fuzzy::Engine engine = fuzzy::load_engine_from_string(
        table_engine(R"({"rows": ["a"], "columns": ["b"], "output": "y", "cells": [[1, 2, 3], [4, null, 6]]})"));
    REQUIRE(engine.rule_count() == 5);  // null is no rule
    CHECK(engine.rule_blocks()[0].rules[1].text == "if a is lo and b is mid then y is c_2");
    CHECK(engine.rule_blocks()[0].rules[4].text == "if a is hi and b is hi then y is c_6");
    CHECK(engine.evaluate(std::vector<double>{1.0, 0.0})[0] == Approx(4.0));
    // A synthesized constant name never takes over a term the file declares.
    std::string clash = table_engine(R"({"rows": ["a"], "columns": ["b"], "output": "y", "cells": [[1, 2, 3], [4, 5, 6]]})");
    const std::string empty_terms = R"("terms": []})";
    clash.replace(clash.find(empty_terms), empty_terms.size(), R"("terms": [{"name": "c_2", "type": "Linear", "parameters": [0, 0, 7]}]})");
    const fuzzy::Engine renamed = fuzzy::load_engine_from_string(clash);
    CHECK(renamed.rule_blocks()[0].rules[1].text == "if a is lo and b is mid then y is c_2_");
    CHECK(renamed.evaluate(std::vector<double>{0.0, 0.5})[0] == Approx(2.0));

    Failure f = load_failure(table_engine(R"({"rows": ["a"], "columns": ["b"], "output": "y", "cells": [[1, 2, 3]]})"));
    CHECK(f.location == "/rule_blocks/0/table/cells");
    CHECK(f.detail == "expected 2 rows (a = 2), got 1");
    f = load_failure(table_engine(R"({"rows": ["a"], "columns": ["b"], "output": "y", "cells": [[1, 2, 3], [4, 5]]})"));
    CHECK(f.location == "/rule_blocks/0/table/cells/1");
    CHECK(f.detail == "expected 3 cells (b = 3), got 2");
    f = load_failure(table_engine(R"({"rows": ["a"], "columns": ["c"], "output": "y", "cells": []})"));
    CHECK(f.location == "/rule_blocks/0/table/columns/0");
    CHECK(f.detail == "unknown input 'c' (known inputs: a, b)");
    f = load_failure(table_engine(R"({"rows": ["a"], "columns": [{"variable": "b", "terms": ["lo", "top"]}], "output": "y", "cells": []})"));
    CHECK(f.location == "/rule_blocks/0/table/columns/0/terms/1");
    CHECK(f.detail == "unknown term 'top' of input 'b' (known: lo, mid, hi)");
    f = load_failure(table_engine(R"({"rows": ["a"], "columns": ["a"], "output": "y", "cells": []})"));
    CHECK(f.detail == "input 'a' appears twice in the table");
    f = load_failure(table_engine(R"({"rows": ["a"], "columns": ["b"], "output": "y", "cells": [[1, 2, 3], [4, "nope", 6]]})"));
    CHECK(f.location == "/rule_blocks/0/table/cells/1/1");
    CHECK_THAT(f.detail, Contains("expected a term of output 'y'"));
}
