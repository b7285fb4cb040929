#!/usr/bin/python3
"""A node that is not the policy sending well-formed PD targets to sim_bridge (target_intake*.test).

~mode flood: a target at ~rate Hz (realtime: the newest target would win the next tick);
~mode answer: answers every state with its episode and step, as fast as it can (lockstep: the
first matching answer would win the step). The target: kp = kd = 0 and ~torque N m of
feed-forward on every motor, so a state's motor_torque shows whose target was applied.
~mode garbled: at ~rate Hz, bytes with the type (md5sum) of ~kind (target: PDTarget on
/cassie/pd_target | state: CassieState on /cassie/state) whose first array's length prefix says
~length elements (default 5e7: 400 MB of doubles) with none of them sent, as a hostile or broken
publisher could: roscpp alone would allocate and zero that much for each one before finding the
bytes missing; the driver-facing nodes walk the layout first (ros/wire_checked.h).
"""
import struct

import genpy
import rospy
from cassie_irl.msg import CassieState, PDTarget


def garbled_class(real, length):
    """a message class with real's type on the wire whose bytes are a header, the uint64 episode and
    step (and a state's episode_time), and then only the length prefix of the first array"""
    class Garbled(genpy.Message):
        __slots__ = []
        _type, _md5sum, _full_text = real._type, real._md5sum, real._full_text
        _has_header = False  # rospy would write a sequence number into a header field
        _slot_types = []

        def serialize(self, buff):
            buff.write(struct.pack("<III", 0, 0, 0))  # header: seq, stamp
            buff.write(struct.pack("<I", 0))          # header.frame_id: empty
            buff.write(struct.pack("<QQ", 0, 0))      # episode, step
            if real is CassieState:
                buff.write(struct.pack("<d", 0.0))    # episode_time
            buff.write(struct.pack("<I", length))     # the first array's length, and nothing after it
    return Garbled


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
    if mode == "garbled":
        kind = rospy.get_param("~kind", "target")
        real, topic = (PDTarget, "/cassie/pd_target") if kind == "target" else (CassieState, "/cassie/state")
        cls = garbled_class(real, int(float(rospy.get_param("~length", 5e7))))
        pub = rospy.Publisher(topic, cls, queue_size=100, tcp_nodelay=True)
        rate = rospy.Rate(float(rospy.get_param("~rate", 50.0)))
        while not rospy.is_shutdown():
            pub.publish(cls())
            try:
                rate.sleep()
            except rospy.ROSInterruptException:
                break
        return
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
