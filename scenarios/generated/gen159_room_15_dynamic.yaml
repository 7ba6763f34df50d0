name: gen159_room_15_dynamic
map: ../../maps/generated/room_15.yaml
start: [1.325, 3.125, -2.2302]
goal: [5.825, 6.325]
robot: {radius: 0.25}
obstacles:
- radius: 0.25
  speed: 0.348
  motion: pingpong
  waypoints:
  - [3.533, 2.074]
  - [1.994, 5.286]
timeout: 90.0
seed: 159
