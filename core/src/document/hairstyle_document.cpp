// SPDX-License-Identifier: GPL-3.0-or-later
#include "hf/document/hairstyle_document.h"

namespace hf {

const char* curveTypeName(CurveType type) {
  switch (type) {
    case CurveType::Straight: return "straight";
    case CurveType::Ponytail: return "ponytail";
    case CurveType::Curl: return "curl";
  }
  return "straight";
}

}  // namespace hf
