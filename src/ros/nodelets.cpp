// sim_bridge and policy as nodelets: in one manager the state and PD-target messages pass as
// shared pointers (no serialisation, no TCP), the in-machine fast path.
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>

#include "cassie_irl/ros/policy_node.h"
#include "cassie_irl/ros/sim_bridge.h"

namespace cassie_irl::graph {

class SimBridgeNodelet : public nodelet::Nodelet {
 public:
  ~SimBridgeNodelet() override {
    if (bridge_) bridge_->stop();
  }

 private:
  void onInit() override {
    try {
      bridge_ = std::make_unique<SimBridge>(getMTNodeHandle(), getMTPrivateNodeHandle());
    } catch (const std::exception& e) {
      NODELET_FATAL_STREAM("sim_bridge: " << e.what());
      throw;
    }
    bridge_->start();
  }
  std::unique_ptr<SimBridge> bridge_;
};

class PolicyNodelet : public nodelet::Nodelet {
 private:
  void onInit() override {
    try {
      node_ = std::make_unique<PolicyNode>(getMTNodeHandle(), getMTPrivateNodeHandle());
    } catch (const std::exception& e) {
      NODELET_FATAL_STREAM("policy: " << e.what());
      throw;
    }
  }
  std::unique_ptr<PolicyNode> node_;
};

}  // namespace cassie_irl::graph

PLUGINLIB_EXPORT_CLASS(cassie_irl::graph::SimBridgeNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(cassie_irl::graph::PolicyNodelet, nodelet::Nodelet)
