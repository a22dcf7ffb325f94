#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "marine/ship_model.hpp"

namespace marine {

namespace detail {
class OwnPath;
}

/// The COLREG navigator's close-quarters helm order (docs/marine.md, "The close-quarters
/// helm order"): the rudder hard over towards the ordered heading ("hard a-starboard"), met
/// and steadied by a stiff heading loop, until the heading error and the yaw rate are small;
/// then the course controller steers again. Also predicts the turn the ship makes under it,
/// by flying the ship model itself.
///
/// The loop is the avoidability oracle's (`OracleSettings`): rudder = kp error - kd r,
/// clamped to the rudder limit, so it is hard over while the error exceeds about
/// 35 deg + kd r, and meets the swing without overshoot (damping about 0.8 with the default
/// ship).
struct CloseQuartersHelmSettings {
    double kp = 1.0;              ///< rad rudder per rad of heading error
    double kd_min = 0.45;         ///< rad rudder per rad/min of yaw rate
    /// The order ends once the heading is within this of the ordered heading and the yaw
    /// rate below this per minute.
    double release_deg = 2.0;

    bool operator==(const CloseQuartersHelmSettings&) const = default;
};

/// The close-quarters helm and its turn prediction for one ship; immutable once built, so
/// one instance serves every run of a sweep (from any thread).
///
/// The prediction flies the ship model under this helm from straight running at the steady
/// speed, for turns every `kProfileStepDeg` from 0 to 180 deg (simulated once, at
/// construction), and interpolates between the two nearest. A ship already swinging towards
/// the new heading is placed on the profile where the hard-over swing reaches its present
/// yaw rate, so that a prediction made during the turn does not start it again from rest.
class CloseQuartersHelm {
public:
    /// Samples of the prediction (min): the navigator's outer step.
    static constexpr double kSampleMin = 0.1;
    /// Turn sizes of the simulated profiles (deg): interpolating between neighbours 10 deg
    /// apart stays within 0.005 nm of the turn between them.
    static constexpr double kProfileStepDeg = 10.0;
    /// A profile is flown until settled or for this long (min): 180 deg settle in 4.7 min.
    static constexpr double kProfileMin = 6.0;

    /// A helm for the ship `ship`.
    CloseQuartersHelm(ShipParameters ship, CloseQuartersHelmSettings settings);

    /// The ship model whose turns are predicted.
    [[nodiscard]] const ShipParameters& ship() const noexcept { return model_.parameters(); }
    /// The settings in use.
    [[nodiscard]] const CloseQuartersHelmSettings& settings() const noexcept { return settings_; }

    /// The rudder command (rad, positive to port) towards `desired_heading_rad`.
    [[nodiscard]] double rudder_command_rad(double desired_heading_rad, double heading_rad,
                                            double yaw_rate_rad_per_min) const noexcept;

    /// True once the order may end: error (rad, to the ordered heading) and yaw rate small.
    [[nodiscard]] bool settled(double error_rad, double yaw_rate_rad_per_min) const noexcept;

    /// The predicted path of a turn by `turn_rad` (positive to port, in [-pi, pi]) ordered
    /// now, with the ship heading `heading_rad` and swinging at `yaw_rate_rad_per_min`; once
    /// settled it holds the ordered heading until `horizon_min`.
    void predict(double heading_rad, double yaw_rate_rad_per_min, double turn_rad,
                 double horizon_min, detail::OwnPath& path) const noexcept;

    /// The predicted positions (nm, from the ship's present position) at every `kSampleMin`
    /// for `duration_min`, of the same turn (for tests; allocates).
    [[nodiscard]] std::vector<Eigen::Vector2d> predicted_track_nm(double heading_rad,
                                                                  double yaw_rate_rad_per_min,
                                                                  double turn_rad,
                                                                  double duration_min) const;

private:
    struct Point {
        Eigen::Vector2d position_nm{0.0, 0.0};  ///< turning to starboard from heading 0
        double heading_rad = 0.0;
        double yaw_rate_rad_per_min = 0.0;      ///< negative: to starboard
        double speed_nm_per_min = 0.0;          ///< over ground
    };
    void fly(std::size_t k);

    ShipModel model_;
    CloseQuartersHelmSettings settings_;
    std::size_t samples_ = 0;                 ///< points per profile
    std::vector<Point> points_;               ///< profile k at [k * samples_, (k + 1) * samples_)
    std::vector<std::size_t> settled_at_;     ///< per profile: the point from which it holds
};

}  // namespace marine
