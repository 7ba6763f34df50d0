name: gen175_room_17_dynamic
map: ../../maps/generated/room_17.yaml
start: [3.375, 3.225, -2.4099]
goal: [9.275, 8.425]
robot: {radius: 0.25}
obstacles:
- radius: 0.257
  speed: 0.241
  motion: pingpong
  waypoints:
  - [9.006, 1.467]
  - [7.138, 3.762]
timeout: 110.0
seed: 175
