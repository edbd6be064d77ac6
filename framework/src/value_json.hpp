// JSON forms of values and params for run records (framework-internal).
#pragma once

#include "bcse/params.hpp"
#include "bcse/value.hpp"

#include <nlohmann/json.hpp>

namespace bcse {

nlohmann::json value_to_json(const Value& v);
nlohmann::json param_to_json(const ParamValue& v);

}  // namespace bcse
