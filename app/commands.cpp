// SPDX-License-Identifier: GPL-3.0-or-later
#include "commands.h"

#include <QHash>
#include <functional>
#include <system_error>
#include <utility>
#include <vector>

namespace hf::app {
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

struct ParameterKey {
  const char* key;
  std::function<bool(const HairstyleDocument&, const HairstyleDocument&)> same;
};

/// Every parameter of the document with its key as `docs/document-format.md` spells it.
const std::vector<ParameterKey>& parameterKeys() {
  using D = const HairstyleDocument&;
  static const std::vector<ParameterKey> keys{
      {"head.mesh", [](D a, D b) { return a.head.mesh == b.head.mesh; }},
      {"head.scale", [](D a, D b) { return a.head.scale == b.head.scale; }},
      {"head.scalp.mesh", [](D a, D b) { return a.head.scalp.mesh == b.head.scalp.mesh; }},
      {"head.scalp.hairline.crown_depth",
       [](D a, D b) { return a.head.scalp.rule.crownDepth == b.head.scalp.rule.crownDepth; }},
      {"head.scalp.hairline.forehead_depth",
       [](D a, D b) { return a.head.scalp.rule.foreheadDepth == b.head.scalp.rule.foreheadDepth; }},
      {"head.scalp.hairline.face_normal_z",
       [](D a, D b) { return a.head.scalp.rule.faceNormalZ == b.head.scalp.rule.faceNormalZ; }},
      {"grid.cell", [](D a, D b) { return a.grid.cell == b.grid.cell; }},
      {"grid.padding", [](D a, D b) { return a.grid.padding == b.grid.padding; }},
      {"field.sigma", [](D a, D b) { return a.field.sigma == b.field.sigma; }},
      {"field.sampling", [](D a, D b) { return a.field.sampling == b.field.sampling; }},
      {"field.tie_offset", [](D a, D b) { return a.field.tieOffset == b.field.tieOffset; }},
      {"growth.step", [](D a, D b) { return a.growth.step == b.growth.step; }},
      {"growth.stop", [](D a, D b) { return a.growth.stop == b.growth.stop; }},
      {"growth.max_nodes", [](D a, D b) { return a.growth.maxNodes == b.growth.maxNodes; }},
      {"wisps.count", [](D a, D b) { return a.wisps.count == b.wisps.count; }},
      {"wisps.strands", [](D a, D b) { return a.wisps.strands == b.wisps.strands; }},
      {"wisps.density", [](D a, D b) { return a.wisps.density == b.wisps.density; }},
      {"wisps.length_spread",
       [](D a, D b) { return a.wisps.lengthSpread == b.wisps.lengthSpread; }},
      {"wisps.deviation", [](D a, D b) { return a.wisps.deviation == b.wisps.deviation; }},
      {"wisps.twist", [](D a, D b) { return a.wisps.twist == b.wisps.twist; }},
      {"seed", [](D a, D b) { return a.seed == b.seed; }},
  };
  return keys;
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
  if (index < out.curves.size()) {
    out.curves.erase(out.curves.begin() + static_cast<std::ptrdiff_t>(index));
  }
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
  if (index < out.edits.size()) {
    out.edits.erase(out.edits.begin() + static_cast<std::ptrdiff_t>(index));
  }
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
  for (const auto& parameter : parameterKeys()) {
    if (parameter.same(before, after)) continue;
    if (changed) return std::nullopt;
    changed = parameter.key;
  }
  return changed;
}

DocumentCommand::DocumentCommand(DocumentState before, DocumentState after, const QString& text,
                                 Apply apply, std::string mergeKey)
    : QUndoCommand(text),
      before_(std::move(before)),
      after_(std::move(after)),
      apply_(std::move(apply)),
      mergeKey_(std::move(mergeKey)) {}

void DocumentCommand::undo() {
  if (apply_) apply_(before_);
  // QUndoStack deletes a command that is obsolete after its undo.
  if (discardOnUndo_) setObsolete(true);
}

void DocumentCommand::redo() {
  if (apply_) apply_(after_);
}

int DocumentCommand::id() const {
  if (mergeKey_.empty()) return -1;
  // Any non-negative value will do: mergeWith compares the keys themselves.
  return static_cast<int>(qHash(QString::fromStdString(mergeKey_)) & 0x3fffffffU);
}

bool DocumentCommand::mergeWith(const QUndoCommand* other) {
  const auto* next = dynamic_cast<const DocumentCommand*>(other);
  if (!next || next->mergeKey_.empty() || next->mergeKey_ != mergeKey_) return false;
  after_ = next->after_;
  setObsolete(after_ == before_);
  return true;
}

DocumentCommand* makeParameterCommand(DocumentState before, DocumentState after,
                                      DocumentCommand::Apply apply) {
  const auto key = changedParameter(before.document, after.document);
  const QString text = key ? QStringLiteral("Set %1").arg(QString::fromStdString(*key))
                           : QStringLiteral("Change parameters");
  return new DocumentCommand(std::move(before), std::move(after), text, std::move(apply),
                             key.value_or(std::string{}));
}

}  // namespace hf::app
