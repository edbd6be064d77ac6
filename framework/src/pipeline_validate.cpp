// Load-time checks of a parsed pipeline: plugins, params, ports, value types
// and the dataflow of the program. Every problem is reported, each with its place.
#include "bcse/framework/pipeline.hpp"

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

namespace {

// Values known on entry to a step: written on every path (definite) or on some (maybe).
struct Flow {
  std::set<std::string> definite;
  std::set<std::string> maybe;
};

class ProgramChecker {
 public:
  ProgramChecker(Pipeline& p, Diagnostics& d) : p_(p), d_(d) {}

  void run() {
    collect_types(p_.program);
    Flow f;
    f.definite.insert("instruction");  // given by the episode
    f = flow(p_.program, f);
    if (p_.success) {
      check_cond(*p_.success, f, "result 'success'");
    } else {
      d_.error({p_.file.string(), 1, 1}, "pipeline has no 'result: success: VALUE', the bool that says an episode succeeded");
    }
    if (p_.cause) {
      const Condition& c = *p_.cause;
      if (!f.definite.count(c.value) && !f.maybe.count(c.value) && !unresolved_)
        d_.error(c.loc, "result 'cause' names value '" + c.value + "', which the program never writes" +
                            did_you_mean(c.value, all_values()));
      auto it = types_.find(c.value);
      if (it != types_.end() && it->second != "string")
        d_.error(c.loc, "result 'cause' needs a string value, but '" + c.value + "' is " + it->second);
    }
    for (const auto& [name, loc] : p_.record)
      if (!f.definite.count(name) && !f.maybe.count(name) && !unresolved_)
        d_.error(loc, "recorded value '" + name + "' is never written by the program" + did_you_mean(name, all_values()));
    p_.value_types = types_;
  }

 private:
  const OpSpec* op_of(Step& s) {
    const StageDecl* st = p_.stage(s.stage);
    if (!st || !st->type) return nullptr;
    for (const auto& op : st->type->spec.ops)
      if (op.name == s.op) return &op;
    return nullptr;
  }

  // Pass 1: every value's type from its writers, and port/op checks.
  void collect_types(std::vector<Step>& steps) {
    for (auto& s : steps) {
      if (s.kind != Step::Kind::Call) {
        if (s.kind == Step::Kind::Loop) {
          if (s.loop_name.empty()) d_.error(s.loc, "loop has no name; write 'loop: NAME'");
          else if (p_.stage(s.loop_name)) d_.error(s.loc, "loop name '" + s.loop_name + "' is also a stage name");
          else if (!loop_names_.insert(s.loop_name).second) d_.error(s.loc, "loop name '" + s.loop_name + "' is used twice");
        }
        collect_types(s.then_steps);
        collect_types(s.else_steps);
        continue;
      }
      if (s.stage.empty()) continue;  // parse error already reported
      const StageDecl* st = p_.stage(s.stage);
      if (!st) {
        std::vector<std::string> names;
        for (const auto& x : p_.stages) names.push_back(x.name);
        d_.error(s.stage_loc, "call to unknown stage '" + s.stage + "'" + did_you_mean(s.stage, names));
        unresolved_ = true;
        continue;
      }
      if (!st->type) {  // unknown plugin already reported
        unresolved_ = true;
        continue;
      }
      const OpSpec* op = op_of(s);
      if (!op) {
        std::vector<std::string> ops;
        for (const auto& o : st->type->spec.ops) ops.push_back(o.name);
        std::string list;
        for (const auto& o : ops) list += (list.empty() ? "" : ", ") + o;
        d_.error(s.stage_loc, "stage '" + s.stage + "' (" + st->plugin + ") has no op '" + s.op + "'" +
                                  did_you_mean(s.op, ops) + "; expected one of " + list);
        unresolved_ = true;
        continue;
      }
      check_bindings(s, *op, s.in, PortDir::In);
      check_bindings(s, *op, s.out, PortDir::Out);
      // Unbound ports take the value of their own name.
      for (const auto& port : op->ports) {
        auto& list = port.dir == PortDir::In ? s.in : s.out;
        bool bound = std::any_of(list.begin(), list.end(), [&](const Binding& b) { return b.port == port.name; });
        if (!bound && !(port.dir == PortDir::In && port.optional)) list.push_back({port.name, port.name, s.stage_loc, true});
      }
      for (const auto& b : s.out) {
        const PortSpec* port = find_port(*op, b.port);
        if (!port) continue;
        auto [it, fresh] = types_.emplace(b.value, port->type);
        if (fresh) {
          writer_loc_[b.value] = b.loc;
        } else if (it->second != port->type) {
          d_.error(b.loc, "value '" + b.value + "' is written here as " + port->type + " by " + s.stage + "." + s.op +
                              "." + b.port + ", but as " + it->second + " at " + writer_loc_[b.value].str());
        }
      }
    }
  }

  static const PortSpec* find_port(const OpSpec& op, const std::string& name) {
    for (const auto& p : op.ports)
      if (p.name == name) return &p;
    return nullptr;
  }

  void check_bindings(const Step& s, const OpSpec& op, const std::vector<Binding>& list, PortDir dir) {
    std::vector<std::string> names;
    for (const auto& p : op.ports)
      if (p.dir == dir) names.push_back(p.name);
    for (const auto& b : list) {
      const PortSpec* port = find_port(op, b.port);
      if (port && port->dir == dir) continue;
      std::string kind = dir == PortDir::In ? "input" : "output";
      std::string list_s;
      for (const auto& n : names) list_s += (list_s.empty() ? "" : ", ") + n;
      if (port)
        d_.error(b.loc, "port '" + b.port + "' of " + s.stage + "." + s.op + " is an " +
                            (dir == PortDir::In ? "output" : "input") + ", not an " + kind);
      else
        d_.error(b.loc, "unknown " + kind + " port '" + b.port + "' of " + s.stage + "." + s.op +
                            did_you_mean(b.port, names) + (names.empty() ? "; it has none" : "; expected one of " + list_s));
    }
  }

  std::vector<std::string> all_values() const {
    std::vector<std::string> out;
    for (const auto& [k, v] : types_) out.push_back(k);
    return out;
  }

  void check_read(const std::string& value, const Loc& loc, const Flow& f, const std::string& what) {
    if (f.definite.count(value)) return;
    // A call that could not be resolved may have written it: its error is enough.
    if (unresolved_ && !types_.count(value)) return;
    if (f.maybe.count(value)) {
      d_.error(loc, what + " reads value '" + value + "', which is not written on every path before it "
                                                        "(written only inside a branch or loop)");
    } else if (!types_.count(value)) {
      d_.error(loc, what + " reads value '" + value + "', which no step writes" + did_you_mean(value, all_values()));
    } else {
      d_.error(loc, what + " reads value '" + value + "' before any step has written it (first written at " +
                        writer_loc_[value].str() + ")");
    }
  }

  void check_cond(const Condition& c, const Flow& f, const std::string& what) {
    if (c.value.empty()) return;
    check_read(c.value, c.loc, f, what);
    auto it = types_.find(c.value);
    if (it != types_.end() && it->second != "bool")
      d_.error(c.loc, what + " needs a bool value, but '" + c.value + "' is " + it->second);
  }

  Flow flow(std::vector<Step>& steps, Flow f) {
    for (auto& s : steps) {
      switch (s.kind) {
        case Step::Kind::Call: {
          const OpSpec* op = op_of(s);
          if (!op) break;
          for (const auto& b : s.in) {
            const PortSpec* port = find_port(*op, b.port);
            if (!port || port->dir != PortDir::In) continue;
            std::string what = "port '" + b.port + "' of " + s.stage + "." + s.op;
            if (b.implicit && !f.definite.count(b.value) && !f.maybe.count(b.value) && !types_.count(b.value)) {
              d_.error(s.stage_loc, "required input port '" + b.port + "' (" + port->type + ") of " + s.stage + "." +
                                        s.op + " is not bound, and no value named '" + b.value + "' is written");
              continue;
            }
            check_read(b.value, b.loc, f, what);
            auto it = types_.find(b.value);
            if (it != types_.end() && it->second != port->type)
              d_.error(b.loc, "type mismatch: " + what + " takes " + port->type + ", but value '" + b.value + "' is " +
                                  it->second + " (written at " + writer_loc_[b.value].str() + ")");
          }
          for (const auto& b : s.out) {
            f.definite.insert(b.value);
            f.maybe.erase(b.value);
          }
          break;
        }
        case Step::Kind::If: {
          check_cond(s.cond, f, "'if'");
          Flow a = flow(s.then_steps, f), b = flow(s.else_steps, f);
          Flow out;
          for (const auto& v : a.definite) (b.definite.count(v) ? out.definite : out.maybe).insert(v);
          for (const auto& v : b.definite)
            if (!a.definite.count(v)) out.maybe.insert(v);
          out.maybe.insert(a.maybe.begin(), a.maybe.end());
          out.maybe.insert(b.maybe.begin(), b.maybe.end());
          f = out;
          break;
        }
        case Step::Kind::Loop: {
          // The body runs at least once (budget >= 1); later iterations see its writes.
          Flow first = flow(s.then_steps, f);
          check_cond(s.cond, first, "'until' of loop '" + s.loop_name + "'");
          f = first;
          break;
        }
      }
    }
    return f;
  }

  Pipeline& p_;
  Diagnostics& d_;
  std::map<std::string, std::string> types_;
  std::map<std::string, Loc> writer_loc_;
  std::set<std::string> loop_names_;
  bool unresolved_ = false;
};

}  // namespace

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
  ProgramChecker(p, d).run();
  if (!d.empty()) throw LoadError(std::move(d));
}

}  // namespace bcse
