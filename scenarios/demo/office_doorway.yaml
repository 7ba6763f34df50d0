# zenav demo: out of a lower-left office, through its doorway into the main corridor, and along
# it past a person walking back and forth across the robot's way.
name: office_doorway
map: ../../maps/office.yaml
start: [3.0, 1.2, 1.5708]
goal: [16.0, 15.0]
robot: {radius: 0.22}
obstacles:
  - radius: 0.25
    speed: 0.5
    motion: pingpong
    waypoints: [[9.0, 14.0], [9.0, 16.2]]
timeout: 120.0
seed: 0
