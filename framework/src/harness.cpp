#include "bcse/testing.hpp"

#include "bcse/framework/pipeline.hpp"

#include <iostream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace bcse::testing {

struct StageHarness::Ctx : Context {
  std::string name = "under_test";
  std::uint64_t base_seed = 1;
  std::uint64_t episode = 0;
  const std::string& instance_name() const override { return name; }
  std::uint64_t seed() const override { return base_seed * 6364136223846793005ull + episode; }
  void log(LogLevel, std::string_view m) const override { std::clog << "[" << name << "] " << m << "\n"; }
  std::filesystem::path output_dir() const override { return std::filesystem::temp_directory_path(); }
  const GroundTruth* truth = nullptr;
  int truth_reads = 0;
  const GroundTruth* ground_truth() override {
    ++truth_reads;
    return truth;
  }
  RobotDriver* robot() override { return nullptr; }
};

StageHarness::StageHarness(const StageSpec& spec, std::unique_ptr<Stage> stage,
                           const std::map<std::string, std::string>& overrides, std::uint64_t seed)
    : spec_(spec), stage_(std::move(stage)), ctx_(std::make_unique<Ctx>()) {
  ctx_->base_seed = seed;
  // Params go through the pipeline validator, so tests see the same checks and errors.
  // Params go through the pipeline validator's checks, so tests see the same errors.
  StageDecl d;
  d.name = "under_test";
  d.plugin = spec_.type;
  StageType type{spec_, {}, nullptr};
  d.type = &type;
  for (const auto& [k, v] : overrides) {
    RawValue r;
    r.scalar = v;
    r.base_dir = std::filesystem::current_path();
    r.loc = {"<harness>", 0, 0};
    if (v.size() >= 2 && v.front() == '[' && v.back() == ']') {
      r.kind = RawValue::Kind::List;
      std::stringstream body(v.substr(1, v.size() - 2));
      for (std::string item; std::getline(body, item, ',');) {
        RawValue e = r;
        e.kind = RawValue::Kind::Scalar;
        e.scalar = item.substr(item.find_first_not_of(' ') == std::string::npos ? 0 : item.find_first_not_of(' '));
        while (!e.scalar.empty() && e.scalar.back() == ' ') e.scalar.pop_back();
        r.items.push_back(e);
      }
    }
    d.params[k] = {r.loc, r};
  }
  Diagnostics diags;
  resolve_params(d, diags);
  if (!diags.empty()) throw std::invalid_argument(diags.str());
  stage_->configure(d.resolved, *ctx_);
  reset();
}

StageHarness::~StageHarness() = default;
StageHarness::StageHarness(StageHarness&&) noexcept = default;

Context& StageHarness::context() { return *ctx_; }
void StageHarness::set_ground_truth(const GroundTruth* truth) { ctx_->truth = truth; }
int StageHarness::ground_truth_reads() const { return ctx_->truth_reads; }

void StageHarness::reset(const EpisodeSpec& episode) {
  ctx_->episode = static_cast<std::uint64_t>(episode.index);
  stage_->reset(episode, *ctx_);
}

namespace {
class MapIo : public Io {
 public:
  MapIo(const OpSpec& op, const std::map<std::string, Value>& in) : op_(op), in_(in) {}
  const Value* input(std::string_view port) const override {
    auto it = in_.find(std::string(port));
    return it == in_.end() ? nullptr : &it->second;
  }
  void output(std::string_view port, Value v) override {
    for (const auto& p : op_.ports)
      if (p.dir == PortDir::Out && p.name == port) {
        if (v.type() != p.type)
          throw std::logic_error("output '" + p.name + "' written as " + v.type() + ", declared " + p.type);
        out[p.name] = std::move(v);
        return;
      }
    throw std::logic_error("op '" + op_.name + "' has no output port '" + std::string(port) + "'");
  }
  std::map<std::string, Value> out;

 private:
  const OpSpec& op_;
  const std::map<std::string, Value>& in_;
};
}  // namespace

std::map<std::string, Value> StageHarness::run(const std::string& op, const std::map<std::string, Value>& inputs) {
  const OpSpec* spec = nullptr;
  for (const auto& o : spec_.ops)
    if (o.name == op) spec = &o;
  if (!spec) throw std::invalid_argument("stage '" + spec_.type + "' has no op '" + op + "'");
  for (const auto& [name, v] : inputs) {
    const PortSpec* port = nullptr;
    for (const auto& p : spec->ports)
      if (p.dir == PortDir::In && p.name == name) port = &p;
    if (!port) throw std::invalid_argument("op '" + op + "' has no input port '" + name + "'");
    if (port->type != v.type())
      throw std::invalid_argument("input '" + name + "' is " + v.type() + ", port takes " + port->type);
  }
  for (const auto& p : spec->ports)
    if (p.dir == PortDir::In && !p.optional && !inputs.count(p.name))
      throw std::invalid_argument("required input '" + p.name + "' of op '" + op + "' not given");
  MapIo io(*spec, inputs);
  stage_->run(op, io, *ctx_);
  for (const auto& p : spec->ports)
    if (p.dir == PortDir::Out && !io.out.count(p.name))
      throw std::logic_error("op '" + op + "' did not write output '" + p.name + "'");
  return io.out;
}

}  // namespace bcse::testing
