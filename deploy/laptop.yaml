# The laptop's side: map and global-planner (and, beside them, zenav router and the CLI), each a
# client of the laptop's router (zenav up listens nowhere: its --listen is not used).
#
#   zenav router --zenoh-config deploy/zenoh/router.json5
#   zenav up --profile laptop --config deploy/laptop.yaml [--connect tcp/127.0.0.1:7447]
#
# Every key not set here takes its default (deploy/services.example.yaml); relative paths resolve
# against this folder. The map is the demo world's, as on the robot's side.
robot_name: robot
scenario: ../scenarios/demo/office_doorway.yaml
zenoh:
  config_file: zenoh/laptop.json5  # clients of the laptop's zenav router
