// The weights sidecar (PROJECT.zoo.CHECKSUM.weights): a binary cache of the skin weights with the fingerprint of what
// they were computed for and a checksum; see docs/project_format.md.
#include <algorithm>
#include <bit>
#include <cstring>
#include <filesystem>
#include <string>

#include "fnv_hash.h"
#include "weights_sidecar.h"
#include "zoo/atomic_file.h"
#include "zoo/error.h"
#include "zoo/project.h"
#include "zoo/util.h"

namespace zoo {

namespace {

constexpr char kSidecarMagic[8] = {'Z', 'O', 'O', 'W', 'G', 'H', 'T', 'S'};
constexpr size_t kSidecarHeader = 48;  // magic 8, version/#V/#bones/K 4 x u32, 3 x u64 hashes

using detail::hex64;

void put_u32(std::string& s, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
void put_u64(std::string& s, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
std::uint32_t get_u32(const std::string& s, size_t at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + i])) << (8 * i);
  return v;
}
std::uint64_t get_u64(const std::string& s, size_t at) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(static_cast<unsigned char>(s[at + i])) << (8 * i);
  return v;
}

std::string sidecar_bytes(const CachedWeights& cw) {
  const WeightsFingerprint& fp = cw.fingerprint;
  validate_skin_weights(cw.weights, fp.vertex_count, fp.bone_count, "cached weights");
  const SkinWeights& w = cw.weights;
  const size_t n = static_cast<size_t>(w.vertex_count()) * static_cast<size_t>(w.influences);
  std::string s;
  s.reserve(kSidecarHeader + n * 12 + 8);
  s.append(kSidecarMagic, 8);
  put_u32(s, kWeightsSidecarVersion);
  put_u32(s, static_cast<std::uint32_t>(fp.vertex_count));
  put_u32(s, static_cast<std::uint32_t>(fp.bone_count));
  put_u32(s, static_cast<std::uint32_t>(w.influences));
  put_u64(s, fp.mesh_hash);
  put_u64(s, fp.skeleton_hash);
  put_u64(s, fp.settings_hash);
  for (Eigen::Index i = 0; i < w.bone.rows(); ++i)
    for (Eigen::Index k = 0; k < w.bone.cols(); ++k) put_u32(s, static_cast<std::uint32_t>(w.bone(i, k)));
  for (Eigen::Index i = 0; i < w.weight.rows(); ++i)
    for (Eigen::Index k = 0; k < w.weight.cols(); ++k) put_u64(s, std::bit_cast<std::uint64_t>(w.weight(i, k)));
  put_u64(s, detail::fnv_checksum(s));
  return s;
}

CachedWeights parse_sidecar(const std::string& path, const std::string& s, std::uint64_t* checksum) {
  auto fail = [&](const std::string& what) -> void { throw ParseError(path, 0, what); };
  if (s.size() < 8 || std::memcmp(s.data(), kSidecarMagic, 8) != 0)
    fail(s.empty() ? "empty file, not a ZooWorld weights cache" : "not a ZooWorld weights cache (wrong magic)");
  if (s.size() < kSidecarHeader + 8)
    fail("truncated: " + std::to_string(s.size()) + " bytes, shorter than the header (" +
         std::to_string(kSidecarHeader + 8) + " bytes at least)");
  const std::uint32_t version = get_u32(s, 8);
  if (version > static_cast<std::uint32_t>(kWeightsSidecarVersion))
    fail("written by a newer ZooWorld (weights cache version " + std::to_string(version) + "; this one reads " +
         std::to_string(kWeightsSidecarVersion) + ")");
  if (version == 0) fail("corrupt header: version 0");
  const std::uint32_t nv = get_u32(s, 12), nb = get_u32(s, 16), k = get_u32(s, 20);
  if (nv == 0 || nv > 500000000u) fail("corrupt header: vertex count " + std::to_string(nv));
  if (nb == 0 || nb > 1000000u) fail("corrupt header: bone count " + std::to_string(nb));
  if (k < 1 || k > static_cast<std::uint32_t>(kMaxInfluences))
    fail("corrupt header: " + std::to_string(k) + " influences per vertex (1.." + std::to_string(kMaxInfluences) + ")");
  const size_t n = static_cast<size_t>(nv) * k;
  const size_t expected = kSidecarHeader + n * 12 + 8;
  if (s.size() < expected)
    fail("truncated: " + std::to_string(s.size()) + " bytes, expected " + std::to_string(expected) + " for " +
         std::to_string(nv) + " vertices x " + std::to_string(k) + " influences");
  if (s.size() > expected)
    fail(std::to_string(s.size() - expected) + " unexpected bytes after the end (expected " + std::to_string(expected) +
         " bytes for " + std::to_string(nv) + " vertices x " + std::to_string(k) + " influences)");
  const std::uint64_t stored = get_u64(s, expected - 8);
  const std::uint64_t actual = detail::fnv_checksum(std::string_view(s).substr(0, expected - 8));
  if (stored != actual)
    fail("corrupt: checksum mismatch (stored " + hex64(stored) + ", content " + hex64(actual) + ")");
  CachedWeights cw;
  cw.fingerprint.vertex_count = static_cast<int>(nv);
  cw.fingerprint.bone_count = static_cast<int>(nb);
  cw.fingerprint.mesh_hash = get_u64(s, 24);
  cw.fingerprint.skeleton_hash = get_u64(s, 32);
  cw.fingerprint.settings_hash = get_u64(s, 40);
  SkinWeights& w = cw.weights;
  w.influences = static_cast<int>(k);
  w.bone.resize(nv, k);
  w.weight.resize(nv, k);
  size_t at = kSidecarHeader;
  for (std::uint32_t i = 0; i < nv; ++i)
    for (std::uint32_t j = 0; j < k; ++j, at += 4) w.bone(i, j) = static_cast<int>(get_u32(s, at));
  for (std::uint32_t i = 0; i < nv; ++i)
    for (std::uint32_t j = 0; j < k; ++j, at += 8) w.weight(i, j) = std::bit_cast<double>(get_u64(s, at));
  try {
    validate_skin_weights(w, static_cast<int>(nv), static_cast<int>(nb), "weights");
  } catch (const InvalidInput& e) {
    fail(std::string("invalid content: ") + e.what());
  }
  if (checksum) *checksum = stored;
  return cw;
}

}  // namespace

std::string weights_sidecar_path(const std::string& project_path, std::uint64_t checksum) {
  return project_path + "." + hex64(checksum) + ".weights";
}

std::string weights_sidecar_path(const std::string& project_path) { return project_path + ".weights"; }

std::vector<std::string> weights_sidecar_files(const std::string& project_path) {
  const std::filesystem::path p(project_path);
  const std::string name = p.filename().string();
  std::vector<std::string> out = content_named_files(p.parent_path().string(), name + ".", ".weights");
  std::error_code ec;
  if (std::filesystem::exists(weights_sidecar_path(project_path), ec))
    out.push_back(weights_sidecar_path(project_path));
  std::sort(out.begin(), out.end());
  return out;
}

namespace detail {

std::string weights_sidecar_bytes(const CachedWeights& weights) { return sidecar_bytes(weights); }

std::uint64_t weights_sidecar_checksum(const std::string& bytes) { return get_u64(bytes, bytes.size() - 8); }

}  // namespace detail

std::uint64_t write_weights_sidecar(const std::string& path, const CachedWeights& weights) {
  const std::string bytes = sidecar_bytes(weights);
  write_file_durably(path, bytes);
  return get_u64(bytes, bytes.size() - 8);
}

CachedWeights read_weights_sidecar(const std::string& path, std::uint64_t* checksum) {
  return parse_sidecar(path, read_file_bytes(path, "weights cache"), checksum);
}

}  // namespace zoo
