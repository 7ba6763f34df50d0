"""The robot-bridge service: the robot's side of zenav, here the built-in simulator.

It publishes the robot's clock, ground truth, scan and odometry (in that order, so that a controller
triggered by odometry already holds the scan and any contact of the same instant), and drives the
robot on cmd_vel. In lockstep it also publishes each instant as one :class:`~zenav.messages.Step`
after its scan, which is all local-apf takes beside the scan. The simulated clock holds still until
a goal is active, so a goal sent at any wall time starts the same run, and in three modes it then
advances:

- real time (``speed`` 1) or scaled (``speed`` K): one step per ``dt / K`` of wall time, with the
  newest cmd_vel; one older than ``deadman_s`` of simulated time stops the robot;
- lockstep: each step is published once, and the world steps when the cmd_vel answering it
  (stamped with that step's time) arrives. The trajectory is then the one ``zenav sim`` drives,
  bit for bit, whatever the processes' speeds. It holds again when the goal ends.
"""

from __future__ import annotations

import time

from zenav.local.types import Twist2D
from zenav.messages import (
    Clock,
    CmdVel,
    GroundTruth,
    LaserScan,
    NavigationStatus,
    NavState,
    Odometry,
    Step,
)
from zenav.services.config import BridgeSection
from zenav.services.node import Node
from zenav.services.sim_robot import Sensing, SimRobot

HOLD_REPEAT_S = 0.5
"""While the clock holds, the current instant is published again this often (wall time), so
services that start late still get odometry and a scan."""


class RobotBridge:
    """The bridge between a :class:`SimRobot` and the robot's keys; see the module docstring."""

    def __init__(self, node: Node, robot: SimRobot, settings: BridgeSection) -> None:
        self.node = node
        self.robot = robot
        self.settings = settings
        keys = node.keys
        self._clock = node.publisher(keys.clock, Clock)
        self._truth = node.publisher(keys.truth, GroundTruth)
        self._scan = node.publisher(keys.scan, LaserScan)
        self._odom = node.publisher(keys.odom, Odometry)
        self._steps = node.publisher(keys.step, Step) if settings.lockstep else None
        self._command: CmdVel | None = None
        self._active = False
        self._sensing = robot.sense()
        self._published_at = -1.0
        node.subscribe(keys.cmd_vel, CmdVel, self._on_cmd_vel)
        node.subscribe(keys.status, NavigationStatus, self._on_status)
        if not settings.lockstep:
            node.every(robot.dt / settings.speed, self._tick)
        node.every(HOLD_REPEAT_S / 2, self._hold)
        self._publish(self._sensing)

    def _publish(self, sensing: Sensing) -> None:
        self._clock.put(sensing.clock)
        self._truth.put(sensing.truth)
        if sensing.scan is not None:
            self._scan.put(sensing.scan)
        if self._steps is not None:
            self._steps.put(sensing.step)
        self._odom.put(sensing.odometry)
        self._published_at = time.monotonic()

    def _on_status(self, status: NavigationStatus) -> None:
        active = status.state is NavState.ACTIVE
        if active == self._active:
            return
        self._active = active
        if active and self.settings.lockstep:
            self._publish(self._sensing)  # the goal's first step, answered by its first cmd_vel

    def _on_cmd_vel(self, command: CmdVel) -> None:
        self._command = command
        if self.settings.lockstep and self._active and command.header.stamp == self.robot.time_ns:
            self._step(command)

    def _step(self, command: CmdVel | None) -> None:
        twist = Twist2D() if command is None else Twist2D(command.twist.v, command.twist.omega)
        self.robot.drive(twist)
        self._sensing = self.robot.sense()
        self._publish(self._sensing)

    def _tick(self) -> None:
        """Real time or scaled: one step with the newest cmd_vel, none if it is stale. Until
        the first goal is active the clock holds, and the same instant goes out at the same
        rate (the robot's sensors keep coming, as a robot's would)."""
        if not self._active and self.robot.time_ns == 0:
            self._publish(self._sensing)
            return
        command = self._command
        deadman = round(self.settings.deadman_s * 1e9)
        if command is not None and self.robot.time_ns - command.header.stamp > deadman:
            command = None
        self._step(command)

    def _hold(self) -> None:
        """Publish the current instant again when nothing was published for ``HOLD_REPEAT_S``
        (the clock holds, or a lockstep answer is overdue); the controller drops a scan it has,
        and answers an odometry it has answered with the same cmd_vel."""
        if time.monotonic() - self._published_at >= HOLD_REPEAT_S:
            self._publish(self._sensing)
