// Fuzz target: the scene reader (ParseScene). A scene it accepts must survive what every
// command does with it next: written and read back unchanged, and the support extraction.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/extractor.h"
#include "scenes/scene_io.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace supportbench;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::ExpectOnlyInputErrors([&] {
    const Scene scene = ParseScene(text, "fuzz.json");
    // Round trip: the writer's text reads back to the same text.
    const std::string written = SceneToJson(scene);
    if (SceneToJson(ParseScene(written, "written.json")) != written) {
      fuzz::Finding("scene does not round-trip");
    }
    // Extraction of small accepted scenes (large ones only cost time, not coverage).
    if (scene.objects.size() <= 24) ExtractSupport(scene, ExtractorOptions{});
  });
  return 0;
}
