"""The built-in simulator as a robot: the world ``zenav sim`` runs, sensed and driven by messages.

One :meth:`SimRobot.sense` per simulated step gives what a robot would publish at that instant
(odometry, a scan when the lidar ticked, the ground truth), and :meth:`SimRobot.drive` applies
one cmd_vel for one step, exactly as :func:`zenav.sim.runner.run` does between two cycles. Time
is the world's integer-nanosecond clock.
"""

from __future__ import annotations

from dataclasses import dataclass

from zenav.choices import SimMode
from zenav.local.types import Twist2D
from zenav.messages import (
    Clock,
    GroundTruth,
    Header,
    LaserScan,
    Odometry,
    Pose2D,
    Step,
    Twist,
    to_nanoseconds,
)
from zenav.perception.scan import LaserScan as Scan
from zenav.sim.scenario import Scenario, ScenarioError
from zenav.sim.world import World

ODOM_FRAME = "odom"
BASE_FRAME = "base_link"
LASER_FRAME = "laser"


@dataclass(frozen=True)
class Sensing:
    """What the robot publishes at one simulated instant (``scan`` only when the lidar ticked)."""

    clock: Clock
    truth: GroundTruth
    odometry: Odometry
    scan: LaserScan | None

    @property
    def step(self) -> Step:
        """The instant as a lockstep controller takes it, beside the scan."""
        return Step(odometry=self.odometry, truth=self.truth, scan=self.clock.scan)


def scan_message(scan: Scan, seq: int) -> LaserScan:
    """A simulated scan as the wire message (ranges unchanged, float32)."""
    return LaserScan.from_ranges(
        scan.ranges,
        header=Header(stamp=to_nanoseconds(scan.stamp), frame_id=LASER_FRAME, seq=seq),
        angle_min=scan.angle_min,
        angle_increment=scan.angle_increment,
        range_min=scan.range_min,
        range_max=scan.range_max,
    )


class SimRobot:
    """A scenario's world stepped on commands; see the module docstring."""

    def __init__(self, scenario: Scenario) -> None:
        if scenario.mode is SimMode.GEOMETRIC:
            raise ScenarioError(
                str(scenario.source), "mode", "the services drive a differential-drive robot",
                "use mode: kinematic (geometric mode runs in zenav sim only)",
            )  # fmt: skip
        self.scenario = scenario
        self.world: World = scenario.world()
        self.dt = scenario.dt
        self.collisions = 0
        self._seq = 0
        self._scans = 0
        self._last_scan: int | None = None

    @property
    def time_ns(self) -> int:
        return self.world.time_ns

    def sense(self) -> Sensing:
        """The robot's messages at the current instant; call once per step (the lidar ticks on
        the first call at or after each of its periods)."""
        world, stamp, seq = self.world, self.world.time_ns, self._seq
        self._seq += 1
        odom, true, twist = world.odom_pose, world.pose, world.twist
        header = Header(stamp=stamp, frame_id=ODOM_FRAME, seq=seq)
        scan, fresh = world.scan()
        message = None
        if fresh:
            message = scan_message(scan, self._scans)
            self._scans += 1
            self._last_scan = message.header.stamp
        return Sensing(
            clock=Clock(stamp=stamp, scan=self._last_scan),
            truth=GroundTruth(
                header=Header(stamp=stamp, frame_id="map", seq=seq),
                pose=Pose2D(true.x, true.y, true.yaw),
                twist=Twist(twist.v, twist.omega),
                distance_m=world.distance_travelled,
                collisions=self.collisions,
            ),
            odometry=Odometry(
                header=header,
                child_frame_id=BASE_FRAME,
                pose=Pose2D(odom.x, odom.y, odom.yaw),
                twist=Twist(twist.v, twist.omega),
            ),
            scan=message,
        )

    def drive(self, command: Twist2D) -> int:
        """Step the world by one period under ``command``; how many contacts began."""
        hits = self.world.step(command, self.dt)
        self.collisions += len(hits)
        return len(hits)
