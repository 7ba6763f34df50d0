name: gen103_room_10_dynamic
map: ../../maps/generated/room_10.yaml
start: [9.325, 4.975, 3.1065]
goal: [2.225, 2.225]
robot: {radius: 0.18}
obstacles:
- radius: 0.298
  speed: 0.541
  motion: pingpong
  waypoints:
  - [7.17, 5.776]
  - [7.783, 2.222]
timeout: 100.0
seed: 103
