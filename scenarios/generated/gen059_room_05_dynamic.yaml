name: gen059_room_05_dynamic
map: ../../maps/generated/room_05.yaml
start: [0.575, 9.225, -0.5546]
goal: [8.725, 8.125]
robot: {radius: 0.25}
obstacles:
- radius: 0.225
  speed: 0.561
  motion: pingpong
  waypoints:
  - [3.208, 5.427]
  - [4.623, 7.328]
timeout: 110.0
seed: 59
