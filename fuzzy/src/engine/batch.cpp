#include <algorithm>
#include <cstdint>
#include <thread>
#include <vector>

#include "engine/batch_simd.hpp"
#include "engine/batch_simd_mamdani.hpp"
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
    // A sole Sugeno grid (engine/batch_simd.hpp) and a piecewise-linear Mamdani engine
    // (engine/batch_simd_mamdani.hpp) run several rows per vector; the rows they leave (NaN
    // inputs, the tail shorter than a vector, ...) take evaluate() below.
    const detail::SimdSugenoGrid* simd_grid = plan_->simd_grid.get();
    const detail::SimdMamdani* simd_mamdani = plan_->simd_mamdani.get();
    const auto run = [&](std::size_t chunk) {
        Workspace workspace = make_workspace();
        const std::size_t begin = rows * chunk / chunks;
        const std::size_t end = rows * (chunk + 1) / chunks;
        std::size_t r = begin;
        if (simd_grid != nullptr || simd_mamdani != nullptr) {
            std::vector<std::uint8_t> flagged_rows(end - begin, 0);
            const double* first_input = inputs.data() + begin * input_width;
            double* first_output = outputs.data() + begin * output_width;
            const detail::SimdRowsDone done =
                simd_grid != nullptr
                    ? detail::simd_sugeno_grid_rows(*simd_grid, first_input, first_output, end - begin,
                                                    flagged_rows.data())
                    : detail::simd_mamdani_rows(*simd_mamdani, first_input, first_output, end - begin,
                                                flagged_rows.data());
            for (std::size_t k = 0; done.flagged > 0 && k < done.rows; ++k) {
                if (flagged_rows[k] != 0) {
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

std::string Engine::batch_path() const {
    if (plan_->simd_grid) return "vector, Sugeno grid";
    if (plan_->simd_mamdani) return "vector, piecewise-linear Mamdani";
    return "row by row";
}

}  // namespace fuzzy
