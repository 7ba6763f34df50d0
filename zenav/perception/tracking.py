"""Moving-obstacle tracking from lidar scans: positions and velocities for the dynamic field.

Section II's dynamic repulsion (Eq. 19) needs each obstacle's velocity v_obs, which a real robot
is not told. :class:`ObstacleTracker` estimates it: each scan's unexplained points are clustered
into circles (:mod:`zenav.perception.clustering`), the circles are associated to tracks by a gated
optimal assignment (Hungarian, on centre distance), and each track runs a constant-velocity Kalman
filter (state x, y, vx, vy; white-noise acceleration). A track is reported once it has
``confirm_hits`` hits and deleted after ``max_misses`` consecutive misses. Time comes only from
scan stamps.

Known limits: two obstacles closer than the link distance form one cluster (one track is fed,
the other coasts); after a long gap between scans, tracks may fail the gate and be re-born.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numba
import numpy as np
import numpy.typing as npt
from scipy.optimize import linear_sum_assignment

from zenav.grid import OccupancyGrid
from zenav.local.types import Pose2D, TrackedObstacle
from zenav.params import require_positive
from zenav.perception.clustering import (
    ClusterParams,
    ScanClusters,
    StaticMapFilter,
    detect_obstacles,
)

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]

_INFEASIBLE = 1e9
"""Assignment cost of a pair outside the gate (finite, so the solver always succeeds)."""


class StampError(ValueError):
    """A scan stamp did not increase: the tracker cannot run time backwards or stand still."""


@dataclass(frozen=True)
class TrackerParams:
    """Tracker settings; the defaults suit a 10 Hz, 0.5 deg lidar and walking-speed obstacles.

    | field | default | meaning |
    |---|---|---|
    | static_tolerance_cells | 2.0 | a point within this many cells of an occupied cell is static |
    | occupied_threshold | 65 | occupancy (%) at which a map cell counts as occupied |
    | clustering | ClusterParams() | link distance 0.3 m, >= 3 points, radius <= 1 m |
    | gate_distance | 0.5 m | largest predicted-to-measured centre distance for an association |
    | accel_std | 1.0 m/s^2 | process noise: std of the unmodelled acceleration |
    | measurement_std | 0.05 m | std of a measured circle centre |
    | initial_velocity_std | 1.0 m/s | velocity std of a new track (its velocity starts at 0) |
    | confirm_hits | 3 | hits after which a track is confirmed (reported) |
    | max_misses | 5 | consecutive misses after which a confirmed track is deleted |
    | radius_smoothing | 0.3 | weight of a new radius measurement in the running radius |

    A tentative (unconfirmed) track is deleted at its first miss. A confirmed track that misses
    keeps coasting on its prediction and is still reported until it is deleted.
    """

    static_tolerance_cells: float = 2.0
    occupied_threshold: int = 65
    clustering: ClusterParams = field(default_factory=ClusterParams)
    gate_distance: float = 0.5
    accel_std: float = 1.0
    measurement_std: float = 0.05
    initial_velocity_std: float = 1.0
    confirm_hits: int = 3
    max_misses: int = 5
    radius_smoothing: float = 0.3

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

    @property
    def obstacle(self) -> TrackedObstacle:
        return TrackedObstacle(position=self.position, velocity=self.velocity, radius=self.radius)


class ObstacleTracker:
    """Multi-target tracker of moving obstacles in map-frame lidar points (Section II).

    ``grid`` is the static map whose explained points are ignored; without one every point is
    clustered (clusters larger than ``clustering.max_radius`` are still dropped). The sensor is
    assumed at the robot pose's position. Deterministic: same inputs, same tracks and ids.
    """

    def __init__(
        self, grid: OccupancyGrid | None = None, params: TrackerParams | None = None
    ) -> None:
        self.params = params or TrackerParams()
        self.static_filter = (
            None
            if grid is None
            else StaticMapFilter(
                grid, self.params.static_tolerance_cells, self.params.occupied_threshold
            )
        )
        self.reset()

    def reset(self) -> None:
        """Forget every track and the last stamp; ids start again from 0."""
        self._stamp: float | None = None
        self._next_id = 0
        self._x: FloatArray = np.zeros((0, 4))
        self._P: FloatArray = np.zeros((0, 4, 4))
        self._ids: IntArray = np.zeros(0, dtype=np.int64)
        self._hits: IntArray = np.zeros(0, dtype=np.int64)
        self._misses: IntArray = np.zeros(0, dtype=np.int64)
        self._radius: FloatArray = np.zeros(0)
        self._confirmed = np.zeros(0, dtype=np.bool_)
        self.last_clusters: ScanClusters | None = None
        """The clusters of the latest scan (for visualisation and diagnostics)."""

    @property
    def tracks(self) -> tuple[Track, ...]:
        """Every live track, tentative ones included, in id order."""
        return tuple(
            Track(
                id=int(self._ids[i]),
                position=(float(self._x[i, 0]), float(self._x[i, 1])),
                velocity=(float(self._x[i, 2]), float(self._x[i, 3])),
                radius=float(self._radius[i]),
                hits=int(self._hits[i]),
                misses=int(self._misses[i]),
                confirmed=bool(self._confirmed[i]),
            )
            for i in range(self._ids.size)
        )

    def update(
        self, stamp: float, points: npt.ArrayLike, robot_pose: Pose2D
    ) -> tuple[TrackedObstacle, ...]:
        """Feed one scan's map-frame points ``(n, 2)``; the confirmed obstacles, in id order.

        Raises :class:`StampError` unless ``stamp`` is finite and later than the previous scan's.
        """
        self._update(stamp, points, robot_pose)
        x, radius = self._x, self._radius
        return tuple(
            TrackedObstacle(
                position=(float(x[i, 0]), float(x[i, 1])),
                velocity=(float(x[i, 2]), float(x[i, 3])),
                radius=float(radius[i]),
            )
            for i in np.flatnonzero(self._confirmed)
        )

    def update_tracks(
        self, stamp: float, points: npt.ArrayLike, robot_pose: Pose2D
    ) -> tuple[Track, ...]:
        """As :meth:`update`, returning the confirmed :class:`Track` records (with their ids)."""
        self._update(stamp, points, robot_pose)
        return tuple(t for t in self.tracks if t.confirmed)

    def _update(self, stamp: float, points: npt.ArrayLike, robot_pose: Pose2D) -> None:
        """One scan: predict, detect, associate, correct, prune and spawn."""
        if not np.isfinite(stamp) or (self._stamp is not None and not stamp > self._stamp):
            raise StampError(f"scan stamp {stamp} does not follow the previous one {self._stamp}")
        if self._stamp is not None and self._ids.size:
            self._predict(stamp - self._stamp)
        self._stamp = stamp
        sensor = (robot_pose.x, robot_pose.y)
        clusters = detect_obstacles(points, sensor, self.params.clustering, self.static_filter)
        self.last_clusters = clusters
        if self._ids.size == 0 and len(clusters) == 0:
            return
        p = self.params
        rows, cols = _gated_assignment(self._x, clusters.centres, p.gate_distance)
        _record_hits(
            self._x, self._P, self._radius, self._hits, self._misses, rows,
            clusters.centres[cols], clusters.radii[cols], p.measurement_std**2, p.radius_smoothing,
        )  # fmt: skip
        self._prune()
        if cols.size < len(clusters):
            unmatched = np.ones(len(clusters), dtype=np.bool_)
            unmatched[cols] = False
            self._spawn(clusters.centres[unmatched], clusters.radii[unmatched])
        self._confirmed |= self._hits >= self.params.confirm_hits

    def _predict(self, dt: float) -> None:
        """Constant-velocity prediction of every track over ``dt`` seconds."""
        _cv_predict(self._x, self._P, dt, self.params.accel_std**2)

    def _prune(self) -> None:
        """Delete tentative tracks that missed and confirmed ones past ``max_misses``."""
        keep = self._misses <= np.where(self._confirmed, self.params.max_misses, 0)
        if keep.all():
            return
        self._x, self._P, self._ids = self._x[keep], self._P[keep], self._ids[keep]
        self._hits, self._misses = self._hits[keep], self._misses[keep]
        self._radius, self._confirmed = self._radius[keep], self._confirmed[keep]

    def _spawn(self, centres: FloatArray, radii: FloatArray) -> None:
        """Start a tentative track, at rest with a wide velocity prior, per unmatched cluster."""
        n = centres.shape[0]
        if n == 0:
            return
        p = self.params
        x = np.column_stack((centres, np.zeros((n, 2))))
        P0 = np.diag([p.measurement_std**2] * 2 + [p.initial_velocity_std**2] * 2)
        ids = self._next_id + np.arange(n, dtype=np.int64)
        self._next_id += n
        self._x = np.concatenate((self._x, x))
        self._P = np.concatenate((self._P, np.broadcast_to(P0, (n, 4, 4))))
        self._ids = np.concatenate((self._ids, ids))
        self._hits = np.concatenate((self._hits, np.ones(n, dtype=np.int64)))
        self._misses = np.concatenate((self._misses, np.zeros(n, dtype=np.int64)))
        self._radius = np.concatenate((self._radius, radii))
        self._confirmed = np.concatenate((self._confirmed, np.zeros(n, dtype=np.bool_)))


def _gated_assignment(a: FloatArray, b: FloatArray, gate: float) -> tuple[IntArray, IntArray]:
    """Rows of ``a`` and of ``b`` (positions in their first two columns) paired by the optimal
    assignment on centre distance, pairs farther than ``gate`` left out.

    With one row on either side the optimum is the closest pair, found without the solver.
    """
    cost = _gated_cost(a, b, gate)
    if min(cost.shape) <= 1:
        return _closest_pair(cost)
    rows, cols = linear_sum_assignment(cost)
    inside = cost[rows, cols] < _INFEASIBLE
    return rows[inside].astype(np.int64), cols[inside].astype(np.int64)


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
def _closest_pair(cost: FloatArray) -> tuple[IntArray, IntArray]:
    """The optimal assignment of a one-row or one-column ``cost``: its least feasible entry."""
    rows, cols = np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    if cost.size == 0:
        return rows, cols
    k = np.argmin(cost.ravel())
    if cost.ravel()[k] >= _INFEASIBLE:
        return rows, cols
    n = cost.shape[1]
    return np.array([k // n], dtype=np.int64), np.array([k % n], dtype=np.int64)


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
def _record_hits(
    x: FloatArray,
    P: FloatArray,
    radius: FloatArray,
    hits: IntArray,
    misses: IntArray,
    rows: IntArray,
    centres: FloatArray,
    radii: FloatArray,
    meas_var: float,
    alpha: float,
) -> None:
    """In place: tracks ``rows`` get their measurement (Kalman update, running radius with weight
    ``alpha``, one more hit, misses reset); every other track one more miss."""
    _cv_correct(x, P, rows, centres, meas_var)
    for t in range(misses.size):
        misses[t] += 1
    for k in range(rows.size):
        t = rows[k]
        radius[t] += alpha * (radii[k] - radius[t])
        hits[t] += 1
        misses[t] = 0


@numba.njit(cache=True)
def _cv_correct(
    x: FloatArray, P: FloatArray, rows: IntArray, z: FloatArray, meas_var: float
) -> None:
    """In place: Kalman update of states ``rows`` with position measurements ``z`` (H = [I 0])."""
    for k in range(rows.size):
        t = rows[k]
        a, b = P[t, 0, 0] + meas_var, P[t, 0, 1]
        c, d = P[t, 1, 0], P[t, 1, 1] + meas_var
        det = a * d - b * c
        gain = np.empty((4, 2))
        for i in range(4):
            gain[i, 0] = (P[t, i, 0] * d - P[t, i, 1] * c) / det
            gain[i, 1] = (P[t, i, 1] * a - P[t, i, 0] * b) / det
        e0, e1 = z[k, 0] - x[t, 0], z[k, 1] - x[t, 1]
        top = P[t, :2, :].copy()
        for i in range(4):
            x[t, i] += gain[i, 0] * e0 + gain[i, 1] * e1
            for j in range(4):
                P[t, i, j] -= gain[i, 0] * top[0, j] + gain[i, 1] * top[1, j]
        for i in range(4):
            for j in range(i):
                P[t, i, j] = P[t, j, i] = 0.5 * (P[t, i, j] + P[t, j, i])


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
