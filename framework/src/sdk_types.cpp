// Out-of-line members of SDK types: their vtables and typeinfo live here, once.
#include "bcse/ground_truth.hpp"
#include "bcse/plugin.hpp"
#include "bcse/roles/mapping.hpp"
#include "bcse/stage.hpp"
#include "bcse/value.hpp"

#include <stdexcept>

namespace bcse {

void Value::check(std::string_view wanted) const {
  if (!ptr_) throw std::logic_error("empty value read as '" + std::string(wanted) + "'");
  if (type_ != wanted)
    throw std::logic_error("value of type '" + type_ + "' read as '" + std::string(wanted) + "'");
}

Io::~Io() = default;
Context::~Context() = default;
Stage::~Stage() = default;
void Stage::configure(const Params&, Context&) {}
void Stage::reset(const EpisodeSpec&, Context&) {}
GroundTruth::~GroundTruth() = default;
Registrar::~Registrar() = default;
Map::~Map() = default;

const Value& Io::require(std::string_view port) const {
  const Value* v = input(port);
  if (!v) throw std::logic_error("input port '" + std::string(port) + "' is not bound");
  return *v;
}

PortSpec in_port(std::string name, std::string type, std::string desc, bool optional) {
  return PortSpec{std::move(name), std::move(type), PortDir::In, std::move(desc), optional};
}
PortSpec out_port(std::string name, std::string type, std::string desc) {
  return PortSpec{std::move(name), std::move(type), PortDir::Out, std::move(desc), false};
}

}  // namespace bcse
