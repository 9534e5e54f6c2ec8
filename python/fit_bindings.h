// SPDX-License-Identifier: GPL-3.0-or-later
// hairflow.fit, hairflow.read_strands, hairflow.fill_layers and Field.after_layer (issue 11
// §4, §1), registered from hairflow_module.cpp.
#pragma once

#include <pybind11/pybind11.h>

#include <functional>
#include <memory>

#include "hf/field/vector_field.h"

namespace hf::python {

/// \brief What the bindings need of the module's own types, which stay private to
/// hairflow_module.cpp.
struct FieldHooks {
  /// The field behind a hairflow.Result or hairflow.Field, or null for any other object.
  std::function<std::shared_ptr<const VectorField>(const pybind11::handle&)> fieldOf;
  /// A hairflow.Field over `field`.
  std::function<pybind11::object(std::shared_ptr<const VectorField> field)> wrap;
};

/// \brief Adds fit, read_strands and fill_layers to `module`, and after_layer to its Field
/// class (registered before this is called).
void bindFit(pybind11::module_& module, const FieldHooks& hooks);

}  // namespace hf::python
