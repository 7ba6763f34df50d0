name: gen117_office_dynamic
map: ../../maps/office.yaml
start: [39.525, 8.225, 2.5018]
goal: [30.725, 1.375]
robot: {radius: 0.18}
obstacles:
- radius: 0.244
  speed: 0.248
  motion: pingpong
  waypoints:
  - [28.974, 12.02]
  - [33.41, 12.02]
- radius: 0.29
  speed: 0.413
  motion: pingpong
  waypoints:
  - [30.074, 12.912]
  - [32.24, 12.912]
timeout: 160.0
seed: 117
