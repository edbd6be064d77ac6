// The program checker behind validate_pipeline (internal).
#pragma once

#include "bcse/framework/pipeline.hpp"

namespace bcse {

/// Checks the program and sub-programs of a pipeline whose stages have their
/// types set; reports every problem into `d` and fills the value types.
void check_program(Pipeline& p, const Registry& registry, Diagnostics& d);

}  // namespace bcse
