#include "robot_model_impl.hpp"

#include "mesh_loader.hpp"
#include "urdf_to_kdl.hpp"

#include <bcse/framework/data_dir.hpp>

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>

namespace bcse::robot {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

std::string format_rad(double v) {
  std::ostringstream s;
  s.precision(3);
  s << std::fixed << v;
  return s.str();
}

bool is_movable(const urdf::Joint& j) { return j.type != urdf::Joint::FIXED; }

// A robot description is small (the OMY-F3M's: 16 kB, 15 links, 14 joints); the maxima keep a
// wrong or hostile file from taking the loader's time and memory. docs/plugins.md names them.
constexpr std::uintmax_t kMaxUrdfBytes = 1u << 20;
constexpr std::size_t kMaxUrdfLinks = 256;
constexpr std::size_t kMaxUrdfJoints = 256;

// The whole file, if it is a regular file of at most kMaxUrdfBytes (a FIFO or a device is never opened).
std::string read_urdf(const std::string& path) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st)) throw std::runtime_error("URDF '" + path + "' does not exist");
  if (!std::filesystem::is_regular_file(st)) throw std::runtime_error("URDF '" + path + "' is not a regular file");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || size > kMaxUrdfBytes)
    throw std::runtime_error("URDF '" + path + "' is " + (ec ? std::string("of unknown size") : std::to_string(size) + " bytes") +
                             "; a robot model is read only up to " + std::to_string(kMaxUrdfBytes) + " bytes (1 MiB)");
  std::ifstream in(path, std::ios::binary);
  std::string xml;
  xml.resize(static_cast<std::size_t>(size));
  if (!in.read(xml.data(), static_cast<std::streamsize>(size))) throw std::runtime_error("URDF '" + path + "' could not be read");
  return xml;
}

// "package://pkg/rest" and "file://" cannot be resolved without ROS; we accept
// paths relative to the URDF and absolute paths.
std::string resolve_mesh(const std::string& urdf_path, const std::string& filename) {
  std::string f = filename;
  if (f.rfind("file://", 0) == 0) f = f.substr(7);
  if (f.rfind("package://", 0) == 0) {
    throw std::runtime_error("mesh '" + filename + "': package:// paths need ROS; use a path relative to the URDF");
  }
  std::filesystem::path p(f);
  if (p.is_relative()) p = std::filesystem::path(urdf_path).parent_path() / p;
  return p.string();
}

CollisionShape to_shape(const urdf::Geometry& g, const std::string& urdf_path) {
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(g);
      return CollisionShape::box({b.dim.x, b.dim.y, b.dim.z});
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      return CollisionShape::cylinder(c.radius, c.length);
    }
    case urdf::Geometry::SPHERE: return CollisionShape::sphere(static_cast<const urdf::Sphere&>(g).radius);
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(g);
      // Robot links move, so their meshes are used as convex hulls.
      auto mesh = detail::load_mesh(resolve_mesh(urdf_path, m.filename), {m.scale.x, m.scale.y, m.scale.z});
      return CollisionShape::convex_mesh(std::move(mesh.vertices));
    }
  }
  throw std::runtime_error("unknown URDF geometry type");
}

}  // namespace

Pose to_eigen(const KDL::Frame& f) {
  Pose p = Pose::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) p.linear()(r, c) = f.M(r, c);
    p.translation()(r) = f.p(r);
  }
  return p;
}

KDL::Frame to_kdl(const Pose& p) {
  const Mat3& R = p.linear();
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
                    KDL::Vector(p.translation().x(), p.translation().y(), p.translation().z()));
}

double position_distance(const Pose& a, const Pose& b) { return (a.translation() - b.translation()).norm(); }
double rotation_distance(const Pose& a, const Pose& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

// share/bcse/models of the install or the build tree (bcse/framework/data_dir.hpp).
std::string default_robot_urdf() { return data_file("models/bcse_arm.urdf").string(); }

// ---------------------------------------------------------------- Impl

int RobotModel::Impl::index_of(const std::string& link) const {
  const auto it = link_index.find(link);
  if (it == link_index.end()) throw std::runtime_error("unknown link '" + link + "' in robot '" + name + "'");
  return it->second;
}

const LinkChain& RobotModel::Impl::chain_of(const std::string& link) const {
  const LinkChain& c = chains[index_of(link)];
  if (!c.reachable) throw std::runtime_error("link '" + link + "' is not below the base link '" + config.base_link + "'");
  return c;
}

void RobotModel::Impl::fill_joints(const LinkChain& c, const JointVector& q, double gripper_value,
                                   std::vector<double>& out) const {
  if (q.size() != joint_names.size()) {
    throw std::runtime_error("expected " + std::to_string(joint_names.size()) + " joint values, got " +
                             std::to_string(q.size()));
  }
  out.resize(c.sources.size());
  for (size_t i = 0; i < c.sources.size(); ++i) {
    const JointSource& s = c.sources[i];
    const double src = s.source == JointSource::kGripper ? gripper_value : q[static_cast<size_t>(s.source)];
    out[i] = s.multiplier * src + s.offset;
  }
}

KDL::Frame RobotModel::Impl::chain_frame(const LinkChain& c, const JointVector& q, double gripper_value) const {
  std::vector<double> v;
  fill_joints(c, q, gripper_value, v);
  KDL::Frame f = KDL::Frame::Identity();
  size_t j = 0;
  for (const KDL::Segment& seg : c.chain.segments) {
    const bool moves = seg.getJoint().getType() != KDL::Joint::Fixed;
    f = f * seg.pose(moves ? v[j++] : 0.0);
  }
  return f;
}

Pose RobotModel::Impl::chain_pose(const LinkChain& c, const JointVector& q, double gripper_value) const {
  return to_eigen(chain_frame(c, q, gripper_value));
}

// ---------------------------------------------------------------- loading

std::shared_ptr<const RobotModel> RobotModel::load(const std::string& urdf_path, RobotModelConfig config) {
  auto impl = std::make_unique<Impl>();
  impl->path = urdf_path;
  impl->urdf = urdf::parseURDF(read_urdf(urdf_path));
  if (!impl->urdf) throw std::runtime_error("URDF '" + urdf_path + "' could not be parsed");
  const urdf::ModelInterface& model = *impl->urdf;
  // Before the tree is walked (recursively) and a chain is built per link.
  if (model.links_.size() > kMaxUrdfLinks || model.joints_.size() > kMaxUrdfJoints)
    throw std::runtime_error("URDF '" + urdf_path + "' has " + std::to_string(model.links_.size()) + " links and " +
                             std::to_string(model.joints_.size()) + " joints; a robot model has at most " +
                             std::to_string(kMaxUrdfLinks) + " links and " + std::to_string(kMaxUrdfJoints) + " joints");
  impl->name = model.getName();
  impl->tree = detail::urdf_to_kdl_tree(model);

  if (config.base_link.empty()) config.base_link = model.getRoot()->name;
  if (!model.getLink(config.base_link)) throw std::runtime_error("base link '" + config.base_link + "' not in URDF");
  if (!model.getLink(config.flange_link)) throw std::runtime_error("flange link '" + config.flange_link + "' not in URDF");
  if (!model.getLink(config.camera_link)) config.camera_link.clear();
  if (!model.getLink(config.grasp_link)) config.grasp_link = model.getLink("end_effector_link") ? "end_effector_link" : "";

  for (const auto& [name, link] : model.links_) {
    impl->link_index[name] = static_cast<int>(impl->links.size());
    impl->links.push_back(name);
  }

  // Arm joints: the movable joints from the base to the flange, in order.
  KDL::Chain arm;
  if (!impl->tree.getChain(config.base_link, config.flange_link, arm)) {
    throw std::runtime_error("no chain from '" + config.base_link + "' to '" + config.flange_link + "'");
  }
  std::map<std::string, int> arm_index;
  for (const KDL::Segment& seg : arm.segments) {
    if (seg.getJoint().getType() == KDL::Joint::Fixed) continue;
    const auto j = model.getJoint(seg.getJoint().getName());
    if (j->mimic) throw std::runtime_error("arm joint '" + j->name + "' is a mimic joint");
    arm_index[j->name] = static_cast<int>(impl->joint_names.size());
    impl->joint_names.push_back(j->name);
    JointLimits lim{j->name, -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), 0, 0};
    if (j->limits) {
      lim.velocity = j->limits->velocity;
      lim.effort = j->limits->effort;
      if (j->type != urdf::Joint::CONTINUOUS) {
        lim.lower = j->limits->lower;
        lim.upper = j->limits->upper;
      }
    }
    impl->limits.push_back(lim);
  }
  if (impl->joint_names.empty()) throw std::runtime_error("the arm chain has no movable joints");

  // Gripper: the configured joint, else the first movable, non-mimic joint off the arm.
  if (config.gripper_joint.empty()) {
    for (const auto& [name, j] : model.joints_) {
      if (is_movable(*j) && !j->mimic && !arm_index.count(name)) {
        config.gripper_joint = name;
        break;
      }
    }
  }
  if (!config.gripper_joint.empty()) {
    const auto j = model.getJoint(config.gripper_joint);
    if (!j) throw std::runtime_error("gripper joint '" + config.gripper_joint + "' not in URDF");
    JointLimits lim{j->name, 0, 0, 0, 0};
    if (j->limits) lim = {j->name, j->limits->lower, j->limits->upper, j->limits->velocity, j->limits->effort};
    impl->gripper = lim;
    impl->gripper_prismatic = j->type == urdf::Joint::PRISMATIC;
  }

  // Per-link chains and where each movable joint takes its value from.
  impl->chains.resize(impl->links.size());
  for (size_t i = 0; i < impl->links.size(); ++i) {
    LinkChain& c = impl->chains[i];
    if (!impl->tree.getChain(config.base_link, impl->links[i], c.chain)) continue;
    // getChain also walks up the tree; we only want links below the base.
    c.reachable = impl->links[i] == config.base_link;
    for (auto l = model.getLink(impl->links[i]); l && !c.reachable; l = l->getParent()) {
      c.reachable = l->name == config.base_link;
    }
    if (!c.reachable) continue;
    size_t arm_joints_seen = 0;
    bool only_arm = true;
    for (const KDL::Segment& seg : c.chain.segments) {
      if (seg.getJoint().getType() == KDL::Joint::Fixed) continue;
      const auto j = model.getJoint(seg.getJoint().getName());
      std::string src = j->name;
      JointSource s;
      if (j->mimic) {
        src = j->mimic->joint_name;
        s.multiplier = j->mimic->multiplier;
        s.offset = j->mimic->offset;
      }
      if (arm_index.count(src)) {
        s.source = arm_index[src];
        ++arm_joints_seen;
      } else if (src == config.gripper_joint) {
        s.source = JointSource::kGripper;
        only_arm = false;
      } else {
        throw std::runtime_error("joint '" + j->name + "' is neither an arm joint nor the gripper joint (or its mimic)");
      }
      c.sources.push_back(s);
    }
    c.is_arm_chain = only_arm && arm_joints_seen == impl->joint_names.size();
  }

  // Rigid groups: union of links joined by fixed joints.
  impl->rigid_group.resize(impl->links.size());
  for (size_t i = 0; i < impl->links.size(); ++i) impl->rigid_group[i] = static_cast<int>(i);
  std::function<int(int)> find = [&](int x) {
    return impl->rigid_group[x] == x ? x : impl->rigid_group[x] = find(impl->rigid_group[x]);
  };
  for (const auto& [name, j] : model.joints_) {
    if (is_movable(*j)) continue;
    const int a = find(impl->link_index.at(j->parent_link_name));
    const int b = find(impl->link_index.at(j->child_link_name));
    impl->rigid_group[a] = b;
  }
  for (size_t i = 0; i < impl->links.size(); ++i) impl->rigid_group[i] = find(static_cast<int>(i));

  // Collision geometry.
  for (const auto& name : impl->links) {
    const auto link = model.getLink(name);
    LinkGeometry g{name, {}};
    int k = 0;
    for (const auto& col : link->collision_array) {
      if (!col || !col->geometry) continue;
      CollisionObject o;
      o.name = name + (link->collision_array.size() > 1 ? "#" + std::to_string(k) : "");
      o.pose = to_eigen(detail::to_kdl(col->origin));
      o.shape = to_shape(*col->geometry, urdf_path);
      g.shapes.push_back(std::move(o));
      ++k;
    }
    if (!g.shapes.empty()) impl->geometry.push_back(std::move(g));
  }

  impl->config = std::move(config);
  impl->build_fk_tree();
  return std::shared_ptr<const RobotModel>(new RobotModel(std::move(impl)));
}

RobotModel::RobotModel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RobotModel::~RobotModel() = default;

// ---------------------------------------------------------------- queries

const std::string& RobotModel::name() const { return impl_->name; }
const std::string& RobotModel::urdf_path() const { return impl_->path; }
const std::string& RobotModel::base_link() const { return impl_->config.base_link; }
const std::string& RobotModel::flange_link() const { return impl_->config.flange_link; }
const std::string& RobotModel::camera_link() const { return impl_->config.camera_link; }
const std::string& RobotModel::grasp_link() const { return impl_->config.grasp_link; }
bool RobotModel::has_link(const std::string& link) const { return impl_->link_index.count(link) > 0; }
std::vector<std::string> RobotModel::link_names() const { return impl_->links; }
size_t RobotModel::dof() const { return impl_->joint_names.size(); }
const std::vector<std::string>& RobotModel::joint_names() const { return impl_->joint_names; }
const std::vector<JointLimits>& RobotModel::limits() const { return impl_->limits; }
std::optional<JointLimits> RobotModel::gripper_limits() const { return impl_->gripper; }

double RobotModel::gripper_value_for_width(double width) const {
  if (!impl_->gripper) return 0;
  // Prismatic jaws open symmetrically; revolute jaws have no linear mapping, so
  // the width is only mapped onto the joint range.
  const JointLimits& g = *impl_->gripper;
  const double v = impl_->gripper_prismatic ? 0.5 * width : g.upper - (g.upper - g.lower) * std::clamp(width / 0.106, 0.0, 1.0);
  return std::clamp(v, g.lower, g.upper);
}

double RobotModel::gripper_open_value() const {
  if (!impl_->gripper) return 0;
  return impl_->gripper_prismatic ? impl_->gripper->upper : impl_->gripper->lower;
}

std::optional<std::string> RobotModel::limit_violation(const JointVector& q) const {
  if (q.size() != dof()) {
    return "expected " + std::to_string(dof()) + " joint values, got " + std::to_string(q.size());
  }
  for (size_t i = 0; i < q.size(); ++i) {
    const JointLimits& l = impl_->limits[i];
    if (!std::isfinite(q[i])) return l.name + " is not a finite number";
    if (q[i] < l.lower || q[i] > l.upper) {
      return l.name + " = " + format_rad(q[i]) + " rad is outside [" + format_rad(l.lower) + ", " + format_rad(l.upper) + "]";
    }
  }
  return std::nullopt;
}

JointVector RobotModel::clamp_to_limits(const JointVector& q) const {
  JointVector out = q;
  for (size_t i = 0; i < out.size() && i < dof(); ++i) {
    const JointLimits& l = impl_->limits[i];
    if (l.upper - l.lower >= kTwoPi) {  // a whole turn fits: wrap instead of clamping
      while (out[i] > l.upper) out[i] -= kTwoPi;
      while (out[i] < l.lower) out[i] += kTwoPi;
    }
    out[i] = std::clamp(out[i], l.lower, l.upper);
  }
  return out;
}

Pose RobotModel::fk(const JointVector& q, const std::string& link, double gripper) const {
  return impl_->chain_pose(impl_->chain_of(link), q, gripper);
}

void RobotModel::Impl::build_fk_tree() {
  fk_parent.assign(links.size(), kNoParent);
  for (size_t i = 0; i < links.size(); ++i) {
    const LinkChain& c = chains[i];
    const auto& segs = c.chain.segments;
    if (!c.reachable || segs.empty()) continue;
    if (segs.size() == 1) {
      fk_parent[i] = kFromBase;
      continue;
    }
    const auto it = link_index.find(segs[segs.size() - 2].getName());
    if (it == link_index.end()) continue;
    const LinkChain& p = chains[static_cast<size_t>(it->second)];
    if (p.reachable && p.chain.segments.size() + 1 == segs.size()) fk_parent[i] = it->second;
  }
  fk_order.resize(links.size());
  for (size_t i = 0; i < links.size(); ++i) fk_order[i] = i;
  std::stable_sort(fk_order.begin(), fk_order.end(), [&](size_t a, size_t b) {
    return chains[a].chain.segments.size() < chains[b].chain.segments.size();
  });
}

std::vector<Pose> RobotModel::fk_all(const JointVector& q, double gripper) const {
  // One segment product per link on its parent's frame: the same products in
  // the same order as chain_pose's walk from the base, so the same bits as fk().
  const Impl& m = *impl_;
  std::vector<double> v;
  m.fill_joints(LinkChain{}, q, gripper, v);  // checks q's size
  std::vector<Pose> out(m.links.size(), Pose::Identity());
  std::vector<KDL::Frame> frame(m.links.size(), KDL::Frame::Identity());
  for (const size_t i : m.fk_order) {
    const LinkChain& c = m.chains[i];
    if (!c.reachable) continue;
    const int parent = m.fk_parent[i];
    if (parent == Impl::kNoParent) {
      frame[i] = m.chain_frame(c, q, gripper);
    } else {
      const KDL::Segment& seg = c.chain.segments.back();
      double value = 0.0;
      if (seg.getJoint().getType() != KDL::Joint::Fixed) {
        const JointSource& s = c.sources.back();
        value = s.multiplier * (s.source == JointSource::kGripper ? gripper : q[static_cast<size_t>(s.source)]) + s.offset;
      }
      frame[i] = (parent == Impl::kFromBase ? KDL::Frame::Identity() : frame[static_cast<size_t>(parent)]) * seg.pose(value);
    }
    out[i] = to_eigen(frame[i]);
  }
  return out;
}

Pose RobotModel::T_flange(const std::string& link) const {
  const int a = impl_->index_of(link), f = impl_->index_of(flange_link());
  if (impl_->rigid_group[a] != impl_->rigid_group[f]) {
    throw std::runtime_error("link '" + link + "' is not rigidly attached to the flange");
  }
  const JointVector zero(dof(), 0.0);
  return fk(zero, flange_link()).inverse() * fk(zero, link);
}

const std::vector<RobotModel::LinkGeometry>& RobotModel::collision_geometry() const { return impl_->geometry; }

std::vector<std::string> RobotModel::static_links() const {
  std::vector<std::string> out;
  const int base_group = impl_->rigid_group[impl_->index_of(base_link())];
  for (size_t i = 0; i < impl_->links.size(); ++i) {
    if (impl_->rigid_group[i] == base_group) out.push_back(impl_->links[i]);
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> RobotModel::adjacent_link_pairs() const {
  const auto& model = *impl_->urdf;
  std::set<std::string> with_geometry;
  for (const auto& g : impl_->geometry) with_geometry.insert(g.link);
  // The nearest ancestor with geometry: links without geometry are only frames.
  auto geometric_parent = [&](const std::string& link) -> std::string {
    for (auto l = model.getLink(link)->getParent(); l; l = l->getParent()) {
      if (with_geometry.count(l->name)) return l->name;
    }
    return {};
  };
  std::set<std::pair<std::string, std::string>> pairs;
  auto add = [&](std::string a, std::string b) {
    if (a.empty() || b.empty() || a == b) return;
    if (b < a) std::swap(a, b);
    pairs.insert({a, b});
  };
  for (const auto& a : with_geometry) {
    add(a, geometric_parent(a));
    for (const auto& b : with_geometry) {
      if (impl_->rigid_group[impl_->index_of(a)] == impl_->rigid_group[impl_->index_of(b)]) add(a, b);
    }
  }
  return {pairs.begin(), pairs.end()};
}

}  // namespace bcse::robot
