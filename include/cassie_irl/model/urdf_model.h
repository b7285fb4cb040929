// Cassie's URDF through urdfdom: joint list and forward kinematics of every link frame.
#pragma once

#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace urdf {
class ModelInterface;
}

namespace cassie_irl::model {

class UrdfModel {
 public:
  // parses the file; throws ModelError naming the file when it is missing or malformed
  explicit UrdfModel(const std::string& path);
  ~UrdfModel();

  // names of the movable (revolute/continuous/prismatic) joints, depth-first from the root in
  // the order the file lists children
  const std::vector<std::string>& movableJoints() const { return movable_; }
  double totalMass() const;
  std::string rootLink() const;
  // world pose of every link, for the root placed at root_pose and the given joint angles
  // (joints not in the map stay at 0)
  std::map<std::string, Eigen::Isometry3d> linkPoses(const Eigen::Isometry3d& root_pose,
                                                     const std::map<std::string, double>& angles) const;
  // the joint's lower/upper limit; throws ModelError for an unknown joint
  std::pair<double, double> limits(const std::string& joint) const;

 private:
  std::shared_ptr<urdf::ModelInterface> model_;
  std::vector<std::string> movable_;
};

}  // namespace cassie_irl::model
