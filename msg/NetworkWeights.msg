# A trained network, versioned, as the trainers publish it (latched) and the policy / reward_net
# nodes pick it up. The weights are the full text of a cassie_irl_mlp_v1 YAML file
# (control/policy_network.h): the same bytes the trainer writes to disk.
std_msgs/Header header
string kind          # reward | policy
uint32 version       # increases with each publication of one trainer run
uint64 trained_steps # agent samples the trainer had taken when it published
string yaml          # cassie_irl_mlp_v1 text
