// The list types a program may iterate with `for` and measure with len():
// each with its element type. Elements are copies, so a body cannot change
// the list it walks.
#include "bcse/framework/expr.hpp"
#include "bcse/roles/tracker.hpp"
#include "bcse/value.hpp"

#include <stdexcept>

namespace bcse {

namespace {

struct ListKind {
  const char* list;
  const char* element;
  std::size_t (*size)(const Value&);
  Value (*at)(const Value&, std::size_t);
};

template <typename L, typename E>
ListKind vector_kind() {
  return {ValueType<L>::name.data(), ValueType<E>::name.data(),
          [](const Value& v) { return v.as<L>().size(); },
          [](const Value& v, std::size_t i) { return Value::make<E>(v.as<L>().at(i)); }};
}

const std::vector<ListKind>& kinds() {
  static const std::vector<ListKind> k = {
      vector_kind<ViewList, ViewCandidate>(),
      vector_kind<PixelList, Pixel>(),
      vector_kind<GraspList, Grasp>(),
      {"Video", "RgbdFrame", [](const Value& v) { return v.as<Video>().frames.size(); },
       [](const Value& v, std::size_t i) { return Value::make<RgbdFrame>(*v.as<Video>().frames.at(i)); }},
      {"Track3D", "Point3", [](const Value& v) { return v.as<Track3D>().points.size(); },
       [](const Value& v, std::size_t i) { return Value::make<Vec3>(v.as<Track3D>().points.at(i)); }},
      {"PixelTracks", "PixelList", [](const Value& v) { return v.as<PixelTracks>().tracks.size(); },
       [](const Value& v, std::size_t i) { return Value::make<PixelList>(v.as<PixelTracks>().tracks.at(i)); }},
  };
  return k;
}

const ListKind* find(const std::string& type) {
  for (const auto& k : kinds())
    if (type == k.list) return &k;
  return nullptr;
}

}  // namespace

std::string list_element_type(const std::string& list_type) {
  const ListKind* k = find(list_type);
  return k ? k->element : "";
}

std::size_t list_size(const Value& list) {
  const ListKind* k = find(list.type());
  if (!k) throw std::runtime_error("value of type " + list.type() + " is not a list");
  return k->size(list);
}

Value list_element(const Value& list, std::size_t index) {
  const ListKind* k = find(list.type());
  if (!k) throw std::runtime_error("value of type " + list.type() + " is not a list");
  return k->at(list, index);
}

std::vector<std::string> list_types() {
  std::vector<std::string> out;
  for (const auto& k : kinds()) out.push_back(k.list);
  return out;
}

}  // namespace bcse
