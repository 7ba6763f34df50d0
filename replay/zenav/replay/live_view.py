"""``zenav view``: a robot's keys as Foxglove views, live, over foxglove-sdk's WebSocket server.

A :class:`LiveView` listens to the robot's keys (:class:`~zenav.replay.recorder.KeyListener`),
turns each message into its views (:mod:`zenav.replay.views`, the same as a recording's) and logs
them on the server's channels, one per view topic, so Foxglove (app or browser) connected to it
shows the run as it happens.
"""

from __future__ import annotations

from collections.abc import Sequence

import foxglove
import zenoh

from zenav.replay.recorder import KeyListener
from zenav.replay.views import Views


class LiveView(KeyListener):
    """Serves robot ``robot``'s views at ``host``:``port`` until :meth:`close`."""

    def __init__(
        self,
        session: zenoh.Session,
        robot: str,
        *,
        host: str = "127.0.0.1",
        port: int = 8765,
        keys: Sequence[str] | None = None,
    ) -> None:
        self.views = Views(robot)
        self.messages = 0
        """How many messages have come (each logged as its views)."""
        self.server = foxglove.start_server(name="zenav", host=host, port=port)
        self._channels: dict[str, foxglove.Channel] = {}
        super().__init__(session, robot, keys)

    @property
    def port(self) -> int:
        return int(self.server.port)

    def take(self, key: str, data: bytes, arrived_ns: int) -> None:
        self.messages += 1
        for topic, view in self.views.of(key, data):
            channel = self._channels.get(topic)
            if channel is None:
                schema = type(view).get_schema()  # type: ignore[attr-defined]
                channel = foxglove.Channel(topic, message_encoding=schema.encoding, schema=schema)
                self._channels[topic] = channel
            channel.log(view.encode(), log_time=arrived_ns)  # type: ignore[attr-defined]

    def close(self) -> None:
        """Stop listening and stop the server."""
        super().close()
        self.server.stop()
