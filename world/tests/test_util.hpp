// Helpers shared by the world tests.
#pragma once

#include <bcse/types.hpp>

#include <cstdint>
#include <vector>

namespace bcse::world::test {

/// FNV-1a over the bytes of a vector.
template <typename T>
std::uint64_t fnv(const std::vector<T>& v, std::uint64_t h = 1469598103934665603ull) {
  const auto* p = reinterpret_cast<const unsigned char*>(v.data());
  for (std::size_t i = 0; i < v.size() * sizeof(T); ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

}  // namespace bcse::world::test
