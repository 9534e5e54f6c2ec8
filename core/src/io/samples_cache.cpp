// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/io/samples_cache.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <string_view>
#include <system_error>
#include <vector>

#include "hf/io/atomic_file.h"

namespace hf {
namespace {

/// Bumped whenever HeadSamples' arrays or their meaning change: older entries then miss.
constexpr std::uint64_t kFormatVersion = 1;
constexpr std::string_view kMagic = "HFSAMPLE";
constexpr std::size_t kKeptEntries = 16;
constexpr std::size_t kHeaderBytes = 8 + 8 + 8;  // magic, version, key
constexpr std::size_t kChecksumBytes = 8;

/// A 64-bit hash of `bytes`, a word at a time (corruption detection and keys, not security).
std::uint64_t hashBytes(std::string_view bytes, std::uint64_t h) {
  constexpr std::uint64_t kMul = 0x9E3779B97F4A7C15ull;
  auto mix = [&](std::uint64_t w) {
    h ^= w + (h << 6) + (h >> 2);
    h *= kMul;
    h ^= h >> 31;
  };
  std::size_t i = 0;
  for (; i + 8 <= bytes.size(); i += 8) {
    std::uint64_t w;
    std::memcpy(&w, bytes.data() + i, 8);
    mix(w);
  }
  std::uint64_t tail = 0;
  std::memcpy(&tail, bytes.data() + i, bytes.size() - i);
  mix(tail ^ (static_cast<std::uint64_t>(bytes.size()) << 56));
  return h;
}

template <typename T>
std::string_view viewOf(const std::vector<T>& values) {
  return {reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T)};
}

void putWord(std::string& out, std::uint64_t w) { out.append(reinterpret_cast<const char*>(&w), 8); }

std::uint64_t wordAt(std::string_view bytes, std::size_t at) {
  std::uint64_t w;
  std::memcpy(&w, bytes.data() + at, 8);
  return w;
}

/// The whole file in one read, or nullopt when it cannot be read.
std::optional<std::string> readAll(const std::filesystem::path& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::string bytes(static_cast<std::size_t>(size), '\0');
  if (!in.read(bytes.data(), static_cast<std::streamsize>(size)) || in.peek() != std::char_traits<char>::eof()) {
    return std::nullopt;  // shorter or longer than it said a moment ago: being replaced
  }
  return bytes;
}

/// The samples an entry holds, or nullopt unless every check passes.
std::optional<HeadSamples> parseEntry(std::string_view bytes, std::uint64_t key,
                                      const std::shared_ptr<const HeadModel>& head, const Grid& grid) {
  if (bytes.size() < kHeaderBytes + kChecksumBytes) return std::nullopt;
  if (bytes.substr(0, 8) != kMagic || wordAt(bytes, 8) != kFormatVersion || wordAt(bytes, 16) != key) {
    return std::nullopt;
  }
  const std::size_t body = bytes.size() - kChecksumBytes;
  if (hashBytes(bytes.substr(0, body), key) != wordAt(bytes, body)) return std::nullopt;
  return HeadSamples::fromBytes(head, grid, bytes.substr(kHeaderBytes, body - kHeaderBytes));
}

/// Removes the oldest entries beyond the most recent kKeptEntries (best effort).
void prune(const std::filesystem::path& folder) {
  std::error_code ec;
  std::vector<std::pair<std::filesystem::file_time_type, std::filesystem::path>> entries;
  for (const auto& e : std::filesystem::directory_iterator(folder, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("samples-", 0) == 0 && e.path().extension() == ".bin") {
      entries.emplace_back(e.last_write_time(ec), e.path());
    }
  }
  if (entries.size() <= kKeptEntries) return;
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (std::size_t i = kKeptEntries; i < entries.size(); ++i) std::filesystem::remove(entries[i].second, ec);
}

}  // namespace

const char* samplesCacheOutcomeName(SamplesCacheOutcome outcome) {
  switch (outcome) {
    case SamplesCacheOutcome::Off: return "off";
    case SamplesCacheOutcome::Hit: return "hit";
    case SamplesCacheOutcome::Miss: return "miss";
    case SamplesCacheOutcome::Rebuilt: return "rebuilt";
  }
  return "?";
}

std::uint64_t samplesCacheKey(const HeadModel& head, const Grid& grid) {
  const TriangleMesh& mesh = head.mesh();
  std::uint64_t h = hashBytes(viewOf(mesh.vertices), kFormatVersion);
  h = hashBytes(viewOf(mesh.faces), h);
  h = hashBytes(viewOf(head.scalpFaces()), h);
  const std::array<double, 4> placement{grid.origin.x(), grid.origin.y(), grid.origin.z(), grid.cell};
  h = hashBytes({reinterpret_cast<const char*>(placement.data()), sizeof placement}, h);
  return hashBytes({reinterpret_cast<const char*>(grid.dims.data()), sizeof grid.dims}, h);
}

std::filesystem::path samplesCacheFile(const std::filesystem::path& folder, const HeadModel& head,
                                       const Grid& grid) {
  char name[40];
  std::snprintf(name, sizeof name, "samples-%016llx.bin",
                static_cast<unsigned long long>(samplesCacheKey(head, grid)));
  return folder / name;
}

CachedSamples cachedHeadSamples(std::shared_ptr<const HeadModel> head, const Grid& grid,
                                const std::filesystem::path& folder) {
  if (folder.empty()) return {std::make_shared<const HeadSamples>(head, grid), SamplesCacheOutcome::Off};
  const std::uint64_t key = samplesCacheKey(*head, grid);
  const std::filesystem::path file = samplesCacheFile(folder, *head, grid);
  SamplesCacheOutcome outcome = SamplesCacheOutcome::Miss;
  std::error_code ec;
  if (std::filesystem::exists(file, ec)) {
    if (const auto bytes = readAll(file)) {
      if (auto samples = parseEntry(*bytes, key, head, grid)) {
        return {std::make_shared<const HeadSamples>(std::move(*samples)), SamplesCacheOutcome::Hit};
      }
    }
    outcome = SamplesCacheOutcome::Rebuilt;
  }
  auto samples = std::make_shared<const HeadSamples>(head, grid);
  std::string entry(kMagic);
  putWord(entry, kFormatVersion);
  putWord(entry, key);
  entry += samples->toBytes();
  putWord(entry, hashBytes(entry, key));
  std::filesystem::create_directories(folder, ec);
  if (!ec && writeFileAtomically(file, entry, Durability::Atomic)) prune(folder);
  return {std::move(samples), outcome};
}

}  // namespace hf
