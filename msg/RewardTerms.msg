# The rewards of one control step k (state k, the PD target answering it, state k + 1), published
# by reward_net once state k + 1 arrives. header.stamp: that of state k + 1.
std_msgs/Header header
uint64 episode
uint64 step                # k
uint32 reward_version      # version of the r_theta weights used (0: the file given at start)
float64 r_theta            # the learned reward r_theta(s_k, a_k); NaN while no reward is loaded
# hand-made terms, for monitoring
float64 r_imitation        # r_I of state k + 1 against the reference (env/imitation.h)
float64 r_imitation_joint
float64 r_imitation_com
float64 r_imitation_orient
float64 r_hand             # r_h of the adaptation stage (env/rewards.h), step k -> k + 1
float64 r_regulariser      # r_v of the adaptation stage (env/rewards.h; form as reward_terms says)
float64 r_total            # the weighted sum of the env config's reward_terms (the reward a learner
                           # on this stream sees); NaN when it weighs r_theta and none is loaded
