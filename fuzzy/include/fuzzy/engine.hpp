#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/engine_definition.hpp"
#include "fuzzy/rule.hpp"
#include "fuzzy/variable.hpp"
#include "fuzzy/workspace.hpp"

namespace fuzzy {

/// How the consequents are combined, named as fuzzylite's Engine::type() names it: fuzzy sets
/// (Mamdani; Larsen when every rule block implies by AlgebraicProduct), crisp values
/// (Takagi-Sugeno), monotonic terms inverted at the rules' degrees (Tsukamoto), weighted
/// outputs in Takagi-Sugeno mode over other terms than Constant/Linear/Function
/// (InverseTsukamoto, fuzzylite's name for what its inference then reports), or a mix (hybrid).
enum class EngineType { mamdani, larsen, takagi_sugeno, tsukamoto, inverse_tsukamoto, hybrid };

[[nodiscard]] std::string_view to_string(EngineType type) noexcept;

/// One rule that fired during an `Engine::explain()` call.
struct FiredRule {
    std::size_t block = 0;
    std::size_t rule = 0;
    std::string text;
    double activation = 0.0;  ///< weight * antecedent degree
    struct Contribution {
        std::size_t output = 0;
        std::string term;
        /// Sugeno: the consequent's crisp value z (Tsukamoto: its term's inverse at the
        /// rule's degree). Mamdani: the centroid of the implied set.
        double value = 0.0;
        /// Sugeno: w * z / sum(w), so the shares add up to the output (an output that merges
        /// equal z, WeightedDefuzzifier::merge, counts each group of equal z once and shares
        /// its part among the group's rules in proportion to their w). Mamdani: the share of
        /// this rule's implied set in the summed area of all implied sets of that output.
        double share = 0.0;
    };
    std::vector<Contribution> contributions;
};

/// What `Engine::explain()` reports: the fired rules, in the order they fired (rule order,
/// except that Last runs backwards and Highest / Lowest fire by degree), and the outputs.
struct Explanation {
    std::vector<double> inputs;   ///< after NaN/infinity handling and range locking
    std::vector<FiredRule> fired;
    std::vector<double> outputs;
};

/// A compiled, immutable fuzzy inference engine.
///
/// Construction validates the definition, parses the rules and compiles a fast evaluation
/// plan; it throws `fuzzy::Error` on any inconsistency. Afterwards every member is const and
/// the engine may be evaluated from any number of threads at once, each with its own
/// `Workspace`. Copies share the compiled plan.
///
/// Non-finite and out-of-range inputs:
/// - a NaN input makes every output take its `default_value` (NaN unless the file sets one);
/// - +-infinity is treated as the nearest end of the input's range;
/// - other values outside the range are clamped when the variable has `lock_range`, and
///   otherwise fuzzified as they are (shoulder terms keep their value beyond the range);
/// - an output for which no rule fires takes its `default_value`;
/// - an output with `lock_range` is clamped into its range.
class Engine {
public:
    explicit Engine(EngineDefinition definition);

    [[nodiscard]] const std::string& name() const noexcept;
    [[nodiscard]] const std::string& description() const noexcept;
    [[nodiscard]] EngineType type() const noexcept;
    [[nodiscard]] const std::vector<InputVariable>& inputs() const noexcept;
    [[nodiscard]] const std::vector<OutputVariable>& outputs() const noexcept;
    [[nodiscard]] const std::vector<RuleBlock>& rule_blocks() const noexcept;
    [[nodiscard]] std::size_t rule_count() const noexcept;
    /// The definition's consequent hedging (fuzzylite's cumulative, or independent).
    [[nodiscard]] ConsequentHedging consequent_hedging() const noexcept;
    /// Whose meaning the numbers have (EngineDefinition::semantics).
    [[nodiscard]] Semantics semantics() const noexcept;
    /// The same engine compiled with another semantics (what `fuzzy --semantics` does).
    [[nodiscard]] Engine with_semantics(Semantics semantics) const;
    /// True if some rule has a hedged consequent followed by another consequent: only then do
    /// the two consequent hedging modes give different results.
    [[nodiscard]] bool consequent_hedging_matters() const noexcept;
    /// The source given in the definition (a path, or "<string>").
    [[nodiscard]] const std::string& source() const noexcept;

    /// The index of the input called `name`, or whose `original_name` (the rule file's own
    /// name, when that is no identifier) is `name`.
    [[nodiscard]] std::optional<std::size_t> find_input(std::string_view name) const noexcept;
    /// The same for outputs.
    [[nodiscard]] std::optional<std::size_t> find_output(std::string_view name) const noexcept;
    /// Like find_input, but throws `fuzzy::Error` naming the known inputs.
    [[nodiscard]] std::size_t input_index(std::string_view name) const;
    [[nodiscard]] std::size_t output_index(std::string_view name) const;

    /// Scratch space for `evaluate()`; make one per thread and reuse it.
    [[nodiscard]] Workspace make_workspace() const;

    /// The fast path: no string lookups, no allocation, no exceptions.
    /// `workspace` also carries state from one call to the next (see Workspace::reset_state):
    /// the previous values of lock-previous outputs, and each output's last value, which a
    /// Function consequent of an output declared before it (or of itself) reads; the engine
    /// itself holds no state. Outputs are defuzzified in declaration order.
    /// `inputs` holds one value per input variable and `outputs` one slot per output, both in
    /// declaration order. If a span is too short, or `workspace` was made by an engine with a
    /// different plan, every available output slot is set to NaN.
    void evaluate(std::span<const double> inputs, std::span<double> outputs,
                  Workspace& workspace) const noexcept;

    /// Evaluates many rows at once: `inputs` holds rows x inputs().size() values and `outputs`
    /// rows x outputs().size() slots, both row-major (an Eigen matrix with Eigen::RowMajor
    /// storage passes as `std::span(m.data(), m.size())`). With `threads` > 1 the rows are
    /// split into that many contiguous chunks evaluated in parallel, each with its own
    /// workspace; 0 means std::thread::hardware_concurrency(). Results equal row-by-row
    /// evaluate() exactly. An engine with a lock-previous output, or with a Function consequent
    /// that reads an output's previous value (itself or one declared after its own), runs on
    /// one thread, the rows in order with one workspace, since each row's result may depend on
    /// the previous. Throws `fuzzy::Error` if the spans do not hold whole rows of the same
    /// count.
    void evaluate_batch(std::span<const double> inputs, std::span<double> outputs,
                        unsigned threads = 1) const;

    /// How evaluate_batch() runs this engine: "vector, Sugeno grid" or "vector,
    /// piecewise-linear Mamdani" (several rows per vector instruction, the widest instruction
    /// set of this CPU chosen at run time; results bitwise those of evaluate()), or "row by
    /// row". docs/engine.md says which engines take a vector path.
    [[nodiscard]] std::string batch_path() const;

    /// Convenience: allocates a workspace and the result.
    [[nodiscard]] std::vector<double> evaluate(std::span<const double> inputs) const;

    /// Convenience by name. Every input must be given; throws `fuzzy::Error` naming an
    /// unknown or missing input.
    [[nodiscard]] std::map<std::string, double, std::less<>> evaluate(
        const std::map<std::string, double, std::less<>>& by_name) const;

    /// Which rules fired, how strongly, and what each contributed to each output. Runs on a
    /// fresh workspace, as a first evaluate(): there are no previous values (a Function
    /// consequent reading its own or a later output reads NaN).
    [[nodiscard]] Explanation explain(std::span<const double> inputs) const;

    struct Plan;  ///< compiled evaluation plan (private, see src/engine/plan.hpp)

private:
    std::shared_ptr<const EngineDefinition> definition_;
    std::shared_ptr<const std::vector<RuleBlock>> rule_blocks_;
    std::shared_ptr<const Plan> plan_;
    EngineType type_ = EngineType::mamdani;
};

}  // namespace fuzzy
