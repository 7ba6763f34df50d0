name: gen083_room_08_dynamic
map: ../../maps/generated/room_08.yaml
start: [6.825, 5.025, -0.3496]
goal: [1.375, 1.325]
robot: {radius: 0.22}
obstacles:
- radius: 0.247
  speed: 0.564
  motion: pingpong
  waypoints:
  - [1.844, 2.686]
  - [3.914, 0.524]
timeout: 90.0
seed: 83
