name: gen043_room_04_dynamic
map: ../../maps/generated/room_04.yaml
start: [1.125, 2.475, -1.3879]
goal: [4.025, 8.675]
robot: {radius: 0.18}
obstacles:
- radius: 0.227
  speed: 0.282
  motion: pingpong
  waypoints:
  - [4.408, 5.387]
  - [1.299, 7.955]
timeout: 90.0
seed: 43
