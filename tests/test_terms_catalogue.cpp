// The fuzzylite term catalogue beyond the basic shapes (ZShape, SShape, PiShape, Concave,
// Cosine, Spike, Binary, SigmoidDifference, SigmoidProduct, Function) and the hedge "any":
// hand-computed values at characteristic points, edge conventions, and seeded properties.
// tests/cli/test_fuzzylite_terms.cpp compares the same terms with libfuzzylite itself.

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "fuzzy/engine.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/io/fll_reader.hpp"
#include "fuzzy/rule.hpp"
#include "fuzzy/term.hpp"
#include "fuzzy/term/function.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using fuzzy::make_term;

namespace {
double mu(const char* type, std::vector<double> p, double x, double height = 1.0) {
    return make_term(type, p, height)->membership(x);
}
const double inf = std::numeric_limits<double>::infinity();
const double kNaN = std::numeric_limits<double>::quiet_NaN();

std::shared_ptr<const fuzzy::Term> function(const std::string& formula,
                                            const std::vector<std::string>& inputs = {}) {
    fuzzy::TermContext context;
    context.input_names = inputs;
    context.formula = formula;
    return make_term("Function", {}, 1.0, context);
}

double eval(const std::string& formula, double x = 0.0) {
    const auto term = function(formula);
    return dynamic_cast<const fuzzy::FunctionTerm&>(*term).evaluate(x, {});
}

std::string formula_error(const std::string& formula, const std::vector<std::string>& inputs = {}) {
    try {
        (void)function(formula, inputs);
    } catch (const fuzzy::Error& error) {
        return error.detail();
    }
    FAIL("no error for " << formula);
    return {};
}
}  // namespace

TEST_CASE("ZShape and SShape: quadratic arcs meeting at 0.5 at the midpoint", "[term][zshape][sshape]") {
    CHECK(mu("ZShape", {0, 1}, -1) == 1.0);
    CHECK(mu("ZShape", {0, 1}, 0) == 1.0);
    CHECK(mu("ZShape", {0, 1}, 0.25) == 0.875);
    CHECK(mu("ZShape", {0, 1}, 0.5) == 0.5);  // the midpoint takes the upper arc: exactly 0.5
    CHECK(mu("ZShape", {0, 1}, 0.75) == 0.125);
    CHECK(mu("ZShape", {0, 1}, 1) == 0.0);
    CHECK(mu("ZShape", {0, 1}, inf) == 0.0);
    CHECK(mu("ZShape", {0, 1}, -inf) == 1.0);
    CHECK(mu("ZShape", {2, 6}, 3, 0.5) == Approx(0.5 * 0.875).epsilon(1e-15));
    CHECK(mu("SShape", {0, 1}, -1) == 0.0);
    CHECK(mu("SShape", {0, 1}, 0.25) == 0.125);
    CHECK(mu("SShape", {0, 1}, 0.5) == 0.5);
    CHECK(mu("SShape", {0, 1}, 0.75) == 0.875);
    CHECK(mu("SShape", {0, 1}, 1) == 1.0);
    CHECK(mu("SShape", {0, 1}, inf) == 1.0);
    CHECK(mu("SShape", {0, 1}, -inf) == 0.0);
    CHECK_THROWS_WITH(make_term("ZShape", std::vector<double>{1, 1}), Contains("start < end"));
    CHECK_THROWS_WITH(make_term("SShape", std::vector<double>{2, 1}), Contains("start < end"));
    CHECK_THROWS_WITH(make_term("SShape", std::vector<double>{1}), Contains("SShape expects 2 parameters (start end), got 1"));
}

TEST_CASE("PiShape is SShape times ZShape", "[term][pishape]") {
    CHECK(mu("PiShape", {0, 1, 2, 4}, 0) == 0.0);
    CHECK(mu("PiShape", {0, 1, 2, 4}, 0.5) == 0.5);
    CHECK(mu("PiShape", {0, 1, 2, 4}, 1.5) == 1.0);
    CHECK(mu("PiShape", {0, 1, 2, 4}, 2.5) == 0.875);
    CHECK(mu("PiShape", {0, 1, 2, 4}, 3.5) == 0.125);
    CHECK(mu("PiShape", {0, 1, 2, 4}, 4) == 0.0);
    // fuzzylite's AllTerms: topLeft == topRight, a single peak.
    CHECK(mu("PiShape", {4, 4.5, 4.5, 5}, 4.5) == 1.0);
    // A zero-width flank is a step, never 0/0.
    CHECK(mu("PiShape", {1, 1, 2, 3}, 1) == 0.0);
    CHECK(mu("PiShape", {1, 1, 2, 3}, 1.0000001) == 1.0);
    CHECK_THROWS_WITH(make_term("PiShape", std::vector<double>{0, 2, 1, 3}),
                      Contains("bottomLeft <= topLeft <= topRight <= bottomRight"));
    CHECK_THROWS_WITH(make_term("PiShape", std::vector<double>{1, 1, 1, 1}), Contains("zero width"));
}

TEST_CASE("Concave: 0.5 at the inflection, 1 from end on, both directions", "[term][concave]") {
    // Rising (inflection <= end): (end - i) / (2 end - i - x) for x < end.
    CHECK(mu("Concave", {0.5, 1}, 0.5) == 0.5);
    CHECK(mu("Concave", {0.5, 1}, 0) == Approx(1.0 / 3.0).epsilon(1e-15));
    CHECK(mu("Concave", {0.5, 1}, 1) == 1.0);
    CHECK(mu("Concave", {0.5, 1}, 7) == 1.0);
    CHECK(mu("Concave", {0.5, 1}, -inf) == 0.0);
    // Falling (inflection > end), as fuzzylite's AllTerms F: (i - end) / (i - 2 end + x) for x > end.
    CHECK(mu("Concave", {0.85, 0.25}, 0.85) == Approx(0.5).epsilon(1e-15));
    CHECK(mu("Concave", {0.85, 0.25}, 1.45) == Approx(1.0 / 3.0).epsilon(1e-15));
    CHECK(mu("Concave", {0.85, 0.25}, 0.25) == 1.0);
    CHECK(mu("Concave", {0.85, 0.25}, 0.1) == 1.0);
    CHECK(mu("Concave", {0.85, 0.25}, inf) == 0.0);
    // inflection == end: a step at end.
    CHECK(mu("Concave", {1, 1}, 0.999) == 0.0);
    CHECK(mu("Concave", {1, 1}, 1) == 1.0);
}

TEST_CASE("Cosine: a raised cosine over its width, 0 outside", "[term][cosine]") {
    CHECK(mu("Cosine", {0, 1}, 0) == 1.0);
    CHECK(mu("Cosine", {0, 1}, 0.25) == Approx(0.5).margin(1e-15));
    CHECK(mu("Cosine", {0, 1}, -0.25) == Approx(0.5).margin(1e-15));
    CHECK(mu("Cosine", {0, 1}, 0.5) == Approx(0.0).margin(1e-15));
    CHECK(mu("Cosine", {0, 1}, 0.5000001) == 0.0);
    CHECK(mu("Cosine", {0, 1}, inf) == 0.0);
    CHECK(mu("Cosine", {3.25, 0.65}, 3.25, 0.4) == 0.4);
    CHECK_THROWS_WITH(make_term("Cosine", std::vector<double>{0, 0}), Contains("width must be > 0"));
}

TEST_CASE("Spike: exp(-|10 (x - c) / w|)", "[term][spike]") {
    CHECK(mu("Spike", {0, 1}, 0) == 1.0);
    CHECK(mu("Spike", {0, 1}, 0.1) == Approx(std::exp(-1.0)).epsilon(1e-15));
    CHECK(mu("Spike", {0, 1}, -0.2) == Approx(std::exp(-2.0)).epsilon(1e-15));
    CHECK(mu("Spike", {0, 1}, inf) == 0.0);
    CHECK_THROWS_WITH(make_term("Spike", std::vector<double>{0, -1}), Contains("width must be > 0"));
}

TEST_CASE("Binary: a step towards its direction", "[term][binary]") {
    CHECK(mu("Binary", {0.5, inf}, 0.5) == 1.0);  // the start belongs to the 1 side
    CHECK(mu("Binary", {0.5, inf}, 0.4) == 0.0);
    CHECK(mu("Binary", {0.5, inf}, inf) == 1.0);
    CHECK(mu("Binary", {0.5, 0.6}, 3) == 1.0);  // only the side of direction matters
    CHECK(mu("Binary", {0.5, -inf}, 0.5) == 1.0);
    CHECK(mu("Binary", {0.5, -inf}, 0.4) == 1.0);
    CHECK(mu("Binary", {0.5, -inf}, 0.6) == 0.0);
    CHECK(mu("Binary", {0.5, -inf}, -inf) == 1.0);
    const auto rising = make_term("Binary", std::vector<double>{0.5, inf}, 0.8);
    REQUIRE(rising->is_piecewise_linear());
    CHECK(rising->vertices()[0].x == 0.5);
    CHECK(rising->vertices()[0].y == 0.0);
    CHECK(rising->vertices()[1].y == 0.8);
    CHECK_THROWS_WITH(make_term("Binary", std::vector<double>{1, 1}), Contains("above or below start"));
    CHECK_THROWS_WITH(make_term("Binary", std::vector<double>{inf, 1}), Contains("start must be a finite"));
}

TEST_CASE("SigmoidDifference and SigmoidProduct", "[term][sigmoiddifference][sigmoidproduct]") {
    // 1/(1+e^-2) - 1/(1+e^2) = tanh(1).
    CHECK(mu("SigmoidDifference", {-1, 2, 2, 1}, 0) == Approx(std::tanh(1.0)).epsilon(1e-15));
    // The absolute value: swapping the sigmoids changes nothing.
    CHECK(mu("SigmoidDifference", {1, 2, 2, -1}, 0) == Approx(std::tanh(1.0)).epsilon(1e-15));
    CHECK(mu("SigmoidDifference", {-1, 2, 2, 1}, inf) == 0.0);
    const double s = 1.0 / (1.0 + std::exp(-2.0));
    CHECK(mu("SigmoidProduct", {-1, 2, -2, 1}, 0) == Approx(s * s).epsilon(1e-15));
    CHECK(mu("SigmoidProduct", {-1, 2, -2, 1}, inf) == 0.0);
    CHECK(mu("SigmoidProduct", {-1, 2, -2, 1}, -inf) == 0.0);
    // A zero slope is a constant 0.5, also at infinity (not 0 * inf = NaN).
    CHECK(mu("SigmoidProduct", {0, 0, 0, 0}, inf) == 0.25);
}

TEST_CASE("Function: grammar, precedence and fuzzylite's functions", "[term][function]") {
    CHECK(eval("1 + 2 * 3") == 7.0);
    CHECK(eval("(1 + 2) * 3") == 9.0);
    CHECK(eval("5 - 3 - 1") == 1.0);  // left-associative
    CHECK(eval("2 ^ 3 ^ 2") == 512.0);  // right-associative, as fuzzylite
    CHECK(eval("-2^2") == -4.0);  // unary minus below ^, as in mathematics
    CHECK(eval("~2^2") == 4.0);   // fuzzylite's ~ binds tighter than ^
    CHECK(eval("2^-1") == 0.5);
    CHECK(eval("2 - -1") == 3.0);
    CHECK(eval("+3") == 3.0);
    CHECK(eval("10 % 3") == 1.0);
    CHECK(eval("-7 % 3") == -1.0);  // fmod keeps the sign of the dividend
    CHECK(eval("1e3 + .5 + 1.5e-1") == 1000.65);
    CHECK(eval("atan2(1, 1)") == std::numbers::pi / 4);
    CHECK(eval("max(1, min(5, 3))") == 3.0);
    CHECK(eval("pow(2, 10) + fmod(7, 4)") == 1027.0);
    CHECK(eval("log(e)") == 1.0);
    CHECK(eval("cos(pi)") == -1.0);
    CHECK(eval("round(2.5) + round(-2.5)") == 0.0);  // halves away from zero
    CHECK(eval("round(0.49999999999999994)") == 1.0);  // fuzzylite's floor(x + 0.5)
    CHECK(eval("abs(-2) + fabs(-3) + sqrt(16) + log10(1000)") == 12.0);
    CHECK(eval("eq(1, 1.0000001) + gt(1.0000001, 1) + ge(1, 1.0000001)") == 2.0);  // tolerance 1e-6
    CHECK(eval("x * x", 3.0) == 9.0);
    CHECK(std::isinf(eval("1 / 0")));

    SECTION("x makes a membership function, clipped to [0, 1]") {
        const auto term = function("x^2");
        CHECK_FALSE(term->is_sugeno());
        CHECK(term->membership(0.5) == 0.25);
        CHECK(term->membership(2.0) == 1.0);
        CHECK(function("x - 1")->membership(0.5) == 0.0);
        CHECK(function("log(x)")->membership(-1.0) == 0.0);  // NaN inside: degree 0
        CHECK(std::isnan(term->membership(kNaN)));
        CHECK(std::isnan(term->value(std::vector<double>{1.0})));
    }
    SECTION("input names make a Takagi-Sugeno consequent") {
        const auto term = function("a * b + sin(b) / b", {"a", "b"});
        CHECK(term->is_sugeno());
        CHECK(term->value(std::vector<double>{2.0, 3.0}) == 6.0 + std::sin(3.0) / 3.0);
        CHECK(std::isnan(term->membership(0.5)));
        CHECK(function("2 * pi")->is_sugeno());  // a constant is a consequent too
        // An input named like a constant or x shadows it.
        CHECK(function("e + 1", {"e"})->value(std::vector<double>{4.0}) == 5.0);
    }
    SECTION("output names follow the inputs: value() reads inputs, then outputs") {
        const std::vector<std::string> inputs{"a", "b"};
        const std::vector<std::string> outputs{"y", "z"};
        fuzzy::TermContext context;
        context.input_names = inputs;
        context.output_names = outputs;
        context.formula = "z - 2 * a + z / y";
        const auto term = make_term("Function", {}, 1.0, context);
        const auto& f = dynamic_cast<const fuzzy::FunctionTerm&>(*term);
        CHECK(f.is_sugeno());
        CHECK(f.reads_outputs());
        CHECK(std::vector<std::size_t>(f.outputs_read().begin(), f.outputs_read().end()) == std::vector<std::size_t>{0, 1});
        // a = 1, b = 5, y = 4, z = 8: 8 - 2 + 2.
        CHECK(f.value(std::vector<double>{1.0, 5.0, 4.0, 8.0}) == 8.0);
        // A variable beyond the span reads NaN (never out of bounds).
        CHECK(std::isnan(f.value(std::vector<double>{1.0, 5.0})));
        CHECK(f.canonical_formula(inputs, outputs) == "((z - (2 * a)) + (z / y))");
        CHECK_FALSE(dynamic_cast<const fuzzy::FunctionTerm&>(*function("a + b", inputs)).reads_outputs());
        // x next to an output is refused, as next to an input.
        context.formula = "x * y";
        CHECK_THROWS_WITH(make_term("Function", {}, 1.0, context), Contains("not both"));
    }
    SECTION("canonical text reads back with the same meaning, and is a fixed point") {
        const std::vector<std::string> names{"a"};
        for (const char* formula : {"-2^2 + a", "~a^2 % 3", "max(a, 2) * -pi", "2^3^2 - 1e-3 / a"}) {
            const auto term = function(formula, names);
            const auto& f = dynamic_cast<const fuzzy::FunctionTerm&>(*term);
            const std::string canonical = f.canonical_formula(names);
            INFO(formula << " -> " << canonical);
            const auto again = function(canonical, names);
            const auto& g = dynamic_cast<const fuzzy::FunctionTerm&>(*again);
            CHECK(g.canonical_formula(names) == canonical);
            for (double a : {-2.5, 0.3, 7.0}) {
                CHECK(g.evaluate(0, std::vector<double>{a}) == f.evaluate(0, std::vector<double>{a}));
            }
            CHECK(canonical.find("pi") == std::string::npos);  // fuzzylite has no pi
        }
    }
}

TEST_CASE("Function: errors name the column and what was expected", "[term][function][error]") {
    CHECK(formula_error("x +") == "column 4: expected a number, a variable, a function or '(', found the end of the formula");
    CHECK(formula_error("x y") == "column 3: expected an operator (+ - * / % ^) or the end of the formula, found 'y'");
    CHECK(formula_error("(x + 1") == "column 7: expected ')', found the end of the formula");
    CHECK_THAT(formula_error("foo(x)"), StartsWith("column 1: expected a function (known: abs acos"));
    CHECK(formula_error("max(1)") == "column 6: expected ',' and argument 2 of max (it takes 2), found ')'");
    CHECK(formula_error("sin(1, 2)") == "column 6: expected ')' after the 1 argument of sin, found ','");
    CHECK(formula_error("2 $ 3") == "column 3: expected a number, a name, an operator (+ - * / % ^ ~) or a parenthesis, found '$'");
    CHECK(formula_error("speed * 2", {"a", "b"}) == "column 1: expected a variable (known: x, a, b; constants: pi, e), found 'speed'");
    CHECK(formula_error("2x") == "column 2: expected an operator after the number 2, found 'x'");
    CHECK(formula_error("1.2.3") == "column 1: expected a finite number, found '1.2.3'");
    CHECK(formula_error("") == "column 1: expected a formula, found nothing");
    CHECK_THAT(formula_error("x + a", {"a"}), Contains("either x (a membership function) or the engine's variables"));
    SECTION("hostile formulas are refused, not recursed into") {
        const std::string deep = std::string(200, '(') + "x" + std::string(200, ')');
        CHECK_THAT(formula_error(deep), Contains("at most 64 nested"));
        CHECK_THAT(formula_error(std::string(300, '-') + "x"), Contains("at most 64 nested"));
        CHECK_THAT(formula_error(std::string(65, '~') + "x"), StartsWith("column 65: expected at most 64 nested"));
        CHECK(eval(std::string(64, '~') + "x", 2.0) == 2.0);
        CHECK_THAT(formula_error(std::string(5000, ' ') + "x"), StartsWith("column 1: expected a formula of at most 4096 characters"));
        // Three pending values per parenthesis: 30 levels need more than 64.
        std::string pending;
        for (int i = 0; i < 30; ++i) pending += "1 + 2 * 3 ^ (";
        pending += "x" + std::string(30, ')');
        CHECK_THAT(formula_error(pending), Contains("more than 64 pending values"));
        // Long flat chains are fine: the stack stays at two values.
        std::string chain = "x";
        for (int i = 0; i < 1000; ++i) chain += " + 1";
        CHECK(eval(chain, 1.0) == 1001.0);
    }
    CHECK_THROWS_WITH(make_term("Function", std::vector<double>{1}), Contains("a formula, not parameters"));
    fuzzy::TermContext context;
    context.formula = "x";
    CHECK_THROWS_WITH(make_term("Triangle", std::vector<double>{0, 1, 2}, 1.0, context), Contains("not a formula"));
}

namespace {
struct Catalogue {
    const char* type;
    std::vector<double> parameters;
};

/// Seeded random parameters that each term accepts.
std::vector<Catalogue> random_terms(std::mt19937_64& generator) {
    std::uniform_real_distribution<double> u(-10, 10);
    std::uniform_real_distribution<double> w(0.01, 5);
    std::uniform_real_distribution<double> slope(-30, 30);
    std::vector<double> four{u(generator), u(generator), u(generator), u(generator)};
    std::sort(four.begin(), four.end());
    const double a = u(generator);
    return {
        {"ZShape", {a, a + w(generator)}},
        {"SShape", {a, a + w(generator)}},
        {"PiShape", four},
        {"Concave", {u(generator), u(generator)}},
        {"Cosine", {u(generator), w(generator)}},
        {"Spike", {u(generator), w(generator)}},
        {"Binary", {a, generator() % 2 ? inf : -inf}},
        {"SigmoidDifference", {u(generator), slope(generator), slope(generator), u(generator)}},
        {"SigmoidProduct", {u(generator), slope(generator), slope(generator), u(generator)}},
    };
}
}  // namespace

TEST_CASE("New terms: degree within [0, height], finite for finite x, NaN for NaN", "[term][property]") {
    std::mt19937_64 generator(20261214);
    std::uniform_real_distribution<double> x_of(-30, 30);
    std::uniform_real_distribution<double> height_of(0, 1);
    for (int round = 0; round < 200; ++round) {
        const double height = round % 4 == 0 ? 1.0 : height_of(generator);
        for (const Catalogue& entry : random_terms(generator)) {
            const auto term = make_term(entry.type, entry.parameters, height);
            INFO(entry.type << " height " << height);
            std::vector<double> xs{inf, -inf, 1e300, -1e300, 0.0};
            for (double p : entry.parameters) xs.push_back(p);
            for (int i = 0; i < 50; ++i) xs.push_back(x_of(generator));
            for (double x : xs) {
                INFO("x = " << x);
                const double m = term->membership(x);
                CHECK(std::isfinite(m));
                CHECK(m >= 0.0);
                CHECK(m <= height);
            }
            // fuzzylite's convention: a NaN value has a NaN degree (the engine never asks for
            // one: a NaN input gives every output its default, see docs/engine.md).
            CHECK(std::isnan(term->membership(kNaN)));
        }
    }
    // A Function membership is clipped into [0, 1] too, whatever the formula gives.
    for (const char* formula : {"x", "tan(x)", "log(x)", "1 / x", "x^x", "exp(x)"}) {
        const auto term = function(formula);
        for (double x : {-inf, -3.0, -0.0, 0.0, 0.5, 2.0, 1e300, inf}) {
            const double m = term->membership(x);
            CHECK(m >= 0.0);
            CHECK(m <= 1.0);
        }
    }
}

namespace {
std::string engine_text(const std::string& rule) {
    return "Engine: any\n"
           "InputVariable: a\n  range: 0 1\n  term: low Triangle 0 0 1\n  term: high Triangle 0 1 1\n"
           "InputVariable: b\n  range: 0 1\n  term: low Triangle 0 0 1\n  term: high Triangle 0 1 1\n"
           "OutputVariable: y\n  range: 0 1\n  aggregation: Maximum\n  defuzzifier: Centroid\n"
           "  default: nan\n  term: low Triangle 0 0 1\n  term: high Triangle 0 1 1\n"
           "RuleBlock: rules\n  conjunction: Minimum\n  disjunction: Maximum\n  implication: Minimum\n"
           "  activation: General\n  rule: " + rule + "\n";
}
}  // namespace

TEST_CASE("Hedge any: 'x is any' holds for every x", "[hedge][any]") {
    const auto any = fuzzy::find_hedge("any");
    REQUIRE(any);
    CHECK((*any)(0.0) == 1.0);
    CHECK((*any)(0.3) == 1.0);
    CHECK((*any)(kNaN) == 1.0);

    const fuzzy::Engine engine = fuzzy::load_fll_from_string(engine_text("if a is any then y is high"), "any.fll");
    // Full activation of "high" (Triangle 0 1 1) wherever a is: fuzzylite's default Centroid
    // samples 100 midpoints, sum (i+.5)^2 / sum (i+.5) / 100 = 333325 / 5000 / 100 = 0.66665.
    for (double a : {0.0, 0.2, 0.5, 1.0}) {
        CHECK(engine.evaluate(std::vector<double>{a, 0.5})[0] == Approx(0.66665).epsilon(1e-12));
    }
    CHECK(fuzzy::to_string(engine.rule_blocks()[0].rules[0], engine.inputs(), engine.outputs()) ==
          "if a is any then y is high");

    SECTION("'not any' never holds; 'any' combines like any proposition") {
        const fuzzy::Engine never = fuzzy::load_fll_from_string(engine_text("if a is not any then y is high"), "n.fll");
        CHECK(std::isnan(never.evaluate(std::vector<double>{0.5, 0.5})[0]));
        CHECK(fuzzy::to_string(never.rule_blocks()[0].rules[0], never.inputs(), never.outputs()) ==
              "if a is not any then y is high");
        // min(1, mu_high(b)) = mu_high(b): the same output as "if b is high".
        const fuzzy::Engine with_b = fuzzy::load_fll_from_string(engine_text("if a is any and b is high then y is high"), "b.fll");
        const fuzzy::Engine only_b = fuzzy::load_fll_from_string(engine_text("if b is high then y is high"), "c.fll");
        for (double b : {0.1, 0.4, 0.9}) {
            CHECK(with_b.evaluate(std::vector<double>{0.3, b})[0] == only_b.evaluate(std::vector<double>{0.7, b})[0]);
        }
    }
    SECTION("no term after any, and not in consequents") {
        const auto error_of = [](const std::string& rule) {
            try {
                (void)fuzzy::load_fll_from_string(engine_text(rule), "bad.fll");
            } catch (const fuzzy::Error& e) {
                return std::string(e.what());
            }
            return std::string("no error");
        };
        CHECK_THAT(error_of("if a is any low then y is high"),
                   Contains("expected 'and', 'or' or 'then' after a proposition, found 'low'"));
        CHECK_THAT(error_of("if a is low then y is any"),
                   Contains("expected a hedge or a term of output 'y' ('any' applies to antecedents only), found 'any'"));
    }
}
