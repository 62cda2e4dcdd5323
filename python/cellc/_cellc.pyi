# The compiled core of cellc (private: use the package `cellc`).
from os import PathLike
from typing import Any, Optional, Tuple, Union

__version__: str

class Cell:
    name: str
    path: PathLike[str]
    robots: list[str]
    operations: list[str]
    motions: list[str]
    warnings: list[str]
    settings: Tuple[str, str, str]
    def energy(
        self, op: str, method: Optional[str] = ..., regeneration: Optional[str] = ...
    ) -> dict[str, Any]: ...
    def trajectory(
        self,
        op: str,
        duration: Union[float, str, None] = ...,
        rate: Union[float, str, None] = ...,
        scaling: Optional[str] = ...,
        method: Optional[str] = ...,
    ) -> dict[str, Any]: ...
    def solve(
        self,
        cycle: Union[float, str, None] = ...,
        time_limit: Optional[float] = ...,
        node_limit: Optional[int] = ...,
        scaling: Optional[str] = ...,
        gap: Optional[float] = ...,
        seed: Optional[int] = ...,
    ) -> Tuple[Optional[str], bool]: ...

def load(path: Union[str, PathLike[str]]) -> Cell: ...
def solve_dataset(
    path: Union[str, PathLike[str]],
    instance: int = ...,
    time_limit: Optional[float] = ...,
    node_limit: Optional[int] = ...,
) -> Tuple[str, float, Optional[float], int, bool]: ...
def json_round(x: float) -> Optional[float]: ...
