// grasp_generator.antipodal: parallel-jaw grasps on the map around p*, after
// Dex-Net's antipodal sampler (contacts in a friction cone, from the signed
// distance's zero crossing) with GPD's finger support counts, pooled over
// virtual views of a fine local map (LERF-TOGO's procedure, as the paper uses),
// associated with the target, checked for a feasible motion through the robot
// driver, with a target-centred refinement view or abstention.
#pragma once

#include "fine_map.hpp"
#include "sampler.hpp"

#include <bcse/plugin.hpp>
#include <bcse/roles/grasp_generator.hpp>

#include <memory>
#include <optional>

namespace bcse::grasp {

class Antipodal final : public GraspGenerator {
 public:
  static StageSpec spec();
  void configure(const Params& params, Context& ctx) override;
  void reset(const EpisodeSpec& episode, Context& ctx) override;
  GraspProposal generate(const GraspRequest& request, Context& ctx) override;

  /// What the last generate() saw and did (tests, pictures, benchmarks).
  const SampleResult& last_sample() const { return last_; }
  const FineMap* fine_map() const { return fine_.get(); }
  const GripperGeometry& gripper() const { return gripper_; }

 private:
  /// Unknown share of a shell around the target (above its support).
  double unknown_around(const LocalGeometry& geo, const Vec3& p_star, double support_height) const;
  std::optional<ViewCandidate> refinement_view(const LocalGeometry& geo, const Vec3& p_star, double support_height,
                                               Context& ctx) const;
  void picture(const GraspProposal& p, const Vec3& p_star, Context& ctx) const;

  GripperGeometry gripper_;
  SamplerOptions options_;
  double fine_voxel_ = 0.003, fine_size_ = 0.2, truncation_ = 0.012;
  int min_target_points_ = 60, max_checks_ = 20, max_refinements_ = 2;
  double max_unknown_ = 0.35, refine_distance_ = 0.3;
  bool picture_ = true;
  double rest_overhang_ = 0.03;
  double planning_padding_ = 0.005, approach_distance_ = 0.08;

  // per episode
  std::unique_ptr<FineMap> fine_;
  std::vector<RgbdFrame> frames_;
  int refinements_ = 0, calls_ = 0;
  std::uint64_t seed_ = 0;
  SampleResult last_;
};

}  // namespace bcse::grasp
