"""Key nodes: the paper's node deletion strategy (Section I.C), keeping only the turns that matter.

A grid path is first reduced to the cells where its direction changes, then every node whose kept
predecessor sees its successor (conservative line of sight, :func:`line_of_sight`) is deleted.
What remains, start and goal included, are the key nodes the smoother fillets and the hybrid
planner (Section III) visits as sub-goals.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

from zenav.planning.geometry import line_of_sight


def _as_cells(cells: npt.ArrayLike) -> npt.NDArray[np.int64]:
    rc = np.asarray(cells)
    if rc.ndim != 2 or rc.shape[1] != 2:
        raise ValueError(f"cells must have shape (n, 2), got {rc.shape}")
    return rc.astype(np.int64)


def drop_collinear(cells: npt.ArrayLike) -> npt.NDArray[np.int64]:
    """Drop repeated cells and every intermediate cell where the path goes straight on.

    A cell stays if the step into it and the step out of it point in different directions
    (a turn or a reversal); start and goal always stay. The test is exact integer arithmetic.
    """
    rc = _as_cells(cells)
    if len(rc) == 0:
        return rc
    steps = np.diff(rc, axis=0)
    rc = rc[np.concatenate([[True], np.any(steps != 0, axis=1)])]
    if len(rc) < 3:
        return rc
    d_in, d_out = np.diff(rc[:-1], axis=0), np.diff(rc[1:], axis=0)
    cross = d_in[:, 0] * d_out[:, 1] - d_in[:, 1] * d_out[:, 0]
    dot = np.einsum("ij,ij->i", d_in, d_out)
    straight = (cross == 0) & (dot > 0)
    return rc[np.concatenate([[True], ~straight, [True]])]


def key_nodes(cells: npt.ArrayLike, traversable: npt.NDArray[np.bool_]) -> npt.NDArray[np.int64]:
    """The key nodes of a grid path: a subsequence of ``cells`` with start and goal kept.

    Greedy and deterministic: walk the collinear-free path once, deleting node ``i`` when the last
    kept node sees node ``i + 1``. Every consecutive pair of key nodes is then in line of sight,
    provided consecutive input cells are (true for any 8-connected path without corner cutting,
    such as :func:`zenav.planning.astar.plan_cells` returns).
    """
    rc = drop_collinear(cells)
    if len(rc) < 3:
        return rc
    keep = [0]
    for i in range(1, len(rc) - 1):
        anchor = rc[keep[-1]]
        after = rc[i + 1]
        if not line_of_sight(traversable, (anchor[0], anchor[1]), (after[0], after[1])):
            keep.append(i)
    keep.append(len(rc) - 1)
    return rc[keep]
