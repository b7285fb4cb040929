#!/usr/bin/python3
"""A node that is not the policy sending well-formed PD targets to sim_bridge (target_intake*.test).

~mode flood: a target at ~rate Hz (realtime: the newest target would win the next tick);
~mode answer: answers every state with its episode and step, as fast as it can (lockstep: the
first matching answer would win the step). The target: kp = kd = 0 and ~torque N m of
feed-forward on every motor, so a state's motor_torque shows whose target was applied.
"""
import rospy
from cassie_irl.msg import CassieState, PDTarget


def target(torque, episode=0, step=0, stamp=None):
    m = PDTarget()
    if stamp is not None:
        m.header.stamp = stamp
    m.episode, m.step = episode, step
    m.position = [0.0] * 10
    m.velocity = [0.0] * 10
    m.kp = [0.0] * 10
    m.kd = [0.0] * 10
    m.torque = [torque] * 10
    m.mode = PDTarget.MODE_CONTROL
    return m


def main():
    rospy.init_node("intruder")
    mode = rospy.get_param("~mode", "flood")
    torque = float(rospy.get_param("~torque", -7.0))
    pub = rospy.Publisher("/cassie/pd_target", PDTarget, queue_size=100, tcp_nodelay=True)
    if mode == "answer":
        def on_state(s):
            pub.publish(target(torque, s.episode, s.step, s.header.stamp))
        rospy.Subscriber("/cassie/state", CassieState, on_state, queue_size=10, tcp_nodelay=True)
        rospy.spin()
        return
    rate = rospy.Rate(float(rospy.get_param("~rate", 200.0)))
    while not rospy.is_shutdown():
        pub.publish(target(torque))
        try:
            rate.sleep()
        except rospy.ROSInterruptException:
            break


if __name__ == "__main__":
    main()
