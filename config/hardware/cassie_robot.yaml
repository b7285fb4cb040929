# cassie_udp_driver on a real Cassie: the addresses of Agility's low-level UDP interface. Load it
# after config/udp_driver.yaml (launch/udp_driver.launch robot:=true does). The user computer
# must hold 10.10.10.100 on the interface cabled to the robot; the robot's Target PC listens on
# 10.10.10.3:25000 and sends to 10.10.10.100:25001 at 2 kHz.
bind_address: 10.10.10.100
bind_port: 25001
robot_address: 10.10.10.3
robot_port: 25000
# the robot's encoder zeros, measured on the robot (the identity until then)
calibration: config/hardware/calibration.yaml
realtime_priority: true
