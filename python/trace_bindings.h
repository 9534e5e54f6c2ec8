// SPDX-License-Identifier: GPL-3.0-or-later
// hairflow.trace (issue 11 §2), registered from hairflow_module.cpp.
#pragma once

#include <pybind11/pybind11.h>

#include <functional>

#include "hf/pipeline.h"

namespace hf::python {

/// \brief What trace needs of the module's own Result type, which stays private to
/// hairflow_module.cpp.
struct TraceHooks {
  /// The run behind a hairflow.Result, or null for any other object.
  std::function<const PipelineResult*(const pybind11::handle&)> runOf;
};

/// \brief Adds trace to `module` (whose generate and Error are registered before this is called).
void bindTrace(pybind11::module_& module, const TraceHooks& hooks);

}  // namespace hf::python
