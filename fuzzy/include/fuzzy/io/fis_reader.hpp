#pragma once

#include <filesystem>
#include <string_view>

#include "fuzzy/defuzzifier.hpp"
#include "fuzzy/engine.hpp"
#include "fuzzy/engine_definition.hpp"

namespace fuzzy {

/// The sample count of MATLAB's and Octave's `evalfis` when none is given (NumSamplePoints,
/// Octave's `num_points`): the output range is sampled at `linspace(min, max, 101)`.
inline constexpr int kMatlabDefaultResolution = 101;

/// How a FIS file's integrating defuzzifiers sample, since the file itself cannot say.
/// The default follows MATLAB and Octave; fuzzylite's FIS files were written with
/// fuzzylite's semantics in mind (`{100, Sampling::midpoints}`).
struct FisOptions {
    int resolution = kMatlabDefaultResolution;
    Sampling sampling = Sampling::endpoints;
    /// Sugeno: how AggMethod acts. false (MATLAB, and fuzzylite's importer): not at all, every
    /// fired rule adds its own w z. true (Octave's fuzzy-logic-toolkit): rules whose outputs
    /// are equal are merged first, their weights combined by AggMethod
    /// (`WeightedDefuzzifier::merge`), which changes the result for 'max' and 'probor'.
    bool octave_sugeno_aggregation = false;
    /// Mamdani: what an output gives when its aggregated set is zero everywhere (no rule fired,
    /// or every implied set is zero). false (the default): NaN, its default value. true (Octave's
    /// fuzzy-logic-toolkit, whose `defuzz` then finds every sample at the maximum 0): mom the
    /// middle of the range, som its minimum, lom its maximum, as each output's default value
    /// (centroid's 0/0 stays NaN). MATLAB gives the middle of the range for every method.
    bool octave_empty_sets = false;
    /// Octave's toolkit evaluates the rules (Semantics::octave: each fired rule implied on its
    /// own, negative Sugeno weights kept, its MF and hedge arithmetic), and each AND rule's
    /// degree is its AndMethod folded
    /// from 1 as the toolkit's n-ary forms are, T(...T(T(1, mu1), mu2)...): for
    /// bounded_difference, einstein_product and hamacher_product, T(1, mu) is not always mu
    /// (max(0, 1 + 1e-32 - 1) is 0), so such a rule starts with "x is any" (1), x its first
    /// input. false (the default): MATLAB's meaning.
    bool octave_semantics = false;
    /// Read the file as fuzzylite 6 means it (its FisImporter, and its FisExporter's intent):
    /// hedge codes .01 seldom, .05 somewhat, .20 very, .30 extremely (fuzzylite's S-curve, not
    /// mu^3), .40 very very, the index 0.99 for "is any", in antecedents and consequents alike,
    /// each consequent hedge applied to the rule's degree and passed on to the next consequent
    /// (cumulative consequent hedging), `dsigmf` as |s1 - s2| (fuzzylite's SigmoidDifference)
    /// whatever its parameters, the 'function' MF (a formula, fuzzylite's Function), and
    /// fuzzylite's types: Type='tsukamoto', and in Sugeno and Tsukamoto files a weighted output
    /// whose MFs are monotonic is Tsukamoto (WeightedAverage Automatic); Type='hybrid', whose
    /// outputs with constant, linear or function MFs are Takagi-Sugeno (WeightedAverage) and the
    /// others use DefuzzMethod. (fuzzylite's own importer gives a hybrid file's Sugeno outputs
    /// DefuzzMethod too, which makes them constant: docs/formats.md.) false (the default):
    /// MATLAB's and Octave's meaning, which refuses those extensions.
    bool fuzzylite_dialect = false;
};

/// Reads an engine in MATLAB's (and Octave fuzzy-logic-toolkit's) FIS format: the [System],
/// [Input N], [Output N] and [Rules] sections (docs/formats.md lists what maps to what).
///
/// Names are made into identifiers ('Food-Quality' becomes Food_Quality). Throws
/// `fuzzy::Error` whose source is `source`, whose location is "line:column" and whose detail
/// says what was expected. What the file can express but this library cannot represent with
/// the same meaning (an MF type we lack, an Octave hedge other than .05 and .20, a hedged or
/// negated Mamdani consequent, `sum` as AndMethod...) is refused, never dropped.
[[nodiscard]] EngineDefinition read_fis(std::string_view text, std::string_view source = "<string>",
                                        const FisOptions& options = {});

/// Reads FIS text and builds the engine.
[[nodiscard]] Engine load_fis_from_string(std::string_view text, std::string_view source = "<string>",
                                          const FisOptions& options = {});

/// Reads a FIS file and builds the engine; every error names the file and a line.
[[nodiscard]] Engine load_fis(const std::filesystem::path& path, const FisOptions& options = {});

}  // namespace fuzzy
