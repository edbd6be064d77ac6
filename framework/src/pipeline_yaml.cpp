// The resolved pipeline written back as one self-contained YAML file.
#include "bcse/framework/pipeline.hpp"

#include <yaml-cpp/yaml.h>

namespace bcse {

namespace {

void emit_param(YAML::Emitter& e, const ParamValue& v) {
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::vector<double>>) {
          e << YAML::Flow << YAML::BeginSeq;
          for (double d : x) e << d;
          e << YAML::EndSeq;
        } else {
          e << x;
        }
      },
      v);
}

void emit_bindings(YAML::Emitter& e, const char* key, const std::vector<Binding>& bs) {
  bool any = false;
  for (const auto& b : bs) any |= !b.implicit;
  if (!any) return;
  e << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap;
  for (const auto& b : bs)
    if (!b.implicit) e << YAML::Key << b.port << YAML::Value << b.value;
  e << YAML::EndMap;
}

std::string cond(const Condition& c) { return c.text(); }

void emit_steps(YAML::Emitter& e, const std::vector<Step>& steps) {
  e << YAML::BeginSeq;
  for (const auto& s : steps) {
    if (s.kind == Step::Kind::Break) {
      e << "break";
      continue;
    }
    e << YAML::BeginMap;
    switch (s.kind) {
      case Step::Kind::Call:
        e << YAML::Key << "call" << YAML::Value << s.stage + "." + s.op;
        emit_bindings(e, "in", s.in);
        emit_bindings(e, "out", s.out);
        break;
      case Step::Kind::If:
        e << YAML::Key << "if" << YAML::Value << cond(s.cond);
        e << YAML::Key << "then" << YAML::Value;
        emit_steps(e, s.then_steps);
        if (!s.else_steps.empty()) {
          e << YAML::Key << "else" << YAML::Value;
          emit_steps(e, s.else_steps);
        }
        break;
      case Step::Kind::Loop:
        e << YAML::Key << "loop" << YAML::Value << s.loop_name;
        e << YAML::Key << "budget" << YAML::Value << s.budget;
        e << YAML::Key << "until" << YAML::Value << cond(s.cond);
        e << YAML::Key << "do" << YAML::Value;
        emit_steps(e, s.then_steps);
        break;
      case Step::Kind::For:
        e << YAML::Key << "for" << YAML::Value << s.var;
        e << YAML::Key << "in" << YAML::Value << to_string(*s.over);
        if (!s.index_var.empty()) e << YAML::Key << "index" << YAML::Value << s.index_var;
        if (s.reverse) e << YAML::Key << "reverse" << YAML::Value << true;
        if (s.budget > 0) e << YAML::Key << "budget" << YAML::Value << s.budget;
        if (s.cond.expr) e << YAML::Key << "until" << YAML::Value << cond(s.cond);
        e << YAML::Key << "do" << YAML::Value;
        emit_steps(e, s.then_steps);
        break;
      case Step::Kind::Set:
        e << YAML::Key << "set" << YAML::Value << YAML::Flow << YAML::BeginMap;
        for (const auto& a : s.sets) e << YAML::Key << a.value << YAML::Value << to_string(*a.expr);
        e << YAML::EndMap;
        break;
      case Step::Kind::Run:
        e << YAML::Key << "run" << YAML::Value << s.stage;
        emit_bindings(e, "in", s.in);
        emit_bindings(e, "out", s.out);
        break;
      case Step::Kind::Break: break;
    }
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
}

}  // namespace

std::string to_yaml(const Pipeline& p) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "bcse" << YAML::Value << 1;
  if (!p.name.empty()) e << YAML::Key << "name" << YAML::Value << p.name;
  if (!p.description.empty()) e << YAML::Key << "description" << YAML::Value << p.description;
  e << YAML::Key << "stages" << YAML::Value << YAML::BeginMap;
  for (const auto& st : p.stages) {
    e << YAML::Key << st.name << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "plugin" << YAML::Value << st.plugin;
    if (!st.resolved.values().empty()) {
      e << YAML::Key << "params" << YAML::Value << YAML::BeginMap;
      for (const auto& [k, v] : st.resolved.values()) {
        e << YAML::Key << k << YAML::Value;
        emit_param(e, v);
      }
      e << YAML::EndMap;
    }
    e << YAML::EndMap;
  }
  e << YAML::EndMap;
  e << YAML::Key << "program" << YAML::Value;
  emit_steps(e, p.program);
  if (!p.subprograms.empty()) {
    e << YAML::Key << "subprograms" << YAML::Value << YAML::BeginMap;
    for (const auto& sp : p.subprograms) {
      e << YAML::Key << sp.name << YAML::Value << YAML::BeginMap;
      for (const auto* ports : {&sp.in, &sp.out}) {
        if (ports->empty()) continue;
        e << YAML::Key << (ports == &sp.in ? "in" : "out") << YAML::Value << YAML::Flow << YAML::BeginMap;
        for (const auto& pd : *ports) e << YAML::Key << pd.name << YAML::Value << pd.type;
        e << YAML::EndMap;
      }
      e << YAML::Key << "do" << YAML::Value;
      emit_steps(e, sp.body);
      e << YAML::EndMap;
    }
    e << YAML::EndMap;
  }
  if (p.success) {
    e << YAML::Key << "result" << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "success" << YAML::Value << cond(*p.success);
    if (p.cause) e << YAML::Key << "cause" << YAML::Value << p.cause->value;
    if (!p.record.empty()) {
      e << YAML::Key << "record" << YAML::Value << YAML::Flow << YAML::BeginSeq;
      for (const auto& [n, l] : p.record) e << n;
      e << YAML::EndSeq;
    }
    e << YAML::EndMap;
  }
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace bcse
