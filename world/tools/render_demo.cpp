// Developer tool: renders a scene's outputs into a folder (what `bcse scene render` will call).
#include <bcse/world/outputs.hpp>

#include <cstdlib>
#include <iostream>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: world_render SCENE OUT_DIR [SEED]\n";
    return 2;
  }
  try {
    const auto files = bcse::world::render_scene_outputs(argv[1], argv[2], argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 0);
    for (const auto& f : files) std::cout << f.string() << "\n";
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
