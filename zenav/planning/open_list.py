"""The grid searches' open list and search arrays: a binary heap of packed keys, lazy deletion.

An entry is three int64 words in one row, so a sift step touches one cache line: the f key, the
negated g key and ``order << 32 | node``. Rows compare lexicographically, which is the searches'
tie-breaking: lower f, then larger g (deeper first), then the node first opened earlier. Keys are
costs in cells rounded to ``_KEY_QUANTUM`` (:func:`key`). An improved node is pushed again with
its first ``order`` instead of being moved in place (no per-node slot to keep up to date, which
cost a cache miss per sift step); the stale entry sorts after the fresh one and is skipped when
it pops, so nodes are expanded in exactly the order of a heap with decrease-key.

The search arrays (:class:`Workspace`) are allocated once per map and reused by every query, so a
query does not page in fresh memory: 17 bytes per cell, plus the heap's 24 bytes per entry.
"""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np
import numpy.typing as npt

UNSEEN, OPEN, CLOSED = 0, 1, 2
NO_PATH, FOUND, HEAP_FULL = 0, 1, 2
"""How a search ended; HEAP_FULL: run it again with a larger heap (:meth:`Workspace.grown`)."""
_KEY_QUANTUM = 1e-9
_KEY_SCALE = 1.0 / _KEY_QUANTUM
_NODE_BITS = 32
_NODE_MASK = (1 << _NODE_BITS) - 1

Heap = npt.NDArray[np.int64]
"""(capacity, 3) rows of f key, -g key and ``order << 32 | node``."""
Candidate = tuple[int, int, int, int]
"""The best entry pushed by the current expansion, held out of the heap: (node, f key, -g key,
order word), node -1 for none. When it pops before the heap top, it is expanded next without a
push and a pop (about 15 % of a search's time); the expansion order is that of the plain heap."""
NO_CANDIDATE: Candidate = (-1, 0, 0, 0)


@dataclass(frozen=True, eq=False)
class Workspace:
    """The arrays of one search over ``cells`` cells, reused query after query.

    ``g`` (cells), ``parent`` (-1 at the start), ``state`` (unseen, open, closed), ``order`` (when a
    node was first opened) and the ``heap``. Only ``state`` is reset per query; every other entry
    is written before it is read.
    """

    g: npt.NDArray[np.float64]
    parent: npt.NDArray[np.int32]
    state: npt.NDArray[np.uint8]
    order: npt.NDArray[np.int32]
    heap: Heap

    @classmethod
    def for_cells(cls, cells: int) -> Workspace:
        return cls(
            np.empty(cells, dtype=np.float64),
            np.empty(cells, dtype=np.int32),
            np.zeros(cells, dtype=np.uint8),
            np.empty(cells, dtype=np.int32),
            np.empty((max(cells // 4, 64), 3), dtype=np.int64),
        )

    def grown(self) -> Workspace:
        """The same arrays with a heap twice as large."""
        heap = np.empty((2 * self.heap.shape[0], 3), dtype=np.int64)
        return Workspace(self.g, self.parent, self.state, self.order, heap)


@numba.njit(cache=True, inline="always")
def key(cells: float) -> int:
    """A cost in cells as an integer number of ``_KEY_QUANTUM`` cells.

    Sums of 1 and sqrt(2) that are equal in exact arithmetic differ in their last bits after
    rounding; unquantised, those ulps would decide the tie-breaking (hundreds of extra expansions
    on an empty map). Quantised, a node may be expanded before one whose f is lower by less than
    the quantum, so the cost found is optimal to within that order (1e-9 cells), not to the ulp.
    """
    return int(np.rint(cells * _KEY_SCALE))


@numba.njit(cache=True, inline="always")
def _before(a0: int, a1: int, a2: int, b0: int, b1: int, b2: int) -> bool:
    if a0 != b0:
        return a0 < b0
    if a1 != b1:
        return a1 < b1
    return a2 < b2


@numba.njit(cache=True, inline="always")
def _row_before(heap: Heap, i: int, j: int) -> bool:
    return _before(heap[i, 0], heap[i, 1], heap[i, 2], heap[j, 0], heap[j, 1], heap[j, 2])


@numba.njit(cache=True, inline="always")
def room(heap: Heap, size: int) -> bool:
    """Whether a heap of ``size`` rows can take one more expansion's pushes (at most 9)."""
    return size + 9 <= heap.shape[0]


@numba.njit(cache=True, inline="always")
def push(heap: Heap, size: int, entry: Candidate) -> None:
    """Add ``entry`` to a heap of ``size`` rows (the caller increments size)."""
    _, f, g, o = entry
    i = size
    while i > 0:
        up = (i - 1) >> 1
        if not _before(f, g, o, heap[up, 0], heap[up, 1], heap[up, 2]):
            break
        heap[i, 0], heap[i, 1], heap[i, 2] = heap[up, 0], heap[up, 1], heap[up, 2]
        i = up
    heap[i, 0], heap[i, 1], heap[i, 2] = f, g, o


@numba.njit(cache=True, inline="always")
def _pop(heap: Heap, size: int) -> int:
    """Remove the top row of a heap of ``size`` rows; its node (the caller decrements size)."""
    top = int(heap[0, 2] & _NODE_MASK)
    size -= 1
    f, g, o = heap[size, 0], heap[size, 1], heap[size, 2]
    i = 0
    while True:
        child = 2 * i + 1
        if child >= size:
            break
        if child + 1 < size and _row_before(heap, child + 1, child):
            child += 1
        if not _before(heap[child, 0], heap[child, 1], heap[child, 2], f, g, o):
            break
        heap[i, 0], heap[i, 1], heap[i, 2] = heap[child, 0], heap[child, 1], heap[child, 2]
        i = child
    heap[i, 0], heap[i, 1], heap[i, 2] = f, g, o
    return top


@numba.njit(cache=True, inline="always")
def open_node(
    node: int,
    new_g: float,
    h: float,
    came_from: int,
    best: Candidate,
    size: int,
    counter: int,
    g: npt.NDArray[np.float64],
    parent: npt.NDArray[np.int32],
    state: npt.NDArray[np.uint8],
    order: npt.NDArray[np.int32],
    heap: Heap,
) -> tuple[Candidate, int, int]:
    """Give ``node`` (unseen, or open with a higher g) the cost ``new_g`` in cells, from
    ``came_from``: its entry becomes the candidate if it pops before the current one (which is
    then pushed), else it is pushed. Returns (candidate, heap size, order counter)."""
    if state[node] != OPEN:
        state[node] = OPEN
        order[node] = counter
        counter += 1
    g[node] = new_g
    parent[node] = came_from
    entry = (node, key(new_g + h), -key(new_g), (int(order[node]) << _NODE_BITS) | node)
    if best[0] < 0:
        return entry, size, counter
    if _before(entry[1], entry[2], entry[3], best[1], best[2], best[3]):
        entry, best = best, entry
    push(heap, size, entry)
    return best, size + 1, counter


@numba.njit(cache=True, inline="always")
def next_node(
    best: Candidate, size: int, heap: Heap, state: npt.NDArray[np.uint8]
) -> tuple[int, int]:
    """The next open node to expand (-1 once there is none) and the new heap size."""
    if best[0] >= 0:
        if size == 0 or _before(best[1], best[2], best[3], heap[0, 0], heap[0, 1], heap[0, 2]):
            return best[0], size
        push(heap, size, best)
        size += 1
    while size > 0:
        node = _pop(heap, size)
        size -= 1
        if state[node] == OPEN:  # else a stale entry of a node since expanded
            return node, size
    return -1, 0


@numba.njit(cache=True, inline="always")
def begin(
    start: int,
    g: npt.NDArray[np.float64],
    parent: npt.NDArray[np.int32],
    state: npt.NDArray[np.uint8],
    order: npt.NDArray[np.int32],
) -> None:
    """Reset the search arrays for a query from ``start``: every node unseen, ``start`` open."""
    state[:] = UNSEEN
    g[start], parent[start], state[start], order[start] = 0.0, -1, OPEN, 0


@numba.njit(cache=True)
def trace_back(parent: npt.NDArray[np.int32], goal: int) -> npt.NDArray[np.int64]:
    """Flat indices from the start (parent -1) to ``goal``."""
    n = 1
    node = goal
    while parent[node] >= 0:
        node = parent[node]
        n += 1
    path = np.empty(n, dtype=np.int64)
    node = goal
    for i in range(n - 1, -1, -1):
        path[i] = node
        node = parent[node]
    return path
