// Fuzz target: the pbrt-v4 tokenizer and parser on arbitrary text. Any outcome but a
// SceneDescription or a located ParseError is a defect.
#include "fuzz_support.h"
#include "io/pbrt/parser.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ruleta;
  const std::string text(fuzz::as_text(data, size));
  try {
    (void)io::parse_pbrt_string(text, "fuzz.pbrt", "/nonexistent-fuzz-dir",
                                [](const io::SourceLocation&, const std::string&) {});
  } catch (const io::ParseError&) {
  } catch (const std::exception& e) {
    fuzz::defect(e);
  }
  return 0;
}
