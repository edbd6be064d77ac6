// bcse plugins [--json]: every registered stage type with its ops, ports and params.
#include "commands.hpp"
#include "common.hpp"

#include <nlohmann/json.hpp>

#include <iostream>

namespace bcse::cli {
using nlohmann::json;

namespace {

json default_json(const ParamValue& v) {
  return std::visit([](const auto& x) { return json(x); }, v);
}

json spec_json(const StageType& t) {
  json j = {{"type", t.spec.type}, {"role", t.spec.role}, {"description", t.spec.description}};
  if (t.library) j["library"] = {{"name", t.library->name}, {"version", t.library->version}, {"path", t.library->path.string()}};
  json params = json::array();
  for (const auto& p : t.spec.params) {
    json pj = {{"name", p.name}, {"type", to_string(p.type)}, {"default", default_json(p.default_value)},
               {"description", p.description}};
    if (p.min) pj["min"] = *p.min;
    if (p.max) pj["max"] = *p.max;
    if (!p.choices.empty()) pj["choices"] = p.choices;
    if (p.length) pj["length"] = *p.length;
    params.push_back(pj);
  }
  j["params"] = params;
  json ops = json::array();
  for (const auto& op : t.spec.ops) {
    json ports = json::array();
    for (const auto& p : op.ports)
      ports.push_back({{"name", p.name}, {"type", p.type}, {"direction", p.dir == PortDir::In ? "in" : "out"},
                       {"optional", p.optional}, {"description", p.description}});
    ops.push_back({{"name", op.name}, {"description", op.description}, {"ports", ports}});
  }
  j["ops"] = ops;
  return j;
}

std::string default_text(const ParamSpec& p) {
  std::string s = default_json(p.default_value).dump();
  if (p.min || p.max)
    s += "  range [" + (p.min ? json(*p.min).dump() : "-inf") + ", " + (p.max ? json(*p.max).dump() : "inf") + "]";
  if (p.length) s += "  exactly " + std::to_string(*p.length) + " values";
  if (!p.choices.empty()) {
    s += "  one of";
    for (const auto& c : p.choices) s += " " + c;
  }
  return s;
}

void print_text(const StageType& t) {
  std::cout << t.spec.type << "  (" << t.spec.role << ")  " << t.spec.description << "\n";
  if (t.library) std::cout << "  from " << t.library->name << " " << t.library->version << "  " << t.library->path.string() << "\n";
  for (const auto& op : t.spec.ops) {
    std::cout << "  op " << op.name << ": " << op.description << "\n";
    for (const auto& p : op.ports)
      std::cout << "    " << (p.dir == PortDir::In ? "in  " : "out ") << p.name << ": " << p.type
                << (p.optional ? " (optional)" : "") << "  " << p.description << "\n";
  }
  for (const auto& p : t.spec.params)
    std::cout << "  param " << p.name << ": " << to_string(p.type) << " = " << default_text(p) << "  " << p.description << "\n";
}

}  // namespace

Command add_plugins_command(CLI::App& app, PluginOptions& plugins) {
  auto* sub = app.add_subcommand("plugins", "List every registered stage type with its ports and params");
  auto as_json = std::make_shared<bool>(false);
  sub->add_flag("--json", *as_json, "machine-readable output on stdout");
  return {sub, [&plugins, as_json]() {
            Registry reg;
            bool ok = load_all(reg, plugins, {}, true);
            if (*as_json) {
              json out = json::array();
              for (const auto& [name, t] : reg.types()) out.push_back(spec_json(t));
              std::cout << out.dump(2) << "\n";
            } else {
              for (const auto& [name, t] : reg.types()) {
                print_text(t);
                std::cout << "\n";
              }
            }
            return ok ? kOk : kInputError;
          }};
}

}  // namespace bcse::cli
