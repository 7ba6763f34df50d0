name: gen087_room_08_dynamic
map: ../../maps/generated/room_08.yaml
start: [6.775, 2.475, -1.6225]
goal: [8.125, 8.675]
robot: {radius: 0.25}
obstacles:
- radius: 0.29
  speed: 0.286
  motion: pingpong
  waypoints:
  - [9.039, 5.099]
  - [6.017, 5.856]
timeout: 90.0
seed: 87
