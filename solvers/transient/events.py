"""What happens after an accepted step, on its own: contact starts and ends, the lining's wear, bearing
failure, recording every ``decimate`` steps, and divergence. Events are rows (time, kind, index,
value) of ``Recorder.events``; they are recorded, not used to stop the integration (but divergence)."""

from __future__ import annotations

import numpy as np
from numba import njit

from ..blade_kinematics import lining_cell
from .compiled import HOT, HOT_INLINE
from .lateral import bearing_force
from .linalg import copy_into

CONTACT_START, CONTACT_END, BEARING_FAILURE, DIVERGED, EULER_LOAD = 1, 2, 3, 4, 5
#: why the loop stopped (Counters.status)
RUNNING, DIVERGING, UNSTABLE = 0, 1, 2
#: a one-step growth of the disk-centre radius beyond JUMP_FACTOR times, to beyond JUMP_FLOOR [m], is a
#: numerical blow-up
JUMP_FACTOR, JUMP_FLOOR = 10.0, 1.0e-3
EVENT_KINDS = {CONTACT_START: "contact_start", CONTACT_END: "contact_end", BEARING_FAILURE: "bearing_failure",
               DIVERGED: "diverged", EULER_LOAD: "euler_load"}


@njit(**HOT_INLINE)
def add_event(events, count, t, kind, index, value):
    """Append the event (t [s], kind, index, value) at row ``count`` if there is room; the new count, which
    counts the events beyond the store's rows too (the result reports them as dropped)."""
    if count < events.shape[0]:
        events[count, 0] = t
        events[count, 1] = kind
        events[count, 2] = index
        events[count, 3] = value
    return count + 1


@njit(**HOT_INLINE)
def contact_events(t, state, events, count, euler_load):
    """A contact_start or contact_end event for each tip whose contact state changed, and an euler_load
    event the first time in a contact that its load passes the blade's rotating Euler load
    ``euler_load`` [N] (pulse buckling: the modal blade's geometric stiffness, the exact blade's own
    shape, take it from there); the new count."""
    force, in_contact = state.tips.force, state.in_contact
    for j in range(force.shape[0]):
        touching = force[j] > 0.0
        if touching != (in_contact[j] > 0):
            count = add_event(events, count, t, CONTACT_START if touching else CONTACT_END, j, force[j])
            in_contact[j] = 1 if touching else 0
            if not touching:
                state.beyond_euler[j] = 0
        if touching and force[j] > euler_load and state.beyond_euler[j] == 0:
            count = add_event(events, count, t, EULER_LOAD, j, force[j])
            state.beyond_euler[j] = 1
    return count


@njit(**HOT_INLINE)
def leave_cell(state, j):
    """Tip j leaves the lining cell it was cutting: the cell keeps the deepest incursion."""
    c = state.cut_cell[j]
    if c >= 0 and state.cut_depth[j] > state.wear[c]:
        state.wear[c] = state.cut_depth[j]
    state.cut_cell[j] = -1


@njit(**HOT_INLINE)
def update_wear(kernel, state):
    """Wear of a cut lining: tip j cutting in cell ``cut_cell[j]`` keeps its deepest incursion there in
    ``cut_depth[j]`` and leaves it in ``wear`` when it moves on (or stops cutting), so that a tip cuts
    against the groove of the blades before it, not against its own last step. The reaches and angles
    are those of the evaluation at the accepted state (in the scratch)."""
    blades, law = kernel.blades, kernel.contact
    cutting, cut_cell, cut_depth = state.tips.cutting, state.cut_cell, state.cut_depth
    reach, angle = kernel.scratch.reach, kernel.scratch.blade_angle
    for j in range(blades.count):
        if cutting[j] > 0.0:
            cell = lining_cell(angle[j], law.wear_bins)
            inc = reach[j] - law.filler_gap
            if cell != cut_cell[j]:
                leave_cell(state, j)
                cut_cell[j] = cell
                cut_depth[j] = inc
            elif inc > cut_depth[j]:
                cut_depth[j] = inc
        elif cut_cell[j] >= 0:
            leave_cell(state, j)


@njit(cache=True, inline='always')
def bearing_state(i, y, kernel, alive):
    """Bearing i's load |S (u, v) + D (u', v')| [N] (0 once failed) and its displacement |(u, v)| [m] at
    the state y."""
    n = kernel.shaft.centre.shape[1] + kernel.blades.count * kernel.blades.modes
    u, v, fx, fy = bearing_force(i, y, n, kernel.bearings)
    load = np.sqrt(fx * fx + fy * fy) if alive[i] else 0.0
    return load, np.sqrt(u * u + v * v)


@njit(**HOT_INLINE)
def bearing_checks(t, y, kernel, state, guards, rec, row, count):
    """Each bearing's load (``bearing_state``), recorded at ``row`` (none if ``row`` < 0); a bearing
    beyond its capacity fails (with ``guards.bearing_failure``): an event, of ``count`` so far. The new
    count."""
    alive, loads, peaks = state.alive, rec.bearing_load, rec.peaks
    for i in range(kernel.bearings.station.shape[0]):
        load, displacement = bearing_state(i, y, kernel, alive)
        if 0 <= row < loads.shape[0]:
            loads[row, i] = load
        peaks.bearing_load[i] = max(peaks.bearing_load[i], load)
        peaks.bearing_displacement[i] = max(peaks.bearing_displacement[i], displacement)
        if alive[i] and guards.bearing_failure and load > kernel.bearings.capacity[i]:
            alive[i] = False
            count = add_event(rec.events, count, t, BEARING_FAILURE, i, load)
    return count


@njit(**HOT_INLINE)
def sample_bearing_loads(y, kernel, state, out):
    """Each bearing's load [N] at the state y into ``out`` (``bearing_state``): a stored sample's,
    without the extremes or failures (those come from the steps, ``bearing_checks``)."""
    for i in range(out.shape[0]):
        out[i] = bearing_state(i, y, kernel, state.alive)[0]


#: a reversal of the radius counts as a turning point once it exceeds this share of the candidate extreme
#: (the steady orbit's round-off jitter is not a turning point; it moves a prominence by at most this much)
TURN_TOLERANCE = 1e-9


@njit(**HOT_INLINE)
def add_turn(peaks, radius, t, speed):
    """Store a turning point of the radius (dropped once the store is full)."""
    k = peaks.turn_count[0]
    if k < peaks.turn_radius.shape[0]:
        peaks.turn_radius[k] = radius
        peaks.turn_time[k] = t
        peaks.turn_speed[k] = speed
        peaks.turn_count[0] = k + 1


@njit(**HOT_INLINE)
def follow_turns(peaks, radius, t, speed):
    """The next sample of the disk-centre radius [m] at t [s], spin [rad/s]: extend the candidate extreme
    or, on a reversal beyond TURN_TOLERANCE, store it as a turning point and start the next."""
    cand = peaks.turn_candidate
    direction = peaks.turn_direction[0]
    margin = TURN_TOLERANCE * max(cand[0], 1e-12)
    if direction == 0:
        if abs(radius - cand[0]) > margin:
            peaks.turn_direction[0] = 1 if radius > cand[0] else -1
            cand[0], cand[1], cand[2] = radius, t, speed
        return
    if (radius - cand[0]) * direction >= 0.0:
        cand[0], cand[1], cand[2] = radius, t, speed
    elif abs(radius - cand[0]) > margin:
        add_turn(peaks, cand[0], cand[1], cand[2])
        peaks.turn_direction[0] = -direction
        cand[0], cand[1], cand[2] = radius, t, speed


@njit(**HOT_INLINE)
def track_peaks(t, y, kernel, state, peaks):
    """Take the accepted state y at t [s] into the run's extremes (``Peaks``): disk radius, total contact
    load, each tip's load and deflection, the first contact and its end, the radius' turning points."""
    tips = state.tips
    radius = disk_radius(y, kernel)
    speed = y[y.shape[0] - 1]
    load = track_loads(t, speed, tips, peaks)
    for j in range(tips.force.shape[0]):
        peaks.tip_deflection[j] = max(peaks.tip_deflection[j], abs(tips.deflection[j]))
    if radius > peaks.disk_radius[0]:
        peaks.disk_radius[0], peaks.disk_time[0], peaks.disk_speed[0] = radius, t, speed
    average = transit_average(peaks, t, load)
    if average > peaks.transit_load[0]:
        peaks.transit_load[0], peaks.transit_time[0], peaks.transit_speed[0] = average, t, speed
    if load > 0.0 and np.isnan(peaks.first_contact[0]):
        peaks.first_contact[0] = t
    if load <= 0.0 and not np.isnan(peaks.first_contact[0]) and np.isnan(peaks.first_contact_end[0]):
        peaks.first_contact_end[0] = t
    if peaks.turn_count[0] == 0:
        add_turn(peaks, radius, t, speed)
        peaks.turn_candidate[0], peaks.turn_candidate[1], peaks.turn_candidate[2] = radius, t, speed
    else:
        follow_turns(peaks, radius, t, speed)


@njit(**HOT_INLINE)
def track_loads(t, speed, tips, peaks):
    """Take the tips' loads of a state at t [s] (a step's, or an error-controlled step's midpoint, its dense
    output) into the extremes of the total contact load and of each tip's load; the total [N]."""
    load = 0.0
    for j in range(tips.force.shape[0]):
        load += tips.force[j]
        peaks.tip_load[j] = max(peaks.tip_load[j], tips.force[j])
    if load > peaks.contact_load[0]:
        peaks.contact_load[0], peaks.contact_time[0], peaks.contact_speed[0] = load, t, speed
    return load


@njit(**HOT_INLINE)
def transit_average(peaks, t, load):
    """Take this step's total contact load [N] at t [s] into the ring of the last loads and return their
    average over the window [t - window_span, t] (the blade's axial transit time 2 L / c_b [s]), the load
    taken as linear between the steps (trapezoid rule, the window's start interpolated, so that the
    window is the transit time whatever the steps, fixed or not); loads before the run's first sample
    count as zero; a ring that holds less than the window leaves its oldest part out. A window of
    length 0 returns the load itself.

    The raw peak of a tip's impact on a stiff case rises within rho c A / k (0.8 us at 1e11 N/m) and is
    set by the case's stiffness and the axial resolution; its average over one axial transit is the
    impulse the blade passes on, which neither sets (docs/paper-notes.md, "The exact blade")."""
    ring, times, span = peaks.load_window, peaks.time_window, peaks.window_span[0]
    size = ring.shape[0]
    head = (peaks.window_head[0] + 1) % size
    peaks.window_head[0] = head
    ring[head] = load
    times[head] = t
    if span <= 0.0:
        return load
    start = t - span
    total = 0.0
    i = head
    for _ in range(size - 1):
        j = (i - 1) % size
        t0, t1 = times[j], times[i]
        if t0 == -np.inf:  # before the first sample
            return total / span
        if t0 <= start:
            f_start = ring[i] + (ring[j] - ring[i]) * (t1 - start) / (t1 - t0)
            return (total + 0.5 * (f_start + ring[i]) * (t1 - start)) / span
        total += 0.5 * (ring[j] + ring[i]) * (t1 - t0)
        i = j
    return total / span


@njit(**HOT)
def close_turns(peaks, t, radius, speed):
    """End the turning points with the pending candidate and the last sample (radius [m] at t [s])."""
    cand = peaks.turn_candidate
    if peaks.turn_direction[0] != 0 and cand[1] != t:
        add_turn(peaks, cand[0], cand[1], cand[2])
    k = peaks.turn_count[0]
    if k == 0 or peaks.turn_time[k - 1] != t:
        add_turn(peaks, radius, t, speed)


@njit(**HOT_INLINE)
def record_row(t, y, tips, rec, row):
    """Store the sample (t, y, tips) at ``row`` if there is room; the next row."""
    if row >= rec.time.shape[0]:
        return row
    rec.time[row] = t
    copy_into(rec.state[row], y)
    copy_into(rec.tips.force[row], tips.force)
    copy_into(rec.tips.filler[row], tips.filler)
    copy_into(rec.tips.cutting[row], tips.cutting)
    copy_into(rec.tips.deflection[row], tips.deflection)
    copy_into(rec.tips.friction_torque[row], tips.friction_torque)
    copy_into(rec.tips.plough_torque[row], tips.plough_torque)
    return row + 1


@njit(**HOT_INLINE)
def disk_radius(y, kernel):
    """|c| [m] of the disk centre at the state y."""
    centre = kernel.shaft.centre
    cx = cy = 0.0
    for m in range(centre.shape[1]):
        cx += centre[0, m] * y[m]
        cy += centre[1, m] * y[m]
    return np.sqrt(cx * cx + cy * cy)


@njit(**HOT_INLINE)
def stop_code(y, kernel, guards, before):
    """Whether the run stops after a step, and why: 0 (RUNNING) no; 1 (DIVERGING) diverged, the disk-centre radius
    beyond the limit; 2 (UNSTABLE) numerically unstable, a non-finite state or the radius grown more than
    JUMP_FACTOR times in one step beyond JUMP_FLOOR [m] (no physical motion does that in a step of the
    transient); with the radius [m] after the step (``before``: before it)."""
    radius = disk_radius(y, kernel)
    total = 0.0
    for i in range(y.shape[0]):
        total += y[i] * 0.0  # NaN if any component is NaN or infinite
    if not np.isfinite(radius) or not np.isfinite(total):
        return UNSTABLE, radius
    if radius > JUMP_FLOOR and radius > JUMP_FACTOR * before:
        return UNSTABLE, radius
    return (DIVERGING if radius > guards.divergence_limit else RUNNING), radius
