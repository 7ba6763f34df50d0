name: gen101_office_dynamic
map: ../../maps/office.yaml
start: [29.275, 23.775, -1.3566]
goal: [37.425, 26.925]
robot: {radius: 0.15}
obstacles:
- radius: 0.311
  speed: 0.219
  motion: loop
  waypoints:
  - [32.301, 26.548]
  - [32.662, 29.436]
  - [31.8, 29.544]
  - [31.439, 26.656]
- radius: 0.252
  speed: 0.523
  motion: pingpong
  waypoints:
  - [34.287, 25.469]
  - [34.721, 28.944]
- radius: 0.281
  speed: 0.21
  motion: pingpong
  waypoints:
  - [30.473, 26.515]
  - [30.736, 28.625]
timeout: 110.0
seed: 101
