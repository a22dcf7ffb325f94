#pragma once

#include <string>

#include "fuzzy/engine.hpp"
#include "fuzzy/io/fis_reader.hpp"

namespace fuzzy {

/// Writes an engine in MATLAB's FIS format (the inverse of `read_fis`), which Octave's
/// fuzzy-logic-toolkit also reads, so that `read_fis` with the same `reading` options gives
/// the engine back: with `reading.fuzzylite_dialect`, in fuzzylite's dialect (which fuzzylite
/// 6 reads too): Type='tsukamoto' and 'hybrid' (Mamdani and Takagi-Sugeno outputs mixed), its
/// hedge codes (.01 seldom, .05 somewhat, .2 very, .3 extremely, .4 very very, 0.99 any),
/// cumulative consequent hedging, its MF types (rampmf, rectmf, discretemf, spikemf,
/// cosinemf, concavemf, binarymf, 'function' with a formula), `dsigmf` for any
/// SigmoidDifference.
///
/// Throws `fuzzy::Error` naming what the file cannot express instead of writing something
/// that reads back otherwise: several rule blocks with different operators, Mamdani and
/// Sugeno outputs mixed (in MATLAB's dialect), outputs with different defuzzifiers or
/// aggregations, integrating defuzzifiers that sample otherwise than `reading` says (FIS
/// cannot record it; MATLAB's `evalfis` samples 101 endpoints, fuzzylite 100 midpoints), terms
/// without an MF type (Discrete, ... in MATLAB's dialect), term heights other than 1, rules
/// that are not a flat "and" or "or" of distinct inputs, antecedents on outputs (chained
/// engines), lock-previous, hedges the dialect has no code for.
[[nodiscard]] std::string to_fis(const Engine& engine, const FisOptions& reading = {});

}  // namespace fuzzy
