// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "hf/geometry/grid.h"
#include "hf/geometry/head_model.h"
#include "hf/geometry/head_samples.h"

namespace hf {

// === The on-disk cache of head samples

/// \brief How a request for a head's samples was served.
enum class SamplesCacheOutcome {
  Off,      ///< no cache folder: built
  Hit,      ///< read from a valid cache entry
  Miss,     ///< no entry yet: built and stored
  Rebuilt,  ///< an entry was there but corrupt, truncated or not for this head and grid: built and stored
};
/// \brief Lower-case name ("off", "hit", "miss", "rebuilt").
const char* samplesCacheOutcomeName(SamplesCacheOutcome outcome);

/// \brief Samples and how they were obtained.
struct CachedSamples {
  std::shared_ptr<const HeadSamples> samples;
  SamplesCacheOutcome outcome = SamplesCacheOutcome::Off;
};

/// \brief The cache key of `head`'s samples on `grid`: a 64-bit hash of the mesh's vertices and
/// faces, its scalp faces, the grid's origin, cell and dimensions, and the entry format's version.
std::uint64_t samplesCacheKey(const HeadModel& head, const Grid& grid);

/// \brief The file in `folder` that holds (or would hold) `head`'s samples on `grid`.
std::filesystem::path samplesCacheFile(const std::filesystem::path& folder, const HeadModel& head,
                                       const Grid& grid);

/// \brief `head`'s samples on `grid`, read from `folder` when it holds a valid entry for them,
/// built (and stored there atomically) otherwise. An entry is trusted only when its size, format
/// version, key, array sizes, index ranges and checksum all agree; anything else is rebuilt
/// and overwritten. An empty `folder` turns the cache off. Failing to create the folder or to
/// store the entry is not an error (the samples are built all the same); entries beyond the 16
/// most recently written are removed.
/// \throws InvalidInput as `HeadSamples` does.
CachedSamples cachedHeadSamples(std::shared_ptr<const HeadModel> head, const Grid& grid,
                                const std::filesystem::path& folder);

}  // namespace hf
