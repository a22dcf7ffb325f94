#pragma once

#include <span>
#include <string>
#include <vector>

#include "marine/simulator.hpp"

namespace marine {

/// What the trajectory plot shows.
struct PlotOptions {
    std::string title;              ///< defaults to the first run's scenario name
    double time_mark_min = 10.0;    ///< spacing of the time marks on the overview
    double zoom_time_mark_min = 2.0;  ///< spacing of the time marks on the CPA close-up
    double zoom_half_width_nm = 2.5;  ///< half the side of the CPA close-up
    bool zoom = true;               ///< add a close-up around the closest approach
    /// Labels of the runs (legend); defaults to the scenario names.
    std::vector<std::string> labels;
};

/// An SVG picture of one or more runs of the same track: the regions, the track and
/// waypoints, each own path, the obstacle paths with time marks, and the closest point of
/// approach; with obstacles, a second panel zooms onto the closest approach.
[[nodiscard]] std::string render_svg(std::span<const SimulationResult> runs,
                                     const PlotOptions& options = {});

/// An SVG picture of one run over time: above, the track-keeping heading psi_tk, the
/// collision-avoidance offset psi_ca and the desired heading psi_d (deg); below, the rudder
/// angle (deg). Shaded where the avoidance mode is active. Each series is a polyline with
/// class "series" and its name (psi_tk, psi_ca, psi_d, rudder).
[[nodiscard]] std::string render_time_series_svg(const SimulationResult& run);

}  // namespace marine
