name: gen027_room_02_dynamic
map: ../../maps/generated/room_02.yaml
start: [2.725, 0.475, 0.7977]
goal: [9.225, 4.125]
robot: {radius: 0.22}
obstacles:
- radius: 0.292
  speed: 0.46
  motion: pingpong
  waypoints:
  - [6.354, 3.144]
  - [4.846, 7.387]
timeout: 110.0
seed: 27
