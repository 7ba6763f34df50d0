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
- radius: 0.241
  speed: 0.546
  motion: loop
  waypoints:
  - [7.62, 7.763]
  - [12.038, 8.018]
  - [11.988, 8.87]
  - [7.57, 8.615]
timeout: 170.0
seed: 145
