// A support graph on scene indices: node i is the scene's object i. Graph files name their
// nodes, and a perceived scene's graph names the true objects its objects were matched to;
// this is where those names become the scene's indices, at the boundary, once.
#pragma once

#include "core/geometry.h"
#include "core/graph.h"
#include "core/scene_correspondence.h"

namespace supportbench {

// `graph` re-indexed onto `scene`: nodes are the scene's object ids in scene order, and every
// edge whose two end names are objects of the scene is kept with its kind. Edges naming
// something else (an unmatched perceived object, a hand) are dropped.
SupportGraph OnSceneIndices(const SupportGraph& graph, const Scene& scene);

// A graph on a seen scene's indices (node i is seen object i, as the extractor makes it)
// carried onto the true scene's indices through `match`: nodes are the truth's object ids in
// scene order, and an edge is kept with its kind when both its ends are matched.
SupportGraph OnTrueIndices(const SupportGraph& seen_graph, const SceneCorrespondence& match,
                           const Scene& truth);

}  // namespace supportbench
