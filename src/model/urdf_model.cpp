#include "cassie_irl/model/urdf_model.h"

#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <fstream>
#include <functional>

#include "cassie_irl/common/errors.h"

namespace cassie_irl::model {
namespace {

Eigen::Isometry3d toEigen(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() << p.position.x, p.position.y, p.position.z;
  t.linear() =
      Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  return t;
}

bool movable(const urdf::Joint& j) {
  return j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS || j.type == urdf::Joint::PRISMATIC;
}

}  // namespace

UrdfModel::UrdfModel(const std::string& path) {
  std::ifstream f(path);
  if (!f) {
    throw ModelError("URDF file '" + path +
                     "' does not exist or cannot be read; the project's "
                     "description is urdf/cassie.urdf");
  }
  model_ = urdf::parseURDFFile(path);
  if (!model_) {
    throw ModelError("URDF file '" + path +
                     "' is malformed (urdfdom could not parse it); "
                     "regenerate it with scripts/gen_cassie_model.py");
  }
  std::function<void(const urdf::LinkConstSharedPtr&)> walk = [&](const urdf::LinkConstSharedPtr& link) {
    for (const auto& joint : link->child_joints) {
      if (movable(*joint)) movable_.push_back(joint->name);
      walk(model_->getLink(joint->child_link_name));
    }
  };
  walk(model_->getRoot());
}

UrdfModel::~UrdfModel() = default;

double UrdfModel::totalMass() const {
  double mass = 0.0;
  std::vector<urdf::LinkSharedPtr> links;
  model_->getLinks(links);
  for (const auto& l : links) {
    if (l->inertial) mass += l->inertial->mass;
  }
  return mass;
}

std::string UrdfModel::rootLink() const { return model_->getRoot()->name; }

std::map<std::string, Eigen::Isometry3d> UrdfModel::linkPoses(const Eigen::Isometry3d& root_pose,
                                                              const std::map<std::string, double>& angles) const {
  std::map<std::string, Eigen::Isometry3d> poses;
  std::function<void(const urdf::LinkConstSharedPtr&, const Eigen::Isometry3d&)> walk =
      [&](const urdf::LinkConstSharedPtr& link, const Eigen::Isometry3d& pose) {
        poses[link->name] = pose;
        for (const auto& joint : link->child_joints) {
          Eigen::Isometry3d t = pose * toEigen(joint->parent_to_joint_origin_transform);
          const auto it = angles.find(joint->name);
          const double q = it == angles.end() ? 0.0 : it->second;
          const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
          if (joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::CONTINUOUS) {
            t.rotate(Eigen::AngleAxisd(q, axis.normalized()));
          } else if (joint->type == urdf::Joint::PRISMATIC) {
            t.translate(q * axis);
          }
          walk(model_->getLink(joint->child_link_name), t);
        }
      };
  walk(model_->getRoot(), root_pose);
  return poses;
}

std::pair<double, double> UrdfModel::limits(const std::string& joint) const {
  const auto j = model_->getJoint(joint);
  if (!j || !j->limits) throw ModelError("the URDF has no limited joint named '" + joint + "'");
  return {j->limits->lower, j->limits->upper};
}

}  // namespace cassie_irl::model
