// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <filesystem>
#include <string>

#include "hf/expected.h"
#include "hf/pipeline.h"

namespace hf::widgets {

// === Offscreen rendering

/// \brief Renders `result` as a `HairScene` seen from `view` into a `width` x `height` PNG.
///
/// Renders offscreen through X: when DISPLAY names no reachable display, a private Xvfb is
/// started for the call and stopped afterwards (see `VirtualDisplay`), and DISPLAY is restored.
/// The PNG is written to a temporary file in the target folder and renamed over `png`, so a
/// reader never sees a partial file. VTK errors raised while rendering or writing are caught
/// and returned. Not thread-safe (it may set DISPLAY); call from one thread at a time.
/// \param view "front", "side", "back" or "top" (see `HairScene::setView`).
/// \param width image width, pixels, in [1, 16384].
/// \param height image height, pixels, in [1, 16384].
/// \param png the file to write; its folder must exist.
/// \returns ErrorCode::BadParameter for an unknown view or size; ErrorCode::WriteFailed when no
///   X display can be had, rendering fails, or the file cannot be written.
Expected<void> renderResultToPng(const hf::PipelineResult& result, const std::string& view,
                                 int width, int height, const std::filesystem::path& png);

}  // namespace hf::widgets
