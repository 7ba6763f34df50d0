"""The grid search of one map, set up once: the padded grid, the search arrays, the JPS+ table.

A :class:`GridPlanner` is what a long-lived planner (the global-planner service) holds per map:
every query reuses its padded grid and search arrays, and jump-point search reads its scans from
a JPS+ table built at the first JPS query. :func:`plan_cells` is the one-off form: it sets up a
planner for one query and scans online, which costs less than building a table once.
:meth:`GridPlanner.with_costmap` moves a planner to the same map with cells added (a replan's
blockers), rebuilding only the rows, columns and diagonals of the table that can change.
:func:`measure_landmarks` measures a map's landmarks on search arrays of its own, so a service
can build them on a worker thread while its planner answers without them.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np
import numpy.typing as npt

from zenav.costmap import INSCRIBED, Costmap, InflationParams
from zenav.grid import Cell, OccupancyGrid
from zenav.planning.astar import (
    Algorithm,
    GridPlan,
    Heuristic,
    PlanStatus,
    astar_kernel,
    check_arguments,
    check_endpoints,
    padded_cost,
    path_cost,
    place,
)
from zenav.planning.jps import (
    MAX_SIDE,
    NO_TABLE,
    JumpTable,
    jps_kernel,
    jump_table,
    path_cells,
)
from zenav.planning.landmarks import NO_LANDMARKS, Landmarks, Search, build_landmarks
from zenav.planning.open_list import FOUND, HEAP_FULL, Workspace, trace_back

_TINY = Costmap(
    OccupancyGrid(np.zeros((1, 2), dtype=np.int8), 1.0),
    InflationParams(robot_radius=0.0, inflation_radius=0.0),
    np.zeros((1, 2), dtype=np.uint8),
    np.full((1, 2), np.inf),
)
"""A two-cell free map: :func:`load_kernels` runs every kernel on it."""


@dataclass(frozen=True)
class KernelLoad:
    """How the numba kernels became ready in this process: ``seconds``, and whether any was
    ``compiled`` (not in numba's cache, or stale) rather than loaded from the cache."""

    seconds: float
    compiled: bool


_loaded: KernelLoad | None = None


def load_kernels() -> KernelLoad:
    """Make the planning kernels callable, once per process: loaded from numba's on-disk cache, or
    compiled into it. The first call pays numba's start-up too; later calls return that record.

    Every plan calls it before its clock starts, so ``plan_time_ms`` never includes compiling.
    """
    global _loaded
    if _loaded is None:
        kernels = (astar_kernel, jps_kernel, jump_table, path_cells, trace_back)
        misses = sum(sum(k.stats.cache_misses.values()) for k in kernels)
        t0 = time.perf_counter()
        planner = GridPlanner(_TINY, landmarks=1, kernels_loaded=True)
        planner.plan((0, 0), (0, 1), algorithm="astar")
        planner.plan((0, 0), (0, 1), algorithm="jps")
        planner.plan((0, 0), (0, 1), algorithm="jps", precomputed=False)
        planner.with_costmap(_TINY)
        weighted = GridPlanner(_TINY, landmarks=1, landmark_cost_weight=1.0, kernels_loaded=True)
        weighted.plan((0, 0), (0, 1), cost_weight=1.0)
        weighted.plan((0, 0), (0, 1), algorithm="jps")  # binary: bounded by no landmark
        compiled = sum(sum(k.stats.cache_misses.values()) for k in kernels) > misses
        _loaded = KernelLoad(time.perf_counter() - t0, compiled)
    return _loaded


class GridPlanner:
    """Optimal 8-connected grid plans on one ``costmap``; see the module docstring.

    ``landmarks`` > 0 builds that many landmark lower bounds (:mod:`~zenav.planning.landmarks`)
    for every search: far fewer expansions on cluttered maps, the same optimal cost, but possibly
    another path among equal-cost ones than without. With ``landmark_cost_weight`` > 0 they are
    measured with that cost weight and bound only plans of at least that weight (others run
    without them). ``setup_ms`` is what setting the planner up
    took (padding the grid, allocating the search arrays, the landmarks). Not thread-safe: one
    query at a time per planner; its landmarks may be measured on another thread meanwhile
    (:func:`measure_landmarks`) and handed over between queries (:meth:`use_landmarks`).
    """

    def __init__(
        self,
        costmap: Costmap,
        *,
        landmarks: int = 0,
        landmark_cost_weight: float = 0.0,
        workspace: Workspace | None = None,
        kernels_loaded: bool = False,
    ) -> None:
        if not kernels_loaded:
            load_kernels()
        t0 = time.perf_counter()
        self.costmap = costmap
        self.width = costmap.cost.shape[1] + 2
        self.flat_cost = padded_cost(costmap.cost)
        self.workspace = workspace or Workspace.for_cells(self.flat_cost.size)
        self._table: JumpTable | None = None
        self._online = False  # a planner moved to blockers never builds a table
        self.landmark_cost_weight = float(landmark_cost_weight)
        self.landmarks = self._landmarks(landmarks)
        self.setup_ms = (time.perf_counter() - t0) * 1e3

    def build_landmarks(self, count: int) -> None:
        """Build ``count`` landmarks now (replacing any; 0: none), measured at
        ``landmark_cost_weight``; their time is added to ``setup_ms``."""
        t0 = time.perf_counter()
        self.landmarks = self._landmarks(count)
        self.setup_ms += (time.perf_counter() - t0) * 1e3

    def use_landmarks(self, landmarks: Landmarks) -> None:
        """Bound the searches from now on with ``landmarks`` (:func:`measure_landmarks` on this
        planner's costmap and ``landmark_cost_weight``)."""
        if landmarks.shape[0] not in (0, self.flat_cost.size):
            raise ValueError(
                f"landmarks for {landmarks.shape[0]} cells, this planner has {self.flat_cost.size}"
            )
        self.landmarks = landmarks

    def _landmarks(self, count: int, cancelled: Callable[[], bool] | None = None) -> Landmarks:
        """``count`` landmarks measured on this planner's search arrays; ``cancelled()`` is asked
        before each Dijkstra search, and :class:`LandmarksCancelledError` raised when it holds."""
        if count <= 0:
            return NO_LANDMARKS

        weight = self.landmark_cost_weight

        def dijkstra(cell: int) -> Search:
            if cancelled is not None and cancelled():
                raise LandmarksCancelledError
            self._search(4, cell, -1, weight, "astar", False, NO_LANDMARKS)  # 4: zero heuristic
            return self.workspace.parent, self.workspace.state, self.workspace.g

        traversable = self.flat_cost < INSCRIBED
        return build_landmarks(traversable, self.width, count, dijkstra, weighted=weight > 0.0)

    @property
    def has_jump_table(self) -> bool:
        """Whether the JPS+ table is built (at the first JPS query)."""
        return self._table is not None

    def build_jump_table(self) -> None:
        """Build the JPS+ table now rather than at the first JPS query (no-op if it is built, if
        a row or column is too long for one, or for a planner moved by :meth:`with_costmap`:
        JPS then scans online)."""
        if (
            self._table is None
            and not self._online
            and max(self.flat_cost.size // self.width, self.width) <= MAX_SIDE
        ):
            self._table = jump_table(self.flat_cost, self.width)

    @property
    def nbytes(self) -> int:
        """Bytes held: the padded grid, the search arrays, the JPS+ table and the landmarks."""
        w = self.workspace
        arrays = (self.flat_cost, w.g, w.parent, w.state, w.order, w.heap, self.landmarks)
        table = 0 if self._table is None else self._table.nbytes
        return sum(int(a.nbytes) for a in arrays) + table

    def with_costmap(self, costmap: Costmap) -> GridPlanner:
        """A planner for ``costmap``, this planner's map with cells blocked or freed (same shape),
        sharing its search arrays: use one of the two at a time. It has no JPS+ table and
        scans online (the same plans): a box on the Nav2 warehouse changes 0.2 M of the
        table's entries, 117 ms to update against 2.3 ms for the replan's search without it.
        The landmarks are kept while cells are only blocked (distances only grow, so the bounds
        hold), and rebuilt when one is freed. ``setup_ms`` is what this took."""
        if costmap.cost.shape != self.costmap.cost.shape:
            raise ValueError(
                f"with_costmap needs a map of the same shape {self.costmap.cost.shape}, "
                f"got {costmap.cost.shape}"
            )
        t0 = time.perf_counter()
        other = GridPlanner(
            costmap,
            landmark_cost_weight=self.landmark_cost_weight,
            workspace=self.workspace,
            kernels_loaded=True,
        )
        other._online = True
        if self.landmarks.shape[0] > 0:
            cheaper = np.any(other.flat_cost < self.flat_cost)  # a cell freed, or its cost lower
            other.landmarks = (
                other._landmarks(self.landmarks.shape[1]) if cheaper else self.landmarks
            )
        other.setup_ms = (time.perf_counter() - t0) * 1e3
        return other

    def _flat(self, cell: Cell) -> int:
        return (cell[0] + 1) * self.width + cell[1] + 1

    def _search(
        self,
        kind: int,
        start: int,
        goal: int,
        cost_weight: float,
        algorithm: str,
        table: bool,
        landmarks: Landmarks,
    ) -> tuple[bool, int]:
        """Run a kernel, its heap grown until it fits; (goal reached, expansions). The path is
        left in the search arrays."""
        while True:
            w = self.workspace
            arrays = (w.g, w.parent, w.state, w.order, w.heap)
            if algorithm == "jps":
                jumps = self._table if table and self._table is not None else NO_TABLE
                outcome, expansions = jps_kernel(
                    self.flat_cost, self.width, start, goal, kind, jumps, landmarks, *arrays
                )
            else:
                outcome, expansions = astar_kernel(
                    self.flat_cost, self.width, start, goal, kind, cost_weight, landmarks, *arrays
                )
            if outcome != HEAP_FULL:
                return outcome == FOUND, expansions
            self.workspace = w.grown()

    def plan(
        self,
        start: Cell,
        goal: Cell,
        *,
        heuristic: Heuristic | str = Heuristic.OCTILE,
        cost_weight: float = 0.0,
        goal_tolerance: float | None = None,
        algorithm: Algorithm = "astar",
        precomputed: bool = True,
    ) -> GridPlan:
        """Plan an optimal 8-connected path from ``start`` to ``goal`` cells.

        Bad requests (start or goal outside the map or not traversable, no path) come back as a
        :class:`GridPlan` with a failure status and a message, never as an exception. With
        ``goal_tolerance`` (m) and a blocked goal, the nearest traversable cell within that
        distance becomes the goal (``goal_adjusted``), like Nav2's planner tolerance; it is not
        checked for reachability. ``algorithm="jps"`` (``cost_weight == 0`` only) runs jump-point
        search: identical cost, possibly another optimal path among ties, and ``expansions``
        counts expanded jump points; ``precomputed`` (JPS+) its scans are read from the
        map's table, built at the first such query, else scanned online: the same plan either
        way. Invalid arguments (negative ``cost_weight``, unknown heuristic or algorithm, JPS
        with ``cost_weight > 0``) raise ValueError.
        """
        t0 = time.perf_counter()
        kind = check_arguments(heuristic, cost_weight, goal_tolerance, algorithm)
        costmap = self.costmap
        start, requested = (int(start[0]), int(start[1])), (int(goal[0]), int(goal[1]))
        failure, goal, message = check_endpoints(costmap, start, requested, goal_tolerance)
        adjusted = goal != requested
        if failure is not None:
            return _failure(failure, start, goal, t0, message)
        t1 = time.perf_counter()
        if algorithm == "jps" and precomputed:
            self.build_jump_table()
        t2 = time.perf_counter()
        found, expansions = self._search(
            kind,
            self._flat(start),
            self._flat(goal),
            float(cost_weight),
            algorithm,
            precomputed,
            self.landmarks if cost_weight >= self.landmark_cost_weight else NO_LANDMARKS,
        )
        t3 = time.perf_counter()
        times = {"setup_ms": (t2 - t1) * 1e3, "search_ms": (t3 - t2) * 1e3}
        if not found:
            message = f"{message}; " if message else ""
            grid = costmap.grid
            message += f"no path from {place(grid, start)} to {place(grid, goal)}"
            return _failure(
                PlanStatus.NO_VALID_PATH, start, goal, t0, message, adjusted, expansions, **times
            )
        cells = self._cells(self._flat(goal), algorithm)
        cost, length = path_cost(costmap, cells, float(cost_weight))
        t4 = time.perf_counter()
        return GridPlan(
            status=PlanStatus.OK,
            cells=cells,
            cost=cost,
            length_m=length,
            expansions=int(expansions),
            plan_time_ms=(t4 - t0) * 1e3,
            start=start,
            goal=goal,
            goal_adjusted=adjusted,
            message=message,
            extract_ms=(t4 - t3) * 1e3,
            **times,
        )

    def _cells(self, goal: int, algorithm: str) -> npt.NDArray[np.int64]:
        """The (n, 2) cells of the path to ``goal`` left in the search arrays."""
        parent = self.workspace.parent
        flat = (
            path_cells(parent, goal, self.width) if algorithm == "jps" else trace_back(parent, goal)
        )
        return np.stack((flat // self.width - 1, flat % self.width - 1), axis=1)


def _failure(
    status: PlanStatus,
    start: Cell,
    goal: Cell,
    t0: float,
    message: str,
    adjusted: bool = False,
    expansions: int = 0,
    setup_ms: float = 0.0,
    search_ms: float = 0.0,
) -> GridPlan:
    return GridPlan(
        status=status,
        cells=np.empty((0, 2), dtype=np.int64),
        cost=math.inf,
        length_m=math.inf,
        expansions=int(expansions),
        plan_time_ms=(time.perf_counter() - t0) * 1e3,
        start=start,
        goal=goal,
        goal_adjusted=adjusted,
        message=message,
        setup_ms=setup_ms,
        search_ms=search_ms,
    )


def plan_cells(
    costmap: Costmap,
    start: Cell,
    goal: Cell,
    *,
    heuristic: Heuristic | str = Heuristic.OCTILE,
    cost_weight: float = 0.0,
    goal_tolerance: float | None = None,
    algorithm: Algorithm = "astar",
) -> GridPlan:
    """One plan on ``costmap`` (:meth:`GridPlanner.plan`, JPS scanning online), its setup
    (padding, allocation) counted in ``setup_ms`` and ``plan_time_ms``."""
    planner = GridPlanner(costmap)
    plan = planner.plan(
        start,
        goal,
        heuristic=heuristic,
        cost_weight=cost_weight,
        goal_tolerance=goal_tolerance,
        algorithm=algorithm,
        precomputed=False,
    )
    return with_setup(plan, planner.setup_ms)


class LandmarksCancelledError(Exception):
    """A landmark build given up because its caller cancelled it (a newer map came)."""


def measure_landmarks(
    costmap: Costmap,
    count: int,
    cost_weight: float = 0.0,
    cancelled: Callable[[], bool] | None = None,
) -> Landmarks:
    """The ``count`` landmarks a :class:`GridPlanner` on ``costmap`` builds (measured at
    ``cost_weight``), on search arrays of their own: another thread may run this while that
    planner plans, its kernels releasing the GIL, and hand them over
    (:meth:`GridPlanner.use_landmarks`). ``cancelled()`` is asked between the Dijkstra searches;
    when it holds, :class:`LandmarksCancelledError` is raised."""
    planner = GridPlanner(costmap, landmark_cost_weight=cost_weight, kernels_loaded=True)
    return planner._landmarks(count, cancelled)


def with_setup(plan: GridPlan, setup_ms: float) -> GridPlan:
    """``plan`` with a planner's own setup (a one-off plan's) added to its times."""
    return replace(
        plan, setup_ms=plan.setup_ms + setup_ms, plan_time_ms=plan.plan_time_ms + setup_ms
    )
