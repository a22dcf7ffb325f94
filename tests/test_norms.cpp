#include <catch2/catch.hpp>

#include <vector>

#include "fuzzy/error.hpp"
#include "fuzzy/norm.hpp"

// Each norm at hand-computed points, and the axioms every one must meet (they are what the
// grid path and the Mamdani merge rely on: T(x, 1) = x, T(x, 0) = 0, S(x, 0) = x,
// monotonicity, commutativity).

namespace {
double t(const char* name, double a, double b) { return fuzzy::find_tnorm(name)(a, b); }
double s(const char* name, double a, double b) { return fuzzy::find_snorm(name)(a, b); }
}  // namespace

TEST_CASE("T-norms at hand-computed points", "[norm][tnorm]") {
    CHECK(t("Minimum", 0.3, 0.6) == 0.3);
    CHECK(t("AlgebraicProduct", 0.3, 0.6) == Approx(0.18));
    CHECK(t("BoundedDifference", 0.3, 0.6) == 0.0);
    CHECK(t("BoundedDifference", 0.7, 0.6) == Approx(0.3));
    CHECK(t("DrasticProduct", 0.3, 0.6) == 0.0);
    CHECK(t("DrasticProduct", 1.0, 0.6) == 0.6);
    CHECK(t("EinsteinProduct", 0.5, 0.5) == Approx(0.25 / 1.25));
    CHECK(t("HamacherProduct", 0.5, 0.5) == Approx(0.25 / 0.75));
    CHECK(t("HamacherProduct", 0.0, 0.0) == 0.0);
    CHECK(t("NilpotentMinimum", 0.3, 0.6) == 0.0);
    CHECK(t("NilpotentMinimum", 0.5, 0.6) == 0.5);
}

TEST_CASE("S-norms at hand-computed points", "[norm][snorm]") {
    CHECK(s("Maximum", 0.3, 0.6) == 0.6);
    CHECK(s("AlgebraicSum", 0.3, 0.6) == Approx(0.72));
    CHECK(s("BoundedSum", 0.3, 0.6) == Approx(0.9));
    CHECK(s("BoundedSum", 0.7, 0.6) == 1.0);
    CHECK(s("DrasticSum", 0.3, 0.6) == 1.0);
    CHECK(s("DrasticSum", 0.0, 0.6) == 0.6);
    CHECK(s("EinsteinSum", 0.5, 0.5) == Approx(1.0 / 1.25));
    CHECK(s("HamacherSum", 0.5, 0.5) == Approx(0.5 / 0.75));
    CHECK(s("HamacherSum", 1.0, 1.0) == 1.0);
    CHECK(s("NilpotentMaximum", 0.5, 0.6) == 1.0);
    CHECK(s("NilpotentMaximum", 0.3, 0.6) == 0.6);
    CHECK(s("NormalizedSum", 0.3, 0.6) == Approx(0.9));
    CHECK(s("UnboundedSum", 0.7, 0.6) == Approx(1.3));
}

TEST_CASE("Every norm meets the boundary, symmetry and monotonicity axioms", "[norm]") {
    const std::vector<double> grid{0.0, 0.1, 0.25, 0.5, 0.75, 0.9, 1.0};
    for (std::string_view name : fuzzy::tnorm_names()) {
        const fuzzy::TNorm norm = fuzzy::find_tnorm(name);
        INFO(std::string(name));
        for (double a : grid) {
            CHECK(norm(a, 1.0) == Approx(a));
            CHECK(norm(a, 0.0) == 0.0);
            for (double b : grid) {
                CHECK(norm(a, b) == Approx(norm(b, a)));
                CHECK(norm(a, b) <= norm(a, std::min(1.0, b + 0.1)) + 1e-12);
            }
        }
    }
    for (std::string_view name : fuzzy::snorm_names()) {
        const fuzzy::SNorm norm = fuzzy::find_snorm(name);
        INFO(std::string(name));
        for (double a : grid) {
            CHECK(norm(a, 0.0) == Approx(a));
            for (double b : grid) CHECK(norm(a, b) == Approx(norm(b, a)));
        }
    }
    CHECK_THROWS_WITH(fuzzy::find_tnorm("Einstein"),
                      Catch::Matchers::Contains("unknown t-norm 'Einstein' (known: Minimum, AlgebraicProduct, BoundedDifference"));
}
