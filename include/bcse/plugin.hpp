// The plugin entry point. A plugin is a shared object exporting one C function,
// `bcse_plugin_entry`, that returns a plain descriptor. The loader checks the ABI
// version and build fingerprint before it calls any C++ in the plugin, then calls
// `register_stages` once. Nothing registers through static initialisers.
//
//   static void register_stages(bcse::Registrar& r) {
//     r.add<MyReasoner>({.type = "reasoner.mine", .description = "...", .params = {...}});
//   }
//   BCSE_PLUGIN("my_plugin", "1.0.0", register_stages)
#pragma once

#include "bcse/export.hpp"
#include "bcse/stage.hpp"

#include <functional>
#include <memory>
#include <type_traits>

#define BCSE_ABI_VERSION 4u
#define BCSE_SDK_VERSION "0.1"

#define BCSE_STR2(x) #x
#define BCSE_STR(x) BCSE_STR2(x)
/// What must match between the core and a plugin for C++ types to be shared:
/// SDK version, C++ library ABI and Eigen's alignment.
#define BCSE_BUILD_FINGERPRINT                                                    \
  "sdk=" BCSE_SDK_VERSION ";libstdc++=" BCSE_STR(_GLIBCXX_RELEASE) ";cxx11abi=" \
  BCSE_STR(_GLIBCXX_USE_CXX11_ABI) ";eigen=" BCSE_STR(EIGEN_WORLD_VERSION) "." \
  BCSE_STR(EIGEN_MAJOR_VERSION) ";eigen_align=" BCSE_STR(EIGEN_MAX_STATIC_ALIGN_BYTES)

namespace bcse {

using StageFactory = std::function<std::unique_ptr<Stage>()>;

class BCSE_API Registrar {
 public:
  virtual ~Registrar();
  /// Registers a stage type. Throws if the spec is malformed.
  virtual void add_stage(StageSpec spec, StageFactory factory) = 0;

  /// Registers S; for a role stage (S derives from a role interface such as
  /// Reasoner) the role name and ops are filled in from the role.
  template <typename S>
  void add(StageSpec spec) {
    if constexpr (requires { S::role; }) {
      spec.role = S::role;
      spec.ops = S::role_ops();
    } else if (spec.role.empty()) {
      spec.role = "generic";
    }
    add_stage(std::move(spec), [] { return std::unique_ptr<Stage>(std::make_unique<S>()); });
  }
};

}  // namespace bcse

extern "C" {
/// Plain data only: read by the loader before any C++ call into the plugin.
struct bcse_plugin_descriptor {
  unsigned abi_version;
  const char* build_fingerprint;
  const char* name;
  const char* version;
  void (*register_stages)(bcse::Registrar* registrar);
};
}

#define BCSE_PLUGIN(NAME, VERSION, REGISTER_FN)                                         \
  static void bcse_plugin_register_(bcse::Registrar* r) { REGISTER_FN(*r); }             \
  extern "C" __attribute__((visibility("default"))) const bcse_plugin_descriptor*       \
  bcse_plugin_entry() {                                                                  \
    static const bcse_plugin_descriptor d{BCSE_ABI_VERSION, BCSE_BUILD_FINGERPRINT, NAME, \
                                          VERSION, &bcse_plugin_register_};              \
    return &d;                                                                           \
  }
