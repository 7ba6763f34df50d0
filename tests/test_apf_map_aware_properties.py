"""Randomized properties of the hybrid's local planner: the IAPF on the map-aware obstacle model,
with a costmap, scan points and 0-3 tracked obstacles.

Each test draws its cases from its own seeded generator, so a failure names a reproducible case.
The oracles are the planner's own building blocks: :func:`zenav.local.guard.shortfall` for the
collision guard's rule, :func:`zenav.local.evasion.predict_primitive` for the evasion check.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from helpers.observations import observe
from helpers.worlds import point_costmap

from zenav.costmap import Costmap
from zenav.grid import OCCUPIED, OccupancyGrid
from zenav.local.apf import FieldTerms, PotentialFieldPlanner
from zenav.local.apf_params import ApfParams
from zenav.local.drive import Drive
from zenav.local.evasion import GUARD_EVERY, EvasionCheck, predict_primitive, static_gap
from zenav.local.guard import PASS, GuardLimits, braking_continuation, shortfall
from zenav.local.limits import velocity_window
from zenav.local.obstacle_model import ObstacleModel, grid_origin
from zenav.local.types import LocalCommand, Observation, TrackedObstacle, Twist2D
from zenav.perception.scan_frame import MapMatch

PRM = ApfParams()
ROBOT, PERIOD = PRM.robot, PRM.drive.control_period
GUARD = GuardLimits(
    ROBOT, PRM.drive.guard_margin, PRM.drive.guard_track_margin, PRM.drive.guard_margin_growth,
    PRM.drive.guard_velocity_sigmas, PRM.drive.guard_restart, PERIOD,
)  # fmt: skip
CASES = 200
"""Cases per property: each costs a few planner cycles (tens of ms)."""


def room() -> tuple[OccupancyGrid, Costmap]:
    """A 4 m x 4 m room of 0.1 m cells with an inner wall at x = 2.5 m, y = 1 .. 3 m."""
    data = np.zeros((40, 40), dtype=np.int8)
    data[0, :] = data[-1, :] = data[:, 0] = data[:, -1] = OCCUPIED
    data[10:30, 25] = OCCUPIED
    grid = OccupancyGrid(data=data, resolution=0.1, origin=(0.0, 0.0, 0.0))
    return grid, point_costmap(grid)


GRID, COSTMAP = room()
MATCH = MapMatch.from_costmap(COSTMAP)
WALLS = GRID.cells_to_world(np.argwhere(GRID.data == OCCUPIED))


def planner() -> PotentialFieldPlanner:
    return PotentialFieldPlanner(FieldTerms.IAPF, ApfParams(), ObstacleModel.MAP_AWARE, COSTMAP)


def random_observation(
    rng: np.random.Generator, speed: tuple[float, float] = (-0.5, 0.5)
) -> Observation:
    """The robot somewhere in the room at a twist with ``speed`` in range, a random goal, the
    walls and up to 20 unmapped points in its scan, and 0-3 tracked obstacles within 2.5 m of it
    moving at up to 1 m/s each way (track ids 1, 2, 3)."""
    x, y = (float(c) for c in rng.uniform(0.5, 3.5, 2))
    twist = Twist2D(float(rng.uniform(*speed)), float(rng.uniform(-1.5, 1.5)))
    clutter = np.array([x, y]) + rng.uniform(-2.0, 2.0, (int(rng.integers(0, 21)), 2))
    tracks = []
    for track_id in range(1, int(rng.integers(0, 4)) + 1):
        distance, bearing = rng.uniform(0.3, 2.5), rng.uniform(-math.pi, math.pi)
        vx, vy = (float(u) for u in rng.uniform(-1.0, 1.0, 2))
        centre = (x + distance * math.cos(bearing), y + distance * math.sin(bearing))
        tracks.append(TrackedObstacle(centre, (vx, vy), float(rng.uniform(0.15, 0.35)), track_id))
    gx, gy = (float(c) for c in rng.uniform(0.0, 4.0, 2))
    return observe(
        x,
        y,
        float(rng.uniform(-math.pi, math.pi)),
        goal=(gx, gy),
        scan=np.vstack((WALLS, clutter)),
        twist=twist,
        obstacles=tuple(tracks),
        final_goal=bool(rng.random() < 0.5),
        match=MATCH,
    )


def test_map_aware_commands_never_exceed_the_limits() -> None:
    # As for the paper's model: within the speed limits and one period's acceleration of the
    # twist (the twist drawn beyond the limits too), zero only at the goal.
    rng = np.random.default_rng(11)
    reverse = PRM.drive.reverse_speed
    for _ in range(CASES):
        obs = random_observation(rng, speed=(-0.7, 0.8))
        command = planner().compute(obs)
        twist = obs.twist
        v_lo, v_hi = velocity_window(twist.v, -reverse, ROBOT.max_speed, ROBOT.max_accel, PERIOD)
        w_lo, w_hi = velocity_window(
            twist.omega, -ROBOT.max_yaw_rate, ROBOT.max_yaw_rate, ROBOT.max_yaw_accel, PERIOD
        )
        assert -reverse <= command.cmd_vel.v <= ROBOT.max_speed
        assert abs(command.cmd_vel.omega) <= ROBOT.max_yaw_rate
        rho_g = math.hypot(obs.goal[0] - obs.pose.x, obs.goal[1] - obs.pose.y)
        if rho_g <= PRM.drive.goal_tolerance:
            assert command == LocalCommand(Twist2D(0.0, 0.0), (0.0, 0.0))
        else:
            assert v_lo <= command.cmd_vel.v <= v_hi and w_lo <= command.cmd_vel.omega <= w_hi


def test_every_command_sent_is_admissible_or_the_braking_continuation() -> None:
    # The guard's promise (zenav.local.guard), whatever the field, giving way and the evasion
    # check asked for: a driving command keeps out of every tracked obstacle's predicted disc
    # while the robot moves and min(guard_margin, gap now) off every scan point the planner
    # keeps, or it stands at once, or it is the braking continuation of the twist, sent only
    # when no command in reach is admissible.
    rng = np.random.default_rng(12)
    stoppable = ROBOT.max_accel * PERIOD
    admissible = braked = 0
    for _ in range(CASES):  # twists within the robot's limits, as it drives them
        obs = random_observation(rng, speed=(-PRM.drive.reverse_speed, ROBOT.max_speed))
        fresh = planner()
        command = fresh.compute(obs).cmd_vel
        rho_g = math.hypot(obs.goal[0] - obs.pose.x, obs.goal[1] - obs.pose.y)
        if rho_g <= PRM.drive.goal_tolerance:
            continue  # the goal: zero, the navigator's to end the run
        if command.v == 0.0:
            assert abs(obs.twist.v) <= stoppable + 1e-12
            continue
        scene = fresh.scene(obs)
        pose = (obs.pose.x, obs.pose.y, obs.pose.yaw)
        age = obs.stamp - obs.scan.stamp
        if shortfall(command, scene.points, scene.predicted, pose, GUARD, age) <= PASS:
            admissible += 1
        else:  # to the last bit, as the drive clamps it to the window it lies on the edge of
            brake = braking_continuation(obs.twist, ROBOT, PERIOD)
            assert (command.v, command.omega) == pytest.approx((brake.v, brake.omega), rel=1e-12)
            braked += 1
    assert admissible and braked  # both occur


def test_the_evasion_check_replaces_a_command_only_when_holding_it_loses_the_gap() -> None:
    # PotentialFieldPlanner.evade: a command is replaced only if holding it brings a tracked
    # obstacle (keeping its velocity, or walking on or turning back at its pace within
    # near_horizon) within evasion_gap over evasion_horizon, as predict_primitive predicts it
    # from the current twist, braked where the collision guard would brake it.
    rng = np.random.default_rng(13)
    limits = EvasionCheck(
        PRM.evasion, ROBOT, PRM.drive.reverse_speed, PRM.obstacles.safety_margin
    ).limits
    guard = GUARD.settings()
    drive = Drive(PRM.drive, ROBOT, PRM.body_radius)
    statics_of = (COSTMAP.clearance, grid_origin(COSTMAP))
    replaced = 0
    for _ in range(CASES):
        obs = random_observation(rng)
        fresh = planner()
        scene = fresh.scene(obs)
        v, omega = (float(u) for u in rng.uniform((-0.5, -1.5), (0.5, 1.5)))
        command = drive.limit(v, omega, obs.twist)
        chosen = fresh.evade(command, scene, obs)
        if chosen == command:
            continue
        replaced += 1
        statics = (scene.unmapped, *statics_of)
        floor = min(static_gap(obs.pose.x, obs.pose.y, *statics, ROBOT.radius), 0.0)
        pose = (obs.pose.x, obs.pose.y, obs.pose.yaw, obs.twist.v, obs.twist.omega)
        held = (command.v, command.omega, command.v)
        contact, *_ = predict_primitive(
            pose, held, limits, scene.paced, statics, floor, guard=guard, guard_every=GUARD_EVERY
        )
        assert contact < math.inf
    assert replaced  # the cases do reach the check


def bits(command: LocalCommand) -> tuple[str, ...]:
    """The command's floats as their exact bits (``-0.0`` is not ``0.0`` here)."""
    return tuple(float(f).hex() for f in (*vars(command.cmd_vel).values(), *command.direction))


def test_the_same_observation_gives_the_same_command_bit_for_bit() -> None:
    # Two fresh planners, and one planner reset and given a rebuilt copy of the observation (a
    # new scan frame, so nothing comes from its per-scan cache), command the same.
    rng = np.random.default_rng(14)
    reused = planner()
    for _ in range(CASES):
        state = rng.bit_generator.state
        obs = random_observation(rng)
        rng_copy = np.random.default_rng()
        rng_copy.bit_generator.state = state
        copy = random_observation(rng_copy)
        assert copy is not obs and copy.scan is not obs.scan
        first = bits(planner().compute(obs))
        assert bits(planner().compute(obs)) == first
        reused.reset()
        assert bits(reused.compute(copy)) == first


WALKER = TrackedObstacle(
    (5.493688693268799, 3.2309168534570074), (0.11990395407739374, 0.48743031205478526),
    0.22883333197347222, 1,
)  # fmt: skip
YAW_LIMIT_CASE = observe(
    5.0, 3.0, 0.0, goal=(2.5415633783476164, 1.2694304099337792), final_goal=False,
    twist=Twist2D(0.3556846542104445, -1.4659638061312865), obstacles=(WALKER,),
)  # fmt: skip
"""Found by a random search: a robot turning near the yaw-rate limit past a walker."""


def test_the_guard_weighs_only_turns_the_drive_can_follow() -> None:
    # At 0.356 m/s turning at -1.466 rad/s past a walker, too fast to stop within a period: one
    # period's yaw acceleration more (-1.766 rad/s) is beyond the 1.5 rad/s limit, and the drive
    # would clamp it. The guard weighs the turns as driven, so what it sends is admissible as
    # the drive sends it.
    open_floor = PotentialFieldPlanner(
        FieldTerms.IAPF,
        ApfParams(),
        ObstacleModel.MAP_AWARE,
        point_costmap(OccupancyGrid(np.zeros((60, 100), dtype=np.int8), 0.1)),
    )
    obs = YAW_LIMIT_CASE
    command = open_floor.compute(obs).cmd_vel
    assert abs(command.omega) <= ROBOT.max_yaw_rate
    assert command != braking_continuation(obs.twist, ROBOT, PERIOD)
    scene = open_floor.scene(obs)
    pose = (obs.pose.x, obs.pose.y, obs.pose.yaw)
    assert shortfall(command, scene.points, scene.predicted, pose, GUARD) <= PASS
