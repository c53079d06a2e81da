// The directive names of the pbrt-v4 scene format (pbrt.org/fileformat-v4), and the few
// pbrt-v3 ones the parser still reads (TransformBegin/End, WorldEnd).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace ruleta::io {

// Sorted.
const std::vector<std::string>& directive_names();
bool is_directive(std::string_view word);

}  // namespace ruleta::io
