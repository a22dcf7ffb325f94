#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "fuzzy/defuzzifier.hpp"
#include "fuzzy/defuzzifier/weighted.hpp"
#include "fuzzy/term.hpp"

using fuzzy::ActivatedTerm;
using fuzzy::FuzzyOutput;
using fuzzy::TNorm;
using fuzzy::SNorm;

namespace {
// High resolution so that the sampling error is far below the assertion margins.
constexpr int kResolution = 100000;

double defuzzify(const char* type, const std::vector<ActivatedTerm>& terms, double lo, double hi,
                 SNorm aggregation = SNorm::maximum()) {
    return fuzzy::make_defuzzifier(type, kResolution)->defuzzify(FuzzyOutput{terms, aggregation}, lo, hi);
}
std::shared_ptr<const fuzzy::Term> term(const char* type, std::vector<double> p) {
    return fuzzy::make_term(type, p);
}
}  // namespace

TEST_CASE("Centroid of a triangle is (a + b + c) / 3", "[defuzzifier][centroid]") {
    const auto t = term("Triangle", {1, 2, 6});
    const std::vector<ActivatedTerm> terms{{t.get(), 1.0, TNorm::minimum().function()}};
    CHECK(defuzzify("Centroid", terms, 0, 10) == Approx(3.0).margin(1e-6));
    SECTION("product implication scales the set and leaves the centroid") {
        const std::vector<ActivatedTerm> scaled{{t.get(), 0.3, TNorm::algebraic_product().function()}};
        CHECK(defuzzify("Centroid", scaled, 0, 10) == Approx(3.0).margin(1e-6));
    }
}

TEST_CASE("Centroid of a clipped ramp-and-plateau set", "[defuzzifier][centroid]") {
    // The union of M and B of the track-keeping base clipped at 0.5 (see test_engine):
    // 2x on [0, 0.25], then 0.5 up to 1. Centroid = 0.2447917 / 0.4375.
    const auto m = term("Triangle", {0, 0.5, 1});
    const auto b = term("Triangle", {0.5, 1, 1});
    const auto min = TNorm::minimum().function();
    const std::vector<ActivatedTerm> terms{{m.get(), 0.5, min}, {b.get(), 0.5, min}};
    const double moment = 2.0 * std::pow(0.25, 3) / 3.0 + 0.25 * (1.0 - 0.0625);
    CHECK(defuzzify("Centroid", terms, 0, 1) == Approx(moment / 0.4375).margin(1e-6));
}

TEST_CASE("Bisector splits the area in halves", "[defuzzifier][bisector]") {
    // Right triangle rising on [0, 2]: area to x is x^2/4 of 1, so half at sqrt(2).
    const auto t = term("Triangle", {0, 2, 2});
    const std::vector<ActivatedTerm> terms{{t.get(), 1.0, TNorm::minimum().function()}};
    CHECK(defuzzify("Bisector", terms, 0, 2) == Approx(std::sqrt(2.0)).margin(1e-4));
    const auto symmetric = term("Triangle", {1, 2, 3});
    const std::vector<ActivatedTerm> sym{{symmetric.get(), 1.0, TNorm::minimum().function()}};
    CHECK(defuzzify("Bisector", sym, 0, 4) == Approx(2.0).margin(1e-4));
}

TEST_CASE("Of-maximum defuzzifiers find the plateau", "[defuzzifier][maximum]") {
    // Trapezoid clipped at 0.5: plateau of the clipped set is [0.5, 3.5].
    const auto t = term("Trapezoid", {0, 1, 3, 4});
    const std::vector<ActivatedTerm> clipped{{t.get(), 0.5, TNorm::minimum().function()}};
    const double dx = 4.0 / kResolution;
    CHECK(defuzzify("SmallestOfMaximum", clipped, 0, 4) == Approx(0.5).margin(dx));
    CHECK(defuzzify("LargestOfMaximum", clipped, 0, 4) == Approx(3.5).margin(dx));
    CHECK(defuzzify("MeanOfMaximum", clipped, 0, 4) == Approx(2.0).margin(dx));
    // Unclipped: the plateau is [1, 3].
    const std::vector<ActivatedTerm> full{{t.get(), 1.0, TNorm::minimum().function()}};
    CHECK(defuzzify("SmallestOfMaximum", full, 0, 4) == Approx(1.0).margin(dx));
    CHECK(defuzzify("LargestOfMaximum", full, 0, 4) == Approx(3.0).margin(dx));
}

TEST_CASE("An empty set defuzzifies to NaN (the engine then uses the default)", "[defuzzifier]") {
    const std::vector<ActivatedTerm> none;
    for (const char* type : {"Centroid", "Bisector", "MeanOfMaximum", "SmallestOfMaximum", "LargestOfMaximum"}) {
        CHECK(std::isnan(defuzzify(type, none, 0, 1)));
    }
}

TEST_CASE("Weighted defuzzifiers", "[defuzzifier][weighted]") {
    const fuzzy::WeightedAverage average;
    const fuzzy::WeightedSum sum;
    // Two rules: w = 0.25 with z = 10, w = 0.75 with z = -2.
    const double weighted = 0.25 * 10 + 0.75 * -2;
    CHECK(average.combine(weighted, 1.0) == Approx(1.0));
    CHECK(average.combine(0.5 * weighted, 0.5) == Approx(1.0));
    CHECK(sum.combine(weighted, 1.0) == Approx(1.0));
    CHECK(std::isnan(average.combine(0.0, 0.0)));
    CHECK_THROWS_WITH(fuzzy::make_defuzzifier("Centroyd", 100),
                      Catch::Matchers::Contains("unknown defuzzifier 'Centroyd' (known: Centroid"));
    CHECK_THROWS_WITH(fuzzy::make_defuzzifier("Centroid", -1), Catch::Matchers::Contains("resolution"));
}
