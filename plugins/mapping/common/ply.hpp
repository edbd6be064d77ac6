// Point clouds as PLY files: binary little-endian float32 x y z (and nx ny nz
// when there are normals). Reads any binary little-endian vertex element whose
// properties are float32, which covers Open3D's and our own files.
#pragma once

#include <bcse/voxel_grid.hpp>

#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace bcse::mapping {

inline void write_ply(const std::filesystem::path& path, const SurfaceCloud& cloud) {
  const bool normals = !cloud.normals.empty();
  if (normals && cloud.normals.size() != cloud.points.size())
    throw std::invalid_argument("write_ply: " + std::to_string(cloud.normals.size()) + " normals for " +
                                std::to_string(cloud.points.size()) + " points");
  std::ofstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot write PLY file '" + path.string() + "'");
  f << "ply\nformat binary_little_endian 1.0\ncomment BeyondCSe map surface\nelement vertex " << cloud.points.size()
    << "\nproperty float x\nproperty float y\nproperty float z\n";
  if (normals) f << "property float nx\nproperty float ny\nproperty float nz\n";
  f << "end_header\n";
  std::vector<float> buf;
  buf.reserve(cloud.points.size() * (normals ? 6 : 3));
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    for (int a = 0; a < 3; ++a) buf.push_back(static_cast<float>(cloud.points[i][a]));
    if (normals)
      for (int a = 0; a < 3; ++a) buf.push_back(static_cast<float>(cloud.normals[i][a]));
  }
  static_assert(std::endian::native == std::endian::little, "PLY writer assumes a little-endian host");
  f.write(reinterpret_cast<const char*>(buf.data()), static_cast<std::streamsize>(buf.size() * sizeof(float)));
  if (!f) throw std::runtime_error("write failed for PLY file '" + path.string() + "'");
}

inline SurfaceCloud read_ply(const std::filesystem::path& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error("cannot open PLY file '" + path.string() + "'");
  const std::string where = "PLY file '" + path.string() + "': ";
  std::string line;
  if (!std::getline(f, line) || line != "ply") throw std::runtime_error(where + "does not start with 'ply'");
  std::size_t count = 0;
  bool in_vertex = false, seen_vertex = false;
  std::vector<std::string> props;
  for (;;) {
    if (!std::getline(f, line)) throw std::runtime_error(where + "header has no 'end_header'");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream s(line);
    std::string key;
    s >> key;
    if (key == "end_header") break;
    if (key == "format") {
      std::string fmt;
      s >> fmt;
      if (fmt != "binary_little_endian") throw std::runtime_error(where + "format '" + fmt + "' is not supported (binary_little_endian only)");
    } else if (key == "element") {
      std::string name;
      std::size_t n = 0;
      s >> name >> n;
      if (seen_vertex) throw std::runtime_error(where + "elements after 'vertex' are not supported");
      in_vertex = name == "vertex";
      if (!in_vertex) throw std::runtime_error(where + "element '" + name + "' before 'vertex' is not supported");
      seen_vertex = true;
      count = n;
    } else if (key == "property" && in_vertex) {
      std::string type, name;
      s >> type >> name;
      if (type != "float" && type != "float32") throw std::runtime_error(where + "vertex property '" + name + "' is " + type + ", expected float");
      props.push_back(name);
    }
  }
  auto find = [&](const char* n) {
    for (std::size_t i = 0; i < props.size(); ++i)
      if (props[i] == n) return static_cast<int>(i);
    return -1;
  };
  const int ix = find("x"), iy = find("y"), iz = find("z"), inx = find("nx"), iny = find("ny"), inz = find("nz");
  if (ix < 0 || iy < 0 || iz < 0) throw std::runtime_error(where + "vertex has no x, y, z properties");
  const bool normals = inx >= 0 && iny >= 0 && inz >= 0;
  std::vector<float> buf(count * props.size());
  f.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(buf.size() * sizeof(float)));
  if (static_cast<std::size_t>(f.gcount()) != buf.size() * sizeof(float))
    throw std::runtime_error(where + "truncated: header promises " + std::to_string(count) + " vertices");
  SurfaceCloud c;
  c.points.resize(count);
  if (normals) c.normals.resize(count);
  const std::size_t k = props.size();
  for (std::size_t i = 0; i < count; ++i) {
    const float* r = &buf[i * k];
    c.points[i] = Vec3(r[ix], r[iy], r[iz]);
    if (normals) c.normals[i] = Vec3(r[inx], r[iny], r[inz]);
  }
  return c;
}

}  // namespace bcse::mapping
