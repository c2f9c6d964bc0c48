from ._aoctomap import *  # noqa: F401,F403
from ._aoctomap import PlanResult, Tree
from typing import Any
import numpy.typing as npt

def plan(tree: Tree, start: npt.ArrayLike, goal: npt.ArrayLike, *, radius: float, **options: Any) -> PlanResult: ...
