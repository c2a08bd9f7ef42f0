"""Hypothesis properties of the Python package over what NumPy users pass it:
batch shapes (unbatched, empty, up to four batch dimensions), dtypes,
memory layouts, broadcasting and ``out=``, for a sample of all 24 sequences
and for run-time chains.

* Every quantity of the descriptor table gives, for any batch shape, dtype,
  layout (strided, Fortran order, negative strides, big-endian, read-only,
  an ndarray subclass, object arrays, lists) and broadcast, the bits of the
  same numbers passed C-contiguous, and the bits of the one-configuration
  calls (the Rust scalar kernel); ``degrees=True`` the bits of
  ``np.deg2rad``; ``singular="nan"`` NaN exactly at ``is_singular`` rows.
* The extractions: the contiguous bits for every layout, the documented
  ranges, the rotation rebuilt, the one-matrix calls within 4 ULPs of π on
  the circle (the Rust crate's bound for its SIMD ``atan2``), any positive
  scale of a quaternion read alike; with NaN or infinite entries, NaN in
  the batch where one rotation at a time gives NaN.
* Integers, booleans, float16 (either byte order), object arrays and lists
  convert as documented.
* ``out=`` receives the result and is returned; an ``out`` that is, or
  overlaps, an input gives the result without aliasing, also when the
  overlap is through another base object; a wrong ``out`` raises
  ``ValueError``/``TypeError`` and is left as it was; an ndarray subclass
  and an unaligned array are arrays like any other.
* Errors only of the documented types (``ValueError``, ``TypeError``, and
  their subclasses ``Singularity``, ``NotARotation``, ``PropagationError``)
  for malformed values, dtypes, shapes, options and specs, never a Rust
  panic; ``Singularity``, ``NotARotation`` and the zero quaternion carry the
  first offending index into the (broadcast) batch.
* The engine's plain-Python formulas (``KINEMATICS_GENERATED_PY``) agree.
* ``_near``/``_series``, ``is_singular``, ``singular_factor``,
  ``transform``, ``convert``, ``mirror``.
* ``Chain``: batch shapes, broadcasting of ``q``, ``qd``, ``qdd``, layouts
  and dtypes against contiguous float64 and one configuration at a time;
  ``tool_angles``, ``analytic_jacobian`` and its singularity's index.
* Threaded batches (past ``PARALLEL_ROWS``, and split on purpose with
  ``KINEMATICS_PARALLEL_ROWS``/``KINEMATICS_THREADS``) give the bits of one
  thread and the first singular row.

Examples per test: the defaults below, or ``KINEMATICS_HYPOTHESIS_EXAMPLES``
for every test (a longer recorded run). Derandomized, without a database, so
that every run explores the same examples.
"""

import contextlib
import importlib.util
import math
import mmap
import os

import numpy as np
import pytest

if os.environ.get("KINEMATICS_REQUIRE_TOOLS"):
    import hypothesis  # noqa: F401  (CI installs it: a missing one is a failure)
else:
    pytest.importorskip("hypothesis")

from hypothesis import HealthCheck, Phase, given, note, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp
from numpy.lib.stride_tricks import as_strided

import kinematics
from kinematics import SEQUENCES, Chain, NotARotation, Sequence, Singularity

EXAMPLES = "KINEMATICS_HYPOTHESIS_EXAMPLES"

settings.register_profile(
    "kinematics",
    deadline=None,
    derandomize=True,
    database=None,
    print_blob=False,
    # Without the explain phase, which costs ten times the shrinking on a
    # failure here and only annotates the report.
    phases=[Phase.explicit, Phase.reuse, Phase.generate, Phase.target, Phase.shrink],
    suppress_health_check=[
        HealthCheck.too_slow,
        HealthCheck.data_too_large,
        HealthCheck.filter_too_much,
        HealthCheck.large_base_example,
    ],
)


def examples(default):
    """The ``kinematics`` profile with ``default`` examples, or
    ``KINEMATICS_HYPOTHESIS_EXAMPLES`` of them when that is set."""
    count = os.environ.get(EXAMPLES)
    return settings(settings.get_profile("kinematics"), max_examples=int(count) if count else default)


# ---------------------------------------------------------------------------
# The package's tables, and helpers.

QUANTITIES = {
    name: (tuple(inputs), tuple(dims), bool(fallible)) for name, inputs, dims, fallible, _ in kinematics._kinematics.QUANTITIES
}
EXTRACTIONS = {"angles_from_base_to_body": (3, 3), "angles_from_body_to_base": (3, 3), "angles_from_quaternion": (4,)}
METHODS = sorted(QUANTITIES) + sorted(EXTRACTIONS)
FLOATS = (np.float64, np.float32)
SEQUENCE = st.sampled_from(SEQUENCES)
PI = math.pi

# Angles where the closed forms change branch or meet their singularity,
# their neighbours, and magnitudes far from the unit circle.
SPECIAL = (
    0.0, -0.0, PI, -PI, PI / 2, -PI / 2, 2 * PI, float(np.nextafter(PI, 0)), float(np.nextafter(-PI, 0)),
    float(np.nextafter(PI / 2, 0)), float(np.nextafter(PI / 2, 4)), PI / 2 + 1e-9, 1e-9, 1e-300, 5e-324,
    1e6, -1e6, 1e15,
)
# The boundary of the extractions' ranges (tests/tests/ranges.rs).
BOUNDARY = (0.0, -0.0, PI, -PI, PI / 2, -PI / 2, float(np.nextafter(PI, 0)), float(np.nextafter(-PI, 0)), PI / 2 + 1e-12, 1e-15)
NONFINITE = (math.nan, math.inf, -math.inf, 1e300, -1e300, 1.7976931348623157e308, 5e-324)


class Tagged(np.ndarray):
    """A plain ndarray subclass (as ``np.memmap`` or an astropy ``Quantity``)."""


def cast(x, dtype):
    """``x`` as a C-contiguous array of ``dtype`` (float32 overflow to inf is intended)."""
    with np.errstate(all="ignore"):
        return np.ascontiguousarray(x, dtype=dtype)


@st.composite
def numbers(draw, shape, specials=SPECIAL, scale=None):
    """float64 values of ``shape``: uniform on a drawn scale from a drawn
    seed (cheap for a few hundred rows), some entries replaced by drawn
    special values."""
    seed = draw(st.integers(0, 2**32 - 1))
    if scale is None:
        scale = draw(st.sampled_from((3.5, 1.0, 1e-4, 30.0, 1e5)))
    x = np.random.default_rng(seed).uniform(-scale, scale, shape)
    if x.size and specials:
        flat = x.reshape(-1)
        for i, v in draw(st.lists(st.tuples(st.integers(0, x.size - 1), st.sampled_from(specials)), max_size=min(8, x.size))):
            flat[i] = v
    return x


LAYOUTS = ("contiguous", "fortran", "strided", "negative", "moved", "big-endian", "read-only", "subclass", "object", "list")


def lay_out(x, layout):
    """The numbers of ``x`` (C-contiguous float32 or float64) in another
    memory layout or container, and the dtype the package computes them in."""
    if layout == "contiguous":
        return x, x.dtype
    if layout == "fortran":
        return np.asfortranarray(x), x.dtype
    if layout == "strided":
        big = np.full(tuple(2 * n + 1 for n in x.shape), np.nan, x.dtype)
        view = big[tuple(slice(1, None, 2) for _ in x.shape)]
        view[...] = x
        return view, x.dtype
    if layout == "negative":
        return np.flip(np.flip(x).copy()), x.dtype
    if layout == "moved":
        return np.moveaxis(np.ascontiguousarray(np.moveaxis(x, -1, 0)), 0, -1), x.dtype
    if layout == "big-endian":
        return x.astype(x.dtype.newbyteorder(">")), x.dtype
    if layout == "read-only":
        y = x.copy()
        y.flags.writeable = False
        return y, x.dtype
    if layout == "subclass":
        return x.copy().view(Tagged), x.dtype
    if layout == "object":
        return x.astype(object), np.dtype(np.float64)
    if layout == "list":
        if 0 in x.shape:  # a list cannot hold an empty axis's core shape
            return x, x.dtype
        return x.tolist(), np.dtype(np.float64)
    raise AssertionError(layout)


def unaligned(x):
    """A C-contiguous but misaligned copy of ``x`` (as ``np.frombuffer`` at an
    odd offset gives, e.g. a record read from a binary file)."""
    raw = np.zeros(x.nbytes + x.itemsize, dtype=np.uint8)
    u = np.frombuffer(raw.data, dtype=x.dtype, count=x.size, offset=1).reshape(x.shape)
    u[...] = x
    assert u.flags.c_contiguous and not u.flags.aligned
    return u


def first_index(mask):
    """The first True of ``mask`` in C order, as a tuple of ints."""
    return tuple(int(i) for i in np.unravel_index(int(np.argmax(mask.reshape(-1))), mask.shape))


def assert_bits(got, want, what):
    """The same shape, dtype and bits (NaN where NaN, whatever its payload)."""
    assert isinstance(got, np.ndarray), f"{what}: got a {type(got).__name__}"
    want = np.asarray(want)
    assert got.shape == want.shape, f"{what}: shape {got.shape}, want {want.shape}"
    assert got.dtype == want.dtype, f"{what}: dtype {got.dtype}, want {want.dtype}"
    g, w = np.array(got, order="C"), np.array(want, order="C")
    if g.dtype.kind != "f":
        same = g == w
    else:
        u = np.dtype(f"u{g.itemsize}")
        same = (np.isnan(g) & np.isnan(w)) | (g.view(u) == w.view(u))
    if not np.all(same):
        i = tuple(int(k) for k in np.argwhere(~np.asarray(same))[0])
        raise AssertionError(
            f"{what}: {np.count_nonzero(~same)} of {same.size} differ; at {i}: {g[i]!r} against {w[i]!r}"
        )


def on_circle(a, b):
    """|a - b| on the circle, in float64."""
    d = np.abs(np.asarray(a, np.float64) - np.asarray(b, np.float64))
    return np.minimum(d, 2 * PI - d)


DOCUMENTED = (ValueError, TypeError)  # Singularity, NotARotation and PropagationError are ValueErrors


def run(f, *args, **kwargs):
    """``f(*args, **kwargs)``; a Rust panic (pyo3's PanicException is a
    BaseException) becomes an AssertionError naming it."""
    try:
        return f(*args, **kwargs)
    except Exception:
        raise
    except BaseException as e:
        if isinstance(e, (KeyboardInterrupt, SystemExit)):
            raise
        raise AssertionError(f"{type(e).__module__}.{type(e).__qualname__} (a Rust panic): {e}") from e


def outcome(f, *args, **kwargs):
    """``(result, None)`` or ``(None, exception)`` for a documented exception
    type; any other exception fails, naming its type."""
    try:
        return run(f, *args, **kwargs), None
    except DOCUMENTED as e:
        return None, e
    except AssertionError:
        raise
    except Exception as e:
        raise AssertionError(f"{type(e).__module__}.{type(e).__qualname__} is not a documented exception type: {e}") from e


def lock_value(s):
    return 0.0 if s.SINGULAR_FACTOR == "sin θ2" else PI / 2


def core_in(name):
    if name in QUANTITIES:
        return ((3,),) * len(QUANTITIES[name][0])
    return (EXTRACTIONS[name],)


def core_out(name):
    return QUANTITIES[name][1] if name in QUANTITIES else (3,)


def rotations_of(s, name, angles):
    """The rotations an extraction reads, from angles."""
    if name == "angles_from_quaternion":
        return s.quaternion(angles)
    if name == "angles_from_base_to_body":
        return s.base_to_body(angles)
    return s.body_to_base(angles)


def draw_inputs(data, s, name, shapes, dtype):
    """C-contiguous inputs of ``name`` with batch shapes ``shapes``."""
    if name in QUANTITIES:
        return [cast(data.draw(numbers(shape + (3,)), f"input {k}"), dtype) for k, shape in enumerate(shapes)]
    (shape,) = shapes
    angles = data.draw(numbers(shape + (3,), specials=BOUNDARY, scale=3.5), "angles of the rotations")
    return [cast(rotations_of(s, name, angles), dtype)]


def draw_options(data, name):
    options = {"degrees": data.draw(st.booleans(), "degrees")}
    if name in QUANTITIES and QUANTITIES[name][2]:
        options["singular"] = "nan"
    if name in ("angles_from_base_to_body", "angles_from_body_to_base"):
        options["check"] = data.draw(st.booleans(), "check")
    if name in ("quaternion", "angles_from_quaternion"):
        options["scalar_first"] = data.draw(st.booleans(), "scalar_first")
    return options


def batch_shapes(count):
    return hnp.mutually_broadcastable_shapes(num_shapes=count, min_dims=0, max_dims=4, min_side=0, max_side=4)


# ---------------------------------------------------------------------------
# Sequences: shapes, dtypes, layouts, broadcasting.


@examples(150)
@given(st.data())
def test_quantities_give_the_scalar_kernels_bits_over_shapes_dtypes_and_layouts(data):
    s = data.draw(SEQUENCE, "sequence")
    name = data.draw(st.sampled_from(sorted(QUANTITIES)), "quantity")
    inputs, dims, fallible = QUANTITIES[name]
    shapes = data.draw(batch_shapes(len(inputs)), "batch shapes")
    batch = shapes.result_shape
    degrees = data.draw(st.booleans(), "degrees")
    given_, contiguous = [], []
    for shape, input_name in zip(shapes.input_shapes, inputs):
        dtype = data.draw(st.sampled_from(FLOATS), f"{input_name} dtype")
        x = cast(data.draw(numbers(shape + (3,)), input_name), dtype)
        obj, computed_in = lay_out(x, data.draw(st.sampled_from(LAYOUTS), f"{input_name} layout"))
        given_.append(obj)
        contiguous.append(cast(x, computed_in))
    dtype = np.result_type(*contiguous)
    f = getattr(s, name)
    options = {"degrees": degrees, **({"singular": "nan"} if fallible else {})}
    got = run(f, *given_, **options)
    assert type(got) is np.ndarray and got.shape == batch + dims and got.dtype == dtype, (got.shape, got.dtype)
    # The same numbers, C-contiguous and of one batch shape: the compiled fast path.
    full = [np.ascontiguousarray(np.broadcast_to(c.astype(dtype), batch + (3,))) for c in contiguous]
    assert_bits(got, run(f, *full, **options), "against the contiguous batch")
    # One configuration at a time: the Rust scalar kernel.
    one = np.empty(batch + dims, dtype)
    for idx in np.ndindex(*batch):
        one[idx] = run(f, *(np.ascontiguousarray(x[idx]) for x in full), **options)
    assert_bits(got, one, "against one configuration at a time")
    if degrees:
        with np.errstate(all="ignore"):
            radians = [np.deg2rad(full[0])] + full[1:]
        assert_bits(got, run(f, *radians, **dict(options, degrees=False)), "degrees against np.deg2rad")
    if fallible:
        singular = s.is_singular(full[0], degrees=degrees)
        assert np.isnan(got[singular]).all(), "a singular row is not NaN"
        if singular.any():
            try:
                run(f, *given_, degrees=degrees)
            except Singularity as e:
                assert e.index == first_index(singular), (e.index, first_index(singular))
                assert e.condition == s.SINGULARITY and e.sequence == s.NAME
            else:
                raise AssertionError("a singular row did not raise Singularity")
        else:
            assert_bits(run(f, *given_, degrees=degrees), got, "singular='raise' where nothing is singular")


def lock_rows(data, s, angles):
    """Some rows of ``angles`` put at (or within 1e-15 of) gimbal lock."""
    rows = angles.reshape(-1, 3)
    if len(rows):
        for i in data.draw(st.lists(st.integers(0, len(rows) - 1), max_size=3), "rows at lock"):
            rows[i, 1] = lock_value(s) + data.draw(st.sampled_from((0.0, 1e-15, -1e-15)), "from lock") + (
                data.draw(st.sampled_from((0.0, PI, -PI)), "the other lock") if s.SINGULAR_FACTOR == "cos θ2" else 0.0
            )
    return angles


@examples(150)
@given(st.data())
def test_extractions_over_shapes_dtypes_and_layouts(data):
    s = data.draw(SEQUENCE, "sequence")
    name = data.draw(st.sampled_from(sorted(EXTRACTIONS)), "extraction")
    batch = data.draw(hnp.array_shapes(min_dims=0, max_dims=4, min_side=0, max_side=4), "batch shape")
    dtype = np.dtype(data.draw(st.sampled_from(FLOATS), "dtype"))
    angles = lock_rows(data, s, data.draw(numbers(batch + (3,), specials=BOUNDARY, scale=3.5), "angles"))
    rotations = rotations_of(s, name, angles)
    options = {"degrees": data.draw(st.booleans(), "degrees")}
    if name == "angles_from_quaternion":
        # q and -q are the same rotation; the kernels read the sign row by row.
        signs = np.where(np.random.default_rng(data.draw(st.integers(0, 2**32 - 1))).random(batch) < 0.5, -1.0, 1.0)
        rotations = rotations * signs[..., None]
        if data.draw(st.booleans(), "scalar_first"):
            options["scalar_first"] = True
            rotations = np.roll(rotations, 1, axis=-1)
    else:
        options["check"] = data.draw(st.booleans(), "check")
    x = cast(rotations, dtype)
    obj, computed_in = lay_out(x, data.draw(st.sampled_from(LAYOUTS), "layout"))
    if computed_in != dtype:
        # float32 numbers read as float64 (objects, lists) are a float32
        # rounding of a rotation, not a rotation to float64's √ε.
        options.pop("check", None)
    f = getattr(s, name)
    got = run(f, obj, **options)
    assert type(got) is np.ndarray and got.shape == batch + (3,) and got.dtype == computed_in
    contiguous = cast(x, computed_in)
    assert_bits(got, run(f, contiguous, **options), "against the contiguous batch")
    radians = run(f, contiguous, **dict(options, degrees=False))
    if options["degrees"]:
        assert_bits(got, np.rad2deg(radians), "degrees against np.rad2deg")
    if options.get("check"):
        assert_bits(radians, run(f, contiguous, **dict(options, degrees=False, check=False)), "check=True on rotations")
    # The documented ranges, exactly, in the dtype computed in.
    pi = np.asarray(np.pi, computed_in)
    t1, t2, t3 = radians[..., 0], radians[..., 1], radians[..., 2]
    assert np.all((t1 > -pi) & (t1 <= pi) & (t3 > -pi) & (t3 <= pi)), "θ1 or θ3 outside (−π, π]"
    if s.AXES[0] == s.AXES[2]:
        assert np.all((t2 >= 0) & (t2 <= pi)), "θ2 outside [0, π]"
    else:
        assert np.all(np.abs(t2) <= pi / 2), "θ2 outside [−π/2, π/2]"
    # The rotation is rebuilt (to the precision of the numbers given).
    eps = np.finfo(dtype).eps
    if name == "angles_from_quaternion":
        rebuilt, target = s.body_to_base(radians), s.body_to_base(cast(angles, computed_in))
    else:
        rebuilt, target = rotations_of(s, name, radians), contiguous
    assert np.all(np.abs(rebuilt - target) <= 64 * eps), np.abs(rebuilt - target).max()
    # One rotation at a time: the scalar extraction, within 4 ULPs of π
    # (the batches' SIMD atan2 is not libm's; tests/tests/batch.rs).
    one = np.empty(batch + (3,), computed_in)
    for idx in np.ndindex(*batch):
        one[idx] = run(f, np.ascontiguousarray(contiguous[idx]), **dict(options, degrees=False))
    worst = on_circle(radians, one).max(initial=0.0) / (PI * np.finfo(computed_in).eps)
    assert worst <= 4.0, f"batch against one rotation at a time: {worst:.2f} ULPs of π"


@examples(100)
@given(st.data())
def test_extractions_of_non_finite_entries_agree_with_the_scalar_path(data):
    """A NaN or infinite entry (the Rust crate: "non-finite input gives
    non-finite output"): the batch gives NaN where one rotation at a time
    gives NaN, and agrees elsewhere within 4 ULPs of π, as on rotations."""
    s = data.draw(SEQUENCE, "sequence")
    name = data.draw(st.sampled_from(sorted(EXTRACTIONS)), "extraction")
    n = data.draw(st.integers(1, 12), "rows")
    dtype = np.dtype(data.draw(st.sampled_from(FLOATS), "dtype"))
    x = rotations_of(s, name, data.draw(numbers((n, 3), specials=BOUNDARY, scale=3.5), "angles"))
    flat = x.reshape(n, -1)
    for i, k, v in data.draw(
        st.lists(st.tuples(st.integers(0, n - 1), st.integers(0, flat.shape[1] - 1), st.sampled_from((math.nan, math.inf, -math.inf))), max_size=6),
        "non-finite entries",
    ):
        flat[i, k] = v
    x = cast(x, dtype)
    f = getattr(s, name)
    got = run(f, x)
    one = np.stack([run(f, np.ascontiguousarray(x[i])) for i in range(n)])
    assert np.array_equal(np.isnan(got), np.isnan(one)), f"NaN in the batch {got.tolist()}, one at a time {one.tolist()}"
    finite = ~np.isnan(one)
    worst = on_circle(got[finite], one[finite]).max(initial=0.0) / (PI * np.finfo(dtype).eps)
    assert worst <= 4.0, f"{worst:.2f} ULPs of π"


INTEGERS = (
    hnp.integer_dtypes(endianness="?") | hnp.unsigned_integer_dtypes(endianness="?") | hnp.boolean_dtypes()
)


@examples(100)
@given(st.data())
def test_integers_booleans_float16_objects_and_lists_convert_as_documented(data):
    """Integers and booleans become float64, float16 float32, object arrays
    of real numbers and lists float64, float32 mixed with float64 float64
    (byte-swapped float16 has a test of its own below)."""
    s = data.draw(SEQUENCE, "sequence")
    name = data.draw(st.sampled_from(sorted(QUANTITIES)), "quantity")
    inputs, dims, fallible = QUANTITIES[name]
    shapes = data.draw(batch_shapes(len(inputs)), "batch shapes")
    given_, converted = [], []
    for shape, input_name in zip(shapes.input_shapes, inputs):
        kind = data.draw(st.sampled_from(("integer", "float16", "object", "list", "float32", "float64")), f"{input_name} kind")
        shape = shape + (3,)
        if kind == "integer":
            x = data.draw(hnp.arrays(INTEGERS, shape), input_name)
            given_.append(x)
            converted.append(x.astype(np.float64))
        elif kind == "float16":
            x = data.draw(hnp.arrays(np.float16, shape), input_name)
            given_.append(x)
            converted.append(x.astype(np.float32))
        elif kind in ("object", "list"):
            element = st.one_of(
                st.floats(-1e3, 1e3),
                st.integers(-(10**6), 10**6),
                st.booleans(),
                st.floats(-1e3, 1e3, width=32).map(np.float32),
                st.integers(-100, 100).map(np.int8),
                st.integers(0, 2**64 - 1).map(np.uint64),
            )
            x = data.draw(hnp.arrays(object, shape, elements=element), input_name)
            if kind == "object" or 0 in shape:
                given_.append(x)
                converted.append(x.astype(np.float64))
            else:
                # A list is read as np.asarray reads it: bools and float32
                # scalars alone make float32, as NumPy promotes them.
                given_.append(x.tolist())
                converted.append(np.asarray(x.tolist()).astype(expected_dtype(x.tolist())))
        else:
            x = cast(data.draw(numbers(shape), input_name), kind)
            given_.append(x)
            converted.append(x)
    options = {"singular": "nan"} if fallible else {}
    f = getattr(s, name)
    got = run(f, *given_, **options)
    want = run(f, *converted, **options)
    assert_bits(got, want, "against the documented conversion")
    assert got.dtype == np.result_type(*converted)


@examples(30)
@given(st.data())
def test_byte_swapped_float16_converts_like_native_float16(data):
    """float16 becomes float32 as float32 and float64 are kept: in either
    byte order (">f2" from a big-endian file)."""
    s = data.draw(SEQUENCE, "sequence")
    name = data.draw(st.sampled_from(METHODS), "method")
    batch = data.draw(hnp.array_shapes(min_dims=0, max_dims=2, min_side=0, max_side=3), "batch shape")
    xs = [cast(x, np.float16) for x in draw_inputs(data, s, name, [batch] * len(core_in(name)), np.float64)]
    f = getattr(s, name)
    options = {"singular": "nan"} if name in QUANTITIES and QUANTITIES[name][2] else {}
    want = run(f, *(x.astype(np.float32) for x in xs), **options)
    result, error = outcome(f, *(x.astype(">f2") for x in xs), **options)
    assert error is None, f">f2: {error!r}"
    assert_bits(result, want, ">f2 against float32")


@examples(100)
@given(st.data())
def test_singular_rows_raise_with_the_first_index_into_the_broadcast_batch(data):
    s = data.draw(SEQUENCE, "sequence")
    name = data.draw(st.sampled_from(sorted(n for n, q in QUANTITIES.items() if q[2])), "rate map")
    inputs, dims, _ = QUANTITIES[name]
    shapes = data.draw(batch_shapes(len(inputs)), "batch shapes")
    batch = shapes.result_shape
    dtype = data.draw(st.sampled_from(FLOATS), "dtype")
    angles = data.draw(numbers(shapes.input_shapes[0] + (3,), specials=()), "angles")
    # Regular rows (the factor at least 0.2), then some at gimbal lock.
    rows = angles.reshape(-1, 3)
    if s.SINGULAR_FACTOR == "sin θ2":
        rows[:, 1] = 0.2 + (rows[:, 1] % (PI - 0.4))
    else:
        rows[:, 1] = -PI / 2 + 0.2 + (rows[:, 1] % (PI - 0.4))
    angles = lock_rows(data, s, angles)
    others = [data.draw(numbers(shape + (3,)), f"input {k}") for k, shape in enumerate(shapes.input_shapes[1:], 1)]
    arrays = [cast(angles, dtype)] + [cast(x, dtype) for x in others]
    given_ = [lay_out(x, data.draw(st.sampled_from(LAYOUTS[:8]), f"layout {k}"))[0] for k, x in enumerate(arrays)]
    singular = s.is_singular(np.broadcast_to(arrays[0], batch + (3,)))
    f = getattr(s, name)
    result, error = outcome(f, *given_)
    if singular.any():
        assert isinstance(error, Singularity), f"{error!r} at a singular row"
        assert error.index == first_index(singular), (error.index, first_index(singular))
        assert isinstance(error.index, tuple) and all(type(i) is int for i in error.index)
        assert error.condition == s.SINGULARITY and error.sequence == s.NAME
        assert f"index {error.index}" in str(error)
    else:
        assert error is None, repr(error)
        assert result.shape == batch + dims
    nan = run(f, *given_, singular="nan")
    assert np.isnan(nan[singular]).all()
    assert np.isfinite(nan[~singular]).all(), "a regular finite row is not finite"


# ---------------------------------------------------------------------------
# out=


def draw_call(data):
    """A method of a sequence, inputs of drawn batch shapes and dtype, its
    options, and the result of calling it: the set-up of the ``out=`` tests."""
    s = data.draw(SEQUENCE, "sequence")
    name = data.draw(st.sampled_from(METHODS), "method")
    shapes = data.draw(batch_shapes(len(core_in(name))), "batch shapes")
    dtype = data.draw(st.sampled_from(FLOATS), "dtype")
    xs = draw_inputs(data, s, name, shapes.input_shapes, dtype)
    options = draw_options(data, name)
    f = getattr(s, name)
    return f, xs, options, run(f, *xs, **options)


@examples(100)
@given(st.data())
def test_out_receives_the_result_and_is_returned(data):
    f, xs, options, want = draw_call(data)
    kind = data.draw(st.sampled_from(("empty", "nan", "view of a larger buffer")), "out")
    if kind == "empty":
        out = np.empty(want.shape, want.dtype)
    elif kind == "nan":
        out = np.full(want.shape, np.nan, want.dtype)
    else:
        start = data.draw(st.integers(0, 5), "offset")
        buffer = np.full(want.size + start + 3, np.nan, want.dtype)
        out = buffer[start : start + want.size].reshape(want.shape)
    assert run(f, *xs, out=out, **options) is out
    assert_bits(out, want, "out")


def overlapping_case(data, distinct_bases, empty):
    """A method's inputs laid one after another into one buffer, and ``out``
    a C-contiguous view of the same buffer that is one of the inputs or
    overlaps some of them; with ``distinct_bases`` each view has its own
    base object (``as_strided``), as views of one ``mmap`` or of
    ``np.frombuffer`` slices have. ``empty``: the batch has a zero-length
    axis, or has none."""
    s = data.draw(SEQUENCE, "sequence")
    name = data.draw(st.sampled_from(METHODS), "method")
    if not empty and data.draw(st.booleans(), "a long batch"):
        # Longer than the kernels' blocks of rows, which are read before
        # they are written.
        input_shapes = [(data.draw(st.integers(60, 300), "rows"),)] * len(core_in(name))
    else:
        input_shapes = data.draw(
            batch_shapes(len(core_in(name))).filter(lambda b: (math.prod(b.result_shape) == 0) == empty), "batch shapes"
        ).input_shapes
    dtype = data.draw(st.sampled_from(FLOATS), "dtype")
    xs = draw_inputs(data, s, name, input_shapes, dtype)
    options = draw_options(data, name)
    want = run(getattr(s, name), *xs, **options)
    offsets, end = [], 0
    for x in xs:
        end += data.draw(st.integers(0, 4), "gap")
        offsets.append(end)
        end += x.size
    same = [k for k, x in enumerate(xs) if x.shape == want.shape and x.dtype == want.dtype]
    where = data.draw(st.sampled_from(("the input itself", "inside an input", "anywhere")), "out")
    if where == "the input itself" and same:
        start = offsets[data.draw(st.sampled_from(same), "which input")]
    elif where == "inside an input":
        k = data.draw(st.integers(0, len(xs) - 1), "which input")
        start = offsets[k] + data.draw(st.integers(0, max(xs[k].size - 1, 0)), "from its start")
    else:
        start = data.draw(st.integers(0, max(end - 1, 0)), "out's offset")
    buffer = np.full(max(end, start + want.size) + 1, np.nan, dtype)

    def view(offset, shape):
        v = buffer[offset : offset + math.prod(shape)].reshape(shape)
        return as_strided(v) if distinct_bases else v

    views = [view(o, x.shape) for o, x in zip(offsets, xs)]
    for v, x in zip(views, xs):
        v[...] = x
    out = view(start, want.shape)
    for k in same:
        if offsets[k] == start and not distinct_bases:
            out = views[k]  # the very object: s.omega_body(a, w, out=w)
    note(f"inputs at {offsets}, out at {start} ({want.size} scalars), buffer of {buffer.size}")
    return s, name, views, out, options, want


@examples(150)
@given(st.data())
def test_out_that_is_or_overlaps_an_input_reads_the_input_first(data):
    s, name, views, out, options, want = overlapping_case(data, distinct_bases=False, empty=False)
    assert run(getattr(s, name), *views, out=out, **options) is out
    assert_bits(out, want, "out overlapping an input")


@examples(50)
@given(st.data())
def test_an_empty_out_that_is_or_overlaps_an_empty_input(data):
    """The same for a batch with a zero-length axis: nothing to compute,
    the empty out returned."""
    s, name, views, out, options, want = overlapping_case(data, distinct_bases=False, empty=True)
    assert run(getattr(s, name), *views, out=out, **options) is out
    assert_bits(out, want, "an empty out")


@examples(100)
@given(st.data())
def test_out_overlapping_an_input_through_another_base_object(data):
    """The same with each view its own base object: NumPy's
    ``may_share_memory`` sees the overlap, and the result must not depend
    on how the views were made."""
    s, name, views, out, options, want = overlapping_case(data, distinct_bases=True, empty=False)
    assert run(getattr(s, name), *views, out=out, **options) is out
    assert_bits(out, want, "out overlapping an input through another base object")


def wrong_outs(shape, dtype):
    """Outs of the wrong shape, dtype, layout or type: (description, out)."""
    other = np.float32 if dtype == np.float64 else np.float64
    yield "float of the other width", np.zeros(shape, other)
    yield "big-endian", np.zeros(shape, np.dtype(dtype).newbyteorder(">"))
    yield "int64", np.zeros(shape, np.int64)
    yield "object", np.zeros(shape, object)
    yield "one more batch axis", np.zeros((2,) + shape, dtype)
    yield "a core axis short", np.zeros(shape[:-1] + (shape[-1] - 1,), dtype)
    yield "a batch axis longer", np.zeros((shape[0] + 1,) + shape[1:], dtype) if len(shape) > 1 else np.zeros((2,), dtype)
    if len(shape) > 1:
        yield "flattened", np.zeros((math.prod(shape),), dtype)
    yield "0-d", np.zeros((), dtype)
    yield "a list", np.zeros(shape, dtype).tolist()
    yield "a tuple", tuple(np.zeros(shape, dtype).reshape(-1))
    yield "a float", 0.0
    read_only = np.zeros(shape, dtype)
    read_only.flags.writeable = False
    yield "read-only", read_only
    yield "masked", np.ma.masked_array(np.zeros(shape, dtype), mask=False)
    yield "strided", np.zeros(shape[:-1] + (2 * shape[-1],), dtype)[..., ::2]
    yield "reversed", np.zeros(shape, dtype)[..., ::-1]
    if math.prod(shape) > shape[-1]:
        yield "Fortran order", np.zeros(shape, dtype, order="F")


@examples(100)
@given(st.data())
def test_a_wrong_out_raises_a_documented_error_and_is_left_as_it_was(data):
    f, xs, options, want = draw_call(data)
    for what, out in wrong_outs(want.shape, want.dtype):
        before = np.array(out, copy=True) if isinstance(out, np.ndarray) else None
        result, error = outcome(f, *xs, out=out, **options)
        if error is None:
            # Only a layout the docs would refuse may be taken, and then
            # filled right (quaternion's out= is copied into as NumPy does).
            assert what in ("strided", "reversed", "Fortran order", "masked"), f"out {what} was accepted"
            assert result is out
            assert_bits(np.asarray(out), want, f"out {what}")
        elif before is not None:
            assert_bits(np.asarray(out), np.asarray(before), f"out {what} after the refusal")


@examples(50)
@given(st.data())
def test_out_may_be_an_ndarray_subclass(data):
    """``np.memmap`` and other subclasses are arrays of the result's shape
    and dtype; ``isinstance(out, np.ndarray)`` is what the Python layer
    asks."""
    f, xs, options, want = draw_call(data)
    if data.draw(st.booleans(), "memmap") and want.size:
        backing = mmap.mmap(-1, want.nbytes)
        out = np.ndarray.__new__(np.memmap, want.shape, want.dtype, buffer=backing)
    else:
        out = np.zeros(want.shape, want.dtype).view(Tagged)
    result, error = outcome(f, *xs, out=out, **options)
    assert error is None, f"out of type {type(out).__name__}: {error!r}"
    assert result is out
    assert_bits(np.asarray(out), want, "out of a subclass")


@examples(50)
@given(st.data())
def test_unaligned_arrays_are_read_and_written_like_aligned_ones(data):
    """A C-contiguous array at an odd address (``np.frombuffer`` at an
    offset, a packed record) is a float array like any other, as an input
    and as ``out``."""
    s = data.draw(SEQUENCE, "sequence")
    name = data.draw(st.sampled_from(METHODS + ["is_singular", "singular_factor", "_near", "_series"]), "method")
    dtype = data.draw(st.sampled_from(FLOATS), "dtype")
    batch = data.draw(hnp.array_shapes(min_dims=1, max_dims=2, min_side=1, max_side=6), "batch shape")
    if name in ("is_singular", "singular_factor"):
        a = cast(data.draw(numbers(batch + (3,)), "angles"), dtype)
        f = getattr(s, name)
        result, error = outcome(f, unaligned(a))
        assert error is None, f"unaligned angles: {error!r}"
        assert_bits(result, f(a), "unaligned angles")
        return
    if name in ("_near", "_series"):
        a = data.draw(numbers((batch[0], 3), specials=BOUNDARY, scale=3.0), "angles")
        m = cast(s.body_to_base(a), dtype)
        if name == "_near":
            result, error = outcome(s.angles_from_body_to_base_near, unaligned(m), unaligned(a))
            want = s.angles_from_body_to_base_near(m, a)
        else:
            result, error = outcome(s.angles_from_body_to_base_series, unaligned(m))
            want = s.angles_from_body_to_base_series(m)
        assert error is None, f"unaligned {name} input: {error!r}"
        assert_bits(result, want, f"unaligned {name} input")
        return
    xs = draw_inputs(data, s, name, [batch] * len(core_in(name)), dtype)
    options = draw_options(data, name)
    f = getattr(s, name)
    want = run(f, *xs, **options)
    if data.draw(st.booleans(), "unaligned out"):
        out = unaligned(np.zeros(want.shape, want.dtype))
        result, error = outcome(f, *xs, out=out, **options)
        what = "an unaligned out"
    else:
        which = data.draw(st.integers(0, len(xs) - 1), "which input")
        xs = [unaligned(x) if k == which else x for k, x in enumerate(xs)]
        result, error = outcome(f, *xs, **options)
        what = f"unaligned input {which}"
    # A refusal would have to be a documented one; none is documented for
    # a float array, so the result is what the aligned arrays give.
    assert error is None, f"{what}: {error!r}"
    assert_bits(np.asarray(result), want, what)


# ---------------------------------------------------------------------------
# Errors only of the documented types.

PY_JUNK = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-(2**70), 2**70),
    st.integers(10**309, 10**320),  # a real number that is no float64
    st.floats(),
    st.complex_numbers(max_magnitude=1e3),
    st.fractions(max_denominator=10),
    st.decimals(allow_nan=True, places=3),
    st.text(max_size=3),
    st.binary(max_size=3),
    st.lists(st.floats(), max_size=3),
    st.dictionaries(st.text(max_size=2), st.integers(), max_size=2),
    st.sampled_from(
        [object(), Ellipsis, slice(1), np.float32(1.5), np.int8(3), np.datetime64("2020-01-01"), np.complex64(1j), np.bool_(True), "3"]
    ),
)
REFUSED_DTYPES = st.one_of(
    hnp.complex_number_dtypes(endianness="?"),
    hnp.byte_string_dtypes(max_len=3),
    hnp.unicode_string_dtypes(max_len=3),
    hnp.datetime64_dtypes(endianness="?"),
    hnp.timedelta64_dtypes(endianness="?"),
    st.just(np.dtype(np.longdouble)),
    hnp.array_dtypes(subtype_strategy=hnp.scalar_dtypes(), max_size=2),
)
ACCEPTED_DTYPES = st.one_of(
    hnp.floating_dtypes(sizes=(16, 32, 64), endianness="?"),
    hnp.integer_dtypes(endianness="?"),
    hnp.unsigned_integer_dtypes(endianness="?"),
    hnp.boolean_dtypes(),
)


def junk(core):
    """Inputs that are not arrays of real numbers of shape (..., *core), or
    are, with any values at all."""
    shapes = hnp.array_shapes(min_dims=0, max_dims=3, min_side=0, max_side=3).map(lambda b: b + core)
    wrong_shapes = hnp.array_shapes(min_dims=0, max_dims=4, min_side=0, max_side=5)
    return st.one_of(
        hnp.arrays(REFUSED_DTYPES, shapes),
        hnp.arrays(object, shapes, elements=PY_JUNK),
        hnp.arrays(ACCEPTED_DTYPES, shapes),
        hnp.arrays(ACCEPTED_DTYPES, wrong_shapes),
        shapes.map(lambda s: np.ma.masked_array(np.zeros(s), mask=np.zeros(s, bool))),
        st.recursive(PY_JUNK, lambda inner: st.lists(inner, max_size=4), max_leaves=12),
        hnp.arrays(np.float64, shapes, elements=st.floats()).map(lambda x: x.tolist()),
    )


OPTION_JUNK = st.one_of(st.booleans(), st.none(), st.integers(-1, 2), st.text(max_size=5), st.sampled_from(["nan", "raise", np.bool_(True), "ignore", 1.0]))


def expected_dtype(x):
    """The dtype an accepted input computes in, or None if it is refused."""
    if isinstance(x, np.ma.MaskedArray):
        return None
    try:
        a = np.asarray(x)
    except Exception:
        return None
    if a.dtype.kind == "f" and a.dtype.itemsize in (4, 8):
        return np.dtype(f"f{a.dtype.itemsize}")
    if a.dtype.kind in "biu":
        return np.dtype(np.float64)
    if a.dtype.kind == "f" and a.dtype.itemsize == 2:
        return np.dtype(np.float32)
    if a.dtype.kind == "O" and all(isinstance(v, (int, float, np.integer, np.floating)) for v in a.flat):
        return np.dtype(np.float64)
    return None


@examples(200)
@given(st.data())
def test_malformed_inputs_raise_only_documented_errors(data):
    s = data.draw(SEQUENCE, "sequence")
    name = data.draw(st.sampled_from(METHODS), "method")
    cores = core_in(name)
    args = []
    for k, core in enumerate(cores):
        if data.draw(st.booleans(), f"input {k} junk"):
            args.append(data.draw(junk(core), f"input {k}"))
        else:
            args.append(data.draw(numbers((data.draw(st.integers(0, 3)),) + core, specials=NONFINITE), f"input {k}"))
    options = {}
    for option in ("degrees", "singular", "check", "scalar_first"):
        if data.draw(st.integers(0, 3), option) == 0:
            options[option] = data.draw(OPTION_JUNK, f"{option}=")
    if name not in QUANTITIES or not QUANTITIES[name][2]:
        options.pop("singular", None)
    if name not in ("angles_from_base_to_body", "angles_from_body_to_base"):
        options.pop("check", None)
    if name not in ("quaternion", "angles_from_quaternion"):
        options.pop("scalar_first", None)
    result, error = outcome(getattr(s, name), *args, **options)
    if error is None:
        dtypes = [expected_dtype(a) for a in args]
        assert all(d is not None for d in dtypes), f"accepted a refused input: {[type(a).__name__ for a in args]}"
        batch = np.broadcast_shapes(*(np.shape(a)[: np.ndim(a) - len(c)] for a, c in zip(args, cores)))
        assert type(result) is np.ndarray
        assert result.shape == batch + core_out(name), (result.shape, batch)
        assert result.dtype == np.result_type(*dtypes), (result.dtype, dtypes)
    elif len(args) == 1 and not isinstance(error, TypeError) and expected_dtype(args[0]) is None:
        # One input of a refused dtype: "other dtypes raise TypeError" (a
        # ragged list is a ValueError of NumPy's, as np.asarray raises, and
        # an integer beyond float64's range one of the package's).
        assert not isinstance(args[0], np.ndarray) or "too large for a float" in str(error), (
            f"dtype {args[0].dtype} raised {error!r}, not TypeError"
        )


@examples(150)
@given(st.data())
def test_wrong_core_shapes_and_batches_that_do_not_broadcast_raise_value_errors(data):
    s = data.draw(SEQUENCE, "sequence")
    name = data.draw(st.sampled_from(METHODS), "method")
    cores = core_in(name)
    shapes = []
    for k, core in enumerate(cores):
        batch = data.draw(hnp.array_shapes(min_dims=0, max_dims=3, min_side=0, max_side=4), f"batch {k}")
        if data.draw(st.booleans(), f"wrong core {k}"):
            core = data.draw(
                st.one_of(
                    hnp.array_shapes(min_dims=0, max_dims=3, min_side=0, max_side=5),
                    st.just(core[:-1]),
                    st.just(core + (3,)),
                ).filter(lambda c, want=core: c != want and c[len(c) - len(want):] != want),
                f"core {k}",
            )
        shapes.append(batch + core)
    args = [np.full(shape, 0.5) for shape in shapes]  # regular angles, non-zero quaternions
    fits = all(len(sh) >= len(c) and sh[len(sh) - len(c):] == c for sh, c in zip(shapes, cores))
    try:
        batch = np.broadcast_shapes(*(sh[: len(sh) - len(c)] for sh, c in zip(shapes, cores))) if fits else None
    except ValueError:
        batch = None
    result, error = outcome(getattr(s, name), *args)
    if batch is None:
        assert isinstance(error, ValueError), f"shapes {shapes}: {error!r}"
        assert ("must have shape" in str(error)) or ("do not broadcast" in str(error)), str(error)
    else:
        assert error is None or (isinstance(error, ValueError) and "zero norm" in str(error)), repr(error)


def corrupt(data, rows, kind):
    """Rows of matrices that are not rotations: not finite, scaled, reflected, sheared."""
    bad = []
    if len(rows):
        for i in data.draw(st.lists(st.integers(0, len(rows) - 1), max_size=3, unique=True), "corrupted rows"):
            how = data.draw(st.sampled_from(("nan", "inf", "scaled row", "reflected", "sheared")), f"row {i}")
            m = rows[i]
            if how == "nan":
                m[data.draw(st.integers(0, 2)), data.draw(st.integers(0, 2))] = np.nan
            elif how == "inf":
                m[data.draw(st.integers(0, 2)), data.draw(st.integers(0, 2))] = -np.inf
            elif how == "scaled row":
                m[data.draw(st.integers(0, 2))] *= 1.5
            elif how == "reflected":
                m[data.draw(st.integers(0, 2))] *= -1.0
            else:
                m[0] += 0.5 * m[1]
            bad.append(i)
    return bad


@examples(100)
@given(st.data())
def test_check_raises_not_a_rotation_at_the_first_bad_row(data):
    s = data.draw(SEQUENCE, "sequence")
    name = data.draw(st.sampled_from(("angles_from_base_to_body", "angles_from_body_to_base")), "extraction")
    batch = data.draw(hnp.array_shapes(min_dims=0, max_dims=3, min_side=0, max_side=4), "batch shape")
    dtype = data.draw(st.sampled_from(FLOATS), "dtype")
    m = cast(rotations_of(s, name, data.draw(numbers(batch + (3,), specials=BOUNDARY, scale=3.5), "angles")), np.float64)
    bad = corrupt(data, m.reshape(-1, 3, 3), "matrix")
    m = cast(m, dtype)
    # float32 numbers read as float64 would not be rotations to float64's √ε.
    obj, _ = lay_out(m, data.draw(st.sampled_from(LAYOUTS if dtype == np.float64 else LAYOUTS[:8]), "layout"))
    f = getattr(s, name)
    result, error = outcome(f, obj, check=True)
    if bad:
        assert isinstance(error, NotARotation), repr(error)
        want = tuple(int(i) for i in np.unravel_index(min(bad), batch)) if batch else ()
        assert error.index == want, (error.index, want)
        assert f"index {want}" in str(error) and error.reason
    else:
        assert error is None, repr(error)
        assert_bits(result, f(m), "check=True against check=False")
    # Without the check nothing raises, whatever the matrices hold.
    result, error = outcome(f, obj)
    assert error is None and result.shape == batch + (3,), repr(error)


@examples(100)
@given(st.data())
def test_a_zero_quaternion_raises_with_its_index_and_nan_gives_nan(data):
    s = data.draw(SEQUENCE, "sequence")
    batch = data.draw(hnp.array_shapes(min_dims=0, max_dims=3, min_side=0, max_side=4), "batch shape")
    dtype = data.draw(st.sampled_from(FLOATS), "dtype")
    q = data.draw(numbers(batch + (4,), specials=(0.0, -0.0, math.nan, math.inf)), "quaternions")
    rows = q.reshape(-1, 4)
    zero = []
    if len(rows):
        for i in data.draw(st.lists(st.integers(0, len(rows) - 1), max_size=2), "zero rows"):
            rows[i] = data.draw(st.sampled_from((0.0, -0.0)))
            zero.append(i)
    q = cast(q, dtype)
    zero = np.all(q.reshape(-1, 4) == 0, axis=-1)
    scalar_first = data.draw(st.booleans(), "scalar_first")
    obj, _ = lay_out(q, data.draw(st.sampled_from(LAYOUTS), "layout"))
    result, error = outcome(s.angles_from_quaternion, obj, scalar_first=scalar_first)
    if zero.any():
        want = tuple(int(i) for i in np.unravel_index(int(np.argmax(zero)), batch)) if batch else ()
        assert isinstance(error, ValueError) and not isinstance(error, (Singularity, NotARotation)), repr(error)
        assert f"quaternion at index {want} has zero norm" in str(error), (str(error), want)
    else:
        assert error is None, repr(error)
        finite = np.isfinite(q).all(axis=-1)
        assert np.isfinite(result[finite]).all(), "a finite non-zero quaternion gave a non-finite angle"
        nan = np.isnan(q).any(axis=-1) & ~np.isinf(q).any(axis=-1)
        assert np.isnan(result[nan]).any(axis=-1).all(), "NaN in, no NaN out"


@examples(150)
@given(st.data())
def test_non_finite_and_extreme_values_raise_nothing_but_singularity(data):
    """NaN, ±inf, huge and subnormal numbers: a result (NaN inputs give NaN),
    or Singularity where ``is_singular`` says so, and nothing else."""
    s = data.draw(SEQUENCE, "sequence")
    name = data.draw(st.sampled_from(sorted(QUANTITIES)), "quantity")
    inputs, dims, fallible = QUANTITIES[name]
    shapes = data.draw(batch_shapes(len(inputs)), "batch shapes")
    dtype = data.draw(st.sampled_from(FLOATS), "dtype")
    xs = [cast(data.draw(numbers(sh + (3,), specials=NONFINITE + SPECIAL), f"input {k}"), dtype) for k, sh in enumerate(shapes.input_shapes)]
    result, error = outcome(getattr(s, name), *xs)
    singular = s.is_singular(np.broadcast_to(xs[0], shapes.result_shape + (3,)))
    if fallible and singular.any():
        assert isinstance(error, Singularity) and error.index == first_index(singular), repr(error)
    else:
        assert error is None, repr(error)
        assert result.shape == shapes.result_shape + dims and result.dtype == dtype


# ---------------------------------------------------------------------------
# Quaternions of any non-zero norm.


@examples(100)
@given(st.data())
def test_angles_from_quaternion_read_any_positive_scale_alike(data):
    """The angles of a body-to-base quaternion of any norm in the documented
    range (about 1e-150 to 1e150 in float64, 1e-19 to 1e19 in float32, where
    the squared norm neither over- nor underflows): a power-of-two scale is
    exact, so the angles are those of the unit quaternion, in every batch and
    one at a time."""
    s = data.draw(SEQUENCE, "sequence")
    dtype = np.dtype(data.draw(st.sampled_from(FLOATS), "dtype"))
    n = data.draw(st.integers(1, 12), "rows")
    angles = data.draw(numbers((n, 3), specials=BOUNDARY, scale=3.0), "angles")
    q = cast(s.quaternion(angles), dtype)
    # 2**490 is 3e147 and 2**60 is 1e18: inside the documented range.
    span = {np.dtype(np.float64): 490, np.dtype(np.float32): 60}[dtype]
    exponents = np.array(data.draw(st.lists(st.integers(-span, span), min_size=n, max_size=n), "scales, powers of two"))
    with np.errstate(all="ignore"):
        scaled = cast(q * np.ldexp(np.ones((n, 1), dtype), exponents[:, None]), dtype)
    assert np.isfinite(scaled).all()
    unit = s.angles_from_quaternion(q)
    tolerance = 64 * PI * np.finfo(dtype).eps
    got = run(s.angles_from_quaternion, scaled)
    worst = on_circle(got, unit).max()
    assert worst <= tolerance, f"a batch of scaled quaternions: {worst} rad from the unit ones' angles"
    for i in range(n):
        one = run(s.angles_from_quaternion, np.ascontiguousarray(scaled[i]))
        worst = on_circle(one, unit[i]).max()
        assert worst <= tolerance, f"2**{exponents[i]} q: {worst} rad from the unit quaternion's angles"


@examples(100)
@given(st.data())
def test_object_arrays_of_any_real_number_raise_only_documented_errors(data):
    """Python ints beyond float64's range, fractions and decimals in object
    arrays or lists: converted, or refused with TypeError/ValueError."""
    s = data.draw(SEQUENCE, "sequence")
    name = data.draw(st.sampled_from(METHODS), "method")
    element = st.one_of(
        st.floats(-10, 10), st.integers(10**308, 10**400), st.integers(-(10**400), -(10**308)), st.fractions(), st.decimals(places=2)
    )
    args = []
    for k, core in enumerate(core_in(name)):
        x = data.draw(hnp.arrays(object, (data.draw(st.integers(1, 3)),) + core, elements=element), f"input {k}")
        args.append(x.tolist() if data.draw(st.booleans(), f"input {k} as a list") else x)
    outcome(getattr(s, name), *args)


# ---------------------------------------------------------------------------
# The engine's plain-Python formulas.


def generated_module():
    """The engine's formulas as a plain Python module (``kinematics-gen
    --format python``, as ``.ci/run`` prints it), or None."""
    path = os.environ.get("KINEMATICS_GENERATED_PY")
    if path is None or not os.path.exists(path):
        return None
    spec = importlib.util.spec_from_file_location("kinematics_generated_properties", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


GENERATED = generated_module()
needs_generated = pytest.mark.skipif(
    GENERATED is None and not os.environ.get("KINEMATICS_REQUIRE_TOOLS"),
    reason="no KINEMATICS_GENERATED_PY, so the comparison with the engine's Python module was not run",
)
MISSING = "KINEMATICS_GENERATED_PY must name the engine's Python module (kinematics-gen --format python)"


def prefix(s):
    return f"{s.FRAME}_{''.join(map(str, s.AXES))}"


@needs_generated
@examples(150)
@given(st.data())
def test_quantities_match_the_engines_python_module(data):
    assert GENERATED is not None, MISSING
    s = data.draw(SEQUENCE, "sequence")
    name = data.draw(st.sampled_from(sorted(QUANTITIES)), "quantity")
    inputs, dims, fallible = QUANTITIES[name]
    shapes = data.draw(batch_shapes(len(inputs)).filter(lambda b: math.prod(b.result_shape) <= 64), "batch shapes")
    batch = shapes.result_shape
    dtype = np.dtype(data.draw(st.sampled_from(FLOATS), "dtype"))
    angles = data.draw(numbers(shapes.input_shapes[0] + (3,), specials=(), scale=PI), "angles")
    rows = angles.reshape(-1, 3)
    if s.SINGULAR_FACTOR == "sin θ2":  # the singular factor at least 0.2 (test_kinematics.py's range)
        rows[:, 1] = 0.2 + (rows[:, 1] % (PI - 0.4))
    else:
        rows[:, 1] = -PI / 2 + 0.2 + (rows[:, 1] % (PI - 0.4))
    others = [data.draw(numbers(sh + (3,), specials=(), scale=2.0), f"input {k}") for k, sh in enumerate(shapes.input_shapes[1:], 1)]
    xs = [cast(x, dtype) for x in [angles] + others]
    options = {"scalar_first": True} if name == "quaternion" else {}
    ours = run(getattr(s, name), *xs, **options)
    reference = getattr(GENERATED, f"{prefix(s)}_{name}")
    full = [np.broadcast_to(x.astype(np.float64), batch + (3,)) for x in xs]
    theirs = np.empty(batch + dims)
    for idx in np.ndindex(*batch):
        theirs[idx] = np.reshape(reference(*(list(map(float, x[idx])) for x in full)), dims)
    scale = 1.0 + np.abs(theirs)
    tolerance = 1e-12 if dtype == np.float64 else 2e-5
    error = np.max(np.abs(ours - theirs) / scale, initial=0.0)
    assert error <= tolerance, f"{s} {name}: {error}"


@needs_generated
@examples(100)
@given(st.data())
def test_singularity_agrees_with_the_engines_python_module(data):
    assert GENERATED is not None, MISSING
    s = data.draw(SEQUENCE, "sequence")
    name = data.draw(st.sampled_from(sorted(n for n, q in QUANTITIES.items() if q[2])), "rate map")
    inputs = QUANTITIES[name][0]
    n = data.draw(st.integers(1, 6), "rows")
    a = lock_rows(data, s, data.draw(numbers((n, 3), specials=BOUNDARY, scale=PI), "angles"))
    others = [data.draw(numbers((n, 3), specials=(), scale=2.0), f"input {k}") for k in range(1, len(inputs))]
    reference = getattr(GENERATED, f"{prefix(s)}_{name}")
    theirs = []
    for i in range(n):
        try:
            reference(*(list(map(float, x[i])) for x in [a] + others))
        except GENERATED.Singularity:
            theirs.append(True)
        else:
            theirs.append(False)
    assert list(s.is_singular(a)) == theirs
    result, error = outcome(getattr(s, name), a, *others)
    if any(theirs):
        assert isinstance(error, Singularity) and error.index == (theirs.index(True),), repr(error)
    else:
        assert error is None, repr(error)


# ---------------------------------------------------------------------------
# The rest of the Sequence API.


@examples(100)
@given(st.data())
def test_near_extractions_broadcast_previous_and_match_one_rotation_at_a_time(data):
    s = data.draw(SEQUENCE, "sequence")
    route = data.draw(st.sampled_from(sorted(EXTRACTIONS)), "route")
    batch = data.draw(hnp.array_shapes(min_dims=0, max_dims=3, min_side=0, max_side=4), "batch shape")
    angles = lock_rows(data, s, data.draw(numbers(batch + (3,), specials=BOUNDARY, scale=3.5), "angles"))
    dtype = data.draw(st.sampled_from(FLOATS), "dtype")
    rotations = cast(rotations_of(s, route, angles), dtype)
    previous_shape = data.draw(
        hnp.broadcastable_shapes(batch + (3,), min_dims=0, max_dims=len(batch) + 1, min_side=0).filter(
            lambda p: np.broadcast_shapes(p, batch + (3,)) == batch + (3,)
        ),
        "previous shape",
    )
    # Moderate previous angles: the result is within π of them, and at
    # 1e15 rad a float64 angle no longer rebuilds its rotation.
    previous = cast(data.draw(numbers(previous_shape, specials=BOUNDARY, scale=7.0), "previous"), data.draw(st.sampled_from(FLOATS), "previous dtype"))
    degrees = data.draw(st.booleans(), "degrees")
    near = getattr(s, f"{route}_near")
    r_obj, _ = lay_out(rotations, data.draw(st.sampled_from(LAYOUTS), "rotations layout"))
    p_obj, _ = lay_out(previous, data.draw(st.sampled_from(LAYOUTS), "previous layout"))
    got = run(near, r_obj, p_obj, degrees=degrees)
    assert got.shape == batch + (3,) and got.dtype == np.float64
    full_r = rotations.astype(np.float64)
    full_p = np.ascontiguousarray(np.broadcast_to(previous.astype(np.float64), batch + (3,)))
    assert_bits(got, run(near, full_r, full_p, degrees=degrees), "against contiguous float64")
    one = np.empty(batch + (3,))
    for idx in np.ndindex(*batch):
        one[idx] = run(near, np.ascontiguousarray(full_r[idx]), np.ascontiguousarray(full_p[idx]), degrees=degrees)
    assert_bits(got, one, "against one rotation at a time")
    radians = np.deg2rad(got) if degrees else got
    rebuilt = s.body_to_base(radians) if route == "angles_from_quaternion" else rotations_of(s, route, radians)
    target = s.body_to_base(angles) if route == "angles_from_quaternion" else full_r
    tolerance = 1e-9 if dtype == np.float64 else 1e-5
    assert np.all(np.abs(rebuilt - target) <= tolerance), np.abs(rebuilt - target).max(initial=0)
    # Nearest: no farther from previous than the plain extraction (one of the triples).
    p = np.deg2rad(full_p) if degrees else full_p
    plain = getattr(s, route)(full_r)
    finite = np.isfinite(p).all(axis=-1)
    d_near = np.linalg.norm(radians - p, axis=-1)[finite]
    d_plain = np.linalg.norm(plain - p, axis=-1)[finite]
    assert np.all(d_near <= d_plain + 1e-6 * (1 + d_plain)), "farther than the plain extraction"


@examples(100)
@given(st.data())
def test_series_extractions_continue_row_by_row(data):
    s = data.draw(SEQUENCE, "sequence")
    route = data.draw(st.sampled_from(sorted(EXTRACTIONS)), "route")
    n = data.draw(st.integers(0, 24), "rows")
    angles = lock_rows(data, s, data.draw(numbers((n, 3), specials=BOUNDARY, scale=3.5), "angles"))
    rotations = cast(rotations_of(s, route, angles), data.draw(st.sampled_from(FLOATS), "dtype"))
    start = data.draw(st.one_of(st.none(), numbers((3,), specials=BOUNDARY, scale=7.0)), "start")
    degrees = data.draw(st.booleans(), "degrees")
    series = getattr(s, f"{route}_series")
    near = getattr(s, f"{route}_near")
    r_obj, _ = lay_out(rotations, data.draw(st.sampled_from(LAYOUTS), "layout"))
    got = run(series, r_obj, None if start is None else lay_out(start, data.draw(st.sampled_from(LAYOUTS)))[0], degrees=degrees)
    assert got.shape == (n, 3) and got.dtype == np.float64
    # Row after row in radians (degrees convert start and the result only).
    r = rotations.astype(np.float64)
    want = np.empty((n, 3))
    before = None if start is None else (np.deg2rad(start) if degrees else start)
    for i in range(n):
        if before is None:
            want[i] = getattr(s, route)(np.ascontiguousarray(r[i]))
        else:
            want[i] = near(np.ascontiguousarray(r[i]), before)
        before = want[i]
    assert_bits(got, np.rad2deg(want) if degrees else want, "against near() row after row")
    result, error = outcome(series, np.stack([rotations, rotations]) if n else rotations[None])
    assert isinstance(error, ValueError) and "first axis" in str(error), repr(error)


@examples(100)
@given(st.data())
def test_is_singular_singular_factor_transform_convert_and_mirror(data):
    s = data.draw(SEQUENCE, "sequence")
    batch = data.draw(hnp.array_shapes(min_dims=0, max_dims=4, min_side=0, max_side=4), "batch shape")
    dtype = data.draw(st.sampled_from(FLOATS), "dtype")
    given = cast(lock_rows(data, s, data.draw(numbers(batch + (3,), specials=SPECIAL + NONFINITE), "angles")), dtype)
    obj, computed_in = lay_out(given, data.draw(st.sampled_from(LAYOUTS), "layout"))
    a = cast(given, computed_in)
    degrees = data.draw(st.booleans(), "degrees")
    singular = run(s.is_singular, obj, degrees=degrees)
    assert singular.shape == batch and singular.dtype == bool
    one = np.array([bool(s.is_singular(np.ascontiguousarray(a[i]), degrees=degrees)) for i in np.ndindex(*batch)], bool)
    assert_bits(singular, one.reshape(batch), "is_singular one row at a time")
    # (unbatched, NumPy's scalar, as np.cos gives)
    with np.errstate(invalid="ignore"):  # np.cos(inf) in the package
        factor = np.asarray(run(s.singular_factor, obj, degrees=degrees))
    assert factor.shape == batch and factor.dtype == a.dtype
    with np.errstate(all="ignore"):
        theta2 = np.deg2rad(a[..., 1]) if degrees else a[..., 1]
        assert_bits(factor, (np.sin if s.SINGULAR_FACTOR == "sin θ2" else np.cos)(theta2), "singular_factor")
    # The rate maps raise exactly where is_singular says.
    result, error = outcome(s.rates_from_omega_body, obj, np.zeros(3, a.dtype), degrees=degrees)
    if singular.any():
        assert isinstance(error, Singularity) and error.index == first_index(singular), repr(error)
    else:
        assert error is None, repr(error)
    # transform: the rotation block and the origin, broadcast.
    origin_shape = data.draw(hnp.broadcastable_shapes(batch, min_dims=0, max_dims=2, min_side=0).map(lambda b: b + (3,)), "origin shape")
    origin = data.draw(numbers(origin_shape), "origin")
    t = run(s.transform, obj, origin, degrees=degrees)
    full = np.broadcast_shapes(batch, origin_shape[:-1])
    assert t.shape == full + (4, 4)
    assert_bits(t[..., :3, :3], np.broadcast_to(s.body_to_base(a, degrees=degrees), full + (3, 3)).astype(t.dtype), "transform's rotation")
    assert_bits(t[..., :3, 3], np.broadcast_to(origin, full + (3,)).astype(t.dtype), "transform's origin")
    assert_bits(t[..., 3, :], np.broadcast_to(np.array([0, 0, 0, 1], t.dtype), full + (4,)), "transform's last row")
    # convert and mirror give the same rotation (finite angles of moderate size).
    moderate = cast(np.clip(np.nan_to_num(a.astype(np.float64)), -7, 7), np.float64)
    to = data.draw(SEQUENCE, "to")
    b = run(s.convert, moderate, to)
    assert b.shape == batch + (3,)
    assert np.all(np.abs(to.body_to_base(b) - s.body_to_base(moderate)) <= 1e-12)
    m = s.mirror()
    assert np.all(np.abs(m.body_to_base(moderate[..., ::-1]) - s.body_to_base(moderate)) <= 1e-14)


# ---------------------------------------------------------------------------
# Specs, options and the propagators: only documented errors.

SPEC_TOKENS = st.sampled_from(
    ["1", "2", "3", "4", "0", "x", "y", "z", "X", "Y", "Z", "-", "–", " ", ",", "body", "space", "intrinsic", "extrinsic", "r", "s", "é", "\x00", "bod"]
)
CHAIN_TOKENS = st.sampled_from(
    [
        "Rx(", "Ry(", "Rz(", "Tx(", "Ty(", "Tz(", "DH(", "MDH(", "q1", "q2", "q3", "q0", "q99", "q18446744073709551616",
        ")", "(", ",", "+", "-", "*", "/", "1", "0.5", "1e308", "1e999", "nan", "inf", "°", "deg", "l1", "l2",
        "theta=", "d=", "a=", "alpha=", " ", "=", "π", "\x00", "é",
    ]
)


@examples(300)
@given(
    st.one_of(st.text(max_size=12), st.lists(SPEC_TOKENS, max_size=8).map("".join)),
    st.sampled_from(("Sequence", "from_scipy", "from_transforms3d")),
)
def test_sequence_specs_raise_only_value_errors(text, how):
    make = {"Sequence": Sequence, "from_scipy": Sequence.from_scipy, "from_transforms3d": Sequence.from_transforms3d}[how]
    result, error = outcome(make, text)
    if error is None:
        assert result in SEQUENCES
    else:
        assert isinstance(error, ValueError), repr(error)


@examples(300)
@given(
    st.one_of(st.text(max_size=16), st.lists(CHAIN_TOKENS, max_size=14).map("".join)),
    st.dictionaries(st.sampled_from(["l1", "l2", "x", "q1", ""]), st.floats() | st.integers(-5, 5), max_size=3),
)
def test_chain_specs_raise_only_value_errors(text, dimensions):
    chain, error = outcome(Chain, text, dimensions)
    if error is None:
        assert chain.dof >= 1 and len(chain.joints) == chain.dof
        assert run(chain.tool_to_base, np.zeros(chain.dof)).shape == (4, 4)
        assert run(chain.jacobian_base, np.zeros((2, chain.dof))).shape == (2, 6, chain.dof)
    else:
        assert isinstance(error, ValueError), repr(error)


DH_VALUE = st.one_of(st.floats(), st.integers(-3, 3), st.integers(10**308, 10**310), st.none(), st.text(max_size=2))


@examples(200)
@given(
    st.lists(
        st.dictionaries(st.sampled_from(["theta", "d", "a", "alpha", "offset", "joint", "lenght"]), DH_VALUE | st.sampled_from(["R", "P"]), max_size=5),
        min_size=0,
        max_size=4,
    ),
    st.booleans(),
    st.one_of(st.none(), st.just(np.eye(4)), hnp.arrays(np.float64, st.sampled_from([(4, 4), (3, 3), (4,)]))),
)
def test_dh_rows_raise_only_documented_errors(rows, modified, base):
    outcome(Chain.from_dh, rows, modified=modified, base=base)


@examples(100)
@given(
    st.fixed_dictionaries(
        {},
        optional={
            "absolute": st.floats() | st.integers(-1, 1),
            "relative": st.floats() | st.integers(-1, 1),
            "min_step": st.floats(),
            "initial_step": st.floats(1e-3, 1.0) | st.sampled_from([0.0, math.nan, math.inf]),
            "max_steps": st.integers(-(2**65), 2**65),
            "along": st.sampled_from(["body", "base", "inertial", 3]),
        },
    ),
    st.lists(st.floats(0, 1, allow_nan=False) | st.sampled_from([math.nan, -1.0]), min_size=0, max_size=4),
    st.sampled_from(("angles", "quaternion")),
)
def test_adaptive_propagation_raises_only_documented_errors(tolerance, times, which):
    """With at most 2000 steps, so that every example is quick."""
    if "max_steps" not in tolerance or tolerance["max_steps"] > 2000:
        tolerance["max_steps"] = min(tolerance.get("max_steps", 2000), 2000)
    w = lambda _t: [0.1, -0.2, 0.3]  # noqa: E731
    if which == "angles":
        outcome(Sequence("3-2-1 body").angles_adaptive, [0.1, 0.2, 0.3], w, times, **tolerance)
    else:
        outcome(kinematics.quaternion_adaptive, [0.0, 0.0, 0.0, 1.0], w, times, **tolerance)


# ---------------------------------------------------------------------------
# Chains.

PUMA = [
    dict(alpha=PI / 2),
    dict(a=0.4318),
    dict(d=0.15005, a=0.0203, alpha=-PI / 2),
    dict(d=0.4318, alpha=PI / 2),
    dict(alpha=-PI / 2),
    dict(),
]
CHAINS = (
    Chain("Rz(q1) Tx(l1) Rz(q2) Tx(l2)", {"l1": 1.0, "l2": 0.5}),
    Chain("Rz(q1 + 0.3) Tx(l1) Ry(-q2) Tz(q3) Rx(q4) Tx(0.2) Rz(30°)", {"l1": 0.7}),
    Chain.from_dh(PUMA),
    Chain("Ry(q1) Tx(1) Rx(q2)"),
)
CHAIN_METHODS = {
    "tool_to_base": 1,
    "base_to_tool": 1,
    "link_to_base": 1,
    "jacobian_base": 1,
    "jacobian_tool": 1,
    "singular_factors": 1,
    "is_singular": 1,
    "jacobian_base_dot": 2,
    "tool_velocity": 2,
    "tool_acceleration": 3,
}


def chain_core_out(c, name):
    n = c.dof
    return {
        "tool_to_base": (4, 4),
        "base_to_tool": (4, 4),
        "link_to_base": (n, 4, 4),
        "jacobian_base": (6, n),
        "jacobian_tool": (6, n),
        "jacobian_base_dot": (6, n),
        "singular_factors": (len(c.SINGULAR_FACTORS),),
        "is_singular": (),
        "tool_velocity": (6,),
        "tool_acceleration": (6,),
    }[name]


@examples(150)
@given(st.data())
def test_chain_quantities_over_shapes_dtypes_layouts_and_broadcasting(data):
    c = data.draw(st.sampled_from(CHAINS), "chain")
    name = data.draw(st.sampled_from(sorted(CHAIN_METHODS)), "quantity")
    count = CHAIN_METHODS[name]
    shapes = data.draw(batch_shapes(count), "batch shapes")
    batch = shapes.result_shape
    given_, full = [], []
    for k, shape in enumerate(shapes.input_shapes):
        kind = data.draw(st.sampled_from(("float64", "float32", "int16")), f"input {k} dtype")
        x = data.draw(numbers(shape + (c.dof,), specials=(0.0, PI / 2, -PI / 2, PI, 1e6)), f"input {k}")
        x = cast(np.round(x) if kind == "int16" else x, kind)
        if kind == "int16":
            x = cast(np.clip(x, -100, 100), np.int16)
        obj, _ = lay_out(x, data.draw(st.sampled_from(LAYOUTS), f"input {k} layout")) if kind != "int16" else (x, None)
        given_.append(obj)
        full.append(np.ascontiguousarray(np.broadcast_to(x.astype(np.float64), batch + (c.dof,))))
    f = getattr(c, name)
    got = run(f, *given_)
    core = chain_core_out(c, name)
    want_dtype = bool if name == "is_singular" else np.float64
    assert type(got) is np.ndarray and got.shape == batch + core and got.dtype == want_dtype, (got.shape, got.dtype)
    assert_bits(got, run(f, *full), "against contiguous float64")
    one = np.empty(batch + core, want_dtype)
    for idx in np.ndindex(*batch):
        one[idx] = run(f, *(np.ascontiguousarray(x[idx]) for x in full))
    assert_bits(got, one, "against one configuration at a time")


@examples(100)
@given(st.data())
def test_chain_tool_angles_and_the_analytic_jacobians_singularity(data):
    c = data.draw(st.sampled_from(CHAINS), "chain")
    s = data.draw(SEQUENCE, "sequence")
    batch = data.draw(hnp.array_shapes(min_dims=0, max_dims=3, min_side=0, max_side=4), "batch shape")
    q = data.draw(numbers(batch + (c.dof,), specials=(0.0, PI / 2, -PI / 2, PI)), "q")
    obj, _ = lay_out(q, data.draw(st.sampled_from(LAYOUTS), "layout"))
    angles = run(c.tool_angles, obj, s)
    assert_bits(angles, c.tool_angles(q, s), "tool_angles against contiguous")
    np.testing.assert_allclose(s.body_to_base(angles), c.tool_to_base(q)[..., :3, :3], atol=1e-12)
    nan = run(c.analytic_jacobian, obj, s, singular="nan")
    assert nan.shape == batch + (6, c.dof)
    assert_bits(nan, c.analytic_jacobian(q, s, singular="nan"), "analytic_jacobian against contiguous")
    singular = s.is_singular(angles)
    assert np.isnan(nan[singular][:, 3:]).all()
    assert_bits(nan[..., :3, :], c.jacobian_base(q)[..., :3, :], "analytic_jacobian's translation rows")
    result, error = outcome(c.analytic_jacobian, obj, s)
    if singular.any():
        assert isinstance(error, Singularity) and error.index == first_index(singular), (repr(error), first_index(singular))
    else:
        assert error is None, repr(error)


@examples(150)
@given(st.data())
def test_chain_malformed_inputs_raise_only_documented_errors(data):
    c = data.draw(st.sampled_from(CHAINS), "chain")
    name = data.draw(st.sampled_from(sorted(CHAIN_METHODS) + ["tool_angles", "analytic_jacobian"]), "method")
    count = CHAIN_METHODS.get(name, 1)
    args = []
    for k in range(count):
        if data.draw(st.booleans(), f"input {k} junk"):
            args.append(data.draw(junk((c.dof,)), f"input {k}"))
        else:
            args.append(data.draw(numbers((data.draw(st.integers(0, 3)), c.dof), specials=NONFINITE), f"input {k}"))
    if name in ("tool_angles", "analytic_jacobian"):
        args.append(data.draw(st.one_of(SEQUENCE, st.text(max_size=4), st.none(), st.integers()), "sequence"))
    result, error = outcome(getattr(c, name), *args)
    if error is None:
        q = args[:count]
        assert all(expected_dtype(a) is not None for a in q), "accepted a refused input"
        batch = np.broadcast_shapes(*(np.shape(a)[:-1] for a in q))
        assert isinstance(result, np.ndarray) and result.shape[: len(batch)] == batch


# ---------------------------------------------------------------------------
# Threaded batches.


@contextlib.contextmanager
def environment(**values):
    saved = {k: os.environ.get(k) for k in values}
    os.environ.update({k: str(v) for k, v in values.items()})
    try:
        yield
    finally:
        for k, v in saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


@examples(20)
@given(st.data())
def test_threaded_batches_give_one_threads_bits_and_the_first_singular_row(data):
    s = data.draw(SEQUENCE, "sequence")
    name = data.draw(st.sampled_from(METHODS), "method")
    rows = data.draw(st.sampled_from((1023, 1024, 4099, kinematics._kinematics.PARALLEL_ROWS, 20_011)), "rows")
    dtype = data.draw(st.sampled_from(FLOATS), "dtype")
    xs = draw_inputs(data, s, name, [(rows,)] * len(core_in(name)), dtype)
    fallible = name in QUANTITIES and QUANTITIES[name][2]
    if fallible:
        xs[0][:, 1] = np.clip(xs[0][:, 1], -1.2, 1.2) if s.SINGULAR_FACTOR == "cos θ2" else 0.3 + np.abs(xs[0][:, 1]) % 2.5
        for i in data.draw(st.lists(st.integers(0, rows - 1), max_size=3), "singular rows"):
            xs[0][i, 1] = lock_value(s)
    f = getattr(s, name)
    split = data.draw(st.sampled_from(({}, {"KINEMATICS_PARALLEL_ROWS": 1024, "KINEMATICS_THREADS": 3})), "split")
    with environment(KINEMATICS_THREADS=1):
        single, single_error = outcome(f, *xs)
        single_nan = run(f, *xs, singular="nan") if fallible else None
    with environment(**split):
        threaded, threaded_error = outcome(f, *xs)
        threaded_nan = run(f, *xs, singular="nan") if fallible else None
    if fallible:
        singular = s.is_singular(xs[0])
        if singular.any():
            for e in (single_error, threaded_error):
                assert isinstance(e, Singularity) and e.index == first_index(singular), repr(e)
        assert_bits(threaded_nan, single_nan, "threaded against one thread, singular='nan'")
    else:
        assert single_error is None and threaded_error is None, (single_error, threaded_error)
    if name in EXTRACTIONS:
        eps = np.finfo(dtype).eps
        assert on_circle(threaded, single).max() <= 4 * PI * eps
    elif threaded is not None:
        assert_bits(threaded, single, "threaded against one thread")


@examples(10)
@given(st.data())
def test_threaded_chain_batches_give_the_single_configurations_bits(data):
    c = data.draw(st.sampled_from(CHAINS), "chain")
    name = data.draw(st.sampled_from(sorted(set(CHAIN_METHODS) - {"is_singular", "base_to_tool"})), "quantity")
    rows = kinematics._kinematics.PARALLEL_ROWS + data.draw(st.integers(0, 5), "rows past the threshold")
    xs = [data.draw(numbers((rows, c.dof), specials=()), f"input {k}") for k in range(CHAIN_METHODS[name])]
    f = getattr(c, name)
    got = run(f, *xs)
    picks = sorted(set(data.draw(st.lists(st.integers(0, rows - 1), min_size=1, max_size=20), "rows checked")) | {0, rows // 2, rows - 1})
    for i in picks:
        assert_bits(got[i], run(f, *(np.ascontiguousarray(x[i]) for x in xs)), f"row {i}")
