// Fuzz target: the PLY reader (ASCII and both binary byte orders) on arbitrary bytes.
#include "io/ply.h"
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ruleta;
  try {
    (void)io::parse_ply(fuzz::as_text(data, size), "fuzz.ply", [](const std::string&) {});
  } catch (const io::PlyError&) {
  } catch (const std::exception& e) {
    fuzz::defect(e);
  }
  return 0;
}
