#include "engine/simd_paired_inputs.hpp"

namespace fuzzy::detail {

bool build_simd_paired_inputs(
    const CompiledFuzzification& compiled, SimdPairedInputs& out,
    const std::function<void(std::size_t, const CompiledFuzzification::PairedPiece*)>& per_piece) {
    if (compiled.paired_inputs.size() != compiled.inputs.size()) return false;
    out.input_count = compiled.paired_inputs.size();
    for (std::size_t i = 0; i < compiled.paired_inputs.size(); ++i) {
        const CompiledFuzzification::PairedInput& p = compiled.paired_inputs[i];
        const CompiledFuzzification::Input& input = compiled.inputs[i];
        const std::size_t breakpoints = input.breakpoint_end - input.breakpoint_begin;
        if (breakpoints > SimdPairedInputs::kMaxBreakpoints) return false;
        const std::size_t piece_count = 2 * breakpoints + 1;
        out.inputs.push_back(SimdPairedInputs::Input{
            p.clamp_min, p.clamp_max, p.range_min, p.range_max, static_cast<std::uint32_t>(out.breakpoints.size()),
            static_cast<std::uint32_t>(breakpoints), static_cast<std::uint32_t>(out.left.size()),
            static_cast<std::uint32_t>(piece_count)});
        for (std::size_t j = 0; j < breakpoints; ++j) {
            const double b = compiled.breakpoints[input.breakpoint_begin + j];
            // Counting needs them strictly increasing (compile() sorts and dedups them).
            if (j > 0 && !(out.breakpoints.back() < b)) return false;
            out.breakpoints.push_back(b);
        }
        for (std::size_t q = p.piece_begin; q < p.piece_begin + piece_count; ++q) {
            const CompiledFuzzification::PairedPiece& piece = compiled.paired_pieces[q];
            // A piece with no nonzero term: degrees exactly +0 (0 + 0 * finite + 0 * finite).
            const bool none = piece.count == 0;
            out.left.push_back(none ? 0.0 : piece.left);
            out.right.push_back(none ? 0.0 : piece.right);
            out.a0.push_back(none ? 0.0 : piece.a[0]);
            out.a1.push_back(none ? 0.0 : piece.a[1]);
            out.b0.push_back(none ? 0.0 : piece.b[0]);
            out.b1.push_back(none ? 0.0 : piece.b[1]);
            out.c0.push_back(none ? 0.0 : piece.c[0]);
            out.c1.push_back(none ? 0.0 : piece.c[1]);
            // With one term, the second entry is a degree-0 copy of the first (fuzzify()).
            out.term0.push_back(piece.count >= 1 ? static_cast<double>(piece.term[0]) : -1.0);
            out.term1.push_back(piece.count >= 2 ? static_cast<double>(piece.term[1]) : -1.0);
            if (per_piece) per_piece(i, &piece);
        }
        // Zero padding to the next multiple of the table size (never indexed).
        while (out.left.size() % SimdPairedInputs::kPieceTable != 0) {
            for (std::vector<double>* field :
                 {&out.left, &out.right, &out.a0, &out.a1, &out.b0, &out.b1, &out.c0, &out.c1}) {
                field->push_back(0.0);
            }
            out.term0.push_back(-1.0);
            out.term1.push_back(-1.0);
            if (per_piece) per_piece(i, nullptr);
        }
    }
    return true;
}

}  // namespace fuzzy::detail
