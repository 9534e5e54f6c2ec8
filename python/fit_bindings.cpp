// SPDX-License-Identifier: GPL-3.0-or-later
#include "fit_bindings.h"

#include <pybind11/numpy.h>

#include <Eigen/Core>
#include <cctype>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <new>
#include <string>
#include <utility>
#include <vector>

#include "hf/exception.h"
#include "hf/field/fill_layers.h"
#include "hf/io/document_io.h"
#include "hf/io/fit_report.h"
#include "hf/io/strand_import.h"

namespace py = pybind11;

namespace hf::python {
namespace {

/// Raises hairflow.Error with `message` (the module's ValueError for user errors).
[[noreturn]] void raise(const py::module_& module, const std::string& message) {
  PyErr_SetString(module.attr("Error").ptr(), message.c_str());
  throw py::error_already_set();
}

/// Runs `work` (with the GIL released), turning a core exception into hairflow.Error.
template <class F>
auto released(const py::module_& module, F&& work) -> decltype(work()) {
  std::string message;
  try {
    const py::gil_scoped_release nogil;
    return work();
  } catch (const Exception& e) {
    message = e.what();
  } catch (const std::bad_alloc&) {
    message = "out of memory";
  }
  raise(module, message);
}

bool isPath(const py::handle& value) {
  return py::isinstance<py::str>(value) || py::isinstance<py::bytes>(value) || py::hasattr(value, "__fspath__");
}

std::filesystem::path pathOf(const py::handle& value) {
  const py::bytes bytes = py::module_::import("os").attr("fsencode")(value);
  return std::filesystem::path(std::string(bytes));
}

std::string typeName(const py::handle& value) {
  return py::str(py::type::handle_of(value).attr("__name__"));
}

/// A strand file read, or an error naming it.
StrandImport imported(const py::module_& module, const py::handle& path) {
  const std::filesystem::path file = pathOf(path);
  auto read = released(module, [&] { return importStrands(file); });
  if (!read) raise(module, read.error().message);
  return std::move(*read);
}

/// The strands of a sequence of (n, 3) arrays, or of a hairflow.Strands (points and offsets).
StrandSet strandsOfArrays(const py::module_& module, const py::handle& value) {
  StrandSet set;
  if (py::hasattr(value, "points") && py::hasattr(value, "offsets")) {
    const auto points = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value.attr("points"));
    const auto offsets = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(value.attr("offsets"));
    if (!points || !offsets || points.ndim() != 2 || points.shape(1) != 3 || offsets.ndim() != 1) {
      throw py::type_error("fit: strands.points must be (P, 3) and strands.offsets (S + 1,)");
    }
    const double* p = points.data();
    const std::int64_t* o = offsets.data();
    for (py::ssize_t s = 0; s + 1 < offsets.shape(0); ++s) {
      if (o[s] < 0 || o[s + 1] < o[s] || o[s + 1] > points.shape(0)) raise(module, "fit: strands.offsets out of order");
      std::vector<Eigen::Vector3d> strand;
      for (std::int64_t i = o[s]; i < o[s + 1]; ++i) strand.emplace_back(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
      set.add(strand, -1, false, StopReason::WeakField);
    }
    return set;
  }
  if (!py::isinstance<py::sequence>(value)) {
    throw py::type_error("fit: strands must be a path, a list of (n, 3) arrays or a hairflow.Strands, got " +
                         typeName(value));
  }
  std::size_t index = 0;
  for (const py::handle item : py::reinterpret_borrow<py::sequence>(value)) {
    const auto array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(item);
    if (!array || array.ndim() != 2 || array.shape(1) != 3) {
      const std::string shape = array ? std::string(py::str(py::tuple(array.attr("shape")))) : typeName(item);
      raise(module, "strands[" + std::to_string(index) + "]: expected an (n, 3) array of points, got " + shape);
    }
    std::vector<Eigen::Vector3d> strand;
    const double* p = array.data();
    for (py::ssize_t i = 0; i < array.shape(0); ++i) strand.emplace_back(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
    set.add(strand, -1, false, StopReason::WeakField);
    ++index;
  }
  return set;
}

py::list arraysOf(const StrandSet& set) {
  py::list out;
  for (std::size_t s = 0; s < set.strandCount(); ++s) {
    py::array_t<double> a({static_cast<py::ssize_t>(set.size(s)), py::ssize_t{3}});
    double* d = a.mutable_data();
    for (std::size_t i = 0; i < set.size(s); ++i) {
      const Eigen::Vector3d& p = set.points[set.offsets[s] + i];
      for (int c = 0; c < 3; ++c) d[3 * i + static_cast<std::size_t>(c)] = p[c];
    }
    out.append(std::move(a));
  }
  return out;
}

/// `message` with the command line's option names as this function's keywords: "--guides 3
/// exceeds" becomes "guides=3 exceeds", "--scale must" becomes "scale= must".
std::string keywordsForOptions(std::string message) {
  for (const auto& [option, keyword] : {std::pair{"--guides", "guides="}, std::pair{"--scale", "scale="}}) {
    const std::string from(option);
    for (std::size_t at = message.find(from); at != std::string::npos; at = message.find(from, at)) {
      const std::size_t next = at + from.size();
      const bool number = next + 1 < message.size() && message[next] == ' ' &&
                          std::isdigit(static_cast<unsigned char>(message[next + 1])) != 0;
      message.replace(at, from.size() + (number ? 1 : 0), keyword);
    }
  }
  return message;
}

/// The settings a fit keeps: a document file (its mesh paths made absolute against its folder)
/// or dict (against the current directory), without its curves and edits; None: the defaults.
HairstyleDocument baseDocument(const py::module_& module, const py::object& base) {
  HairstyleDocument document;
  if (base.is_none()) return document;
  std::filesystem::path folder = std::filesystem::current_path();
  if (isPath(base)) {
    const std::filesystem::path file = pathOf(base);
    auto read = released(module, [&] { return readDocument(file); });
    if (!read) raise(module, read.error().message);
    document = std::move(*read);
    folder = file.parent_path();
  } else if (py::isinstance<py::dict>(base)) {
    const std::string text = py::str(py::module_::import("json").attr("dumps")(base));
    auto parsed = parseDocument(text);
    if (!parsed) raise(module, parsed.error().message);
    document = std::move(*parsed);
  } else {
    throw py::type_error("fit: base= must be a document path, a dict or None, got " + typeName(base));
  }
  return fitSettings(std::move(document), folder);
}

py::tuple fit(const py::module_& module, const py::object& strands, const py::object& head, const py::object& base,
              int guides, double scale, const py::object& cacheDir) {
  StrandSet input;
  std::size_t skipped = 0;
  double readSeconds = 0.0;
  if (isPath(strands)) {
    const auto start = std::chrono::steady_clock::now();
    StrandImport file = imported(module, strands);
    readSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (file.strands.strandCount() == 0) {
      raise(module, std::string(py::str(strands)) + ": holds no strand of two points or more");
    }
    input = std::move(file.strands);
    skipped = file.skipped;
  } else {
    input = strandsOfArrays(module, strands);
  }
  HairstyleDocument settings = baseDocument(module, base);
  if (!head.is_none()) {
    if (!isPath(head)) throw py::type_error("fit: head= must be a path or None, got " + typeName(head));
    settings.head.mesh = std::filesystem::absolute(pathOf(head)).string();
  }
  FitOptions options;
  options.guides = guides;
  options.scale = scale;
  const std::filesystem::path cache = cacheDir.is_none() ? std::filesystem::path() : pathOf(cacheDir);
  if (input.strandCount() == 0) raise(module, "fit: strands holds no strand");
  auto run = released(module, [&] { return fitAndRegrow(input, settings, {}, options, cache); });
  if (!run) raise(module, keywordsForOptions(run.error().message));
  const py::module_ json = py::module_::import("json");
  return py::make_tuple(json.attr("loads")(formatDocument(run->fit.document)),
                        json.attr("loads")(formatFitReport(*run, skipped, readSeconds)));
}

/// The field of a Result, a Field, or of the document (a path or dict) hairflow.generate runs.
std::shared_ptr<const VectorField> fieldOf(const py::module_& module, const FieldHooks& hooks, const py::object& value) {
  if (auto field = hooks.fieldOf(value)) return field;
  return hooks.fieldOf(module.attr("generate")(value));
}

py::object fillLayersOf(const py::module_& module, const FieldHooks& hooks, const py::object& value) {
  const std::shared_ptr<const VectorField> field = fieldOf(module, hooks, value);
  const std::vector<FillLayer> layers = fillLayers(*field);
  const auto n = static_cast<py::ssize_t>(layers.size());
  py::array_t<std::int64_t> nodes(n);
  py::array_t<double> mean(n), lo(n), hi(n);
  for (py::ssize_t k = 0; k < n; ++k) {
    const FillLayer& layer = layers[static_cast<std::size_t>(k)];
    nodes.mutable_data()[k] = layer.nodes;
    mean.mutable_data()[k] = layer.meanMagnitude;
    lo.mutable_data()[k] = layer.minMagnitude;
    hi.mutable_data()[k] = layer.maxMagnitude;
  }
  return module.attr("Layers")(nodes, mean, lo, hi);
}

constexpr const char* kFitDoc =
    R"doc(Fits an editable hairstyle document to existing strands, as ``hairflow fit`` does: ``guides``
strands spread over the scalp (farthest-point sampling of the roots) become the document's
curves, straight or curl where a guide is clearly curled, one wisp each. The fitted document is
then grown and the hair measured against the input. The GIL is released while it runs.

Parameters
----------
strands : str, os.PathLike, list of (n, 3) arrays, or hairflow.Strands
    A strand file (.hair, .obj with ``l`` records, .vtp, .usda) or the strands themselves,
    root first, in the head's coordinates.
head : str or os.PathLike, optional
    The head mesh the strands grow on; None (the default) is the base's head (the built-in
    mannequin head without ``base``).
base : str, os.PathLike or dict, optional
    A document whose settings (head, grid, field, growth, wisps, seed) the fit keeps, as
    ``hairflow fit --base``; its curves and edits are dropped.
guides : int
    K, the number of guide strands (1 to the number of strands with a root on the scalp).
scale : float
    Multiplies the strands' coordinates to give metres (0.01 for centimetres).
cache_dir : str or os.PathLike, optional
    Folder of the head-samples cache, as for ``generate``.

Returns
-------
(dict, dict)
    The document (usable by ``hairflow.generate``; write it with ``json.dump``; ``head.mesh`` is
    the absolute path of ``head``) and the report ``hairflow fit --report`` writes: ``input``,
    ``guides``, ``curves`` by kind, ``distance`` (``input_to_grown`` and ``grown_to_input``:
    ``mean_mm``, ``p90_mm``, ``max_mm``), ``seconds`` and ``guide_strands``.

Raises
------
hairflow.Error
    A missing or unreadable file, no strand, no root near the scalp (wrong head or scale), K
    out of range, a bad scale.)doc";

constexpr const char* kReadStrandsDoc =
    R"doc(The strands of a .hair, .obj (``l`` records), .vtp or .usda file as a list of (n, 3) float64
arrays, root first, in metres as the file states them (strands of fewer than 2 points left out).

Raises
------
hairflow.Error
    The file is missing, unreadable or malformed (the message names the file and line).)doc";

constexpr const char* kFillLayersDoc =
    R"doc(The layers of equation (1): ``hairflow.Layers(nodes, mean, min, max)``, numpy arrays indexed by
layer k. Layer 0 is the constrained nodes, layer k + 1 every free node outside the head next to a
node of layer k (``Field.hops`` is exactly the layer index); ``mean``, ``min`` and ``max`` are
|v| over the layer's nodes, and ``mean`` falls by about σ per layer.

``x`` is a Result, a Field, or a document (path or dict) to generate first.)doc";

constexpr const char* kAfterLayerDoc =
    R"doc(The field as it stood after layer ``k`` of equation (1): nodes of later layers are zero with
``hops`` -1, every other node as in this field. A negative ``k`` leaves no node set; a ``k`` past
the last layer gives this field.)doc";

}  // namespace

void bindFit(py::module_& module, const FieldHooks& hooks) {
  module.attr("Layers") = py::module_::import("collections").attr("namedtuple")("Layers", "nodes mean min max");
  module.attr("Layers").attr("__doc__") = "Per layer k of equation (1): node count and mean, min, max |v|.";

  module.def(
      "fit",
      [module](const py::object& strands, const py::object& head, const py::object& base, int guides,
               double scale, const py::object& cacheDir) {
        return fit(module, strands, head, base, guides, scale, cacheDir);
      },
      py::arg("strands"), py::kw_only(), py::arg("head") = py::none(), py::arg("base") = py::none(),
      py::arg("guides") = FitOptions{}.guides,
      py::arg("scale") = 1.0, py::arg("cache_dir") = py::none(), kFitDoc);
  module.def(
      "read_strands", [module](const py::object& path) { return arraysOf(imported(module, path).strands); },
      py::arg("path"), kReadStrandsDoc);
  module.def(
      "fill_layers", [module, hooks](const py::object& x) { return fillLayersOf(module, hooks, x); }, py::arg("x"),
      kFillLayersDoc);

  const py::object fieldClass = module.attr("Field");
  py::setattr(fieldClass, "after_layer",
              py::cpp_function(
                  [hooks](const py::object& self, std::int32_t k) {
                    return hooks.wrap(std::make_shared<const VectorField>(fieldAfterLayer(*hooks.fieldOf(self), k)));
                  },
                  py::name("after_layer"), py::is_method(fieldClass), py::arg("k"), kAfterLayerDoc));
}

}  // namespace hf::python
