name: gen115_room_11_dynamic
map: ../../maps/generated/room_11.yaml
start: [5.575, 8.725, 1.859]
goal: [4.175, 0.675]
robot: {radius: 0.22}
obstacles:
- radius: 0.349
  speed: 0.453
  motion: pingpong
  waypoints:
  - [2.034, 7.65]
  - [4.463, 6.292]
timeout: 110.0
seed: 115
