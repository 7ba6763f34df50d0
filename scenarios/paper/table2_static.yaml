# Paper Table II, first row: traditional APF against the improved APF on the Fig. 1 grid map.
# grid30 is zenav's stand-in for Fig. 1 (1 m cells); start and goal are its documented pair
# (maps/README.md), a route whose A* path turns several times. The file is mode-agnostic: run it
# in geometric mode (fixed 0.1 m step per cycle) to count the paper's cycles.
name: table2_static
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
