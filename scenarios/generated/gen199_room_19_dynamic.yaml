name: gen199_room_19_dynamic
map: ../../maps/generated/room_19.yaml
start: [1.175, 9.175, -2.4057]
goal: [5.725, 0.625]
robot: {radius: 0.25}
obstacles:
- radius: 0.214
  speed: 0.429
  motion: pingpong
  waypoints:
  - [4.073, 5.378]
  - [7.704, 5.981]
timeout: 110.0
seed: 199
