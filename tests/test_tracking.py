"""Moving-obstacle perception on synthetic 10 Hz, 720-beam scans of a box room.

Scans are ray-cast analytically here (rays against axis-aligned wall boxes and circles, seeded
0.01 m range noise) so the tests depend on nothing but the perception modules. The scene follows
the paper's dynamic test: one obstacle travelling (12, 17) -> (16, 17) and one ping-ponging
along x = 8 between ordinates 3 and 17, both at 0.5 m/s.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
import pytest
from helpers.worlds import point_costmap, wall
from scipy.optimize import linear_sum_assignment

from zenav.grid import FREE, OCCUPIED, UNKNOWN, OccupancyGrid
from zenav.local.types import Pose2D, TrackedObstacle
from zenav.perception.clustering import (
    ClusterParams,
    arc_centroid_offset,
    cluster_points,
    single_linkage_labels,
)
from zenav.perception.scan import LaserScan
from zenav.perception.scan_frame import FrameParams, MapMatch, ScanFrame
from zenav.perception.tracking import (
    ObstacleTracker,
    StampError,
    Track,
    TrackerParams,
    _gated_assignment,
    _gated_cost,
    _gated_matches,
    truth_errors,
)

FloatArray = npt.NDArray[np.float64]
Motion = Callable[[float], tuple[FloatArray, FloatArray]]

RES = 0.05
SIZE = 20.0
BEAMS = 720
RANGE_MAX = 12.0
NOISE = 0.01
DT = 0.1
SPEED = 0.5

# Axis-aligned static boxes (xmin, ymin, xmax, ymax): four one-cell walls and a 1 m pillar.
BOXES = (
    (0.0, 0.0, SIZE, RES),
    (0.0, SIZE - RES, SIZE, SIZE),
    (0.0, 0.0, RES, SIZE),
    (SIZE - RES, 0.0, SIZE, SIZE),
    (4.0, 4.0, 5.0, 5.0),
)


def frame_at(
    stamp: float, pose: Pose2D, points: npt.ArrayLike, grid: OccupancyGrid | None = None
) -> ScanFrame:
    """The frame of map-frame ``points`` seen from ``pose``, split by ``grid`` (none: no point
    is the map's)."""
    match = None if grid is None else MapMatch.from_costmap(point_costmap(grid))
    return ScanFrame.of_points(stamp, (pose.x, pose.y), points, match=match)


def room_grid() -> OccupancyGrid:
    """The occupancy grid of BOXES: a cell is occupied when its centre lies in a box."""
    n = round(SIZE / RES)
    centres = (np.arange(n) + 0.5) * RES
    x, y = np.meshgrid(centres, centres)  # rows follow y, columns follow x
    data = np.full((n, n), FREE, dtype=np.int8)
    for x0, y0, x1, y1 in BOXES:
        data[(x >= x0) & (x <= x1) & (y >= y0) & (y <= y1)] = OCCUPIED
    return OccupancyGrid(data, RES)


@dataclass(frozen=True)
class Mover:
    """A circular obstacle; ``motion(t)`` gives its centre and velocity, ``until`` its exit time."""

    radius: float
    motion: Motion
    until: float = np.inf


def linear(start: tuple[float, float], end: tuple[float, float], speed: float) -> Motion:
    """Constant speed from ``start`` to ``end``, then at rest."""
    p0, p1 = np.asarray(start, dtype=np.float64), np.asarray(end, dtype=np.float64)
    length = float(np.hypot(*(p1 - p0)))
    direction = (p1 - p0) / length

    def motion(t: float) -> tuple[FloatArray, FloatArray]:
        s = min(speed * t, length)
        return p0 + s * direction, direction * speed * (s < length)

    return motion


def ping_pong(x: float, y_lo: float, y_hi: float, y0: float, speed: float) -> Motion:
    """Back and forth along ``x`` between ordinates ``y_lo`` and ``y_hi``, starting up at ``y0``."""
    span = y_hi - y_lo

    def motion(t: float) -> tuple[FloatArray, FloatArray]:
        phase = (y0 - y_lo + speed * t) % (2.0 * span)
        up = phase < span
        y = y_lo + (phase if up else 2.0 * span - phase)
        return np.array([x, y]), np.array([0.0, speed if up else -speed])

    return motion


def ray_boxes(origin: FloatArray, dirs: FloatArray) -> FloatArray:
    """Nearest positive hit range of each ray on BOXES (slab method), inf on a miss."""
    best = np.full(dirs.shape[0], np.inf)
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = 1.0 / dirs
        for x0, y0, x1, y1 in BOXES:
            t0 = (np.array([x0, y0]) - origin) * inv
            t1 = (np.array([x1, y1]) - origin) * inv
            near = np.minimum(t0, t1).max(axis=1)
            far = np.maximum(t0, t1).min(axis=1)
            hit = (far >= near) & (near > 0.0)
            best = np.where(hit, np.minimum(best, near), best)
    return best


def ray_circle(origin: FloatArray, dirs: FloatArray, centre: FloatArray, r: float) -> FloatArray:
    """Nearest positive hit range of each ray on a circle, inf on a miss."""
    w = centre - origin
    b = dirs @ w
    disc = b * b - (w @ w - r * r)
    t = b - np.sqrt(np.maximum(disc, 0.0))
    return np.where((disc >= 0.0) & (t > 0.0), t, np.inf)


def make_scan(
    t: float, pose: Pose2D, movers: tuple[Mover, ...], rng: np.random.Generator
) -> LaserScan:
    """A 360 deg, 720-beam scan from ``pose`` at time ``t`` with N(0, NOISE) range noise."""
    increment = 2.0 * np.pi / BEAMS
    theta = pose.yaw - np.pi + increment * np.arange(BEAMS)
    dirs = np.column_stack((np.cos(theta), np.sin(theta)))
    origin = np.array([pose.x, pose.y])
    ranges = ray_boxes(origin, dirs)
    for m in movers:
        if t < m.until:
            ranges = np.minimum(ranges, ray_circle(origin, dirs, m.motion(t)[0], m.radius))
    ranges = ranges + rng.normal(0.0, NOISE, BEAMS)
    ranges[~np.isfinite(ranges)] = np.inf
    return LaserScan(t, -np.pi, increment, 0.05, RANGE_MAX, ranges.astype(np.float32))


@dataclass
class Run:
    """Per-step results of a tracker run: confirmed tracks and per-mover errors (NaN if unseen)."""

    tracks: list[tuple[Track, ...]]
    pos_err: FloatArray
    vel_err: FloatArray
    tracker: ObstacleTracker


def run(
    movers: tuple[Mover, ...],
    pose_at: Callable[[float], Pose2D],
    duration: float,
    seed: int = 0,
    params: TrackerParams | None = None,
) -> Run:
    """Track ``movers`` for ``duration`` seconds of 10 Hz scans taken from ``pose_at(t)``."""
    rng = np.random.default_rng(seed)
    tracker, grid = ObstacleTracker(params), room_grid()
    steps = round(duration / DT)
    tracks: list[tuple[Track, ...]] = []
    pos_err = np.full((steps, len(movers)), np.nan)
    vel_err = np.full((steps, len(movers)), np.nan)
    for k in range(steps):
        t = k * DT
        pose = pose_at(t)
        points = make_scan(t, pose, movers, rng).points(pose)
        confirmed = tracker.update_tracks(frame_at(t, pose, points, grid))
        tracks.append(confirmed)
        live = [i for i, m in enumerate(movers) if t < m.until]
        truth = [movers[i].motion(t) for i in live]
        if live:
            p, v = truth_errors(
                [c.obstacle for c in confirmed], [s[0] for s in truth], [s[1] for s in truth]
            )
            pos_err[k, live], vel_err[k, live] = p, v
    return Run(tracks, pos_err, vel_err, tracker)


def fixed_pose(t: float) -> Pose2D:
    return Pose2D(10.0, 10.0, 0.3)


def driving_pose(t: float) -> Pose2D:
    """The robot drives at 0.4 m/s from (6, 9) toward +x, its heading slowly turning."""
    return Pose2D(6.0 + 0.4 * t, 9.0, 0.05 * t)


PAPER_MOVERS = (
    Mover(0.3, linear((12.0, 17.0), (16.0, 17.0), SPEED)),
    Mover(0.4, ping_pong(8.0, 3.0, 17.0, 14.0, SPEED)),  # turns at y = 17 after 6 s
)


@pytest.fixture(scope="module", params=[fixed_pose, driving_pose], ids=["fixed", "driving"])
def paper_run(request: pytest.FixtureRequest) -> Run:
    return run(PAPER_MOVERS, request.param, duration=8.0)


def test_velocity_converges(paper_run: Run) -> None:
    settled = paper_run.vel_err[10:]  # after the first second
    median = np.nanmedian(settled, axis=0)
    print(f"median |v_est - v_true| per obstacle: {np.round(median, 3)} m/s")
    assert np.all(median < 0.1)
    assert np.all(np.isfinite(settled)), "a moving obstacle lost its track"


def test_velocity_std_falls_from_the_birth_value_and_settles(paper_run: Run) -> None:
    # A new track's velocity is unknown (initial_velocity_std, 1 m/s); scan by scan the filter
    # learns it, to the steady value its process noise allows (0.16 m/s with the defaults).
    stds = [[t.velocity_std for t in tracks] for tracks in paper_run.tracks if tracks]
    assert max(stds[0]) <= 1.0 and min(stds[0]) > 0.2
    assert all(0.15 < s < 0.18 for s in stds[-1])


def test_position_error_bounded(paper_run: Run) -> None:
    settled = paper_run.pos_err[10:]
    print(f"median / max position error: {np.nanmedian(settled):.3f} / {np.nanmax(settled):.3f} m")
    assert np.nanmedian(settled) < 0.05
    assert np.nanmax(settled) < 0.2


def test_radius_estimated(paper_run: Run) -> None:
    radii = sorted(t.radius for t in paper_run.tracks[-1])
    assert radii == pytest.approx([0.3, 0.4], abs=0.03)


def test_no_phantom_tracks_and_ids_stay_distinct(paper_run: Run) -> None:
    ids_per_step = [tuple(t.id for t in step) for step in paper_run.tracks[10:]]
    assert all(len(ids) == 2 for ids in ids_per_step)
    assert len(set(ids_per_step)) == 1, "a track was replaced while its obstacle stayed in view"


def test_static_scene_gives_no_confirmed_tracks() -> None:
    result = run((), driving_pose, duration=5.0)
    assert all(step == () for step in result.tracks)


def test_disappearing_obstacle_is_deleted() -> None:
    movers = (
        Mover(0.3, linear((12.0, 17.0), (16.0, 17.0), SPEED), until=3.0),
        Mover(0.4, ping_pong(8.0, 3.0, 17.0, 5.0, SPEED)),
    )
    result = run(movers, fixed_pose, duration=5.0)
    before = {t.id for t in result.tracks[29]}
    assert len(before) == 2
    max_misses = result.tracker.params.max_misses
    coasting = result.tracks[30 + max_misses - 1]
    assert {t.id for t in coasting} == before, "a confirmed track coasts through short misses"
    after = {t.id for t in result.tracks[30 + max_misses]}
    assert len(after) == 1 and after < before
    assert {t.id for t in result.tracker.tracks} == after


def test_tracker_is_deterministic() -> None:
    first = run(PAPER_MOVERS, fixed_pose, duration=1.5, seed=3).tracks
    second = run(PAPER_MOVERS, fixed_pose, duration=1.5, seed=3).tracks
    assert first == second


def test_stamps_must_increase() -> None:
    tracker = ObstacleTracker()
    pose = fixed_pose(0.0)
    tracker.update(frame_at(1.0, pose, np.zeros((0, 2))))
    for stamp in (1.0, 0.5, float("nan")):
        with pytest.raises(StampError):
            tracker.update(frame_at(stamp, pose, np.zeros((0, 2))))


@pytest.mark.parametrize(
    "bad", [{"gate_distance": 0.0}, {"confirm_hits": 0}, {"radius_smoothing": 1.5}]
)
def test_bad_params_are_rejected(bad: dict[str, float]) -> None:
    with pytest.raises(ValueError, match=next(iter(bad))):
        TrackerParams(**bad)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    "bad",
    [{"link_distance": 0.0}, {"min_points": 0}, {"group_extent": -1.0}, {"piece_length": 0.0}],
)
def test_bad_cluster_params_are_rejected(bad: dict[str, float]) -> None:
    with pytest.raises(ValueError, match=rf"ClusterParams\.{next(iter(bad))} must be"):
        ClusterParams(**bad)  # type: ignore[arg-type]


def test_reset_restarts_ids() -> None:
    rng = np.random.default_rng(0)
    tracker = ObstacleTracker(TrackerParams(confirm_hits=1))
    pose = fixed_pose(0.0)
    frame = frame_at(0.0, pose, make_scan(0.0, pose, PAPER_MOVERS, rng).points(pose), room_grid())
    ids = [t.id for t in tracker.update_tracks(frame)]
    tracker.reset()
    assert [t.id for t in tracker.update_tracks(frame)] == ids == [0, 1]


def test_update_returns_tracked_obstacles() -> None:
    result = run(PAPER_MOVERS[:1], fixed_pose, duration=1.0)
    obstacles = result.tracker.update(frame_at(1.0, fixed_pose(1.0), np.zeros((0, 2))))
    # The one mover, 1 s along (12, 17) -> (16, 17) at 0.5 m/s, radius 0.3: where it is.
    (obstacle,) = obstacles
    assert isinstance(obstacle, TrackedObstacle)
    assert obstacle.position == pytest.approx((12.5, 17.0), abs=0.02)
    assert obstacle.velocity == pytest.approx((0.5, 0.0), abs=0.02)
    assert obstacle.radius == pytest.approx(0.3, abs=0.01)


def test_circle_fit_removes_centroid_bias() -> None:
    """The centroid of a circle's scan points sits ~R pi/4 short; the fitted centre does not.

    The tolerance grows with range (beam spacing); at 1 m it is below the 0.027 m error of a
    plain R pi/4 correction, so only the exact offset (arc_centroid_offset) passes.
    """
    for distance in (1.0, 3.0, 8.0):
        pose = Pose2D(10.0 - distance, 10.0, 0.0)
        mover = Mover(0.3, lambda t: (np.array([10.0, 10.0]), np.zeros(2)))
        scan = make_scan(0.0, pose, (mover,), np.random.default_rng(0))
        points = scan.points(pose)
        points = points[np.hypot(points[:, 0] - 10.0, points[:, 1] - 10.0) < 0.5]
        clusters = cluster_points(points, (pose.x, pose.y), ClusterParams())
        assert len(clusters) == 1
        bias = 10.0 - clusters.centroids[0, 0]
        assert bias == pytest.approx(0.3 * np.pi / 4, abs=0.06)
        assert np.hypot(*(clusters.centres[0] - 10.0)) < 0.01 + 0.004 * distance
        assert clusters.radii[0] == pytest.approx(0.3, abs=0.03)


def test_a_partly_hidden_circle_keeps_its_centre() -> None:
    """With one side of the arc hidden (by an obstacle in front, say) the sensor-view circle
    shrinks toward the visible part; the least-squares fit to the arc keeps the true centre."""
    pose = Pose2D(8.0, 10.0, 0.0)
    mover = Mover(0.4, lambda t: (np.array([10.0, 10.0]), np.zeros(2)))
    scan = make_scan(0.0, pose, (mover,), np.random.default_rng(0))
    points = scan.points(pose)
    near = np.hypot(points[:, 0] - 10.0, points[:, 1] - 10.0) < 0.6
    for keep in (near, near & (points[:, 1] > 9.95)):  # whole near side, then its upper part
        clusters = cluster_points(points[keep], (pose.x, pose.y), ClusterParams())
        assert len(clusters) == 1
        assert np.hypot(*(clusters.centres[0] - 10.0)) < 0.02  # 0.23 m by the sensor view alone
        assert clusters.radii[0] == pytest.approx(0.4, abs=0.02)


def test_arc_centroid_offset_far_limit() -> None:
    s = 1e-4
    assert arc_centroid_offset(s) / s == pytest.approx(np.pi / 4, rel=1e-3)


def test_single_linkage_is_order_free_and_joins_wraparound() -> None:
    rng = np.random.default_rng(1)
    arc = np.linspace(-np.pi, np.pi, 60, endpoint=False)
    ring = np.column_stack((np.cos(arc), np.sin(arc)))  # beam 0 and beam 59 are neighbours
    blob = rng.normal((5.0, 0.0), 0.05, (20, 2))
    points = np.concatenate((ring[30:], blob, ring[:30]))
    labels = single_linkage_labels(points, 0.3)
    assert labels.tolist() == [0] * 30 + [1] * 20 + [0] * 30
    order = rng.permutation(points.shape[0])
    shuffled = single_linkage_labels(points[order], 0.3)
    same = labels[order][:, None] == labels[order][None, :]
    assert np.array_equal(same, shuffled[:, None] == shuffled[None, :])


def test_small_and_wall_sized_clusters_are_dropped() -> None:
    pair = np.array([[2.0, 0.0], [2.0, 0.05]])
    clusters = cluster_points(
        np.concatenate((pair, wall(4.0, -3.0, 3.0, spacing=0.06))), (0.0, 0.0), ClusterParams()
    )
    assert len(clusters) == 0
    assert np.all(clusters.labels == -1)


@pytest.mark.parametrize("side", [1.0, -1.0], ids=["ahead", "behind-across-the-scan-seam"])
def test_a_group_is_cut_into_one_circle_per_member(side: float) -> None:
    """Three touching discs near the sensor fit one circle wider than ``max_radius``: cut along
    the outline, each member gets its own circle (a whole group is not dropped as a wall). Behind
    the sensor the group straddles the scan's first and last beams."""
    th = np.linspace(-np.pi, np.pi, BEAMS, endpoint=False)
    dirs = np.column_stack((np.cos(th), np.sin(th)))
    members = np.array([[side, -0.5], [side, 0.0], [side, 0.5]])
    ranges = np.min([ray_circle(np.zeros(2), dirs, c, 0.28) for c in members], axis=0)
    seen = np.isfinite(ranges)
    points = dirs[seen] * ranges[seen, None]
    assert len(cluster_points(points, (0.0, 0.0), ClusterParams(group_extent=0.0))) == 0
    clusters = cluster_points(points, (0.0, 0.0), ClusterParams())
    assert len(clusters) == 3
    nearest = np.hypot(*(clusters.centres[:, None] - members[None]).transpose(2, 0, 1)).min(axis=1)
    assert np.all(nearest < 0.1)
    assert np.all(np.abs(clusters.radii - 0.28) < 0.06)


def test_a_group_walking_at_the_robot_stays_tracked() -> None:
    """A group of three walking shoulder to shoulder at the robot: once near, single linkage
    chains them into one cluster too wide for a person; cut into pieces, every member is tracked
    with its velocity. Left whole (``group_extent`` 0), the tracker loses the group."""
    movers = tuple(
        Mover(0.28, linear((14.0, 10.0 + dy), (10.9, 10.0 + dy), SPEED)) for dy in (-0.5, 0.0, 0.5)
    )
    near = slice(round(5.0 / DT), round(6.0 / DT))  # the last second: 1.0-1.5 m from the robot
    cut = run(movers, fixed_pose, duration=6.0)
    assert np.all(np.isfinite(cut.vel_err[near]))
    assert np.median(cut.vel_err[near]) < 0.1
    whole = run(
        movers, fixed_pose, 6.0, params=TrackerParams(clustering=ClusterParams(group_extent=0.0))
    )
    assert all(len(tracks) == 0 for tracks in whole.tracks[near])


def two_touching_discs() -> tuple[FloatArray, FloatArray, FloatArray]:
    """The scan points of two discs 0.15 m apart, side by side 3 m ahead of the sensor at the
    origin (one cluster by single linkage), their centres and radii."""
    th = np.linspace(-np.pi, np.pi, BEAMS, endpoint=False)
    dirs = np.column_stack((np.cos(th), np.sin(th)))
    centres, radii = np.array([[3.0, -0.34], [3.0, 0.34]]), np.array([0.25, 0.28])
    hits = [ray_circle(np.zeros(2), dirs, c, r) for c, r in zip(centres, radii, strict=True)]
    ranges = np.min(hits, axis=0)
    seen = np.isfinite(ranges)
    return dirs[seen] * ranges[seen, None], centres, radii


def test_a_cluster_two_tracks_share_is_cut_between_them() -> None:
    """Two touching discs are one cluster; with their tracks' predicted circles (a little off),
    each gets its own circle. Two tracks of one disc (their circles overlapping) do not cut it."""
    points, centres, radii = two_touching_discs()
    assert len(cluster_points(points, (0.0, 0.0), ClusterParams())) == 1
    predicted = (centres + np.array([[0.08, 0.05], [-0.06, -0.04]]), radii)
    clusters = cluster_points(points, (0.0, 0.0), ClusterParams(), predicted)
    assert len(clusters) == 2
    assert np.all(np.hypot(*(clusters.centres - centres).T) < 0.05)
    assert np.all(np.abs(clusters.radii - radii) < 0.05)
    one = points[points[:, 1] > 0.0]
    twice = (np.array([[3.0, 0.30], [3.0, 0.38]]), np.array([0.28, 0.28]))
    assert len(cluster_points(one, (0.0, 0.0), ClusterParams(), twice)) == 1


@pytest.mark.parametrize("apart", [0.65, 0.7, 0.75])
def test_walkers_passing_within_the_link_distance_keep_their_velocities(apart: float) -> None:
    """Two walkers pass each other head-on, their lines ``apart`` (surfaces 0.12-0.22 m apart
    as they pass, within the link distance), seen end-on so that neither hides the other. Cut
    between their tracks, the shared cluster leaves both tracks their velocities and ids; left
    whole (``split_shared`` off), its one circle drags a track's velocity far off."""
    movers = (
        Mover(0.25, linear((12.5, 12.0), (17.5, 12.0), 0.6)),
        Mover(0.28, linear((17.5, 12.0 + apart), (12.5, 12.0 + apart), 0.6)),
    )
    end_on = Pose2D(10.0, 12.4, 0.0)
    settled = slice(round(1.0 / DT), None)
    cut = run(movers, lambda t: end_on, duration=8.0)
    assert np.nanmax(cut.vel_err[settled]) < 0.15
    assert {track.id for tracks in cut.tracks[settled] for track in tracks} == {0, 1}
    whole = run(movers, lambda t: end_on, 8.0, params=TrackerParams(split_shared=False))
    assert np.nanmax(whole.vel_err[settled]) > 0.5


@pytest.mark.parametrize("map_match", [0.0, 0.05, 0.1, 0.2])
def test_the_map_explains_the_cells_within_its_tolerance(map_match: float) -> None:
    rng = np.random.default_rng(7)
    data = np.where(rng.random((30, 40)) < 0.03, OCCUPIED, FREE).astype(np.int8)
    grid = OccupancyGrid(data, 0.1)
    centres = np.stack(np.meshgrid((np.arange(40) + 0.5) * 0.1, (np.arange(30) + 0.5) * 0.1), -1)
    match = MapMatch.from_costmap(point_costmap(grid), map_match)
    explained = match.explains(centres.reshape(-1, 2))
    occupied = np.argwhere(data == OCCUPIED)
    cells = np.argwhere(np.ones(data.shape, dtype=bool))  # row-major, as the centres
    gaps = 0.1 * np.sqrt(((cells[:, None, :] - occupied[None, :, :]) ** 2).sum(-1)).min(axis=1)
    assert explained.tolist() == (gaps <= match.tolerance).tolist()


def best_matching(dist: FloatArray, gate: float) -> list[tuple[int, int]]:
    """By enumeration: the most pairs within ``gate``, then the least summed distance."""
    n, m = dist.shape
    candidates = []
    for perm in itertools.permutations(range(max(n, m))):
        pairs = [(i, j) for i, j in enumerate(perm) if i < n and j < m and dist[i, j] <= gate]
        candidates.append((len(pairs), -sum(dist[i, j] for i, j in pairs), pairs))
    return sorted(max(candidates, key=lambda c: (c[0], c[1]))[2])


def test_gated_assignment_is_the_optimal_matching_within_the_gate() -> None:
    rng = np.random.default_rng(3)
    for _ in range(200):  # one-row cases take the closest-pair path, the others may need the solver
        a = rng.random((int(rng.integers(1, 4)), 2))
        b = rng.random((int(rng.integers(1, 4)), 2))
        rows, cols = _gated_assignment(a, b, 0.4)
        dist = np.hypot(*(a[:, None, :] - b[None, :, :]).transpose(2, 0, 1))
        assert sorted(zip(rows.tolist(), cols.tolist(), strict=True)) == best_matching(dist, 0.4)


def test_gated_matches_without_the_solver_are_the_solvers() -> None:
    rng = np.random.default_rng(5)
    for _ in range(500):  # sparse gates mostly leave no choice, so the solver is mostly skipped
        a = rng.random((int(rng.integers(0, 5)), 2)) * 3.0
        b = rng.random((int(rng.integers(0, 5)), 2)) * 3.0
        cost = _gated_cost(a, b, 0.5)
        expected = np.full(len(a), -1)
        if cost.size:
            rows, cols = linear_sum_assignment(cost)
            inside = cost[rows, cols] < 1e9
            expected[rows[inside]] = cols[inside]
        assert _gated_matches(cost).tolist() == expected.tolist()


def test_many_tracks_outgrow_the_initial_table() -> None:
    blob = np.array([[0.0, 0.0], [0.05, 0.0], [0.1, 0.0]])
    points = np.concatenate([blob + np.array([2.0 + k, 5.0]) for k in range(40)])
    tracker = ObstacleTracker(TrackerParams(confirm_hits=2))
    pose = Pose2D(20.0, 0.0, 0.0)
    assert tracker.update(frame_at(0.0, pose, points)) == ()
    tracks = tracker.update_tracks(frame_at(0.1, pose, points))
    assert [t.id for t in tracks] == list(range(40))
    assert all(t.hits == 2 and t.misses == 0 for t in tracks)
    tracks = tracker.update_tracks(frame_at(0.2, pose, points[: 3 * 30]))  # 30 fed, 10 coast
    assert [(t.hits, t.misses) for t in tracks] == [(3, 0)] * 30 + [(2, 1)] * 10


def test_unknown_space_and_what_lies_off_the_map_are_never_the_maps() -> None:
    data = np.full((20, 20), FREE, dtype=np.int8)
    data[:, 0] = OCCUPIED
    data[:, 10:] = UNKNOWN
    match = MapMatch.from_costmap(point_costmap(OccupancyGrid(data, 0.1)), FrameParams.map_match)
    points = np.array([[0.15, 1.0], [0.25, 1.0], [1.5, 1.0], [5.0, 1.0]])
    assert match.explains(points).tolist() == [True, False, False, False]
