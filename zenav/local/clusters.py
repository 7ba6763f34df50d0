"""One point per obstacle: the scan (or map) points around the robot reduced to the nearest point
of each obstacle, as the field sums one repulsion per obstacle (Eq. 11-12).

1. The points are binned by bearing around the robot, keeping the nearest per ``bearing_bin``
   (what an ideal lidar sees, so a wall seen both by the scan and in the map counts once).
2. In bearing order, consecutive points farther apart than ``gap`` start a new cluster (an
   obstacle); the last and the first close the circle.
3. Each cluster's point nearest to the robot is its representative. A cluster wider than
   ``window`` of bearing (a room, a closed corridor) keeps one point per local range minimum
   instead, so that both walls of a corridor repel.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from zenav.local.fields import FloatArray


@numba.njit(cache=True)
def cluster_representatives(
    points: FloatArray,
    cx: float,
    cy: float,
    gap: float,
    bearing_bin: float,
    window: float,
    reach: float,
) -> FloatArray:
    """One point per obstacle among the ``points`` within ``reach`` of ``(cx, cy)``, in bearing
    order: the nearest point of each cluster.

    A point represents its cluster's obstacle when no point of the same cluster within
    ``window / 2`` of bearing is nearer (ties go to the lower bin). A cluster narrower than half
    the window thus keeps exactly its nearest point; a wider one (a room, a corridor) keeps one
    per local range minimum, i.e. one per wall facing the robot.
    """
    if points.shape[0] == 0:
        return np.empty((0, 2))
    n_bins = math.ceil(2.0 * math.pi / bearing_bin)
    best = np.full(n_bins, np.inf)
    index = np.full(n_bins, -1)
    for i in range(points.shape[0]):
        dx, dy = points[i, 0] - cx, points[i, 1] - cy
        d = math.sqrt(dx * dx + dy * dy)
        if d > reach:
            continue
        b = math.floor((math.atan2(dy, dx) + math.pi) / bearing_bin) % n_bins
        if d < best[b]:
            best[b], index[b] = d, i
    bins = np.flatnonzero(index >= 0)
    m = bins.size
    if m == 0:
        return np.empty((0, 2))
    kept = np.empty((m, 2))
    for j in range(m):
        kept[j, 0], kept[j, 1] = points[index[bins[j]], 0], points[index[bins[j]], 1]
    label = np.zeros(m, dtype=np.int64)
    for j in range(1, m):
        step = math.hypot(kept[j, 0] - kept[j - 1, 0], kept[j, 1] - kept[j - 1, 1])
        label[j] = label[j - 1] + (1 if step > gap else 0)
    if math.hypot(kept[0, 0] - kept[m - 1, 0], kept[0, 1] - kept[m - 1, 1]) <= gap:
        last = label[m - 1]
        for j in range(m):
            if label[j] == last:
                label[j] = 0  # the last and first points are one obstacle
    label_of = np.full(n_bins, -1)
    for j in range(m):
        label_of[bins[j]] = label[j]
    half = min(max(1, round(0.5 * window / bearing_bin)), (n_bins - 1) // 2)
    winner = np.ones(m, dtype=np.bool_)
    for j in range(m):
        b, mine = bins[j], best[bins[j]]
        for offset in range(-half, half + 1):
            rival = (b + offset) % n_bins
            if offset == 0 or label_of[rival] != label[j]:
                continue
            if best[rival] < mine or (best[rival] == mine and rival < b):
                winner[j] = False
                break
    out = np.empty((int(winner.sum()), 2))
    n = 0
    for j in range(m):
        if winner[j]:
            out[n, 0], out[n, 1] = kept[j, 0], kept[j, 1]
            n += 1
    return out
