"""Serial chains chosen at run time: ``kinematics.Chain``.

A chain is built from the Rust chain language (the grammar of ``chain!``),
from DH or modified-DH rows as the Robotics Toolbox's ``DHRobot`` reads
them, or from a URDF file; the Rust engine derives its closed forms once,
and every method evaluates them over NumPy arrays of joint values.

Conventions: ``tool_to_base(q)`` is the tool's pose, tool components to base
components, as a 4×4 homogeneous matrix (rtb's ``fkine(q).A``, Pinocchio's
``oMf``). ``jacobian_base(q)`` is the geometric Jacobian in base components,
6×n with rows (v, ω) (rtb's ``jacob0``, Pinocchio's ``LOCAL_WORLD_ALIGNED``);
``jacobian_tool(q)`` the same in tool components (rtb's ``jacobe``,
Pinocchio's ``LOCAL``). Joint values are ``(..., dof)`` and broadcast.
"""

import numpy as _np

from . import _kinematics

_DH_KEYS = ("theta", "d", "a", "alpha", "offset", "joint")


def _joints(x, name, dof):
    """``x`` as a float64 array of shape (..., dof)."""
    from . import _float

    a = _float(x, name).astype(_np.float64, copy=False)
    if a.ndim < 1 or a.shape[-1] != dof:
        raise ValueError(f"{name} must have shape (..., {dof}); got {a.shape}")
    return a


def _transform(m, name):
    if m is None:
        return None
    a = _np.asarray(m, dtype=_np.float64)
    if a.shape != (4, 4):
        raise ValueError(f"{name} must be a 4×4 homogeneous transform; got shape {a.shape}")
    return a.tolist()


class Chain:
    """A serial chain (robot arm, wrist, gimbal stack), from a spec in the
    Rust chain language: elementary transforms ``Rx Ry Rz Tx Ty Tz`` of joint
    variables ``q1 … qn``, constants (radians, or ``°``/``deg``) or named
    lengths, and ``DH(...)``/``MDH(...)`` rows.

    >>> arm = Chain("Rz(q1) Tx(l1) Rz(q2) Tx(l2)", {"l1": 1.0, "l2": 0.5})
    >>> arm.dof
    2
    >>> round(float(arm.tool_to_base([0.0, 0.0])[0, 3]), 12)
    1.5

    A bad spec raises ``ValueError`` with the Rust grammar's message and the
    byte range of the offending token.
    """

    __slots__ = ("_core",)

    def __init__(self, spec, dimensions=None):
        if isinstance(spec, Chain):
            self._core = spec._core
        elif isinstance(spec, _kinematics.Chain):
            self._core = spec
        elif isinstance(spec, str):
            dims = [(str(k), float(v)) for k, v in dict(dimensions or {}).items()]
            self._core = _kinematics.Chain(spec, dims)
        else:
            raise TypeError(f"a chain is given as a string such as 'Rz(q1) Tx(0.5)'; got {type(spec).__name__}")

    @classmethod
    def from_dh(cls, rows, modified=False, base=None, tool=None):
        """The chain of DH rows, each a mapping with keys ``theta``, ``d``,
        ``a``, ``alpha``, ``offset`` (missing ones 0) and ``joint`` (``"R"``,
        the default, or ``"P"``): for a revolute joint θ = q + offset, for a
        prismatic one d = q + offset, as rtb's ``DHRobot`` reads its links;
        standard DH (``Rz(θ) Tz(d) Tx(a) Rx(α)``) or with ``modified=True``
        Craig's (``Rx(α) Tx(a) Rz(θ) Tz(d)``). ``base`` and ``tool`` are 4×4
        homogeneous transforms before the first row and after the last."""
        tuples = []
        for i, row in enumerate(rows):
            unknown = set(row) - set(_DH_KEYS)
            if unknown:
                raise ValueError(f"DH row {i} has unknown keys {sorted(unknown)}; the keys are {list(_DH_KEYS)}")
            joint = row.get("joint", "R")
            if joint not in ("R", "P"):
                raise ValueError(f"DH row {i}: joint must be 'R' or 'P'; got {joint!r}")
            try:
                values = tuple(float(row.get(k, 0.0)) for k in _DH_KEYS[:5])
            except OverflowError:
                raise ValueError(f"DH row {i} holds a number too large for a float") from None
            tuples.append(values + (joint == "P",))
        core = _kinematics.Chain.from_dh(tuples, bool(modified), _transform(base, "base"), _transform(tool, "tool"))
        return cls(core)

    @classmethod
    def from_urdf(cls, path, base_link, tip_link):
        """The serial path from ``base_link`` to ``tip_link`` of the URDF file
        at ``path``; a string starting with ``<`` is read as the URDF text."""
        if isinstance(path, str) and path.lstrip().startswith("<"):
            return cls(_kinematics.Chain.from_urdf(path, base_link, tip_link))
        return cls(_kinematics.Chain.from_urdf_file(path, base_link, tip_link))

    dof = property(lambda self: self._core.dof, doc="The number of joints.")
    joints = property(lambda self: tuple(self._core.joints), doc="'R' or 'P' per joint.")
    FORMULAS = property(lambda self: self._core.FORMULAS, doc="Every formula, as the table chain! prints.")
    CHAIN = property(lambda self: self._core.CHAIN, doc="The chain as elementary transforms.")
    SINGULAR_FACTORS = property(
        lambda self: tuple(self._core.SINGULAR_FACTORS),
        doc="Where det J vanishes, one condition per factor (six joints with a spherical wrist).",
    )

    def __repr__(self):
        return repr(self._core)

    def __reduce__(self):
        return (Chain, (self._core,))

    def _apply(self, quantity, arrays, names):
        r = self._core._call(quantity, arrays)
        if r is not None:
            return r
        ready = [_joints(a, n, self.dof) for a, n in zip(arrays, names)]
        try:
            batch = _np.broadcast_shapes(*(a.shape[:-1] for a in ready))
        except ValueError:
            shapes = ", ".join(f"{n} {a.shape}" for n, a in zip(names, ready))
            raise ValueError(f"the inputs do not broadcast together: {shapes}") from None
        ready = tuple(_np.require(_np.broadcast_to(a, batch + (self.dof,)), requirements="CA") for a in ready)
        r = self._core._call(quantity, ready)
        if r is None:
            raise AssertionError(f"{quantity}: the kernel refused prepared arrays")
        return r

    def tool_to_base(self, q):
        """The tool's pose (tool to base), 4×4 homogeneous; shape (..., 4, 4)."""
        return self._apply("tool_to_base", (q,), ("q",))

    def base_to_tool(self, q):
        """The inverse of ``tool_to_base``; shape (..., 4, 4)."""
        t = self.tool_to_base(q)
        r = _np.swapaxes(t[..., :3, :3], -1, -2)
        out = _np.zeros_like(t)
        out[..., :3, :3] = r
        out[..., :3, 3] = -_np.einsum("...ij,...j->...i", r, t[..., :3, 3])
        out[..., 3, 3] = 1.0
        return out

    def link_to_base(self, q):
        """The pose of every link's frame (after each DH row, or after each
        joint's own factor); shape (..., dof, 4, 4)."""
        return self._apply("link_to_base", (q,), ("q",))

    def jacobian_base(self, q):
        """The geometric Jacobian in base components, rows (v, ω); shape (..., 6, dof)."""
        return self._apply("jacobian_base", (q,), ("q",))

    def jacobian_tool(self, q):
        """The geometric Jacobian in tool components, rows (v, ω); shape (..., 6, dof)."""
        return self._apply("jacobian_tool", (q,), ("q",))

    def jacobian_base_dot(self, q, qd):
        """J̇, the time derivative of ``jacobian_base`` at joint rates ``qd``; shape (..., 6, dof)."""
        return self._apply("jacobian_base_dot", (q, qd), ("q", "qd"))

    def tool_velocity(self, q, qd):
        """The tool's velocity ``J q̇`` in base components, ``(v, ω)``; shape (..., 6)."""
        return self._apply("tool_velocity", (q, qd), ("q", "qd"))

    def tool_acceleration(self, q, qd, qdd):
        """The tool's acceleration ``J q̈ + J̇ q̇`` in base components, ``(a, α)``; shape (..., 6)."""
        return self._apply("tool_acceleration", (q, qd, qdd), ("q", "qd", "qdd"))

    def singular_factors(self, q):
        """The factors of det J (``SINGULAR_FACTORS``), shape (..., k); k = 0
        where det J does not factor."""
        return self._apply("singular_factors", (q,), ("q",))

    def is_singular(self, q):
        """Whether each configuration is singular (a factor of det J below √ε
        times the chain's size to its power of length); shape (...)."""
        a = _joints(q, "q", self.dof)
        flat = _np.require(a, requirements="CA").reshape(-1)
        return _np.array([c is not None for c in self._core._singular(flat)], dtype=bool).reshape(a.shape[:-1])

    def tool_angles(self, q, sequence, *, degrees=False):
        """The tool's orientation as angles of ``sequence`` (a
        ``kinematics.Sequence``), read from ``tool_to_base``; shape (..., 3)."""
        from . import Sequence

        t = self.tool_to_base(q)
        return Sequence(sequence).angles_from_body_to_base(_np.ascontiguousarray(t[..., :3, :3]), degrees=degrees)

    def analytic_jacobian(self, q, sequence, *, singular="raise"):
        """The Jacobian of ``(position, angles of sequence)``: rows (v,
        θ̇) = ``[[I, 0], [0, W_base⁻¹]] @ jacobian_base``, through the
        sequence's closed-form rate map; raises ``kinematics.Singularity`` where
        the tool's angles are singular (``singular="nan"`` for NaN there).
        Shape (..., 6, dof)."""
        from . import Sequence, Singularity

        s = Sequence(sequence)
        j = self.jacobian_base(q)
        angles = self.tool_angles(q, s)
        w = _np.swapaxes(j[..., 3:, :], -1, -2)  # (..., dof, 3)
        try:
            rates = s.rates_from_omega_base(angles[..., None, :], w, singular=singular)
        except Singularity as e:
            # The index into q's batch shape, without the column axis.
            raise Singularity(e.sequence, e.index[:-1], e.condition) from None
        out = j.copy()
        out[..., 3:, :] = _np.swapaxes(rates, -1, -2)
        return out
