// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>
#include <string>

#include "hf/expected.h"
#include "hf/field/vector_field.h"
#include "hf/strands/strand_set.h"

namespace hf {

/// \brief Output formats of `hairflow generate --out`.
enum class ExportFormat { Vtp, Obj, Hair, Usda, Vti };

/// \brief The format a file name asks for by its extension, or an error naming the extension.
Expected<ExportFormat> exportFormatFor(const std::filesystem::path& path);

/// \brief VTK XML PolyData (.vtp): one polyline per strand; cell arrays `wisp` (Int32), `master`
/// (UInt8, 0/1), `stop` (UInt8, StopReason codes); point array `s` (Float32, k/(n-1)).
std::string formatVtp(const StrandSet& strands);
/// \brief Wavefront OBJ: `v` records, then one `l` record per strand, root first.
std::string formatObj(const StrandSet& strands);
/// \brief Cem Yuksel's binary .hair: 128-byte header, segment counts and float points.
/// \throws InvalidInput if a strand has more than 65,536 nodes (the format's limit).
std::string formatHair(const StrandSet& strands);
/// \brief USD ASCII (.usda) with one linear BasisCurves prim holding every strand.
std::string formatUsda(const StrandSet& strands);
/// \brief VTK XML ImageData (.vti) of the field: point arrays `vectors` (Float32 x3),
/// `magnitude`, `constrained` (UInt8), `hops` (Int32) and `curve` (Int32).
std::string formatVti(const VectorField& field);

/// \brief Writes strands in the format the extension names, atomically.
Expected<void> writeStrands(const StrandSet& strands, const std::filesystem::path& path);
/// \brief Writes the field as .vti, atomically.
Expected<void> writeField(const VectorField& field, const std::filesystem::path& path);

}  // namespace hf
