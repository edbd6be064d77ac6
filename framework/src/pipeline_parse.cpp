// Reads pipeline files into the Pipeline structure, keeping every position.
#include "bcse/framework/pipeline.hpp"
#include "bcse/framework/yaml_input.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <functional>
#include <set>
#include <sstream>

namespace bcse {
namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kTopKeys = {"bcse", "name", "description", "extends", "plugin_path",
                                           "params", "stages", "program", "subprograms", "result"};
const std::vector<std::string> kStageKeys = {"plugin", "params"};
const std::vector<std::string> kCallKeys = {"call", "in", "out"};
const std::vector<std::string> kIfKeys = {"if", "then", "else"};
const std::vector<std::string> kLoopKeys = {"loop", "budget", "until", "do"};
const std::vector<std::string> kForKeys = {"for", "in", "index", "reverse", "budget", "until", "do"};
const std::vector<std::string> kRunKeys = {"run", "in", "out"};
const std::vector<std::string> kSubKeys = {"in", "out", "do"};
constexpr std::size_t kMaxExtendsChain = 10000;  // files in one 'extends' chain
constexpr std::int64_t kMaxLoopBudget = 100000;   // iterations of one loop (docs/pipelines.md)
const char* kStepKinds = "'call', 'if', 'loop', 'for', 'set', 'run' or 'break'";
const std::vector<std::string> kResultKeys = {"success", "cause", "record"};

// A literal: true, false, a number, or a negated number.
bool is_literal(const Expr& e) {
  if (e.op == Expr::Op::Neg) return e.args[0]->op == Expr::Op::Int || e.args[0]->op == Expr::Op::Double;
  return e.op == Expr::Op::Bool || e.op == Expr::Op::Int || e.op == Expr::Op::Double;
}

struct StageOverlay {
  std::string name;
  Loc loc;
  std::optional<std::pair<std::string, Loc>> plugin;
  std::map<std::string, std::pair<Loc, RawValue>> params;
};

struct FileDoc {
  fs::path file;
  std::optional<std::pair<fs::path, Loc>> extends;
  std::optional<std::string> name, description;
  std::vector<StageOverlay> stages;
  std::optional<std::vector<Step>> program;
  Loc program_loc;
  std::vector<SubProgram> subprograms;
  std::vector<Assignment> params;
  std::optional<Condition> success;
  std::optional<Condition> cause;
  std::optional<std::vector<std::pair<std::string, Loc>>> record;
  std::vector<fs::path> plugin_path;
};

class FileParser {
 public:
  FileParser(fs::path file, Diagnostics& diags, const std::string* text = nullptr)
      : file_(std::move(file)), d_(diags), text_(text) {}

  FileDoc parse() {
    FileDoc doc;
    doc.file = file_;
    YAML::Node root;
    try {
      if (text_) {
        root = YAML::Load(*text_);
      } else {
        std::ifstream in(file_);
        if (!in) {
          d_.error({file_.string(), 0, 0}, "cannot read pipeline file");
          return doc;
        }
        root = YAML::Load(in);
      }
    } catch (const YAML::Exception& e) {
      d_.error({file_.string(), e.mark.line + 1, e.mark.column + 1}, "invalid YAML: " + e.msg);
      return doc;
    }
    if (auto why = yaml_input::check_nodes(root, yaml_input::kMaxPipelineNodes)) {
      d_.error({file_.string(), 1, 1}, *why);
      return doc;
    }
    if (!root.IsMap()) {
      d_.error(loc(root), "expected a mapping with keys 'stages' and 'program' at the top of a pipeline file");
      return doc;
    }
    for_each_key(root, kTopKeys, "top-level key", [&](const std::string& key, const YAML::Node& k, const YAML::Node& v) {
      if (key == "bcse") {
        if (!v.IsScalar() || v.Scalar() != "1") d_.error(loc(v), "unsupported pipeline format version, expected 1");
      } else if (key == "name") {
        if (auto s = scalar(v, "the pipeline's name")) doc.name = *s;
      } else if (key == "description") {
        if (auto s = scalar(v, "a description")) doc.description = *s;
      } else if (key == "extends") {
        if (auto s = scalar(v, "the path of the pipeline file this one extends"))
          doc.extends = {(file_.parent_path() / *s).lexically_normal(), loc(v)};
      } else if (key == "plugin_path") {
        if (!v.IsSequence()) d_.error(loc(v), "expected a list of folders for 'plugin_path'");
        else
          for (const auto& item : v)
            if (auto s = scalar(item, "a folder"))
              doc.plugin_path.push_back((file_.parent_path() / *s).lexically_normal());
      } else if (key == "stages") {
        parse_stages(v, doc);
      } else if (key == "program") {
        doc.program_loc = loc(k);
        doc.program = parse_steps(v, "program");
      } else if (key == "params") {
        parse_params(v, doc);
      } else if (key == "subprograms") {
        parse_subprograms(v, doc);
      } else if (key == "result") {
        parse_result(v, doc);
      }
    });
    return doc;
  }

 private:
  Loc loc(const YAML::Node& n) const {
    auto m = n.Mark();
    if (m.line < 0) return {file_.string(), 0, 0};
    return {file_.string(), m.line + 1, m.column + 1};
  }

  std::optional<std::string> scalar(const YAML::Node& n, const std::string& what) {
    if (n.IsScalar()) return n.Scalar();
    d_.error(loc(n), "expected " + what + " (a single value)");
    return std::nullopt;
  }

  // Iterates a mapping, reporting unknown and duplicate keys.
  void for_each_key(const YAML::Node& map, const std::vector<std::string>& allowed, const std::string& what,
                    const std::function<void(const std::string&, const YAML::Node&, const YAML::Node&)>& fn) {
    std::set<std::string> seen;
    for (auto it = map.begin(); it != map.end(); ++it) {
      // Copies: yaml-cpp's iterator hands out a temporary pair.
      const YAML::Node k = (*it).first;
      const YAML::Node v = (*it).second;
      if (!k.IsScalar()) {
        d_.error(loc(k), "expected a plain key");
        continue;
      }
      const std::string key = k.Scalar();
      if (!seen.insert(key).second) {
        d_.error(loc(k), "duplicate key '" + key + "'");
        continue;
      }
      if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        d_.error(loc(k), "unknown " + what + " '" + key + "'" + did_you_mean(key, allowed) + "; expected one of " + list);
        continue;
      }
      fn(key, k, v);
    }
  }

  RawValue raw(const YAML::Node& v) {
    RawValue r;
    r.loc = loc(v);
    r.base_dir = file_.parent_path();
    if (v.IsScalar()) {
      r.kind = RawValue::Kind::Scalar;
      r.scalar = v.Scalar();
      r.quoted = v.Tag() == "!";
    } else if (v.IsSequence()) {
      r.kind = RawValue::Kind::List;
      for (const auto& item : v) r.items.push_back(raw(item));
    } else {
      r.kind = RawValue::Kind::Other;
    }
    return r;
  }

  void parse_stages(const YAML::Node& v, FileDoc& doc) {
    if (!v.IsMap()) {
      d_.error(loc(v), "expected a mapping of stage instance names to {plugin, params}");
      return;
    }
    for_each_key(v, {}, "stage", [&](const std::string& name, const YAML::Node& k, const YAML::Node& body) {
      StageOverlay st;
      st.name = name;
      st.loc = loc(k);
      if (name.find('.') != std::string::npos) d_.error(loc(k), "stage name '" + name + "' must not contain '.'");
      if (!body.IsMap()) {
        d_.error(loc(body), "expected a mapping with 'plugin' and 'params' for stage '" + name + "'");
        return;
      }
      for_each_key(body, kStageKeys, "stage key", [&](const std::string& key, const YAML::Node&, const YAML::Node& val) {
        if (key == "plugin") {
          if (auto s = scalar(val, "a plugin type name such as 'reasoner.oracle'")) st.plugin = {{*s, loc(val)}};
        } else if (key == "params") {
          if (val.IsNull()) return;
          if (!val.IsMap()) {
            d_.error(loc(val), "expected a mapping of param names to values");
            return;
          }
          for_each_key(val, {}, "param", [&](const std::string& pn, const YAML::Node& pk, const YAML::Node& pv) {
            st.params[pn] = {loc(pk), raw(pv)};
          });
        }
      });
      doc.stages.push_back(std::move(st));
    });
  }

  std::vector<Step> parse_steps(const YAML::Node& v, const std::string& path) {
    std::vector<Step> steps;
    if (!v.IsSequence()) {
      d_.error(loc(v), std::string("expected a list of steps (") + kStepKinds + ")");
      return steps;
    }
    for (size_t i = 0; i < v.size(); ++i) {
      const YAML::Node& n = v[i];
      std::string p = path + "[" + std::to_string(i) + "]";
      if (n.IsScalar() && n.Scalar() == "break") {
        Step s;
        s.kind = Step::Kind::Break;
        s.loc = loc(n);
        s.path = p;
        steps.push_back(s);
        continue;
      }
      if (!n.IsMap()) {
        d_.error(loc(n), std::string("expected a step: a mapping with ") + kStepKinds + " (a plain 'break' leaves the innermost loop)");
        continue;
      }
      if (n["call"]) steps.push_back(parse_call(n, p));
      else if (n["if"]) steps.push_back(parse_if(n, p));
      else if (n["loop"]) steps.push_back(parse_loop(n, p));
      else if (n["for"]) steps.push_back(parse_for(n, p));
      else if (n["set"]) steps.push_back(parse_set(n, p));
      else if (n["run"]) steps.push_back(parse_run(n, p));
      else d_.error(loc(n), std::string("step has no ") + kStepKinds + " key");
    }
    return steps;
  }

  void parse_bindings(const YAML::Node& v, std::vector<Binding>& out) {
    if (!v.IsMap()) {
      d_.error(loc(v), "expected a mapping of port names to value names");
      return;
    }
    for_each_key(v, {}, "port", [&](const std::string& port, const YAML::Node& k, const YAML::Node& val) {
      if (auto s = scalar(val, "a value name")) {
        if (!valid_value_name(*s)) d_.error(loc(val), "value name '" + *s + "' must be a plain identifier");
        out.push_back({port, *s, loc(k), false});
      }
    });
  }

  static bool valid_value_name(const std::string& s) {
    if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
    if (s == "and" || s == "or" || s == "not" || s == "true" || s == "false") return false;
    for (char c : s)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
    return true;
  }

  Step parse_call(const YAML::Node& n, const std::string& path) {
    Step s;
    s.kind = Step::Kind::Call;
    s.loc = loc(n);
    s.path = path;
    for_each_key(n, kCallKeys, "call key", [&](const std::string& key, const YAML::Node&, const YAML::Node& v) {
      if (key == "call") {
        auto target = scalar(v, "'stage.op'");
        if (!target) return;
        s.stage_loc = loc(v);
        auto dot = target->find('.');
        if (dot == std::string::npos || dot == 0 || dot + 1 == target->size()) {
          d_.error(loc(v), "expected 'stage.op' after 'call', got '" + *target + "'");
          return;
        }
        s.stage = target->substr(0, dot);
        s.op = target->substr(dot + 1);
      } else if (key == "in") {
        parse_bindings(v, s.in);
      } else if (key == "out") {
        parse_bindings(v, s.out);
      }
    });
    return s;
  }

  // An expression written as a YAML scalar; positions point into its text.
  ExprPtr expression(const YAML::Node& v, const std::string& what) {
    auto text = scalar(v, what);
    if (!text) return nullptr;
    Loc at = loc(v);
    if (v.Tag() == "!") at.column += 1;  // past the opening quote
    return parse_expr(*text, at, d_);
  }

  std::optional<Condition> condition(const YAML::Node& v, const std::string& what) {
    ExprPtr e = expression(v, what);
    if (!e) return std::nullopt;
    Condition c;
    c.loc = loc(v);
    c.expr = e;
    if (e->op == Expr::Op::Name) {
      c.value = e->name;
    } else if (e->op == Expr::Op::Not && e->args[0]->op == Expr::Op::Name) {
      c.value = e->args[0]->name;
      c.negate = true;
    }
    return c;
  }

  // A value name written as a scalar, checked to be a plain identifier.
  std::optional<std::string> value_name(const YAML::Node& v, const std::string& what) {
    auto s = scalar(v, what);
    if (!s) return std::nullopt;
    if (!valid_value_name(*s)) {
      d_.error(loc(v), "value name '" + *s + "' must be a plain identifier (and not and, or, not, true, false)");
      return std::nullopt;
    }
    return s;
  }

  Step parse_set(const YAML::Node& n, const std::string& path) {
    Step s;
    s.kind = Step::Kind::Set;
    s.loc = loc(n);
    s.path = path;
    for_each_key(n, {"set"}, "set key", [&](const std::string&, const YAML::Node&, const YAML::Node& v) {
      if (!v.IsMap()) {
        d_.error(loc(v), "expected a mapping of value names to expressions after 'set', e.g. {views: views + 1}");
        return;
      }
      for_each_key(v, {}, "value", [&](const std::string& name, const YAML::Node& k, const YAML::Node& e) {
        if (!valid_value_name(name)) {
          d_.error(loc(k), "value name '" + name + "' must be a plain identifier (and not and, or, not, true, false)");
          return;
        }
        if (ExprPtr x = expression(e, "an expression")) s.sets.push_back({name, x, loc(k)});
      });
    });
    return s;
  }

  Step parse_for(const YAML::Node& n, const std::string& path) {
    Step s;
    s.kind = Step::Kind::For;
    s.loc = loc(n);
    s.path = path;
    bool has_in = false, has_do = false;
    for_each_key(n, kForKeys, "for key", [&](const std::string& key, const YAML::Node&, const YAML::Node& v) {
      if (key == "for") {
        s.var_loc = loc(v);
        if (auto name = value_name(v, "the name each element is bound to")) s.var = *name;
      } else if (key == "in") {
        has_in = true;
        if (ExprPtr e = expression(v, "a list value name or range(...)")) {
          if (e->op != Expr::Op::Name && e->op != Expr::Op::Range)
            d_.error(e->loc, "'in' of a 'for' takes a list value name or range(start, stop[, step]), got '" + to_string(*e) + "'");
          else
            s.over = e;
        }
      } else if (key == "index") {
        if (auto name = value_name(v, "the name the element's position is bound to")) s.index_var = *name;
      } else if (key == "reverse") {
        if (!v.IsScalar() || (v.Scalar() != "true" && v.Scalar() != "false"))
          d_.error(loc(v), "expected true or false for 'reverse'");
        else
          s.reverse = v.Scalar() == "true";
      } else if (key == "budget") {
        s.budget_loc = loc(v);
        s.budget = parse_budget(v);
      } else if (key == "until") {
        if (auto c = condition(v, "a bool expression after 'until'")) s.cond = *c;
      } else if (key == "do") {
        has_do = true;
        s.then_steps = parse_steps(v, path + ".do");
      }
    });
    if (!has_in) d_.error(loc(n), "'for' step has no 'in' (a list value or range(...))");
    if (!has_do) d_.error(loc(n), "'for' step has no 'do' list");
    return s;
  }

  Step parse_run(const YAML::Node& n, const std::string& path) {
    Step s;
    s.kind = Step::Kind::Run;
    s.loc = loc(n);
    s.path = path;
    for_each_key(n, kRunKeys, "run key", [&](const std::string& key, const YAML::Node&, const YAML::Node& v) {
      if (key == "run") {
        s.stage_loc = loc(v);
        if (auto name = scalar(v, "a sub-program name")) s.stage = *name;
      } else if (key == "in") {
        parse_bindings(v, s.in);
      } else if (key == "out") {
        parse_bindings(v, s.out);
      }
    });
    return s;
  }

  std::int64_t parse_budget(const YAML::Node& v) {
    std::int64_t b = 0;
    if (!v.IsScalar() || !YAML::convert<std::int64_t>::decode(v, b)) {
      d_.error(loc(v), "expected a whole number of iterations for 'budget'");
    } else if (b < 1) {
      d_.error(loc(v), "loop budget is " + std::to_string(b) + ", expected at least 1");
    } else if (b > kMaxLoopBudget) {
      d_.error(loc(v), "loop budget is " + std::to_string(b) + ", expected at most " + std::to_string(kMaxLoopBudget));
    } else {
      return b;
    }
    return 0;
  }

  void parse_ports(const YAML::Node& v, std::vector<PortDecl>& out, const std::string& sub) {
    if (!v.IsMap()) {
      d_.error(loc(v), "expected a mapping of port names to value types for sub-program '" + sub + "', e.g. {frame: RgbdFrame}");
      return;
    }
    for_each_key(v, {}, "port", [&](const std::string& port, const YAML::Node& k, const YAML::Node& t) {
      if (!valid_value_name(port)) d_.error(loc(k), "port name '" + port + "' must be a plain identifier");
      if (auto type = scalar(t, "a value type such as bool, int or RgbdFrame")) out.push_back({port, *type, loc(k)});
    });
  }

  void parse_params(const YAML::Node& v, FileDoc& doc) {
    if (!v.IsMap()) {
      d_.error(loc(v), "expected a mapping of pipeline param names to literal values, e.g. {view_budget: 8}");
      return;
    }
    for_each_key(v, {}, "pipeline param", [&](const std::string& name, const YAML::Node& k, const YAML::Node& e) {
      if (!valid_value_name(name) || name == "instruction") {
        d_.error(loc(k), "pipeline param name '" + name + "' must be a plain identifier other than 'instruction'");
        return;
      }
      ExprPtr x = expression(e, "a literal bool, int or double");
      if (x && !is_literal(*x)) {
        d_.error(x->loc, "pipeline param '" + name + "' takes a literal bool, int or double, got '" + to_string(*x) + "'");
        return;
      }
      if (x) doc.params.push_back({name, x, loc(k)});
    });
  }

  void parse_subprograms(const YAML::Node& v, FileDoc& doc) {
    if (!v.IsMap()) {
      d_.error(loc(v), "expected a mapping of sub-program names to {in, out, do}");
      return;
    }
    for_each_key(v, {}, "sub-program", [&](const std::string& name, const YAML::Node& k, const YAML::Node& body) {
      SubProgram sp;
      sp.name = name;
      sp.loc = loc(k);
      if (!valid_value_name(name) || name == "program")
        d_.error(loc(k), "sub-program name '" + name + "' must be a plain identifier other than 'program'");
      if (!body.IsMap()) {
        d_.error(loc(body), "expected a mapping with 'in', 'out' and 'do' for sub-program '" + name + "'");
        return;
      }
      bool has_do = false;
      for_each_key(body, kSubKeys, "sub-program key", [&](const std::string& key, const YAML::Node&, const YAML::Node& val) {
        if (key == "in") parse_ports(val, sp.in, name);
        else if (key == "out") parse_ports(val, sp.out, name);
        else if (key == "do") {
          has_do = true;
          sp.body = parse_steps(val, name);
        }
      });
      if (!has_do) d_.error(loc(k), "sub-program '" + name + "' has no 'do' list");
      doc.subprograms.push_back(std::move(sp));
    });
  }

  Step parse_if(const YAML::Node& n, const std::string& path) {
    Step s;
    s.kind = Step::Kind::If;
    s.loc = loc(n);
    s.path = path;
    bool has_then = false;
    for_each_key(n, kIfKeys, "if key", [&](const std::string& key, const YAML::Node&, const YAML::Node& v) {
      if (key == "if") {
        if (auto c = condition(v, "a bool expression after 'if'")) s.cond = *c;
      } else if (key == "then") {
        has_then = true;
        s.then_steps = parse_steps(v, path + ".then");
      } else if (key == "else") {
        s.else_steps = parse_steps(v, path + ".else");
      }
    });
    if (!has_then) d_.error(loc(n), "'if' step has no 'then' list");
    return s;
  }

  Step parse_loop(const YAML::Node& n, const std::string& path) {
    Step s;
    s.kind = Step::Kind::Loop;
    s.loc = loc(n);
    s.path = path;
    bool has_budget = false, has_until = false, has_do = false;
    for_each_key(n, kLoopKeys, "loop key", [&](const std::string& key, const YAML::Node&, const YAML::Node& v) {
      if (key == "loop") {
        if (auto name = scalar(v, "a loop name")) s.loop_name = *name;
      } else if (key == "budget") {
        has_budget = true;
        s.budget_loc = loc(v);
        s.budget = parse_budget(v);
      } else if (key == "until") {
        has_until = true;
        if (auto c = condition(v, "a bool expression after 'until'")) s.cond = *c;
      } else if (key == "do") {
        has_do = true;
        s.then_steps = parse_steps(v, path + ".do");
      }
    });
    if (!has_budget) d_.error(loc(n), "loop '" + s.loop_name + "' has no 'budget'; every loop needs a bound");
    if (!has_until) d_.error(loc(n), "loop '" + s.loop_name + "' has no 'until' condition");
    if (!has_do) d_.error(loc(n), "loop '" + s.loop_name + "' has no 'do' list");
    return s;
  }

  void parse_result(const YAML::Node& v, FileDoc& doc) {
    if (!v.IsMap()) {
      d_.error(loc(v), "expected a mapping with 'success' and 'record'");
      return;
    }
    for_each_key(v, kResultKeys, "result key", [&](const std::string& key, const YAML::Node&, const YAML::Node& val) {
      if (key == "success") {
        if (auto c = condition(val, "a bool expression")) doc.success = c;
      } else if (key == "cause") {
        if (auto c = condition(val, "a string value name")) {
          if (c->expr->op != Expr::Op::Name) d_.error(c->loc, "'cause' takes a string value name, got '" + c->text() + "'");
          c->expr = nullptr;
          doc.cause = c;
        }
      } else if (key == "record") {
        std::vector<std::pair<std::string, Loc>> rec;
        if (!val.IsSequence()) d_.error(loc(val), "expected a list of value names to record");
        else
          for (const auto& item : val)
            if (auto s = scalar(item, "a value name")) rec.emplace_back(*s, loc(item));
        doc.record = rec;
      }
    });
  }

  fs::path file_;
  Diagnostics& d_;
  const std::string* text_;
};

void merge(Pipeline& p, FileDoc&& doc, Diagnostics& d) {
  if (doc.name) p.name = *doc.name;
  if (doc.description) p.description = *doc.description;
  for (auto& dir : doc.plugin_path) p.plugin_path.push_back(dir);
  for (auto& ov : doc.stages) {
    StageDecl* st = p.stage(ov.name);
    if (!st) {
      if (!ov.plugin) {
        d.error(ov.loc, "stage '" + ov.name + "' has no 'plugin'" +
                            (p.chain.size() > 1 ? " and is not declared in the file it extends" : ""));
        continue;
      }
      p.stages.push_back(StageDecl{ov.name, ov.plugin->first, ov.loc, ov.plugin->second, {}, nullptr, {}});
      st = &p.stages.back();
    } else if (ov.plugin && ov.plugin->first != st->plugin) {
      // Another plugin: the base's params belonged to the old one.
      st->plugin = ov.plugin->first;
      st->plugin_loc = ov.plugin->second;
      st->params.clear();
    }
    for (auto& [k, v] : ov.params) st->params[k] = std::move(v);
  }
  if (doc.program) {
    p.program = std::move(*doc.program);
    p.program_loc = doc.program_loc;
  }
  for (auto& a : doc.params) {
    auto it = std::find_if(p.params.begin(), p.params.end(), [&](const Assignment& x) { return x.value == a.value; });
    if (it != p.params.end()) *it = std::move(a);
    else p.params.push_back(std::move(a));
  }
  // A sub-program of the same name replaces the parent's whole.
  for (auto& sp : doc.subprograms) {
    auto it = std::find_if(p.subprograms.begin(), p.subprograms.end(), [&](const SubProgram& x) { return x.name == sp.name; });
    if (it != p.subprograms.end()) *it = std::move(sp);
    else p.subprograms.push_back(std::move(sp));
  }
  if (doc.success) p.success = doc.success;
  if (doc.cause) p.cause = doc.cause;
  if (doc.record) p.record = std::move(*doc.record);
}

Step* find_loop(std::vector<Step>& steps, const std::string& name) {
  for (auto& s : steps) {
    if (s.kind == Step::Kind::Loop && s.loop_name == name) return &s;
    if (Step* f = find_loop(s.then_steps, name)) return f;
    if (Step* f = find_loop(s.else_steps, name)) return f;
  }
  return nullptr;
}

Step* find_loop(Pipeline& p, const std::string& name) {
  if (Step* f = find_loop(p.program, name)) return f;
  for (auto& sp : p.subprograms)
    if (Step* f = find_loop(sp.body, name)) return f;
  return nullptr;
}

void apply_override(Pipeline& p, const Override& o, Diagnostics& d) {
  Loc where{"--set " + o.key + "=" + o.value, 0, 0};
  auto dot = o.key.find('.');
  if (dot == std::string::npos) {
    auto it = std::find_if(p.params.begin(), p.params.end(), [&](const Assignment& a) { return a.value == o.key; });
    if (it == p.params.end()) {
      std::vector<std::string> names;
      for (const auto& a : p.params) names.push_back(a.value);
      d.error(where, "no pipeline param named '" + o.key + "'" + did_you_mean(o.key, names) +
                         "; expected 'stage.param=value', 'loop.budget=N' or 'PARAM=value' for a name under 'params'");
      return;
    }
    Diagnostics local;
    ExprPtr x = parse_expr(o.value, where, local);
    if (!x || !is_literal(*x)) {
      d.error(where, "pipeline param '" + o.key + "' takes a literal bool, int or double, got '" + o.value + "'");
      return;
    }
    it->expr = x;
    it->loc = where;
    return;
  }
  std::string head = o.key.substr(0, dot), tail = o.key.substr(dot + 1);
  if (tail == "budget") {
    if (Step* loop = find_loop(p, head)) {
      try {
        std::int64_t b = std::stoll(o.value);
        if (b < 1 || b > kMaxLoopBudget || std::to_string(b) != o.value) throw std::invalid_argument("");
        loop->budget = b;
        loop->budget_loc = where;
      } catch (...) {
        d.error(where, "expected a whole number of at least 1 (at most " + std::to_string(kMaxLoopBudget) + ") for the budget of loop '" +
                           head + "'");
      }
      return;
    }
  }
  StageDecl* st = p.stage(head);
  if (!st) {
    std::vector<std::string> names;
    for (const auto& s : p.stages) names.push_back(s.name);
    d.error(where, "no stage or loop named '" + head + "'" + did_you_mean(head, names));
    return;
  }
  RawValue r;
  r.loc = where;
  r.base_dir = fs::current_path();
  try {
    YAML::Node n = YAML::Load(o.value);
    if (n.IsSequence()) {
      r.kind = RawValue::Kind::List;
      for (const auto& item : n) {
        RawValue e = r;
        e.kind = RawValue::Kind::Scalar;
        e.scalar = item.IsScalar() ? item.Scalar() : "";
        r.items.push_back(e);
      }
    } else {
      r.scalar = o.value;
    }
  } catch (const YAML::Exception&) {
    r.scalar = o.value;
  }
  st->params[tail] = {where, r};
}

}  // namespace

const StageDecl* Pipeline::stage(const std::string& n) const {
  for (const auto& s : stages)
    if (s.name == n) return &s;
  return nullptr;
}
StageDecl* Pipeline::stage(const std::string& n) {
  for (auto& s : stages)
    if (s.name == n) return &s;
  return nullptr;
}
const SubProgram* Pipeline::subprogram(const std::string& n) const {
  for (const auto& s : subprograms)
    if (s.name == n) return &s;
  return nullptr;
}

namespace {
Pipeline parse_chain(const fs::path& file, const std::vector<Override>& overrides, const std::string* text) {
  Diagnostics d;
  Pipeline p;
  p.file = file;
  // Collect the chain child-first, then merge base-first.
  std::vector<FileDoc> docs;
  fs::path current = file;
  std::optional<Loc> from;
  std::set<fs::path> seen;  // canonical paths of the chain: linear in its length
  while (true) {
    std::error_code ec;
    fs::path canon = fs::weakly_canonical(current, ec);
    const bool cycle = !seen.insert(canon).second;
    if (p.chain.size() >= kMaxExtendsChain) {
      d.error(*from, "'extends' chain longer than " + std::to_string(kMaxExtendsChain) + " files: refused");
      break;
    }
    if (cycle) {
      std::string chain;
      for (const auto& c : p.chain) chain += c.string() + " -> ";
      d.error(*from, "'extends' cycle: " + chain + current.string());
      break;
    }
    if (!(text && p.chain.empty()) && !fs::exists(current, ec)) {
      d.error(from ? *from : Loc{current.string(), 0, 0},
              from ? "extended file '" + current.string() + "' does not exist" : "pipeline file does not exist");
      break;
    }
    std::string read;
    const std::string* doc_text = p.chain.empty() ? text : nullptr;
    if (!doc_text) {
      if (auto why = yaml_input::read_text(current, yaml_input::kMaxPipelineBytes, read)) {
        d.error(from ? *from : Loc{current.string(), 1, 1},
                std::string(from ? "extended file " : "pipeline file ") + *why + ": " + current.string());
        break;
      }
      doc_text = &read;
    } else if (doc_text->size() > yaml_input::kMaxPipelineBytes) {
      d.error({current.string(), 1, 1}, "pipeline text is more than " + std::to_string(yaml_input::kMaxPipelineBytes) +
                                            " bytes: refused");
      break;
    }
    p.chain.push_back(current);
    FileParser fp(current, d, doc_text);
    docs.push_back(fp.parse());
    if (!docs.back().extends) break;
    from = docs.back().extends->second;
    current = docs.back().extends->first;
  }
  for (auto it = docs.rbegin(); it != docs.rend(); ++it) merge(p, std::move(*it), d);
  if (d.empty() && p.program.empty())
    d.error({file.string(), 1, 1}, "pipeline has no 'program' (its own or one it extends)");
  if (!d.empty()) throw LoadError(std::move(d));
  for (const auto& o : overrides) apply_override(p, o, p.override_errors);
  return p;
}
}  // namespace

Pipeline parse_pipeline(const fs::path& file, const std::vector<Override>& overrides) {
  return parse_chain(file, overrides, nullptr);
}

Pipeline parse_pipeline_text(const std::string& text, const fs::path& file) { return parse_chain(file, {}, &text); }

Pipeline load_pipeline(const fs::path& file, const Registry& registry, const std::vector<Override>& overrides) {
  Pipeline p = parse_pipeline(file, overrides);
  validate_pipeline(p, registry);
  return p;
}

}  // namespace bcse
