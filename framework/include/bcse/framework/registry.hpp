// Registered stage types and the shared objects that provided them.
#pragma once

#include "bcse/plugin.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace bcse {

struct PluginLibrary {
  std::string name;
  std::string version;
  std::string fingerprint;
  std::filesystem::path path;  ///< empty for stages linked statically
};

struct StageType {
  StageSpec spec;
  StageFactory factory;
  const PluginLibrary* library = nullptr;
};

class Registry : public Registrar {
 public:
  /// Registration of `lib`'s stages goes through add_stage while this is set.
  void begin_library(PluginLibrary lib);
  void end_library();
  void add_stage(StageSpec spec, StageFactory factory) override;
  /// The checks add_stage makes of a spec on its own (a type name, a factory,
  /// ops, each op and param named once, each port once per op, min <= max, a
  /// default within range); throws std::invalid_argument naming the problem.
  static void check_spec(const StageSpec& spec, const StageFactory& factory);

  const StageType* find(const std::string& type) const;
  std::vector<std::string> type_names() const;
  const std::map<std::string, StageType>& types() const { return types_; }
  const std::vector<std::unique_ptr<PluginLibrary>>& libraries() const { return libs_; }

 private:
  std::map<std::string, StageType> types_;
  std::vector<std::unique_ptr<PluginLibrary>> libs_;
  PluginLibrary* current_ = nullptr;
};

}  // namespace bcse
