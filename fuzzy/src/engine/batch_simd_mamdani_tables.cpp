#include <algorithm>
#include <cstdint>
#include <utility>

#include "engine/batch_simd_mamdani.hpp"

namespace fuzzy::detail {
namespace {

using Plan = Engine::Plan;

// The rules of every block as the vector code runs them, or false where some rule is not of
// the form it serves.
bool add_rules(const Plan& plan, SimdMamdani& engine) {
    const auto minimum = TNorm::minimum().function();
    const auto maximum = SNorm::maximum().function();
    for (const Plan::Block& block : plan.blocks) {
        if (block.general) return false;  // activation methods other than General, chained engines
        for (std::uint32_t r = block.rule_begin; r < block.rule_end; ++r) {
            const Plan::CompiledRule& rule = plan.rules[r];
            SimdMamdani::Rule compiled{static_cast<std::uint32_t>(engine.code.size()), 0,
                                       static_cast<std::uint32_t>(engine.consequents.size()), 0, rule.weight};
            std::size_t depth = 0;
            for (std::uint32_t c = rule.code_begin; c < rule.code_end; ++c) {
                const Plan::Instruction& instruction = plan.code[c];
                if (instruction.hedge_begin != instruction.hedge_end) return false;
                switch (instruction.op) {
                    case Plan::Op::load:
                        if (++depth > SimdMamdani::kMaxStack) return false;
                        engine.code.push_back({SimdMamdani::Op::load, instruction.slot});
                        break;
                    case Plan::Op::conjunction:
                        if (block.conjunction != minimum || depth < 2) return false;
                        --depth;
                        engine.code.push_back({SimdMamdani::Op::conjunction, 0});
                        break;
                    case Plan::Op::disjunction:
                        if (block.disjunction != maximum || depth < 2) return false;
                        --depth;
                        engine.code.push_back({SimdMamdani::Op::disjunction, 0});
                        break;
                    case Plan::Op::load_output: return false;
                }
            }
            if (depth != 1) return false;
            for (std::uint32_t c = rule.consequent_begin; c < rule.consequent_end; ++c) {
                const Plan::Consequent& consequent = plan.consequents[c];
                if (consequent.hedge_begin != consequent.hedge_end) return false;
                engine.consequents.push_back(consequent.term_slot);
            }
            compiled.code_end = static_cast<std::uint32_t>(engine.code.size());
            compiled.consequent_end = static_cast<std::uint32_t>(engine.consequents.size());
            engine.rules.push_back(compiled);
        }
    }
    return true;
}

}  // namespace

std::shared_ptr<const SimdMamdani> make_simd_mamdani(const Plan& plan) {
    if (plan.semantics != Semantics::own || plan.chained || plan.stateful || plan.reads_outputs || plan.merges ||
        plan.inputs.empty() || plan.inputs.size() > SimdMamdani::kMaxInputs || plan.outputs.empty() ||
        plan.input_terms.size() > SimdMamdani::kMaxSlots ||
        plan.output_terms.size() > SimdMamdani::kMaxOutputTerms) {
        return nullptr;
    }
    SimdMamdani engine;
    for (const Plan::Output& output : plan.outputs) {
        if (output.weighted != nullptr || output.octave_centroid != nullptr || !output.merge_by_max ||
            output.clip_envelope < 0 || output.lock_previous) {
            return nullptr;
        }
        const double fallback = output.lock_range
                                    ? std::clamp(output.default_value, output.range.min, output.range.max)
                                    : output.default_value;
        engine.outputs.push_back(SimdMamdani::Output{
            static_cast<std::uint32_t>(output.term_begin), output.range.min, output.range.max, output.lock_range,
            fallback, plan.clip_envelopes[static_cast<std::size_t>(output.clip_envelope)]});
    }
    engine.output_terms = plan.output_terms.size();
    if (!add_rules(plan, engine)) return nullptr;
    // The paired tables: the plan's own when evaluate() fuzzifies that way, else built here
    // for inputs that allow them (blocks that read every membership slot leave them unbuilt;
    // the degrees are the same arithmetic either way).
    CompiledFuzzification compiled = plan.fuzzification;
    if (compiled.paired_inputs.size() != plan.inputs.size()) {
        if (!compiled.paired_inputs.empty()) return nullptr;
        for (std::size_t i = 0; i < plan.inputs.size(); ++i) {
            const CompiledFuzzification::Input& input = compiled.inputs[i];
            if (!input.paired || !input.bucketed) return nullptr;
        }
        for (std::size_t i = 0; i < plan.inputs.size(); ++i) {
            const Plan::Input& input = plan.inputs[i];
            compiled.add_paired(i, input.clamp_min, input.clamp_max, input.range.min, input.range.max);
        }
    }
    if (!build_simd_paired_inputs(compiled, engine.paired)) return nullptr;
    engine.slots.resize(plan.input_terms.size());
    for (std::size_t i = 0; i < plan.inputs.size(); ++i) {
        for (std::size_t t = plan.inputs[i].term_begin; t < plan.inputs[i].term_end; ++t) {
            engine.slots[t] = SimdMamdani::Slot{static_cast<std::uint32_t>(i),
                                                static_cast<double>(t - plan.inputs[i].term_begin)};
        }
    }
    return std::make_shared<const SimdMamdani>(std::move(engine));
}

}  // namespace fuzzy::detail
