"""Cuts of a cluster that is more than one obstacle: a group chained by single linkage, and a
cluster two tracked obstacles share (:mod:`zenav.perception.clustering` calls both).

*Groups* (:func:`split_groups`): a cluster fitted a circle larger than ``max_radius`` whose
points span at most ``group_extent`` is people walking close together; it is cut into equal
pieces along its outline.

*Shared clusters* (:func:`split_claimed`): two walkers passing within the link distance of each
other are chained into one cluster, and one circle fitted round both feeds one of their tracks:
its radius swells, its velocity swings off to the merged centre's, and the other track coasts.
A cluster is *claimed* by a track when at least ``min_points`` of its points lie within
``reach`` of that track's predicted circle and nearer it than any other's; one claimed by two
tracks whose circles keep apart (two bodies, not one tracked twice) is cut, each point going to
the nearest claimant's circle, so each track is fed by its own obstacle's returns.
"""

from __future__ import annotations

import math

import numba
import numpy as np
import numpy.typing as npt

FloatArray = npt.NDArray[np.float64]
IntArray = npt.NDArray[np.int64]


@numba.njit(cache=True)
def split_groups(
    points: FloatArray,
    labels: IntArray,
    radii: FloatArray,
    max_radius: float,
    group_extent: float,
    piece_length: float,
) -> tuple[IntArray, bool]:
    """Labels with each group (the module docstring) cut into equal pieces along its
    outline (:func:`_outline`), renumbered by first point; and whether any cluster was cut."""
    k = radii.size
    lo, hi = np.full((k, 2), np.inf), np.full((k, 2), -np.inf)
    for i in range(labels.size):
        for c in range(2):
            lo[labels[i], c] = min(lo[labels[i], c], points[i, c])
            hi[labels[i], c] = max(hi[labels[i], c], points[i, c])
    group = np.zeros(k, dtype=np.bool_)
    for c in range(k):
        span = math.hypot(hi[c, 0] - lo[c, 0], hi[c, 1] - lo[c, 1])
        group[c] = radii[c] > max_radius and span <= group_extent
    if not group.any():
        return labels, False
    along = np.zeros(labels.size)  # path length along each group's outline
    total = np.zeros(k)
    by_cluster = np.argsort(labels, kind="mergesort")  # beam order within each cluster
    begin = 0
    while begin < labels.size:
        c, end = labels[by_cluster[begin]], begin
        while end < labels.size and labels[by_cluster[end]] == c:
            end += 1
        if group[c]:
            _outline(points, by_cluster[begin:end], along, total, c)
        begin = end
    first = np.zeros(k, dtype=np.int64)  # a group's pieces are numbered from k up
    pieces = np.ones(k, dtype=np.int64)
    fresh = k
    for c in range(k):
        if group[c]:
            first[c], pieces[c] = fresh, max(math.ceil(total[c] / piece_length), 1)
            fresh += pieces[c]
    raw = labels.copy()
    for i in range(labels.size):
        c = labels[i]
        if group[c]:
            raw[i] = first[c] + min(int(along[i] / total[c] * pieces[c]), pieces[c] - 1)
    return _by_first_point(raw, fresh), True


@numba.njit(cache=True)
def _outline(
    points: FloatArray, members: IntArray, along: FloatArray, total: FloatArray, c: int
) -> None:
    """In place: each of cluster ``c``'s ``members`` (point indices in beam order) gets its path
    length along the outline, and ``total[c]`` the whole length. The outline starts after the
    widest step between beam-order neighbours, wrapping round: its two ends, or the scan's seam
    when the cluster straddles it (beam 0 follows the last beam)."""
    m = members.size
    widest, cut = -1.0, 0
    for a in range(m):
        i, j = members[a], members[(a + 1) % m]
        step = math.hypot(points[j, 0] - points[i, 0], points[j, 1] - points[i, 1])
        if step > widest:
            widest, cut = step, a
    length = 0.0
    prev = members[(cut + 1) % m]
    for a in range(m):
        i = members[(cut + 1 + a) % m]
        length += math.hypot(points[i, 0] - points[prev, 0], points[i, 1] - points[prev, 1])
        along[i], prev = length, i
    total[c] = length


@numba.njit(cache=True)
def split_claimed(
    points: FloatArray,
    labels: IntArray,
    clusters: int,
    centres: FloatArray,
    radii: FloatArray,
    reach: float,
    min_points: int,
) -> tuple[IntArray, bool]:
    """Labels with each of the ``clusters`` claimed by two apart tracks (predicted ``centres``
    (m, 2) and ``radii`` (m,)) cut among its claimants, each point to the nearest, renumbered
    by first point; and whether any cluster was cut."""
    m = radii.size
    if m < 2 or labels.size == 0:
        return labels, False
    votes = np.zeros((clusters, m), dtype=np.int64)
    for i in range(labels.size):
        best, arg = np.inf, 0
        for j in range(m):
            gap = math.hypot(points[i, 0] - centres[j, 0], points[i, 1] - centres[j, 1]) - radii[j]
            if gap < best:
                best, arg = gap, j
        if best <= reach:
            votes[labels[i], arg] += 1
    claimed = votes >= min_points
    cut = np.zeros(clusters, dtype=np.bool_)
    for c in range(clusters):
        for a in range(m):
            for b in range(a + 1, m):
                if claimed[c, a] and claimed[c, b]:
                    apart = math.hypot(centres[a, 0] - centres[b, 0], centres[a, 1] - centres[b, 1])
                    cut[c] |= apart >= radii[a] + radii[b]
    if not cut.any():
        return labels, False
    raw = labels.copy()  # a cut cluster's parts are numbered from ``clusters`` up, per claimant
    for i in range(labels.size):
        c = labels[i]
        if cut[c]:
            best, arg = np.inf, 0
            for j in range(m):
                gap = math.hypot(points[i, 0] - centres[j, 0], points[i, 1] - centres[j, 1])
                if claimed[c, j] and gap - radii[j] < best:
                    best, arg = gap - radii[j], j
            raw[i] = clusters + c * m + arg
    return _by_first_point(raw, clusters + clusters * m), True


@numba.njit(cache=True)
def _by_first_point(raw: IntArray, size: int) -> IntArray:
    """The labels ``raw`` (each below ``size``) renumbered 0, 1, ... in order of first point."""
    order = np.full(size, -1, dtype=np.int64)
    out = np.empty(raw.size, dtype=np.int64)
    count = 0
    for i in range(raw.size):
        if order[raw[i]] < 0:
            order[raw[i]] = count
            count += 1
        out[i] = order[raw[i]]
    return out
