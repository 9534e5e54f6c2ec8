// SPDX-License-Identifier: GPL-3.0-or-later
// hairflow.trace: one master's growth step by step (issue 11 §2) as numpy arrays.
#include "trace_bindings.h"

#include <pybind11/numpy.h>

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <string>

#include "hf/pipeline_trace.h"

namespace py = pybind11;

namespace hf::python {
namespace {

constexpr py::ssize_t kMaxNodes = 8;  // equation (2) reads at most the 8 corners of p's cell

constexpr const char* kTraceDoc =
    R"doc(Traces the growth of wisp ``wisp``'s master step by step, as ``hairflow trace`` does: from the
wisp's root through the field by equation (2) and the hair-scalp collision rule (§1.2).

Parameters
----------
doc : hairflow.Result, str, os.PathLike or dict
    A result of :func:`generate` (traced without running anything again), or a document, which
    is generated first with the overrides given.
wisp : int
    The wisp, 0 to wisps - 1.
wisps, strands, seed, cache_dir : optional
    As for :func:`generate` (only with a document).

Returns
-------
dict
    One row per node of the master, root first (n rows):
    ``p`` (n, 3) the nodes, exactly the grown master's (``gathered`` False) or the master before
    the ponytail tie gathered it (``gathered`` True); ``v`` (n, 3) v(p); ``magnitude`` (n,)
    |v(p)|, against ``s``; ``node_count`` (n,) the grid nodes equation (2) read, and padded to 8
    per row ``nodes`` (n, 8) their grid indices (-1 past node_count), ``weights`` (n, 8) their
    normalised weights (0 past node_count; each row sums to 1 when node_count > 0),
    ``node_positions`` and ``node_vectors`` (n, 8, 3); the collision rule: ``saw_surface`` (n,)
    whether it looked at the head (|v| >= s), ``scalp_distance`` (n,), ``normal``, ``before`` and
    ``after`` (n, 3) the scalp normal and the unit direction before and after ``projected`` (n,)
    onto the tangent plane, ``pushed`` (n,) the clearance push. And ``wisp``, ``wisps``, ``l``,
    ``s``, ``max_nodes``, ``stop`` (the stop reason's name: ``weak_field``, ``max_nodes``,
    ``left_grid`` or ``collision``) and ``gathered``.

Raises
------
hairflow.Error
    ``wisp`` is not a wisp of the hairstyle (the message gives the range), or the document is bad.)doc";

template <class T>
T* rows(py::array_t<T>& a) {
  return a.mutable_data();
}

py::dict traceDict(const WispTrace& traced, std::size_t wisps) {
  const GrowthTrace& trace = traced.trace;
  const auto n = static_cast<py::ssize_t>(trace.steps.size());
  py::array_t<double> p({n, py::ssize_t{3}}), v({n, py::ssize_t{3}}), magnitude(n), weights({n, kMaxNodes}),
      positions({n, kMaxNodes, py::ssize_t{3}}), vectors({n, kMaxNodes, py::ssize_t{3}}), distance(n),
      normal({n, py::ssize_t{3}}), before({n, py::ssize_t{3}}), after({n, py::ssize_t{3}});
  py::array_t<std::int64_t> nodes({n, kMaxNodes});
  py::array_t<std::int32_t> count(n);
  py::array_t<bool> saw(n), projected(n), pushed(n);
  std::fill_n(rows(weights), n * kMaxNodes, 0.0);
  std::fill_n(rows(positions), n * kMaxNodes * 3, 0.0);
  std::fill_n(rows(vectors), n * kMaxNodes * 3, 0.0);
  std::fill_n(rows(nodes), n * kMaxNodes, std::int64_t{-1});
  auto put = [](py::array_t<double>& a, std::size_t offset, const Eigen::Vector3d& x) {
    std::copy(x.data(), x.data() + 3, rows(a) + offset);
  };
  for (std::size_t k = 0; k < trace.steps.size(); ++k) {
    const TraceStep& step = trace.steps[k];
    put(p, 3 * k, step.p);
    put(v, 3 * k, step.sample.vector);
    put(normal, 3 * k, step.sawSurface ? step.surface.normal : Eigen::Vector3d::Zero());
    put(before, 3 * k, step.before);
    put(after, 3 * k, step.after);
    rows(magnitude)[k] = step.magnitude;
    rows(distance)[k] = step.sawSurface ? step.surface.signedDistance : 0.0;
    rows(saw)[k] = step.sawSurface;
    rows(projected)[k] = step.projected;
    rows(pushed)[k] = step.pushed;
    rows(count)[k] = static_cast<std::int32_t>(step.nodes.size());
    for (std::size_t c = 0; c < step.nodes.size(); ++c) {
      const std::size_t at = k * static_cast<std::size_t>(kMaxNodes) + c;
      rows(nodes)[at] = step.nodes[c].index;
      rows(weights)[at] = step.nodes[c].weight;
      put(positions, 3 * at, step.nodes[c].position);
      put(vectors, 3 * at, step.nodes[c].vector);
    }
  }
  py::dict out;
  out["wisp"] = traced.wisp;
  out["wisps"] = wisps;
  out["l"] = trace.options.step;
  out["s"] = trace.options.stop;
  out["max_nodes"] = trace.options.maxNodes;
  out["stop"] = stopReasonName(trace.stop);
  out["gathered"] = traced.gathered;
  out["p"] = p;
  out["v"] = v;
  out["magnitude"] = magnitude;
  out["node_count"] = count;
  out["nodes"] = nodes;
  out["weights"] = weights;
  out["node_positions"] = positions;
  out["node_vectors"] = vectors;
  out["saw_surface"] = saw;
  out["scalp_distance"] = distance;
  out["normal"] = normal;
  out["before"] = before;
  out["after"] = after;
  out["projected"] = projected;
  out["pushed"] = pushed;
  return out;
}

}  // namespace

void bindTrace(py::module_& module, const TraceHooks& hooks) {
  const py::object error = module.attr("Error");
  const py::object generate = module.attr("generate");
  module.def(
      "trace",
      [hooks, error, generate](const py::object& doc, const py::object& wisp, const py::object& wisps,
                               const py::object& strands, const py::object& seed, const py::object& cacheDir) {
        if (!PyLong_Check(wisp.ptr()) || PyBool_Check(wisp.ptr())) {
          throw py::type_error("trace: wisp must be an int, got " +
                               std::string(py::str(py::type::handle_of(wisp).attr("__name__"))));
        }
        py::object result = doc;
        if (hooks.runOf(doc) == nullptr) {
          result = generate(doc, py::arg("wisps") = wisps, py::arg("strands") = strands, py::arg("seed") = seed,
                            py::arg("cache_dir") = cacheDir);
        } else if (!wisps.is_none() || !strands.is_none() || !seed.is_none() || !cacheDir.is_none()) {
          throw py::type_error("trace: wisps, strands, seed and cache_dir go with a document, not a Result");
        }
        const PipelineResult* run = hooks.runOf(result);
        const std::size_t count = run->regions->centres.size();
        const long long index = PyLong_AsLongLong(wisp.ptr());
        if (PyErr_Occurred() || index < 0 || static_cast<unsigned long long>(index) >= count) {
          PyErr_Clear();
          PyErr_SetString(error.ptr(), ("wisp " + std::string(py::str(wisp)) + ": the hairstyle has " +
                                        std::to_string(count) + " wisps (0 to " + std::to_string(count - 1) + ")")
                                           .c_str());
          throw py::error_already_set();
        }
        auto traced = traceWisp(*run, static_cast<std::size_t>(index));
        if (!traced) {
          PyErr_SetString(error.ptr(), traced.error().message.c_str());
          throw py::error_already_set();
        }
        return traceDict(*traced, count);
      },
      py::arg("doc"), py::arg("wisp"), py::kw_only(), py::arg("wisps") = py::none(), py::arg("strands") = py::none(),
      py::arg("seed") = py::none(), py::arg("cache_dir") = py::none(), kTraceDoc);
}

}  // namespace hf::python
