// Extracts the graph of a two-box stack through the installed library.
#include <iostream>

#include "core/extractor.h"

int main() {
  using namespace supportbench;
  Scene scene;
  Object table;
  table.id = "table";
  table.shape = Box{{1, 1, 0.1}};
  table.position_WB = {0, 0, -0.05};
  table.is_static = true;
  Object box;
  box.id = "box";
  box.shape = Box{{0.1, 0.1, 0.1}};
  box.position_WB = {0, 0, 0.05};
  box.mass_kg = 0.5;
  scene.objects = {table, box};
  const Extraction ex = ExtractSupport(scene, ExtractorOptions{});
  if (ex.graph.num_edges() != 1 || !ex.graph.HasEdge(0, 1)) return 1;
  std::cout << "table supports box\n";
  return 0;
}
