"""The potential-field planner: its terms and obstacle models, the unreachable-goal fix, control."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from helpers.observations import observe
from helpers.worlds import point_costmap, wall
from scipy.optimize import brentq

from zenav.costmap import Costmap
from zenav.grid import OCCUPIED, OccupancyGrid
from zenav.local import fields
from zenav.local.apf import (
    FieldTerms,
    PotentialFieldPlanner,
)
from zenav.local.apf_params import ApfParams
from zenav.local.drive import steering_direction
from zenav.local.limits import velocity_window
from zenav.local.obstacle_model import ObstacleModel
from zenav.local.types import LocalPlanner, Observation, Pose2D, TrackedObstacle, Twist2D
from zenav.params import replace_fields
from zenav.perception.scan_frame import ScanFrame
from zenav.sim.robot import RobotState, integrate_unicycle, step_kinematic
from zenav.sim.scenario import Scenario

KHATIB, GOAL_DISTANCE, IAPF = FieldTerms.KHATIB, FieldTerms.GOAL_DISTANCE, FieldTerms.IAPF
MAP_AWARE = ObstacleModel.MAP_AWARE
POINT_ROBOT = replace_fields(ApfParams(), radius=0.0, safety_margin=0.0, d_star=math.inf)
"""The paper's field: a point robot, no goal-distance saturation."""
STEP = 0.1
"""The paper's geometric mode moves this far per cycle (m)."""


def test_params_carry_the_paper_defaults() -> None:
    field = ApfParams().field
    assert (field.k_att, field.k_rep, field.k_v, field.r, field.p) == (3.0, 5.0, 3.0, 3.0, 2.0)
    assert Scenario.step == STEP  # the geometric mode's step is the scenario's
    with pytest.raises(ValueError, match="k_rep"):
        replace_fields(ApfParams(), k_rep=0.0)
    with pytest.raises(ValueError, match="p must be >= 1"):
        replace_fields(ApfParams(), p=0.5)
    with pytest.raises(ValueError, match="radius"):
        replace_fields(ApfParams(), radius=-0.1)


def test_planners_are_local_planners() -> None:
    # At rest facing a goal 10 m straight ahead with nothing in the way, each sets off toward
    # it at the speed one control period of acceleration reaches (1.0 m/s^2 * 0.1 s).
    planners: list[LocalPlanner] = [
        PotentialFieldPlanner(KHATIB),
        PotentialFieldPlanner(GOAL_DISTANCE),
        PotentialFieldPlanner(IAPF),
    ]
    for planner in planners:
        planner.reset()
        assert isinstance(planner, PotentialFieldPlanner)
        command = planner.compute(observe())
        assert (command.cmd_vel, command.direction) == (Twist2D(v=0.1, omega=0.0), (1.0, 0.0))


def test_the_obstacle_model_is_chosen_not_implied_by_a_costmap() -> None:
    _, costmap = wall_map()
    with pytest.raises(ValueError, match="map-aware obstacle model needs the costmap"):
        PotentialFieldPlanner(IAPF, model=MAP_AWARE)
    with pytest.raises(ValueError, match="paper's obstacle model takes no costmap"):
        PotentialFieldPlanner(IAPF, costmap=costmap)
    assert PotentialFieldPlanner(IAPF, None, MAP_AWARE, costmap).model is MAP_AWARE


def test_the_terms_name_what_the_field_holds() -> None:
    assert not KHATIB.improved_repulsion and not KHATIB.dynamic_field
    assert GOAL_DISTANCE.improved_repulsion and not GOAL_DISTANCE.dynamic_field
    assert IAPF.improved_repulsion and IAPF.dynamic_field  # the paper's IAPF: Eq. 13-25


# --- obstacle model ----------------------------------------------------------------------------


def test_a_wall_repels_as_one_obstacle_at_its_nearest_point() -> None:
    points = wall(2.0, -1.0, 1.0)  # 41 points, nearest to the origin is (2, 0)
    # The planner's repulsion equals one point obstacle at (2, 0), not 41 of them.
    planner = PotentialFieldPlanner(KHATIB, POINT_ROBOT)
    force = planner.forces(observe(scan=points)).repulsion
    np.testing.assert_allclose(force, fields.khatib_repulsive_force((0, 0), [[2, 0]], 5.0, 3.0))


def test_scan_points_of_a_tracked_obstacle_are_not_counted_twice() -> None:
    person = TrackedObstacle(position=(2.0, 0.0), velocity=(0.0, 0.0), radius=0.25)
    angles = np.linspace(0.0, 2.0 * np.pi, 24, endpoint=False)
    outline = np.column_stack((2.0 + 0.25 * np.cos(angles), 0.25 * np.sin(angles)))
    far_wall = wall(-2.0, -1.0, 1.0)
    scan = np.vstack((outline, far_wall))
    frame = ScanFrame.of_points(0.0, (0.0, 0.0), scan).with_tracks((person,), margin=0.1)
    np.testing.assert_allclose(frame.off_tracks({person.track_id}), far_wall)

    planner = PotentialFieldPlanner(GOAL_DISTANCE, POINT_ROBOT)
    obs = observe(scan=scan, obstacles=(person,), goal=(1.0, 3.0))
    expected = fields.improved_repulsive_force(
        (0, 0), [[-2.0, 0.0], [2.0, 0.0]], (1.0, 3.0), 5.0, 3.0, 2.0, [0.0, 0.25], 0.01
    )
    np.testing.assert_allclose(planner.forces(obs).repulsion, expected)


def test_robot_radius_and_safety_margin_are_subtracted_from_obstacle_distances() -> None:
    planner = PotentialFieldPlanner(
        KHATIB, replace_fields(ApfParams(), radius=0.45, safety_margin=0.05)
    )
    force = planner.forces(observe(scan=np.array([[1.0, 0.0]]))).repulsion
    # rho = 1 - 0.45 - 0.05 = 0.5: |F| = 5 * (2 - 1/3) / 0.25 = 100/3, pointing away (-x).
    np.testing.assert_allclose(force, [-100.0 / 3.0, 0.0])


def wall_map() -> tuple[OccupancyGrid, Costmap]:
    data = np.zeros((40, 40), dtype=np.int8)
    data[10:30, 25] = OCCUPIED  # a wall at x = 2.5 .. 2.6 (0.1 m cells), y = 1 .. 3
    grid = OccupancyGrid(data=data, resolution=0.1, origin=(0.0, 0.0, 0.0))
    return grid, point_costmap(grid)


def test_costmap_obstacles_repel_and_merge_with_the_scan() -> None:
    grid, costmap = wall_map()
    wide = replace_fields(POINT_ROBOT, map_influence=3.0)  # mapped obstacles felt as far as r
    robot = observe(1.0, 2.05, goal=(1.0, 3.5))
    with_map = PotentialFieldPlanner(KHATIB, wide, MAP_AWARE, costmap).forces(robot).repulsion
    # The nearest obstacle cell centre is (2.55, 2.05): rho = 1.55, one obstacle.
    expected = fields.khatib_repulsive_force((1.0, 2.05), [[2.55, 2.05]], 5.0, 3.0)
    np.testing.assert_allclose(with_map, expected, atol=1e-9)
    assert with_map[0] < 0.0

    # The same wall also seen by the lidar still counts once.
    cells = grid.cells_to_world(np.argwhere(grid.data == OCCUPIED))
    seen = observe(1.0, 2.05, goal=(1.0, 3.5), scan=cells)
    both = PotentialFieldPlanner(KHATIB, wide, MAP_AWARE, costmap).forces(seen).repulsion
    np.testing.assert_allclose(both, expected, atol=1e-9)
    np.testing.assert_allclose(
        PotentialFieldPlanner(KHATIB, POINT_ROBOT).forces(seen).repulsion, expected, atol=1e-9
    )


def test_with_a_map_mapped_walls_are_a_safety_band_and_unmapped_obstacles_reach_further() -> None:
    grid, costmap = wall_map()
    prm = replace_fields(POINT_ROBOT, map_influence=0.2, obstacle_band=0.3, time_headway=1.0)
    cells = grid.cells_to_world(np.argwhere(grid.data == OCCUPIED))
    box = np.array([[1.0, 1.0]])  # not on the map
    planner = PotentialFieldPlanner(GOAL_DISTANCE, prm, MAP_AWARE, costmap)
    # The mapped wall 1.55 m away is beyond the 0.2 m band; the box 1.05 m away is beyond the
    # 0.3 m band of a robot at rest: no repulsion at all.
    still = observe(1.0, 2.05, goal=(1.0, 3.5), scan=np.vstack((cells, box)))
    np.testing.assert_allclose(planner.forces(still).repulsion, [0.0, 0.0])
    # Closing in on the box at 1 m/s widens its influence to 0.3 + 1.0 = 1.3 m: it repels.
    closing = observe(1.0, 2.05, -math.pi / 2, goal=(1.0, 0.0), scan=box, twist=Twist2D(v=1.0))
    expected = fields.improved_repulsive_force(
        (1.0, 2.05), box, (1.0, 0.0), 5.0, 1.3, 2.0, 0.0, prm.obstacles.rho_min
    )
    np.testing.assert_allclose(planner.forces(closing).repulsion, expected)
    assert planner.forces(closing).repulsion[1] > 0.0
    # 0.1 m from the wall the band acts (rho = 0.05 + 0.05 cells' offset), pushing off the wall.
    near = observe(2.4, 2.05, goal=(2.4, 3.5), scan=cells)
    assert planner.forces(near).repulsion[0] < 0.0


# --- the paper's "unreachable target" fix (Eq. 13-16) ------------------------------------------


def run_point_robot(
    planner: PotentialFieldPlanner, goal: tuple[float, float], obstacle: np.ndarray
) -> tuple[bool, int, np.ndarray]:
    """The paper's geometric mode: each cycle moves ``step`` along the unit force."""
    position = np.array([0.0, 0.0])
    trail = [position]
    for cycle in range(300):
        obs = observe(position[0], position[1], goal=goal, scan=obstacle)
        direction = planner.compute(obs).direction
        if direction == (0.0, 0.0):  # within goal_tolerance (or no force at all)
            return True, cycle, np.array(trail)
        position = position + STEP * np.asarray(direction)
        trail.append(position)
    return False, 300, np.array(trail)


def test_goal_beside_an_obstacle_is_unreachable_for_apf_but_not_for_iapf() -> None:
    # Goal (5, 0.3) is 0.5 m in front of a 1 m wall at x = 5.5. At the goal Khatib's repulsion is
    # 5 * (1/0.5 - 1/3) / 0.5^2 = 33.3 against zero attraction, so traditional APF stalls where
    # 3 d = 5 (1/(0.5 + d) - 1/3) / (0.5 + d)^2, i.e. d = 0.658 m short, and dithers there.
    goal = (5.0, 0.3)
    obstacle = wall(5.5, -0.5, 0.5, spacing=0.1)

    reached, cycles, trail = run_point_robot(
        PotentialFieldPlanner(KHATIB, POINT_ROBOT), goal, obstacle
    )
    assert not reached
    last = trail[-50:]
    distance = np.linalg.norm(last - np.asarray(goal), axis=1)
    stall = brentq(lambda d: 3 * d - 5 * (1 / (0.5 + d) - 1 / 3) / (0.5 + d) ** 2, 0.1, 2.0)
    assert distance.min() == pytest.approx(stall, abs=STEP)  # stops short...
    assert np.ptp(last[:, 0]) <= 0.11  # ...oscillating within one step

    # With rho_g^p in the repulsion both F_rep1 and F_rep2 vanish at the goal: IAPF arrives.
    reached, cycles, trail = run_point_robot(
        PotentialFieldPlanner(GOAL_DISTANCE, POINT_ROBOT), goal, obstacle
    )
    assert reached
    assert np.linalg.norm(trail[-1] - np.asarray(goal)) <= POINT_ROBOT.drive.goal_tolerance
    # Straight there at 0.1 m per cycle: within 2 cm of the line, in the fewest cycles.
    along = math.hypot(*goal)
    off_line = np.abs(trail[:, 0] * goal[1] - trail[:, 1] * goal[0]) / along
    assert off_line.max() < 0.02
    assert cycles == math.ceil((along - POINT_ROBOT.drive.goal_tolerance) / STEP)


# --- the dynamic field (Eq. 17-25) ---------------------------------------------------------------


def test_dynamic_field_adds_the_velocity_terms() -> None:
    goal = (6.0, 0.0)
    coming = TrackedObstacle(position=(2.0, 0.0), velocity=(-0.5, 0.0), radius=0.3)
    leaving = TrackedObstacle(position=(2.0, 0.0), velocity=(1.0, 0.0), radius=0.3)
    iapf, dynamic = (
        PotentialFieldPlanner(GOAL_DISTANCE, POINT_ROBOT),
        PotentialFieldPlanner(IAPF, POINT_ROBOT),
    )
    twist = Twist2D(v=0.2)  # heading +x: robot velocity (0.2, 0)

    approach = observe(goal=goal, twist=twist, obstacles=(coming,))
    static, moving = iapf.forces(approach), dynamic.forces(approach)
    # 6 m from the goal v_goal is max_speed toward it, (0.5, 0): the attraction gains
    # k_v (v_goal - v) = 3 * (0.5 - 0.2, 0) = (0.9, 0) (Eq. 18).
    np.testing.assert_allclose(moving.attraction - static.attraction, [0.9, 0.0])
    # v - v_obs = (0.7, 0) points at the obstacle: repulsion gains -k_rep e = (-5, 0) (Eq. 25).
    np.testing.assert_allclose(moving.repulsion - static.repulsion, [-5.0, 0.0])

    # v - v_obs = (-0.8, 0): the robot falls behind, so no velocity repulsion.
    recede = observe(goal=goal, twist=twist, obstacles=(leaving,))
    np.testing.assert_allclose(dynamic.forces(recede).repulsion, iapf.forces(recede).repulsion)


def test_goal_velocity_passes_subgoals_and_brakes_to_rest_at_the_final_goal() -> None:
    dynamic = PotentialFieldPlanner(IAPF, POINT_ROBOT)  # max_speed 0.5, max_accel 1
    assert dynamic.goal_velocity(observe(goal=(0.0, 3.0))) == pytest.approx((0.0, 0.5))
    # sqrt(2 * 1 * 0.02) = 0.2 m/s, 2 cm before the final goal...
    assert dynamic.goal_velocity(observe(goal=(0.02, 0.0))) == pytest.approx((0.2, 0.0))
    # ...but a sub-goal is passed through at full speed.
    sub = observe(goal=(0.02, 0.0), final_goal=False)
    assert dynamic.goal_velocity(sub) == pytest.approx((0.5, 0.0))


def test_dynamic_planner_at_its_goal_velocity_without_tracked_obstacles_is_iapf() -> None:
    scan = wall(2.0, -1.0, 1.0)
    obs = observe(goal=(4.0, 0.0), scan=scan, twist=Twist2D(v=0.5))
    np.testing.assert_allclose(
        PotentialFieldPlanner(IAPF).forces(obs).total,
        PotentialFieldPlanner(GOAL_DISTANCE).forces(obs).total,
    )


def test_dynamic_planner_reports_the_field_and_steers_on_the_bisector() -> None:
    # A wall ahead and to the left, the robot slower than its goal velocity: the velocity term
    # points along the course, so the heading turns away from the wall less than the field does.
    obs = observe(goal=(4.0, 0.0), scan=wall(2.0, 0.3, 1.0), twist=Twist2D(v=0.4))
    planner = PotentialFieldPlanner(IAPF, POINT_ROBOT)
    forces = planner.forces(obs)
    # 4 m from the goal v_goal is max_speed along x: k_v (0.5 - 0.4) = 0.3 (Eq. 18).
    np.testing.assert_allclose(forces.velocity, [0.3, 0.0])
    hx, hy = steering_direction((forces.total[0], forces.total[1]), (forces.velocity[0], 0.0))
    heading, field = math.atan2(hy, hx), math.atan2(forces.total[1], forces.total[0])
    assert field < heading < 0.0
    command = planner.compute(obs)
    assert command.direction == pytest.approx(tuple(forces.total / np.linalg.norm(forces.total)))
    assert command.cmd_vel.omega == pytest.approx(POINT_ROBOT.drive.k_heading * heading)
    # With an obstacle tracked (here far behind, standing), it steers on the field itself.
    far = TrackedObstacle(position=(-20.0, 0.0), velocity=(0.0, 0.0), radius=0.3)
    tracked = dataclasses.replace(obs, obstacles=(far,))
    assert planner.forces(tracked).total == pytest.approx(forces.total)
    assert planner.compute(tracked).cmd_vel.omega == pytest.approx(
        POINT_ROBOT.drive.k_heading * field
    )


# --- control mode --------------------------------------------------------------------------------


def test_straight_ahead_drives_at_full_speed() -> None:
    command = PotentialFieldPlanner(GOAL_DISTANCE).compute(
        observe(goal=(10.0, 0.0), twist=Twist2D(v=0.5))
    )
    assert command.direction == pytest.approx((1.0, 0.0))
    assert command.cmd_vel == Twist2D(v=0.5, omega=0.0)


def test_goal_to_the_side_turns_in_place_within_the_acceleration_limit() -> None:
    prm = ApfParams()
    command = PotentialFieldPlanner(GOAL_DISTANCE, prm).compute(observe(goal=(0.0, 5.0)))
    assert command.direction == pytest.approx((0.0, 1.0))
    # err = pi/2: v = 0.5 * max(0, cos(pi/2)) = 0; omega = 1.5 * pi/2 = 2.36, but from rest the
    # yaw rate can only reach max_yaw_accel * control_period = 3 * 0.1 = 0.3 rad/s.
    assert command.cmd_vel.v == pytest.approx(0.0, abs=1e-12)
    assert command.cmd_vel.omega == pytest.approx(0.3)
    # Already turning at 1.4 rad/s: the window is [1.1, 1.5], clipped at max_yaw_rate 1.5.
    turning = PotentialFieldPlanner(GOAL_DISTANCE, prm).compute(
        observe(goal=(0.0, 5.0), twist=Twist2D(omega=1.4))
    )
    assert turning.cmd_vel.omega == pytest.approx(1.5)
    behind = PotentialFieldPlanner(GOAL_DISTANCE, prm).compute(observe(goal=(-5.0, -0.1)))
    assert behind.cmd_vel.v == 0.0 and behind.cmd_vel.omega < 0.0


def test_at_the_start_it_turns_on_the_spot_until_aligned() -> None:
    # Goal 45 deg to the left: past start_alignment (0.3 rad) a started planner would drive off
    # at 0.5 * cos(45 deg); a new run first turns on the spot.
    planner = PotentialFieldPlanner(GOAL_DISTANCE, ApfParams())
    turning = Twist2D(omega=1.2)
    aside = observe(goal=(5.0, 5.0), twist=turning)
    first = planner.compute(aside).cmd_vel
    assert first.v == 0.0 and first.omega == pytest.approx(1.5 * math.pi / 4)
    # Within 0.3 rad (0.2 here) it drives, and from then on it turns while driving.
    assert planner.compute(observe(goal=(5.0, 1.0), twist=turning)).cmd_vel.v == pytest.approx(0.1)
    assert planner.compute(aside).cmd_vel.v == pytest.approx(0.1)  # window from rest: 1 * 0.1
    planner.reset()  # a new run aligns again
    assert planner.compute(aside).cmd_vel.v == 0.0


def test_slows_down_near_the_final_goal_only() -> None:
    # Goal 0.5 m ahead, moving at 0.3 m/s: |F| = 3 * 0.5 = 1.5 against 3 * 1.0 at the slow-down
    # radius, so v = 0.5 * 1.5 / 3 = 0.25 (within the window [0.2, 0.4]).
    final = PotentialFieldPlanner(GOAL_DISTANCE).compute(
        observe(goal=(0.5, 0.0), twist=Twist2D(v=0.3))
    )
    assert final.cmd_vel.v == pytest.approx(0.25)
    # A sub-goal is passed at speed: 0.5, limited by the window to 0.4.
    sub = PotentialFieldPlanner(GOAL_DISTANCE).compute(
        observe(goal=(0.5, 0.0), twist=Twist2D(v=0.3), final_goal=False)
    )
    assert sub.cmd_vel.v == pytest.approx(0.4)


def test_zero_command_at_the_goal() -> None:
    command = PotentialFieldPlanner(IAPF).compute(observe(goal=(0.05, 0.05), twist=Twist2D(v=0.2)))
    assert command.cmd_vel == Twist2D(0.0, 0.0)
    assert command.direction == (0.0, 0.0)


def test_commands_never_exceed_the_limits() -> None:
    prm = ApfParams()
    rng = np.random.default_rng(7)
    planners = [
        PotentialFieldPlanner(KHATIB, prm),
        PotentialFieldPlanner(GOAL_DISTANCE, prm),
        PotentialFieldPlanner(IAPF, prm),
    ]
    for _ in range(100):
        scan = rng.uniform(-3.0, 3.0, size=(rng.integers(0, 60), 2))
        twist = Twist2D(v=float(rng.uniform(-0.2, 0.8)), omega=float(rng.uniform(-2.0, 2.0)))
        x, y = rng.uniform(-0.5, 0.5, size=2)
        gx, gy = rng.uniform(-4.0, 4.0, size=2)
        obs = observe(
            float(x),
            float(y),
            float(rng.uniform(-np.pi, np.pi)),
            goal=(float(gx), float(gy)),
            scan=scan,
            twist=twist,
        )
        reverse, robot = prm.drive.reverse_speed, prm.robot
        v_lo, v_hi = velocity_window(twist.v, -reverse, robot.max_speed, robot.max_accel, 0.1)
        w_lo, w_hi = velocity_window(twist.omega, -1.5, 1.5, robot.max_yaw_accel, 0.1)
        # Only at the goal may a command stop at once, outside the window, with no direction.
        at_goal = math.hypot(gx - x, gy - y) <= prm.drive.goal_tolerance
        for planner in planners:
            command = planner.compute(obs)
            assert -reverse <= command.cmd_vel.v <= robot.max_speed
            assert abs(command.cmd_vel.omega) <= robot.max_yaw_rate
            if at_goal:
                assert (command.cmd_vel, command.direction) == (Twist2D(0.0, 0.0), (0.0, 0.0))
            else:
                assert v_lo <= command.cmd_vel.v <= v_hi and w_lo <= command.cmd_vel.omega <= w_hi
                assert math.hypot(*command.direction) == pytest.approx(1.0)


def test_control_mode_reaches_a_goal_beside_an_obstacle() -> None:
    # A differential-drive robot (unicycle, 0.1 s steps) follows the IAPF to a goal 0.6 m in front
    # of a wall, never touching it.
    prm = ApfParams()
    planner = PotentialFieldPlanner(GOAL_DISTANCE, prm)
    goal, obstacle = (4.0, 1.0), wall(4.6, 0.0, 2.0)
    pose, twist = Pose2D(0.0, 0.0, 0.0), Twist2D()
    for _ in range(400):
        obs = observe(pose.x, pose.y, pose.yaw, goal=goal, scan=obstacle, twist=twist)
        twist = planner.compute(obs).cmd_vel
        if twist == Twist2D(0.0, 0.0):
            break
        pose = integrate_unicycle(pose, twist, prm.drive.control_period)
        assert np.min(np.hypot(obstacle[:, 0] - pose.x, obstacle[:, 1] - pose.y)) > prm.robot.radius
    assert math.hypot(goal[0] - pose.x, goal[1] - pose.y) <= prm.drive.goal_tolerance


# --- production behaviour: saturation, braking, lanes, evasion ---------------------------------


def test_a_far_subgoal_does_not_blow_up_the_repulsion() -> None:
    # A box 1.5 m ahead, 0.8 m to the side, and a sub-goal 12 m straight ahead: with the paper's
    # field the repulsion (x rho_g^2 = 144) turns the robot back; with d* = 2 it drives past.
    scan = np.array([[1.5, 0.8]])
    goal = (12.0, 0.0)
    paper = PotentialFieldPlanner(GOAL_DISTANCE, replace_fields(ApfParams(), d_star=math.inf))
    saturated = PotentialFieldPlanner(GOAL_DISTANCE, ApfParams())
    assert paper.compute(observe(goal=goal, scan=scan, final_goal=False)).direction[0] < 0.0
    assert saturated.compute(observe(goal=goal, scan=scan, final_goal=False)).direction[0] > 0.5


def test_speed_is_capped_by_the_free_distance_ahead() -> None:
    planner = PotentialFieldPlanner(GOAL_DISTANCE, ApfParams())  # body radius 0.22 + 0.05
    goal = (3.0, 0.0)  # straight on, behind the wall: the direction stays +x
    far = observe(goal=goal, scan=wall(2.0, -1.0, 1.0), twist=Twist2D(v=0.5), final_goal=False)
    assert planner.compute(far).cmd_vel.v == pytest.approx(0.5)
    # 0.29 m ahead the disc has 0.02 m to go: the cap sqrt(2 a d) = 0.2 brakes as hard as the
    # acceleration limit allows this cycle.
    near = observe(goal=goal, scan=wall(0.29, -1.0, 1.0), twist=Twist2D(v=0.5), final_goal=False)
    assert planner.compute(near).cmd_vel.v == pytest.approx(0.4)  # 0.5 - max_accel * 0.1


def test_subgoals_are_reached_at_corner_speed() -> None:
    prm = replace_fields(ApfParams(), max_speed=0.8)
    planner = PotentialFieldPlanner(GOAL_DISTANCE, prm)
    # 0.25 m before a key node at full speed: v <= sqrt(0.3^2 + 2 * 1 * 0.25) = 0.768.
    obs = observe(goal=(0.25, 0.0), twist=Twist2D(v=0.8), final_goal=False)
    assert planner.compute(obs).cmd_vel.v == pytest.approx(math.sqrt(0.59))


def test_the_evasion_check_leaves_a_safe_command_alone_and_replaces_an_unsafe_one() -> None:
    _, costmap = wall_map()
    planner = PotentialFieldPlanner(
        IAPF, replace_fields(ApfParams(), max_speed=0.5), MAP_AWARE, costmap
    )
    far = TrackedObstacle(position=(3.5, 2.05), velocity=(0.0, 0.0), radius=0.25)
    obs = observe(1.0, 2.05, goal=(3.0, 3.5), obstacles=(far,))
    command = Twist2D(0.3, 0.0)
    assert planner.evade(command, planner.scene(obs), obs) == command
    # A person 1 m ahead walking at the robot at 0.6 m/s: holding 0.3 m/s straight on closes the
    # gap within the horizon, so the check picks another primitive (stop, back off or turn away).
    person = TrackedObstacle(position=(2.0, 2.05), velocity=(-0.6, 0.0), radius=0.25)
    obs = observe(1.0, 2.05, twist=Twist2D(v=0.3), goal=(3.0, 2.05), obstacles=(person,))
    assert planner.evade(command, planner.scene(obs), obs).v < 0.3


def test_a_command_into_a_wall_is_no_reason_to_skip_the_evasion_check() -> None:
    # Driving at a wall 0.5 m ahead while a person walks down onto the robot's track: holding
    # the field's command both hits the wall and loses the gap, so a primitive clear of the wall
    # (turning or backing away) must replace it, not the command be kept for the wall's sake.
    _, costmap = wall_map()
    planner = PotentialFieldPlanner(
        IAPF, replace_fields(ApfParams(), max_speed=0.5), MAP_AWARE, costmap
    )
    person = TrackedObstacle(position=(2.0, 3.0), velocity=(0.0, -0.6), radius=0.25)
    obs = observe(2.0, 2.05, twist=Twist2D(v=0.5), goal=(3.0, 2.05), obstacles=(person,))
    command = Twist2D(0.5, 0.0)
    # The first step of a primitive that turns away, from 0.5 m/s straight on: braking and
    # turning as hard as the limits allow (0.5 - 1.0 * 0.1 m/s, 3.0 * 0.1 rad/s).
    chosen = planner.evade(command, planner.scene(obs), obs)
    assert (chosen.v, abs(chosen.omega)) == pytest.approx((0.4, 0.3))


def test_backs_off_from_an_obstacle_coming_head_on() -> None:
    _, costmap = wall_map()
    planner = PotentialFieldPlanner(IAPF, ApfParams(), MAP_AWARE, costmap)
    person = TrackedObstacle(position=(1.6, 2.05), velocity=(-0.5, 0.0), radius=0.25)
    obs = observe(1.0, 2.05, goal=(3.0, 2.05), obstacles=(person,), final_goal=False)
    command = planner.compute(obs).cmd_vel
    assert command.v < 0.0  # reversing at once (turning around would take a second)


def test_a_planner_reused_over_cycles_commands_as_a_fresh_one() -> None:
    # Between scans the same scan and tracks are passed again while the robot moves: the
    # planner's per-scan cache must not change a command, nor keep one scan's obstacles for
    # the next.
    _, costmap = wall_map()
    rng = np.random.default_rng(3)
    reused = PotentialFieldPlanner(IAPF, ApfParams(), MAP_AWARE, costmap)
    person = TrackedObstacle(position=(2.0, 1.2), velocity=(-0.4, 0.1), radius=0.25)
    scans = [
        (np.vstack((wall(2.45, 1.0, 3.0), rng.uniform(0.5, 3.5, (30, 2)))), (person,)),
        (np.vstack((wall(2.45, 1.5, 3.0), rng.uniform(0.5, 3.5, (30, 2)))), ()),
    ]
    for scan, tracks in scans:
        for x, y, yaw in [(1.0, 2.0, 0.0), (1.1, 2.1, 0.3), (1.3, 1.8, -0.4)]:
            obs = observe(x, y, yaw, goal=(3.2, 2.5), scan=scan, obstacles=tracks,
                          twist=Twist2D(0.3, 0.1))  # fmt: skip
            fresh = PotentialFieldPlanner(IAPF, ApfParams(), MAP_AWARE, costmap)
            assert reused.compute(obs) == fresh.compute(obs)
            np.testing.assert_array_equal(reused.scene(obs).points, fresh.scene(obs).points)


def test_a_robot_wedged_in_a_passage_still_turns_on_the_spot() -> None:
    """Standing still 0.01 m inside its safety margin in a 0.65 m passage, turned across it: the
    braking-arc check must not stop the turn (a disc turning on the spot sweeps nothing), or the
    robot stays put for good."""
    xs = np.linspace(-2.0, 2.0, 401)
    scan = np.concatenate(
        (np.column_stack((xs, np.full(401, -0.31))), np.column_stack((xs, np.full(401, 0.34))))
    )
    planner = PotentialFieldPlanner(IAPF, replace_fields(ApfParams(), radius=0.25))
    planner.compute(observe(0.0, 0.0, math.pi / 2, scan=scan, goal=(1.2, 0.0)))  # aligned: driving
    command = planner.compute(observe(0.0, 0.0, math.radians(153.5), scan=scan, goal=(1.2, 0.0)))
    # Clockwise, the short way round to the goal, as fast as one period from rest allows.
    assert (command.cmd_vel.v, command.cmd_vel.omega) == pytest.approx((0.0, -0.3))


def open_floor() -> Costmap:
    """A 10 m x 6 m floor without obstacles: the hybrid's costmap, nothing to steer round."""
    return point_costmap(OccupancyGrid(np.zeros((60, 100), dtype=np.int8), 0.1))


def on_course(obstacle: TrackedObstacle, stamp: float = 0.0) -> Observation:
    """Driving at 0.5 m/s along y = 3 toward a sub-goal 6 m ahead, ``obstacle`` tracked."""
    obs = observe(1.0, 3.0, goal=(7.0, 3.0), twist=Twist2D(0.5), obstacles=(obstacle,),
                  final_goal=False)  # fmt: skip
    return dataclasses.replace(obs, stamp=stamp)


CROSSING = TrackedObstacle(position=(3.0, 4.5), velocity=(0.0, -0.5), radius=0.25)
"""A walker that crosses the robot's line 2 m ahead as the robot would get there."""


def test_gives_way_to_an_obstacle_crossing_its_course() -> None:
    # Holding 0.5 m/s meets the walker where it crosses: the robot stays on its course (no
    # turn) and brakes within the acceleration limit, to wait or to pass behind it. The
    # paper's dynamic field steers round instead.
    giving_way = PotentialFieldPlanner(IAPF, ApfParams(), MAP_AWARE, open_floor()).compute(
        on_course(CROSSING)
    )
    assert giving_way.cmd_vel == Twist2D(v=0.4, omega=0.0)
    steering = PotentialFieldPlanner(
        IAPF, replace_fields(ApfParams(), yield_shares=()), MAP_AWARE, open_floor()
    )
    assert steering.compute(on_course(CROSSING)).cmd_vel.omega < -0.1


def walker_bound_for(lane_ahead: float) -> TrackedObstacle:
    """A walker 0.6 m past the robot's line 1.6 m ahead, walking away from it at 0.5 m/s, that
    has been ``lane_ahead`` m farther along its way before."""
    return TrackedObstacle(
        (2.6, 2.4), (0.0, -0.5), 0.25, 1, pace=(0.0, -0.5), lane_ahead=lane_ahead
    )


def test_crosses_behind_a_walker_bound_for_the_far_end_of_its_lane() -> None:
    # Known to walk on 1.5 m before it turns back, the walker cannot be back before the robot
    # has crossed: full speed on. Of unknown lane, it may turn back at once: the robot slows.
    planner = PotentialFieldPlanner(IAPF, ApfParams(), MAP_AWARE, open_floor())
    assert planner.compute(on_course(walker_bound_for(1.5))).cmd_vel == Twist2D(0.5, 0.0)
    planner = PotentialFieldPlanner(IAPF, ApfParams(), MAP_AWARE, open_floor())
    assert planner.compute(on_course(walker_bound_for(0.0))).cmd_vel.v < 0.5


def test_waits_outside_the_lane_then_crosses_behind_the_walker() -> None:
    # Closed loop on the simulator's robot model: a walker comes down its lane 2 m ahead at
    # 0.5 m/s, just in time to meet the robot driving at 0.5 m/s. The robot stops short of the
    # strip the walker sweeps and stands there while it passes, then crosses and goes on.
    planner = PotentialFieldPlanner(IAPF, ApfParams(), MAP_AWARE, open_floor())
    state = RobotState(Pose2D(1.0, 3.0, 0.0), Twist2D(0.5, 0.0))
    strip = 3.0 - CROSSING.radius - ApfParams().robot.radius  # the robot's x where it begins
    nearest = math.inf
    for k in range(200):
        t = 0.05 * k
        walker = dataclasses.replace(CROSSING, position=(3.0, 4.5 - 0.5 * t), pace=(0.0, -0.5))
        obs = observe(
            state.pose.x, state.pose.y, state.pose.yaw, goal=(7.0, 3.0), twist=state.twist,
            obstacles=(walker,), final_goal=False, stamp=t,
        )  # fmt: skip
        command = planner.compute(obs).cmd_vel
        if abs(walker.position[1] - 3.0) < CROSSING.radius + ApfParams().robot.radius + 0.1:
            nearest = min(nearest, strip - state.pose.x)  # while the walker is at the line
        state = step_kinematic(state, command, ApfParams().robot, 0.05)
    assert 0.0 < nearest < 0.6  # it waited at the strip's edge
    assert state.pose.x > 3.0 + CROSSING.radius + ApfParams().robot.radius  # and crossed


def test_does_not_give_way_to_an_obstacle_on_its_line() -> None:
    # One coming up from behind faster than the robot: slowing down would let it catch up.
    chaser = TrackedObstacle(position=(-0.5, 3.0), velocity=(0.7, 0.0), radius=0.25)
    planner = PotentialFieldPlanner(IAPF, ApfParams(), MAP_AWARE, open_floor())
    steering = PotentialFieldPlanner(
        IAPF, replace_fields(ApfParams(), yield_shares=()), MAP_AWARE, open_floor()
    )
    assert planner.compute(on_course(chaser)) == steering.compute(on_course(chaser))


def test_once_giving_way_fails_the_field_steers_for_a_doubling_hold() -> None:
    # A walker about to cross just ahead: not even braking to a stop keeps it 0.5 m off, so the
    # field steers, and goes on steering round the far walker for yield_hold (2 s), then for
    # twice that when giving way fails again at once.
    close = TrackedObstacle(position=(1.6, 3.6), velocity=(0.0, -0.5), radius=0.25)
    planner = PotentialFieldPlanner(IAPF, ApfParams(), MAP_AWARE, open_floor())
    steering = PotentialFieldPlanner(
        IAPF, replace_fields(ApfParams(), yield_shares=()), MAP_AWARE, open_floor()
    )
    assert planner.compute(on_course(close)) == steering.compute(on_course(close))
    assert planner.compute(on_course(CROSSING, 1.9)).cmd_vel.omega < -0.1  # held: steering
    assert planner.compute(on_course(CROSSING, 2.1)).cmd_vel.omega == 0.0  # giving way again
    planner.compute(on_course(close, 2.5))  # fails again 0.5 s after the hold: 4 s now
    assert planner.compute(on_course(CROSSING, 6.4)).cmd_vel.omega < -0.1
    assert planner.compute(on_course(CROSSING, 6.6)).cmd_vel.omega == 0.0


@pytest.mark.parametrize("shares", [(0.5, 1.0), (1.0, 0.0), (1.5,)])
def test_yield_shares_must_fall_within_zero_to_one(shares: tuple[float, ...]) -> None:
    with pytest.raises(ValueError, match="yield_shares"):
        replace_fields(ApfParams(), yield_shares=shares)
