name: gen163_room_16_dynamic
map: ../../maps/generated/room_16.yaml
start: [5.675, 2.625, -0.8101]
goal: [8.725, 7.175]
robot: {radius: 0.18}
obstacles:
- radius: 0.2
  speed: 0.271
  motion: pingpong
  waypoints:
  - [8.065, 5.43]
  - [3.387, 5.812]
timeout: 90.0
seed: 163
