#include "bcse/framework/registry.hpp"

#include <set>
#include <variant>
#include <stdexcept>

namespace bcse {

void Registry::begin_library(PluginLibrary lib) {
  libs_.push_back(std::make_unique<PluginLibrary>(std::move(lib)));
  current_ = libs_.back().get();
}

void Registry::end_library() { current_ = nullptr; }

static std::string where(const PluginLibrary* lib) {
  if (!lib) return "(statically linked)";
  return lib->path.empty() ? "'" + lib->name + "' (statically linked)" : lib->path.string();
}

void Registry::check_spec(const StageSpec& spec, const StageFactory& factory) {
  const std::string& t = spec.type;
  if (t.empty()) throw std::invalid_argument("stage registered without a type name");
  if (!factory) throw std::invalid_argument("stage '" + t + "' registered without a factory");
  if (spec.ops.empty()) throw std::invalid_argument("stage '" + t + "' declares no ops");
  std::set<std::string> names;
  for (const auto& p : spec.params) {
    if (!names.insert(p.name).second) throw std::invalid_argument("stage '" + t + "' declares param '" + p.name + "' twice");
    if (p.min && p.max && !(*p.min <= *p.max))
      throw std::invalid_argument("stage '" + t + "' param '" + p.name + "' has min > max");
    const auto out_of_range = [&](double v) { return (p.min && !(v >= *p.min)) || (p.max && !(v <= *p.max)); };
    bool bad_default = false;
    if (const auto* d = std::get_if<double>(&p.default_value)) bad_default = out_of_range(*d);
    if (const auto* i = std::get_if<std::int64_t>(&p.default_value)) bad_default = out_of_range(static_cast<double>(*i));
    if (const auto* l = std::get_if<std::vector<double>>(&p.default_value))
      for (double v : *l) bad_default |= out_of_range(v);
    if (bad_default) throw std::invalid_argument("stage '" + t + "' param '" + p.name + "' has a default outside its range");
    if (p.length) {
      const auto* l = std::get_if<std::vector<double>>(&p.default_value);
      if (p.type != ParamType::DoubleList || !l)
        throw std::invalid_argument("stage '" + t + "' param '" + p.name + "' declares a length but is not a list");
      if (l->size() != *p.length)
        throw std::invalid_argument("stage '" + t + "' param '" + p.name + "' has a default of " + std::to_string(l->size()) +
                                    " values but declares length " + std::to_string(*p.length));
    }
  }
  std::set<std::string> ops;
  for (const auto& op : spec.ops) {
    if (op.name.empty()) throw std::invalid_argument("stage '" + t + "' declares an op without a name");
    if (!ops.insert(op.name).second) throw std::invalid_argument("stage '" + t + "' declares op '" + op.name + "' twice");
    std::set<std::string> ports;
    for (const auto& port : op.ports) {
      if (port.name.empty() || port.type.empty())
        throw std::invalid_argument("stage '" + t + "' op '" + op.name + "' declares a port without a name or type");
      if (!ports.insert(port.name).second)
        throw std::invalid_argument("stage '" + t + "' op '" + op.name + "' declares port '" + port.name + "' twice");
    }
  }
}

void Registry::add_stage(StageSpec spec, StageFactory factory) {
  check_spec(spec, factory);
  if (auto it = types_.find(spec.type); it != types_.end())
    throw std::invalid_argument("stage type '" + spec.type + "' is registered by both " +
                                where(it->second.library) + " and " + where(current_));
  std::string key = spec.type;
  types_.emplace(key, StageType{std::move(spec), std::move(factory), current_});
}

const StageType* Registry::find(const std::string& type) const {
  auto it = types_.find(type);
  return it == types_.end() ? nullptr : &it->second;
}

std::vector<std::string> Registry::type_names() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : types_) out.push_back(k);
  return out;
}

}  // namespace bcse
