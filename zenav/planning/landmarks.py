"""Landmark lower bounds for the grid searches (ALT: A*, landmarks and the triangle inequality).

For a landmark cell L and exact distances d(L, .) on the binary grid, the triangle inequality
gives ``|d(L, goal) - d(L, n)| <= d(n, goal)``. Their maximum over the landmarks, and the octile
distance, is an admissible and consistent heuristic (Goldberg and Harrison 2005) that sees the
obstacles the octile distance ignores: on a cluttered map A* and JPS expand a fraction of the
nodes. It stays admissible when cells are blocked (distances only grow) and for cost-aware
plans (steps only cost more), so it is built once per map: one Dijkstra search per landmark,
landmarks picked farthest-first. Distances are kept exact as counts of straight and diagonal
steps (``uint16`` pairs: 4 bytes per landmark and cell). Landmarks measured with a cost weight
(``weighted``) bound cost-aware plans of at least that weight better; their distances are
float64 (8 bytes per landmark and cell, -1 where not reached), and as a step costs the cell it
enters, the grid is directed: only ``d(L, goal) - d(L, n) <= d(n, goal)`` holds.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numba
import numpy as np
import numpy.typing as npt

from zenav.planning.open_list import CLOSED

Landmarks = npt.NDArray[np.uint16] | npt.NDArray[np.float64]
"""(cells, landmarks, 2) uint16: straight and diagonal steps from each landmark, ``UNREACHED``
where the landmark cannot reach the cell; or (cells, landmarks, 1) float64: weighted distances,
-1 where not reached. Empty (0 cells): no landmark bounds."""
NO_LANDMARKS: Landmarks = np.empty((0, 0, 2), dtype=np.uint16)
Search = tuple[npt.NDArray[np.int32], npt.NDArray[np.uint8], npt.NDArray[np.float64]]
"""A finished search's parent, state and g arrays."""
UNREACHED = 65535
MAX_STEPS = UNREACHED - 1


@numba.njit(cache=True, inline="always")
def landmark_bound(
    landmarks: Landmarks, node: int, goal_steps: npt.NDArray[np.float64], h: float
) -> float:
    """``h`` raised to the best landmark bound of ``node`` (``goal_steps``: the goal's steps as
    floats, a landmark that cannot reach the goal marked by a negative count)."""
    weighted = landmarks.shape[2] == 1
    for k in range(goal_steps.shape[0]):
        if goal_steps[k, 0] >= 0.0:
            if weighted:  # one-sided: a weighted grid is directed (a step costs its target cell)
                h = max(h, goal_steps[k, 0] - landmarks[node, k, 0])
            else:
                straight = goal_steps[k, 0] - landmarks[node, k, 0]
                diagonal = goal_steps[k, 1] - landmarks[node, k, 1]
                h = max(h, abs(straight + diagonal * math.sqrt(2.0)))
    return h


@numba.njit(cache=True)
def goal_steps(landmarks: Landmarks, goal: int) -> npt.NDArray[np.float64]:
    """The goal's steps from each landmark as floats, -1 where it is not reached."""
    out = np.empty((landmarks.shape[1], 2), dtype=np.float64)
    weighted = landmarks.shape[2] == 1
    for k in range(landmarks.shape[1]):
        value = landmarks[goal, k, 0]
        reached = value >= 0 if weighted else value != UNREACHED
        out[k, 0] = value if reached else -1.0
        out[k, 1] = 0.0 if weighted or not reached else landmarks[goal, k, 1]
    return out


@numba.njit(cache=True, nogil=True)
def _step_counts(
    parent: npt.NDArray[np.int32],
    state: npt.NDArray[np.uint8],
    width: int,
    out: npt.NDArray[np.uint16],
) -> bool:
    """Fill ``out`` (cells, 2) with the straight and diagonal steps of each closed cell's path in
    the search tree ``parent``; False if a count does not fit in ``MAX_STEPS``."""
    n = parent.size
    done = np.zeros(n, dtype=np.bool_)
    chain = np.empty(n, dtype=np.int64)
    for cell in range(n):
        if state[cell] != CLOSED:
            out[cell, 0] = out[cell, 1] = UNREACHED
            continue
        depth, node = 0, cell
        while not done[node] and parent[node] >= 0:
            chain[depth] = node
            depth += 1
            node = parent[node]
        if not done[node]:  # the root
            out[node, 0] = out[node, 1] = 0
            done[node] = True
        for i in range(depth - 1, -1, -1):
            child = chain[i]
            up = parent[child]
            diagonal = abs(child - up) != 1 and abs(child - up) != width
            straight_steps = out[up, 0] + (0 if diagonal else 1)
            diagonal_steps = out[up, 1] + (1 if diagonal else 0)
            if max(straight_steps, diagonal_steps) > MAX_STEPS:
                return False
            out[child, 0], out[child, 1] = straight_steps, diagonal_steps
            done[child] = True
    return True


def build_landmarks(
    traversable: npt.NDArray[np.bool_],
    width: int,
    count: int,
    dijkstra: Callable[[int], Search],
    weighted: bool = False,
) -> Landmarks:
    """``count`` landmarks on the padded flat grid whose free cells are ``traversable``, picked
    farthest-first from the first free cell; ``dijkstra(cell)`` runs a full search from ``cell``
    and returns its (parent, state, g) arrays; ``weighted``: keep its g, else step counts.
    :data:`NO_LANDMARKS` when the map has no free cell or a count does not fit in 16 bits."""
    free = np.flatnonzero(traversable)
    if count <= 0 or free.size == 0:
        return NO_LANDMARKS
    shape, dtype = ((count, 1), np.float64) if weighted else ((count, 2), np.uint16)
    landmarks = np.empty((traversable.size, *shape), dtype=dtype)
    steps = np.empty((traversable.size, 2), dtype=np.uint16)
    nearest = np.full(traversable.size, np.inf)  # distance to the nearest landmark so far
    source = int(free[0])  # a seed, not a landmark: the first landmark is the cell farthest from it
    for k in range(-1, count):
        parent, state, g = dijkstra(source)
        reached = state == CLOSED
        if weighted:
            distance = np.where(reached, g, np.inf)
            row = np.where(reached, g, -1.0)[:, None]
        elif _step_counts(parent, state, width, steps):
            distance = np.where(reached, steps[:, 0] + math.sqrt(2.0) * steps[:, 1], np.inf)
            row = steps
        else:
            return NO_LANDMARKS
        if k >= 0:
            landmarks[:, k] = row
            nearest = np.minimum(nearest, distance)
        else:
            nearest = distance
        source = int(np.argmax(np.where(np.isfinite(nearest), nearest, -1.0)))
    return landmarks
