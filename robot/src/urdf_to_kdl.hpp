// Our own urdfdom -> KDL::Tree conversion (kdl_parser would pull in ROS).
#pragma once

#include <kdl/tree.hpp>
#include <urdf_model/model.h>

namespace bcse::robot::detail {

/// Every URDF joint becomes a KDL segment named after its child link, with the
/// KDL joint named after the URDF joint. Floating and planar joints are
/// rejected (an arm has none). Throws std::runtime_error.
KDL::Tree urdf_to_kdl_tree(const urdf::ModelInterface& model);

KDL::Frame to_kdl(const urdf::Pose& p);

}  // namespace bcse::robot::detail
