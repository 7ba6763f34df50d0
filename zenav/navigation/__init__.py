"""Navigation: the hybrid navigator's decisions (sub-goals, stall escapes, replanning, outcome)."""

from zenav.navigation.navigator import Navigator, NavigatorStep
from zenav.navigation.outcome import Event, Outcome
from zenav.navigation.params import NavigatorParams
from zenav.navigation.progress import ProgressMonitor, ProgressParams, ProgressStatus
from zenav.navigation.replanner import InProcessPlanner, RoutePlanner
from zenav.navigation.subgoals import SubGoal, SubGoalKind, SubGoalParams, SubGoalQueue

__all__ = [
    "Event",
    "InProcessPlanner",
    "Navigator",
    "NavigatorParams",
    "NavigatorStep",
    "Outcome",
    "ProgressMonitor",
    "ProgressParams",
    "ProgressStatus",
    "RoutePlanner",
    "SubGoal",
    "SubGoalKind",
    "SubGoalParams",
    "SubGoalQueue",
]
