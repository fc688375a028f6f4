# Type stubs of supportbench._cli (python/cli_module.cc).
from typing import Any, Callable, List, Optional, Tuple

def run(args: List[str],
        progress: Optional[Callable[[str, int, int], Any]] = ...) -> Tuple[int, str, str]: ...
