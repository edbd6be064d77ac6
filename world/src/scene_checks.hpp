// Checks of a whole scene after its entries were read: where bodies are and
// whether its events can happen. Geometry only (no physics), so `scene check`
// reports them with the file's locations.
#pragma once

#include <bcse/world/scene.hpp>

#include <string>
#include <vector>

namespace bcse::world::detail {

struct ScenePlacementProblem {
  SourcePos where;
  std::string what, expected;
};

/// Penetration (the shortest move that separates two solids' bounds) beyond which
/// two written poses are "inside each other", and depth
/// below the table top that counts as "under the table", metres.
constexpr double kMaxInterpenetration = 0.005;

/// Bodies off the table top (their centre outside it), bodies written with a z
/// that puts them under the table top, and pairs of bodies whose collision solids
/// (world::solids: a cup's staves, a basket's boards, a shelf's boards) are inside
/// each other. Containment is allowed because the solids of a basket, cover or
/// shelf leave their inside free. A body written without z is checked where the
/// loader rests it: World's rule (file order, lowest free surface under its centre
/// and corners) applied to the bounds of the other bodies' solids.
std::vector<ScenePlacementProblem> placement_problems(const Scene& scene);

/// Events whose objects cannot fit: put_into an opening narrower than the object,
/// cover with a cup whose inside is narrower or lower than the covered object.
std::vector<ScenePlacementProblem> event_fit_problems(const Scene& scene);

}  // namespace bcse::world::detail
