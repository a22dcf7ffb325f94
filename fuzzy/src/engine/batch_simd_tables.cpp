#include <cstring>
#include <limits>

#include "engine/batch_simd.hpp"

namespace fuzzy::detail {

std::optional<SimdSugenoGrid> make_simd_sugeno_grid(const Engine::Plan& plan) {
    if (!plan.sole_sugeno_grid || plan.stateful || plan.blocks.size() != 1 || plan.outputs.size() != 1) return std::nullopt;
    const Engine::Plan::Block& block = plan.blocks[0];
    const Engine::Plan::Output& output = plan.outputs[0];
    if (!block.grid || block.grid->conjunction != Engine::Plan::GridConjunction::minimum ||
        block.grid->sugeno_output != 0 || block.grid->variables.empty() || block.grid->variables.size() > 6 ||
        output.combine != Engine::Plan::WeightedCombine::average || output.lock_range || output.lock_previous) {
        return std::nullopt;
    }
    const CompiledFuzzification& compiled = plan.fuzzification;
    if (compiled.paired_inputs.size() != plan.inputs.size()) return std::nullopt;
    SimdSugenoGrid grid;
    grid.input_count = plan.inputs.size();
    const std::vector<double>& sums = block.grid->cell_sums;
    grid.cell_sums = sums.data();
    grid.default_value = output.default_value;
    // The same weight in every cell (bitwise: the products must be the scalar path's).
    grid.weight = sums.size() > 1 ? sums[1] : 0.0;
    grid.uniform_weight = true;
    for (std::size_t k = 1; k < sums.size(); k += 2) {
        grid.uniform_weight = grid.uniform_weight && std::memcmp(&sums[k], &grid.weight, sizeof(double)) == 0;
    }
    // The grid level of each input and its stride in doubles of cell_sums (0: not in the grid).
    std::vector<std::int64_t> stride_of(plan.inputs.size(), 0);
    for (std::size_t k = 0; k < block.grid->variables.size(); ++k) {
        grid.grid_inputs.push_back(block.grid->variables[k]);
        stride_of[block.grid->variables[k]] = block.grid->sum_strides[k];
    }
    for (std::size_t i = 0; i < compiled.paired_inputs.size(); ++i) {
        const CompiledFuzzification::PairedInput& p = compiled.paired_inputs[i];
        const CompiledFuzzification::Input& input = compiled.inputs[i];
        const std::size_t breakpoints = input.breakpoint_end - input.breakpoint_begin;
        if (breakpoints > SimdSugenoGrid::kMaxBreakpoints) return std::nullopt;
        const std::size_t piece_count = 2 * breakpoints + 1;
        grid.inputs.push_back(SimdSugenoGrid::Input{
            p.clamp_min, p.clamp_max, p.range_min, p.range_max, static_cast<std::uint32_t>(grid.breakpoints.size()),
            static_cast<std::uint32_t>(breakpoints), static_cast<std::uint32_t>(grid.left.size()),
            static_cast<std::uint32_t>(piece_count)});
        for (std::size_t j = 0; j < breakpoints; ++j) {
            const double b = compiled.breakpoints[input.breakpoint_begin + j];
            // Counting needs them strictly increasing (compile() sorts and dedups them).
            if (j > 0 && !(grid.breakpoints.back() < b)) return std::nullopt;
            grid.breakpoints.push_back(b);
        }
        for (std::size_t q = p.piece_begin; q < p.piece_begin + piece_count; ++q) {
            const CompiledFuzzification::PairedPiece& piece = compiled.paired_pieces[q];
            // A piece with no nonzero term: degrees exactly +0 (0 + 0 * finite + 0 * finite).
            const bool none = piece.count == 0;
            grid.left.push_back(none ? 0.0 : piece.left);
            grid.right.push_back(none ? 0.0 : piece.right);
            grid.a0.push_back(none ? 0.0 : piece.a[0]);
            grid.a1.push_back(none ? 0.0 : piece.a[1]);
            grid.b0.push_back(none ? 0.0 : piece.b[0]);
            grid.b1.push_back(none ? 0.0 : piece.b[1]);
            grid.c0.push_back(none ? 0.0 : piece.c[0]);
            grid.c1.push_back(none ? 0.0 : piece.c[1]);
            grid.offset0.push_back(static_cast<std::int64_t>(piece.term[0]) * stride_of[i]);
            grid.offset1.push_back(static_cast<std::int64_t>(piece.term[1]) * stride_of[i]);
        }
        // Zero padding to the next multiple of the table size (never indexed).
        while (grid.left.size() % SimdSugenoGrid::kPieceTable != 0) {
            for (std::vector<double>* field :
                 {&grid.left, &grid.right, &grid.a0, &grid.a1, &grid.b0, &grid.b1, &grid.c0, &grid.c1}) {
                field->push_back(0.0);
            }
            grid.offset0.push_back(0);
            grid.offset1.push_back(0);
        }
    }
    return grid;
}

}  // namespace fuzzy::detail
