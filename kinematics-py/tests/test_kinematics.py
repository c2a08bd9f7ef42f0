"""The Python package against independent results, for all 24 sequences:

* the pure-Python module that ``kinematics-gen --format python`` prints from
  the same engine (another code path: no SIMD, no NumPy, no binding);
* SciPy's ``Rotation`` for matrices, extraction and quaternions, to 1e-12;
* finite differences for the ω maps, and round trips for the inverse maps;
* shapes, broadcasting, dtypes, ``out=``, degrees, and every error case.
"""

import importlib.util
import os
import pathlib
import shutil
import subprocess
import sys

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import kinematics
from kinematics import SEQUENCES, Sequence, Singularity

REPO = pathlib.Path(__file__).resolve().parents[2]
RNG = np.random.default_rng(20261215)


def scipy_name(s):
    letters = "".join("xyz"[a - 1] for a in s.AXES)
    return letters.upper() if s.FRAME == "body" else letters


def regular_angles(s, n):
    """Random angles with the singular factor at least 0.2."""
    a = RNG.uniform(-np.pi, np.pi, (n, 3))
    if s.AXES[0] == s.AXES[2]:
        a[:, 1] = RNG.uniform(0.2, np.pi - 0.2, n)
    else:
        a[:, 1] = RNG.uniform(-np.pi / 2 + 0.2, np.pi / 2 - 0.2, n)
    return a


@pytest.fixture(scope="module")
def generated():
    """The engine's formulas as a plain Python module, printed by the CLI."""
    path = os.environ.get("KINEMATICS_GENERATED_PY")
    if path is None:
        if shutil.which("cargo") is None:
            if os.environ.get("KINEMATICS_REQUIRE_TOOLS"):
                pytest.fail("cargo is needed to print the engine's Python module")
            pytest.skip("no cargo, so the comparison with the engine's Python module was not run")
        command = ["cargo", "run", "-q", "-p", "kinematics-gen", "--", "--all", "--format", "python"]
        out = "".join(
            subprocess.run(command + extra, cwd=REPO, check=True, capture_output=True, text=True).stdout
            for extra in ([], ["--quantity", "supplementary"])
        )
        path = REPO / "target" / "kinematics_generated.py"
        path.write_text(out)
    spec = importlib.util.spec_from_file_location("kinematics_generated", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def prefix(s):
    return f"{s.FRAME}_{''.join(map(str, s.AXES))}"


@pytest.mark.parametrize("s", SEQUENCES, ids=str)
def test_every_kernel_matches_the_engines_python(s, generated):
    n = 40
    a = regular_angles(s, n)
    d, dd, w = (RNG.uniform(-2, 2, (n, 3)) for _ in range(3))
    arrays = {"angles": a, "rates": d, "accels": dd, "omega": w, "omega_dot": w}
    compared = 0
    for name, inputs, _, _, _ in kinematics._kinematics.QUANTITIES:
        args = tuple(arrays[i] for i in inputs)
        extra = {"scalar_first": True} if name == "quaternion" else {}
        ours = getattr(s, name)(*args, **extra)
        reference = getattr(generated, f"{prefix(s)}_{name}")
        theirs = np.array([reference(*(list(x[i]) for x in args)) for i in range(n)])
        np.testing.assert_allclose(ours, theirs.reshape(ours.shape), rtol=1e-13, atol=1e-13, err_msg=f"{s} {name}")
        compared += 1
    assert compared == 15


def test_the_package_reads_the_descriptor():
    """Every quantity of the Rust descriptor table is a method with the
    table's parameters, in the kernel tables, and in the stubs."""
    import ast
    import inspect

    table = kinematics._kinematics.QUANTITIES
    assert len({name for name, *_ in table}) == len(table) == 15
    stubs = ast.parse((pathlib.Path(kinematics.__file__).parent / "__init__.pyi").read_text())
    (cls,) = [c for c in stubs.body if isinstance(c, ast.ClassDef) and c.name == "Sequence"]
    stubbed = {f.name: f for f in cls.body if isinstance(f, ast.FunctionDef)}
    for name, inputs, dims, fallible, meaning in table:
        method = getattr(Sequence, name)
        params = list(inspect.signature(method).parameters)
        assert params[: len(inputs) + 1] == ["self", *inputs], name
        assert ("singular" in params) == fallible, name
        assert kinematics._SHAPES[name] == (((3,),) * len(inputs), tuple(dims)), name
        assert kinematics._NAMES[name] == tuple(inputs), name
        assert meaning in method.__doc__, name
        stub = stubbed[name]
        assert [a.arg for a in stub.args.args] == ["self", *inputs], name
        assert ("singular" in [a.arg for a in stub.args.kwonlyargs]) == fallible, name
    out = Sequence("3-2-1 body").body_to_base_partials(np.zeros(3))
    assert out.shape == (3, 3, 3)


@pytest.mark.parametrize("s", SEQUENCES[::5], ids=str)
def test_the_matrix_rate_and_jacobians_match_finite_differences(s):
    a = regular_angles(s, 6)
    d = RNG.uniform(-1, 1, (6, 3))
    h = 1e-6
    numeric = (s.body_to_base(a + h * d) - s.body_to_base(a - h * d)) / (2 * h)
    np.testing.assert_allclose(s.body_to_base_dot(a, d), numeric, atol=1e-8)
    partials = s.body_to_base_partials(a)
    for k in range(3):
        e = np.zeros(3)
        e[k] = h
        numeric = (s.body_to_base(a + e) - s.body_to_base(a - e)) / (2 * h)
        np.testing.assert_allclose(partials[:, k], numeric, atol=1e-8)
    np.testing.assert_allclose(np.einsum("nkij,nk->nij", partials, d), s.body_to_base_dot(a, d), atol=1e-14)


@pytest.mark.parametrize("s", SEQUENCES, ids=str)
def test_matrices_extraction_and_quaternions_agree_with_scipy(s):
    a = regular_angles(s, 500)
    r = Rotation.from_euler(scipy_name(s), a)
    np.testing.assert_allclose(s.body_to_base(a), r.as_matrix(), atol=1e-12)
    np.testing.assert_allclose(s.base_to_body(a), np.swapaxes(r.as_matrix(), -1, -2), atol=1e-12)
    # Same rotation, same angles (where they are unique): compare modulo 2π.
    for ours in (s.angles_from_body_to_base(r.as_matrix()), s.angles_from_base_to_body(np.swapaxes(r.as_matrix(), -1, -2))):
        diff = np.angle(np.exp(1j * (ours - r.as_euler(scipy_name(s)))))
        assert np.abs(diff).max() < 1e-12, s
    q = s.quaternion(a)
    theirs = r.as_quat()
    sign = np.sign(np.sum(q * theirs, axis=-1, keepdims=True))
    np.testing.assert_allclose(q, sign * theirs, atol=1e-12)
    np.testing.assert_allclose(s.quaternion(a, scalar_first=True), np.roll(q, 1, axis=-1))
    back = s.angles_from_quaternion(r.as_quat())
    assert np.abs(np.angle(np.exp(1j * (back - a)))).max() < 1e-12
    back = s.angles_from_quaternion(np.roll(-r.as_quat(), 1, axis=-1), scalar_first=True)
    assert np.abs(np.angle(np.exp(1j * (back - a)))).max() < 1e-12


@pytest.mark.parametrize("s", SEQUENCES, ids=str)
def test_extraction_ranges_and_gimbal_lock(s):
    symmetric = s.AXES[0] == s.AXES[2]
    lock = 0.0 if symmetric else np.pi / 2
    a = np.array([[-np.pi, 0.2, 0.1], [0.3, lock, 0.4], [np.pi, -0.0, -np.pi], [0.0, 0.0, 0.0]])
    for got in (s.angles_from_body_to_base(s.body_to_base(a)), s.angles_from_quaternion(s.quaternion(a))):
        assert np.all(got[:, [0, 2]] > -np.pi) and np.all(got[:, [0, 2]] <= np.pi)
        if symmetric:
            assert np.all((got[:, 1] >= 0) & (got[:, 1] <= np.pi))
        else:
            assert np.all(np.abs(got[:, 1]) <= np.pi / 2)
        np.testing.assert_allclose(s.body_to_base(got), s.body_to_base(a), atol=1e-12)
    assert s.angles_from_body_to_base(s.body_to_base(a))[1, 2] == 0.0


def vee(m):
    return 0.5 * np.stack([m[..., 2, 1] - m[..., 1, 2], m[..., 0, 2] - m[..., 2, 0], m[..., 1, 0] - m[..., 0, 1]], -1)


@pytest.mark.parametrize("s", SEQUENCES, ids=str)
def test_omega_maps_match_finite_differences(s):
    a, d = regular_angles(s, 50), RNG.uniform(-1, 1, (50, 3))
    h = 1e-6
    r_dot = (s.body_to_base(a + h * d) - s.body_to_base(a - h * d)) / (2 * h)
    r = s.body_to_base(a)
    np.testing.assert_allclose(s.omega_body(a, d), vee(np.swapaxes(r, -1, -2) @ r_dot), atol=1e-8)
    np.testing.assert_allclose(s.omega_base(a, d), vee(r_dot @ np.swapaxes(r, -1, -2)), atol=1e-8)
    np.testing.assert_allclose(s.omega_map_body(a) @ d[..., None], s.omega_body(a, d)[..., None], atol=1e-14)
    np.testing.assert_allclose(s.omega_map_base(a) @ d[..., None], s.omega_base(a, d)[..., None], atol=1e-14)
    dd = RNG.uniform(-1, 1, (50, 3))
    w_dot = (s.omega_body(a + h * d, d + h * dd) - s.omega_body(a - h * d, d - h * dd)) / (2 * h)
    np.testing.assert_allclose(s.omega_dot_body(a, d, dd), w_dot, atol=1e-7)
    w_dot = (s.omega_base(a + h * d, d + h * dd) - s.omega_base(a - h * d, d - h * dd)) / (2 * h)
    np.testing.assert_allclose(s.omega_dot_base(a, d, dd), w_dot, atol=1e-7)


@pytest.mark.parametrize("s", SEQUENCES, ids=str)
def test_inverse_maps_invert(s):
    a, d, dd = regular_angles(s, 64), RNG.uniform(-1, 1, (64, 3)), RNG.uniform(-1, 1, (64, 3))
    np.testing.assert_allclose(s.rates_from_omega_body(a, s.omega_body(a, d)), d, atol=1e-12)
    np.testing.assert_allclose(s.rates_from_omega_base(a, s.omega_base(a, d)), d, atol=1e-12)
    np.testing.assert_allclose(s.accels_from_omega_dot_body(a, d, s.omega_dot_body(a, d, dd)), dd, atol=1e-11)
    np.testing.assert_allclose(s.accels_from_omega_dot_base(a, d, s.omega_dot_base(a, d, dd)), dd, atol=1e-11)


def test_a_singular_row_raises_with_its_index():
    s = Sequence("3-2-1 body")
    a = np.zeros((4, 5, 3))
    a[2, 3, 1] = np.pi / 2
    with pytest.raises(Singularity) as e:
        s.rates_from_omega_body(a, [1.0, 2.0, 3.0])
    assert e.value.index == (2, 3) and e.value.condition == "cos θ2 = 0"
    assert isinstance(e.value, ValueError) and "index (2, 3)" in str(e.value)
    rates = s.rates_from_omega_body(a, [1.0, 2.0, 3.0], singular="nan")
    assert np.isnan(rates[2, 3]).all() and np.isfinite(np.delete(rates.reshape(-1, 3), 13, axis=0)).all()
    with pytest.raises(Singularity):
        s.accels_from_omega_dot_base(a, a, a)
    assert s.is_singular(a)[2, 3] and s.is_singular(a).sum() == 1
    # Beyond the size where the work is split over threads, the first index still.
    big = np.zeros((100_000, 3))
    big[[70_000, 90_000], 1] = np.pi / 2
    with pytest.raises(Singularity) as e:
        s.rates_from_omega_base(big, [1.0, 0.0, 0.0])
    assert e.value.index == (70_000,)
    with pytest.raises(ValueError, match="singular must be"):
        s.rates_from_omega_body(a, a, singular="ignore")


def test_broadcasting_shapes_and_dtypes():
    s = Sequence("zyx intrinsic")
    a = RNG.uniform(-1, 1, (2, 1, 3))
    d = RNG.uniform(-1, 1, (4, 3))
    w = s.omega_body(a, d)
    assert w.shape == (2, 4, 3)
    np.testing.assert_allclose(w[1, 2], s.omega_body(a[1, 0], d[2]))
    assert s.base_to_body([0.1, 0.2, 0.3]).shape == (3, 3)
    assert s.base_to_body(np.zeros((0, 3))).shape == (0, 3, 3)
    # float32 stays float32 and agrees with float64 to float32 precision.
    a32 = a.astype(np.float32)
    m32 = s.body_to_base(a32)
    assert m32.dtype == np.float32
    np.testing.assert_allclose(m32, s.body_to_base(a32.astype(np.float64)), atol=1e-6)
    assert s.omega_body(a32, d).dtype == np.float64  # mixed: float64, as NumPy
    assert s.base_to_body(np.array([1, 2, 3])).dtype == np.float64  # integers convert
    assert s.base_to_body(np.zeros(3, dtype=np.float16)).dtype == np.float32
    # Non-contiguous and read-only inputs.
    strided = np.asfortranarray(RNG.uniform(-1, 1, (10, 3)))[::2]
    strided.flags.writeable = False
    np.testing.assert_allclose(s.base_to_body(strided), s.base_to_body(np.ascontiguousarray(strided)))
    # NaN gives NaN, not an error.
    assert np.isnan(s.rates_from_omega_body([0.0, np.nan, 0.0], [1.0, 0.0, 0.0])).any()


def test_out_and_degrees():
    s = Sequence.from_scipy("ZXZ")
    a = RNG.uniform(0.2, 1.2, (7, 3))
    out = np.empty((7, 3, 3))
    assert s.body_to_base(a, out=out) is out
    np.testing.assert_allclose(out, Rotation.from_euler("ZXZ", a).as_matrix(), atol=1e-12)
    np.testing.assert_allclose(s.body_to_base(np.rad2deg(a), degrees=True), out, atol=1e-12)
    np.testing.assert_allclose(s.angles_from_body_to_base(out, degrees=True), np.rad2deg(a), atol=1e-10)
    q_out = np.empty((7, 4))
    assert s.quaternion(a, out=q_out) is q_out
    with pytest.raises(ValueError, match="out must have shape"):
        s.body_to_base(a, out=np.empty((7, 3)))
    with pytest.raises(ValueError, match="out must have shape"):
        s.body_to_base(a, out=np.empty((7, 3, 3), dtype=np.float32))
    with pytest.raises(ValueError, match="C-contiguous"):
        s.body_to_base(a, out=np.empty((3, 3, 7)).T)


def test_sequences_and_specs():
    assert len(SEQUENCES) == 24 and len(set(SEQUENCES)) == 24
    assert [str(s) for s in SEQUENCES[:2]] == ["body 1-2-3", "body 1-3-2"]
    s = Sequence("3-1-3 space")
    assert (s.NAME, s.AXES, s.FRAME, s.SINGULARITY) == ("space 3-1-3", (3, 1, 3), "space", "sin θ2 = 0")
    assert "rates_from_omega_body" in s.FORMULAS and repr(s) == "Sequence('space 3-1-3')"
    assert Sequence.from_scipy("xyz") == Sequence("1-2-3 space")
    for bad in ("3-3-1 body", "3-2-1", "3-2-1 sideways", ""):
        with pytest.raises(ValueError):
            Sequence(bad)
    for bad in ("ZYx", "ZY", "ZZX", "abc"):
        with pytest.raises(ValueError):
            Sequence.from_scipy(bad)
    with pytest.raises(TypeError):
        Sequence(321)


def test_bad_inputs_raise_clear_errors():
    s = Sequence("3-2-1 body")
    with pytest.raises(ValueError, match=r"angles must have shape \(\.\.\., 3\)"):
        s.base_to_body(np.zeros((5, 4)))
    with pytest.raises(ValueError, match=r"matrix must have shape \(\.\.\., 3, 3\)"):
        s.angles_from_base_to_body(np.zeros((5, 3)))
    with pytest.raises(ValueError, match="do not broadcast"):
        s.omega_body(np.zeros((5, 3)), np.zeros((4, 3)))
    with pytest.raises(TypeError, match="real numbers"):
        s.base_to_body(np.zeros(3, dtype=complex))
    with pytest.raises(TypeError, match="real numbers"):
        s.base_to_body(np.array(["a", "b", "c"]))
    with pytest.raises(TypeError, match="real numbers"):
        s.base_to_body(np.array([None, 1, 2], dtype=object))
    with pytest.raises(ValueError, match="zero norm"):
        s.angles_from_quaternion(np.zeros((2, 4)))


def test_the_module_documents_its_conventions():
    assert "radians" in kinematics.__doc__ and "scalar last" in kinematics.__doc__
    assert "Singularity" in kinematics.__all__
    assert sys.modules["kinematics"].Sequence.rates_from_omega_body.__doc__
