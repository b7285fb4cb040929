# The learned reward of one control step k (state k, the PD target answering it, state k + 1)
# explained by feature attribution: published by feature_attribution
# (include/cassie_irl/ros/attribution_node.h) once state k + 1 arrives, one message per step.
#   x      the locomotion features of state k and the action answering it
#          (include/cassie_irl/analysis/features.h; the action as delta-a in rad)
#   F(x)   the value-decomposition approximation of r_theta (analysis/value_decomposition.h)
#   IG     Integrated Gradients of F from the baseline x' to x (analysis/integrated_gradients.h)
# Every message carries the layout (names, units, groups) too, so that a bag of this topic alone
# can be plotted; the layout is the same in every message of a run (about 1.5 kB a message).
# header.stamp: that of state k + 1 (as RewardTerms); header.frame_id: world
std_msgs/Header header
uint64 episode
uint64 step                    # k

# models
string reward_source           # the r_theta file ("" when the node was given none)
uint32 reward_version          # its version field (0 when it has none)
string vdn_source              # the value-decomposition file
string attribution_method      # e.g. "integrated_gradients gausslegendre 50 steps, zero baseline"

# outputs
float64 r_theta                # r_theta(s_k, a_k); NaN without a reward file
float64 vdn_output             # F(x): the approximation of r_theta
float64 baseline_output        # F(x')
float64 delta                  # completeness error: sum(attributions) - (F(x) - F(x'))
float64 compute_seconds        # wall time the node spent on this step (features + F + IG)

# layout: D dimensions in G groups; group g is dimensions [group_offset[g], group_offset[g] + group_dim[g])
string[] feature_names         # D, "group" (1-d groups) or "group.component", e.g. foot_force.left
string[] feature_units         # D, e.g. N
string[] group_names           # G, e.g. foot_force
uint32[] group_offset          # G
uint32[] group_dim             # G

# per dimension (D) and per group (G)
float64[] feature_values       # D: x, in feature_units
float64[] attributions         # D: IG_i, in reward units; they sum to F(x) - F(x') + delta
float64[] group_attributions   # G: the sum of each group's attributions
float64[] group_utilities      # G: u_g(x_g), the group's utility (reward units)
float64[] group_mixer_weights  # G: dF / du_g (1 for VDN, >= 0 for QMIX)

# gait, from the vertical foot forces of state k (analysis/gait_events.h, reset each episode)
bool left_contact
bool right_contact
uint8 EVENT_NONE = 0
uint8 EVENT_TOUCHDOWN = 1
uint8 EVENT_LIFTOFF = 2
uint8 left_event               # event confirmed at this step (dated min_samples - 1 steps earlier)
uint8 right_event
