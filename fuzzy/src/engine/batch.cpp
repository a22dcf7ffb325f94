#include <algorithm>
#include <cstdint>
#include <thread>
#include <vector>

#include "engine/batch_simd.hpp"
#include "engine/plan.hpp"
#include "fuzzy/engine.hpp"
#include "fuzzy/error.hpp"

namespace fuzzy {

void Engine::evaluate_batch(std::span<const double> inputs, std::span<double> outputs,
                            unsigned threads) const {
    const std::size_t input_width = this->inputs().size();
    const std::size_t output_width = this->outputs().size();
    const std::size_t rows = inputs.size() / input_width;
    if (inputs.size() % input_width != 0 || outputs.size() != rows * output_width) {
        throw Error(source(), "", "evaluate_batch: " + std::to_string(inputs.size()) + " inputs and " +
                                      std::to_string(outputs.size()) + " outputs are not whole rows of " +
                                      std::to_string(input_width) + " inputs and " +
                                      std::to_string(output_width) + " outputs");
    }
    if (threads == 0) threads = std::max(1U, std::thread::hardware_concurrency());
    // Lock-previous outputs, and Function consequents reading an output's previous value,
    // carry state from row to row: one workspace, in row order.
    if (plan_->stateful) threads = 1;
    const std::size_t chunks = std::clamp<std::size_t>(threads, 1, std::max<std::size_t>(rows, 1));
    // A sole Sugeno grid runs several rows per vector (engine/batch_simd.hpp); the rows it
    // leaves (NaN inputs, the tail shorter than a vector) take evaluate() below.
    const detail::SimdSugenoGrid* simd = plan_->simd_grid.get();
    const auto run = [&](std::size_t chunk) {
        Workspace workspace = make_workspace();
        const std::size_t begin = rows * chunk / chunks;
        const std::size_t end = rows * (chunk + 1) / chunks;
        std::size_t r = begin;
        if (simd) {
            std::vector<std::uint8_t> nan_rows(end - begin, 0);
            const detail::SimdRowsDone done = detail::simd_sugeno_grid_rows(
                *simd, inputs.data() + begin * input_width, outputs.data() + begin, end - begin, nan_rows.data());
            for (std::size_t k = 0; done.flagged > 0 && k < done.rows; ++k) {
                if (nan_rows[k] != 0) {
                    evaluate(inputs.subspan((begin + k) * input_width, input_width),
                             outputs.subspan((begin + k) * output_width, output_width), workspace);
                }
            }
            r = begin + done.rows;
        }
        for (; r < end; ++r) {
            evaluate(inputs.subspan(r * input_width, input_width),
                     outputs.subspan(r * output_width, output_width), workspace);
        }
    };
    if (chunks == 1) {
        run(0);
        return;
    }
    std::vector<std::jthread> workers;
    workers.reserve(chunks - 1);
    for (std::size_t chunk = 1; chunk < chunks; ++chunk) workers.emplace_back(run, chunk);
    run(0);
}

}  // namespace fuzzy
