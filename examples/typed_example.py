"""A typed use of supportbench, checked by mypy in the tests (tests/python/typing_test.py):
`MYPYPATH=build/python python3 -m mypy examples/typed_example.py`. Run it to see the numbers:
`PYTHONPATH=build/python python3 examples/typed_example.py`."""

from __future__ import annotations

import os
from typing import Dict, List

import numpy as np
import numpy.typing as npt

import supportbench as sb

HERE = os.path.dirname(os.path.abspath(__file__))
FIG3B = os.path.join(HERE, os.pardir, "scenes", "bundled", "fig3b.json")


def edge_kinds(graph: sb.Graph) -> Dict[str, int]:
    """How many edges of each kind the graph has."""
    counts: Dict[str, int] = {}
    for edge in graph.edges:
        counts[edge["kind"]] = counts.get(edge["kind"], 0) + 1
    return counts


def heights_m(scene: sb.Scene) -> npt.NDArray[np.float64]:
    """The z of each object's origin, metres."""
    return scene.positions[:, 2]


def main() -> None:
    scene: sb.Scene = sb.Scene.from_file(FIG3B)
    graphs: List[sb.Graph] = [sb.extract(scene, strategy=s) for s in ("a0", "a10N+UD")]
    truth: sb.Graph = sb.groundtruth(scene)
    for graph in graphs:
        score = sb.score(graph, truth)
        print(graph.strategy, edge_kinds(graph), f"precision {score['precision']:.2f}")
    print("heights (m):", heights_m(scene).round(3).tolist())
    verdict: str = sb.check_action(graphs[1], "lift", "B", "A")["verdict"]
    print("lift B from A:", verdict)


if __name__ == "__main__":
    main()
