// A harness for unit tests of stages: configure a stage with params checked
// against its declaration, run one op on named inputs, read the outputs.
#pragma once

#include "bcse/ground_truth.hpp"
#include "bcse/plugin.hpp"

#include <map>
#include <memory>
#include <string>

namespace bcse::testing {

class BCSE_API StageHarness {
 public:
  /// `overrides` are param values as they would be written in YAML; every one is
  /// checked against the spec (unknown names and bad values throw).
  StageHarness(const StageSpec& spec, std::unique_ptr<Stage> stage,
               const std::map<std::string, std::string>& overrides = {}, std::uint64_t seed = 1);
  ~StageHarness();

  template <typename S>
  static StageHarness of(const std::map<std::string, std::string>& overrides = {}, std::uint64_t seed = 1) {
    struct Collect : Registrar {
      StageSpec spec;
      void add_stage(StageSpec s, StageFactory) override { spec = std::move(s); }
    } c;
    c.template add<S>(S::spec());
    return StageHarness(c.spec, std::make_unique<S>(), overrides, seed);
  }

  /// Calls reset for a new episode (done once by the constructor).
  void reset(const EpisodeSpec& episode = {});
  /// Runs `op`; returns every output. Checks ports: unknown inputs, missing
  /// required inputs, wrong types and unwritten outputs throw.
  std::map<std::string, Value> run(const std::string& op, const std::map<std::string, Value>& inputs = {});
  Stage& stage() { return *stage_; }
  Context& context();
  /// What ctx.ground_truth() returns (nullptr by default), and how often it was read.
  void set_ground_truth(const GroundTruth* truth);
  int ground_truth_reads() const;

  StageHarness(StageHarness&&) noexcept;

 private:
  StageSpec spec_;
  std::unique_ptr<Stage> stage_;
  struct Ctx;
  std::unique_ptr<Ctx> ctx_;
};

}  // namespace bcse::testing
