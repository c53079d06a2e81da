// Fuzz target, built once per format (fuzz_image_exr, _png, _pfm, _hdr; CMake defines
// RULETA_FUZZ_DECODER as io::detail::decode_<format>): the decoder on arbitrary bytes gives an
// image or an ImageError — for EXR also one of OpenEXR's Iex exceptions, which read_image names
// the file in — and nothing else. The sanitizers and libFuzzer's limits report crashes,
// undefined behaviour, leaks, allocations beyond -malloc_limit_mb and slow inputs.
#include <Iex.h>

#include "fuzz_support.h"
#include "io/image_formats.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ruleta;
  try {
    const io::Image image = RULETA_FUZZ_DECODER(fuzz::as_text(data, size));
    if (image.rgb.size() !=
        3 * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height))
      std::abort();
  } catch (const io::ImageError&) {
  } catch (const Iex::BaseExc&) {
  } catch (const std::exception& e) {
    fuzz::defect(e);
  }
  return 0;
}
