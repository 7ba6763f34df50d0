name: gen089_office_dynamic
map: ../../maps/office.yaml
start: [2.675, 4.275, -0.3386]
goal: [3.225, 17.925]
robot: {radius: 0.15}
obstacles:
- radius: 0.349
  speed: 0.265
  motion: pingpong
  waypoints:
  - [4.224, 14.598]
  - [1.742, 14.598]
- radius: 0.219
  speed: 0.335
  motion: pingpong
  waypoints:
  - [4.76, 7.164]
  - [1.882, 7.164]
timeout: 120.0
seed: 89
