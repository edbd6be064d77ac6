// Values that flow between program steps, typed by name.
//
// A Value is a shared pointer plus a type name. Type checks compare names, not
// typeinfo, so they hold across shared objects whatever their visibility.
#pragma once

#include "bcse/export.hpp"
#include "bcse/types.hpp"

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace bcse {

/// Maps a C++ type to the name used in port declarations and pipeline errors.
/// Plugins add their own types with BCSE_VALUE_TYPE(T, "name").
template <typename T>
struct ValueType;

#define BCSE_VALUE_TYPE(T, NAME)                  \
  template <>                                     \
  struct bcse::ValueType<T> {                     \
    static constexpr std::string_view name = NAME; \
  }

class BCSE_API Value {
 public:
  Value() = default;

  template <typename T>
  static Value make(T v) {
    return Value(std::string(ValueType<T>::name), std::make_shared<T>(std::move(v)));
  }
  /// Wraps an object that stages share and may mutate (a map, a belief).
  template <typename T>
  static Value share(std::shared_ptr<T> p) {
    return Value(std::string(ValueType<T>::name), std::move(p));
  }

  const std::string& type() const { return type_; }
  bool empty() const { return !ptr_; }

  template <typename T>
  bool is() const {
    return ptr_ && type_ == ValueType<T>::name;
  }
  template <typename T>
  const T& as() const {
    check(ValueType<T>::name);
    return *static_cast<const T*>(ptr_.get());
  }
  template <typename T>
  T& mut() const {
    check(ValueType<T>::name);
    return *static_cast<T*>(ptr_.get());
  }

 private:
  Value(std::string type, std::shared_ptr<void> p) : type_(std::move(type)), ptr_(std::move(p)) {}
  void check(std::string_view wanted) const;  // throws std::logic_error naming both types

  std::string type_;
  std::shared_ptr<void> ptr_;
};

class Map;
struct Belief;
struct PixelTracks;
using PixelList = std::vector<Pixel>;

}  // namespace bcse

BCSE_VALUE_TYPE(bool, "bool");
BCSE_VALUE_TYPE(std::int64_t, "int");
BCSE_VALUE_TYPE(double, "double");
BCSE_VALUE_TYPE(std::string, "string");
BCSE_VALUE_TYPE(bcse::Pose, "Pose");
BCSE_VALUE_TYPE(bcse::Vec3, "Point3");
BCSE_VALUE_TYPE(bcse::RgbdFrame, "RgbdFrame");
BCSE_VALUE_TYPE(bcse::Video, "Video");
BCSE_VALUE_TYPE(bcse::MaskImage, "MaskImage");
BCSE_VALUE_TYPE(bcse::Pixel, "Pixel");
BCSE_VALUE_TYPE(bcse::Box2D, "Box2D");
BCSE_VALUE_TYPE(bcse::OrientedBox3, "OrientedBox3");
BCSE_VALUE_TYPE(bcse::Track3D, "Track3D");
BCSE_VALUE_TYPE(bcse::EventRecord, "EventRecord");
BCSE_VALUE_TYPE(bcse::Grasp, "Grasp");
BCSE_VALUE_TYPE(bcse::GraspList, "GraspList");
BCSE_VALUE_TYPE(bcse::ViewCandidate, "ViewCandidate");
BCSE_VALUE_TYPE(bcse::ViewList, "ViewList");
BCSE_VALUE_TYPE(bcse::JointVector, "JointVector");
BCSE_VALUE_TYPE(bcse::Map, "Map");
BCSE_VALUE_TYPE(bcse::Belief, "Belief");
BCSE_VALUE_TYPE(bcse::PixelTracks, "PixelTracks");
BCSE_VALUE_TYPE(bcse::PixelList, "PixelList");
