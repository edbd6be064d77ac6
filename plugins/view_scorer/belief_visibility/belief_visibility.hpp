// view_scorer.belief_visibility: Eq. 5 of the paper. Per view, the belief mass a
// negative observation would downweight (the SDK's look-ahead with the belief's
// own observation model), weighted by the transmittance of Eq. 3.
#pragma once

#include <bcse/plugin.hpp>
#include <bcse/roles/views.hpp>

namespace bcse::views {

class BeliefVisibility : public ViewScorer {
 public:
  static StageSpec spec();
  void configure(const Params& params, Context& ctx) override;
  void score(ViewList& views, const ViewRequest& request, Context& ctx) override;

 private:
  LookAhead opt_;
  bool transmittance_ = true;
  int threads_ = 2;
};

}  // namespace bcse::views
