#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "fuzzy/engine.hpp"

namespace marine {

/// Where the ship is relative to the current leg's bands (paper, section 3 and figure 19).
enum class Region { safe, danger };

/// "safe" or "danger".
[[nodiscard]] std::string_view to_string(Region region) noexcept;

/// The position of a point relative to one leg of the track.
struct LegGeometry {
    /// Signed distance from the leg's line, positive to the left (port side when sailing
    /// the leg), nm.
    double cross_track_nm = 0.0;
    /// Distance along the leg from its start to the foot of the perpendicular, nm.
    double along_track_nm = 0.0;
    double length_nm = 0.0;                          ///< length of the leg, nm
    Eigen::Vector2d direction{1.0, 0.0};             ///< unit vector start -> end
    Eigen::Vector2d left_normal{0.0, 1.0};           ///< direction rotated +90 deg
};

/// Geometry of `position` relative to the leg `start` -> `end` (a degenerate leg of zero
/// length is treated as pointing along +x).
[[nodiscard]] LegGeometry leg_geometry(const Eigen::Vector2d& start, const Eigen::Vector2d& end,
                                       const Eigen::Vector2d& position) noexcept;

/// Track-keeping settings: the mode number of eq. (3) and the regions of figure 19.
struct TrackKeepingSettings {
    double mode_s = 1.0;               ///< S in [0, Max]; 0 = straight back to the track
    double mode_max = 10.0;            ///< Max
    double safe_half_width_nm = 5.0;   ///< |d| <= this is the safe region
    double danger_width_nm = 5.0;      ///< band beyond the safe region (drawn; beyond it is danger too)
    /// A leg is finished when the ship is within this distance of its end waypoint or has
    /// passed the perpendicular through it.
    double acceptance_radius_nm = 0.5;
    /// Half-width of a boundary layer around the track inside which |F_p| shrinks linearly
    /// to zero. The paper's unit vector e_p flips sign on the track, and the centroid beta
    /// never drops below 1/6, so without the layer the heading command chatters between the
    /// two intercept angles (about +-60 deg for S = 1). 0 gives the paper's literal law.
    double boundary_layer_nm = 1.5;
};

/// The result of one track-keeping evaluation.
struct TrackKeepingOutput {
    double heading_rad = 0.0;      ///< psi_tk, from +x, counter-clockwise
    double cross_track_nm = 0.0;   ///< signed, positive left of the leg
    Region region = Region::safe;
    double alpha = 0.0;            ///< weight of F_a (towards the next waypoint)
    double beta = 0.0;             ///< weight of F_p (towards the track)
};

/// Eq. (1)-(3): psi_tk = angle(S alpha e_a + (Max - S) beta e_p), with alpha, beta from the
/// fuzzy base in the safe region and alpha = 0, beta = 1 in the danger region.
class TrackKeeper {
public:
    /// Uses `engine` (inputs: d; outputs: alpha, beta; e.g. rules/track_keeping.json).
    /// Throws `fuzzy::Error` if the engine lacks those variables.
    TrackKeeper(fuzzy::Engine engine, TrackKeepingSettings settings);

    /// The settings in use.
    [[nodiscard]] const TrackKeepingSettings& settings() const noexcept { return settings_; }

    /// psi_tk for a ship at `position` on the leg `start` -> `end`.
    [[nodiscard]] TrackKeepingOutput evaluate(const Eigen::Vector2d& position,
                                              const Eigen::Vector2d& start,
                                              const Eigen::Vector2d& end) noexcept;

private:
    fuzzy::Engine engine_;
    fuzzy::Workspace workspace_;
    TrackKeepingSettings settings_;
    std::size_t d_index_ = 0;
    std::size_t alpha_index_ = 0;
    std::size_t beta_index_ = 0;
    std::vector<double> inputs_;
    std::vector<double> outputs_;
};

/// The route: waypoints and which leg is current. The track starts at waypoint 0.
class Route {
public:
    /// A route through `waypoints` (at least two).
    explicit Route(std::vector<Eigen::Vector2d> waypoints) : waypoints_(std::move(waypoints)) {}

    /// Index of the current leg's start waypoint.
    [[nodiscard]] std::size_t leg() const noexcept { return leg_; }
    /// Start of the current leg.
    [[nodiscard]] const Eigen::Vector2d& leg_start() const noexcept { return waypoints_[leg_]; }
    /// End of the current leg (the next waypoint).
    [[nodiscard]] const Eigen::Vector2d& leg_end() const noexcept { return waypoints_[leg_ + 1]; }
    /// All waypoints.
    [[nodiscard]] const std::vector<Eigen::Vector2d>& waypoints() const noexcept {
        return waypoints_;
    }
    /// True once the last waypoint has been reached.
    [[nodiscard]] bool finished() const noexcept { return finished_; }

    /// Switches legs when the ship at `position` has reached the current end waypoint
    /// (within `acceptance_radius_nm`, or past its perpendicular). Returns true on a switch
    /// or on finishing.
    bool update(const Eigen::Vector2d& position, double acceptance_radius_nm) noexcept;

private:
    std::vector<Eigen::Vector2d> waypoints_;
    std::size_t leg_ = 0;
    bool finished_ = false;
};

}  // namespace marine
