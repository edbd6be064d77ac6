// Load-time checks of the episode program and its sub-programs: ports, value
// types, expressions, the dataflow through branches, loops, `for`, `break` and
// sub-program calls, recursion, and the feature tags of stage inputs.
#include "program_check.hpp"

#include <algorithm>
#include <functional>
#include <set>

namespace bcse {

namespace {

// Values known on entry to a step: written on every path (definite) or on some (maybe).
struct Flow {
  std::set<std::string> definite;
  std::set<std::string> maybe;
  bool dead = false;  ///< after a `break`: what follows in the same list never runs
};

Flow merge(const Flow& a, const Flow& b) {
  if (a.dead) return b;
  if (b.dead) return a;
  Flow out;
  for (const auto& v : a.definite) (b.definite.count(v) ? out.definite : out.maybe).insert(v);
  for (const auto& v : b.definite)
    if (!a.definite.count(v)) out.maybe.insert(v);
  out.maybe.insert(a.maybe.begin(), a.maybe.end());
  out.maybe.insert(b.maybe.begin(), b.maybe.end());
  for (const auto& v : out.definite) out.maybe.erase(v);
  return out;
}

// Who writes a value, to trace features: a stage instance, an input of the
// sub-program being checked, another value it was taken from (a `for`
// element, a sub-program output), or a step that carries no features.
struct Writer {
  enum class Kind { Stage, Input, Alias, Plain } kind = Kind::Plain;
  std::string name;  ///< stage instance, input name, aliased value, or what wrote it
  Loc loc;
};

// What callers of a sub-program must know about it.
struct Summary {
  std::map<std::string, std::vector<Writer>> out_writers;  ///< Stage, Input or Plain only
  struct Need {
    std::string input, feature, who;
    Loc loc;
  };
  std::vector<Need> needs;  ///< inputs that must carry a feature
};

struct Shared {
  Pipeline& p;
  const Registry& registry;
  Diagnostics& d;
  std::set<std::string> loop_names;
  std::map<std::string, Summary> summaries;
  std::set<std::string> known_types;
};

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

class BodyChecker {
 public:
  BodyChecker(Shared& sh, SubProgram* sub) : sh_(sh), p_(sh.p), d_(sh.d), sub_(sub) {}

  // The main program: `instruction` exists before the first step.
  void check_main() {
    types_["instruction"] = "string";
    writer_loc_["instruction"] = p_.program_loc;
    writers_["instruction"].push_back({Writer::Kind::Plain, "the episode", p_.program_loc});
    collect(p_.program);
    Flow f;
    f.definite.insert("instruction");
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

  void check_sub() {
    SubProgram& sp = *sub_;
    Flow f;
    auto known = [&](const PortDecl& pd, const char* dir) {
      if (sh_.known_types.count(pd.type)) return;
      std::vector<std::string> all(sh_.known_types.begin(), sh_.known_types.end());
      d_.error(pd.loc, std::string("unknown value type '") + pd.type + "' for " + dir + " '" + pd.name + "' of sub-program '" +
                           sp.name + "'" + did_you_mean(pd.type, all));
    };
    for (const auto& in : sp.in) {
      known(in, "input");
      types_[in.name] = in.type;
      writer_loc_[in.name] = in.loc;
      writers_[in.name].push_back({Writer::Kind::Input, in.name, in.loc});
      f.definite.insert(in.name);
    }
    for (const auto& out : sp.out) {
      known(out, "output");
      auto [it, fresh] = types_.emplace(out.name, out.type);
      if (fresh) writer_loc_[out.name] = out.loc;
      else if (it->second != out.type)
        d_.error(out.loc, "output '" + out.name + "' of sub-program '" + sp.name + "' is declared " + out.type +
                              ", but its input of the same name is " + it->second);
    }
    collect(sp.body);
    f = flow(sp.body, f);
    Summary& sum = sh_.summaries[sp.name];
    for (const auto& out : sp.out) {
      if (!f.dead && !f.definite.count(out.name) && f.maybe.count(out.name)) {
        d_.error(out.loc, "sub-program '" + sp.name + "' writes its output '" + out.name + "' only on some paths");
      } else if (!f.dead && !f.definite.count(out.name) && !unresolved_) {
        d_.error(out.loc, "sub-program '" + sp.name + "' never writes its output '" + out.name + "'");
      }
      sum.out_writers[out.name] = resolve(out.name);
    }
    for (auto& n : needs_) sum.needs.push_back(n);
    sp.value_types = types_;
  }

 private:
  const OpSpec* op_of(const Step& s) const {
    const StageDecl* st = p_.stage(s.stage);
    if (!st || !st->type) return nullptr;
    for (const auto& op : st->type->spec.ops)
      if (op.name == s.op) return &op;
    return nullptr;
  }

  static const PortSpec* find_port(const OpSpec& op, const std::string& name) {
    for (const auto& p : op.ports)
      if (p.name == name) return &p;
    return nullptr;
  }

  std::string type_or_empty(const std::string& v) const {
    auto it = types_.find(v);
    return it == types_.end() ? "" : it->second;
  }

  // Records a writer's type; every writer of a value must agree.
  void declare(const std::string& value, const std::string& type, const Loc& loc, const std::string& by) {
    auto [it, fresh] = types_.emplace(value, type);
    if (fresh) {
      writer_loc_[value] = loc;
    } else if (it->second != type) {
      d_.error(loc, "value '" + value + "' is written here as " + type + " by " + by + ", but as " + it->second + " at " +
                        writer_loc_[value].str());
    }
  }

  // Pass 1: every value's type from its writers, and port/op checks.
  void collect(std::vector<Step>& steps) {
    for (auto& s : steps) {
      switch (s.kind) {
        case Step::Kind::Call: collect_call(s); break;
        case Step::Kind::If:
          collect(s.then_steps);
          collect(s.else_steps);
          break;
        case Step::Kind::Loop:
          if (s.loop_name.empty()) d_.error(s.loc, "loop has no name; write 'loop: NAME'");
          else if (p_.stage(s.loop_name)) d_.error(s.loc, "loop name '" + s.loop_name + "' is also a stage name");
          else if (!sh_.loop_names.insert(s.loop_name).second) d_.error(s.loc, "loop name '" + s.loop_name + "' is used twice");
          collect(s.then_steps);
          break;
        case Step::Kind::For: {
          std::string elem;
          if (s.over && s.over->op == Expr::Op::Range) elem = "int";
          else if (s.over) elem = list_element_type(type_or_empty(s.over->name));
          if (!s.var.empty() && !elem.empty()) {
            declare(s.var, elem, s.var_loc, "a 'for'");
            if (s.over->op == Expr::Op::Name) writers_[s.var].push_back({Writer::Kind::Alias, s.over->name, s.var_loc});
            else writers_[s.var].push_back({Writer::Kind::Plain, "a 'for' over a range", s.var_loc});
          }
          if (!s.index_var.empty()) {
            declare(s.index_var, "int", s.loc, "the 'index' of a 'for'");
            writers_[s.index_var].push_back({Writer::Kind::Plain, "the 'index' of a 'for'", s.loc});
          }
          collect(s.then_steps);
          break;
        }
        case Step::Kind::Set:
          for (const auto& a : s.sets) {
            const std::string t = type_of(*a.expr, [&](const std::string& n) { return type_or_empty(n); }, nullptr);
            if (!t.empty() && t != "bool" && t != "int" && t != "double") continue;  // reported in pass 2
            if (!t.empty()) declare(a.value, t, a.loc, "a set step");
            else writer_loc_.emplace(a.value, a.loc);  // type unknown: its reads are errors
            writers_[a.value].push_back({Writer::Kind::Plain, "a set step", a.loc});
          }
          break;
        case Step::Kind::Run: collect_run(s); break;
        case Step::Kind::Break: break;
      }
    }
  }

  void collect_call(Step& s) {
    if (s.stage.empty()) return;  // parse error already reported
    const StageDecl* st = p_.stage(s.stage);
    if (!st) {
      std::vector<std::string> names;
      for (const auto& x : p_.stages) names.push_back(x.name);
      d_.error(s.stage_loc, "call to unknown stage '" + s.stage + "'" + did_you_mean(s.stage, names));
      unresolved_ = true;
      return;
    }
    if (!st->type) {  // unknown plugin already reported
      unresolved_ = true;
      return;
    }
    const OpSpec* op = op_of(s);
    if (!op) {
      std::vector<std::string> ops;
      for (const auto& o : st->type->spec.ops) ops.push_back(o.name);
      d_.error(s.stage_loc, "stage '" + s.stage + "' (" + st->plugin + ") has no op '" + s.op + "'" + did_you_mean(s.op, ops) +
                                "; expected one of " + join(ops));
      unresolved_ = true;
      return;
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
      declare(b.value, port->type, b.loc, s.stage + "." + s.op + "." + b.port);
      writers_[b.value].push_back({Writer::Kind::Stage, s.stage, b.loc});
    }
  }

  void collect_run(Step& s) {
    if (s.stage.empty()) return;
    const SubProgram* sp = p_.subprogram(s.stage);
    if (!sp) {
      std::vector<std::string> names;
      for (const auto& x : p_.subprograms) names.push_back(x.name);
      d_.error(s.stage_loc, "run of unknown sub-program '" + s.stage + "'" + did_you_mean(s.stage, names) +
                                (names.empty() ? "; this pipeline defines none under 'subprograms'" : "; expected one of " + join(names)));
      unresolved_ = true;
      return;
    }
    auto check = [&](std::vector<Binding>& list, const std::vector<PortDecl>& decls, const char* kind, const char* other) {
      std::vector<std::string> names;
      for (const auto& pd : decls) names.push_back(pd.name);
      for (const auto& b : list) {
        if (std::find(names.begin(), names.end(), b.port) != names.end()) continue;
        d_.error(b.loc, std::string("sub-program '") + sp->name + "' has no " + kind + " '" + b.port + "'" +
                            did_you_mean(b.port, names) + (names.empty() ? std::string("; it has none") : "; its " + std::string(kind) + "s are " + join(names)) +
                            (std::any_of((std::string(kind) == "input" ? sp->out : sp->in).begin(), (std::string(kind) == "input" ? sp->out : sp->in).end(),
                                         [&](const PortDecl& pd) { return pd.name == b.port; })
                                 ? std::string(" ('") + b.port + "' is an " + other + ")"
                                 : ""));
      }
      for (const auto& pd : decls)
        if (std::none_of(list.begin(), list.end(), [&](const Binding& b) { return b.port == pd.name; }))
          list.push_back({pd.name, pd.name, s.stage_loc, true});
    };
    check(s.in, sp->in, "input", "output");
    check(s.out, sp->out, "output", "input");
    const auto sum = sh_.summaries.find(sp->name);
    for (const auto& b : s.out) {
      auto pd = std::find_if(sp->out.begin(), sp->out.end(), [&](const PortDecl& x) { return x.name == b.port; });
      if (pd == sp->out.end()) continue;
      declare(b.value, pd->type, b.loc, "output '" + b.port + "' of sub-program '" + sp->name + "'");
      if (sum == sh_.summaries.end()) continue;  // recursive: already an error
      auto ws = sum->second.out_writers.find(b.port);
      if (ws == sum->second.out_writers.end()) continue;
      for (const auto& w : ws->second) {
        if (w.kind != Writer::Kind::Input) {
          writers_[b.value].push_back(w);
          continue;
        }
        for (const auto& ib : s.in)
          if (ib.port == w.name) writers_[b.value].push_back({Writer::Kind::Alias, ib.value, b.loc});
      }
    }
  }

  void check_bindings(const Step& s, const OpSpec& op, const std::vector<Binding>& list, PortDir dir) {
    std::vector<std::string> names;
    for (const auto& p : op.ports)
      if (p.dir == dir) names.push_back(p.name);
    for (const auto& b : list) {
      const PortSpec* port = find_port(op, b.port);
      if (port && port->dir == dir) continue;
      std::string kind = dir == PortDir::In ? "input" : "output";
      if (port)
        d_.error(b.loc, "port '" + b.port + "' of " + s.stage + "." + s.op + " is an " +
                            (dir == PortDir::In ? "output" : "input") + ", not an " + kind);
      else
        d_.error(b.loc, "unknown " + kind + " port '" + b.port + "' of " + s.stage + "." + s.op +
                            did_you_mean(b.port, names) + (names.empty() ? "; it has none" : "; expected one of " + join(names)));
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
    } else if (!types_.count(value) && !writers_.count(value)) {
      d_.error(loc, what + " reads value '" + value + "', which no step writes" + did_you_mean(value, all_values()) +
                        (sub_ ? " (a sub-program sees only its inputs and what it writes)" : ""));
    } else {
      d_.error(loc, what + " reads value '" + value + "' before any step has written it (first written at " +
                        writer_loc_[value].str() + ")");
    }
  }

  // Checks every name an expression reads, then its types; returns its type ("" if unknown).
  std::string check_expr(const Expr& e, const Flow& f, const std::string& what) {
    std::vector<const Expr*> names;
    names_read(e, names);
    for (const Expr* n : names) check_read(n->name, n->loc, f, what);
    return type_of(e, [&](const std::string& n) { return type_or_empty(n); }, &d_);
  }

  void check_cond(const Condition& c, const Flow& f, const std::string& what) {
    if (!c.expr) return;
    const std::string t = check_expr(*c.expr, f, what);
    if (!t.empty() && t != "bool") d_.error(c.loc, what + " needs a bool value, but '" + c.text() + "' is " + t);
  }

  // Every writer of a value, aliases followed (a `for` element, a sub-program output).
  std::vector<Writer> resolve(const std::string& value) const {
    std::vector<Writer> out;
    std::set<std::string> seen;
    std::function<void(const std::string&)> go = [&](const std::string& v) {
      if (!seen.insert(v).second) return;
      auto it = writers_.find(v);
      if (it == writers_.end()) return;
      for (const auto& w : it->second) {
        if (w.kind == Writer::Kind::Alias) go(w.name);
        else out.push_back(w);
      }
    };
    go(value);
    return out;
  }

  // Each writer of `value` must provide `feature`; `who` needs it, `at` is where it is bound.
  void check_source(const std::string& value, const std::string& feature, const std::string& who, const Loc& at) {
    for (const auto& w : resolve(value)) {
      if (w.kind == Writer::Kind::Input) {
        needs_.push_back({w.name, feature, who, at});
        continue;
      }
      if (w.kind == Writer::Kind::Stage) {
        const StageDecl* ws = p_.stage(w.name);
        if (!ws || !ws->type) continue;
        const auto& prov = ws->type->spec.provides;
        if (std::find(prov.begin(), prov.end(), feature) != prov.end()) continue;
        d_.error(at, who + "; '" + value + "' is written by " + ws->plugin + " (stage '" + ws->name + "') at " + w.loc.str() +
                         ", which does not provide '" + feature + "'" +
                         (prov.empty() ? "" : " (it provides " + join(prov) + ")"));
      } else {
        d_.error(at, who + "; '" + value + "' is written by " + w.name + " at " + w.loc.str() + ", which provides no features");
      }
    }
  }

  void check_features(const Step& s, const Binding& b) {
    const StageDecl* st = p_.stage(s.stage);
    for (const auto& req : st->type->spec.requires_features) {
      const auto colon = req.find(':');
      if (colon == std::string::npos || req.substr(0, colon) != b.port) continue;
      const std::string feature = req.substr(colon + 1);
      check_source(b.value, feature, st->plugin + " (stage '" + st->name + "') needs its input '" + b.port + "' to carry '" +
                                         feature + "'", b.loc);
    }
  }

  Flow flow(std::vector<Step>& steps, Flow f) {
    bool told = false;
    for (auto& s : steps) {
      if (f.dead && !told) {
        d_.error(s.loc, "this step never runs: it follows a 'break' in the same list");
        told = true;
      }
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
            check_features(s, b);
          }
          for (const auto& b : s.out) {
            f.definite.insert(b.value);
            f.maybe.erase(b.value);
          }
          break;
        }
        case Step::Kind::If: {
          check_cond(s.cond, f, "'if'");
          f = merge(flow(s.then_steps, f), flow(s.else_steps, f));
          break;
        }
        case Step::Kind::Loop: {
          // The body runs at least once (budget >= 1); later iterations see its writes.
          breaks_.emplace_back();
          Flow body = flow(s.then_steps, f);
          if (!body.dead) check_cond(s.cond, body, "'until' of loop '" + s.loop_name + "'");
          Flow out = body;
          for (const auto& b : breaks_.back()) out = merge(out, b);
          breaks_.pop_back();
          out.dead = false;
          f = out;
          break;
        }
        case Step::Kind::For: f = flow_for(s, f); break;
        case Step::Kind::Set:
          for (const auto& a : s.sets) {
            const std::string t = check_expr(*a.expr, f, "set '" + a.value + "'");
            if (!t.empty() && t != "bool" && t != "int" && t != "double")
              d_.error(a.expr->loc, "set '" + a.value + "' takes a bool, int or double expression, but '" + to_string(*a.expr) +
                                        "' is " + t);
            f.definite.insert(a.value);
            f.maybe.erase(a.value);
          }
          break;
        case Step::Kind::Run: {
          const SubProgram* sp = p_.subprogram(s.stage);
          if (!sp) break;
          for (const auto& b : s.in) {
            auto pd = std::find_if(sp->in.begin(), sp->in.end(), [&](const PortDecl& x) { return x.name == b.port; });
            if (pd == sp->in.end()) continue;
            const std::string what = "input '" + b.port + "' of sub-program '" + sp->name + "'";
            if (b.implicit && !f.definite.count(b.value) && !f.maybe.count(b.value) && !types_.count(b.value)) {
              d_.error(s.stage_loc, what + " (" + pd->type + ") is not bound, and no value named '" + b.value + "' is written");
              continue;
            }
            check_read(b.value, b.loc, f, what);
            auto it = types_.find(b.value);
            if (it != types_.end() && it->second != pd->type && sh_.known_types.count(pd->type))
              d_.error(b.loc, "type mismatch: " + what + " takes " + pd->type + ", but value '" + b.value + "' is " + it->second +
                                  " (written at " + writer_loc_[b.value].str() + ")");
          }
          auto sum = sh_.summaries.find(sp->name);
          if (sum != sh_.summaries.end())
            for (const auto& n : sum->second.needs)
              for (const auto& b : s.in)
                if (b.port == n.input)
                  check_source(b.value, n.feature, n.who + " (at " + n.loc.str() + ", through input '" + n.input +
                                                       "' of sub-program '" + sp->name + "')", b.loc);
          for (const auto& b : s.out) {
            f.definite.insert(b.value);
            f.maybe.erase(b.value);
          }
          break;
        }
        case Step::Kind::Break:
          if (breaks_.empty()) {
            d_.error(s.loc, "'break' outside a loop; it leaves the innermost 'loop' or 'for'");
            break;
          }
          breaks_.back().push_back(f);
          f.dead = true;
          break;
      }
    }
    return f;
  }

  Flow flow_for(Step& s, const Flow& f) {
    if (s.over && s.over->op == Expr::Op::Name) {
      check_read(s.over->name, s.over->loc, f, "'for'");
      const std::string t = type_or_empty(s.over->name);
      if (!t.empty() && list_element_type(t).empty())
        d_.error(s.over->loc, "'for' needs a list value, but '" + s.over->name + "' is " + t + " (lists: " + join(list_types()) +
                                  "; or range(start, stop[, step]) over ints)");
    } else if (s.over) {
      if (s.budget == 0 && s.budget_loc.line == 0)
        d_.error(s.loc, "'for' over range(...) has no 'budget'; a range needs a bound, as every loop does");
      for (const auto& a : s.over->args) {
        const std::string t = check_expr(*a, f, "range(...) of 'for'");
        if (!t.empty() && t != "int") d_.error(a->loc, "range() takes int values, but '" + to_string(*a) + "' is " + t);
      }
    }
    if (s.reverse && s.over && s.over->op == Expr::Op::Range)
      d_.error(s.loc, "'reverse' applies to a list; for a range, count down with a negative step: range(9, -1, -1)");
    Flow inner = f;
    for (const auto* v : {&s.var, &s.index_var})
      if (!v->empty()) {
        inner.definite.insert(*v);
        inner.maybe.erase(*v);
      }
    breaks_.emplace_back();
    Flow body = flow(s.then_steps, inner);
    if (s.cond.expr && !body.dead) check_cond(s.cond, body, "'until' of 'for " + s.var + "'");
    // The list may be empty: what the body writes is only maybe written after it.
    Flow out = merge(f, body);
    for (const auto& b : breaks_.back()) out = merge(out, b);
    breaks_.pop_back();
    for (const auto* v : {&s.var, &s.index_var})
      if (!v->empty() && !f.definite.count(*v)) {
        out.definite.erase(*v);
        out.maybe.insert(*v);
      }
    out.dead = false;
    return out;
  }

  Shared& sh_;
  Pipeline& p_;
  Diagnostics& d_;
  SubProgram* sub_;
  std::map<std::string, std::string> types_;
  std::map<std::string, Loc> writer_loc_;
  std::map<std::string, std::vector<Writer>> writers_;
  std::vector<std::vector<Flow>> breaks_;  ///< per enclosing loop: the flows at its breaks
  std::vector<Summary::Need> needs_;
  bool unresolved_ = false;
};

void runs_of(const std::vector<Step>& steps, std::vector<const Step*>& out) {
  for (const auto& s : steps) {
    if (s.kind == Step::Kind::Run) out.push_back(&s);
    runs_of(s.then_steps, out);
    runs_of(s.else_steps, out);
  }
}

// Sub-programs in callee-first order; every call cycle reported once.
std::vector<SubProgram*> order_subprograms(Pipeline& p, Diagnostics& d) {
  std::vector<SubProgram*> order;
  std::map<std::string, int> state;  // 0 new, 1 on the stack, 2 done
  std::vector<std::string> stack;
  std::function<void(SubProgram&)> visit = [&](SubProgram& sp) {
    state[sp.name] = 1;
    stack.push_back(sp.name);
    std::vector<const Step*> runs;
    runs_of(sp.body, runs);
    for (const Step* r : runs) {
      SubProgram* callee = nullptr;
      for (auto& x : p.subprograms)
        if (x.name == r->stage) callee = &x;
      if (!callee) continue;
      if (state[callee->name] == 1) {
        std::string chain;
        for (auto it = std::find(stack.begin(), stack.end(), callee->name); it != stack.end(); ++it) chain += *it + " -> ";
        d.error(r->stage_loc, "sub-program '" + callee->name + "' calls itself: " + chain + callee->name +
                                  "; recursion is not allowed (every program must end)");
      } else if (state[callee->name] == 0) {
        visit(*callee);
      }
    }
    stack.pop_back();
    state[sp.name] = 2;
    order.push_back(&sp);
  };
  for (auto& sp : p.subprograms)
    if (state[sp.name] == 0) visit(sp);
  return order;
}

}  // namespace

void check_program(Pipeline& p, const Registry& registry, Diagnostics& d) {
  Shared sh{p, registry, d, {}, {}, {"bool", "int", "double", "string"}};
  for (const auto& name : registry.type_names())
    if (const StageType* t = registry.find(name))
      for (const auto& op : t->spec.ops)
        for (const auto& port : op.ports) sh.known_types.insert(port.type);
  for (const auto& l : list_types()) {
    sh.known_types.insert(l);
    sh.known_types.insert(list_element_type(l));
  }
  for (const auto& st : p.stages) {
    if (!st.type) continue;
    for (const auto& req : st.type->spec.requires_features) {
      const auto colon = req.find(':');
      bool ok = colon != std::string::npos && colon > 0 && colon + 1 < req.size();
      if (ok) {
        ok = false;
        for (const auto& op : st.type->spec.ops)
          for (const auto& port : op.ports) ok |= port.dir == PortDir::In && port.name == req.substr(0, colon);
      }
      if (!ok)
        d.error(st.plugin_loc, "plugin '" + st.plugin + "' declares required feature '" + req +
                                   "', expected 'port:feature' naming one of its input ports (a plugin bug)");
    }
  }
  for (SubProgram* sp : order_subprograms(p, d)) BodyChecker(sh, sp).check_sub();
  BodyChecker(sh, nullptr).check_main();
}

}  // namespace bcse
