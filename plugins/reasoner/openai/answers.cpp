#include "answers.hpp"

#include <algorithm>
#include <cmath>

namespace bcse::reasoner_openai {

using nlohmann::json;

Convention parse_convention(const std::string& name) {
  if (name == "grid1000") return Convention::Grid1000;
  if (name == "pixels") return Convention::Pixels;
  if (name == "unit") return Convention::Unit;
  throw std::invalid_argument("reasoner.openai: coordinates must be grid1000, pixels or unit, not '" + name + "'");
}

std::string describe(Convention c, int w, int h) {
  switch (c) {
    case Convention::Grid1000: return "on a 0-1000 grid over the image (0,0 top left, 1000,1000 bottom right)";
    case Convention::Pixels:
      return "in pixels of the image (" + std::to_string(w) + " x " + std::to_string(h) + ", 0,0 top left)";
    case Convention::Unit: return "as fractions 0-1 of the image width and height (0,0 top left)";
  }
  return {};
}

json extract_json(const std::string& content) {
  const auto a = content.find('{'), b = content.rfind('}');
  if (a == std::string::npos || b == std::string::npos || b < a) throw BadAnswer("the answer holds no JSON object");
  try {
    return json::parse(content.substr(a, b - a + 1));
  } catch (const json::parse_error& e) {
    throw BadAnswer(std::string("the answer is not valid JSON (") + e.what() + ")");
  }
}

namespace {

const json& field(const json& j, const char* name) {
  if (!j.is_object() || !j.contains(name)) throw BadAnswer(std::string("the answer has no \"") + name + "\"");
  return j.at(name);
}
std::string text(const json& j, const char* name, bool required) {
  if (!j.contains(name) || j.at(name).is_null()) {
    if (required) throw BadAnswer(std::string("the answer has no \"") + name + "\"");
    return {};
  }
  if (!j.at(name).is_string()) throw BadAnswer(std::string("\"") + name + "\" must be a string");
  const std::string s = j.at(name).get<std::string>();
  if (required && s.empty()) throw BadAnswer(std::string("\"") + name + "\" is empty");
  return s;
}
bool flag(const json& j, const char* name) {
  const json& v = field(j, name);
  if (!v.is_boolean()) throw BadAnswer(std::string("\"") + name + "\" must be true or false");
  return v.get<bool>();
}
std::vector<double> numbers(const json& j, const char* name, std::size_t n) {
  const json& v = field(j, name);
  if (!v.is_array() || v.size() != n)
    throw BadAnswer(std::string("\"") + name + "\" must be a list of " + std::to_string(n) + " numbers");
  std::vector<double> out;
  for (const auto& x : v) {
    if (!x.is_number()) throw BadAnswer(std::string("\"") + name + "\" must hold numbers only");
    out.push_back(x.get<double>());
  }
  return out;
}
double limit(Convention c, const EncodedImage& s, bool x) {
  return c == Convention::Grid1000 ? 1000.0 : c == Convention::Unit ? 1.0 : double(x ? s.width : s.height);
}
void in_range(double v, double hi, const char* what) {
  if (!std::isfinite(v) || v < 0 || v > hi * 1.02)  // 2% slack for models that round past the edge
    throw BadAnswer(std::string(what) + " coordinate " + std::to_string(v) + " is outside 0-" + std::to_string(hi));
}

}  // namespace

Pixel to_full_image(double x, double y, Convention c, const EncodedImage& s) {
  const double fx = std::clamp(x / limit(c, s, true), 0.0, 1.0), fy = std::clamp(y / limit(c, s, false), 0.0, 1.0);
  return {s.crop.x + fx * s.crop.w, s.crop.y + fy * s.crop.h};
}

EventRecord parse_record(const json& j) {
  const json& ev = field(j, "events");
  if (!ev.is_array()) throw BadAnswer("\"events\" must be a list");
  EventRecord out;
  for (const auto& e : ev) {
    if (!e.is_object()) throw BadAnswer("each event must be an object");
    Event x;
    x.action = text(e, "action", true);
    x.object = text(e, "object", true);
    x.other = text(e, "other", false);
    for (auto [name, dst] : {std::pair{"t_start", &x.t_start}, std::pair{"t_end", &x.t_end}}) {
      if (!e.contains(name) || e.at(name).is_null()) continue;
      if (!e.at(name).is_number()) throw BadAnswer(std::string("\"") + name + "\" must be a number of seconds");
      *dst = e.at(name).get<double>();
    }
    out.push_back(std::move(x));
  }
  return out;
}

Selection parse_select(const json& j) {
  if (!j.is_object()) throw BadAnswer("the answer must be a JSON object");
  return {text(j, "target", true), text(j, "cue", false)};
}

std::optional<Box2D> parse_locate(const json& j, Convention c, const EncodedImage& s) {
  if (!flag(j, "found")) return std::nullopt;
  const auto b = numbers(j, "box", 4);
  in_range(b[0], limit(c, s, true), "box x"), in_range(b[2], limit(c, s, true), "box x");
  in_range(b[1], limit(c, s, false), "box y"), in_range(b[3], limit(c, s, false), "box y");
  if (!(b[2] > b[0] && b[3] > b[1])) throw BadAnswer("the box must have x0 < x1 and y0 < y1");
  const Pixel p0 = to_full_image(b[0], b[1], c, s), p1 = to_full_image(b[2], b[3], c, s);
  return Box2D{p0.u, p0.v, p1.u, p1.v};
}

std::optional<Pixel> parse_point(const json& j, Convention c, const EncodedImage& s) {
  if (!flag(j, "visible")) return std::nullopt;
  const auto p = numbers(j, "point", 2);
  in_range(p[0], limit(c, s, true), "point x"), in_range(p[1], limit(c, s, false), "point y");
  Pixel px = to_full_image(p[0], p[1], c, s);
  px.u = std::min(px.u, s.crop.x + s.crop.w - 0.5), px.v = std::min(px.v, s.crop.y + s.crop.h - 0.5);
  return px;
}

bool parse_verify(const json& j) { return flag(j, "match"); }

json answer_schema(const std::string& op) {
  const json num = {{"type", "number"}}, str = {{"type", "string"}}, boolean = {{"type", "boolean"}};
  auto list = [&](int n) { return json{{"type", "array"}, {"items", num}, {"minItems", n}, {"maxItems", n}}; };
  auto object = [](json props, std::vector<std::string> req) {
    return json{{"type", "object"}, {"properties", std::move(props)}, {"required", std::move(req)},
                {"additionalProperties", false}};
  };
  if (op == "record")
    return object({{"events", {{"type", "array"},
                               {"items", object({{"action", str}, {"object", str}, {"other", str}, {"t_start", num},
                                                 {"t_end", num}},
                                                {"action", "object", "other", "t_start", "t_end"})}}}},
                  {"events"});
  if (op == "select") return object({{"target", str}, {"cue", str}}, {"target", "cue"});
  if (op == "locate") return object({{"found", boolean}, {"box", list(4)}}, {"found", "box"});
  if (op == "point") return object({{"visible", boolean}, {"point", list(2)}}, {"visible", "point"});
  if (op == "verify") return object({{"match", boolean}}, {"match"});
  throw std::logic_error("no answer schema for op " + op);
}

}  // namespace bcse::reasoner_openai
