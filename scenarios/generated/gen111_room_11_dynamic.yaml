name: gen111_room_11_dynamic
map: ../../maps/generated/room_11.yaml
start: [9.375, 5.025, -1.2708]
goal: [4.275, 9.625]
robot: {radius: 0.15}
obstacles:
- radius: 0.235
  speed: 0.588
  motion: pingpong
  waypoints:
  - [4.867, 6.084]
  - [2.05, 6.807]
timeout: 110.0
seed: 111
