<library path="lib/libcassie_irl_nodelets">
  <class name="cassie_irl/SimBridgeNodelet" type="cassie_irl::graph::SimBridgeNodelet"
         base_class_type="nodelet::Nodelet">
    <description>sim_bridge: CassieSim on the robot's topics (lockstep or realtime).</description>
  </class>
  <class name="cassie_irl/PolicyNodelet" type="cassie_irl::graph::PolicyNodelet"
         base_class_type="nodelet::Nodelet">
    <description>policy: state stream to PD targets with the safety checks.</description>
  </class>
</library>
