"""``zenav bench latency``: scan -> cmd_vel across processes over loopback, against in-process.

What a robot waits for between a lidar sweep and the command that answers it, with the local
planner off-board. The local-apf service (and the map and global-planner services it needs) run
as separate ``zenav run`` processes on a private loopback endpoint (:mod:`local_net`); this
process plays the robot. At ``rate`` Hz it takes the simulator's lidar scan (``beams`` beams, one
per instant) and odometry of a scenario (default: the committed demo, office_doorway), puts the
LaserScan, then the Odometry of the same instant, and times from the scan's put to the receipt of
the cmd_vel stamped with that instant: ``time.perf_counter`` in this one process, so no clock
sync is involved. The robot is driven closed loop by those commands (each instant's, or the
newest if it is late), between the scenario's goal and its start, a new goal whenever one ends.

The control step apart from the transport comes from the service's own health: the handler time
on its odometry key (the cycle: perceive the scan, step the navigator, put cmd_vel, status and
tracks) and on its scan key (keep the scan), so the transport's median is end to end's less the
step's and the scan handler's: Zenoh both ways, the thread hops and decoding. Each message
crosses Python threads (Zenoh's callback thread takes the GIL to queue its bytes, the service's
thread wakes to handle them, each put releases and retakes the GIL), and on a loaded machine
each hop may wait for the scheduler. The service's window is its latest
:data:`~zenav.services.node.TIMINGS` (1000) cycles: only a run of at least that many measured
frames (50 s at 20 Hz, the default) keeps the start's first calls out of its p99.
The baseline, measured in the same run once the services have stopped: the very frames sent,
through an in-process
:class:`~zenav.navigation.local_stack.LocalStack` (``perceive`` + ``cycle``, as ``zenav sim``
times its step), with routes planned in-process, twice: back to back, as ``zenav sim`` runs, and
paced at ``rate`` (sleeping out each period, as the service waits for its next frame). A step
that follows a sleep finds the processor's caches cold, so the paced baseline is the one the
service's step compares with. Last, :func:`host_probe` times a fixed numpy workload back to back
and paced the same way: the machine's own penalty on code run after an idle period, which on a
shared virtual machine dwarfs zenav's.
"""

from __future__ import annotations

import dataclasses
import math
import os
import queue
import time
from dataclasses import dataclass
from pathlib import Path

import msgspec
import numpy as np
import zenoh

from zenav.local.types import Pose2D, Twist2D
from zenav.messages import (
    CmdVel,
    Goal,
    Header,
    LaserScan,
    NavigationStatus,
    Odometry,
    decode,
    encode,
    to_seconds,
)
from zenav.messages import Pose2D as WirePose
from zenav.services.local_net import LocalNetwork, NetworkError, local_network
from zenav.services.node import TIMINGS
from zenav.services.sim_robot import SimRobot
from zenav.shipped import scenarios_folder
from zenav.sim.runner import hybrid_stack
from zenav.sim.scenario import Scenario, load_scenario

SERVICES = ("map", "global-planner", "local-apf")
WARMUP_S = 1.0
"""Seconds of frames sent after the first cmd_vel and before the measured ones (the first
route comes, the compiled kernels are loaded)."""
PRIME_S = 0.5
"""Seconds of frames sent before the goal, for the service to load its perception kernels."""
ANSWER_TIMEOUT_S = 60.0
"""How long the first cmd_vel may take (the goal's start, numba's first calls)."""
TARGET_P99_MS = 2.0
"""The floor the services' end-to-end p99 should stay under (the aim is 0.5 ms)."""


@dataclass(frozen=True)
class Frame:
    """One instant the robot sent: its scan and odometry, when the scan went out
    (``perf_counter`` s), and whether it is measured (not warm-up)."""

    scan: LaserScan
    odom: Odometry
    sent: float
    measured: bool


@dataclass
class LatencyReport:
    """Times in ms; ``ratio_*`` = services end to end / in-process step."""

    scenario: str
    beams: int
    rate_hz: float
    seconds: float
    frames: int
    answered: int
    late: int
    goals: int
    p50_ms: float
    p99_ms: float
    step_p50_ms: float
    step_p99_ms: float
    scan_handler_p50_ms: float
    transport_p50_ms: float
    transport_share: float
    inprocess_p50_ms: float
    inprocess_p99_ms: float
    paced_p50_ms: float
    """The in-process step with a sleep of the rest of each period before it (as the service)."""
    paced_p99_ms: float
    ratio_p50: float
    ratio_p99: float
    step_ratio_paced: float
    """The service's step median / the paced in-process one: the services' own share of it."""
    step_window: int
    """Cycles the service's step percentiles cover: its latest ones, at most ``TIMINGS``."""
    step_measured_only: bool
    """Whether that window holds measured cycles only (no warm-up)."""
    load_1min: float = 0.0
    """The machine's 1-minute load average as the services started (the times are only as
    steady as the machine was)."""
    probe_us: float = 0.0
    """The host probe (:func:`host_probe`): a fixed small workload back to back, median (us)..."""
    probe_paced_us: float = 0.0
    """...and at the start of each period, as the service's step runs."""
    motion: str = "closed loop: the simulated robot follows the cmd_vel it gets"


def percentile(values: list[float], q: float) -> float:
    """The ``q``-th percentile of ``values`` (0 when empty)."""
    return float(np.percentile(values, q)) if values else 0.0


def host_probe(period_s: float, runs: int = 100) -> tuple[float, float]:
    """Medians (us) of one fixed workload, a 720-beam scan's worth of numpy (sin, cos, a sum),
    run back to back and after sleeping out ``period_s``: how much slower the machine runs code
    whose caches have gone cold since its last run, zenav's or any."""
    angles = np.linspace(-math.pi, math.pi, 720)

    def once() -> float:
        tick = time.perf_counter()
        float((np.cos(angles) + np.sin(angles)).sum())
        return 1e6 * (time.perf_counter() - tick)

    warm = [once() for _ in range(runs)]
    paced = []
    for _ in range(runs):
        time.sleep(period_s)
        paced.append(once())
    return percentile(warm, 50), percentile(paced, 50)


def bench_scenario(path: Path, beams: int, rate_hz: float) -> Scenario:
    """The scenario at ``path`` with ``beams`` lidar beams, a scan and a step every
    ``1 / rate_hz`` s."""
    scenario = load_scenario(path)
    lidar = dataclasses.replace(scenario.lidar, beams=beams, rate_hz=rate_hz)
    return dataclasses.replace(scenario, lidar=lidar, dt=1.0 / rate_hz)


class _Robot:
    """This process as the robot: publishes frames, collects cmd_vel and the goal's status."""

    def __init__(self, net: LocalNetwork, scenario: Scenario) -> None:
        self.net = net
        self.sim = SimRobot(scenario)
        self.scenario = scenario
        keys = net.keys
        self.received: dict[int, float] = {}  # cmd_vel stamp -> perf_counter at receipt
        self.commands: queue.SimpleQueue[CmdVel] = queue.SimpleQueue()
        self.statuses: queue.SimpleQueue[NavigationStatus] = queue.SimpleQueue()
        session = net.session
        self._scan = session.declare_publisher(keys.scan, congestion_control=BLOCK)
        self._odom = session.declare_publisher(keys.odom, congestion_control=BLOCK)
        self._subscribers = [
            session.declare_subscriber(keys.cmd_vel, self._on_cmd_vel),
            session.declare_subscriber(
                keys.status,
                lambda s: self.statuses.put(decode(s.payload.to_bytes(), NavigationStatus)),
            ),
        ]
        start = scenario.start
        self.targets = [scenario.goal, (start.x, start.y)]
        self.goal_id = ""
        self.goals: list[tuple[int, tuple[float, float]]] = []  # (frame index, goal) sent
        self.frames: list[Frame] = []
        self.command = Twist2D()

    def _on_cmd_vel(self, sample: zenoh.Sample) -> None:
        now = time.perf_counter()  # first: the receipt, before any decoding
        command = decode(sample.payload.to_bytes(), CmdVel)
        self.received.setdefault(command.header.stamp, now)
        self.commands.put(command)

    def send_goal(self) -> None:
        target = self.targets[len(self.goals) % 2]
        self.goal_id = f"latency-{len(self.goals)}"
        goal = Goal(
            header=Header(stamp=self.sim.time_ns),
            goal_id=self.goal_id,
            pose=WirePose(*target),
            tolerance=self.scenario.goal_tolerance,
        )
        self.goals.append((len(self.frames), target))
        self.net.session.put(self.net.keys.goal, encode(goal))

    def step(self, measured: bool, until: float) -> None:
        """Send one instant, wait (until ``until``, perf_counter) for its cmd_vel, drive."""
        sensing = self.sim.sense()
        odom = sensing.odometry
        stamp = odom.header.stamp
        assert sensing.scan is not None  # the lidar ticks every step
        scan = msgspec.structs.replace(
            sensing.scan, header=msgspec.structs.replace(sensing.scan.header, stamp=stamp)
        )
        scan_bytes, odom_bytes = encode(scan), encode(odom)
        sent = time.perf_counter()
        self._scan.put(scan_bytes)
        self._odom.put(odom_bytes)
        self.frames.append(Frame(scan, odom, sent, measured))
        while True:
            try:
                command = self.commands.get(timeout=max(until - time.perf_counter(), 0.0))
            except queue.Empty:
                break
            self.command = Twist2D(command.twist.v, command.twist.omega)
            if command.header.stamp >= stamp:
                break
        while not self.statuses.empty():
            status = self.statuses.get()
            if status.goal_id == self.goal_id and status.state.terminal:
                self.send_goal()  # the next leg; the controller starts it on the next odometry
        self.sim.drive(self.command)

    def close(self) -> None:
        for subscriber in self._subscribers:
            subscriber.undeclare()
        self._scan.undeclare()
        self._odom.undeclare()


BLOCK = zenoh.CongestionControl.BLOCK


def drive(net: LocalNetwork, scenario: Scenario, seconds: float, warmup_s: float) -> _Robot:
    """Play the robot at the scenario's rate until the first cmd_vel, then ``warmup_s`` and
    ``seconds`` more (the measured frames); the robot."""
    robot = _Robot(net, scenario)
    try:
        net.wait_until(
            "local-apf holding the map", lambda: net.received("local-apf", net.keys.map), 30.0
        )
        period = scenario.dt
        for _ in range(round(PRIME_S / period)):  # no goal yet: perception only
            robot.step(False, time.perf_counter() + period)
        # A health query waits in the service's queue behind every frame sent: once it is
        # answered, the frames have been handled and the compiled kernels are loaded.
        if net.health("local-apf", ANSWER_TIMEOUT_S) is None:
            raise NetworkError(f"local-apf: no answer in {ANSWER_TIMEOUT_S:g} s\n{net.output()}")
        robot.send_goal()
        began = time.perf_counter()
        warm, wanted = round(warmup_s / period), round(seconds / period)
        first: int | None = None  # the frame of the first cmd_vel: the goal runs, warm-up begins
        i = 0
        while True:
            due = began + (i + 1) * period
            if first is None:
                if robot.received:
                    first = i
                elif i * period > ANSWER_TIMEOUT_S:
                    raise NetworkError(
                        f"local-apf: no cmd_vel within {ANSWER_TIMEOUT_S:g} s\n{net.output()}"
                    )
            done = i - first if first is not None else -1
            if done >= warm + wanted:
                break
            robot.step(done >= warm, due)
            pause = due - time.perf_counter()
            if pause > 0.0:
                time.sleep(pause)
            i += 1
        time.sleep(0.2)  # the last answers
    finally:
        robot.close()
    return robot


def in_process_steps(scenario: Scenario, robot: _Robot, *, paced: bool = False) -> list[float]:
    """The measured frames' step times (ms) through an in-process LocalStack: the same scans and
    odometry, the same goals from the same frames; a goal that ends here is started again.
    ``paced``: each measured step at the start of its own period, the rest of it slept."""
    stack = hybrid_stack(scenario)
    due = time.perf_counter()
    goals = dict(robot.goals)
    goal: tuple[float, float] | None = None
    running = False
    steps = []
    for i, frame in enumerate(robot.frames):
        odom = frame.odom
        pose = Pose2D(odom.pose.x, odom.pose.y, odom.pose.yaw)
        stamp = to_seconds(odom.header.stamp)
        goal = goals.get(i, goal)
        if goal is not None and (i in goals or not running):
            running = stack.start(stamp, pose, goal, scenario.goal_tolerance) is None
        if paced and frame.measured:
            due += scenario.dt
            time.sleep(max(due - time.perf_counter(), 0.0))
        tick = time.perf_counter()
        stack.perceive(frame.scan.to_scan(), pose)
        if running:
            decision = stack.cycle(stamp, pose, Twist2D(odom.twist.v, odom.twist.omega))
            running = decision.outcome is None
        if frame.measured:
            steps.append(1e3 * (time.perf_counter() - tick))
    return steps


def measure(
    scenario_file: Path | None = None,
    *,
    beams: int = 720,
    rate_hz: float = 20.0,
    seconds: float = 50.0,
    warmup_s: float = WARMUP_S,
) -> LatencyReport:
    """Run the benchmark (see the module docstring); raises :class:`NetworkError` if the
    services do not come up or one exits."""
    path = scenario_file or scenarios_folder() / "demo" / "office_doorway.yaml"
    scenario = bench_scenario(path, beams, rate_hz)
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else 0.0
    with local_network(SERVICES, ["--scenario", str(path.resolve())]) as net:
        robot = drive(net, scenario, seconds, warmup_s)
        health = net.health("local-apf")
    if health is None:
        raise NetworkError("local-apf: no health report after the run")
    odom_key, scan_key = net.keys.odom, net.keys.scan
    step, scan_handler = health.keys.get(odom_key), health.keys.get(scan_key)
    if step is None or scan_handler is None:
        raise NetworkError(f"local-apf: its health names no {odom_key} or {scan_key}")
    measured = [f for f in robot.frames if f.measured]
    latencies = [
        1e3 * (robot.received[f.odom.header.stamp] - f.sent)
        for f in measured
        if f.odom.header.stamp in robot.received
    ]
    late = sum(1 for f in measured if f.odom.header.stamp not in robot.received)
    local = in_process_steps(scenario, robot)
    paced = in_process_steps(scenario, robot, paced=True)
    probe, probe_paced = host_probe(scenario.dt)
    p50, p99 = percentile(latencies, 50), percentile(latencies, 99)
    local50, local99 = percentile(local, 50), percentile(local, 99)
    paced50 = percentile(paced, 50)
    transport = max(p50 - step.p50_ms - scan_handler.p50_ms, 0.0)
    return LatencyReport(
        scenario=scenario.name,
        beams=beams,
        rate_hz=rate_hz,
        seconds=seconds,
        frames=len(measured),
        answered=len(latencies),
        late=late,
        goals=len(robot.goals),
        p50_ms=p50,
        p99_ms=p99,
        step_p50_ms=step.p50_ms,
        step_p99_ms=step.p99_ms,
        scan_handler_p50_ms=scan_handler.p50_ms,
        transport_p50_ms=transport,
        transport_share=transport / p50 if p50 > 0.0 else 0.0,
        inprocess_p50_ms=local50,
        inprocess_p99_ms=local99,
        paced_p50_ms=paced50,
        paced_p99_ms=percentile(paced, 99),
        ratio_p50=p50 / local50 if local50 > 0.0 else 0.0,
        ratio_p99=p99 / local99 if local99 > 0.0 else 0.0,
        step_ratio_paced=step.p50_ms / paced50 if paced50 > 0.0 else 0.0,
        step_window=min(step.received, TIMINGS),
        step_measured_only=len(measured) >= TIMINGS,
        load_1min=load,
        probe_us=probe,
        probe_paced_us=probe_paced,
    )


def render(report: LatencyReport) -> str:
    """The report as a small markdown table and a line on the target."""
    r = report
    window = "" if r.step_measured_only else f", latest {r.step_window} incl. warm-up"
    rows = [
        f"scan -> cmd_vel over loopback: {r.scenario}, {r.beams} beams at {r.rate_hz:g} Hz, "
        f"{r.seconds:g} s measured ({r.frames} frames, {r.answered} answered, {r.late} "
        f"unanswered, {r.goals} goals, load average {r.load_1min:.1f}); {r.motion}",
        "",
        "| | p50 / ms | p99 / ms |",
        "|---|---:|---:|",
        f"| services, end to end | {r.p50_ms:.3f} | {r.p99_ms:.3f} |",
        f"| services, control step (odom handler{window}) | {r.step_p50_ms:.3f} "
        f"| {r.step_p99_ms:.3f} |",
        f"| services, transport (end to end - step - scan handler) | {r.transport_p50_ms:.3f} | |",
        f"| in-process LocalStack, same frames | {r.inprocess_p50_ms:.3f} "
        f"| {r.inprocess_p99_ms:.3f} |",
        f"| in-process LocalStack, same frames, paced at {r.rate_hz:g} Hz | {r.paced_p50_ms:.3f} "
        f"| {r.paced_p99_ms:.3f} |",
        f"| services end to end / in-process | {r.ratio_p50:.2f} | {r.ratio_p99:.2f} |",
        "",
        f"The host: a fixed 720-beam numpy workload takes {r.probe_us:.1f} us back to back and "
        f"{r.probe_paced_us:.1f} us after a {1e3 / r.rate_hz:g} ms sleep "
        f"({r.probe_paced_us / r.probe_us if r.probe_us > 0.0 else 0.0:.1f}x), the slowdown every "
        "paced step meets here. "
        f"The service's step / the paced in-process step (medians): {r.step_ratio_paced:.2f}. "
        f"Transport share of the median: {100.0 * r.transport_share:.0f} %. "
        f"Target p99 <= {TARGET_P99_MS:g} ms end to end: "
        + ("met." if r.p99_ms <= TARGET_P99_MS else "not met."),
    ]
    return "\n".join(rows)


def as_builtins(report: LatencyReport) -> dict[str, object]:
    """The report as JSON-ready builtins."""
    return dataclasses.asdict(report) | {"target_p99_ms": TARGET_P99_MS}
