# Paper Fig. 10(b): a dynamic test with the paper's parameters (step 0.1, attraction and
# velocity gains 3, detection radius 3, repulsive gain 5) and its obstacle moving back and forth
# between ordinates 3 and 17. The paper gives no abscissa; x = 24.5 is the grid30 column that is
# free from y = 3 to 17 and crosses the route (28.5, 17.5) -> (22.5, 15.5) -> (14.5, 15.5) ->
# (13.5, 22.5), at y = 16.2. The obstacle starts at the top, moving down at 0.4 m/s (robot max
# 0.8 m/s), so it meets the robot early. It stays >= 4.0 m from the start and the goal.
name: fig10b_dynamic
map: ../../maps/grid30.yaml
start: [28.5, 17.5, 3.1416]
goal: [13.5, 22.5]
robot:
  radius: 0.3
lidar:
  beams: 360
  range_max: 8.0
obstacles:
  - radius: 0.3
    waypoints: [[24.5, 17.0], [24.5, 3.0]]
    speed: 0.4
    motion: pingpong
timeout: 300.0
seed: 0
step: 0.1
planner:
  k_att: 3.0
  k_v: 3.0
  r: 3.0
  k_rep: 5.0
