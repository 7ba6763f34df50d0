name: gen102_room_10_standing
map: ../../maps/generated/room_10.yaml
start: [3.375, 1.825, 2.0455]
goal: [8.675, 3.275]
robot: {radius: 0.18}
obstacles:
- radius: 0.231
  waypoints:
  - [5.833, 4.393]
timeout: 90.0
seed: 102
