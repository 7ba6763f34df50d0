name: gen149_office_dynamic
map: ../../maps/office.yaml
start: [32.975, 12.575, 1.0552]
goal: [19.525, 28.075]
robot: {radius: 0.22}
obstacles:
- radius: 0.311
  speed: 0.254
  motion: pingpong
  waypoints:
  - [24.984, 19.915]
  - [22.013, 17.455]
timeout: 160.0
seed: 149
