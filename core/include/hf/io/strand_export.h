// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "hf/expected.h"
#include "hf/field/vector_field.h"
#include "hf/strands/strand_set.h"

namespace hf {

// === Options and counts

/// \brief Output formats of `hairflow generate --out`.
enum class ExportFormat { Vtp, Obj, Hair, Usda, Vti };

/// \brief How `formatObj` writes polylines.
struct ObjOptions {
  /// One 2-index `l a b` record per segment instead of one `l` record per strand: for
  /// importers that keep only the first segment of a longer `l` (Blender 3.4's default
  /// Wavefront importer). VTK reads both forms; trimesh reads neither (a point cloud).
  bool segments = false;
};

/// \brief Format options of `writeStrands` (each applies to its format only).
struct ExportOptions {
  ObjOptions obj;
};

/// \brief What every strand format carries of a StrandSet.
///
/// The one rule of all strand formats (.vtp, .obj, .hair, .usda): a strand that stopped at its
/// root (one node, no segment) is left out, because none of the formats can hold it faithfully
/// (OBJ and USD linear curves need two vertices, VTK rejects one-point lines, and a 0-segment
/// .hair strand shifts every later strand's directions in readers that skip it). Every written
/// strand has at least two points, and its `s` runs from 0 at the root to 1 at the tip.
struct ExportCounts {
  std::size_t strands = 0;   ///< strands written
  std::size_t points = 0;    ///< points written (the sum of their node counts)
  std::size_t rootOnly = 0;  ///< strands left out because they are only their root
};

/// \brief The strand and point counts every strand format writes for `strands` (the report
/// states these next to the grown counts). Linear in the strand count.
ExportCounts exportedCounts(const StrandSet& strands);

/// \brief The format a file name asks for by its extension, or an error naming the extension.
Expected<ExportFormat> exportFormatFor(const std::filesystem::path& path);

// === Formats (every strand format follows `ExportCounts`' rule; numbers in single precision)

/// \brief VTK XML PolyData (.vtp): one polyline per strand; cell arrays `wisp` (Int32), `master`
/// (UInt8, 0/1), `stop` (UInt8, StopReason codes); point array `s` (Float32, k/(n-1));
/// field data `units` ("metres"), `axes` ("right-handed, +Y up") and `source`.
std::string formatVtp(const StrandSet& strands);
/// \brief Wavefront OBJ: a comment header (counts, units, axes), `v` records, then one `l`
/// record per strand, root first (or one per segment with `options.segments`).
std::string formatObj(const StrandSet& strands, const ObjOptions& options = {});
/// \brief Cem Yuksel's binary .hair: 128-byte header (segments and points arrays, default
/// thickness 0.1 mm, an info string naming the writer, metres and +Y up), segment counts and
/// float points.
/// \throws InvalidInput if a strand has more than 65,536 nodes (the format's limit).
std::string formatHair(const StrandSet& strands);
/// \brief USD ASCII (.usda) with one linear BasisCurves prim holding every strand: constant
/// widths (0.1 mm), an extent padded by half the width, uniform primvars `wisp`, `master`,
/// `stop` and the vertex primvar `s`.
std::string formatUsda(const StrandSet& strands);
/// \brief VTK XML ImageData (.vti) of the field: point arrays `vectors` (Float32 x3),
/// `magnitude`, `constrained` (UInt8), `hops` (Int32: graph distance to the nearest
/// constrained node, -2 inside the head, -1 unreached) and `curve` (Int32: the index of the
/// curve that constrains the node, -1 none); field data `units`, `axes`, `source` and
/// `sentinels` saying the same.
std::string formatVti(const VectorField& field);

/// \brief `strands` in a strand format (.vtp, .obj, .hair or .usda), or an error naming
/// `path` (a .hair strand over 65,536 nodes, or .vti, which holds the field).
Expected<std::string> formatStrands(const StrandSet& strands, ExportFormat format,
                                    const std::filesystem::path& path,
                                    const ExportOptions& options = {});

// === Files

/// \brief Writes strands in the format the extension names, atomically.
Expected<void> writeStrands(const StrandSet& strands, const std::filesystem::path& path,
                            const ExportOptions& options = {});
/// \brief Writes the field as .vti, atomically.
Expected<void> writeField(const VectorField& field, const std::filesystem::path& path);

}  // namespace hf
