// Fuzz target: the graph reader (ParseGraph). An accepted graph round-trips through the
// writer, and its closure and reduction (what the scoring computes) run.
#include <cstddef>
#include <cstdint>
#include <string>

#include "scenes/scene_io.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace supportbench;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::ExpectOnlyInputErrors([&] {
    const GraphDocument doc = ParseGraph(text, "fuzz.json");
    const std::string written = GraphToJson(doc);
    if (GraphToJson(ParseGraph(written, "written.json")) != written) {
      fuzz::Finding("graph does not round-trip");
    }
    if (doc.graph.nodes().size() <= 64) {
      doc.graph.Closure();
      doc.graph.TransitiveReduction();
      doc.graph.ToDot(doc.strategy);
    }
  });
  return 0;
}
