# cassie_udp_sim: the project's CassieSim acting as Cassie behind Agility's UDP packets
# (cassie_user_in_t in, cassie_out_t out; see include/cassie_irl/hw/cassie_packets.h).
# Every key is optional; the program prints each value and marks the defaults. Command-line
# options (--bind, --port, --mode, --loss, --delay-ticks, --sim-config, --sto-off) override these.

# where the simulated robot listens. The robot's Target PC is 10.10.10.3:25000 and answers the
# last sender (the user computer, 10.10.10.100:25001); cassie-mujoco-sim binds 0.0.0.0:25000.
# Loopback by default so that nothing outside this machine reaches it.
bind_address: 127.0.0.1
port: 25000                  # 0: an ephemeral port (the program prints the one it got)

# lockstep: one 0.5 ms physics step per received packet, then the reply (the controller sets
#           the pace; deterministic). realtime: 2 kHz on CLOCK_MONOTONIC, a state packet every
#           tick to the last sender, whether or not packets come.
mode: lockstep

# the CassieSim settings, hence the model (model_path): any Cassie MJCF the sim config loads
sim_config: config/sim.yaml

# gantry: held by the pelvis (the sim config's gantry.lift applies); ground: standing on its
# feet; reference: placed on sample reference_phase of reference_trajectory (as sim_bridge's
# episode/reference_trajectory and the imitation MDP start), motors idle
start: gantry
reference_trajectory: config/gait/walk.traj
reference_phase: 0
gantry_release_after: 0      # s of simulated time after the start to release the gantry; 0: stay held

# the SA switch (radio channel 8): false engages Safe Torque Off, zero torque until enabled
# (the program's --sto-off; SIGUSR1 toggles it while running)
motors_enabled: true
# the robot zeroes the torque when no valid packet arrived for this many 0.5 ms ticks (20 =
# 10 ms, the published figure), until packets return. Realtime only: in lockstep time stops
# between packets.
heartbeat_ticks: 20
# realtime: the robot's clock starts with the first valid packet (frozen at its start before), so
# a robot started on a walking state of the reference (start: reference) waits for its driver
wait_for_driver: false

# fault injection, both directions: each datagram is lost with probability `loss` (seeded), and
# delivered `delay_ticks` ticks of 0.5 ms late
loss: 0.0
loss_seed: 1
delay_ticks: 0

# the encoder zeros the simulated robot reports with (config/hardware/calibration.yaml format):
# empty for the project's own zeros; a non-identity table emulates a robot whose encoder zeros
# differ, which the driver's calibration must undo
calibration: ""

print_period: 1.0            # s between the program's counter lines; 0: never
