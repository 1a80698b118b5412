// FNV-1a, 64 bit: a cheap checksum that catches truncated or corrupted files (not an
// authenticator).
#pragma once
#include <cstddef>
#include <cstdint>

namespace semdp {

inline uint64_t Fnv1a(const char* data, size_t n) {
  uint64_t h = 1469598103934665603ULL;
  for (size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ULL;
  }
  return h;
}

}  // namespace semdp
