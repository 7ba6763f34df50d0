"""The robot's side of navigation, a scan and a control cycle at a time: scan frames, tracking and
the navigator, composed once for ``zenav sim`` and the local-apf service alike.

Each scan becomes one :class:`~zenav.perception.scan_frame.ScanFrame`, from the odometry pose it
was taken at: the tracker clusters its unexplained returns, the tracks are attached to it, and
the navigator takes it at the next control cycle of a run (:meth:`LocalStack.cycle`), then every
cycle until the next scan uses it. Time comes from the stamps it is given.
"""

from __future__ import annotations

from zenav.costmap import Costmap
from zenav.local.types import Pose2D, Twist2D
from zenav.navigation.navigator import Navigator, NavigatorStep
from zenav.navigation.outcome import Outcome
from zenav.navigation.subgoals import Point
from zenav.perception.scan import LaserScan
from zenav.perception.scan_frame import FrameParams, MapMatch, ScanFrame
from zenav.perception.tracking import ObstacleTracker


class LocalStack:
    """Perception and the navigator of one robot on the static ``costmap`` (whose obstacle cells
    explain the scan's returns, :class:`MapMatch`)."""

    def __init__(
        self,
        navigator: Navigator,
        costmap: Costmap,
        tracker: ObstacleTracker | None = None,
        params: FrameParams | None = None,
    ) -> None:
        self.navigator = navigator
        self.tracker = tracker or ObstacleTracker()
        self.params = params or FrameParams()
        self.match = MapMatch.from_costmap(costmap, self.params.map_match)
        self.frame: ScanFrame | None = None
        """The latest scan's frame, its tracks attached (None before the first scan)."""
        self._unseen = False  # the navigator has not taken the latest frame yet

    def perceive(self, scan: LaserScan, pose: Pose2D) -> ScanFrame:
        """Take a scan taken at ``pose`` (the odometry at its stamp): its frame, tracked."""
        frame = ScanFrame.build(scan, pose, self.match)
        tracks = self.tracker.update(frame)
        self.frame = frame.with_tracks(tracks, self.params.track_margin)
        self._unseen = True
        return self.frame

    def start(
        self, stamp: float, pose: Pose2D, goal: Point, tolerance: float | None = None
    ) -> Outcome | None:
        """Start a run to ``goal`` from ``pose`` (see :meth:`Navigator.start`); its first cycle
        takes the latest frame."""
        self._unseen = self.frame is not None
        return self.navigator.start(stamp, pose, goal, tolerance)

    def cycle(self, stamp: float, pose: Pose2D, twist: Twist2D) -> NavigatorStep:
        """One control cycle of the run at ``pose``, moving at ``twist``."""
        if self._unseen and self.frame is not None:
            self.navigator.observe(self.frame)
            self._unseen = False
        return self.navigator.step(stamp, pose, twist)
