// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include "hf/expected.h"
#include "hf/io/strand_export.h"
#include "hf/strands/strand_set.h"

namespace hf {

// === Results

/// \brief The strands of a strand file and what was left out of them.
struct StrandImport {
  /// Polylines root first, in the file's coordinates (metres as the file states them: a .usda's
  /// `metersPerUnit` is applied, the other formats carry no unit). Wisp ids are -1 unless the
  /// file carries a `wisp` array, master flags 0 unless it carries `master`, and stop reasons
  /// `StopReason::WeakField` (code 0, the ordinary end of growth) unless it carries `stop`.
  StrandSet strands;
  /// Strands of the file with fewer than 2 points (a .hair hair of 0 segments, an `l` record of
  /// one index, a curve of 0 or 1 vertices): left out and counted here, not an error.
  std::size_t skipped = 0;
};

// === Formats

/// \brief The strand format a file name asks for by its extension: .hair, .obj, .vtp, .usda
/// (and .usd, read when its bytes are USD text), or an error naming the extension (.usdc says to
/// convert with usdcat; .vti says it holds a field).
Expected<ExportFormat> importFormatFor(const std::filesystem::path& path);

// === Reading (hand-written bounded parsers: no count read from a file is allocated before the
// file's size is known to back it)

/// \brief The strands of `bytes` in `format`, with the count of strands left out.
/// \param name the file name used in messages.
/// \returns the strands, or a one-line error "name: what is wrong" (text formats add the line:
/// "name:12: what"): malformed content, non-finite coordinates, counts the bytes do not hold,
/// indices out of range, and the variants not read (compressed or appended .vtp data, binary
/// USD, non-linear BasisCurves, a .hair without a points array).
/// Linear in the size of `bytes`.
Expected<StrandImport> parseStrandImport(std::string_view bytes, ExportFormat format,
                                         const std::string& name);
/// \brief `parseStrandImport` of the file at `path`, its format told by the extension.
/// \returns as `parseStrandImport`, or an error naming the path when the extension is not a
/// strand format or the file cannot be read.
Expected<StrandImport> importStrands(const std::filesystem::path& path);

/// \brief The strands of a .hair, .obj, .vtp or .usda file, as polylines root first, in metres in
/// the file's coordinates (`importStrands` without the count of strands left out).
Expected<StrandSet> readStrands(const std::filesystem::path& path);
/// \brief The same from bytes already in memory; `name` is used in messages.
Expected<StrandSet> parseStrands(std::string_view bytes, ExportFormat format,
                                 const std::string& name);

}  // namespace hf
