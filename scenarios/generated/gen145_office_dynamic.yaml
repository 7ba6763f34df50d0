name: gen145_office_dynamic
map: ../../maps/office.yaml
start: [13.475, 23.525, -1.6141]
goal: [11.675, 3.425]
robot: {radius: 0.15}
obstacles:
- radius: 0.233
  speed: 0.256
  motion: pingpong
  waypoints:
  - [7.125, 7.732]
  - [10.599, 7.932]
- radius: 0.312
  speed: 0.487
  motion: pingpong
  waypoints:
  - [8.064, 12.837]
  - [10.737, 12.992]
- radius: 0.267
  speed: 0.422
  motion: pingpong
  waypoints:
  - [8.485, 8.734]
  - [11.628, 8.916]
timeout: 170.0
seed: 145
