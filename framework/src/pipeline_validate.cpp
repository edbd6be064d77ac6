// Load-time checks of a parsed pipeline: plugins, params, ports, value types
// and the dataflow of the program. Every problem is reported, each with its place.
#include "bcse/framework/pipeline.hpp"
#include "program_check.hpp"

#include <charconv>
#include <cmath>
#include <set>

namespace bcse {
namespace fs = std::filesystem;

namespace {

std::vector<std::string> keys_of(const std::vector<ParamSpec>& ps) {
  std::vector<std::string> out;
  for (const auto& p : ps) out.push_back(p.name);
  return out;
}

std::optional<double> parse_number(const RawValue& r, bool integer) {
  if (r.kind != RawValue::Kind::Scalar || r.quoted || r.scalar.empty()) return std::nullopt;
  const char* b = r.scalar.data();
  const char* e = b + r.scalar.size();
  if (integer) {
    std::int64_t v = 0;
    auto res = std::from_chars(b, e, v);
    if (res.ec != std::errc() || res.ptr != e) return std::nullopt;
    return static_cast<double>(v);
  }
  double v = 0;
  auto res = std::from_chars(b, e, v);
  if (res.ec != std::errc() || res.ptr != e || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string fmt_num(double v) {
  std::string s = std::to_string(v);
  s.erase(s.find_last_not_of('0') + 1);
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

bool in_range(const ParamSpec& spec, double v, const Loc& loc, const std::string& what, Diagnostics& d) {
  if ((spec.min && v < *spec.min) || (spec.max && v > *spec.max)) {
    std::string range = "[" + (spec.min ? fmt_num(*spec.min) : "-inf") + ", " + (spec.max ? fmt_num(*spec.max) : "inf") + "]";
    d.error(loc, what + " = " + fmt_num(v) + " is out of range, expected a value in " + range);
    return false;
  }
  return true;
}

std::optional<ParamValue> convert(const ParamSpec& spec, const RawValue& r, const std::string& what, Diagnostics& d) {
  const std::string expected = std::string("expected ") + to_string(spec.type);
  auto scalar_text = [&]() -> std::string { return r.kind == RawValue::Kind::Scalar ? "'" + r.scalar + "'" : "a list or mapping"; };
  switch (spec.type) {
    case ParamType::Bool:
      if (r.kind == RawValue::Kind::Scalar && !r.quoted) {
        if (r.scalar == "true" || r.scalar == "True") return ParamValue{true};
        if (r.scalar == "false" || r.scalar == "False") return ParamValue{false};
      }
      d.error(r.loc, what + " has the wrong type: got " + scalar_text() + ", expected bool (true or false)");
      return std::nullopt;
    case ParamType::Int: {
      auto v = parse_number(r, true);
      if (!v) {
        d.error(r.loc, what + " has the wrong type: got " + scalar_text() + ", " + expected);
        return std::nullopt;
      }
      if (!in_range(spec, *v, r.loc, what, d)) return std::nullopt;
      return ParamValue{static_cast<std::int64_t>(*v)};
    }
    case ParamType::Double: {
      auto v = parse_number(r, false);
      if (!v) {
        d.error(r.loc, what + " has the wrong type: got " + scalar_text() + ", expected a number");
        return std::nullopt;
      }
      if (!in_range(spec, *v, r.loc, what, d)) return std::nullopt;
      return ParamValue{*v};
    }
    case ParamType::String:
    case ParamType::Path: {
      if (r.kind != RawValue::Kind::Scalar) {
        d.error(r.loc, what + " has the wrong type: got " + scalar_text() + ", " + expected);
        return std::nullopt;
      }
      if (!spec.choices.empty() && std::find(spec.choices.begin(), spec.choices.end(), r.scalar) == spec.choices.end()) {
        std::string list;
        for (const auto& c : spec.choices) list += (list.empty() ? "" : ", ") + c;
        d.error(r.loc, what + " = '" + r.scalar + "' is not allowed" + did_you_mean(r.scalar, spec.choices) +
                           "; expected one of " + list);
        return std::nullopt;
      }
      if (spec.type == ParamType::Path && !r.scalar.empty() && fs::path(r.scalar).is_relative())
        return ParamValue{(r.base_dir / r.scalar).lexically_normal().string()};
      return ParamValue{r.scalar};
    }
    case ParamType::DoubleList: {
      if (r.kind != RawValue::Kind::List) {
        d.error(r.loc, what + " has the wrong type: got " + scalar_text() + ", expected a list of numbers");
        return std::nullopt;
      }
      if (spec.length && r.items.size() != *spec.length) {
        d.error(r.loc, what + " has " + std::to_string(r.items.size()) + (r.items.size() == 1 ? " value" : " values") +
                           ", expected exactly " + std::to_string(*spec.length));
        return std::nullopt;
      }
      std::vector<double> out;
      bool ok = true;
      for (size_t i = 0; i < r.items.size(); ++i) {
        auto v = parse_number(r.items[i], false);
        if (!v) {
          d.error(r.items[i].loc, what + "[" + std::to_string(i) + "] is not a number");
          ok = false;
        } else if (!in_range(spec, *v, r.items[i].loc, what + "[" + std::to_string(i) + "]", d)) {
          ok = false;
        } else {
          out.push_back(*v);
        }
      }
      return ok ? std::optional<ParamValue>(out) : std::nullopt;
    }
  }
  return std::nullopt;
}

}  // namespace

void resolve_params(StageDecl& st, Diagnostics& d) {
  const auto& specs = st.type->spec.params;
  std::map<std::string, ParamValue> values;
  for (const auto& spec : specs) values[spec.name] = spec.default_value;
  for (const auto& [name, kv] : st.params) {
    const auto& [key_loc, raw] = kv;
    const std::string& wanted = name;  // clang 14 cannot capture structured bindings
    auto it = std::find_if(specs.begin(), specs.end(), [&](const ParamSpec& s) { return s.name == wanted; });
    if (it == specs.end()) {
      std::string list;
      for (const auto& s : specs) list += (list.empty() ? "" : ", ") + s.name;
      d.error(key_loc, "unknown param '" + name + "' for stage '" + st.name + "' (" + st.plugin + ")" +
                           did_you_mean(name, keys_of(specs)) + (list.empty() ? "; it takes no params" : "; expected one of " + list));
      continue;
    }
    if (auto v = convert(*it, raw, "param '" + st.name + "." + name + "'", d)) values[name] = *v;
  }
  st.resolved = Params(std::move(values));
}

void validate_pipeline(Pipeline& p, const Registry& registry) {
  Diagnostics d = p.override_errors;
  const StageDecl* driver = nullptr;
  for (auto& st : p.stages) {
    st.type = registry.find(st.plugin);
    if (!st.type) {
      d.error(st.plugin_loc, "unknown plugin '" + st.plugin + "' for stage '" + st.name + "'" +
                                 did_you_mean(st.plugin, registry.type_names()) +
                                 "; `bcse plugins` lists the registered ones");
      continue;
    }
    resolve_params(st, d);
    if (st.type->spec.role == "robot_driver") {
      if (driver)
        d.error(st.loc, "stage '" + st.name + "' is a second robot driver (the first is '" + driver->name +
                            "' at " + driver->loc.str() + "); a pipeline drives one robot");
      else
        driver = &st;
    }
  }
  check_program(p, registry, d);
  if (!d.empty()) throw LoadError(std::move(d));
}

}  // namespace bcse
