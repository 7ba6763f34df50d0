# zenav services config: one YAML document, one section per service. Every section and key is
# optional; the values below are the defaults (a key set to null takes its default as described).
# Unknown keys and bad values are errors naming this file, the field and the fix.
#
#   zenav up --config deploy/services.example.yaml --scenario scenarios/demo/office_doorway.yaml
#   zenav run local-apf --config deploy/services.example.yaml --scenario ...
#
# Relative paths in this file resolve against this file's folder, not the working directory.
# Command-line options (--scenario, --robot, --speed, --lockstep, --connect, --listen) override
# the matching keys. See docs/services.md.

# The robot's namespace on the Zenoh network: every key is zenav/<robot_name>/...
robot_name: robot

# A scenario file for a simulated setup: its map, robot, planner parameters and world. Null here;
# --scenario on the command line sets it.
scenario: null

# True: this map and global-planner serve every robot on the network (zenav/*/map, zenav/*/plan),
# their health under robot_name; a robot's own services ignore it. --fleet sets it.
fleet: false

# How each service's Zenoh session is opened (zenav.services.transport.ZenohSettings).
zenoh:
  mode: null            # peer | client (through a router only) | router; null: the
                        # config_file's, else peer
  connect: null         # endpoints to connect to; null: [tcp/127.0.0.1:7448], where zenav up listens
  listen: null          # endpoints to listen on; null: [tcp/127.0.0.1:0] (loopback, an OS-picked port)
  multicast: false      # multicast scouting; off, peers find each other through connect and gossip
  shared_memory: false  # Zenoh's shared-memory transport; off
  config_file: null     # a Zenoh json5 config to start from (deploy/zenoh/, deploy/secure/):
                        # TLS, authentication, access control; null connect and listen take
                        # its endpoints, mode, multicast and shared_memory apply on top
  credentials: null     # a user:password file (deploy/secure/make-certs.sh writes one): each
                        # session logs in as its own name (the service's, cli, router)
# ZENAV_CONNECT and ZENAV_LISTEN (comma-separated endpoints) override connect and listen;
# --zenoh-config and --credentials (ZENAV_ZENOH_CONFIG, ZENAV_CREDENTIALS) config_file and credentials.

# The map service.
map:
  file: null            # a map_server YAML; null: the scenario's map

# The robot's footprint and limits. Null (the default): the scenario's robot. Without a scenario,
# the values shown are used.
robot: null
# robot:
#   radius: 0.22          # m
#   max_speed: 0.8        # m/s
#   max_yaw_rate: 2.0     # rad/s
#   max_accel: 1.0        # m/s^2
#   max_yaw_accel: 3.0    # rad/s^2

# The global-planner service: improved A*, key nodes and tangent arcs on the inflated map.
# Null: the default named. A scenario's planner: keys of the same names take precedence, as in
# zenav sim.
global_planner:
  footprint_padding: null  # m, 0.1: added to the robot radius for global planning only
  heuristic: null          # octile (or euclidean, paper-eq3, manhattan, zero)
  cost_weight: null        # 0: the paper's binary-grid A*
  landmarks: null          # auto: 16 landmark bounds per map of at least 1 M cells, built when
                           # the map arrives (none below); or a count, 0: none

# The local-apf service: the tracker, the navigator (it owns the mission) and the hybrid's
# potential-field planner.
local_apf:
  scan_timeout_s: 0.5     # an older scan stops the robot: status sensor_timeout
  odom_timeout_s: 0.25    # an older odometry does the same (stamp time in lockstep, else wall
                          # time times the simulation's speed; 1 on a robot)
  plan_timeout_s: 5.0     # wall time to wait for the global planner's answer (and, for a new
                          # goal, for the map and odometry)
  goal_timeout_s: null    # s of stamp time before a goal ends as timeout; null: the
                          # scenario's timeout, or 300
  control_period_s: null  # the control cycle's period (stamp time); null: the scenario's dt,
                          # or 0.05. Odometry between cycles holds the last command
  planner: {}             # local-planner parameters, as a scenario's planner: mapping (the
                          # scenario's keys of the same names win)

# The robot's side: the built-in simulator, or a ROS 2 robot over Zenoh (docs/ros2.md).
robot_bridge:
  backend: sim            # sim | ros2-rmw-zenoh | ros2-zenoh-bridge
  deadman_s: 0.25         # the robot stops when the newest cmd_vel is older than this
                          # (simulated time; wall time on a ROS 2 robot, sent a zero twist)
  speed: 1.0              # simulated seconds per wall second; ignored in lockstep
  lockstep: false         # step the simulator only once local-apf has answered each step
  ros2:                   # the ROS 2 backends only
    connect: [tcp/127.0.0.1:7447]  # rmw_zenoh's router, or zenoh-bridge-ros2dds
    domain_id: 0          # ROS_DOMAIN_ID
    namespace: /          # the robot's ROS namespace (rmw_zenoh) or the bridge's namespace
    topics:               # a relative name is in the namespace
      scan: scan          # sensor_msgs/msg/LaserScan
      odom: odom          # nav_msgs/msg/Odometry
      cmd_vel: cmd_vel    # geometry_msgs/msg/Twist or TwistStamped
      tf: /tf             # tf2_msgs/msg/TFMessage: the laser's mount on the base...
      tf_static: /tf_static  # ...chained from base_frame to the scan's frame
    twist: Twist          # Twist | TwistStamped (Jazzy's controllers take TwistStamped)
    base_frame: base_link # the robot frame, when the odometry leaves it empty
