// Internal state of RobotModel, shared by the kinematics and collision sources.
#pragma once

#include "bcse/robot/reach_bound.hpp"
#include "bcse/robot/robot_model.hpp"

#include <kdl/chain.hpp>
#include <kdl/tree.hpp>
#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <map>
#include <memory>
#include <mutex>

namespace bcse::robot {

/// Where a chain joint takes its value from: arm joint `source` (>= 0) or the
/// gripper joint (source == kGripper), times multiplier plus offset (mimic).
struct JointSource {
  static constexpr int kGripper = -1;
  int source = 0;
  double multiplier = 1, offset = 0;
};

struct LinkChain {
  bool reachable = false;          ///< link lies below the base link
  KDL::Chain chain;                ///< base -> link
  std::vector<JointSource> sources;  ///< one per movable joint of the chain
  bool is_arm_chain = false;       ///< its movable joints are exactly the arm joints
};

struct RobotModel::Impl {
  std::string path, name;
  RobotModelConfig config;
  urdf::ModelInterfaceSharedPtr urdf;
  KDL::Tree tree;
  std::vector<std::string> links;  ///< stable order: URDF link map order
  std::map<std::string, int> link_index;
  std::vector<LinkChain> chains;   ///< per link
  std::vector<std::string> joint_names;
  std::vector<JointLimits> limits;
  std::optional<JointLimits> gripper;
  bool gripper_prismatic = false;
  std::vector<int> rigid_group;    ///< per link: links joined only by fixed joints share a group
  std::vector<LinkGeometry> geometry;
  /// fk_all's tree walk: per link, the link whose chain is this one's less its
  /// last segment (kFromBase: the chain has one segment; kNoParent: walk the
  /// whole chain), and the links in an order that puts parents first.
  static constexpr int kFromBase = -1, kNoParent = -2;
  std::vector<int> fk_parent;
  std::vector<size_t> fk_order;
  void build_fk_tree();
  /// reach_bound()'s cache, per link (bcse/robot/reach_bound.hpp).
  mutable std::mutex reach_mutex;
  mutable std::map<std::string, std::unique_ptr<ReachBound>> reach_bounds;

  int index_of(const std::string& link) const;
  const LinkChain& chain_of(const std::string& link) const;
  /// Chain joint values for q and the gripper value.
  void fill_joints(const LinkChain& c, const JointVector& q, double gripper, std::vector<double>& out) const;
  KDL::Frame chain_frame(const LinkChain& c, const JointVector& q, double gripper) const;
  Pose chain_pose(const LinkChain& c, const JointVector& q, double gripper) const;
};

Pose to_eigen(const KDL::Frame& f);
KDL::Frame to_kdl(const Pose& p);

}  // namespace bcse::robot
