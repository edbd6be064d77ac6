// Stage parameters: declared with type, default, range and description, and
// validated against those declarations when a pipeline loads.
#pragma once

#include "bcse/export.hpp"

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace bcse {

enum class ParamType { Bool, Int, Double, String, Path, DoubleList };
BCSE_API const char* to_string(ParamType t);

using ParamValue = std::variant<bool, std::int64_t, double, std::string, std::vector<double>>;

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::Double;
  ParamValue default_value;
  std::optional<double> min;  ///< inclusive; numbers (and every list element) only
  std::optional<double> max;
  std::vector<std::string> choices;  ///< allowed values of a String param; empty = any
  std::string description;
  std::optional<std::size_t> length;  ///< DoubleList only: the exact number of values; empty = any (ABI 4)
};

// Short constructors, so a stage's declaration reads as a table.
BCSE_API ParamSpec param_bool(std::string name, bool def, std::string desc);
BCSE_API ParamSpec param_int(std::string name, std::int64_t def, std::optional<double> min,
                             std::optional<double> max, std::string desc);
BCSE_API ParamSpec param_double(std::string name, double def, std::optional<double> min,
                                std::optional<double> max, std::string desc);
BCSE_API ParamSpec param_string(std::string name, std::string def, std::vector<std::string> choices,
                                std::string desc);
/// A file or folder; a relative value is resolved against the file that set it.
BCSE_API ParamSpec param_path(std::string name, std::string def, std::string desc);
BCSE_API ParamSpec param_list(std::string name, std::vector<double> def, std::string desc);
/// A list of exactly def.size() numbers (a joint vector, a position): checked when the pipeline loads.
BCSE_API ParamSpec param_list_fixed(std::string name, std::vector<double> def, std::string desc);

/// Resolved parameter values of one stage instance; every declared param is present.
class BCSE_API Params {
 public:
  Params() = default;
  explicit Params(std::map<std::string, ParamValue> values) : values_(std::move(values)) {}

  bool has(const std::string& name) const { return values_.count(name) != 0; }
  bool get_bool(const std::string& name) const;
  std::int64_t get_int(const std::string& name) const;
  double get_double(const std::string& name) const;  ///< an Int param reads as double too
  const std::string& get_string(const std::string& name) const;  ///< String and Path params
  const std::vector<double>& get_list(const std::string& name) const;
  const std::map<std::string, ParamValue>& values() const { return values_; }

 private:
  const ParamValue& at(const std::string& name) const;
  std::map<std::string, ParamValue> values_;
};

}  // namespace bcse
