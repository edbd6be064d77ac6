// Body types of the scene file expanded into named parts of primitives.
#pragma once

#include <bcse/world/scene.hpp>

#include <memory>
#include <string>
#include <vector>

namespace bcse::world::detail {

/// Shape parameters as read from the file; each type uses the ones it needs.
struct ShapeSpec {
  Vec3 size = Vec3::Zero();
  double radius = 0, height = 0, thickness = 0, length = 0;
  int levels = 1;
  bool back = false;
  std::shared_ptr<const TriangleMesh> mesh;
};

/// Types for objects and for occluders.
const std::vector<std::string>& object_types();
const std::vector<std::string>& occluder_types();
/// Parameters a type requires (besides the common keys), e.g. {"radius", "height"}.
std::vector<std::string> required_params(const std::string& type);

/// Expands a type into parts; sets `container` for open-top shapes.
std::vector<Part> build_parts(const std::string& type, const ShapeSpec& s, const Material& m, bool& container);
/// A single primitive part of the given shape (box, cylinder, sphere, capsule, tube, mesh).
Primitive make_primitive(const std::string& shape, const ShapeSpec& s);

}  // namespace bcse::world::detail
