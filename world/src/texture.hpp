// Procedural solid textures: albedo from a body-frame point, deterministic, no image files.
#pragma once

#include <bcse/world/scene.hpp>

#include <Eigen/Core>

namespace bcse::world::detail {

/// Albedo in [0,1]^3 at body-frame point p.
Eigen::Vector3f albedo(const Material& m, const Eigen::Vector3f& p);

}  // namespace bcse::world::detail
