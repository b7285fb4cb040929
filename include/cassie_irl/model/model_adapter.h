// Loading a Cassie MJCF the project did not write (MuJoCo Menagerie's, a vendor's) through a name
// map in YAML: the adapter renames the foreign model's joints, bodies, actuators, geoms, equality
// constraints, sites and sensors to the project's names (model/cassie_layout.h and the lists in
// src/model/cassie_index.cpp), adds the sites and sensors it lacks, makes its asset paths
// absolute and wraps it in the project's scene (urdf/scene.xml: floor, terrain heightfield,
// gantry). The foreign model's dynamics are left as they are: masses, inertias, joints, springs,
// equality constraints and actuator gears are copied untouched; only names, sites, sensors and
// the scene are added.
//
// Name map (config/models/menagerie_cassie_map.yaml is the worked example). Keys are the
// project's names, values the foreign model's, as written in its file:
//   format: cassie_irl_model_map_v1
//   joints:     {left_hip_roll: left-hip-roll, ...}    every joint of the project's model
//   bodies:     {pelvis: cassie-pelvis, left_foot_link: left-foot, ...}
//   actuators:  {left_hip_roll: left-hip-roll, ...}
//   geoms:      {left_foot_collision: {body: left-foot, class: collision-left}, ...}
//               a name, or the one geom of a body (of a class, of a type) when it has no name
//   equalities: {left_achilles_rod_loop: {body1: left-achilles-rod, body2: left-heel-spring}}
//               a name, or the one constraint between two bodies when it has no name
//   sites:      {imu: imu, left_foot: {body: left-foot, pos: [x, y, z]}, ...}
//               a name, or a new site: its parent body (foreign name) and its pose in that
//               body's frame (pos, optional quat, type, size)
//   sensors:    {imu_gyro: pelvis-angular-velocity, ...}
//               a foreign sensor to rename; a project sensor neither named nor present is added
//               with the project's definition (cassie_index.cpp's sensor list)
// The pelvis body's free joint is named "pelvis" when the foreign model leaves it unnamed.
//
// The generated file is a function of its inputs: it is written once (atomically) to the cache
// folder as <hash>.xml and reused. The gantry weld's relpose is set to the identity, so any
// model hangs with its pelvis at the commanded pose whatever height its file places it at.
#pragma once

#include <string>

namespace cassie_irl::model {

struct ModelAdapterOptions {
  // the scene the robot is placed in (the project's urdf/scene.xml: its <include> of the robot
  // is replaced by the adapted robot); empty: the bare adapted robot, no scene
  std::string scene_path;
  // where generated files go; empty: $CASSIE_IRL_MODEL_CACHE, else $TMPDIR/cassie_irl_models,
  // else /tmp/cassie_irl_models (created when missing)
  std::string cache_dir;
};

// the adapted MJCF as text; throws ModelError naming the foreign file and every problem at once
// (a map value the foreign model lacks, an ambiguous geom or constraint selector, a missing
// asset file) and ConfigError for a name map that cannot be read or has unknown keys
std::string adaptCassieMjcf(const std::string& foreign_mjcf, const std::string& name_map,
                            const ModelAdapterOptions& options = {});

// adaptCassieMjcf written to the cache folder (atomically, once per distinct result); returns
// the generated file's path, which MuJoCo's loader reads like any MJCF
std::string adaptCassieModel(const std::string& foreign_mjcf, const std::string& name_map,
                             const ModelAdapterOptions& options = {});

}  // namespace cassie_irl::model
