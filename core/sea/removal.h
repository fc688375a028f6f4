// The removal analysis of one sample (see core/sea.h): the rest solution of the whole scene's
// LP, then every removal, each judged against the rest slacks. Internal to core/sea.
#pragma once

#include <string>
#include <vector>

#include "core/geometry.h"
#include "core/sea.h"
#include "core/sea/wrench_lp.h"

namespace supportbench::sea_internal {

// Which objects reach something static through contacts between objects that are not gone
// (static objects themselves count as grounded).
std::vector<char> GroundedMask(const Model& m, const std::vector<char>& gone);

// The touching dynamic neighbours of every object (sorted, unique): the candidate edges.
std::vector<std::vector<int>> DynamicNeighbours(const Model& m);

// "812 of 2001 removals"
std::string RemovalsDone(int done, int n);

// What one sample predicts: every object's slack at rest and, per removed object, a mask of
// what falls (empty when nothing falls without a whole-scene re-solve: the object exerts no
// force on a dynamic neighbour, or a local LP settled the removal).
struct SampleOutcome {
  bool ok = true;
  std::string status;  // the failing solve, when !ok
  std::vector<double> rest_slack;
  std::vector<std::vector<char>> fell;
};

// One sample: the rest solution (the baseline its removals are judged against), then every
// removal. The rest LP is the whole scene's, started from `start` (the nominal sample's rest
// basis) when that is not empty; `rest_basis`, when given, gets this sample's rest basis.
// Removals re-solve that LP warm; with `local_first` (large scenes), a local LP around the
// removed object is tried first and spares the re-solve when it shows that nothing falls
// (see SettlesLocally).
SampleOutcome AnalyzeSample(const Scene& scene, const Model& m, const Params& prm,
                            const SeaOptions& options, bool local_first,
                            const std::vector<std::vector<int>>& neighbours,
                            const std::vector<unsigned char>& start,
                            std::vector<unsigned char>* rest_basis, LpWork* work);

}  // namespace supportbench::sea_internal
