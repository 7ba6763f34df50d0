# Paper Fig. 7 / Table II, second row: the "complex obstacle" test, where traditional APF fails
# because the goal sits near obstacles. The goal is 1.2 m north of the block (23..28, 24..26) and
# about 2.5 m from the blocks (17..22, 28..30) and (20..22, 16..27), all inside the 3 m influence
# radius: Khatib's repulsion balances the attraction short of the goal, while the Ge-Cui
# goal-distance repulsion (Eq. 13-16) vanishes at the goal and lets the robot reach it.
# The approach from the open north-east corner of grid30 has a clear line of sight, so the
# goal's neighbourhood is the only difficulty.
name: complex_obstacle
map: ../../maps/grid30.yaml
start: [28.5, 29.0, -2.7187]
goal: [24.5, 27.2]
robot:
  radius: 0.3
lidar:
  beams: 360
  range_max: 8.0
timeout: 120.0
seed: 0
