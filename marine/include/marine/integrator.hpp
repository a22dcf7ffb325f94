#pragma once

namespace marine {

/// One classical fourth-order Runge-Kutta step of x' = f(t, x) from time `t` over `dt`.
///
/// `State` is any vector-like type with `+` and multiplication by a double (an Eigen vector,
/// a double). The local error is O(dt^5), so the global error over a fixed interval shrinks
/// as dt^4.
template <class State, class Derivative>
[[nodiscard]] State rk4_step(const State& x, double t, double dt, Derivative&& f) {
    const State k1 = f(t, x);
    const State k2 = f(t + 0.5 * dt, State(x + (0.5 * dt) * k1));
    const State k3 = f(t + 0.5 * dt, State(x + (0.5 * dt) * k2));
    const State k4 = f(t + dt, State(x + dt * k3));
    return State(x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
}

}  // namespace marine
