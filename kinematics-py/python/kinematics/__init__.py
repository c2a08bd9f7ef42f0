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
precision (float32 mixed with float64 gives float64), in either byte order
(a big-endian ``>f8`` array from FITS or HDF5 is converted); integers and
booleans are converted to float64, float16 to float32, object arrays of
numbers to float64; complex and other dtypes raise ``TypeError``, and so do
masked arrays (a kernel cannot carry a mask: pass ``a.filled(np.nan)`` or the
unmasked rows). Results are new arrays unless ``out=`` is given; ``out`` may
be one of the inputs (``s.omega_body(w, w, out=w)``), which is then read
before it is written.

Every object pickles (by its name), so sequences cross
``multiprocessing``, ``concurrent.futures`` and Dask's or Ray's schedulers.
"""

import numpy as _np

from . import _kinematics

__all__ = [
    "Sequence",
    "SEQUENCES",
    "Singularity",
    "NotARotation",
    "PropagationError",
    "Chain",
    "quaternion_adaptive",
]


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


class NotARotation(ValueError):
    """A matrix given to an extraction with ``check=True`` is not a rotation:
    an entry is not finite, ``R Rᵀ`` differs from the identity by more than
    ``√ε`` in an entry, or the determinant is not positive.

    ``index`` is the first offending row (a tuple into the batch shape) and
    ``reason`` the check that failed, in the Rust crate's words.
    """

    def __init__(self, index, reason):
        self.index = index
        self.reason = reason
        super().__init__(f"the matrix at index {index} is {reason}")


class PropagationError(ValueError):
    """An error-controlled propagation could not meet its tolerance.

    ``time`` is the time it had reached and ``reason`` why it stopped there:
    ``"singular"`` (the path reached the rate maps' singularity),
    ``"step too small"``, ``"too many steps"`` or ``"not finite"``.
    """

    def __init__(self, time, reason, message):
        self.time = time
        self.reason = reason
        super().__init__(message)


def _tolerance(absolute, relative, min_step, initial_step, max_steps):
    if not (absolute > 0):
        raise ValueError(f"absolute must be positive (a purely relative tolerance has no scale at zero); got {absolute!r}")
    steps = int(max_steps)
    if not 0 < steps < 2**63:
        raise ValueError(f"max_steps must be a positive integer below 2**63; got {max_steps!r}")
    return (float(absolute), float(relative), float(min_step), float(initial_step), steps)


def _times(times):
    t = _np.asarray(times, dtype=_np.float64)
    if t.ndim != 1 or t.size < 1 or not _np.isfinite(t).all():
        raise ValueError(f"times must be a 1-D array of finite times, the start first; got shape {t.shape}")
    return t


def quaternion_adaptive(
    q, omega, times, *, along="body", absolute=1e-10, relative=1e-10, min_step=1e-12,
    initial_step=0.01, max_steps=1_000_000, scalar_first=False,
):
    """The body-to-base quaternion at each of ``times``, from ``q`` at
    ``times[0]``, integrating ``q̇ = ½ q ⊗ (0, ω_body)`` (or ``½ (0, ω_base) ⊗
    q``) with the Dormand–Prince 5(4) pair to the tolerance, renormalised
    after each step; ``omega(t)`` returns ω along ``along`` axes. Returns
    ``(times, quaternions)``, shapes ``(n,)`` and ``(n, 4)``. Never singular;
    raises :class:`PropagationError` when the tolerance cannot be met."""
    t = _times(times)
    q = _np.asarray(q, dtype=_np.float64)
    if q.shape != (4,):
        raise ValueError(f"q must have shape (4,); got {q.shape}")
    if scalar_first:
        q = _np.roll(q, -1)
    out = _np.array(
        _kinematics._quaternion_adaptive(
            q.tolist(), omega, along, t.tolist(), _tolerance(absolute, relative, min_step, initial_step, max_steps)
        )
    )
    return t, (_np.roll(out, 1, axis=-1) if scalar_first else out)


def _float(x, what):
    """``x`` as an array of native float32 or float64, as NumPy's ufuncs
    convert (and byte-swapped floats and object arrays of numbers too)."""
    if isinstance(x, _np.ma.MaskedArray):
        raise TypeError(
            f"{what} is a masked array, and the kernels cannot carry its mask; "
            "pass a.filled(np.nan) for NaN rows, or only the unmasked rows"
        )
    try:
        a = _np.asarray(x)
    except OverflowError:
        raise ValueError(f"{what} holds an integer too large for a float") from None
    dtype = a.dtype
    if dtype == _np.float32 or dtype == _np.float64:
        return a
    if dtype.kind == "f" and dtype.itemsize in (4, 8):
        return a.astype(dtype.newbyteorder("="))
    if dtype.kind in "biu":
        return a.astype(_np.float64)
    if dtype.kind == "f" and dtype.itemsize == 2:
        return a.astype(_np.float32)
    if dtype.kind == "O":
        try:
            b = a.astype(_np.float64)
        except OverflowError:
            raise ValueError(f"{what} holds a number too large for a float") from None
        except (TypeError, ValueError):
            pass
        else:
            # float() also reads strings and complex numbers with a zero
            # imaginary part; only real numbers are numbers here.
            if all(isinstance(v, (int, float, _np.integer, _np.floating)) for v in a.flat):
                return b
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
        if isinstance(spec, Sequence):
            self._core = spec._core
        elif isinstance(spec, _kinematics.Sequence):
            self._core = spec
        elif isinstance(spec, str):
            self._core = _kinematics.Sequence(spec)
        else:
            raise TypeError(f"a sequence is given as a string such as '3-2-1 body'; got {type(spec).__name__}")

    def __reduce__(self):
        return (Sequence, (self.NAME,))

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
    SINGULAR_FACTOR = property(
        lambda self: self._core.SINGULAR_FACTOR,
        doc="The factor the rate maps divide by: 'cos θ2' or 'sin θ2'.",
    )

    def mirror(self):
        """The sequence of the reversed axes in the other frame: the same
        rotation for the reversed angles (body 3-2-1 is space 1-2-3).

        >>> Sequence("3-2-1 body").mirror().NAME
        'space 1-2-3'
        """
        return Sequence(self._core.mirror())

    @classmethod
    def from_transforms3d(cls, axes):
        """The sequence of a transforms3d axes string: ``r`` (rotating axes,
        body) or ``s`` (static, space) and the three axes, ``"rzyx"`` or
        ``"sxyz"``.

        >>> Sequence.from_transforms3d("rzyx").NAME, Sequence.from_transforms3d("sxyz").NAME
        ('body 3-2-1', 'space 1-2-3')
        """
        return cls(_kinematics.Sequence.from_transforms3d(axes))

    def transform(self, angles, origin, *, degrees=False):
        """The body-to-base rigid transform, 4×4 homogeneous: rotation
        ``body_to_base``, translation ``origin`` (the body origin in base
        components); shape (..., 4, 4)."""
        r = self.body_to_base(angles, degrees=degrees)
        o = _float(origin, "origin")
        if o.ndim < 1 or o.shape[-1] != 3:
            raise ValueError(f"origin must have shape (..., 3); got {o.shape}")
        batch = _np.broadcast_shapes(r.shape[:-2], o.shape[:-1])
        out = _np.zeros(batch + (4, 4), dtype=_np.result_type(r, o))
        out[..., :3, :3] = r
        out[..., :3, 3] = o
        out[..., 3, 3] = 1.0
        return out

    def angles_adaptive(
        self, angles, omega, times, *, along="body", absolute=1e-10, relative=1e-10, min_step=1e-12,
        initial_step=0.01, max_steps=1_000_000, degrees=False,
    ):
        """The angles at each of ``times``, from ``angles`` at ``times[0]``,
        integrating ``θ̇ = rates_from_omega_*(θ, ω(t))`` with the
        Dormand–Prince 5(4) pair until every step meets the tolerance;
        ``omega(t)`` returns ω along ``along`` (``"body"`` or ``"base"``) axes,
        in rad per unit time. The angles are continuous, not wrapped. Returns
        ``(times, angles)``, shapes ``(n,)`` and ``(n, 3)``. Raises
        :class:`PropagationError` (with ``time`` and ``reason``) where the path
        reaches the singularity or the tolerance cannot be met."""
        t = _times(times)
        a = _np.asarray(angles, dtype=_np.float64)
        if a.shape != (3,):
            raise ValueError(f"angles must have shape (3,); got {a.shape}")
        if degrees:
            a = _np.deg2rad(a)
        out = _np.array(
            self._core._angles_adaptive(
                a.tolist(), omega, along, t.tolist(), _tolerance(absolute, relative, min_step, initial_step, max_steps)
            )
        )
        return t, (_np.rad2deg(out) if degrees else out)

    def singular_factor(self, angles, *, degrees=False):
        """The value of ``SINGULAR_FACTOR`` (cos θ2 or sin θ2) at each row of
        angles, shape (...): the rate maps are singular where its magnitude
        is below √ε (``is_singular``)."""
        a = _float(angles, "angles")
        if a.ndim < 1 or a.shape[-1] != 3:
            raise ValueError(f"angles must have shape (..., 3); got {a.shape}")
        theta2 = _np.deg2rad(a[..., 1]) if degrees else a[..., 1]
        return _np.sin(theta2) if self.SINGULAR_FACTOR == "sin θ2" else _np.cos(theta2)

    def convert(self, angles, to, *, degrees=False):
        """The angles of sequence ``to`` that give the orientation of
        ``angles`` of this one, through the closed-form quaternion, with the
        ranges of ``to``'s ``angles_from_quaternion``: the usual way to leave a
        sequence near its singularity for one regular there.

        >>> import numpy as np
        >>> b = Sequence("3-2-1 body").convert([0.3, 1.5, -0.2], Sequence("3-1-3 body"))
        >>> bool(Sequence("3-1-3 body").is_singular(b))
        False
        """
        to = Sequence(to)
        q = self.quaternion(angles, degrees=degrees)
        return to.angles_from_quaternion(q, degrees=degrees)

    def __repr__(self):
        return repr(self._core)

    def __str__(self):
        return str(self._core)

    def __eq__(self, other):
        return isinstance(other, Sequence) and self._core == other._core

    def __hash__(self):
        return hash(self._core)

    def _apply(self, quantity, args, *, degrees=False, out=None, singular="raise", check=False):
        """The general path: converts, checks and broadcasts the inputs as
        NumPy's ufuncs do, copies an input that ``out`` overlaps, then runs
        the kernel (``_core._call``, which takes such arrays directly)."""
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
        shape = batch + core_out
        if 0 in batch:
            # Nothing to compute (and an empty `out` may be an empty input,
            # which no overlap test sees).
            if out is not None:
                self._check_out(out, shape, dtype)
                return out
            return _np.empty(shape, dtype)
        if out is not None:
            self._check_out(out, shape, dtype)
        # The kernel writes an exact, aligned array; any other `out` (a
        # subclass, a misaligned view) receives a copy of the result.
        target = out if out is None or (type(out) is _np.ndarray and out.flags.aligned) else None
        ready = []
        for a, core in zip(arrays, core_in):
            a = _np.require(_np.broadcast_to(a, batch + core).astype(dtype, copy=False), requirements="CA")
            if target is not None and _np.may_share_memory(a, target):
                a = a.copy()
            ready.append(a)
        result = self._core._call(quantity, tuple(ready), target, degrees, singular == "nan", check)
        if result is None:
            raise AssertionError(f"{quantity}: the kernel refused prepared arrays")
        if out is not None and target is None:
            out[...] = result
            return out
        return result

    @staticmethod
    def _check_out(out, shape, dtype):
        if not isinstance(out, _np.ndarray) or isinstance(out, _np.ma.MaskedArray):
            raise TypeError("out must be a NumPy array")
        if out.shape != shape or out.dtype != dtype:
            raise ValueError(f"out must have shape {shape} and dtype {dtype}; got {out.shape} and {out.dtype}")
        if not out.flags.c_contiguous or not out.flags.writeable:
            raise ValueError("out must be C-contiguous and writeable")

    def angles_from_base_to_body(self, matrix, *, degrees=False, out=None, check=False):
        """The angles of ``[R]`` by ``atan2`` only: θ2 in [−π/2, π/2] (three
        different axes) or [0, π] (first axis = last), θ1 and θ3 in (−π, π];
        at gimbal lock θ3 = 0. With ``check=True`` a matrix that is not a
        rotation raises :class:`NotARotation` with its row's index."""
        r = self._core._call("angles_from_base_to_body", (matrix,), out, degrees, False, check)
        if r is None:
            r = self._apply("angles_from_base_to_body", (matrix,), degrees=degrees, out=out, check=check)
        return r

    def angles_from_body_to_base(self, matrix, *, degrees=False, out=None, check=False):
        """The angles of ``[R]ᵀ`` (SciPy's ``as_matrix()``), with the ranges of
        ``angles_from_base_to_body``, and its ``check``."""
        r = self._core._call("angles_from_body_to_base", (matrix,), out, degrees, False, check)
        if r is None:
            r = self._apply("angles_from_body_to_base", (matrix,), degrees=degrees, out=out, check=check)
        return r

    def angles_from_quaternion(self, quaternion, *, degrees=False, scalar_first=False, out=None):
        """The angles of a body-to-base quaternion of any norm from about
        1e-150 to 1e150 (1e-19 to 1e19 in float32; beyond, its squared norm
        over- or underflows), with the ranges of ``angles_from_base_to_body``;
        ``q`` and ``-q`` agree. A zero quaternion raises ``ValueError`` with
        its row's index."""
        if not scalar_first:
            r = self._core._call("angles_from_quaternion", (quaternion,), out, degrees, False, False)
            if r is not None:
                return r
        q = _float(quaternion, "quaternion")
        if q.ndim < 1 or q.shape[-1] != 4:
            raise ValueError(f"quaternion must have shape (..., 4); got {q.shape}")
        if scalar_first:
            q = _np.roll(q, -1, axis=-1)
        return self._apply("angles_from_quaternion", (q,), degrees=degrees, out=out)

    def _continued(self, kernel, rotations, previous, series, degrees):
        core = _SHAPES[kernel][0][0]
        name = _NAMES[kernel][0]
        r = _float(rotations, name).astype(_np.float64, copy=False)
        if r.ndim < len(core) or r.shape[r.ndim - len(core):] != core:
            want = ", ".join(str(n) for n in core)
            raise ValueError(f"{name} must have shape (..., {want}); got {r.shape}")
        batch = r.shape[: r.ndim - len(core)]
        if series and len(batch) != 1:
            raise ValueError(f"a series is a sequence of rotations along the first axis; got {name} of shape {r.shape}")
        if previous is not None:
            p = _float(previous, "previous").astype(_np.float64, copy=False)
            if degrees:
                p = _np.deg2rad(p)
            want = (3,) if series else batch + (3,)
            try:
                p = _np.broadcast_to(p, want)
            except ValueError:
                raise ValueError(f"previous must have shape {want}; got {p.shape}") from None
            p = _np.require(p, requirements="CA").reshape(-1)
        else:
            p = None
        out = _np.empty(batch + (3,))
        self._core._continued(kernel, _np.require(r, requirements="CA").reshape(-1), p, series, out.reshape(-1))
        return _np.rad2deg(out) if degrees else out

    def angles_from_base_to_body_near(self, matrix, previous, *, degrees=False):
        """The angles of ``[R]`` nearest ``previous`` (row by row, broadcast):
        of every triple giving the rotation (both θ2 branches, every 2π shift,
        at gimbal lock every split of θ1 ± θ3), the closest, not wrapped."""
        return self._continued("angles_from_base_to_body", matrix, previous, False, degrees)

    def angles_from_body_to_base_near(self, matrix, previous, *, degrees=False):
        """``angles_from_body_to_base`` nearest ``previous``, as ``angles_from_base_to_body_near``."""
        return self._continued("angles_from_body_to_base", matrix, previous, False, degrees)

    def angles_from_quaternion_near(self, quaternion, previous, *, degrees=False):
        """``angles_from_quaternion`` (scalar last) nearest ``previous``, as
        ``angles_from_base_to_body_near``."""
        return self._continued("angles_from_quaternion", quaternion, previous, False, degrees)

    def angles_from_base_to_body_series(self, matrices, start=None, *, degrees=False):
        """The angles of a series of ``[R]`` (shape (n, 3, 3)), each nearest
        the one before; the first nearest ``start``, or without one the
        first's plain extraction: a trajectory read without jumps."""
        return self._continued("angles_from_base_to_body", matrices, start, True, degrees)

    def angles_from_body_to_base_series(self, matrices, start=None, *, degrees=False):
        """``angles_from_body_to_base`` along a series, as ``angles_from_base_to_body_series``."""
        return self._continued("angles_from_body_to_base", matrices, start, True, degrees)

    def angles_from_quaternion_series(self, quaternions, start=None, *, degrees=False):
        """``angles_from_quaternion`` (scalar last) along a series, as
        ``angles_from_base_to_body_series``."""
        return self._continued("angles_from_quaternion", quaternions, start, True, degrees)

    def is_singular(self, angles, *, degrees=False):
        """Whether the rate maps are singular at each row of angles: the test
        ``rates_from_omega_*`` applies; shape (...)."""
        a = _float(angles, "angles")
        if a.ndim < 1 or a.shape[-1] != 3:
            raise ValueError(f"angles must have shape (..., 3); got {a.shape}")
        if degrees:
            a = _np.deg2rad(a)
        flat = _np.require(a, requirements="CA").reshape(-1)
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
            f"    q = self._core._call({name!r}, {args}, None, degrees, False, False)\n"
            "    if q is None:\n"
            f"        q = self._apply({name!r}, {args}, degrees=degrees)\n"
            "    return _scalar_order(q, scalar_first, out)\n"
        )
        extra = "; ``(x, y, z, w)``, or ``(w, x, y, z)`` with ``scalar_first=True``"
    elif fallible:
        source = (
            f"def {name}(self, {params}, *, degrees=False, out=None, singular='raise'):\n"
            "    if singular == 'raise' or singular == 'nan':\n"
            f"        r = self._core._call({name!r}, {args}, out, degrees, singular == 'nan', False)\n"
            "        if r is not None:\n"
            "            return r\n"
            f"    return self._apply({name!r}, {args}, degrees=degrees, out=out, singular=singular)\n"
        )
        extra = (
            ". Raises :class:`Singularity` at the first row where the sequence is singular "
            '(``SINGULARITY``), or with ``singular="nan"`` gives NaN rows there'
        )
    else:
        source = (
            f"def {name}(self, {params}, *, degrees=False, out=None):\n"
            f"    r = self._core._call({name!r}, {args}, out, degrees, False, False)\n"
            f"    return self._apply({name!r}, {args}, degrees=degrees, out=out) if r is None else r\n"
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

from ._chains import Chain  # noqa: E402  (it reads _float from this module)
