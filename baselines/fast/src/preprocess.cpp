#include "fast/preprocess.h"

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace fast {
namespace {

constexpr char kMagic[8] = {'F', 'A', 'S', 'T', 'H', 'T', '0', '3'};

// FNV-1a over the mesh's coordinates and indices and the decomposition's options: the
// cache key.
std::uint64_t content_hash(const ccd::Mesh& mesh, const DecompositionOptions& options) {
  std::uint64_t h = 14695981039346656037ull;
  auto mix = [&](const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) h = (h ^ p[i]) * 1099511628211ull;
  };
  for (const ccd::Vec3& v : mesh.vertices) mix(v.data(), 3 * sizeof(double));
  for (const auto& t : mesh.triangles) mix(t.data(), sizeof t);
  mix(&options.tolerance, sizeof options.tolerance);
  mix(&options.max_depth, sizeof options.max_depth);
  const std::int32_t bound = static_cast<std::int32_t>(options.bound);
  mix(&bound, sizeof bound);
  return h;
}

struct CacheHeader {
  char magic[8];
  std::uint64_t hash;
  std::uint64_t pieces;
  double decomposition_seconds;
  double tree_seconds;
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

bool read_cache(const std::string& path, std::uint64_t hash, Preprocessed& out) {
  std::ifstream in(path, std::ios::binary);
  CacheHeader h{};
  if (!in.read(reinterpret_cast<char*>(&h), sizeof h)) return false;
  if (std::memcmp(h.magic, kMagic, sizeof kMagic) != 0 || h.hash != hash) return false;
  try {
    out.tree = std::make_shared<const HullTree>(HullTree::load(in));
  } catch (const std::runtime_error&) {
    return false;  // a damaged file is rebuilt
  }
  out.stats.pieces = h.pieces;
  out.stats.decomposition_seconds = h.decomposition_seconds;
  out.stats.tree_seconds = h.tree_seconds;
  return true;
}

void write_cache(const std::string& path, std::uint64_t hash, const Preprocessed& p) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  const std::string partial = path + ".partial";
  {
    std::ofstream out(partial, std::ios::binary);
    CacheHeader h{};
    std::memcpy(h.magic, kMagic, sizeof kMagic);
    h.hash = hash;
    h.pieces = p.stats.pieces;
    h.decomposition_seconds = p.stats.decomposition_seconds;
    h.tree_seconds = p.stats.tree_seconds;
    out.write(reinterpret_cast<const char*>(&h), sizeof h);
    p.tree->save(out);
    if (!out) throw ccd::InputError(partial + ": cannot write the FAST cache");
  }
  std::filesystem::rename(partial, path);
}

}  // namespace

std::string default_cache_dir() {
  const char* dir = std::getenv("FAST_CACHE_DIR");
  return dir != nullptr && *dir != '\0' ? dir : "results/cache/fast";
}

Preprocessed preprocess(const ccd::Mesh& mesh, const std::string& cache_dir, PatchBound bound, bool rebuild) {
  const auto start = std::chrono::steady_clock::now();
  const WeldedMesh welded = weld(mesh);
  require_closed_manifold(mesh, check_manifold(welded));

  const DecompositionOptions options = default_decomposition_options(welded, bound);
  Preprocessed p;
  p.stats.decomposition = bound;
  const std::uint64_t hash = content_hash(mesh, options);
  if (!cache_dir.empty()) {
    char name[32];
    std::snprintf(name, sizeof name, "%016llx.fht", static_cast<unsigned long long>(hash));
    p.stats.cache_file = (std::filesystem::path(cache_dir) / name).string();
    if (!rebuild && read_cache(p.stats.cache_file, hash, p)) {
      p.stats.from_cache = true;
      return p;
    }
  }
  const ConvexDecomposition decomposition = decompose_convex(welded, options);
  p.stats.pieces = decomposition.patch_count();
  p.stats.decomposition_seconds = seconds_since(start);
  const auto tree_start = std::chrono::steady_clock::now();
  p.tree = std::make_shared<const HullTree>(welded, decomposition);
  p.stats.tree_seconds = seconds_since(tree_start);
  if (!cache_dir.empty()) write_cache(p.stats.cache_file, hash, p);
  return p;
}

}  // namespace fast
