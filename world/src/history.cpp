// The scripted person: each event is reach, grasp, lift, carry, lower, release, retreat, rendered at a
// fixed frame rate; released objects settle under Bullet.
#include "placement.hpp"

#include <bcse/world/world.hpp>

#include <cmath>
#include <functional>
#include <future>
#include <optional>

namespace bcse::world {

namespace {

double smooth(double s) { return s * s * (3 - 2 * s); }

Pose hand_at(const Vec3& p, double yaw) {
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  T.translation() = p;
  return T;
}

Pose interpolate(const Pose& a, const Pose& b, double s) {
  Pose T = Pose::Identity();
  T.linear() = Eigen::Quaterniond(a.linear()).slerp(s, Eigen::Quaterniond(b.linear())).toRotationMatrix();
  T.translation() = (1 - s) * a.translation() + s * b.translation();
  return T;
}

// Does the segment a-b (xy) pass within `margin` of the box's footprint? (Slab test.)
bool segment_meets_box_xy(const Vec3& a, const Vec3& b, const Eigen::AlignedBox3d& box, double margin) {
  double t0 = 0, t1 = 1;
  for (int i = 0; i < 2; ++i) {
    const double lo = box.min()[i] - margin, hi = box.max()[i] + margin, d = b[i] - a[i];
    if (std::abs(d) < 1e-12) {
      if (a[i] < lo || a[i] > hi) return false;
      continue;
    }
    double u = (lo - a[i]) / d, v = (hi - a[i]) / d;
    if (u > v) std::swap(u, v);
    t0 = std::max(t0, u);
    t1 = std::min(t1, v);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

History World::play_history(const HistoryOptions& opt) {
  History h;
  const double fps = opt.fps > 0 ? opt.fps : scene_.fps;
  const double dt = 1.0 / fps;
  h.video.fps = fps;
  const double speed = opt.speed > 0 ? opt.speed : 1.0;
  auto frames_for = [&](double seconds) { return std::max(1, static_cast<int>(std::lround(seconds / speed * fps))); };

  bool hand_visible = false;
  Pose hand = Pose::Identity();
  Vec3 shoulder = Vec3::Zero();
  int current_event = -1;

  // A frame renders on a thread of its own while the script goes on stepping Bullet (one thread)
  // towards the next frame: the renderer holds the poses it was given, physics never touches it,
  // so the images are those of rendering in turn, and Bullet's steps fill the cores' idle time.
  std::future<RenderResult> rendering;
  std::shared_ptr<RgbdFrame> rendering_frame;
  std::size_t rendering_index = 0;
  auto finish = [&] {
    if (!rendering.valid()) return;
    RenderResult r = rendering.get();
    rendering_frame->color = std::move(r.color);
    rendering_frame->depth = std::move(r.depth);
    if (opt.keep_masks) {
      h.truth[rendering_index].instance = std::move(r.instance);
      h.truth[rendering_index].part = std::move(r.part);
    }
    rendering_frame.reset();
  };
  auto emit = [&](bool last = false) {
    finish();  // the renderer is free again
    const bool render = opt.render_video || last;
    sync_renderer();
    if (hand_visible) renderer_->set_hand(hand, shoulder);
    else renderer_->show_hand(false);
    RenderOptions ro = opt.render;
    ro.frame_index = h.video.frames.size();
    auto f = std::make_shared<RgbdFrame>();
    f->stamp = static_cast<double>(h.video.frames.size()) * dt;
    f->intrinsics = scene_.intrinsics;
    f->T_base_camera = opt.frame_camera ? *opt.frame_camera : scene_.T_base_camera;
    FrameTruth t;
    t.stamp = f->stamp;
    t.poses = poses();
    t.event = current_event;
    t.hand_visible = hand_visible;
    t.T_base_hand = hand;
    if (render) {
      rendering_frame = f;
      rendering_index = h.truth.size();
      rendering = std::async(std::launch::async, [this, ro] { return renderer_->render(scene_.T_base_camera, scene_.intrinsics, ro); });
    }
    h.video.frames.push_back(std::move(f));
    h.truth.push_back(std::move(t));
  };
  auto now = [&]() { return static_cast<double>(h.video.frames.size()) * dt; };

  for (int i = 0, n = frames_for(opt.still_before * speed); i < n; ++i) emit();

  // The person stands across the table, facing the robot.
  const Body& table = scene_.bodies.at(0);
  const double far_x = physics_->pose(0).translation().x() + 0.5 * table.local_bounds().sizes().x();

  for (std::size_t ei = 0; ei < scene_.events.size(); ++ei) {
    const EventSpec& ev = scene_.events[ei];
    const int obj = scene_.find(ev.object);
    const int other = ev.other.empty() ? -1 : scene_.find(ev.other);
    const Body& body = scene_.bodies.at(obj);
    current_event = static_cast<int>(ei);
    Event logged{ev.action, ev.object, ev.other, now(), 0};

    const Pose P0 = physics_->pose(obj);
    const Eigen::AlignedBox3d box0 = detail::world_bounds(body, P0);
    const double yaw = std::atan2(P0.linear()(1, 0), P0.linear()(0, 0));
    const Vec3 grasp(box0.center().x(), box0.center().y(), box0.max().z() + 0.003);
    shoulder = Vec3(far_x + 0.25, 0.6 * grasp.y(), 0.45);

    // Destination of the object.
    physics_->hold(obj);
    const Mat3 R0 = P0.linear();
    const Mat3 Rz = Eigen::AngleAxisd(ev.yaw_deg * M_PI / 180.0, Vec3::UnitZ()).toRotationMatrix();
    Pose Pd;
    if (ev.action == "put_into") {
      const Vec3 c = detail::world_bounds(scene_.bodies[other], physics_->pose(other)).center();
      Pd = detail::resting_pose(*physics_, body, Rz * R0, c.x(), c.y(), detail::Footprint::Centre, 0.004);
    } else if (ev.action == "cover") {
      const Vec3 c = detail::world_bounds(scene_.bodies[other], physics_->pose(other)).center();
      const Mat3 flip = Eigen::AngleAxisd(M_PI, Vec3::UnitX()).toRotationMatrix();
      Pd = detail::resting_pose(*physics_, body, Rz * flip * R0, c.x(), c.y(), detail::Footprint::Corners, 0.003);
    } else {
      Pd = detail::resting_pose(*physics_, body, Rz * R0, ev.to->x(), ev.to->y(), detail::Footprint::CentreAndCorners,
                                ev.action == "move" ? 0.002 : 0.004);
    }
    // Under a roof (a shelf board) the object goes in sideways through a free side.
    const Eigen::AlignedBox3d boxd = detail::world_bounds(body, Pd);
    const Vec3 cd = boxd.center();
    const bool roofed = !physics_->ray_test_all(Vec3(cd.x(), cd.y(), boxd.max().z() + 0.002), Vec3(cd.x(), cd.y(), 2.0)).empty();
    std::optional<Vec3> side;
    double entry = 0;  // height over the rest pose at which the object goes in sideways
    if (roofed) {
      // At the rest height first; where walls close every side there (a cabinet with a low front
      // board), higher up, over the board and under the roof.
      const double roof = physics_->ray_test(Vec3(cd.x(), cd.y(), boxd.max().z() + 0.002), Vec3(cd.x(), cd.y(), 2.0))->point.z();
      for (double dz = 0; !side && boxd.max().z() + dz + 0.01 < roof; dz += 0.02) {
        // At the rest height the rays of before (centre, 0.4 of the height up); higher up the
        // object's top and bottom with 5 mm to spare, and the drop to the rest pose free.
        const Vec3 c = cd + Vec3(0, 0, dz), half(0, 0, 0.5 * boxd.sizes().z() + 0.005);
        if (dz > 0 && physics_->ray_test(c + half, cd)) continue;
        for (const Vec3& dir : {Vec3(0, -1, 0), Vec3(0, 1, 0), Vec3(-1, 0, 0), Vec3(1, 0, 0)}) {
          const Vec3 out = c + 0.3 * dir;
          const Vec3 hi = dz > 0 ? half : Vec3(0, 0, 0.4 * boxd.sizes().z());
          const bool path_free = !physics_->ray_test(c, out) && !physics_->ray_test(c + hi, out + hi) &&
                                 (dz == 0 || !physics_->ray_test(c - half, out - half));
          const bool open_above = physics_->ray_test_all(Vec3(out.x(), out.y(), boxd.max().z() + dz + 0.002), Vec3(out.x(), out.y(), 2.0)).empty();
          if (path_free && open_above) {
            side = 0.3 * dir;
            entry = dz;
            break;
          }
        }
      }
    }
    // Carry above everything else so the path is free; when the object goes in higher up under a
    // roof (a cabinet), above what lies along its way to the entry only, so it is not carried
    // over the roof and out of the camera's view.
    double top = 0;
    const Vec3 from_xy(box0.center().x(), box0.center().y(), 0), to_xy(cd.x() + (side ? side->x() : 0), cd.y() + (side ? side->y() : 0), 0);
    const double reach = 0.5 * std::hypot(box0.sizes().x(), box0.sizes().y()) + 0.05;
    for (std::size_t b = 0; b < scene_.bodies.size(); ++b)
      if (static_cast<int>(b) != obj && b != 0) {
        const Eigen::AlignedBox3d bb = detail::world_bounds(scene_.bodies[b], physics_->pose(static_cast<int>(b)));
        if (entry > 0 && !segment_meets_box_xy(from_xy, to_xy, bb, reach)) continue;
        top = std::max(top, bb.max().z());
      }
    const double lift_dz = ev.action == "move" ? 0.015 : std::max(0.06, top + 0.04 - box0.min().z());

    // While carrying, the object follows key poses and the hand sits on top of it.
    auto hand_on = [&](const Pose& O) {
      const Eigen::AlignedBox3d b = detail::world_bounds(body, O);
      return hand_at(Vec3(b.center().x(), b.center().y(), b.max().z() + 0.003), yaw);
    };
    Pose O_lift = P0;
    O_lift.translation().z() += lift_dz;
    Pose O_above = Pd;
    O_above.translation().z() = std::max(Pd.translation().z(), P0.translation().z()) + lift_dz;
    const Pose H_grasp = hand_at(grasp, yaw);
    const Pose H_rest = hand_at(Vec3(far_x + 0.05, 0.6 * grasp.y(), 0.3), yaw);
    Pose H_pre = H_grasp;
    H_pre.translation().z() += 0.1;

    auto move_hand = [&](const Pose& from, const Pose& to, double seconds) {
      const int n = frames_for(seconds);
      for (int k = 1; k <= n; ++k) {
        hand = interpolate(from, to, smooth(static_cast<double>(k) / n));
        physics_->step(dt);
        emit();
      }
    };
    auto carry = [&](const Pose& from, const Pose& to, double seconds) {
      const int n = frames_for(seconds);
      for (int k = 1; k <= n; ++k) {
        const Pose O = interpolate(from, to, smooth(static_cast<double>(k) / n));
        physics_->set_pose(obj, O);
        hand = hand_on(O);
        physics_->step(dt);
        emit();
      }
    };
    hand_visible = true;
    move_hand(H_rest, H_pre, 0.5);
    move_hand(H_pre, H_grasp, 0.25);
    carry(P0, O_lift, 0.3);
    if (side) {
      Pose O_in = Pd;
      O_in.translation().z() += entry;
      Pose O_side = O_in;
      O_side.translation() += *side;
      Pose O_side_up = O_side;
      O_side_up.translation().z() = std::max(O_above.translation().z(), O_side.translation().z());
      carry(O_lift, O_side_up, 0.6);
      carry(O_side_up, O_side, 0.3);
      if (entry > 0) {
        carry(O_side, O_in, 0.4);
        carry(O_in, Pd, 0.3);
      } else {
        carry(O_side, Pd, 0.4);
      }
    } else {
      carry(O_lift, O_above, 0.6);
      carry(O_above, Pd, 0.3);
    }
    physics_->release(obj, Pd);
    Pose H_up = hand;
    H_up.translation().z() += 0.08;
    move_hand(hand, H_up, 0.2);
    move_hand(H_up, H_rest, 0.35);
    hand_visible = false;
    physics_->settle(3.0);  // anything still moving comes to rest before the next event
    logged.t_end = now();
    h.events.push_back(logged);
    current_event = -1;
  }
  for (int i = 0, n = frames_for(opt.still_after * speed); i < n; ++i) emit(i + 1 == n);
  finish();
  return h;
}

}  // namespace bcse::world
