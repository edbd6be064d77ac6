// Developer tool: world_generate SEED KIND OUT_DIR (what `bcse scene generate` will call).
#include <bcse/world/outputs.hpp>

#include <cstdlib>
#include <iostream>

int main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: world_generate SEED visible|occluded|heavy_occlusion OUT_DIR\n";
    return 2;
  }
  try {
    std::cout << bcse::world::generate_scene(std::strtoull(argv[1], nullptr, 10), bcse::world::parse_scene_kind(argv[2]), argv[3])
                     .string()
              << "\n";
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
