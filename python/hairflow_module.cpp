// SPDX-License-Identifier: GPL-3.0-or-later
// The `hairflow` Python module: `generate` runs hf::Pipeline on a document (a path or a dict)
// and returns its results as read-only numpy arrays over the C++ arrays, kept alive through each
// array's base. Errors reach Python as hairflow.Error (a ValueError) with the CLI's one-line
// message; no C++ exception crosses into the interpreter.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "fit_bindings.h"
#include "hf/exception.h"
#include "hf/io/document_io.h"
#include "hf/io/report.h"
#include "hf/pipeline.h"
#include "trace_bindings.h"

namespace py = pybind11;

namespace hf::python {
namespace {

// The views below reinterpret these arrays of fixed-size Eigen vectors as N x 3 arrays.
static_assert(sizeof(Eigen::Vector3d) == 3 * sizeof(double));
static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float));
static_assert(sizeof(StopReason) == sizeof(std::uint8_t));
static_assert(sizeof(bool) == sizeof(std::uint8_t));

/// A user error on its way to Python as hairflow.Error; `what()` is the one-line message.
class UserError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// === Arrays

/// Makes `array` read-only: the C++ results behind the views are immutable.
py::array readOnly(py::array array) {
  array.attr("setflags")(py::arg("write") = false);
  return array;
}

/// A read-only numpy view of `data` (C order, `shape`), whose base keeps `owner` alive: no copy.
template <class T>
py::array view(const void* data, std::vector<py::ssize_t> shape,
               std::shared_ptr<const void> owner) {
  auto* keep = new std::shared_ptr<const void>(std::move(owner));
  const py::capsule base(keep,
                         [](void* p) { delete static_cast<std::shared_ptr<const void>*>(p); });
  return readOnly(py::array(py::dtype::of<T>(), std::move(shape), data, base));
}

py::ssize_t ssize(std::size_t n) { return static_cast<py::ssize_t>(n); }

// === Result types

/// The arrays of one strand set (see the class docstring).
struct Strands {
  py::array points, offsets, wisp, master, stop, s;
  std::size_t count = 0;
};

Strands strandsOf(const std::shared_ptr<const StrandSet>& set) {
  const std::size_t points = set->pointCount();
  const std::size_t strands = set->strandCount();
  Strands out;
  out.count = strands;
  out.points = view<double>(set->points.data(), {ssize(points), 3}, set);
  out.offsets = view<std::uint32_t>(set->offsets.data(), {ssize(strands + 1)}, set);
  out.wisp = view<std::int32_t>(set->wisp.data(), {ssize(strands)}, set);
  out.master = view<bool>(set->master.data(), {ssize(strands)}, set);
  out.stop = view<std::uint8_t>(set->stop.data(), {ssize(strands)}, set);
  // s is not stored: the exports compute it per node, and so does this (one copy).
  py::array_t<double> s(ssize(points));
  double* d = s.mutable_data();
  for (std::size_t i = 0; i < strands; ++i) {
    const std::size_t n = set->size(i);
    for (std::size_t k = 0; k < n; ++k) d[set->offsets[i] + k] = StrandSet::parameter(k, n);
  }
  out.s = readOnly(s);
  return out;
}

/// The arrays of the vector field (see the class docstring).
struct Field {
  py::array vectors, magnitude, constrained, hops, curve, origin;
  double cell = 0.0;
  py::tuple dims;
  std::shared_ptr<const VectorField> source;  ///< the field the views show (fill_layers, after_layer)
};

Field fieldOf(const std::shared_ptr<const VectorField>& field) {
  const Grid& g = field->grid;
  const std::vector<py::ssize_t> shape{g.dims[2], g.dims[1], g.dims[0]};
  const std::size_t nodes = field->vectors.size();
  Field out;
  out.vectors = view<float>(field->vectors.data(), {g.dims[2], g.dims[1], g.dims[0], 3}, field);
  out.constrained = view<bool>(field->constrained.data(), shape, field);
  out.hops = view<std::int32_t>(field->hops.data(), shape, field);
  out.curve = view<std::int32_t>(field->curve.data(), shape, field);
  py::array_t<float> magnitude(shape);
  float* m = magnitude.mutable_data();
  for (std::size_t i = 0; i < nodes; ++i) m[i] = field->vectors[i].norm();
  out.magnitude = readOnly(magnitude);
  py::array_t<double> origin(3);
  for (py::ssize_t a = 0; a < 3; ++a) origin.mutable_data()[a] = g.origin[a];
  out.origin = readOnly(origin);
  out.cell = g.cell;
  out.dims = py::make_tuple(g.dims[0], g.dims[1], g.dims[2]);
  out.source = field;
  return out;
}

/// The constraints of equation (1) (see the class docstring).
struct Constraints {
  py::array nodes, vectors, curve;
};

Constraints constraintsOf(const std::shared_ptr<const ConstraintSet>& set) {
  const auto n = ssize(set->nodes.size());
  return {view<std::int64_t>(set->nodes.data(), {n}, set),
          view<float>(set->vectors.data(), {n, 3}, set),
          view<std::int32_t>(set->curves.data(), {n}, set)};
}

/// One run: the pipeline's result and the document it ran, with the Python views built on
/// first access and kept.
class Result {
 public:
  Result(PipelineResult run, HairstyleDocument document)
      : run_(std::move(run)), document_(std::move(document)) {
    const py::module_ json = py::module_::import("json");
    report_ = json.attr("loads")(formatReport(run_, document_));
    documentDict_ = json.attr("loads")(formatDocument(document_));
  }

  const Strands& strands() {
    if (!strands_) strands_ = strandsOf(std::make_shared<const StrandSet>(run_.allStrands()));
    return *strands_;
  }
  const Strands& masters() {
    if (!masters_) masters_ = strandsOf(run_.masters);
    return *masters_;
  }
  const Strands& members() {
    if (!members_) members_ = strandsOf(run_.members);
    return *members_;
  }
  const Field& field() {
    if (!field_) field_ = fieldOf(run_.field);
    return *field_;
  }
  const Constraints& constraints() {
    if (!constraints_) constraints_ = constraintsOf(run_.constraints);
    return *constraints_;
  }
  const py::object& report() const { return report_; }
  const py::object& document() const { return documentDict_; }
  py::list curves() const;
  const PipelineResult& run() const { return run_; }

  void exportTo(const std::filesystem::path& path) const;

  std::string repr() const {
    const std::size_t masters = run_.masters->strandCount();
    const std::size_t strands = masters + run_.members->strandCount();
    const std::size_t nodes = run_.masters->pointCount() + run_.members->pointCount();
    return "<hairflow.Result: " + std::to_string(masters) + " wisps, " + std::to_string(strands) +
           " strands, " + std::to_string(nodes) + " nodes>";
  }

 private:
  PipelineResult run_;
  HairstyleDocument document_;
  py::object report_, documentDict_;
  std::optional<Strands> strands_, masters_, members_;
  std::optional<Field> field_;
  std::optional<Constraints> constraints_;
};

// === The boundary

/// Runs `work`, turning every C++ exception into hairflow.Error with the CLI's one-line message
/// (hf::Cancelled from a Ctrl-C is handled by the caller).
template <class F>
auto guarded(F&& work) -> decltype(work()) {
  try {
    return work();
  } catch (const Cancelled&) {
    throw;
  } catch (const UserError&) {
    throw;
  } catch (const py::error_already_set&) {
    throw;
  } catch (const Exception& e) {
    throw UserError(e.what());
  } catch (const std::bad_alloc&) {
    throw UserError("out of memory: lower wisps.count, wisps.strands or the grid resolution");
  } catch (const std::exception& e) {
    throw UserError(std::string("internal error: ") + e.what());
  }
}

/// Lets Ctrl-C stop a run: on the thread that called generate (the stages report progress
/// there between strands), at most every 50 ms it takes the GIL, asks Python for pending
/// signals and cancels the run when one raised.
class InterruptSink : public ProgressSink {
 public:
  void progress(double /*fraction*/) override {
    if (std::this_thread::get_id() != owner_ || interrupted_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < std::chrono::milliseconds(50)) return;
    last_ = now;
    const py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
      PyErr_Clear();
      interrupted_ = true;
      cancel();
    }
  }
  bool interrupted() const noexcept { return interrupted_; }

 private:
  std::thread::id owner_ = std::this_thread::get_id();
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
  bool interrupted_ = false;
};

/// (n, 3) float64 copy of `points`.
py::array pointsArray(const std::vector<Eigen::Vector3d>& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}});
  auto a = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (py::ssize_t c = 0; c < 3; ++c) a(static_cast<py::ssize_t>(i), c) = points[i][c];
  }
  return out;
}

py::list Result::curves() const {
  py::list out;
  for (const CurveGeometry& curve : *run_.curves) {
    py::dict d;
    d["type"] = curveTypeName(curve.type);
    d["points"] = pointsArray(curve.points);
    d["wavy"] = pointsArray(curve.wavy);
    d["circle"] = pointsArray(curve.circle);
    d["tie_point"] = pointsArray({curve.tiePoint}).attr("reshape")(3);
    out.append(std::move(d));
  }
  return out;
}

void Result::exportTo(const std::filesystem::path& path) const {
  guarded([&] {
    Expected<void> written;
    {
      const py::gil_scoped_release nogil;
      written = writeOutput(run_, path);
    }
    if (!written) throw UserError(written.error().message);
  });
}

/// A path argument (str, bytes or os.PathLike) as the file system's bytes.
std::filesystem::path pathArgument(const py::handle& value) {
  const py::bytes bytes = py::module_::import("os").attr("fsencode")(value);
  return std::filesystem::path(std::string(bytes));
}

/// An optional integer override of `key` in [INT_MIN, INT_MAX]; the document's validation
/// checks its range.
std::optional<int> intOverride(const py::handle& value, const char* keyword, const char* key) {
  if (value.is_none()) return std::nullopt;
  if (!PyLong_Check(value.ptr()) || PyBool_Check(value.ptr())) {
    throw py::type_error(std::string("generate: ") + keyword + "= must be an int or None, got " +
                         std::string(py::str(py::type::handle_of(value).attr("__name__"))));
  }
  int overflow = 0;
  const long long v = PyLong_AsLongLongAndOverflow(value.ptr(), &overflow);
  if (overflow != 0 || v < INT_MIN || v > INT_MAX) {
    throw UserError(std::string(key) + ": " + std::string(py::str(value)) + " is out of range");
  }
  return static_cast<int>(v);
}

std::optional<std::uint64_t> seedOverride(const py::handle& value) {
  if (value.is_none()) return std::nullopt;
  if (!PyLong_Check(value.ptr()) || PyBool_Check(value.ptr())) {
    throw py::type_error("generate: seed= must be an int or None, got " +
                         std::string(py::str(py::type::handle_of(value).attr("__name__"))));
  }
  const unsigned long long v = PyLong_AsUnsignedLongLong(value.ptr());
  if (PyErr_Occurred()) {
    PyErr_Clear();
    throw UserError("seed: must be an integer in [0, 2^64 - 1], got " +
                    std::string(py::str(value)));
  }
  return static_cast<std::uint64_t>(v);
}

/// The `field.method` of `field_method=`: one of kFieldMethodNames, or none.
std::optional<std::size_t> fieldMethodOverride(const py::handle& value) {
  if (value.is_none()) return std::nullopt;
  if (!py::isinstance<py::str>(value)) {
    throw py::type_error("generate: field_method= must be a str or None, got " +
                         std::string(py::str(py::type::handle_of(value).attr("__name__"))));
  }
  const auto name = value.cast<std::string>();
  for (std::size_t i = 0; i < kFieldMethodNames.size(); ++i) {
    if (name == kFieldMethodNames[i]) return i;
  }
  throw UserError("field.method: unknown method \"" + name + "\" (expected " + rangeText(params::kFieldMethod) + ")");
}

/// Names the first non-finite number in `value` (parsed JSON: dicts, lists, numbers, strings)
/// by its key path, as the document parser names keys ("curves[0].points[2]").
void rejectNonFinite(const py::handle& value, const std::string& key) {
  if (PyFloat_Check(value.ptr())) {
    if (!std::isfinite(PyFloat_AsDouble(value.ptr()))) {
      throw UserError((key.empty() ? std::string("document") : key) +
                      ": must be a finite number, got " + std::string(py::repr(value)));
    }
  } else if (PyDict_Check(value.ptr())) {
    for (const auto& item : py::reinterpret_borrow<py::dict>(value)) {
      const std::string name = py::str(item.first);
      rejectNonFinite(item.second, key.empty() ? name : key + "." + name);
    }
  } else if (PyList_Check(value.ptr())) {
    std::size_t i = 0;
    for (const auto& item : py::reinterpret_borrow<py::list>(value)) {
      rejectNonFinite(item, key + "[" + std::to_string(i++) + "]");
    }
  }
}

/// The JSON text of a document dict. numpy arrays and scalars are written as their lists and
/// numbers; a non-finite number is an error naming its key (JSON has none); other values
/// json cannot write are a TypeError.
std::string documentText(const py::handle& doc) {
  const py::module_ json = py::module_::import("json");
  const py::cpp_function toList([](const py::handle& o) -> py::object {
    if (py::hasattr(o, "tolist")) return o.attr("tolist")();
    throw py::type_error("generate: the document holds a value of type " +
                         std::string(py::str(py::type::handle_of(o).attr("__name__"))) +
                         ", which JSON cannot hold");
  });
  const py::object plain = json.attr("loads")(json.attr("dumps")(doc, py::arg("default") = toList));
  rejectNonFinite(plain, "");
  return py::str(json.attr("dumps")(plain, py::arg("allow_nan") = false));
}

Result generate(const py::object& doc, const py::object& wisps, const py::object& strands,
                const py::object& seed, const py::object& cacheDir, const py::object& fieldMethod) {
  HairstyleDocument document;
  std::filesystem::path baseDir;
  const py::module_ os = py::module_::import("os");
  if (py::isinstance(doc, py::module_::import("collections.abc").attr("Mapping"))) {
    // The document format is JSON: let Python's json write the dict and the core parse it, so
    // a dict gets exactly the checks and messages a file gets.
    auto parsed = parseDocument(documentText(doc));
    if (!parsed) throw UserError(parsed.error().message);
    document = std::move(*parsed);
    baseDir = std::filesystem::current_path();
  } else if (py::isinstance<py::str>(doc) || py::isinstance<py::bytes>(doc) ||
             py::hasattr(doc, "__fspath__")) {
    const std::filesystem::path path = pathArgument(doc);
    auto read = guarded([&] {
      const py::gil_scoped_release nogil;
      return readDocument(path);
    });
    if (!read) throw UserError(read.error().message);
    document = std::move(*read);
    baseDir = path.parent_path();
  } else {
    throw py::type_error(
        "generate: doc must be a path (str or os.PathLike) or a dict in the document format, got " +
        std::string(py::str(py::type::handle_of(doc).attr("__name__"))));
  }
  const auto count = intOverride(wisps, "wisps", "wisps.count");
  if (const auto n = intOverride(strands, "strands", "wisps.strands")) document.wisps.strands = *n;
  if (const auto s = seedOverride(seed)) document.seed = *s;
  if (const auto m = fieldMethodOverride(fieldMethod)) setChoiceIndex(document, params::kFieldMethod, *m);

  PipelineOptions options;
  if (!cacheDir.is_none()) options.samplesCacheDir = pathArgument(cacheDir);
  InterruptSink sink;
  try {
    auto run = guarded([&] {
      const py::gil_scoped_release nogil;
      Pipeline pipeline(options);
      if (count) {
        // As --wisps: edits by index alone first get their roots, so they keep their hair.
        auto counted = withWispCount(pipeline, document, *count, baseDir);
        if (!counted) return Expected<PipelineResult>(Unexpected{counted.error()});
        document = std::move(*counted);
      }
      return pipeline.run(document, baseDir, &sink);
    });
    if (!run) throw UserError(run.error().message);
    return guarded([&] { return Result(std::move(*run), std::move(document)); });
  } catch (const Cancelled&) {
    if (sink.interrupted()) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
      throw py::error_already_set();
    }
    throw UserError("cancelled");
  }
}

// === Docstrings

constexpr const char* kModuleDoc =
    R"doc(HairFlow from Python: sketch-based vector-field hairstyling (Wang, Sun and Zhang 2009).

``hairflow.generate(doc)`` grows the hairstyle of a document (a path or a dict in the
document format of docs/document-format.md) and returns a :class:`Result` whose attributes are
numpy arrays over the C++ results. Every array is read-only; those documented as views share
memory with the result (no copy) and keep it alive. All positions are in head space: metres,
right-handed, +Y up.

Errors in the document, its files or the overrides raise :class:`hairflow.Error` (a
``ValueError``) with the one-line message ``hairflow generate`` prints.)doc";

constexpr const char* kGenerateDoc =
    R"doc(Grows the hairstyle of ``doc``: head, curves, samples, constraints, field, regions, masters,
curl, members and edits, as ``hairflow generate`` does. The GIL is released while the pipeline runs; Ctrl-C stops it
(``KeyboardInterrupt``).

Parameters
----------
doc : str, bytes, os.PathLike or dict
    A document file (relative mesh paths resolve against the file's folder), or a dict in the
    document format (relative mesh paths resolve against the current directory).
wisps : int, optional
    Overrides ``wisps.count`` (K), like ``--wisps``.
strands : int, optional
    Overrides ``wisps.strands`` (N), like ``--strands``.
seed : int, optional
    Overrides ``seed``, like ``--seed``.
field_method : str, optional
    Overrides ``field.method`` (``"propagation"`` or ``"laplace"``), like ``--field-method``;
    with ``"laplace"`` the result's ``laplace`` gives the solve's figures.
cache_dir : str or os.PathLike, optional
    Folder of the on-disk head-samples cache, like ``--cache-dir`` (the report's
    ``samples_cache`` says whether it was a hit). None (the default) builds the samples without
    a cache.

Raises
------
hairflow.Error
    A user error: a missing or bad file, a key out of range, a curve that misses the head...
    The message names the key or file (e.g. ``grid.cell: must be > 0, got -1``).
TypeError
    ``doc`` or an override has the wrong Python type.)doc";

constexpr const char* kStrandsDoc = R"doc(Strands as flat arrays: the points of strand i are
``points[offsets[i]:offsets[i + 1]]``, root first.

``len(strands)`` is the strand count S; ``strands.strand(i)`` is strand i's points.)doc";

constexpr const char* kFieldDoc = R"doc(The vector field V of §1.2 on its uniform grid.

Node (i, j, k) sits at ``origin + cell * (i, j, k)`` and is ``vectors[k, j, i]``: the arrays
are indexed z, y, x (``dims`` is (nx, ny, nz)), the flat C-order index of a node is the core's
``i + nx * (j + ny * k)``, as in ``constraints.nodes``.)doc";

constexpr const char* kConstraintsDoc = R"doc(The vector constraints the curves set on grid nodes
(§1.2), before equation (1) fills the rest.

``np.unravel_index(constraints.nodes, field.magnitude.shape)`` gives each node's (k, j, i).)doc";

constexpr const char* kResultDoc = R"doc(One run of the pipeline: strands, field, constraints and
the report. Array attributes are built on first access and kept.)doc";

constexpr const char* kExportDoc =
    R"doc(Writes the result in the format the extension of ``path`` names, atomically, as ``hairflow
generate --out`` does: ``.vtp``, ``.obj``, ``.hair`` and ``.usda`` write every strand (masters,
then members), ``.vti`` writes the field.

Raises
------
hairflow.Error
    Unknown extension, or the file cannot be written.)doc";

}  // namespace
}  // namespace hf::python

PYBIND11_MODULE(hairflow, m) {
  using namespace hf::python;
  m.doc() = kModuleDoc;
  py::register_exception<UserError>(m, "Error", PyExc_ValueError);
  m.attr("Error").attr("__doc__") =
      "A user error (bad document, file, key or override): a ValueError whose message is the "
      "one line ``hairflow generate`` prints for it, naming the key or file.";

  py::class_<Strands>(m, "Strands", kStrandsDoc)
      .def_readonly("points", &Strands::points,
                    "(P, 3) float64 view: every node, metres, root first per strand.")
      .def_readonly("offsets", &Strands::offsets,
                    "(S + 1,) uint32 view: strand i is points[offsets[i]:offsets[i + 1]].")
      .def_readonly("wisp", &Strands::wisp,
                    "(S,) int32 view: the wisp (scalp region) of each strand.")
      .def_readonly("master", &Strands::master, "(S,) bool view: True for master strands.")
      .def_readonly(
          "stop", &Strands::stop,
          "(S,) uint8 view: why each strand stopped (0 weak_field, 1 max_nodes, 2 left_grid, "
          "3 collision, 4 member_length, 5 cut).")
      .def_readonly("s", &Strands::s,
                    "(P,) float64 (computed): k / (n - 1) of node k in its strand of n nodes, 0 "
                    "for one-node strands.")
      .def(
          "__len__", [](const Strands& s) { return s.count; }, "The strand count S.")
      .def(
          "strand",
          [](const Strands& s, py::ssize_t i) {
            const auto count = static_cast<py::ssize_t>(s.count);
            if (i < 0) i += count;
            if (i < 0 || i >= count) throw py::index_error("strand index out of range");
            const auto* o = static_cast<const std::uint32_t*>(s.offsets.data());
            return s.points[py::slice(o[i], o[i + 1], 1)];
          },
          py::arg("i"), "The (n, 3) float64 view of strand i's points, root first.")
      .def("__repr__", [](const Strands& s) {
        return "<hairflow.Strands: " + std::to_string(s.count) + " strands, " +
               std::to_string(s.points.shape(0)) + " nodes>";
      });

  py::class_<Field>(m, "Field", kFieldDoc)
      .def_readonly(
          "vectors", &Field::vectors,
          "(nz, ny, nx, 3) float32 view: V at each node (zero where blocked or unreached).")
      .def_readonly("magnitude", &Field::magnitude,
                    "(nz, ny, nx) float32 (computed): |V| at each node.")
      .def_readonly("constrained", &Field::constrained,
                    "(nz, ny, nx) bool view: True where a curve set the node.")
      .def_readonly(
          "hops", &Field::hops,
          "(nz, ny, nx) int32 view: the layer of equation (1) that set the node; 0 constrained, "
          "-1 unreached, -2 inside the head.")
      .def_readonly(
          "curve", &Field::curve,
          "(nz, ny, nx) int32 view: the curve that constrained the node, -1 for filled nodes.")
      .def_readonly("origin", &Field::origin, "(3,) float64: position of node (0, 0, 0), metres.")
      .def_readonly("cell", &Field::cell, "Node spacing, metres.")
      .def_readonly("dims", &Field::dims, "(nx, ny, nz): node counts along x, y and z.")
      .def("__repr__", [](const Field& f) {
        return "<hairflow.Field: dims " + std::string(py::repr(f.dims)) + ", cell " +
               std::string(py::repr(py::float_(f.cell))) + " m>";
      });

  py::class_<Constraints>(m, "Constraints", kConstraintsDoc)
      .def_readonly("nodes", &Constraints::nodes,
                    "(M,) int64 view: flat node indices i + nx * (j + ny * k), ascending.")
      .def_readonly("vectors", &Constraints::vectors,
                    "(M, 3) float32 view: the constraint vector of each node.")
      .def_readonly("curve", &Constraints::curve,
                    "(M,) int32 view: the index of the curve that set each node.")
      .def(
          "__len__", [](const Constraints& c) { return c.nodes.shape(0); },
          "The constrained node count M.")
      .def("__repr__", [](const Constraints& c) {
        return "<hairflow.Constraints: " + std::to_string(c.nodes.shape(0)) + " nodes>";
      });

  py::class_<Result>(m, "Result", kResultDoc)
      .def_property_readonly(
          "strands", &Result::strands, py::return_value_policy::reference_internal,
          "Strands: every strand, masters then members, as the exports write them "
          "(one concatenated copy; its arrays are views of it).")
      .def_property_readonly("masters", &Result::masters,
                             py::return_value_policy::reference_internal,
                             "Strands: the master strands, one per wisp in wisp order (views).")
      .def_property_readonly("members", &Result::members,
                             py::return_value_policy::reference_internal,
                             "Strands: the member strands of every wisp (views).")
      .def_property_readonly("field", &Result::field, py::return_value_policy::reference_internal,
                             "Field: the vector field and its provenance per node.")
      .def_property_readonly("constraints", &Result::constraints,
                             py::return_value_policy::reference_internal,
                             "Constraints: the nodes the curves set.")
      .def_property_readonly(
          "report", &Result::report,
          "dict: the report ``hairflow generate --report`` writes (counts, grid, stop "
          "reasons, seconds per stage).")
      .def_property_readonly(
          "curve_fidelity", [](const Result& r) { return r.report()["curve_fidelity"]; },
          "list of dict: how well each document curve was reproduced, in curve order (the "
          "report's ``curve_fidelity``: ``mean_distance_mm`` of the master rooted at a straight or "
          "curl curve, ``followed_share`` of its length with hair within 5 mm in the same "
          "direction, curl ``fitted``/``realised`` A and P, ponytail ``through_tie``).")
      .def_property_readonly(
          "curves", &Result::curves,
          "list of dict: each document curve in head space, in curve order: ``type`` "
          "(straight, ponytail, curl), ``points`` (n, 3) the resampled curve root first (a curl's "
          "centre curve), ``wavy`` the curl stroke itself, ``circle`` a ponytail's circle on the "
          "scalp and ``tie_point`` its tie point O (empty or zero for other kinds); metres, copies.")
      .def_property_readonly(
          "laplace",
          [](const Result& r) -> py::object {
            const py::object report = r.report();
            return report.contains("laplace") ? py::object(report["laplace"]) : py::none();
          },
          "dict or None: under ``field.method`` \"laplace\", the solve's ``seconds``, ``iterations`` "
          "(conjugate-gradient iterations over x, y and z), ``residual`` (largest relative "
          "residual), ``converged`` and ``unknowns`` (free nodes), as the report's ``laplace``; "
          "None under \"propagation\".")
      .def_property_readonly("document", &Result::document,
                             "dict: the document that ran, overrides applied, every key written.")
      .def(
          "export", [](const Result& r, const py::object& path) { r.exportTo(pathArgument(path)); },
          py::arg("path"), kExportDoc)
      .def("__repr__", &Result::repr);

  m.def("generate", &generate, py::arg("doc"), py::kw_only(), py::arg("wisps") = py::none(),
        py::arg("strands") = py::none(), py::arg("seed") = py::none(),
        py::arg("cache_dir") = py::none(), py::arg("field_method") = py::none(), kGenerateDoc);

  // fit, read_strands, fill_layers and Field.after_layer (python/fit_bindings.cpp).
  bindFit(m, {[](const py::handle& o) -> std::shared_ptr<const hf::VectorField> {
                if (py::isinstance<Result>(o)) return o.cast<Result&>().field().source;
                if (py::isinstance<Field>(o)) return o.cast<const Field&>().source;
                return nullptr;
              },
              [](std::shared_ptr<const hf::VectorField> field) { return py::cast(fieldOf(field)); }});
  // trace (python/trace_bindings.cpp).
  bindTrace(m, {[](const py::handle& o) -> const hf::PipelineResult* {
              return py::isinstance<Result>(o) ? &o.cast<const Result&>().run() : nullptr;
            }});
}
