# The robot's side: local-apf and robot-bridge, so that a dropped link to the laptop never leaves
# the robot without its controller and its deadman.
#
#   zenav up --profile robot --config deploy/robot.yaml [--connect tcp/LAPTOP:7447]
#
# Every key not set here takes its default (deploy/services.example.yaml); relative paths resolve
# against this folder. The simulator stands in for the robot, on the demo's world: a real robot
# names its map (map.file) and its bridge's backend instead.
robot_name: robot
scenario: ../scenarios/demo/office_doorway.yaml
zenoh:
  config_file: zenoh/robot.json5   # the link to the laptop's router, loopback for the rest
