name: gen003_room_00_dynamic
map: ../../maps/generated/room_00.yaml
start: [0.625, 7.375, -2.6029]
goal: [5.175, 9.525]
robot: {radius: 0.18}
obstacles:
- radius: 0.244
  speed: 0.447
  motion: pingpong
  waypoints:
  - [4.796, 7.031]
  - [2.679, 9.56]
- radius: 0.345
  speed: 0.269
  motion: pingpong
  waypoints:
  - [4.669, 7.725]
  - [3.372, 9.274]
timeout: 90.0
seed: 3
