# Paper Table IV: the real-robot test in a 4.5 m room (Gmapping map, TurtleBot-like robot).
# Compare A* + DWA (the "traditional hybrid": traditional A*'s cells tracked by DWA, runner
# planner astar-dwa) with the hybrid.
# Start just inside the doorway, goal behind the table (maps/README.md). The narrowest gap on
# the route, table to box, is 0.8 m: 2 x (0.18 m radius + 0.1 m planning padding) = 0.56 m fits.
name: table4_room
map: ../../maps/room.yaml
start: [2.25, 0.35, 1.5708]
goal: [2.6, 3.8]
robot:
  radius: 0.18
  max_speed: 0.26
  max_yaw_rate: 1.82
  max_accel: 1.0
  max_yaw_accel: 3.0
lidar:
  beams: 360
  range_min: 0.12
  range_max: 3.5
  noise_std: 0.01
  rate_hz: 5.0
timeout: 120.0
seed: 0
