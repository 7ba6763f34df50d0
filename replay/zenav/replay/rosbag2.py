"""rosbag2 bags as ``ros2 bag record`` leaves them: a folder (``metadata.yaml`` and its files,
split or whole) or a lone ``.db3`` file, in sqlite3 or MCAP storage, read through rosbags.

ROS 2 Humble records sqlite3 by default, and a folder is what a user hands over, so zenav reads
both as it reads a bare MCAP bag (:mod:`zenav.replay.ros2`): the same types chosen by the same
remaps, decoded by rosbags' typestore (sqlite3 bags of Humble carry no message definitions; the
types zenav plays are the same in every distribution since).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping
from pathlib import Path
from typing import Any

import yaml
from rosbags.interfaces import ConnectionExtRosbag2
from rosbags.rosbag2 import Reader, ReaderError

from zenav.messages import MessageError
from zenav.replay.robot_side import ReplayError
from zenav.services.ros2_types import decode

ChooseTopics = Callable[[Path, Mapping[str, str | None]], list[str]]
"""Which of a bag's topics (topic -> type name) to decode."""


def is_rosbag2(path: Path) -> bool:
    """Whether ``path`` is a rosbag2 folder or a lone sqlite3 bag (a bare ``.mcap`` file is read
    by mcap-ros2-support instead)."""
    return path.is_dir() or path.suffix == ".db3"


def bag_file(path: Path) -> tuple[Path, str | None]:
    """What to read of ``path``: itself; the one file of a bag folder in MCAP storage, read as a
    bare MCAP bag (an MCAP file carries its own index and schemas, and rosbags' reader yields
    none of the messages of some, such as the talker fixture's); or the one storage file of a
    bag folder without its ``metadata.yaml`` (``ros2 bag record`` writes it last, so a recorder
    stopped hard leaves none), with a problem saying so; :class:`ReplayError` for such a folder
    of several files."""
    if not path.is_dir():
        return path, None
    if (path / "metadata.yaml").exists():
        single = _single_mcap(path)
        return (single if single is not None else path), None
    files = sorted(p for p in path.iterdir() if p.suffix in (".db3", ".mcap"))
    if len(files) != 1:
        found = ", ".join(p.name for p in files) or "no .db3 or .mcap file"
        why = f"{path}: not a rosbag2 bag that zenav can read (no metadata.yaml; {found})"
        raise ReplayError(f"{why}; give one file, or rebuild it with ros2 bag reindex")
    return files[0], f"{path}: no metadata.yaml (a recorder stopped hard?); read {files[0].name}"


def _single_mcap(folder: Path) -> Path | None:
    """The bag folder's one file, if its ``metadata.yaml`` says MCAP storage and names one that
    is there; else None (rosbags reads the folder)."""
    try:
        meta = yaml.safe_load((folder / "metadata.yaml").read_text(encoding="utf-8"))
        info = meta["rosbag2_bagfile_information"]
        files = info["relative_file_paths"]
        mcap = info["storage_identifier"] == "mcap" and not info.get("compression_mode")
    except (OSError, UnicodeDecodeError, yaml.YAMLError, KeyError, TypeError):
        return None
    if not mcap or not isinstance(files, list) or len(files) != 1:
        return None
    single = folder / str(files[0])
    return single if single.is_file() and single.suffix == ".mcap" else None


def _open(path: Path) -> Reader:
    try:
        reader = Reader(path)
        reader.open()
    except (ReaderError, OSError, ValueError, KeyError) as error:
        why = f"{path}: not a rosbag2 bag that zenav can read ({error})"
        raise ReplayError(f"{why}; give the folder ros2 bag record wrote") from None
    return reader


def rosbag2_messages(path: Path, choose: ChooseTopics) -> Iterator[tuple[str, str, int, Any]]:
    """``(type name, topic, log time ns, message)`` of the topics ``choose`` picks, in log-time
    order across the bag's files."""
    reader = _open(path)
    try:
        typed = {c.topic: c.msgtype for c in reader.connections}
        chosen = set(choose(path, typed))
        connections = [c for c in reader.connections if c.topic in chosen]
        for connection, log_time, data in reader.messages(connections=connections):
            try:
                message = decode(bytes(data), connection.msgtype)
            except MessageError as error:
                raise ReplayError(f"{path}: {connection.topic} at log time {log_time / 1e9:.3f} "
                                  f"s: {error.reason}") from None  # fmt: skip
            yield connection.msgtype, connection.topic, log_time, message
    except ReaderError as error:
        raise ReplayError(f"{path}: cannot read it through ({error})") from None
    finally:
        reader.close()


def rosbag2_channels(path: Path) -> Iterator[tuple[str, str, str, Iterator[tuple[int, bytes]]]]:
    """Each connection of the bag as ``(topic, type, serialization format, its messages as
    (log time ns, bytes))``, for ``zenav info``."""
    reader = _open(path)
    try:
        for connection in sorted(reader.connections, key=lambda c: c.topic):
            messages = ((t, bytes(d)) for _, t, d in reader.messages(connections=[connection]))
            ext = connection.ext
            encoding = ext.serialization_format if isinstance(ext, ConnectionExtRosbag2) else ""
            yield connection.topic, connection.msgtype, encoding, messages
    except ReaderError as error:
        raise ReplayError(f"{path}: cannot read it through ({error})") from None
    finally:
        reader.close()
