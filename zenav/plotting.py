"""Plots in the manner of the paper's figures (matplotlib, headless)."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import numpy.typing as npt
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.patches import Circle

from zenav.costmap import INSCRIBED, Costmap
from zenav.grid import OccupancyGrid

if TYPE_CHECKING:
    from zenav.planning.global_planner import GlobalPlan
    from zenav.sim.runner import RunResult


def draw_map(ax: Axes, grid: OccupancyGrid, costmap: Costmap | None = None) -> None:
    """Occupied cells black, unknown grey, free white; the inflated band in light blue."""
    image = np.ones((*grid.data.shape, 3))
    if costmap is not None:
        image[costmap.cost >= INSCRIBED] = (0.80, 0.88, 0.97)
    image[grid.unknown()] = (0.75, 0.75, 0.75)
    image[grid.occupied()] = (0.0, 0.0, 0.0)
    ax.imshow(image, origin="lower", extent=grid.extent, interpolation="nearest")
    ax.set_xlabel("x / m")
    ax.set_ylabel("y / m")
    ax.set_aspect("equal")


def _map_figure(grid: OccupancyGrid, costmap: Costmap | None = None) -> tuple[Figure, Axes]:
    fig, ax = plt.subplots(figsize=(8, 8 * grid.height / max(grid.width, 1) + 0.6))
    draw_map(ax, grid, costmap)
    return fig, ax


def _save(fig: Figure, ax: Axes, path: Path, title: str) -> None:
    ax.set_title(title)
    ax.legend(loc="best", fontsize=8)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120, bbox_inches="tight")
    plt.close(fig)


def plot_global_plan(costmap: Costmap, plan: GlobalPlan, path: Path, *, title: str = "") -> None:
    """Fig. 3: the map, the raw A* path, the key nodes and the smoothed path with its length."""
    grid = costmap.grid
    fig, ax = _map_figure(grid, costmap)
    raw = grid.cells_to_world(plan.grid_plan.cells)
    ax.plot(
        raw[:, 0],
        raw[:, 1],
        "--",
        color="tab:blue",
        lw=1.0,
        label=f"A* cells ({plan.grid_plan.length_m:.2f} m)",
    )
    ax.plot(
        plan.key_nodes[:, 0],
        plan.key_nodes[:, 1],
        "o",
        color="tab:orange",
        ms=5,
        label=f"key nodes ({len(plan.key_nodes)})",
    )
    if plan.route is not None:
        ax.plot(
            plan.path[:, 0],
            plan.path[:, 1],
            "-",
            color="tab:red",
            lw=2.0,
            label=f"smoothed path ({plan.route.length_m:.2f} m)",
        )
    ax.plot(*plan.start, "s", color="tab:green", ms=8, label="start")
    ax.plot(*plan.goal, "*", color="tab:purple", ms=12, label="goal")
    _save(fig, ax, path, title)


def _draw_drive(
    ax: Axes, route: npt.NDArray[np.float64], trail: npt.NDArray[np.float64], label: str
) -> None:
    """The planned route dashed, the driven trail solid, its start and end marked."""
    if len(route):
        ax.plot(*route.T, "--", color="tab:blue", lw=1.0, label="global path")
    ax.plot(*trail.T, "-", color="tab:red", lw=2.0, label=label)
    if len(trail):
        ax.plot(*trail[0], "s", color="tab:green", ms=8, label="start")
        ax.plot(*trail[-1], "o", color="tab:red", ms=6)


def plot_run(grid: OccupancyGrid, result: RunResult, path: Path, *, title: str = "") -> None:
    """Figs. 6, 7, 9 and 10: the map, the global path, the driven trajectory, obstacle tracks."""
    fig, ax = _map_figure(grid)
    label = f"{result.planner.value}: {result.outcome.value}, {result.path_length_m:.2f} m"
    _draw_drive(ax, result.global_path, result.trajectory[:, 1:3], label)
    labels = {"moving": "moving obstacles", "standing": "standing obstacles"}
    for k, radius in enumerate(result.obstacle_radii):
        track = result.obstacle_tracks[:, k][~np.isnan(result.obstacle_tracks[:, k, 0])]
        if not len(track):
            continue
        if np.ptp(track, axis=0).max() > 0.0:
            ax.plot(*track.T, ":", color="tab:green", lw=1.5, label=labels.pop("moving", None))
        else:  # a box: its disc, where it stands (appearing or there from the start)
            disc = Circle(tuple(track[0]), radius, color="tab:olive", alpha=0.8)
            disc.set_label(labels.pop("standing", None))
            ax.add_patch(disc)
    _save(fig, ax, path, title or result.scenario)


def plot_mission(
    grid: OccupancyGrid,
    route: npt.NDArray[np.float64],
    key_nodes: npt.NDArray[np.float64],
    trail: npt.NDArray[np.float64],
    tracks: list[npt.NDArray[np.float64]],
    path: Path,
    *,
    label: str,
    title: str,
) -> None:
    """A mission as the services saw it: the first route and its key nodes, the trail driven
    and each tracked obstacle's estimated path."""
    fig, ax = _map_figure(grid)
    _draw_drive(ax, route, trail, label)
    if len(key_nodes):
        ax.plot(*key_nodes.T, "o", color="tab:blue", ms=4, label="key nodes")
    for k, track in enumerate(tracks):
        ax.plot(*track.T, ":", color="tab:green", lw=1.5, label=None if k else "tracked obstacles")
    _save(fig, ax, path, title)
