#pragma once

// Self-contained SVG pictures of an engine: its variables, its response surfaces and one
// inference (a rule viewer). Every function returns a complete SVG document as text, with no
// external references, so it can be written to a file or embedded in HTML as it is.
//
// Each drawing area is a `<g class="panel" data-x-domain="min max" data-x-px="left right"
// data-y-domain="min max" data-y-px="bottom top">` element: the linear mapping from data to
// pixels, so that tests and other tools can locate a value without knowing the layout.

#include <span>
#include <string>
#include <string_view>

#include "fuzzy/engine.hpp"

namespace fuzzy::plot {

/// Settings for `plot_surface()`.
struct SurfaceOptions {
    /// Cells per axis: the output is evaluated at the centre of each of grid * grid cells.
    /// Values below 2 are raised to 2.
    int grid = 41;
    /// Number of contour levels drawn (at "nice" values across the output's span); 0 for none.
    int contour_levels = 8;
};

/// All terms of the input or output variable called `name` over its range: one `<path
/// class="term">` per drawable term, each in its own colour from a colour-blind-safe palette
/// (Okabe-Ito), with a legend, axis ticks and an axis label carrying the unit if any.
/// Sugeno Constant terms are vertical markers at their values; Linear terms depend on all
/// inputs and are only listed in the legend.
/// Throws `fuzzy::Error` when the engine has no variable called `name`.
[[nodiscard]] std::string plot_variable(const Engine& engine, std::string_view name);

/// A heat map of output `output` over inputs `input_a` (x axis) and `input_b` (y axis), with
/// the other inputs held at `fixed_inputs` (one value per engine input, in input order; the
/// entries of `input_a` and `input_b` are ignored). Draws one `<rect class="cell">` per grid
/// cell, contour lines (`<path class="contour">`, marching squares) and a colour scale.
/// Throws `fuzzy::Error` for an unknown variable name, `input_a == input_b`, or a
/// `fixed_inputs` of the wrong size.
[[nodiscard]] std::string plot_surface(const Engine& engine, std::string_view input_a,
                                       std::string_view input_b, std::string_view output,
                                       std::span<const double> fixed_inputs,
                                       const SurfaceOptions& options = {});

/// Which parts of `plot_inference()`'s picture are drawn.
struct InferenceOptions {
    /// One row per fired rule (at most 60; the rest are counted in the title).
    bool rule_rows = true;
    /// The last row: each aggregated output with its crisp value. Without it, the rule rows
    /// get the x axes. The studio draws this row alone while a slider moves: it is a few kB
    /// where the rule rows of 16 fired rules are 60 kB, and the browser's layout and paint of
    /// those was most of the time from a slider event to the picture.
    bool result_row = true;
};

/// A rule viewer in the style of MATLAB's: one row per fired rule with, for each input the
/// rule uses, its term's membership function (hedges applied), the input value marked and a
/// `<line class="antecedent-degree" data-degree="...">` at the term's membership at the input
/// (the value the rule used, after range locking), and for each output
/// the implied fuzzy set (Mamdani) or the crisp consequent value as a bar of the rule's weight
/// (Sugeno); a last row shows each aggregated output with the crisp result marked by a
/// `<line class="crisp">`. `inputs` holds one value per engine input, in input order.
/// `options` leaves out the rule rows or the result row; the columns (their ranges and
/// headers) are the same either way. Throws `fuzzy::Error` when `inputs` has the wrong size.
[[nodiscard]] std::string plot_inference(const Engine& engine, std::span<const double> inputs,
                                         const InferenceOptions& options = {});

}  // namespace fuzzy::plot
