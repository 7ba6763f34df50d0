# The laptop's side: map and global-planner (and, beside them, zenav router and the CLI).
#
#   zenav router --zenoh-config deploy/zenoh/router.json5
#   zenav up --profile laptop --config deploy/laptop.yaml
#
# Every key not set here takes its default (deploy/services.example.yaml); relative paths resolve
# against this folder. The map is the demo world's, as on the robot's side.
robot_name: robot
scenario: ../scenarios/demo/office_doorway.yaml
zenoh:
  config_file: zenoh/laptop.json5  # connected to the laptop's zenav router
