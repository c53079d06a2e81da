// Pixel filters by name (pbrt-v4's `PixelFilter "type" …`). A factory reads its parameters
// from the context; the scene builder then reports every parameter it did not read.
#pragma once

#include "io/pbrt/diagnostics.h"
#include "io/pbrt/param_set.h"
#include "render/filters/filter.h"
#include "render/plugin_registry.h"

namespace ruleta::render {

struct FilterContext {
  const io::ParamSet& params;
  const io::SourceLocation& loc;  // the PixelFilter directive (unknown when absent)
  const io::Diagnostics& diag;
};

using FilterFactory = Filter (*)(const FilterContext&);

// box, triangle, gaussian (pbrt-v4's default); pbrt-v4's mitchell and sinc are rendered with a
// gaussian filter (unsupported).
const PluginRegistry<FilterFactory>& filter_registry();

}  // namespace ruleta::render
