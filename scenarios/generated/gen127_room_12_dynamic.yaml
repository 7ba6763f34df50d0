name: gen127_room_12_dynamic
map: ../../maps/generated/room_12.yaml
start: [7.425, 7.325, 0.9636]
goal: [1.375, 5.125]
robot: {radius: 0.15}
obstacles:
- radius: 0.331
  speed: 0.592
  motion: pingpong
  waypoints:
  - [2.068, 6.812]
  - [3.945, 4.668]
timeout: 90.0
seed: 127
