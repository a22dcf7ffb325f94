#include "marine/close_quarters_helm.hpp"

#include <algorithm>
#include <cmath>

#include "marine/angles.hpp"
#include "own_path.hpp"

namespace marine {

namespace {

constexpr std::size_t kProfiles = 19;  // 0, 10, ..., 180 deg
static_assert((kProfiles - 1) * CloseQuartersHelm::kProfileStepDeg == 180.0);
// Integration step of the profiles: the simulator's inner step is 0.01 min; twice that
// keeps a profile within 0.003 nm of it (tests/marine/test_close_quarters_helm.cpp).
constexpr double kProfileDtMin = 0.02;
constexpr int kStepsPerSample = 5;

}  // namespace

// Parameters and settings by value, as every settings struct; copied once.
// cppcheck-suppress passedByValue
CloseQuartersHelm::CloseQuartersHelm(ShipParameters ship, CloseQuartersHelmSettings settings)
    : model_(ship), settings_(settings),
      samples_(static_cast<std::size_t>(std::lround(kProfileMin / kSampleMin)) + 1) {
    points_.resize(kProfiles * samples_);
    settled_at_.assign(kProfiles, samples_ - 1);
    for (std::size_t k = 0; k < kProfiles; ++k) fly(k);
}

double CloseQuartersHelm::rudder_command_rad(double desired_heading_rad, double heading_rad,
                                             double yaw_rate_rad_per_min) const noexcept {
    const double error = angle_diff_rad(desired_heading_rad, heading_rad);
    if (!std::isfinite(error)) return 0.0;
    const double max_rad = deg_to_rad(model_.parameters().max_rudder_deg);
    return std::clamp(settings_.kp * error - settings_.kd_min * yaw_rate_rad_per_min, -max_rad, max_rad);
}

bool CloseQuartersHelm::settled(double error_rad, double yaw_rate_rad_per_min) const noexcept {
    const double limit = deg_to_rad(settings_.release_deg);
    return std::abs(error_rad) < limit && std::abs(yaw_rate_rad_per_min) < limit;
}

void CloseQuartersHelm::fly(std::size_t k) {
    Point* out = points_.data() + k * samples_;
    const ShipParameters& p = model_.parameters();
    const double max_rad = deg_to_rad(p.max_rudder_deg);
    const double target = -deg_to_rad(static_cast<double>(k) * kProfileStepDeg);
    ShipState s;
    s.surge_nm_per_min = p.steady_speed_nm_per_min();
    // The loop steers on the unwrapped heading: at 180 deg the wrapped one is ambiguous.
    double unwrapped = 0.0;
    for (std::size_t j = 0;; ++j) {
        out[j] = {{s.x_nm, s.y_nm}, unwrapped, s.yaw_rate_rad_per_min,
                  model_.velocity_nm_per_min(s).norm()};
        if (j + 1 == samples_) break;
        if (settled(target - unwrapped, s.yaw_rate_rad_per_min) && settled_at_[k] == samples_ - 1) {
            settled_at_[k] = j;
        }
        for (int i = 0; i < kStepsPerSample; ++i) {
            const double command = std::clamp(
                settings_.kp * (target - unwrapped) - settings_.kd_min * s.yaw_rate_rad_per_min,
                -max_rad, max_rad);
            const double before = s.heading_rad;
            model_.step(s, command, kProfileDtMin);
            unwrapped += angle_diff_rad(s.heading_rad, before);
        }
    }
}

void CloseQuartersHelm::predict(double heading_rad, double yaw_rate_rad_per_min, double turn_rad,
                                double horizon_min, detail::OwnPath& path) const noexcept {
    // The profiles turn to starboard; a turn to port is their mirror image.
    const double mirror = turn_rad > 0.0 ? -1.0 : 1.0;
    const double turn_deg = std::min(180.0, rad_to_deg(std::abs(turn_rad)));
    // Already swinging towards the new heading: enter the hard-over swing where it has that
    // yaw rate, and count the heading it has made by then as part of the turn.
    std::size_t start = 0;
    double made_deg = 0.0;
    const double swing = -mirror * yaw_rate_rad_per_min;  // > 0: towards the new heading
    if (swing > 1e-3) {
        const Point* full = points_.data() + (kProfiles - 1) * samples_;
        while (start + 1 < samples_ && -full[start].yaw_rate_rad_per_min < swing &&
               -full[start + 1].yaw_rate_rad_per_min > -full[start].yaw_rate_rad_per_min) {
            ++start;
        }
        made_deg = -rad_to_deg(full[start].heading_rad);
    }
    const double size = std::min(180.0, turn_deg + made_deg) / kProfileStepDeg;
    const auto k0 = std::min(kProfiles - 2, static_cast<std::size_t>(std::floor(size)));
    const double w = std::clamp(size - static_cast<double>(k0), 0.0, 1.0);
    const Point* a = points_.data() + k0 * samples_;
    const Point* b = a + samples_;
    const auto position = [&](std::size_t j) {
        const Eigen::Vector2d q = (1.0 - w) * a[j].position_nm + w * b[j].position_nm;
        return Eigen::Vector2d(q.x(), mirror * q.y());
    };
    const double start_heading = mirror * ((1.0 - w) * a[start].heading_rad + w * b[start].heading_rad);
    const Eigen::Vector2d frame = detail::unit(heading_rad - start_heading);
    path.reset(kSampleMin);
    // Chords until both neighbours have settled, then the ordered heading held.
    std::size_t last = std::max(start, std::max(settled_at_[k0], settled_at_[k0 + 1]));
    last = std::min(last, start + static_cast<std::size_t>(std::ceil(horizon_min / kSampleMin - 1e-9)));
    last = std::min({last, samples_ - 1, start + detail::OwnPath::kMaxChords});
    Eigen::Vector2d from = position(start);
    for (std::size_t j = start + 1; j <= last; ++j) {
        const Eigen::Vector2d to = position(j);
        path.add_chord(detail::rotate((to - from) / kSampleMin, frame));
        from = to;
    }
    // The speed lost in the turn (0.275 -> 0.255 nm/min at 120 deg) comes back on the held
    // heading as u' = S - f u: one segment of 2 / f at the mean speed of that recovery, then
    // the steady speed (0.004 nm behind the exact run after it). Holding the steady speed at
    // once would be 0.026 nm ahead for good; the speed at settling, 0.6 nm short after 30 min.
    const ShipParameters& p = model_.parameters();
    const double steady = p.steady_speed_nm_per_min();
    const double settling = (1.0 - w) * a[last].speed_nm_per_min + w * b[last].speed_nm_per_min;
    const double recovery_min = 2.0 / p.f_per_min;
    const double mean = steady - (steady - settling) * (1.0 - std::exp(-2.0)) / 2.0;
    const Eigen::Vector2d dir = detail::unit(heading_rad + turn_rad);
    path.finish(steady * dir, horizon_min, mean * dir, recovery_min);
}

std::vector<Eigen::Vector2d> CloseQuartersHelm::predicted_track_nm(double heading_rad,
                                                                   double yaw_rate_rad_per_min,
                                                                   double turn_rad,
                                                                   double duration_min) const {
    detail::OwnPath path;
    predict(heading_rad, yaw_rate_rad_per_min, turn_rad, duration_min, path);
    std::vector<Eigen::Vector2d> track;
    const auto count = static_cast<int>(std::floor(duration_min / kSampleMin + 1e-9));
    for (int j = 0; j <= count; ++j) track.push_back(path.displacement_nm(j * kSampleMin));
    return track;
}

}  // namespace marine
