#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "fuzzy/error.hpp"
#include "fuzzy/term.hpp"

using fuzzy::make_term;
using Catch::Matchers::Contains;

namespace {
double mu(const char* type, std::vector<double> p, double x, double height = 1.0) {
    return make_term(type, p, height)->membership(x);
}
const double inf = std::numeric_limits<double>::infinity();
}  // namespace

TEST_CASE("Triangle against hand-computed values", "[term][triangle]") {
    CHECK(mu("Triangle", {0, 1, 3}, -0.1) == 0.0);
    CHECK(mu("Triangle", {0, 1, 3}, 0.0) == 0.0);
    CHECK(mu("Triangle", {0, 1, 3}, 0.25) == Approx(0.25));
    CHECK(mu("Triangle", {0, 1, 3}, 1.0) == 1.0);
    CHECK(mu("Triangle", {0, 1, 3}, 2.0) == Approx(0.5));
    CHECK(mu("Triangle", {0, 1, 3}, 3.0) == 0.0);
    CHECK(mu("Triangle", {0, 1, 3}, inf) == 0.0);
    CHECK(mu("Triangle", {0, 1, 3}, 2.0, 0.5) == Approx(0.25));
    SECTION("degenerate shoulders: a == b and b == c are full at the vertex") {
        CHECK(mu("Triangle", {0, 0, 0.5}, 0.0) == 1.0);
        CHECK(mu("Triangle", {0, 0, 0.5}, 0.25) == Approx(0.5));
        CHECK(mu("Triangle", {0.5, 1, 1}, 1.0) == 1.0);
        CHECK(mu("Triangle", {0.5, 1, 1}, 1.0000001) == 0.0);
    }
}

TEST_CASE("Trapezoid against hand-computed values", "[term][trapezoid]") {
    CHECK(mu("Trapezoid", {0, 1, 2, 4}, 0.5) == Approx(0.5));
    CHECK(mu("Trapezoid", {0, 1, 2, 4}, 1.0) == 1.0);
    CHECK(mu("Trapezoid", {0, 1, 2, 4}, 1.5) == 1.0);
    CHECK(mu("Trapezoid", {0, 1, 2, 4}, 2.0) == 1.0);
    CHECK(mu("Trapezoid", {0, 1, 2, 4}, 3.0) == Approx(0.5));
    CHECK(mu("Trapezoid", {0, 1, 2, 4}, 4.0) == 0.0);
    CHECK(mu("Trapezoid", {0, 1, 2, 4}, -inf) == 0.0);
    CHECK(mu("Trapezoid", {0, 0, 2, 2}, 0.0) == 1.0);  // rectangle-like shoulders
    CHECK(mu("Trapezoid", {0, 0, 2, 2}, 2.0) == 1.0);
}

TEST_CASE("Rectangle and Ramp", "[term][rectangle][ramp]") {
    CHECK(mu("Rectangle", {1, 2}, 0.999) == 0.0);
    CHECK(mu("Rectangle", {1, 2}, 1.0) == 1.0);
    CHECK(mu("Rectangle", {1, 2}, 2.0) == 1.0);
    CHECK(mu("Rectangle", {1, 2}, 2.001) == 0.0);
    // rising ramp
    CHECK(mu("Ramp", {2.5, 5}, 2.5) == 0.0);
    CHECK(mu("Ramp", {2.5, 5}, 3.75) == Approx(0.5));
    CHECK(mu("Ramp", {2.5, 5}, 5.0) == 1.0);
    CHECK(mu("Ramp", {2.5, 5}, 50.0) == 1.0);
    CHECK(mu("Ramp", {2.5, 5}, inf) == 1.0);
    // falling ramp
    CHECK(mu("Ramp", {2.5, 0}, -1.0) == 1.0);
    CHECK(mu("Ramp", {2.5, 0}, 0.625) == Approx(0.75));
    CHECK(mu("Ramp", {2.5, 0}, 2.5) == 0.0);
}

TEST_CASE("Smooth terms", "[term][gaussian][bell][sigmoid]") {
    CHECK(mu("Gaussian", {1, 2}, 1.0) == 1.0);
    CHECK(mu("Gaussian", {1, 2}, 3.0) == Approx(std::exp(-0.5)));
    CHECK(mu("Gaussian", {1, 2}, inf) == 0.0);
    // GaussianProduct: 1 between the means, a Gaussian flank outside each.
    CHECK(mu("GaussianProduct", {0, 1, 2, 0.5}, 1.0) == 1.0);
    CHECK(mu("GaussianProduct", {0, 1, 2, 0.5}, -1.0) == Approx(std::exp(-0.5)));
    CHECK(mu("GaussianProduct", {0, 1, 2, 0.5}, 2.5) == Approx(std::exp(-0.5)));
    CHECK(mu("Bell", {0, 2, 3}, 0.0) == 1.0);
    CHECK(mu("Bell", {0, 2, 3}, 2.0) == Approx(0.5));   // 1 / (1 + 1)
    CHECK(mu("Bell", {0, 2, 1}, 4.0) == Approx(0.2));   // 1 / (1 + 2^2)
    CHECK(mu("Sigmoid", {1, 4}, 1.0) == Approx(0.5));
    CHECK(mu("Sigmoid", {1, 4}, 1.5) == Approx(1.0 / (1.0 + std::exp(-2.0))));
    CHECK(mu("Sigmoid", {1, -4}, 1.5) == Approx(1.0 / (1.0 + std::exp(2.0))));
    CHECK(mu("Sigmoid", {1, 4}, inf) == 1.0);
    CHECK(mu("Sigmoid", {1, 4}, -inf) == 0.0);
}

TEST_CASE("Discrete interpolates between its points", "[term][discrete]") {
    const std::vector<double> p{0, 0, 1, 1, 3, 0.5};
    CHECK(mu("Discrete", p, -5.0) == 0.0);
    CHECK(mu("Discrete", p, 0.5) == Approx(0.5));
    CHECK(mu("Discrete", p, 1.0) == 1.0);
    CHECK(mu("Discrete", p, 2.0) == Approx(0.75));
    CHECK(mu("Discrete", p, 3.0) == 0.5);
    CHECK(mu("Discrete", p, 9.0) == 0.5);
}

TEST_CASE("Sugeno consequents", "[term][constant][linear]") {
    const auto constant = make_term("Constant", std::vector<double>{-22.5});
    CHECK(constant->is_sugeno());
    CHECK(constant->value(std::vector<double>{1, 2}) == -22.5);
    const auto linear = make_term("Linear", std::vector<double>{2, -1, 0.5}, 1.0, 2);
    CHECK(linear->value(std::vector<double>{3, 4}) == Approx(2 * 3 - 4 + 0.5));
    CHECK_THROWS_WITH(make_term("Linear", std::vector<double>{1, 2}, 1.0, 2),
                      Contains("Linear expects 3 parameters"));
}

TEST_CASE("Terms reject bad parameters with a message", "[term][error]") {
    CHECK_THROWS_WITH(make_term("Triangle", std::vector<double>{0, 2, 1}),
                      Contains("Triangle vertices must be ordered a <= b <= c"));
    CHECK_THROWS_WITH(make_term("Triangle", std::vector<double>{1, 1, 1}), Contains("zero width"));
    CHECK_THROWS_WITH(make_term("Triangle", std::vector<double>{0, 1}),
                      Contains("Triangle expects 3 parameters (a b c), got 2"));
    CHECK_THROWS_WITH(make_term("Trapezoid", std::vector<double>{0, 2, 1, 3}), Contains("ordered"));
    CHECK_THROWS_WITH(make_term("Ramp", std::vector<double>{1, 1}), Contains("zero width"));
    CHECK_THROWS_WITH(make_term("Rectangle", std::vector<double>{2, 1}), Contains("start < end"));
    CHECK_THROWS_WITH(make_term("Gaussian", std::vector<double>{0, 0}), Contains("> 0"));
    CHECK_THROWS_WITH(make_term("Bell", std::vector<double>{0, -1, 2}), Contains("> 0"));
    CHECK_THROWS_WITH(make_term("Discrete", std::vector<double>{0, 0, 0, 1}),
                      Contains("strictly increasing"));
    CHECK_THROWS_WITH(make_term("Discrete", std::vector<double>{0, 0, 1}), Contains("even number"));
    CHECK_THROWS_WITH(make_term("Triangel", std::vector<double>{0, 1, 2}),
                      Contains("unknown term type 'Triangel' (known: Triangle, Trapezoid"));
    CHECK_THROWS_WITH(make_term("Triangle", std::vector<double>{0, 1, 2}, 1.5), Contains("height"));
}
