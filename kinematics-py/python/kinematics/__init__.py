"""Closed-form rigid-body kinematics for every rotation sequence, on NumPy arrays.

The 24 rotation sequences (12 body-fixed, 12 space-fixed) with their rotation
matrices, angular-velocity maps, inverse rate maps (with the singularity
reported), angular accelerations and their inverses, angle extraction and
quaternions, computed by the Rust crate ``kinematics`` on SIMD lanes.

Conventions (those of the Rust crate):

* Angles ``(θ1, θ2, θ3)`` are in order of application, in **radians** unless
  ``degrees=True`` (which applies to angles only: rates, ω and their
  derivatives are always radians per unit time).
* ``base_to_body`` is Kamman's passive ``[R]``: body components = ``[R]`` @
  base components. ``body_to_base`` is its transpose, the active matrix
  SciPy's ``Rotation.as_matrix()`` returns.
* ``omega_*_body`` / ``*_base``: ω along body or base axes.
* Quaternions are those of ``body_to_base``, scalar last ``(x, y, z, w)`` as
  SciPy's default, or scalar first with ``scalar_first=True``.

Arrays of angles, rates and ω have shape ``(..., 3)``, matrices
``(..., 3, 3)``, quaternions ``(..., 4)``; the leading dimensions broadcast
as in NumPy's ufuncs. float64 and float32 are computed in their own
precision (float32 mixed with float64 gives float64); integers and booleans
are converted to float64, float16 to float32; complex, object and other
dtypes raise ``TypeError``. Results are new arrays unless ``out=`` is given.
"""

import numpy as _np

from . import _kinematics

__all__ = ["Sequence", "SEQUENCES", "Singularity"]


class Singularity(ValueError):
    """A rate map was asked for rates at a singular configuration (gimbal lock).

    ``index`` is the first offending row (a tuple into the broadcast shape)
    and ``condition`` the condition that holds there, e.g. ``"cos θ2 = 0"``.
    """

    def __init__(self, sequence, index, condition):
        self.sequence = sequence
        self.index = index
        self.condition = condition
        super().__init__(
            f"{sequence} is singular at index {index}: {condition} "
            "(pass singular='nan' for NaN rows instead)"
        )


def _float(x, what):
    """``x`` as an array of float32 or float64, as NumPy's ufuncs convert."""
    a = _np.asarray(x)
    kind = a.dtype.kind
    if a.dtype in (_np.float32, _np.float64):
        return a
    if kind in "biu":
        return a.astype(_np.float64)
    if a.dtype == _np.float16:
        return a.astype(_np.float32)
    raise TypeError(f"{what} must be real numbers; got an array of dtype {a.dtype}")


# Per kernel: the core shape of each input and of the output, and the
# inputs' names. The quantities come from the Rust descriptor table
# (``_kinematics.QUANTITIES``: name, input names, output shape, can fail,
# meaning); the three extractions are not quantities of the table.
_VECTOR, _MATRIX, _QUATERNION = (3,), (3, 3), (4,)
_SHAPES = {name: (tuple(_VECTOR for _ in inputs), tuple(dims)) for name, inputs, dims, _, _ in _kinematics.QUANTITIES}
_NAMES = {name: tuple(inputs) for name, inputs, _, _, _ in _kinematics.QUANTITIES}
_SHAPES.update(
    angles_from_base_to_body=((_MATRIX,), _VECTOR),
    angles_from_body_to_base=((_MATRIX,), _VECTOR),
    angles_from_quaternion=((_QUATERNION,), _VECTOR),
)
_NAMES.update(
    angles_from_base_to_body=("matrix",),
    angles_from_body_to_base=("matrix",),
    angles_from_quaternion=("quaternion",),
)


class Sequence:
    """A rotation sequence, from a spec in the Rust crate's grammar.

    >>> import kinematics
    >>> s = kinematics.Sequence("3-2-1 body")
    >>> s.NAME, s.SINGULARITY
    ('body 3-2-1', 'cos θ2 = 0')
    >>> kinematics.Sequence("zyx intrinsic") == s
    True

    Axes are ``3-2-1``, ``z-y-x``, ``Z-Y-X``, ``zyx`` or ``321`` (all dashed
    or none, digits or letters); the frame ``body`` (``intrinsic``) or
    ``space`` (``extrinsic``), before or after the axes, a comma between
    optional, letters in any case: ``Sequence("ZYX body")`` is body 3-2-1,
    since here the frame word, not the case, says intrinsic or extrinsic
    (use ``from_scipy`` for SciPy's case rule).
    """

    __slots__ = ("_core",)

    def __init__(self, spec):
        if isinstance(spec, _kinematics.Sequence):
            self._core = spec
        elif isinstance(spec, str):
            self._core = _kinematics.Sequence(spec)
        else:
            raise TypeError(f"a sequence is given as a string such as '3-2-1 body'; got {type(spec).__name__}")

    @classmethod
    def from_scipy(cls, seq):
        """The sequence of a SciPy ``Rotation.from_euler`` string: uppercase
        letters are intrinsic (body), lowercase extrinsic (space).

        >>> Sequence.from_scipy("ZYX").NAME, Sequence.from_scipy("xyz").NAME
        ('body 3-2-1', 'space 1-2-3')
        """
        return cls(_kinematics.Sequence.from_scipy(seq))

    NAME = property(lambda self: self._core.NAME, doc="The sequence in words, e.g. 'body 3-2-1'.")
    AXES = property(lambda self: self._core.AXES, doc="The axes, 1-based, in order of application.")
    FRAME = property(lambda self: self._core.FRAME, doc="'body' or 'space'.")
    SINGULARITY = property(
        lambda self: self._core.SINGULARITY,
        doc="Where the rate maps are singular: 'cos θ2 = 0' or 'sin θ2 = 0'.",
    )
    FORMULAS = property(lambda self: self._core.FORMULAS, doc="Every formula, as a textbook table.")

    def __repr__(self):
        return repr(self._core)

    def __str__(self):
        return str(self._core)

    def __eq__(self, other):
        return isinstance(other, Sequence) and self._core == other._core

    def __hash__(self):
        return hash(self._core)

    def _apply(self, quantity, args, *, degrees=False, out=None, singular="raise", angles_out=False):
        if singular not in ("raise", "nan"):
            raise ValueError(f"singular must be 'raise' or 'nan'; got {singular!r}")
        core_in, core_out = _SHAPES[quantity]
        names = _NAMES[quantity]
        arrays = [_float(a, name) for a, name in zip(args, names)]
        for a, core, name in zip(arrays, core_in, names):
            if a.ndim < len(core) or a.shape[a.ndim - len(core):] != core:
                want = ", ".join(str(n) for n in core)
                raise ValueError(f"{name} must have shape (..., {want}); got {a.shape}")
        dtype = _np.result_type(*arrays)
        try:
            batch = _np.broadcast_shapes(*(a.shape[: a.ndim - len(c)] for a, c in zip(arrays, core_in)))
        except ValueError:
            shapes = ", ".join(f"{n} {a.shape}" for n, a in zip(names, arrays))
            raise ValueError(f"the inputs do not broadcast together: {shapes}") from None
        flat = []
        for k, (a, core) in enumerate(zip(arrays, core_in)):
            a = _np.broadcast_to(a, batch + core).astype(dtype, copy=False)
            if degrees and k == 0 and names[0] == "angles":
                a = _np.deg2rad(a)
            flat.append(_np.ascontiguousarray(a).reshape(-1))
        shape = batch + core_out
        if out is None:
            out = _np.empty(shape, dtype=dtype)
        else:
            if not isinstance(out, _np.ndarray):
                raise TypeError("out must be a NumPy array")
            if out.shape != shape or out.dtype != dtype:
                raise ValueError(f"out must have shape {shape} and dtype {dtype}; got {out.shape} and {out.dtype}")
            if not out.flags.c_contiguous or not out.flags.writeable:
                raise ValueError("out must be C-contiguous and writeable")
        if out.size:
            first = self._core._compute(quantity, flat, out.reshape(-1), singular == "nan")
            if first is not None:
                index = tuple(int(i) for i in _np.unravel_index(first, batch)) if batch else ()
                raise Singularity(self.NAME, index, self.SINGULARITY)
        if degrees and angles_out:
            _np.rad2deg(out, out=out)
        return out

    def angles_from_base_to_body(self, matrix, *, degrees=False, out=None):
        """The angles of ``[R]`` by ``atan2`` only: θ2 in [−π/2, π/2] (three
        different axes) or [0, π] (first axis = last), θ1 and θ3 in (−π, π];
        at gimbal lock θ3 = 0."""
        return self._apply("angles_from_base_to_body", (matrix,), degrees=degrees, out=out, angles_out=True)

    def angles_from_body_to_base(self, matrix, *, degrees=False, out=None):
        """The angles of ``[R]ᵀ`` (SciPy's ``as_matrix()``), with the ranges of ``angles_from_base_to_body``."""
        return self._apply("angles_from_body_to_base", (matrix,), degrees=degrees, out=out, angles_out=True)

    def angles_from_quaternion(self, quaternion, *, degrees=False, scalar_first=False, out=None):
        """The angles of a body-to-base quaternion (any non-zero norm), with the
        ranges of ``angles_from_base_to_body``; ``q`` and ``-q`` agree."""
        q = _float(quaternion, "quaternion")
        if q.ndim < 1 or q.shape[-1] != 4:
            raise ValueError(f"quaternion must have shape (..., 4); got {q.shape}")
        if scalar_first:
            q = _np.roll(q, -1, axis=-1)
        norms = _np.linalg.norm(q, axis=-1)
        if _np.any(norms == 0):
            bad = tuple(int(i) for i in _np.argwhere(norms == 0)[0])
            raise ValueError(f"quaternion at index {bad} has zero norm")
        return self._apply("angles_from_quaternion", (q,), degrees=degrees, out=out, angles_out=True)

    def is_singular(self, angles, *, degrees=False):
        """Whether the rate maps are singular at each row of angles: the test
        ``rates_from_omega_*`` applies; shape (...)."""
        a = _float(angles, "angles")
        if a.ndim < 1 or a.shape[-1] != 3:
            raise ValueError(f"angles must have shape (..., 3); got {a.shape}")
        if degrees:
            a = _np.deg2rad(a)
        flat = _np.ascontiguousarray(a).reshape(-1)
        out = _np.empty(a.shape[:-1], dtype=bool)
        if out.size:
            self._core._is_singular(flat, out.reshape(-1))
        return out



def _quantity_method(name, inputs, dims, fallible, meaning):
    """The method of one quantity of the descriptor table, with its real
    signature: written from a template, as ``dataclasses`` writes its
    methods, from names that are the table's own identifiers."""
    if not all(n.isidentifier() for n in (name, *inputs)):
        raise ValueError(f"the descriptor names {name}({', '.join(inputs)}) are not identifiers")
    params = ", ".join(inputs)
    shape = ", ".join(str(d) for d in dims)
    args = f"({params},)"
    if tuple(dims) == _QUATERNION:
        source = (
            f"def {name}(self, {params}, *, degrees=False, scalar_first=False, out=None):\n"
            f"    q = self._apply({name!r}, {args}, degrees=degrees)\n"
            "    return _scalar_order(q, scalar_first, out)\n"
        )
        extra = "; ``(x, y, z, w)``, or ``(w, x, y, z)`` with ``scalar_first=True``"
    elif fallible:
        source = (
            f"def {name}(self, {params}, *, degrees=False, out=None, singular='raise'):\n"
            f"    return self._apply({name!r}, {args}, degrees=degrees, out=out, singular=singular)\n"
        )
        extra = (
            ". Raises :class:`Singularity` at the first row where the sequence is singular "
            '(``SINGULARITY``), or with ``singular="nan"`` gives NaN rows there'
        )
    else:
        source = (
            f"def {name}(self, {params}, *, degrees=False, out=None):\n"
            f"    return self._apply({name!r}, {args}, degrees=degrees, out=out)\n"
        )
        extra = ""
    scope = {"_scalar_order": _scalar_order}
    exec(source, scope)
    method = scope[name]
    method.__qualname__ = f"Sequence.{name}"
    method.__module__ = __name__
    method.__doc__ = f"{meaning}; shape (..., {shape}){extra}."
    return method


def _scalar_order(q, scalar_first, out):
    """The kernel's scalar-first Euler parameters in the order asked, into
    ``out`` if given."""
    if not scalar_first:
        q = _np.roll(q, -1, axis=-1)
    if out is None:
        return q
    if not isinstance(out, _np.ndarray) or out.shape != q.shape or out.dtype != q.dtype:
        raise ValueError(f"out must be an array of shape {q.shape} and dtype {q.dtype}")
    out[...] = q
    return out


for _name, _inputs, _dims, _fallible, _meaning in _kinematics.QUANTITIES:
    setattr(Sequence, _name, _quantity_method(_name, _inputs, _dims, _fallible, _meaning))
del _name, _inputs, _dims, _fallible, _meaning

SEQUENCES = tuple(Sequence(s) for s in _kinematics.SEQUENCES)
"""All 24 sequences: body 1-2-3 … then space … 3-2-3."""
