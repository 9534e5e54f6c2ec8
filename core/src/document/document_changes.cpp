// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/document/document_changes.h"

#include <utility>
#include <vector>

namespace hf {
namespace {

namespace fs = std::filesystem;

/// `file` (absolute) named from `baseDir`: relative when both share a root, else absolute.
std::string pathFrom(const fs::path& file, const fs::path& baseDir) {
  if (baseDir.empty()) return file.lexically_normal().string();
  const fs::path absoluteFile = fs::absolute(file).lexically_normal();
  const fs::path absoluteBase = fs::absolute(baseDir).lexically_normal();
  if (absoluteFile.root_name() != absoluteBase.root_name()) return absoluteFile.string();
  const fs::path relative = absoluteFile.lexically_relative(absoluteBase);
  return relative.empty() ? absoluteFile.string() : relative.string();
}

/// A relative mesh path `path` written for `oldBase`, rewritten for `newBase`.
std::string rebasedPath(const std::string& path, const fs::path& oldBase, const fs::path& newBase) {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  return pathFrom(oldBase / path, newBase);
}

/// Removes `items[index]`; an index out of range changes nothing.
template <class T>
void eraseAt(std::vector<T>& items, std::size_t index) {
  if (index < items.size()) items.erase(items.begin() + static_cast<std::ptrdiff_t>(index));
}

}  // namespace

DocumentState rebased(const DocumentState& state, const fs::path& newBaseDir) {
  if (state.baseDir == newBaseDir) return state;
  DocumentState out = state;
  out.baseDir = newBaseDir;
  out.document.head.mesh = rebasedPath(state.document.head.mesh, state.baseDir, newBaseDir);
  out.document.head.scalp.mesh =
      rebasedPath(state.document.head.scalp.mesh, state.baseDir, newBaseDir);
  return out;
}

HairstyleDocument withCurveAdded(const HairstyleDocument& document, HairCurve curve) {
  HairstyleDocument out = document;
  out.curves.push_back(std::move(curve));
  return out;
}

HairstyleDocument withCurveRemoved(const HairstyleDocument& document, std::size_t index) {
  HairstyleDocument out = document;
  eraseAt(out.curves, index);
  return out;
}

HairstyleDocument withHead(const HairstyleDocument& document, const fs::path& meshFile,
                           const fs::path& baseDir) {
  HairstyleDocument out = document;
  out.head.mesh = pathFrom(meshFile, baseDir);
  out.head.scale = 1.0;
  out.head.scalp.mesh.clear();
  return out;
}

HairstyleDocument withEditAdded(const HairstyleDocument& document, WispEdit edit) {
  HairstyleDocument out = document;
  out.edits.push_back(std::move(edit));
  return out;
}

HairstyleDocument withEditRemoved(const HairstyleDocument& document, std::size_t index) {
  HairstyleDocument out = document;
  eraseAt(out.edits, index);
  return out;
}

HairstyleDocument withEditMoved(const HairstyleDocument& document, std::size_t from,
                                std::size_t to) {
  HairstyleDocument out = document;
  if (from >= out.edits.size() || to >= out.edits.size() || from == to) return out;
  WispEdit moved = std::move(out.edits[from]);
  out.edits.erase(out.edits.begin() + static_cast<std::ptrdiff_t>(from));
  out.edits.insert(out.edits.begin() + static_cast<std::ptrdiff_t>(to), std::move(moved));
  return out;
}

HairstyleDocument withEditEnabled(const HairstyleDocument& document, std::size_t index,
                                  bool enabled) {
  HairstyleDocument out = document;
  if (index < out.edits.size()) out.edits[index].enabled = enabled;
  return out;
}

std::optional<std::string> changedParameter(const HairstyleDocument& before,
                                            const HairstyleDocument& after) {
  if (before.curves != after.curves || before.edits != after.edits) return std::nullopt;
  std::optional<std::string> changed;
  for (const ParameterSection& section : kParameterSections) {
    for (const Parameter* parameter : section.parameters) {
      if (sameParameter(before, after, *parameter)) continue;
      if (changed) return std::nullopt;
      changed = std::string(parameter->key);
    }
  }
  return changed;
}

}  // namespace hf
