name: gen073_office_dynamic
map: ../../maps/office.yaml
start: [32.275, 25.525, 1.2805]
goal: [15.275, 17.275]
robot: {radius: 0.15}
obstacles:
- radius: 0.279
  speed: 0.223
  motion: pingpong
  waypoints:
  - [27.684, 28.691]
  - [27.808, 26.395]
- radius: 0.227
  speed: 0.549
  motion: pingpong
  waypoints:
  - [22.005, 29.699]
  - [22.177, 26.507]
timeout: 160.0
seed: 73
