#include "bcse/framework/registry.hpp"

#include <set>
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

void Registry::add_stage(StageSpec spec, StageFactory factory) {
  if (spec.type.empty()) throw std::invalid_argument("stage registered without a type name");
  if (!factory) throw std::invalid_argument("stage '" + spec.type + "' registered without a factory");
  if (spec.ops.empty()) throw std::invalid_argument("stage '" + spec.type + "' declares no ops");
  std::set<std::string> names;
  for (const auto& p : spec.params)
    if (!names.insert(p.name).second)
      throw std::invalid_argument("stage '" + spec.type + "' declares param '" + p.name + "' twice");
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
