"""The spin-speed law of the kernel (SpeedProfile; Eq. 25 for the torque balance)."""

from __future__ import annotations

from numba import njit

from .inputs import SPEED_PROFILES

CONSTANT, CONSTANT_DECELERATION, EXPONENTIAL, TABLE, TORQUE_BALANCE = (SPEED_PROFILES.index(k) for k in (
    "constant", "constant_deceleration", "exponential", "table", "torque_balance"))


@njit(cache=True, inline='always')
def table_rate(t, table_time, table_speed):
    """dOmega/dt [rad/s^2] of the piecewise-linear table at t [s] (0 outside it)."""
    n = table_time.shape[0]
    if t <= table_time[0] or t >= table_time[n - 1]:
        return 0.0
    for i in range(n - 1):
        if table_time[i] <= t < table_time[i + 1]:
            return (table_speed[i + 1] - table_speed[i]) / (table_time[i + 1] - table_time[i])
    return 0.0


@njit(cache=True, inline='always')
def speed_rate(t, speed, law, rub_torque):
    """dOmega/dt [rad/s^2] at t [s] and spin Omega = ``speed`` [rad/s] under the law (``SpeedLaw``);
    ``rub_torque`` [N m] is the friction and ploughing torque of the tips (the torque balance's
    J dOmega/dt = drive - gas Omega |Omega| - rub torque, Eq. 25). A run-down holds at min_speed."""
    kind = law.kind
    if kind == CONSTANT:
        return 0.0
    if kind == CONSTANT_DECELERATION:
        if speed <= law.min_speed and law.deceleration > 0.0:
            return 0.0
        return -law.deceleration
    if kind == EXPONENTIAL:
        return -speed / law.time_constant if speed > law.min_speed else 0.0
    if kind == TABLE:
        return table_rate(t, law.table_time, law.table_speed)
    rate = (law.drive_torque - law.gas_coefficient * speed * abs(speed) - rub_torque) / law.polar_inertia
    if speed <= law.min_speed and rate < 0.0:
        return 0.0
    return rate
