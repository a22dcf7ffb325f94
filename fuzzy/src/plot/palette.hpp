#pragma once

// Colours: a categorical palette for terms and a sequential map for surfaces, both chosen to
// stay distinguishable with the common forms of colour blindness.

#include <cstddef>
#include <string>

namespace fuzzy::plot {

/// The i-th colour of the Okabe-Ito palette (black last, yellow left out: it vanishes on
/// white), cycling after 7. Returns "#rrggbb".
[[nodiscard]] std::string category_colour(std::size_t index);

/// A dash pattern that tells apart terms whose colour repeats (after the first 7): "" for the
/// first cycle, then "6 3", "2 2", ...
[[nodiscard]] std::string category_dash(std::size_t index);

/// Viridis at t in [0, 1] (clamped), linearly interpolated between 9 samples of the map.
[[nodiscard]] std::string sequential_colour(double t);

/// The colour of a value that could not be computed (NaN): light grey.
inline constexpr const char* kMissingColour = "#d9d9d9";

}  // namespace fuzzy::plot
