name: gen147_room_14_dynamic
map: ../../maps/generated/room_14.yaml
start: [0.975, 8.725, -1.889]
goal: [8.825, 0.575]
robot: {radius: 0.25}
obstacles:
- radius: 0.28
  speed: 0.298
  motion: pingpong
  waypoints:
  - [4.847, 5.46]
  - [7.121, 6.318]
timeout: 120.0
seed: 147
