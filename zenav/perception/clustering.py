"""Moving-obstacle detection in a lidar scan: cluster what the static map does not explain.

The dynamic potential field of Section II needs obstacle positions and velocities, which a real
robot must estimate from successive scans. This module is the per-scan half: it takes the scan
points that the static map does not explain (a frame's unmapped returns,
:mod:`zenav.perception.scan_frame`), groups them by Euclidean single linkage
and fits each group a circle as seen from the sensor (centre, radius); a cluster too wide for
one obstacle but small enough to be a group of them is cut into one circle per member, and one
that two tracked obstacles share is cut between them (:mod:`zenav.perception.cluster_cuts`).
The tracker (:mod:`zenav.perception.tracking`) associates those circles over time. The
per-point loops are small numba kernels: a 720-beam scan costs tens of microseconds.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np
import numpy.typing as npt

from zenav.geometry import wrap_angle
from zenav.params import require_non_negative, require_positive
from zenav.perception.cluster_cuts import split_claimed, split_groups

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]
ClusterSettings = tuple[float, int, float, float, float]
""":class:`ClusterParams` as the kernels take them: squared link distance, min points, max
radius, group extent, piece length."""

_NO_CENTRES = np.empty((0, 2))
_NO_RADII = np.empty(0)
MAX_HALF_ANGLE = float(np.deg2rad(80.0))
"""Cap on a cluster's angular half-width: beyond it the sensor is (nearly) inside the circle."""


@dataclass(frozen=True)
class ClusterParams:
    """Clustering of the unexplained scan points.

    ``link_distance`` (m): two points closer than this belong to the same cluster (single linkage).
    ``min_points``: smaller clusters are dropped as noise.
    ``max_radius`` (m): clusters fitted a larger circle are dropped (unmapped walls, furniture),
    unless they are a *group*:
    ``group_extent`` (m): a cluster fitted a circle larger than ``max_radius`` whose points span at
    most this much (bounding-box diagonal) is a group of obstacles walking close together, which
    single linkage chains into one; it is cut into equal pieces no longer than ``piece_length``
    (m) along its outline, and each piece gets its own circle. Dropping
    it would leave the tracker blind to a group walking at the robot. 0 drops every large cluster.
    """

    link_distance: float = 0.3
    min_points: int = 3
    max_radius: float = 1.0
    group_extent: float = 2.5
    piece_length: float = 0.6

    def __post_init__(self) -> None:
        require_positive(self, "link_distance", "max_radius", "piece_length")
        require_non_negative(self, "group_extent")
        if self.min_points < 1:
            raise ValueError(f"ClusterParams.min_points must be >= 1, got {self.min_points}")

    @property
    def settings(self) -> ClusterSettings:
        """The parameters as the clustering kernels take them."""
        return (
            self.link_distance * self.link_distance, self.min_points, self.max_radius,
            self.group_extent, self.piece_length,
        )  # fmt: skip


@dataclass(frozen=True, eq=False)
class ScanClusters:
    """The clusters found in one scan, as parallel arrays ordered by their first point's index.

    ``centroids`` is the plain mean of each cluster's points, biased toward the sensor;
    ``centres`` and ``radii`` describe the circle fitted from the sensor's point of view, which
    removes that bias (:func:`arc_centroid_offset`). ``labels`` gives each input point's cluster
    index, ``-1`` for points in a dropped cluster.
    """

    centroids: FloatArray
    centres: FloatArray
    radii: FloatArray
    counts: IntArray
    labels: IntArray

    def __len__(self) -> int:
        return int(self.counts.size)


@numba.njit(cache=True)
def arc_centroid_offset(sin_half_angle: float) -> float:
    """Distance from a circle's centre to the centroid of its scan points, over the centre's range.

    A circle of radius R whose centre lies at range d subtends the half-angle b, sin(b) = R / d.
    Beams spread evenly in bearing over [-b, b] hit the near side at range
    d cos(t) - sqrt(R^2 - d^2 sin(t)^2); averaging the hit points gives the centroid at range
    d - d g(s) with g(s) = (1 - s sqrt(1 - s^2) / b) / 2 + pi s^2 / (4 b), s = sin(b).
    For a distant circle g(s) d tends to R pi / 4: the centroid is biased toward the sensor.
    """
    s = min(max(sin_half_angle, 1e-9), 1.0)
    b = np.arcsin(s)
    return 0.5 * (1.0 - s * np.sqrt(1.0 - s * s) / b) + np.pi * s * s / (4.0 * b)


def single_linkage_labels(points: npt.ArrayLike, link_distance: float) -> IntArray:
    """Euclidean single-linkage cluster labels, numbered in order of each cluster's first point.

    Consecutive points closer than ``link_distance`` are chained into segments first (beam order
    makes that the whole job for most scans); segments are then merged whenever any two of their
    points are closer than ``link_distance``. The result is exact for any point order, including
    an object split at the scan's wrap-around or by a dropped beam.
    """
    xy = np.ascontiguousarray(points, dtype=np.float64).reshape(-1, 2)
    return _link_labels(xy, link_distance * link_distance)


@numba.njit(cache=True)
def _link_labels(points: FloatArray, link2: float) -> IntArray:
    """Labels of :func:`single_linkage_labels`, for the squared link distance ``link2``."""
    n = points.shape[0]
    segment = np.zeros(n, dtype=np.int64)
    for i in range(1, n):
        dx, dy = points[i, 0] - points[i - 1, 0], points[i, 1] - points[i - 1, 1]
        segment[i] = segment[i - 1] + (dx * dx + dy * dy > link2)
    m = segment[-1] + 1 if n else 0
    bounds = np.zeros(m + 1, dtype=np.int64)
    bounds[m] = n
    for i in range(1, n):
        if segment[i] != segment[i - 1]:
            bounds[segment[i]] = i
    lo = np.full((m, 2), np.inf)
    hi = np.full((m, 2), -np.inf)
    for i in range(n):
        for c in range(2):
            lo[segment[i], c] = min(lo[segment[i], c], points[i, c])
            hi[segment[i], c] = max(hi[segment[i], c], points[i, c])
    parent = np.arange(m)
    for a in range(m):
        for b in range(a + 1, m):
            ra, rb = _root(parent, a), _root(parent, b)
            if ra != rb and _segments_touch(points, bounds, lo, hi, a, b, link2):
                parent[max(ra, rb)] = min(ra, rb)
    label_of_root = np.full(m, -1, dtype=np.int64)
    labels = np.empty(n, dtype=np.int64)
    count = 0
    for i in range(n):
        r = _root(parent, segment[i])
        if label_of_root[r] < 0:
            label_of_root[r] = count
            count += 1
        labels[i] = label_of_root[r]
    return labels


@numba.njit(cache=True)
def _segments_touch(
    points: FloatArray,
    bounds: IntArray,
    lo: FloatArray,
    hi: FloatArray,
    a: int,
    b: int,
    link2: float,
) -> bool:
    """Whether some point of segment ``a`` lies within the link distance of one of segment ``b``.

    Segments whose bounding boxes ``lo``/``hi``, grown by the link distance, do not overlap are
    rejected without looking at their points.
    """
    reach = np.sqrt(link2)
    for c in range(2):
        if lo[a, c] - reach > hi[b, c] or lo[b, c] - reach > hi[a, c]:
            return False
    for i in range(bounds[a], bounds[a + 1]):
        for j in range(bounds[b], bounds[b + 1]):
            dx, dy = points[i, 0] - points[j, 0], points[i, 1] - points[j, 1]
            if dx * dx + dy * dy <= link2:
                return True
    return False


@numba.njit(cache=True)
def _root(parent: IntArray, k: int) -> int:
    """Union-find root of ``k`` (with path halving)."""
    while parent[k] != k:
        parent[k] = parent[parent[k]]
        k = parent[k]
    return k


@numba.njit(cache=True)
def _fit_circles(
    points: FloatArray, labels: IntArray, sx: float, sy: float
) -> tuple[IntArray, FloatArray, FloatArray, FloatArray]:
    """Point count, centroid, circle centre and radius of each cluster seen from ``(sx, sy)``.

    The circle's angular half-width b is the bearing span of the cluster, widened by one beam step
    (the outermost beams fall on average half a step inside the tangents; the step is estimated as
    the span over ``count - 1``). With s = sin(b) and the centroid at range d_c, the centre lies
    on the centroid's bearing at range d = d_c / (1 - g(s)) (:func:`arc_centroid_offset`) and the
    radius is d s. This undoes the centroid's bias toward the sensor exactly for a fully visible
    circle; a partly occluded or non-circular obstacle gets a smaller, more centroid-like circle.
    """
    k = labels.max() + 1 if labels.size else 0
    counts = np.zeros(k, dtype=np.int64)
    centroids = np.zeros((k, 2))
    for i in range(labels.size):
        counts[labels[i]] += 1
        centroids[labels[i], 0] += points[i, 0]
        centroids[labels[i], 1] += points[i, 1]
    axis = np.empty(k)
    for c in range(k):
        centroids[c, 0] /= counts[c]
        centroids[c, 1] /= counts[c]
        axis[c] = np.arctan2(centroids[c, 1] - sy, centroids[c, 0] - sx)
    lo, hi = np.full(k, np.inf), np.full(k, -np.inf)
    for i in range(labels.size):
        c = labels[i]
        rel = np.arctan2(points[i, 1] - sy, points[i, 0] - sx) - axis[c]
        rel = wrap_angle(rel)
        lo[c], hi[c] = min(lo[c], rel), max(hi[c], rel)
    centres = np.empty((k, 2))
    radii = np.empty(k)
    for c in range(k):
        span = hi[c] - lo[c]
        s = np.sin(min(0.5 * (span + span / max(counts[c] - 1, 1)), MAX_HALF_ANGLE))
        scale = 1.0 / (1.0 - arc_centroid_offset(s))
        centres[c, 0] = sx + (centroids[c, 0] - sx) * scale
        centres[c, 1] = sy + (centroids[c, 1] - sy) * scale
        radii[c] = np.hypot(centres[c, 0] - sx, centres[c, 1] - sy) * s
    _least_squares_circles(points, labels, counts, centroids, centres, radii, sx, sy)
    return counts, centroids, centres, radii


FIT_MIN_POINTS = 6
"""Clusters with fewer points keep the sensor-view circle: a least-squares fit is ill-posed."""
GEOMETRIC_STEPS = 3
"""Gauss-Newton steps refining the algebraic fit to the points' geometric distances."""
FIT_RESIDUAL = 0.02
"""RMS distance (m) of the points to a least-squares circle for the fit to be believed."""


@numba.njit(cache=True)
def _least_squares_circles(
    points: FloatArray,
    labels: IntArray,
    counts: IntArray,
    centroids: FloatArray,
    centres: FloatArray,
    radii: FloatArray,
    sx: float,
    sy: float,
) -> None:
    """In place: the circle fitted to each cluster's points by least squares (Kasa's algebraic
    fit refined by Gauss-Newton on the points' distances) where it is believable: enough points, RMS
    within :data:`FIT_RESIDUAL`, centre beyond the centroid as seen from ``(sx, sy)``, sensor
    outside.

    The sensor-view circle of :func:`_fit_circles` assumes the whole near side is in view; when
    part of an obstacle is hidden or its edge is grazed, its centre slides with the part in view
    as the robot moves, and a standing obstacle looks as if it moved. The arc's own curvature does
    not depend on how much of it is seen.
    """
    k = counts.size
    normal = np.zeros((k, 3, 3))
    rhs = np.zeros((k, 3))
    for i in range(labels.size):
        c = labels[i]
        x, y = points[i, 0] - centroids[c, 0], points[i, 1] - centroids[c, 1]
        row = (x, y, 1.0)
        z = -(x * x + y * y)
        for a in range(3):
            rhs[c, a] += row[a] * z
            for b in range(3):
                normal[c, a, b] += row[a] * row[b]
    for c in range(k):
        if counts[c] < FIT_MIN_POINTS or abs(np.linalg.det(normal[c])) < 1e-12:
            continue
        a, b, d = np.linalg.solve(normal[c], rhs[c])
        r2 = 0.25 * (a * a + b * b) - d
        if not r2 > 0.0:
            continue
        cx, cy, r = centroids[c, 0] - 0.5 * a, centroids[c, 1] - 0.5 * b, math.sqrt(r2)
        for _ in range(GEOMETRIC_STEPS):  # Gauss-Newton on the distances: Kasa's fit is biased
            jtj, jtr = np.zeros((3, 3)), np.zeros(3)
            for i in range(labels.size):
                if labels[i] != c:
                    continue
                dx, dy = points[i, 0] - cx, points[i, 1] - cy
                d = max(math.hypot(dx, dy), 1e-9)
                jac = (-dx / d, -dy / d, -1.0)
                for u in range(3):
                    jtr[u] += jac[u] * (d - r)
                    for w in range(3):
                        jtj[u, w] += jac[u] * jac[w]
            if abs(np.linalg.det(jtj)) < 1e-12:
                break
            step = np.linalg.solve(jtj, jtr)
            cx, cy, r = cx - step[0], cy - step[1], r - step[2]
        out = (cx - sx) * (centroids[c, 0] - sx) + (cy - sy) * (centroids[c, 1] - sy)
        reach = (centroids[c, 0] - sx) ** 2 + (centroids[c, 1] - sy) ** 2
        if out <= reach or math.hypot(cx - sx, cy - sy) <= r:
            continue  # the centre is not behind the arc, or the sensor would be inside
        sq = 0.0
        for i in range(labels.size):
            if labels[i] == c:
                sq += (math.hypot(points[i, 0] - cx, points[i, 1] - cy) - r) ** 2
        if sq / counts[c] <= FIT_RESIDUAL * FIT_RESIDUAL:
            centres[c, 0], centres[c, 1], radii[c] = cx, cy, r


@numba.njit(cache=True)
def _clusters(
    points: FloatArray,
    sx: float,
    sy: float,
    settings: ClusterSettings,
    track_centres: FloatArray,
    track_radii: FloatArray,
) -> tuple[FloatArray, FloatArray, FloatArray, IntArray, IntArray]:
    """Link, cut clusters the tracks share, fit, cut groups and filter in one kernel: the kept
    clusters' arrays and each point's label."""
    link2, min_points, max_radius, group_extent, piece_length = settings
    labels = _link_labels(points, link2)
    linked = labels.max() + 1 if labels.size else 0
    reach = math.sqrt(link2)
    labels, _ = split_claimed(points, labels, linked, track_centres, track_radii, reach, min_points)
    counts, centroids, centres, radii = _fit_circles(points, labels, sx, sy)
    labels, cut = split_groups(points, labels, radii, max_radius, group_extent, piece_length)
    if cut:
        counts, centroids, centres, radii = _fit_circles(points, labels, sx, sy)
    new_index = np.full(counts.size, -1, dtype=np.int64)
    kept = 0
    for c in range(counts.size):
        if counts[c] >= min_points and radii[c] <= max_radius:
            new_index[c] = kept
            kept += 1
    keep = new_index >= 0
    for i in range(labels.size):
        labels[i] = new_index[labels[i]]
    return centroids[keep], centres[keep], radii[keep], counts[keep], labels


def cluster_points(
    points: npt.ArrayLike,
    sensor: tuple[float, float],
    params: ClusterParams,
    tracks: tuple[FloatArray, FloatArray] | None = None,
) -> ScanClusters:
    """Cluster map-frame scan points ``(n, 2)`` (beam order is fastest) seen from ``sensor``;
    ``tracks``, the tracked obstacles' predicted centres (m, 2) and radii (m,) at the scan, cut
    the clusters they share (:func:`~zenav.perception.cluster_cuts.split_claimed`)."""
    xy = np.ascontiguousarray(points, dtype=np.float64).reshape(-1, 2)
    centres, radii = (_NO_CENTRES, _NO_RADII) if tracks is None else tracks
    sx, sy = float(sensor[0]), float(sensor[1])
    return ScanClusters(*_clusters(xy, sx, sy, params.settings, centres, radii))
