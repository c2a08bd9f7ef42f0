"""Types of the public API; conventions and units are in the module docstring."""

from typing import Literal, Optional

import numpy as np
from numpy.typing import ArrayLike, NDArray

_Float = np.floating
_Singular = Literal["raise", "nan"]

__all__ = ["Sequence", "SEQUENCES", "Singularity"]

class Singularity(ValueError):
    sequence: str
    index: tuple[int, ...]
    condition: str
    def __init__(self, sequence: str, index: tuple[int, ...], condition: str) -> None: ...

class Sequence:
    def __init__(self, spec: str) -> None: ...
    @classmethod
    def from_scipy(cls, seq: str) -> "Sequence": ...
    @property
    def NAME(self) -> str: ...
    @property
    def AXES(self) -> tuple[int, int, int]: ...
    @property
    def FRAME(self) -> Literal["body", "space"]: ...
    @property
    def SINGULARITY(self) -> str: ...
    @property
    def FORMULAS(self) -> str: ...
    def __eq__(self, other: object) -> bool: ...
    def __hash__(self) -> int: ...
    def base_to_body(self, angles: ArrayLike, *, degrees: bool = ..., out: Optional[NDArray[_Float]] = ...) -> NDArray[_Float]: ...
    def body_to_base(self, angles: ArrayLike, *, degrees: bool = ..., out: Optional[NDArray[_Float]] = ...) -> NDArray[_Float]: ...
    def omega_map_body(self, angles: ArrayLike, *, degrees: bool = ..., out: Optional[NDArray[_Float]] = ...) -> NDArray[_Float]: ...
    def omega_map_base(self, angles: ArrayLike, *, degrees: bool = ..., out: Optional[NDArray[_Float]] = ...) -> NDArray[_Float]: ...
    def omega_body(
        self, angles: ArrayLike, rates: ArrayLike, *, degrees: bool = ..., out: Optional[NDArray[_Float]] = ...
    ) -> NDArray[_Float]: ...
    def omega_base(
        self, angles: ArrayLike, rates: ArrayLike, *, degrees: bool = ..., out: Optional[NDArray[_Float]] = ...
    ) -> NDArray[_Float]: ...
    def rates_from_omega_body(
        self,
        angles: ArrayLike,
        omega: ArrayLike,
        *,
        degrees: bool = ...,
        out: Optional[NDArray[_Float]] = ...,
        singular: _Singular = ...,
    ) -> NDArray[_Float]: ...
    def rates_from_omega_base(
        self,
        angles: ArrayLike,
        omega: ArrayLike,
        *,
        degrees: bool = ...,
        out: Optional[NDArray[_Float]] = ...,
        singular: _Singular = ...,
    ) -> NDArray[_Float]: ...
    def omega_dot_body(
        self,
        angles: ArrayLike,
        rates: ArrayLike,
        accels: ArrayLike,
        *,
        degrees: bool = ...,
        out: Optional[NDArray[_Float]] = ...,
    ) -> NDArray[_Float]: ...
    def omega_dot_base(
        self,
        angles: ArrayLike,
        rates: ArrayLike,
        accels: ArrayLike,
        *,
        degrees: bool = ...,
        out: Optional[NDArray[_Float]] = ...,
    ) -> NDArray[_Float]: ...
    def accels_from_omega_dot_body(
        self,
        angles: ArrayLike,
        rates: ArrayLike,
        omega_dot: ArrayLike,
        *,
        degrees: bool = ...,
        out: Optional[NDArray[_Float]] = ...,
        singular: _Singular = ...,
    ) -> NDArray[_Float]: ...
    def accels_from_omega_dot_base(
        self,
        angles: ArrayLike,
        rates: ArrayLike,
        omega_dot: ArrayLike,
        *,
        degrees: bool = ...,
        out: Optional[NDArray[_Float]] = ...,
        singular: _Singular = ...,
    ) -> NDArray[_Float]: ...
    def quaternion(
        self, angles: ArrayLike, *, degrees: bool = ..., scalar_first: bool = ..., out: Optional[NDArray[_Float]] = ...
    ) -> NDArray[_Float]: ...
    def body_to_base_dot(
        self, angles: ArrayLike, rates: ArrayLike, *, degrees: bool = ..., out: Optional[NDArray[_Float]] = ...
    ) -> NDArray[_Float]: ...
    def body_to_base_partials(
        self, angles: ArrayLike, *, degrees: bool = ..., out: Optional[NDArray[_Float]] = ...
    ) -> NDArray[_Float]: ...
    def angles_from_base_to_body(
        self, matrix: ArrayLike, *, degrees: bool = ..., out: Optional[NDArray[_Float]] = ...
    ) -> NDArray[_Float]: ...
    def angles_from_body_to_base(
        self, matrix: ArrayLike, *, degrees: bool = ..., out: Optional[NDArray[_Float]] = ...
    ) -> NDArray[_Float]: ...
    def angles_from_quaternion(
        self,
        quaternion: ArrayLike,
        *,
        degrees: bool = ...,
        scalar_first: bool = ...,
        out: Optional[NDArray[_Float]] = ...,
    ) -> NDArray[_Float]: ...
    def is_singular(self, angles: ArrayLike, *, degrees: bool = ...) -> NDArray[np.bool_]: ...

SEQUENCES: tuple[Sequence, ...]
