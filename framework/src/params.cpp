#include "bcse/params.hpp"

#include <stdexcept>

namespace bcse {

const char* to_string(ParamType t) {
  switch (t) {
    case ParamType::Bool: return "bool";
    case ParamType::Int: return "int";
    case ParamType::Double: return "double";
    case ParamType::String: return "string";
    case ParamType::Path: return "path";
    case ParamType::DoubleList: return "list of double";
  }
  return "?";
}

ParamSpec param_bool(std::string name, bool def, std::string desc) {
  return {std::move(name), ParamType::Bool, def, {}, {}, {}, std::move(desc), {}};
}
ParamSpec param_int(std::string name, std::int64_t def, std::optional<double> min, std::optional<double> max,
                    std::string desc) {
  return {std::move(name), ParamType::Int, def, min, max, {}, std::move(desc), {}};
}
ParamSpec param_double(std::string name, double def, std::optional<double> min, std::optional<double> max,
                       std::string desc) {
  return {std::move(name), ParamType::Double, def, min, max, {}, std::move(desc), {}};
}
ParamSpec param_string(std::string name, std::string def, std::vector<std::string> choices, std::string desc) {
  return {std::move(name), ParamType::String, std::move(def), {}, {}, std::move(choices), std::move(desc), {}};
}
ParamSpec param_path(std::string name, std::string def, std::string desc) {
  return {std::move(name), ParamType::Path, std::move(def), {}, {}, {}, std::move(desc), {}};
}
ParamSpec param_list(std::string name, std::vector<double> def, std::string desc) {
  return {std::move(name), ParamType::DoubleList, std::move(def), {}, {}, {}, std::move(desc), {}};
}
ParamSpec param_list_fixed(std::string name, std::vector<double> def, std::string desc) {
  const std::size_t n = def.size();
  return {std::move(name), ParamType::DoubleList, std::move(def), {}, {}, {}, std::move(desc), n};
}

const ParamValue& Params::at(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw std::out_of_range("no param '" + name + "'");
  return it->second;
}

template <typename T>
static const T& typed(const ParamValue& v, const std::string& name, const char* want) {
  if (auto p = std::get_if<T>(&v)) return *p;
  throw std::logic_error("param '" + name + "' is not of type " + want);
}

bool Params::get_bool(const std::string& n) const { return typed<bool>(at(n), n, "bool"); }
std::int64_t Params::get_int(const std::string& n) const { return typed<std::int64_t>(at(n), n, "int"); }
double Params::get_double(const std::string& n) const {
  const ParamValue& v = at(n);
  if (auto i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  return typed<double>(v, n, "double");
}
const std::string& Params::get_string(const std::string& n) const {
  return typed<std::string>(at(n), n, "string");
}
const std::vector<double>& Params::get_list(const std::string& n) const {
  return typed<std::vector<double>>(at(n), n, "list of double");
}

}  // namespace bcse
