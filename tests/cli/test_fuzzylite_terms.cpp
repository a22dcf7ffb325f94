// libfuzzylite itself as the oracle for the term catalogue: for every term type both libraries
// have, the membership at thousands of points equals fuzzylite's to 1e-12, and Function
// formulas evaluate to the same numbers. Points within 1e-5 of a breakpoint are left out:
// there fuzzylite compares with a tolerance of 1e-6 (Op::isEq) and we compare exactly.

#include <catch2/catch.hpp>

#include <fl/Headers.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "fuzzy/term.hpp"
#include "fuzzy/term/function.hpp"

namespace {

struct Case {
    std::string type;
    std::vector<double> parameters;
    std::vector<double> breakpoints;  ///< where fuzzylite's tolerance may differ from us
};

bool near_breakpoint(double x, const std::vector<double>& breakpoints) {
    for (double b : breakpoints) {
        if (std::abs(x - b) < 1e-5) return true;
    }
    return false;
}

std::unique_ptr<fl::Term> fuzzylite_term(const Case& c) {
    std::unique_ptr<fl::Term> term(fl::FactoryManager::instance()->term()->constructObject(c.type));
    REQUIRE(term);
    std::string parameters;
    for (double p : c.parameters) parameters += fl::Op::str(p, 17) + " ";
    term->configure(parameters);
    return term;
}

}  // namespace

TEST_CASE("fuzzylite oracle: memberships of the term catalogue", "[fuzzylite][term]") {
    std::mt19937_64 generator(20261214);
    std::uniform_real_distribution<double> u(-5, 5);
    std::uniform_real_distribution<double> w(0.05, 4);
    std::uniform_real_distribution<double> slope(-25, 25);
    std::vector<Case> cases;
    // fuzzylite's AllTerms parameters, then seeded random ones.
    cases.push_back({"ZShape", {0, 1}, {0, 0.5, 1}});
    cases.push_back({"SShape", {5.5, 6.5}, {5.5, 6, 6.5}});
    cases.push_back({"PiShape", {4, 4.5, 4.5, 5}, {4, 4.25, 4.5, 4.75, 5}});
    cases.push_back({"Concave", {0.85, 0.25}, {0.25}});
    cases.push_back({"Concave", {5.65, 6.25}, {6.25}});
    cases.push_back({"Cosine", {3.25, 0.65}, {2.925, 3.575}});
    cases.push_back({"Spike", {3.64, 1.04}, {}});
    cases.push_back({"SigmoidDifference", {4.75, 10, 30, 5.25}, {}});
    cases.push_back({"SigmoidProduct", {5.25, 20, -10, 5.75}, {}});
    cases.push_back({"Binary", {0.5, fl::inf}, {0.5}});
    cases.push_back({"Binary", {0.5, -fl::inf}, {0.5}});
    for (int i = 0; i < 40; ++i) {
        const double a = u(generator);
        const double b = a + w(generator);
        cases.push_back({"ZShape", {a, b}, {a, 0.5 * (a + b), b}});
        cases.push_back({"SShape", {a, b}, {a, 0.5 * (a + b), b}});
        std::vector<double> four{u(generator), u(generator), u(generator), u(generator)};
        std::sort(four.begin(), four.end());
        cases.push_back({"PiShape", four, {four[0], 0.5 * (four[0] + four[1]), four[1], four[2], 0.5 * (four[2] + four[3]), four[3]}});
        cases.push_back({"Concave", {a, b}, {b}});
        cases.push_back({"Concave", {b, a}, {a}});
        const double width = w(generator);
        cases.push_back({"Cosine", {a, width}, {a - 0.5 * width, a + 0.5 * width}});
        cases.push_back({"Spike", {a, width}, {}});
        cases.push_back({"Binary", {a, b}, {a}});
        cases.push_back({"Binary", {b, a}, {b}});
        cases.push_back({"SigmoidDifference", {a, slope(generator), slope(generator), b}, {}});
        cases.push_back({"SigmoidProduct", {a, slope(generator), slope(generator), b}, {}});
    }
    std::uniform_real_distribution<double> x_of(-8, 8);
    std::size_t compared = 0;
    for (const Case& c : cases) {
        const auto ours = fuzzy::make_term(c.type, c.parameters);
        const auto theirs = fuzzylite_term(c);
        std::vector<double> xs{fl::inf, -fl::inf};
        for (double b : c.breakpoints) xs.push_back(b);  // exactly at a breakpoint we agree too
        for (int i = 0; i < 200; ++i) xs.push_back(x_of(generator));
        for (std::size_t i = 0; i < xs.size(); ++i) {
            const double x = xs[i];
            const bool exact_breakpoint = i >= 2 && i < 2 + c.breakpoints.size();
            if (!exact_breakpoint && std::isfinite(x) && near_breakpoint(x, c.breakpoints)) continue;
            INFO(c.type << " " << fl::Op::join(c.parameters, " ") << " at x = " << fl::Op::str(x, 17));
            const double expected = theirs->membership(x);
            const double actual = ours->membership(x);
            CHECK(actual == Approx(expected).margin(1e-12).epsilon(0));
            ++compared;
        }
        CHECK(std::isnan(theirs->membership(fl::nan)) == std::isnan(ours->membership(fl::nan)));
    }
    CHECK(compared > 20000);
}

TEST_CASE("fuzzylite oracle: Function formulas", "[fuzzylite][term][function]") {
    // Written in the syntax both read: fuzzylite has no unary '-', pi or e.
    const char* formulas[] = {
        "x^2 + 3*x - 1", "2^x^0.5", "~x^2", "x % 0.7", "sin(x) / x", "atan2(x, 2) * cos(x)",
        "exp(~x^2 / 2)", "fabs(x - 1) + abs(1 - x)", "max(min(x, 1), 0.25)", "pow(x, 3) - fmod(x, 2)",
        "log(x) + log10(x) + log1p(x) + sqrt(x)", "round(x) + floor(x) + ceil(x)",
        "tanh(x) + sinh(x) / cosh(x) + tan(x)", "asin(x / 10) + acos(x / 10) + atan(x)",
        "asinh(x) + acosh(x + 9) + atanh(x / 10)", "eq(x, 1) + neq(x, 1) + gt(x, 1) + ge(x, 1) + lt(x, 1) + le(x, 1)",
        "(x + 1) * (x - 1) / (x * x + 1)", "x - 1 - 2 - 3", "x / 2 / 4", "2 * x ^ 3 ^ 0.5",
    };
    std::mt19937_64 generator(7);
    std::uniform_real_distribution<double> x_of(-9, 9);
    for (const char* formula : formulas) {
        fl::Function theirs("f", formula);
        theirs.load();
        fuzzy::TermContext context;
        context.formula = formula;
        const auto term = fuzzy::make_term("Function", {}, 1.0, context);
        const auto& ours = dynamic_cast<const fuzzy::FunctionTerm&>(*term);
        // Our canonical text must mean the same to fuzzylite.
        fl::Function canonical("g", ours.canonical_formula({}));
        canonical.load();
        for (int i = 0; i < 300; ++i) {
            const double x = i < 3 ? std::vector<double>{0.0, 1.0, 0.5}[i] : x_of(generator);
            theirs.variables["x"] = x;
            canonical.variables["x"] = x;
            const double expected = theirs.evaluate(&theirs.variables);
            INFO(formula << " at x = " << fl::Op::str(x, 17));
            const double actual = ours.evaluate(x, {});
            if (std::isnan(expected)) {
                CHECK(std::isnan(actual));
                CHECK(std::isnan(canonical.evaluate(&canonical.variables)));
            } else {
                CHECK(actual == Approx(expected).margin(1e-12).epsilon(1e-15));
                CHECK(canonical.evaluate(&canonical.variables) == expected);
            }
        }
    }
}
