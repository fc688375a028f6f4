# Type stubs of supportbench._sim (python/sim_module.cc).
from ._core import Graph, Scene

def groundtruth(scene: Scene, mode: str = ..., t_gt: float = ..., move_mm: float = ...,
                move_deg: float = ..., threads: int = ...) -> Graph: ...
