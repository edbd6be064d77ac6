// libFuzzer target: any bytes given to the scene loader end in a Scene or a
// SceneError, never a crash, hang or sanitizer report. Mesh files resolve in a
// folder that does not exist, so only the YAML side is fuzzed.
#include <bcse/world/scene.hpp>

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)bcse::world::parse_scene(text, "fuzz.yaml", "/nonexistent");
  } catch (const bcse::world::SceneError&) {
  }
  return 0;
}
