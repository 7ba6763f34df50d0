name: gen142_room_14_standing
map: ../../maps/generated/room_14.yaml
start: [2.425, 8.675, -1.3433]
goal: [3.825, 3.475]
robot: {radius: 0.18}
obstacles:
- radius: 0.249
  waypoints:
  - [4.46, 6.985]
timeout: 90.0
seed: 142
