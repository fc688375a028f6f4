// Fuzz target: the PCD reader (ParseCloudPcd). An accepted cloud re-encodes to bytes that
// read back to the same points.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

#include "scenes/image_io.h"
#include "tests/fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace supportbench;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  fuzz::ExpectOnlyInputErrors([&] {
    const std::vector<LabeledPoint> points = ParseCloudPcd(bytes, "cloud.pcd");
    const std::vector<LabeledPoint> again = ParseCloudPcd(EncodePcd(points), "again.pcd");
    if (again.size() != points.size()) fuzz::Finding("PCD does not round-trip");
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (std::memcmp(again[i].p_W.data(), points[i].p_W.data(), 12) != 0 ||
          again[i].label != points[i].label) {
        fuzz::Finding("PCD point changed in the round trip");
      }
    }
  });
  return 0;
}
