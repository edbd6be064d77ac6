// Reads an instruction the way the oracle can: against the event record it was given, by the
// words the scene's queries use ("the handle of the mug that was moved first", "the cup that
// covers the ball", "the object that was covered last", "put into the basket").
#pragma once

#include <bcse/types.hpp>

#include <functional>
#include <optional>
#include <string>

namespace bcse::oracle {

struct Reference {
  std::string target;  ///< "object" or "object.part"
  int event = -1;      ///< index in the record of the event that singles it out
};

/// The object (and part) the instruction refers to, or nullopt when no event of the record
/// matches it. `has_part("mug.handle")` says whether a part exists.
std::optional<Reference> resolve_instruction(const std::string& instruction, const EventRecord& events,
                                             const std::function<bool(const std::string&)>& has_part);

/// "cover blue_cup ball": the event's words, as Select's cue.
std::string describe(const Event& e);

}  // namespace bcse::oracle
