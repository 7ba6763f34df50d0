"""``zenav bench fleet``: how many simulated robots one map service and one global planner serve
on this machine, every robot's control held at its rate (20 Hz).

Step N = 1, 2, ... up to ``max_robots``: a fresh :func:`~zenav.services.local_net.fleet_network`
of the map and global-planner services, shared (``--fleet``), and for each of N robots (``r0``,
``r1``...) its own robot-bridge (the simulator in real time, speed 1) and local-apf, every one a
``zenav run`` process over loopback. Every robot drives the scenario (default: the demo,
office_doorway) from its start to its goal and back, a new goal whenever one ends; after
``warmup_s`` of that, ``seconds`` are measured.

This process watches every robot's odometry, cmd_vel and status (``zenav/*/...``), timing each
sample as it comes. An instant of a running goal misses its deadline when its cmd_vel (stamped
with the odometry's stamp) has not come within one control period of its odometry. A bridge that
falls behind publishes fewer instants than the wall time holds: the wall time between its first
and last instant in the window less their simulated time, in periods, counts as missed instants
too. ``missed_deadline_rate`` is the missed instants over the owed ones, of all robots. Beside it:
each local-apf's own count (cycles longer than a period, from its health, over the odometry it
received in the window). The plan query latency is a robot's wait for a route: this process
asks the shared planner for the scenario's route (start to goal, and back) at :data:`PROBE_HZ`
on a namespace of its own, and times each round trip, queued behind the robots' queries; the
planner's own time per plan comes from its health (its newest
:data:`~zenav.services.node.TIMINGS` plans). The steps stop at
the first N over :data:`MAX_MISSED_RATE`; ``max_robots`` is the largest N under it (0 if even
the first misses more; ``min_robots`` above 1 skips the small fleets).
"""

from __future__ import annotations

import dataclasses
import os
import queue
import time
from collections import defaultdict
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path

import zenoh

from zenav.messages import (
    CmdVel,
    Goal,
    Header,
    Health,
    NavigationStatus,
    NavOutcome,
    Odometry,
    PlanRequest,
    PlanResult,
    PlanStatus,
    decode,
    encode,
)
from zenav.messages import Pose2D as WirePose
from zenav.messages.keys import ANY_PLAN, RobotKeys, any_robot, robot_of
from zenav.services.local_net import (
    FLEET,
    START_TIMEOUT_S,
    LocalNetwork,
    NetworkError,
    fleet_network,
)
from zenav.shipped import scenarios_folder
from zenav.sim.scenario import Scenario, load_scenario

SHARED = ("map", "global-planner")
PER_ROBOT = ("robot-bridge", "local-apf")
MAX_MISSED_RATE = 0.01
"""The share of missed deadlines under which a fleet holds its control rate."""
PROBE = "probe"
"""The namespace of this process's own plan queries."""
PROBE_HZ = 4.0
PROBE_TIMEOUT_S = 5.0
READY_TIMEOUT_S = 60.0
"""How long every local-apf may take to hold the map and odometry once alive."""
START_PER_ROBOT_S = 30.0
"""How much longer than :data:`~zenav.services.local_net.START_TIMEOUT_S` a fleet may take to
come up, per robot (its two processes load their kernels beside all the others on the cores)."""


@dataclass
class FleetStep:
    """One fleet size's measured window: instants, deadlines, goals and plans."""

    robots: int
    seconds: float
    expected: int
    """Instants every robot should have had in the window (the window over the period)."""
    published: int
    """Odometry instants the bridges published in the window."""
    counted: int
    """Instants of running goals, each owed a cmd_vel within one period."""
    late: int
    """Of those, the cmd_vel came after one period, or never."""
    skipped: int
    """Instants the bridges fell behind on and never published."""
    missed_deadline_rate: float
    """(late + skipped) / (counted + skipped)."""
    cmd_vel_p99_ms: float
    """odometry -> its cmd_vel, as seen here."""
    apf_missed: int
    """Cycles longer than a period, from the local-apfs' health, in the window."""
    apf_odometry: int
    """Odometry the local-apfs received in the window (their health)."""
    goals: int
    """Goals sent, the warm-up's included."""
    reached: int
    """Goals reached in the window."""
    plans: int
    """Plan queries the global planner answered in the window, the probe's included (its
    health)."""
    plan_p50_ms: float
    plan_p99_ms: float
    """Round trips of this process's plan queries (:data:`PROBE_HZ`) in the window: what a
    robot waits for a route, queued behind the others' at the one planner."""
    plan_handler_p99_ms: float
    """The planner's own time per plan (decode, plan, reply; its health)."""
    probe_failed: int
    """This process's plan queries that got no route."""
    load_1min: float
    """The machine's 1-minute load average as the step began."""

    @property
    def holds(self) -> bool:
        return self.missed_deadline_rate < MAX_MISSED_RATE


@dataclass
class FleetReport:
    """The steps run, and the largest fleet that held its rate: ``max_robots``, with that
    step's ``missed_deadline_rate`` and ``plan_p99_ms`` (the first step's when none held)."""

    scenario: str
    rate_hz: float
    seconds: float
    steps: list[FleetStep]
    max_robots: int
    missed_deadline_rate: float
    plan_p99_ms: float
    limit_found: bool
    """Whether a fleet missed (False: every one up to the bound held, the limit is beyond)."""
    cores: int = field(default_factory=lambda: os.cpu_count() or 1)


class _Watch:
    """Every robot's odometry, cmd_vel and status, timed as they come (``perf_counter``); the
    robots whose goal ended, for the next one."""

    def __init__(self, session: zenoh.Session) -> None:
        self.odometry: dict[str, list[tuple[float, int, bool]]] = defaultdict(list)
        """Per robot: (receipt, stamp, whether a goal was running)."""
        self.commands: dict[str, dict[int, float]] = defaultdict(dict)
        """Per robot: the first receipt of each stamp's cmd_vel."""
        self.running: dict[str, bool] = defaultdict(bool)
        self.goal_ids: dict[str, str] = {}
        self.ended: queue.SimpleQueue[tuple[str, NavigationStatus]] = queue.SimpleQueue()
        self._subscribers = [
            session.declare_subscriber(any_robot(name), handler)
            for name, handler in (
                ("odom", self._on_odom),
                ("cmd_vel", self._on_cmd_vel),
                ("status", self._on_status),
            )
        ]

    def _on_odom(self, sample: zenoh.Sample) -> None:
        now = time.perf_counter()
        robot = robot_of(str(sample.key_expr))
        stamp = decode(sample.payload.to_bytes(), Odometry).header.stamp
        self.odometry[robot].append((now, stamp, self.running[robot]))

    def _on_cmd_vel(self, sample: zenoh.Sample) -> None:
        now = time.perf_counter()
        robot = robot_of(str(sample.key_expr))
        stamp = decode(sample.payload.to_bytes(), CmdVel).header.stamp
        self.commands[robot].setdefault(stamp, now)

    def _on_status(self, sample: zenoh.Sample) -> None:
        robot = robot_of(str(sample.key_expr))
        status = decode(sample.payload.to_bytes(), NavigationStatus)
        if status.goal_id != self.goal_ids.get(robot):
            return
        self.running[robot] = not status.state.terminal
        if status.state.terminal:
            self.ended.put((robot, status))

    def close(self) -> None:
        for subscriber in self._subscribers:
            subscriber.undeclare()


class _Probe:
    """Plan queries from this process, on :data:`PROBE` robot's key: each one's round trip,
    queued behind the fleet's own at the one planner (``perf_counter`` s)."""

    def __init__(self, session: zenoh.Session, scenario: Scenario) -> None:
        self.session = session
        self.key = RobotKeys(PROBE).plan
        start = scenario.start
        self.pairs = [((start.x, start.y), scenario.goal), (scenario.goal, (start.x, start.y))]
        self.times: list[tuple[float, float]] = []  # (sent, round trip)
        self.failed = 0
        self.due = 0.0

    def ask(self) -> None:
        """Send the next query when one is due (every ``1 / PROBE_HZ`` s)."""
        now = time.perf_counter()
        if now < self.due:
            return
        self.due = now + 1.0 / PROBE_HZ
        (x, y), goal = self.pairs[len(self.times) % 2]
        request = PlanRequest(header=Header(stamp=0), request_id=len(self.times),
                              start=WirePose(x, y), goal=goal)  # fmt: skip

        def on_reply(reply: zenoh.Reply) -> None:
            ok = reply.ok is not None and decode(reply.ok.payload.to_bytes(), PlanResult).status
            if ok is not PlanStatus.OK:
                self.failed += 1
            else:
                self.times.append((now, time.perf_counter() - now))

        self.session.get(self.key, on_reply, payload=encode(request), timeout=PROBE_TIMEOUT_S)

    def round_trips(self, begin: float, end: float) -> list[float]:
        """The round trips (ms) of the queries sent in ``[begin, end)``."""
        return [1e3 * trip for sent, trip in self.times if begin <= sent < end]


class _Dispatcher:
    """Sends each robot its goals: the scenario's goal and its start, in turn."""

    def __init__(self, net: LocalNetwork, watch: _Watch, scenario: Scenario) -> None:
        self.net, self.watch, self.scenario = net, watch, scenario
        self.probe = _Probe(net.session, scenario)
        start = scenario.start
        self.targets = [scenario.goal, (start.x, start.y)]
        self.sent: dict[str, int] = defaultdict(int)
        self.reached = 0

    def send(self, robot: str) -> None:
        n = self.sent[robot]
        self.sent[robot] += 1
        goal_id = f"{robot}-{n}"
        self.watch.goal_ids[robot] = goal_id
        self.watch.running[robot] = True
        target = WirePose(*self.targets[n % 2])
        tolerance = self.scenario.goal_tolerance
        goal = Goal(header=Header(stamp=0), goal_id=goal_id, pose=target, tolerance=tolerance)
        self.net.session.put(RobotKeys(robot).goal, encode(goal))

    def drive_until(self, until: float) -> None:
        """Send the next goal of each robot whose goal ended, until ``until`` (perf_counter)."""
        while (wait := until - time.perf_counter()) > 0.0:
            self.net.check()
            self.probe.ask()
            try:
                robot, status = self.watch.ended.get(timeout=min(wait, 0.05))
            except queue.Empty:
                continue
            self.reached += status.outcome is NavOutcome.REACHED
            self.send(robot)


def _health(net: LocalNetwork, robot: str, service: str) -> Health:
    found = net.health(service, 10.0, robot=robot)
    if found is None:
        raise NetworkError(f"{robot}/{service}: no health report\n{net.output()}")
    return found


def _apf_counts(net: LocalNetwork, robots: list[str]) -> tuple[int, int]:
    """(missed deadlines, odometry received) of every local-apf, summed."""
    missed = odometry = 0
    for robot in robots:
        health = _health(net, robot, "local-apf")
        missed += health.loop.missed_deadlines
        odom = health.keys.get(RobotKeys(robot).odom)
        odometry += odom.received if odom is not None else 0
    return missed, odometry


def _plans(net: LocalNetwork) -> tuple[int, float]:
    """(plans answered, their handler p99 in ms) of the shared global planner."""
    plan = _health(net, FLEET, "global-planner").keys.get(ANY_PLAN)
    return (plan.received, plan.p99_ms) if plan is not None else (0, 0.0)


def _percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(int(q * len(ordered)), len(ordered) - 1)] if ordered else 0.0


def _tally(
    watch: _Watch, robots: list[str], begin: float, end: float, period: float
) -> tuple[int, int, int, int, list[float]]:
    """The window's (published, counted, late, skipped) instants of all robots, and each
    answered instant's odometry -> cmd_vel time (ms); see the module docstring."""
    published = counted = late = skipped = 0
    delays: list[float] = []
    for robot in robots:
        window = [(t, s, running) for t, s, running in watch.odometry[robot] if begin <= t < end]
        published += len(window)
        if len(window) > 1:  # the wall time the simulated time fell behind, in periods
            (t0, s0, _), (t1, s1, _) = window[0], window[-1]
            skipped += max(round((t1 - t0 - (s1 - s0) / 1e9) / period), 0)
        for t, stamp, running in window:
            if not running:
                continue
            counted += 1
            answered = watch.commands[robot].get(stamp)
            if answered is None or answered - t > period:
                late += 1
            if answered is not None:
                delays.append(1e3 * (answered - t))
    return published, counted, late, skipped, delays


def run_step(count: int, scenario_file: Path, seconds: float, warmup_s: float) -> FleetStep:
    """``count`` robots for ``warmup_s`` + ``seconds``; see the module docstring."""
    scenario = load_scenario(scenario_file)
    period = scenario.dt
    robots = [f"r{i}" for i in range(count)]
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else 0.0
    flags = ["--scenario", str(scenario_file.resolve())]
    start_timeout_s = START_TIMEOUT_S + START_PER_ROBOT_S * count
    with fleet_network(SHARED, robots, PER_ROBOT, flags, start_timeout_s=start_timeout_s) as net:
        for robot in robots:
            keys = RobotKeys(robot)
            net.wait_until(f"{robot}/local-apf holding the map and odometry",
                           partial(net.received, "local-apf", keys.map, keys.odom, robot=robot),
                           READY_TIMEOUT_S)  # fmt: skip
        watch = _Watch(net.session)
        try:
            dispatcher = _Dispatcher(net, watch, scenario)
            for robot in robots:
                dispatcher.send(robot)
            dispatcher.drive_until(time.perf_counter() + warmup_s)
            missed0, odometry0 = _apf_counts(net, robots)
            plans0, _ = _plans(net)
            begin = time.perf_counter()
            reached0 = dispatcher.reached
            dispatcher.drive_until(begin + seconds)
            end = time.perf_counter()
            time.sleep(2.0 * period)  # the last instants' commands
            missed1, odometry1 = _apf_counts(net, robots)
            plans1, plan_handler_p99 = _plans(net)
        finally:
            watch.close()
    expected = round((end - begin) / period)
    published, counted, late, skipped, delays = _tally(watch, robots, begin, end, period)
    trips = dispatcher.probe.round_trips(begin, end)
    missed = late + skipped
    return FleetStep(
        robots=count,
        seconds=end - begin,
        expected=expected * count,
        published=published,
        counted=counted,
        late=late,
        skipped=skipped,
        missed_deadline_rate=missed / (counted + skipped) if counted + skipped else 1.0,
        cmd_vel_p99_ms=_percentile(delays, 0.99),
        apf_missed=missed1 - missed0,
        apf_odometry=odometry1 - odometry0,
        goals=sum(dispatcher.sent.values()),
        reached=dispatcher.reached - reached0,
        plans=plans1 - plans0,
        plan_p50_ms=_percentile(trips, 0.5),
        plan_p99_ms=_percentile(trips, 0.99),
        plan_handler_p99_ms=plan_handler_p99,
        probe_failed=dispatcher.probe.failed,
        load_1min=load,
    )


def measure(
    scenario_file: Path | None = None,
    *,
    min_robots: int = 1,
    max_robots: int = 8,
    seconds: float = 15.0,
    warmup_s: float = 3.0,
    say: Callable[[str], None] | None = None,
) -> FleetReport:
    """Steps of ``min_robots``, one more, ... robots up to ``max_robots``, stopping after the
    first that misses
    :data:`MAX_MISSED_RATE` or more; raises :class:`NetworkError` if the services do not come up
    or one exits. ``say`` gets a line per step."""
    path = scenario_file or scenarios_folder() / "demo" / "office_doorway.yaml"
    scenario = load_scenario(path)
    steps: list[FleetStep] = []
    for count in range(min_robots, max_robots + 1):
        step = run_step(count, path, seconds, warmup_s)
        steps.append(step)
        if say is not None:
            missed = 100.0 * step.missed_deadline_rate
            say(f"{count} robot(s): {missed:.2f} % missed deadlines, plan p99 "
                f"{step.plan_p99_ms:.2f} ms, load average {step.load_1min:.1f}")  # fmt: skip
        if not step.holds:
            break
    held = [s for s in steps if s.holds]
    best = held[-1] if held else steps[0]
    return FleetReport(
        scenario=scenario.name,
        rate_hz=1.0 / scenario.dt,
        seconds=seconds,
        steps=steps,
        max_robots=held[-1].robots if held else 0,
        missed_deadline_rate=best.missed_deadline_rate,
        plan_p99_ms=best.plan_p99_ms,
        limit_found=not steps[-1].holds,
    )


def render(report: FleetReport) -> str:
    """The steps as a markdown table and the answer in a line."""
    r = report
    lines = [
        f"Fleet on {r.cores} cores: N robots (own robot-bridge in real time and local-apf at "
        f"{r.rate_hz:g} Hz) share one map and one global-planner; {r.scenario} to its goal and "
        f"back, {r.seconds:g} s measured per N; plan queries from the bench at {PROBE_HZ:g} Hz",
        "",
        "| robots | missed deadlines | late / skipped of instants | odom -> cmd_vel p99 / ms "
        "| local-apf cycles over a period | goals (reached) | plans | plan round trip p50 / p99 "
        "ms | plan handler p99 / ms | load average |",
        "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for s in r.steps:
        lines.append(
            f"| {s.robots} | {100.0 * s.missed_deadline_rate:.2f} % "
            f"| {s.late} / {s.skipped} of {s.counted + s.skipped} | {s.cmd_vel_p99_ms:.1f} "
            f"| {s.apf_missed} of {s.apf_odometry} | {s.goals} ({s.reached}) | {s.plans} "
            f"| {s.plan_p50_ms:.2f} / {s.plan_p99_ms:.2f} | {s.plan_handler_p99_ms:.2f} "
            f"| {s.load_1min:.1f} |"
        )
    bound = "" if r.limit_found else "; every fleet tried held, so the limit is beyond"
    lines += [
        "",
        f"max_robots {r.max_robots} (missed deadlines under {100.0 * MAX_MISSED_RATE:g} %{bound}): "
        f"missed_deadline_rate {100.0 * r.missed_deadline_rate:.2f} %, plan_p99_ms "
        f"{r.plan_p99_ms:.2f}.",
    ]
    return "\n".join(lines)


def as_builtins(report: FleetReport) -> dict[str, object]:
    """The report as JSON-ready builtins."""
    return dataclasses.asdict(report) | {"max_missed_rate": MAX_MISSED_RATE}
