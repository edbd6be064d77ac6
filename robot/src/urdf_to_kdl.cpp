#include "urdf_to_kdl.hpp"

#include <stdexcept>

namespace bcse::robot::detail {

KDL::Frame to_kdl(const urdf::Pose& p) {
  return KDL::Frame(KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
                    KDL::Vector(p.position.x, p.position.y, p.position.z));
}

namespace {

KDL::Joint to_kdl_joint(const urdf::Joint& j) {
  const KDL::Frame origin = to_kdl(j.parent_to_joint_origin_transform);
  // KDL wants the axis in the parent frame, through the joint origin.
  const KDL::Vector axis = origin.M * KDL::Vector(j.axis.x, j.axis.y, j.axis.z);
  switch (j.type) {
    case urdf::Joint::FIXED: return KDL::Joint(j.name, KDL::Joint::Fixed);
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS: return KDL::Joint(j.name, origin.p, axis, KDL::Joint::RotAxis);
    case urdf::Joint::PRISMATIC: return KDL::Joint(j.name, origin.p, axis, KDL::Joint::TransAxis);
    default: throw std::runtime_error("joint '" + j.name + "': floating and planar joints are not supported");
  }
}

void add_children(const urdf::Link& parent, KDL::Tree& tree) {
  for (const auto& child : parent.child_links) {
    const auto& joint = child->parent_joint;
    if (!joint) throw std::runtime_error("link '" + child->name + "' has no parent joint");
    // Segment tip = joint origin; the joint motion is applied about the origin.
    const KDL::Segment segment(child->name, to_kdl_joint(*joint), to_kdl(joint->parent_to_joint_origin_transform));
    if (!tree.addSegment(segment, parent.name)) {
      throw std::runtime_error("cannot add link '" + child->name + "' under '" + parent.name + "'");
    }
    add_children(*child, tree);
  }
}

}  // namespace

KDL::Tree urdf_to_kdl_tree(const urdf::ModelInterface& model) {
  const auto root = model.getRoot();
  if (!root) throw std::runtime_error("URDF has no root link");
  KDL::Tree tree(root->name);
  add_children(*root, tree);
  return tree;
}

}  // namespace bcse::robot::detail
