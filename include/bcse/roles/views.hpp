// View generation and scoring for active perception.
#pragma once

#include "bcse/roles/belief.hpp"

namespace bcse {

class BCSE_API ViewGenerator : public Stage {
 public:
  static constexpr const char* role = "view_generator";
  static std::vector<OpSpec> role_ops();

  /// Candidate camera poses around high-probability regions; feasible ones only.
  virtual ViewList generate(const Belief& belief, const Map& map, Context& ctx) = 0;

  void run(std::string_view op, Io& io, Context& ctx) final;
};

class BCSE_API ViewScorer : public Stage {
 public:
  static constexpr const char* role = "view_scorer";
  static std::vector<OpSpec> role_ops();

  /// Sets every candidate's score; the framework returns them best first.
  virtual void score(ViewList& views, const Belief& belief, const Map& map, Context& ctx) = 0;

  void run(std::string_view op, Io& io, Context& ctx) final;
};

}  // namespace bcse
