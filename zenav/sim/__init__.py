"""A deterministic 2D simulator: differential-drive robot, lidar, moving obstacles, scenarios.

Pure modules on simulated time; only :func:`load_scenario` touches the file system.
"""

from zenav.sim.lidar import Lidar, LidarParams, cast_rays, chessboard_clearance
from zenav.sim.obstacles import Motion, MovingObstacle, ObstacleSnapshot, snapshot
from zenav.sim.robot import (
    SIMULATED_ROBOT,
    OdometryParams,
    RobotState,
    integrate_unicycle,
    limit_command,
    odometry_update,
    step_geometric,
    step_kinematic,
)
from zenav.sim.scenario import Scenario, ScenarioError, SimMode, load_scenario, parse_scenario
from zenav.sim.world import Collision, CollisionKind, World, disc_hits_cells

__all__ = [
    "SIMULATED_ROBOT",
    "Collision",
    "CollisionKind",
    "Lidar",
    "LidarParams",
    "Motion",
    "MovingObstacle",
    "ObstacleSnapshot",
    "OdometryParams",
    "RobotState",
    "Scenario",
    "ScenarioError",
    "SimMode",
    "World",
    "cast_rays",
    "chessboard_clearance",
    "disc_hits_cells",
    "integrate_unicycle",
    "limit_command",
    "load_scenario",
    "odometry_update",
    "parse_scenario",
    "snapshot",
    "step_geometric",
    "step_kinematic",
]
