"""Moving-obstacle tracking from lidar scans: positions and velocities for the dynamic field.

Section II's dynamic repulsion (Eq. 19) needs each obstacle's velocity v_obs, which a real robot
is not told. :class:`ObstacleTracker` estimates it: each scan's unexplained points are clustered
into circles (:mod:`zenav.perception.clustering`), the circles are associated to tracks by a gated
optimal assignment (on centre distance; the Hungarian solver runs only when the gate leaves a
choice), and each track runs a constant-velocity Kalman filter (state x, y, vx, vy; white-noise
acceleration). A track is reported once it has ``confirm_hits`` hits and deleted after
``max_misses`` consecutive misses. Time comes only from scan stamps. The tracks live in
fixed-capacity arrays that one compiled kernel updates per scan (predict, gate, correct, prune,
spawn; the solver, when needed, runs halfway), so a scan costs little beyond its clustering.

Two obstacles closer than the link distance form one cluster; when both are tracked, it is cut
between their predicted circles (``split_shared``), and when together they are too wide for one,
into pieces (a group). Known limits: two that meet before either is tracked stay one track
until they part; after a long gap between scans, tracks may fail the gate and be re-born.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numba
import numpy as np
import numpy.typing as npt
from scipy.optimize import linear_sum_assignment

from zenav.local.types import TrackedObstacle
from zenav.params import require_positive
from zenav.perception.clustering import ClusterParams, ScanClusters, cluster_points
from zenav.perception.scan_frame import ScanFrame

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]
BoolArray = npt.NDArray[np.bool_]
TableArrays = tuple[FloatArray, FloatArray, IntArray, IntArray, IntArray, FloatArray, BoolArray]
"""A track table's arrays (:class:`_TrackTable`): x, P, ids, hits, misses, radius, confirmed."""
UpdateSettings = tuple[float, float, float, int, int]
"""Measurement variance, a new track's velocity variance, radius smoothing, confirm hits and
max misses (:class:`TrackerParams`)."""

_INFEASIBLE = 1e9
"""Assignment cost of a pair outside the gate (finite, so the solver always succeeds)."""
_INITIAL_CAPACITY = 16
"""Tracks the table has room for before its first growth."""


class StampError(ValueError):
    """A scan stamp did not increase: the tracker cannot run time backwards or stand still."""


@dataclass(frozen=True)
class TrackerParams:
    """Tracker settings; the defaults suit a 10 Hz, 0.5 deg lidar and walking-speed obstacles.

    | field | default | meaning |
    |---|---|---|
    | clustering | ClusterParams() | link distance 0.3 m, >= 3 points, radius <= 1 m, groups cut |
    | gate_distance | 0.5 m | largest predicted-to-measured centre distance for an association |
    | accel_std | 1.0 m/s^2 | process noise: std of the unmodelled acceleration |
    | measurement_std | 0.05 m | std of a measured circle centre |
    | initial_velocity_std | 1.0 m/s | velocity std of a new track (its velocity starts at 0) |
    | confirm_hits | 3 | hits after which a track is confirmed (reported) |
    | max_misses | 5 | consecutive misses after which a confirmed track is deleted |
    | radius_smoothing | 0.3 | weight of a new radius measurement in the running radius |
    | split_shared | True | cut a cluster two confirmed tracks share between them |

    A tentative (unconfirmed) track is deleted at its first miss. A confirmed track that misses
    keeps coasting on its prediction and is still reported until it is deleted.
    """

    clustering: ClusterParams = field(default_factory=ClusterParams)
    gate_distance: float = 0.5
    accel_std: float = 1.0
    measurement_std: float = 0.05
    initial_velocity_std: float = 1.0
    confirm_hits: int = 3
    max_misses: int = 5
    radius_smoothing: float = 0.3
    split_shared: bool = True

    def __post_init__(self) -> None:
        require_positive(
            self, "gate_distance", "accel_std", "measurement_std", "initial_velocity_std"
        )
        if self.confirm_hits < 1 or self.max_misses < 0:
            raise ValueError("TrackerParams needs confirm_hits >= 1 and max_misses >= 0")
        if not 0.0 < self.radius_smoothing <= 1.0:
            raise ValueError(f"radius_smoothing must be in (0, 1], got {self.radius_smoothing}")


@dataclass(frozen=True)
class Track:
    """One track's state after an update; ``obstacle`` is what a local planner consumes."""

    id: int
    position: tuple[float, float]
    velocity: tuple[float, float]
    radius: float
    hits: int
    misses: int
    confirmed: bool
    velocity_std: float = 0.0

    @property
    def obstacle(self) -> TrackedObstacle:
        return TrackedObstacle(
            self.position, self.velocity, self.radius, self.id, self.velocity_std
        )


@dataclass
class _TrackTable:
    """Every track's filter state in fixed-capacity arrays: the first ``count`` rows are the live
    tracks, in id order. Preallocated so that an update rewrites rows instead of reallocating."""

    x: FloatArray  # (capacity, 4): x, y, vx, vy
    P: FloatArray  # (capacity, 4, 4): the state covariance
    ids: IntArray
    hits: IntArray
    misses: IntArray
    radius: FloatArray
    confirmed: BoolArray
    count: int = 0

    @classmethod
    def empty(cls, capacity: int) -> _TrackTable:
        """A table with room for ``capacity`` tracks and none live."""
        return cls(
            x=np.zeros((capacity, 4)),
            P=np.zeros((capacity, 4, 4)),
            ids=np.zeros(capacity, dtype=np.int64),
            hits=np.zeros(capacity, dtype=np.int64),
            misses=np.zeros(capacity, dtype=np.int64),
            radius=np.zeros(capacity),
            confirmed=np.zeros(capacity, dtype=np.bool_),
        )

    @property
    def arrays(self) -> TableArrays:
        """The arrays, in the order the kernels take them."""
        return self.x, self.P, self.ids, self.hits, self.misses, self.radius, self.confirmed

    def reserve(self, size: int) -> None:
        """Grow the arrays (at least doubling them) until ``size`` tracks fit."""
        capacity = self.ids.size
        if size <= capacity:
            return
        grown = _TrackTable.empty(max(size, 2 * capacity))
        for f in dataclasses.fields(self):
            old = getattr(self, f.name)
            if isinstance(old, np.ndarray):
                getattr(grown, f.name)[:capacity] = old
                setattr(self, f.name, getattr(grown, f.name))


class ObstacleTracker:
    """Multi-target tracker of moving obstacles in scan frames (Section II).

    Each frame's returns that the static map does not explain are clustered (all of them, for a
    frame built without a map; clusters larger than ``clustering.max_radius`` that are not a
    group of obstacles are dropped), seen from where the scan was taken. Deterministic: same
    inputs, same tracks and ids.
    """

    def __init__(self, params: TrackerParams | None = None) -> None:
        self.params = params or TrackerParams()
        self.reset()

    def reset(self) -> None:
        """Forget every track and the last stamp; ids start again from 0."""
        self._stamp: float | None = None
        self._next_id = 0
        self._table = _TrackTable.empty(_INITIAL_CAPACITY)
        self.last_clusters: ScanClusters | None = None
        """The clusters of the latest scan (for visualisation and diagnostics)."""

    @property
    def tracks(self) -> tuple[Track, ...]:
        """Every live track, tentative ones included, in id order."""
        t = self._table
        return tuple(
            Track(
                id=int(t.ids[i]),
                position=(float(t.x[i, 0]), float(t.x[i, 1])),
                velocity=(float(t.x[i, 2]), float(t.x[i, 3])),
                radius=float(t.radius[i]),
                hits=int(t.hits[i]),
                misses=int(t.misses[i]),
                confirmed=bool(t.confirmed[i]),
                velocity_std=velocity_std(t.P[i]),
            )
            for i in range(t.count)
        )

    def update(self, frame: ScanFrame) -> tuple[TrackedObstacle, ...]:
        """Feed one scan's frame; the confirmed obstacles, in id order.

        Raises :class:`StampError` unless the frame's stamp is finite and later than the
        previous one's.
        """
        self._update(frame)
        t = self._table
        n = t.count
        rows = zip(
            t.x[:n].tolist(), t.radius[:n].tolist(), t.ids[:n].tolist(), t.P[:n], strict=True
        )
        confirmed = t.confirmed[:n].tolist()
        return tuple(
            TrackedObstacle((s[0], s[1]), (s[2], s[3]), r, i, velocity_std(P))
            for (s, r, i, P), kept in zip(rows, confirmed, strict=True)
            if kept
        )

    def update_tracks(self, frame: ScanFrame) -> tuple[Track, ...]:
        """As :meth:`update`, returning the confirmed :class:`Track` records (with their ids)."""
        self._update(frame)
        return tuple(t for t in self.tracks if t.confirmed)

    def _update(self, frame: ScanFrame) -> None:
        """One scan: detect, then predict, associate, correct, prune and spawn in one kernel.

        The tracks change only once the scan has been clustered, so a failing scan leaves them
        (and the last stamp) as they were.
        """
        stamp = frame.stamp
        if not math.isfinite(stamp) or (self._stamp is not None and not stamp > self._stamp):
            raise StampError(f"scan stamp {stamp} does not follow the previous one {self._stamp}")
        p = self.params
        t = self._table
        dt = 0.0 if self._stamp is None else stamp - self._stamp
        clusters = cluster_points(frame.unmapped, frame.origin, p.clustering, self._predicted(dt))
        self.last_clusters = clusters
        t.reserve(t.count + len(clusters))
        centres, radii = clusters.centres, clusters.radii
        update = (
            p.measurement_std**2, p.initial_velocity_std**2, p.radius_smoothing, p.confirm_hits,
            p.max_misses,
        )  # fmt: skip
        arrays = t.arrays
        count, next_id, cost = _track_scan(
            arrays, t.count, self._next_id, dt, p.accel_std**2, p.gate_distance, centres, radii,
            update,
        )  # fmt: skip
        if count < 0:  # the gate leaves a choice: solve the assignment, then finish the update
            matches = _gated_matches(cost)
            count, next_id = _correct_prune_spawn(
                arrays, t.count, self._next_id, matches, centres, radii, update
            )
        self._stamp, t.count, self._next_id = stamp, count, next_id

    def _predicted(self, dt: float) -> tuple[FloatArray, FloatArray] | None:
        """The confirmed tracks' centres predicted ``dt`` on and their radii, for the clustering
        to cut the clusters they share (None with ``split_shared`` off)."""
        if not self.params.split_shared:
            return None
        t = self._table
        confirmed = t.confirmed[: t.count]
        state = t.x[: t.count][confirmed]
        return state[:, :2] + dt * state[:, 2:], t.radius[: t.count][confirmed]


def velocity_std(P: FloatArray) -> float:
    """The standard deviation (m/s) of a track's velocity along its most uncertain axis: the
    square root of the larger eigenvalue of the velocity block of its covariance ``P`` (4, 4)."""
    a, b, d = float(P[2, 2]), float(P[2, 3]), float(P[3, 3])
    return math.sqrt(max(0.5 * (a + d) + math.hypot(0.5 * (a - d), b), 0.0))


def _gated_assignment(a: FloatArray, b: FloatArray, gate: float) -> tuple[IntArray, IntArray]:
    """Rows of ``a`` and of ``b`` (positions in their first two columns) paired by the optimal
    assignment on centre distance, pairs farther than ``gate`` left out (:func:`_gated_matches`)."""
    match = _gated_matches(_gated_cost(a, b, gate))
    rows = np.flatnonzero(match >= 0)
    return rows, match[rows]


def _gated_matches(cost: FloatArray) -> IntArray:
    """Each row's column in the optimal assignment of the gated ``cost`` (:func:`_gated_cost`),
    -1 for a row left unpaired or paired only beyond the gate.

    The solver runs only when the gate leaves a choice (:func:`_forced_matches`).
    """
    match, forced = _forced_matches(cost)
    if not forced:
        rows, cols = linear_sum_assignment(cost)
        inside = cost[rows, cols] < _INFEASIBLE
        match[rows[inside]] = cols[inside]
    return match


@numba.njit(cache=True)
def _forced_matches(cost: FloatArray) -> tuple[IntArray, bool]:
    """The gated assignment of ``cost`` where it needs no solver, and whether it did not.

    With one row or one column, the optimum is the least feasible entry (the first of equals).
    Otherwise, when no row and no column has two entries within the gate, the optimum pairs
    every feasible entry: any other assignment pays ``_INFEASIBLE`` at least once more. Else the
    rows are all -1 and the flag is false.
    """
    rows, cols = cost.shape
    match = np.full(rows, -1, dtype=np.int64)
    if rows <= 1 or cols <= 1:
        if cost.size:
            k = np.argmin(cost.ravel())
            if cost.ravel()[k] < _INFEASIBLE:
                match[k // cols] = k % cols
        return match, True
    taken = np.zeros(cols, dtype=np.bool_)
    for i in range(rows):
        for j in range(cols):
            if cost[i, j] < _INFEASIBLE:
                if match[i] >= 0 or taken[j]:
                    match[:] = -1
                    return match, False
                match[i] = j
                taken[j] = True
    return match, True


@numba.njit(cache=True)
def _gated_cost(a: FloatArray, b: FloatArray, gate: float) -> FloatArray:
    """Distances between the rows' positions, ``_INFEASIBLE`` beyond ``gate``."""
    cost = np.empty((a.shape[0], b.shape[0]))
    for i in range(a.shape[0]):
        for j in range(b.shape[0]):
            d = np.hypot(a[i, 0] - b[j, 0], a[i, 1] - b[j, 1])
            cost[i, j] = d if d <= gate else _INFEASIBLE
    return cost


@numba.njit(cache=True)
def _track_scan(
    arrays: TableArrays,
    n: int,
    next_id: int,
    dt: float,
    accel_var: float,
    gate: float,
    centres: FloatArray,
    radii: FloatArray,
    update: UpdateSettings,
) -> tuple[int, int, FloatArray]:
    """One scan's tracking in place on the first ``n`` tracks of ``arrays``: predict over ``dt``,
    gate against the clusters (``centres``, ``radii``), then :func:`_correct_prune_spawn`.

    Returns the new track count, the next id and the gated cost. When the gate leaves a choice
    (:func:`_forced_matches`) only the prediction is done and the count is -1: the caller solves
    the assignment of the cost and runs :func:`_correct_prune_spawn` itself.
    """
    x, P = arrays[0], arrays[1]
    _cv_predict(x[:n], P[:n], dt, accel_var)
    cost = _gated_cost(x[:n], centres, gate)
    match, forced = _forced_matches(cost)
    if not forced:
        return -1, next_id, cost
    count, next_id = _correct_prune_spawn(arrays, n, next_id, match, centres, radii, update)
    return count, next_id, cost


@numba.njit(cache=True)
def _cv_predict(x: FloatArray, P: FloatArray, dt: float, accel_var: float) -> None:
    """In place: x <- F x and P <- F P F^T + Q for the states (x, y, vx, vy).

    F adds dt times the velocity to the position; Q = accel_var G G^T with G = [dt^2/2, dt] per
    axis is the discrete white-noise acceleration covariance.
    """
    g = np.array([0.5 * dt * dt, dt])
    for t in range(x.shape[0]):
        for i in range(2):
            x[t, i] += dt * x[t, i + 2]
            for j in range(4):
                P[t, i, j] += dt * P[t, i + 2, j]
        for i in range(4):
            for j in range(2):
                P[t, i, j] += dt * P[t, i, j + 2]
        for i in range(4):
            for j in range(4):
                if i % 2 == j % 2:
                    P[t, i, j] += accel_var * g[i // 2] * g[j // 2]


@numba.njit(cache=True)
def _correct_prune_spawn(
    arrays: TableArrays,
    n: int,
    next_id: int,
    match: IntArray,
    centres: FloatArray,
    radii: FloatArray,
    update: UpdateSettings,
) -> tuple[int, int]:
    """In place on ``arrays``, whose first ``n`` tracks are ``match``ed to the clusters
    (``centres``, ``radii``); returns the new track count and next id.

    A matched track gets its cluster (Kalman update, running radius, one more hit, misses reset),
    the others one more miss. Tentative tracks that missed and confirmed ones past their miss
    limit are deleted (the rest keep their order); each unmatched cluster then starts a tentative
    track at rest, and tracks with enough hits are confirmed (``update`` holds the settings). The
    arrays must have room for the spawned tracks.
    """
    x, P, ids, hits, misses, radius, confirmed = arrays
    meas_var, velocity_var, alpha, confirm_hits, max_misses = update
    taken = np.zeros(centres.shape[0], dtype=np.bool_)
    for t in range(n):
        misses[t] += 1
        c = match[t]
        if c >= 0:
            _cv_correct(x[t], P[t], centres[c, 0], centres[c, 1], meas_var)
            radius[t] += alpha * (radii[c] - radius[t])
            hits[t] += 1
            misses[t] = 0
            taken[c] = True
    kept = 0
    for t in range(n):
        if misses[t] <= (max_misses if confirmed[t] else 0):
            x[kept], P[kept], ids[kept] = x[t], P[t], ids[t]
            hits[kept], misses[kept] = hits[t], misses[t]
            radius[kept], confirmed[kept] = radius[t], confirmed[t]
            kept += 1
    for c in range(centres.shape[0]):
        if not taken[c]:
            x[kept, :2], x[kept, 2:] = centres[c], 0.0
            P[kept] = 0.0
            for i in range(4):
                P[kept, i, i] = meas_var if i < 2 else velocity_var
            ids[kept], hits[kept], misses[kept] = next_id, 1, 0
            radius[kept], confirmed[kept] = radii[c], False
            next_id += 1
            kept += 1
    for t in range(kept):
        confirmed[t] = confirmed[t] or hits[t] >= confirm_hits
    return kept, next_id


@numba.njit(cache=True)
def _cv_correct(x: FloatArray, P: FloatArray, zx: float, zy: float, meas_var: float) -> None:
    """In place: Kalman update of one state ``x`` (4,) and covariance ``P`` (4, 4) with the
    position measurement ``(zx, zy)`` (H = [I 0])."""
    a, b = P[0, 0] + meas_var, P[0, 1]
    c, d = P[1, 0], P[1, 1] + meas_var
    det = a * d - b * c
    gain = np.empty((4, 2))
    for i in range(4):
        gain[i, 0] = (P[i, 0] * d - P[i, 1] * c) / det
        gain[i, 1] = (P[i, 1] * a - P[i, 0] * b) / det
    e0, e1 = zx - x[0], zy - x[1]
    top = P[:2, :].copy()
    for i in range(4):
        x[i] += gain[i, 0] * e0 + gain[i, 1] * e1
        for j in range(4):
            P[i, j] -= gain[i, 0] * top[0, j] + gain[i, 1] * top[1, j]
    for i in range(4):
        for j in range(i):
            P[i, j] = P[j, i] = 0.5 * (P[i, j] + P[j, i])


def truth_errors(
    obstacles: Sequence[TrackedObstacle],
    true_positions: npt.ArrayLike,
    true_velocities: npt.ArrayLike,
    max_distance: float = 1.0,
) -> tuple[FloatArray, FloatArray]:
    """Per true obstacle, the position (m) and velocity (m/s) error of its tracked obstacle.

    Tracked and true obstacles are paired by an optimal assignment on centre distance, within
    ``max_distance``; a true obstacle left without a partner gets NaN. Call it once per step with
    the simulator's ground truth to get per-step errors (e.g. ``np.nanmedian`` over a run).
    """
    truth = np.asarray(true_positions, dtype=np.float64).reshape(-1, 2)
    truth_v = np.asarray(true_velocities, dtype=np.float64).reshape(-1, 2)
    pos_err = np.full(truth.shape[0], np.nan)
    vel_err = np.full(truth.shape[0], np.nan)
    if not obstacles or truth.shape[0] == 0:
        return pos_err, vel_err
    est = np.array([o.position for o in obstacles], dtype=np.float64)
    est_v = np.array([o.velocity for o in obstacles], dtype=np.float64)
    rows, cols = _gated_assignment(truth, est, max_distance)
    pos_err[rows] = np.hypot(*(truth[rows] - est[cols]).T)
    vel_err[rows] = np.hypot(*(truth_v[rows] - est_v[cols]).T)
    return pos_err, vel_err
