#pragma once

// Optional Eigen adapter for batch evaluation. The library itself does not use Eigen, and
// nothing else includes this header: include it only in code that already depends on Eigen 3.

#include <span>
#include <string>

#include <Eigen/Core>

#include "fuzzy/engine.hpp"
#include "fuzzy/error.hpp"

namespace fuzzy {

/// A dense row-major matrix of doubles: the layout `Engine::evaluate_batch` reads and writes.
using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// Evaluates every row of `inputs` (one column per input variable, in declaration order) and
/// returns one row per input row with one column per output variable. A row-major
/// contiguous matrix is read in place; any other expression (Eigen's default column-major
/// storage, a block, a product) is first evaluated into a row-major copy by `Eigen::Ref`.
/// `threads` as for `Engine::evaluate_batch`. Throws `fuzzy::Error` when the column count is
/// not the engine's input count.
inline RowMajorMatrix evaluate_batch(const Engine& engine, const Eigen::Ref<const RowMajorMatrix>& inputs,
                                     unsigned threads = 1) {
    const auto columns = static_cast<std::size_t>(inputs.cols());
    if (columns != engine.inputs().size()) {
        throw Error(engine.source(), "",
                    "evaluate_batch: the matrix has " + std::to_string(columns) + " columns, the engine " +
                        std::to_string(engine.inputs().size()) + " inputs");
    }
    RowMajorMatrix outputs(inputs.rows(), static_cast<Eigen::Index>(engine.outputs().size()));
    // A Ref to a row-major matrix may still have an outer stride (a block of a wider matrix);
    // evaluate_batch needs the rows packed.
    if (inputs.outerStride() == inputs.cols() || inputs.rows() <= 1) {
        engine.evaluate_batch(std::span<const double>(inputs.data(), static_cast<std::size_t>(inputs.size())),
                              std::span<double>(outputs.data(), static_cast<std::size_t>(outputs.size())), threads);
    } else {
        const RowMajorMatrix packed = inputs;
        engine.evaluate_batch(std::span<const double>(packed.data(), static_cast<std::size_t>(packed.size())),
                              std::span<double>(outputs.data(), static_cast<std::size_t>(outputs.size())), threads);
    }
    return outputs;
}

}  // namespace fuzzy
