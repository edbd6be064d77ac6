// The stage: a configured instance of a plugin type that a pipeline program calls.
//
// A stage offers one or more operations ("ops"); each op declares typed ports.
// A program step `call: reasoner.point` runs op `point` of instance `reasoner`
// with its ports bound to named values.
#pragma once

#include "bcse/export.hpp"
#include "bcse/params.hpp"
#include "bcse/value.hpp"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace bcse {

class GroundTruth;
class RobotDriver;

enum class PortDir { In, Out };

struct PortSpec {
  std::string name;
  std::string type;  ///< a ValueType name: "bool", "RgbdFrame", ...
  PortDir dir = PortDir::In;
  std::string description;
  bool optional = false;  ///< inputs only: the step may leave it unbound
};

struct OpSpec {
  std::string name;
  std::string description;
  std::vector<PortSpec> ports;
};

BCSE_API PortSpec in_port(std::string name, std::string type, std::string desc, bool optional = false);
BCSE_API PortSpec out_port(std::string name, std::string type, std::string desc);

/// What a plugin registers for each stage type.
struct StageSpec {
  std::string type{};  ///< unique registered name, "<role>.<name>", e.g. "reasoner.oracle"
  std::string role{};  ///< "reasoner", "robot_driver", ... or "generic" (filled by Registrar::add)
  std::string description{};
  std::vector<ParamSpec> params{};
  std::vector<OpSpec> ops{};  ///< filled from the role for role stages
  /// Features of what this stage's outputs carry, e.g. "signed_distance" for a map.
  std::vector<std::string> provides{};
  /// Features its inputs need, as "port:feature", e.g. "map:signed_distance"; the
  /// validator traces each bound input to the stage that wrote it.
  std::vector<std::string> requires_features{};
};

/// Evaluation stages score the method; they are not part of it. A stage is one
/// when its type is in the `metric.` namespace ("metric.grasp"): its ground-truth
/// reads are recorded as evaluation, not as the method's (run record:
/// `evaluation_ground_truth` vs `method_ground_truth`).
inline bool is_evaluation_stage(std::string_view type) { return type.substr(0, 7) == "metric."; }

/// One episode: a scene (or recording) and one query on it.
struct EpisodeSpec {
  std::string scene;        ///< path of the scene file or recording folder; empty if none
  std::string query;        ///< query id within the scene
  std::string instruction;  ///< the instruction text given to the robot
  std::uint64_t seed = 0;   ///< per-episode seed derived from the run seed
  int index = 0;            ///< position of the episode in the run
};

/// The ports of one step call.
class BCSE_API Io {
 public:
  virtual ~Io();
  /// The bound input value, or nullptr for an unbound optional port.
  virtual const Value* input(std::string_view port) const = 0;
  virtual void output(std::string_view port, Value v) = 0;

  template <typename T>
  const T& in(std::string_view port) const {
    return require(port).as<T>();
  }
  template <typename T>
  const T* in_opt(std::string_view port) const {
    const Value* v = input(port);
    return v ? &v->as<T>() : nullptr;
  }
  template <typename T>
  void out(std::string_view port, T v) {
    output(port, Value::make<T>(std::move(v)));
  }

 private:
  const Value& require(std::string_view port) const;
};

enum class LogLevel { Debug, Info, Warn, Error };

/// What the framework offers a stage while it is configured and runs.
class BCSE_API Context {
 public:
  virtual ~Context();
  virtual const std::string& instance_name() const = 0;
  /// Seed for this stage in this episode: derived from the run seed, the
  /// instance name and the episode's seed (scene, query, trial), so runs are
  /// reproducible and an episode meets the same draws wherever it runs.
  virtual std::uint64_t seed() const = 0;
  virtual void log(LogLevel level, std::string_view message) const = 0;
  /// The folder where this episode's artefacts go.
  virtual std::filesystem::path output_dir() const = 0;
  /// Simulation ground truth, or nullptr when the episode has none (real robot,
  /// replay). Every call is recorded: the run record names the stage as having
  /// read ground truth, so its results are marked as such.
  virtual const GroundTruth* ground_truth() = 0;
  /// The episode's robot driver (for reachability checks), or nullptr.
  virtual RobotDriver* robot() = 0;
};

class BCSE_API Stage {
 public:
  virtual ~Stage();
  /// Called once after construction with the validated params.
  virtual void configure(const Params& params, Context& ctx);
  /// Called before each episode; a stage drops its per-episode state here.
  virtual void reset(const EpisodeSpec& episode, Context& ctx);
  /// Runs one op. Throwing ends the episode with the message as its cause.
  virtual void run(std::string_view op, Io& io, Context& ctx) = 0;
};

}  // namespace bcse
