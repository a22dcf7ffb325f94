#pragma once

// The own ship's predicted path, shared by the COLREG navigator's candidate scan and the
// close-quarters helm's turn prediction (private to the marine library).

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "marine/angles.hpp"

namespace marine::detail {

// Closest distance of p + w t over t in [0, duration].
inline double closest_on_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& w,
                                 double duration) noexcept {
    const double w2 = w.squaredNorm();
    double t = w2 > 1e-18 ? -p.dot(w) / w2 : 0.0;
    t = std::clamp(t, 0.0, std::max(0.0, duration));
    return (p + t * w).norm();
}

// sin and cos of |x| <= 20 deg (Taylor to x^9: error below 1e-9), without a libm call: the
// candidate scan builds one path per candidate and outer step.
inline Eigen::Vector2d small_angle_cos_sin(double x) noexcept {
    const double x2 = x * x;
    const double c = 1.0 - x2 / 2.0 * (1.0 - x2 / 12.0 * (1.0 - x2 / 30.0 * (1.0 - x2 / 56.0)));
    const double s = x * (1.0 - x2 / 6.0 * (1.0 - x2 / 20.0 * (1.0 - x2 / 42.0 * (1.0 - x2 / 72.0))));
    return {c, s};
}

inline Eigen::Vector2d rotate(const Eigen::Vector2d& v, const Eigen::Vector2d& cos_sin) noexcept {
    return {cos_sin.x() * v.x() - cos_sin.y() * v.y(), cos_sin.y() * v.x() + cos_sin.x() * v.y()};
}

inline Eigen::Vector2d unit(double heading_rad) noexcept {
    return {std::cos(heading_rad), std::sin(heading_rad)};
}

// Straight chords of equal duration (the turn), then the final velocity to the horizon. The
// closest approach of each chord to a target's straight motion is exact.
class OwnPath {
public:
    // The close-quarters prediction samples every 0.1 min for at most 6 min.
    static constexpr int kMaxChords = 64;

    OwnPath() = default;

    // The arc model: from the present heading (unit vector `own_dir`) by `turn_rad` (in
    // [-pi, pi]) at a constant rate along a circular arc (speed kept) to the heading with
    // unit vector `final_dir`, flown as chords of at most kArcChordDeg. The arc matters: a
    // large turn towards a near target first closes on it, which a prediction that kept the
    // old velocity through the turn (or jumped to the new one) does not see.
    OwnPath(double speed, const Eigen::Vector2d& own_dir, double turn_rad,
            const Eigen::Vector2d& final_dir, double turn_rate_deg_per_min,
            double horizon_min) noexcept
        : final_(speed * final_dir) {
        constexpr double kArcChordDeg = 20.0;
        const double turn_deg = std::abs(rad_to_deg(turn_rad));
        const double lag = std::min(horizon_min, turn_deg / turn_rate_deg_per_min);
        rest_min_ = horizon_min - lag;
        if (!(lag > 0.0)) return;
        chords_ = std::clamp(static_cast<int>(std::ceil(turn_deg / kArcChordDeg)), 1, 9);
        dt_min_ = lag / chords_;
        const double step = (turn_rad < 0.0 ? -1.0 : 1.0) * deg_to_rad(turn_rate_deg_per_min) * dt_min_;
        const Eigen::Vector2d cs = small_angle_cos_sin(step);
        // The first chord's mean velocity: the arc from heading h to h + step, over dt; each
        // next chord is it rotated by one more step.
        Eigen::Vector2d v = rotate(Eigen::Vector2d(cs.y(), 1.0 - cs.x()), own_dir) * (speed / step);
        for (int k = 0; k < chords_; ++k) {
            chord_[static_cast<std::size_t>(k)] = v;
            v = rotate(v, cs);
        }
    }

    // A path built chord by chord (`dt_min` each, at most kMaxChords), then `final_velocity`
    // until `horizon_min`.
    void reset(double dt_min) noexcept {
        chords_ = 0;
        dt_min_ = dt_min;
    }
    void add_chord(const Eigen::Vector2d& velocity) noexcept {
        if (chords_ < kMaxChords) chord_[static_cast<std::size_t>(chords_++)] = velocity;
    }
    // `recovery_min` at `recovery_velocity` first (0: none), then the final velocity.
    void finish(const Eigen::Vector2d& final_velocity, double horizon_min,
                const Eigen::Vector2d& recovery_velocity = {0.0, 0.0},
                double recovery_min = 0.0) noexcept {
        final_ = final_velocity;
        const double rest = std::max(0.0, horizon_min - chords_ * dt_min_);
        recovery_ = recovery_velocity;
        recovery_min_ = std::min(rest, recovery_min);
        rest_min_ = rest - recovery_min_;
    }

    // Closest distance to a target at relative position `p` (nm) sailing `vt` (nm/min).
    [[nodiscard]] double pass_nm(Eigen::Vector2d p, const Eigen::Vector2d& vt) const noexcept {
        double closest = std::numeric_limits<double>::infinity();
        for (int k = 0; k < chords_; ++k) {
            const Eigen::Vector2d w = vt - chord_[static_cast<std::size_t>(k)];
            closest = std::min(closest, closest_on_segment(p, w, dt_min_));
            p += dt_min_ * w;
        }
        if (recovery_min_ > 0.0) {
            const Eigen::Vector2d w = vt - recovery_;
            closest = std::min(closest, closest_on_segment(p, w, recovery_min_));
            p += recovery_min_ * w;
        }
        return std::min(closest, closest_on_segment(p, vt - final_, rest_min_));
    }

    // The own ship's displacement from the start after `t_min` (for tests).
    [[nodiscard]] Eigen::Vector2d displacement_nm(double t_min) const noexcept {
        Eigen::Vector2d d(0.0, 0.0);
        for (int k = 0; k < chords_ && t_min > 0.0; ++k) {
            const double span = std::min(t_min, dt_min_);
            d += span * chord_[static_cast<std::size_t>(k)];
            t_min -= span;
        }
        const double recovering = std::clamp(t_min, 0.0, recovery_min_);
        d += recovering * recovery_;
        return d + std::max(0.0, t_min - recovering) * final_;
    }

private:
    std::array<Eigen::Vector2d, kMaxChords> chord_;
    Eigen::Vector2d final_{0.0, 0.0}, recovery_{0.0, 0.0};
    int chords_ = 0;
    double dt_min_ = 0.0, rest_min_ = 0.0, recovery_min_ = 0.0;
};

}  // namespace marine::detail
