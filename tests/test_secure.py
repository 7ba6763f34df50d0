"""deploy/secure/: mutual TLS, user/password logins and the access-control list, for real.

The module makes a CA, certificates and credentials once with deploy/secure/make-certs.sh and
copies the shipped Zenoh configs beside them (their relative paths then name those files); each
test runs the secured router (and ``zenav up``) as processes on a free loopback port of its own,
multicast off. The tests that only try to connect share one secured ``zenav up``.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import threading
from collections.abc import Callable, Iterator
from contextlib import ExitStack, contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import msgspec
import pytest
import zenoh
from helpers.zenoh_net import REPO, eventually, run_zenav, zenav_process

from zenav.messages import Clock, CmdVel, Header, Twist, decode, encode
from zenav.messages.keys import RobotKeys
from zenav.services.client import Client
from zenav.services.transport import (
    Mode,
    SessionError,
    ZenohSettings,
    free_loopback_endpoint,
    open_session,
)
from zenav.sim.scenario import load_scenario

SECURE = REPO / "deploy" / "secure"
SCENARIO = REPO / "scenarios" / "generated" / "gen002_room_00_static.yaml"
SERVICES = ("global-planner", "local-apf", "map", "robot-bridge")
KEYS = RobotKeys()
ROGUE = Twist(v=0.61, omega=-1.37)
"""What a session that may not command the robot tries to command it with."""


@dataclass
class Secured:
    """The secured router's endpoint and the files a session needs to join it."""

    endpoint: str
    folder: Path

    @property
    def credentials(self) -> Path:
        return self.folder / "certs" / "credentials.txt"

    def settings(self, config: str = "client.json5") -> ZenohSettings:
        """A session's settings as the CLI's: a peer with the shipped client config."""
        return ZenohSettings(
            connect=[self.endpoint],
            config_file=str(self.folder / config),
            credentials=str(self.credentials),
        )


@pytest.fixture(scope="module")
def secure_folder(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Certificates and credentials made by the shipped script, and the shipped configs."""
    folder = tmp_path_factory.mktemp("secure")
    made = subprocess.run(
        ["sh", str(SECURE / "make-certs.sh"), str(folder / "certs")],
        capture_output=True, text=True, timeout=60,
    )  # fmt: skip
    assert made.returncode == 0, made.stderr
    for name in ("router.json5", "client.json5", "services.yaml"):
        shutil.copy(SECURE / name, folder / name)
    return folder


def _secured(folder: Path) -> Secured:
    return Secured(free_loopback_endpoint().replace("tcp/", "tls/"), folder)


@pytest.fixture
def secured(secure_folder: Path) -> Secured:
    """The module's certificates, credentials and configs, and a free endpoint of the test's own."""
    return _secured(secure_folder)


@pytest.fixture(scope="module")
def secured_up(secure_folder: Path) -> Iterator[Secured]:
    """The secured router and ``zenav up`` running, for the tests that drive no mission."""
    net = _secured(secure_folder)
    with secured_services(net):
        yield net


@contextmanager
def secured_services(net: Secured, *flags: str) -> Iterator[None]:
    """The secured router and ``zenav up`` with deploy/secure/services.yaml, all alive."""
    router = ["router", "--zenoh-config", str(net.folder / "router.json5"),
              "--credentials", str(net.credentials), "--listen", net.endpoint]  # fmt: skip
    up = ["up", "--config", str(net.folder / "services.yaml"), "--scenario", str(SCENARIO),
          "--connect", net.endpoint, *flags]  # fmt: skip
    with zenav_process(router) as r:
        assert eventually(lambda: _opens(net.settings()), 30.0), r.output()
        with zenav_process(up) as u, Client.connect(net.settings(), "robot") as client:
            alive = eventually(lambda: len(client.live_services()) == len(SERVICES), 90.0)
            assert alive, r.output() + u.output()
            yield


def _opens(settings: ZenohSettings) -> bool:
    """Whether a client session with ``settings`` opens (its router is up, and admits it)."""
    try:
        open_session(settings).close()
    except SessionError:
        return False
    return True


def test_git_ignores_every_file_the_script_makes_where_it_makes_them(secured: Secured) -> None:
    """Its default folder is deploy/secure/certs: the private keys and passwords made there
    are never committed."""
    made = sorted(p.name for p in (secured.folder / "certs").iterdir())
    assert made == ["ca.key", "ca.pem", "client.key", "client.pem", "credentials.txt",
                    "router.key", "router.pem"]  # fmt: skip
    for name in made:
        path = f"deploy/secure/certs/{name}"
        assert subprocess.run(["git", "check-ignore", "-q", path], cwd=REPO).returncode == 0, path


def test_a_secured_mission_arrives_and_a_session_not_allowed_cmd_vel_cannot_move_the_robot(
    secured: Secured, zenav_sim: Callable[[Path], dict[str, Any]]
) -> None:
    """A lockstep mission through the secured router while a logged-in session (the CLI's
    certificate and password) answers every instant with its own cmd_vel: the router drops
    each of them, so no session sees one and the run is ``zenav sim``'s, pose for pose."""
    sim = zenav_sim(SCENARIO)
    spec = load_scenario(SCENARIO)
    with secured_services(secured, "--lockstep"):
        seen: list[CmdVel] = []
        probes: list[bytes] = []
        watcher = open_session(secured.settings())
        watcher.declare_subscriber(
            KEYS.cmd_vel, lambda s: seen.append(decode(s.payload.to_bytes(), CmdVel))
        )
        watcher.declare_subscriber("zenav/robot/probe", lambda s: probes.append(b"1"))
        rogue = open_session(secured.settings())
        sent = threading.Event()

        def command(sample: zenoh.Sample) -> None:
            clock = decode(sample.payload.to_bytes(), Clock)
            rogue.put(KEYS.cmd_vel, encode(CmdVel(header=Header(stamp=clock.stamp), twist=ROGUE)))
            rogue.put("zenav/robot/probe", b"here")  # a key the list does not deny: it passes
            sent.set()

        rogue.declare_subscriber(KEYS.clock, command)
        x, y = spec.goal
        done = run_zenav("goal", str(x), str(y), "--tolerance", str(spec.goal_tolerance),
                         "--wait", "--json", "--connect", secured.endpoint,
                         "--zenoh-config", str(secured.folder / "client.json5"),
                         "--credentials", str(secured.credentials))  # fmt: skip
        rogue.close()
        watcher.close()
    result = json.loads(done.stdout)
    assert done.returncode == 0 and result["outcome"] == "reached", done.stdout + done.stderr
    assert (result["time_s"], result["path_length_m"]) == (sim["time_s"], sim["path_length_m"])
    assert sent.is_set() and probes, "the rogue session was connected and putting"
    assert seen, "local-apf's cmd_vel reached the watcher"
    assert not [c for c in seen if c.twist == ROGUE]


def _without_certificate(secured: Secured) -> tuple[Path, Path]:
    """The CLI's config but for its certificate, and the right credentials."""
    text = (secured.folder / "client.json5").read_text()
    kept = [line for line in text.splitlines() if "connect_certificate" not in line
            and "connect_private_key" not in line and "enable_mtls" not in line]  # fmt: skip
    (secured.folder / "nocert.json5").write_text("\n".join(kept))
    return secured.folder / "nocert.json5", secured.credentials


def _wrong_password(secured: Secured) -> tuple[Path, Path]:
    """The CLI's config with its certificate, and a wrong password for ``cli``."""
    wrong = secured.folder / "wrong.txt"
    wrong.write_text("cli:not-the-password\n")
    return secured.folder / "client.json5", wrong


@pytest.mark.parametrize("intruder", [_without_certificate, _wrong_password],
                         ids=["no certificate", "a wrong password"])  # fmt: skip
def test_a_session_without_a_certificate_or_its_password_cannot_connect(
    secured_up: Secured, intruder: Callable[[Secured], tuple[Path, Path]]
) -> None:
    """A client session opens only when it has both: without, the router refuses it at the TLS
    handshake or at the login, and ``zenav status`` says so in one line."""
    config, credentials = intruder(secured_up)
    good = msgspec.structs.replace(secured_up.settings(), mode=Mode.CLIENT)
    open_session(good).close()  # the CLI's own config and password connect
    bad = msgspec.structs.replace(good, config_file=str(config), credentials=str(credentials))
    with pytest.raises(SessionError):
        open_session(bad).close()
    shown = run_zenav("status", "--connect", secured_up.endpoint, "--zenoh-config",
                      str(config), "--credentials", str(credentials))  # fmt: skip
    assert shown.returncode == 1, shown.stdout + shown.stderr
    assert shown.stderr.startswith(f"zenav: {secured_up.endpoint}: cannot open a Zenoh session as")
    assert len(shown.stderr.splitlines()) == 1  # one line, no traceback


@pytest.mark.parametrize(
    ("identity", "passes"),
    [
        ("local-apf", {"cmd_vel", "status"}),
        ("cli", {"goal", "cancel", "status"}),
        ("map", {"status"}),
        ("robot-bridge", {"status"}),
    ],
)
def test_the_access_list_lets_each_identity_put_only_its_own_keys(
    secured: Secured, identity: str, passes: set[str]
) -> None:
    """Each identity, logged in with its certificate and password, puts on every key the list
    names and on one it does not; a session logged in as the CLI sees only what passed."""
    router = ZenohSettings(mode=Mode.ROUTER, listen=[secured.endpoint],
                           config_file=str(secured.folder / "router.json5"),
                           credentials=str(secured.credentials))  # fmt: skip
    keys = ("cmd_vel", "goal", "cancel", "status")
    got: set[str] = set()
    with ExitStack() as stack:
        for session in (
            open_session(router, "router"),
            watcher := open_session(secured.settings()),
            sender := open_session(secured.settings(), identity),
        ):
            stack.callback(session.close)
        for key in keys:
            watcher.declare_subscriber(f"zenav/robot/{key}", lambda _, k=key: got.add(k))  # type: ignore[misc]

        def put_all() -> bool:
            for key in keys:
                sender.put(f"zenav/robot/{key}", b"x")
            return "status" in got  # the key nobody is denied: the puts are through

        assert eventually(put_all, 10.0, poll_s=0.2)
        eventually(lambda: got == passes, 1.0)  # what passed so far has arrived
    assert got == passes
