# Paper Fig. 10(a): a dynamic test with the paper's parameters (step 0.1, attraction and
# velocity gains 3, detection radius 3, repulsive gain 5) and its obstacle travelling
# (12, 17) -> (16, 17). On grid30 the block (15..18, 16..23) covers y = 17 for x >= 15 and the
# block (10..12, 10..21) touches x = 12, so the obstacle runs on the nearest free row, y = 15.5,
# from x = 12.5 to 16.5, back and forth. It crosses the route (18.5, 1.5) -> (18.5, 8.5) ->
# (13.5, 10.5) -> (13.5, 22.5) where that climbs the corridor x in [12, 15].
# The obstacle appears at t = 5 s. Its path is >= 14.1 m from the start, so even the geometric
# point robot (0.1 m per 0.05 s cycle, 2 m/s) is at most 10 m along by then. At 0.4 m/s it is
# slower than the robot (0.8 m/s), and it stays >= 7 m from the goal.
name: fig10a_dynamic
map: ../../maps/grid30.yaml
start: [18.5, 1.5, 1.5708]
goal: [13.5, 22.5]
robot:
  radius: 0.3
lidar:
  beams: 360
  range_max: 8.0
obstacles:
  - radius: 0.3
    waypoints: [[12.5, 15.5], [16.5, 15.5]]
    speed: 0.4
    motion: pingpong
    appear: true
    start_time: 5.0
timeout: 300.0
seed: 0
step: 0.1
planner:
  k_att: 3.0
  k_v: 3.0
  r: 3.0
  k_rep: 5.0
