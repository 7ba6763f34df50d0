# The secured setup: every service a client of the secured router (router.json5), through mutual
# TLS, logged in as itself; the router's access-control list lets only local-apf put cmd_vel and
# only the CLI put goals.
#
#   deploy/secure/make-certs.sh
#   zenav router --zenoh-config deploy/secure/router.json5 --credentials deploy/secure/certs/credentials.txt
#   zenav up --config deploy/secure/services.yaml
#
# Relative paths resolve against this folder; every key not set takes its default.
robot_name: robot
scenario: ../../scenarios/demo/office_doorway.yaml
zenoh:
  config_file: client.json5          # a client of the router (no service listens), over TLS
  credentials: certs/credentials.txt # made by make-certs.sh, never committed
