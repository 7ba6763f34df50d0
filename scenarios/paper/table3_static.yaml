# Paper Table III: path length and time of A*, the improved APF, DWA and the hybrid on the
# static Fig. 1 grid map. Same map, start and goal as table2_static.yaml, so Table II's improved
# APF row and Table III's are one run, as in the paper (48.00 m in both tables).
name: table3_static
map: ../../maps/grid30.yaml
start: [1.5, 1.5, 0.7854]
goal: [28.5, 28.5]
robot:
  radius: 0.3
lidar:
  beams: 360
  range_max: 8.0
timeout: 300.0
seed: 0
