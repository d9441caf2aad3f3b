#pragma once
// Internal: the FNV-1a hash of the weights fingerprint and the sidecar checksum, and its hex form.
#include <bit>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace zoo::detail {

/// FNV-1a, 64 bit: simple, stable across platforms and builds (the fingerprint is stored in files).
struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* p, size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (size_t i = 0; i < n; ++i) {
      h ^= b[i];
      h *= 1099511628211ull;
    }
  }
  void u64(std::uint64_t v) {
    unsigned char b[8];
    for (int i = 0; i < 8; ++i) b[i] = static_cast<unsigned char>(v >> (8 * i));
    bytes(b, 8);
  }
  void i64(long long v) { u64(static_cast<std::uint64_t>(v)); }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v == 0.0 ? 0.0 : v)); }  // -0 == +0
  void str(std::string_view s) {
    u64(s.size());
    bytes(s.data(), s.size());
  }
};

/// The hash of a byte string (the sidecar's checksum).
inline std::uint64_t fnv_checksum(std::string_view bytes) {
  Fnv f;
  f.bytes(bytes.data(), bytes.size());
  return f.h;
}

/// 16 lower-case hexadecimal digits.
inline std::string hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

}  // namespace zoo::detail
