// Fuzz target: the 16-bit PNG depth/label reader (DecodePng16Image). An accepted image has
// as many pixels as its size says, and re-encodes to an image that decodes to the same.
#include <cstddef>
#include <cstdint>
#include <string>

#include "scenes/image_io.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace supportbench;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  fuzz::ExpectOnlyInputErrors([&] {
    const Image16 image = DecodePng16Image(bytes, "depth/000000.png", "depth");
    if (image.pixels.size() != static_cast<std::size_t>(image.width) * image.height) {
      fuzz::Finding("pixel count disagrees with the size");
    }
    if (image.pixels.size() <= 65536) {
      const Image16 again = DecodePng16Image(EncodePng16(image), "again.png", "depth");
      if (again.pixels != image.pixels) fuzz::Finding("PNG does not round-trip");
    }
  });
  return 0;
}
