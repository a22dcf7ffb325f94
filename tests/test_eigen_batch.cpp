// The optional Eigen adapter (fuzzy/eigen.hpp): any storage order and blocks give the same
// rows as evaluating one row at a time.

#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include <Eigen/Core>

#include "fuzzy/eigen.hpp"
#include "fuzzy/error.hpp"
#include "fuzzy/io/json_loader.hpp"

namespace {

const std::string kRules = FUZZY_RULES_DIR;

}  // namespace

TEST_CASE("Eigen batch: column-major, row-major and blocks equal row-by-row evaluation", "[engine][batch][eigen]") {
    const fuzzy::Engine engine = fuzzy::load_engine(kRules + "/collision_avoidance_paper.json");
    const Eigen::Index rows = 97;
    // Columns d_obs, v_rel, theta, phi spread over (and a little beyond) their ranges.
    Eigen::MatrixXd inputs(rows, 4);  // Eigen's default: column-major
    for (Eigen::Index r = 0; r < rows; ++r) {
        const double t = static_cast<double>(r) / static_cast<double>(rows - 1);
        inputs(r, 0) = 3.2 * t;
        inputs(r, 1) = 0.5 * (1.0 - t);
        inputs(r, 2) = -200.0 + 400.0 * t;
        inputs(r, 3) = 180.0 - 360.0 * t * t;
    }
    std::vector<double> expected;
    for (Eigen::Index r = 0; r < rows; ++r) {
        const std::vector<double> row{inputs(r, 0), inputs(r, 1), inputs(r, 2), inputs(r, 3)};
        expected.push_back(engine.evaluate(row)[0]);
    }
    const auto check = [&](const fuzzy::RowMajorMatrix& outputs, Eigen::Index first) {
        REQUIRE(outputs.cols() == 1);
        for (Eigen::Index r = 0; r < outputs.rows(); ++r) {
            INFO("row " << r);
            CHECK(outputs(r, 0) == expected[static_cast<std::size_t>(first + r)]);
        }
    };
    check(fuzzy::evaluate_batch(engine, inputs), 0);
    const fuzzy::RowMajorMatrix row_major = inputs;
    check(fuzzy::evaluate_batch(engine, row_major, 2), 0);
    // A block of a wider row-major matrix has an outer stride: it must be packed first.
    fuzzy::RowMajorMatrix wide = fuzzy::RowMajorMatrix::Zero(rows, 6);
    wide.block(0, 1, rows, 4) = inputs;
    check(fuzzy::evaluate_batch(engine, wide.block(10, 1, 50, 4), 2), 10);
    CHECK(fuzzy::evaluate_batch(engine, Eigen::MatrixXd(0, 4)).rows() == 0);
    CHECK_THROWS_WITH(fuzzy::evaluate_batch(engine, Eigen::MatrixXd::Zero(3, 5)),
                      Catch::Matchers::Contains("the matrix has 5 columns, the engine 4 inputs"));
}
