// What an event script should have done, checked against a played history.
#pragma once

#include <bcse/world/world.hpp>

#include <algorithm>
#include <string>
#include <vector>

namespace bcse::world::test {

/// Problems with the final state of `h` given the script of `s`; empty when every event took effect.
inline std::vector<std::string> event_outcome_problems(const Scene& s, const History& h) {
  std::vector<std::string> out;
  if (h.events.size() != s.events.size()) out.push_back("logged " + std::to_string(h.events.size()) + " events");
  const auto& fin = h.truth.back().poses;
  auto bounds = [&](int i) {
    const Eigen::AlignedBox3d local = s.bodies[i].local_bounds();
    Eigen::AlignedBox3d b;
    for (int k = 0; k < 8; ++k) b.extend(fin[i] * local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)));
    return b;
  };
  // Only the last event that touches an object decides where it must be.
  for (std::size_t e = 0; e < s.events.size(); ++e) {
    const EventSpec& ev = s.events[e];
    bool later = false;
    for (std::size_t f = e + 1; f < s.events.size(); ++f)
      later |= s.events[f].object == ev.object || s.events[f].other == ev.object;
    if (later) continue;
    const int o = s.find(ev.object);
    const Vec3 p = fin[o].translation();
    const std::string tag = ev.action + " " + ev.object + ": ";
    if (ev.to) {
      if ((p.head<2>() - *ev.to).norm() > 0.03) out.push_back(tag + "ended " + std::to_string((p.head<2>() - *ev.to).norm()) + " m from its destination");
    }
    if (ev.action == "put_into") {
      const auto c = bounds(s.find(ev.other));
      const auto b = bounds(o);
      if (!(b.center().x() > c.min().x() && b.center().x() < c.max().x() && b.center().y() > c.min().y() &&
            b.center().y() < c.max().y() && b.min().z() < c.max().z()))
        out.push_back(tag + "is not inside " + ev.other);
    }
    if (ev.action == "take_out") {
      const auto c = bounds(s.find(ev.other));
      if (c.contains(bounds(o).center())) out.push_back(tag + "is still in " + ev.other);
    }
    if (ev.action == "cover") {
      const auto cover = bounds(o);
      const Vec3 q = bounds(s.find(ev.other)).center();
      if (!(q.x() > cover.min().x() && q.x() < cover.max().x() && q.y() > cover.min().y() && q.y() < cover.max().y()))
        out.push_back(tag + "does not cover " + ev.other);
      if (fin[o].linear()(2, 2) > -0.9) out.push_back(tag + "is not upside down");
    }
  }
  // Nothing fell off the table or sank into it (lowest render vertex).
  for (std::size_t i = 1; i < s.bodies.size(); ++i) {
    double low = 1e9;
    for (const auto& v : s.bodies[i].mesh(16).vertices) low = std::min(low, (fin[i] * v.cast<double>()).z());
    if (low < -0.004) out.push_back(s.bodies[i].name + " is " + std::to_string(-low) + " m below the table top");
  }
  return out;
}

}  // namespace bcse::world::test
