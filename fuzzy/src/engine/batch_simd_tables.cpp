#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

#include "engine/batch_simd.hpp"

namespace fuzzy::detail {
namespace {

// SimdSugenoGrid::cubes of a 4-level grid (the caller checked the conditions).
void add_cubes(const Engine::Plan& plan, SimdSugenoGrid& grid) {
    const Engine::Plan::Grid& g = *plan.blocks[0].grid;
    std::array<std::size_t, 4> terms{}, strides{};
    std::size_t cells = 1;
    for (std::size_t k = 0; k < 4; ++k) {
        const Engine::Plan::Input& input = plan.inputs[g.variables[k]];
        terms[k] = input.term_end - input.term_begin;
        strides[k] = g.strides[k];
        cells *= terms[k];
    }
    if (cells == 0 || 2 * cells != g.cell_sums.size() || cells > 4096) return;  // 4096 cubes: 512 KiB
    for (const double sum : g.cell_sums) {
        if (!std::isfinite(sum)) return;
    }
    grid.cubes.assign(g.cell_sums.size() / 2, SimdSugenoGrid::Cube{});
    std::array<std::size_t, 4> t{};
    for (t[0] = 0; t[0] < terms[0]; ++t[0]) {
        for (t[1] = 0; t[1] < terms[1]; ++t[1]) {
            for (t[2] = 0; t[2] < terms[2]; ++t[2]) {
                for (t[3] = 0; t[3] < terms[3]; ++t[3]) {
                    std::size_t base = 0;
                    for (std::size_t k = 0; k < 4; ++k) base += t[k] * strides[k];
                    for (std::size_t v = 0; v < 16; ++v) {
                        std::size_t cell = 0;
                        bool inside = true;
                        for (std::size_t k = 0; k < 4; ++k) {
                            const std::size_t term = t[k] + ((v >> (3 - k)) & 1U);
                            inside = inside && term < terms[k];
                            cell += term * strides[k];
                        }
                        grid.cubes[base].corner[v] = inside ? g.cell_sums[2 * cell] : 0.0;
                    }
                }
            }
        }
    }
}

}  // namespace

std::shared_ptr<const SimdSugenoGrid> make_simd_sugeno_grid(const Engine::Plan& plan) {
    if (!plan.sole_sugeno_grid || plan.stateful || plan.blocks.size() != 1 || plan.outputs.size() != 1) return nullptr;
    const Engine::Plan::Block& block = plan.blocks[0];
    const Engine::Plan::Output& output = plan.outputs[0];
    if (!block.grid || block.grid->conjunction != Engine::Plan::GridConjunction::minimum ||
        block.grid->sugeno_output != 0 || block.grid->variables.empty() || block.grid->variables.size() > 6 ||
        output.combine != Engine::Plan::WeightedCombine::average || output.lock_range || output.lock_previous) {
        return nullptr;
    }
    const CompiledFuzzification& compiled = plan.fuzzification;
    if (compiled.paired_inputs.size() != plan.inputs.size()) return nullptr;
    SimdSugenoGrid grid;
    const std::vector<double>& sums = block.grid->cell_sums;
    grid.cell_sums = sums;
    grid.default_value = output.default_value;
    // The same weight in every cell (bitwise: the products must be the scalar path's).
    grid.weight = sums.size() > 1 ? sums[1] : 0.0;
    grid.uniform_weight = true;
    for (std::size_t k = 1; k < sums.size(); k += 2) {
        grid.uniform_weight =
            grid.uniform_weight && std::bit_cast<std::uint64_t>(sums[k]) == std::bit_cast<std::uint64_t>(grid.weight);
    }
    // The grid level of each input and its stride in doubles of cell_sums (0: not in the grid).
    std::vector<std::int64_t> stride_of(plan.inputs.size(), 0);
    for (std::size_t k = 0; k < block.grid->variables.size(); ++k) {
        grid.grid_inputs.push_back(block.grid->variables[k]);
        stride_of[block.grid->variables[k]] = block.grid->sum_strides[k];
    }
    bool neighbours = true;  // on every grid input, term[1] = term[0] + 1 where both are nonzero
    const bool built = build_simd_paired_inputs(
        compiled, grid.paired, [&](std::size_t i, const CompiledFuzzification::PairedPiece* piece) {
            if (piece == nullptr) {  // padding
                grid.offset0.push_back(0);
                grid.offset1.push_back(0);
                grid.cube_offset.push_back(0);
                return;
            }
            grid.offset0.push_back(static_cast<std::int64_t>(piece->term[0]) * stride_of[i]);
            grid.offset1.push_back(static_cast<std::int64_t>(piece->term[1]) * stride_of[i]);
            // stride_of counts doubles of cell_sums (2 per cell); a cube is 16 doubles.
            grid.cube_offset.push_back(static_cast<std::int64_t>(piece->term[0]) * stride_of[i] * 8);
            neighbours = neighbours && (piece->count < 2 || piece->term[1] == piece->term[0] + 1);
        });
    if (!built) return nullptr;
    if (neighbours && grid.uniform_weight && grid.grid_inputs.size() == 4) add_cubes(plan, grid);
    return std::make_shared<const SimdSugenoGrid>(std::move(grid));
}

}  // namespace fuzzy::detail
