// libFuzzer target: any bytes given to the pipeline loader end in a valid
// pipeline or a LoadError, never a crash, hang or sanitizer report.
#include "bcse/framework/pipeline.hpp"
#include "bcse/plugin.hpp"

#include <cstdint>
#include <string>

namespace {

class Echo : public bcse::Stage {
 public:
  void run(std::string_view, bcse::Io& io, bcse::Context&) override { io.out("y", io.in<double>("x")); }
};

const bcse::Registry& registry() {
  static bcse::Registry reg = [] {
    bcse::Registry r;
    using namespace bcse;
    r.add<Echo>({.type = "fuzz.echo",
                 .description = "y = x",
                 .params = {param_double("gain", 1, 0, 2, ""), param_int("n", 1, 1, 9, ""),
                            param_string("mode", "a", {"a", "b"}, ""), param_list("w", {1}, ""),
                            param_path("file", "", ""), param_bool("flag", false, "")},
                 .ops = {{"apply", "", {in_port("x", "double", ""), out_port("y", "double", "")}},
                         {"start", "", {out_port("x", "double", ""), out_port("ok", "bool", "")}}}});
    return r;
  }();
  return reg;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    bcse::Pipeline p = bcse::parse_pipeline_text(text, "/nonexistent/fuzz.yaml");
    bcse::validate_pipeline(p, registry());
    (void)bcse::to_yaml(p);
  } catch (const bcse::LoadError&) {
  }
  return 0;
}
