"""The package as NumPy users have their arrays, and the rest of the Rust API:

* the one-orientation fast path gives the general path's results to the bit;
* pickling through a process pool, and the kernels over a chunked Dask array;
* big-endian and object arrays converted, masked arrays refused, ``out=``
  aliasing an input;
* ``check=True`` raising ``NotARotation`` with the row's index, ``mirror``,
  ``convert`` (against SciPy), the singular factor, and the continued
  ``_near`` and ``_series`` extractions (against the rotations they read).
"""

import concurrent.futures
import os
import pickle

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import kinematics
from kinematics import SEQUENCES, NotARotation, Sequence, Singularity

RNG = np.random.default_rng(20261217)


def scipy_name(s):
    letters = "".join("xyz"[a - 1] for a in s.AXES)
    return letters.upper() if s.FRAME == "body" else letters


def test_the_fast_path_gives_the_general_paths_bits():
    """A contiguous float64 array takes the fast path; a strided view of the
    same numbers, a list and a float32 detour through float64 take the
    general one."""
    s = Sequence("3-1-3 body")
    a = RNG.uniform(0.2, 1.2, (16, 3))
    w = RNG.uniform(-1, 1, (16, 3))
    strided = np.repeat(a, 2, axis=0)[::2]
    assert not strided.flags.c_contiguous
    for name in ("base_to_body", "body_to_base", "omega_map_body", "quaternion", "body_to_base_partials"):
        fast, general = getattr(s, name)(a), getattr(s, name)(strided)
        assert np.array_equal(fast, general), name
    assert np.array_equal(s.omega_body(a, w), s.omega_body(strided, w))
    assert np.array_equal(s.rates_from_omega_body(a, w), s.rates_from_omega_body(strided, w))
    assert np.array_equal(s.body_to_base(a[3]), s.body_to_base(a[3].tolist()))
    m = s.body_to_base(a)
    assert np.array_equal(s.angles_from_body_to_base(m), s.angles_from_body_to_base(np.repeat(m, 2, axis=0)[::2]))
    # Degrees: converted in Rust on the fast path as np.deg2rad does.
    d = np.rad2deg(a)
    assert np.array_equal(s.body_to_base(d, degrees=True), s.body_to_base(np.repeat(d, 2, axis=0)[::2], degrees=True))
    assert np.array_equal(
        s.angles_from_body_to_base(m, degrees=True), np.rad2deg(s.angles_from_body_to_base(m))
    )
    d32 = d.astype(np.float32)
    assert np.array_equal(s.body_to_base(d32, degrees=True), s.body_to_base(np.deg2rad(d32)))


def test_one_orientation_gives_unbatched_shapes_and_the_exceptions():
    s = Sequence("3-2-1 body")
    assert s.body_to_base(np.array([0.1, 0.2, 0.3])).shape == (3, 3)
    assert s.body_to_base(np.zeros((2, 5, 3))).shape == (2, 5, 3, 3)
    with pytest.raises(Singularity) as e:
        s.rates_from_omega_body(np.array([[0.0, 0.0, 0.0], [0.1, np.pi / 2, 0.0]]), np.ones((2, 3)))
    assert e.value.index == (1,) and e.value.condition == "cos θ2 = 0"
    rows = s.rates_from_omega_body(np.array([[0.0, 0.0, 0.0], [0.1, np.pi / 2, 0.0]]), np.ones((2, 3)), singular="nan")
    assert np.isnan(rows[1]).all() and np.isfinite(rows[0]).all()
    with pytest.raises(ValueError, match=r"quaternion at index \(1, 0\) has zero norm"):
        s.angles_from_quaternion(np.array([[[0.0, 0, 0, 1]], [[0.0, 0, 0, 0]]]))


def test_sequences_pickle_through_a_process_pool():
    for s in SEQUENCES:
        assert pickle.loads(pickle.dumps(s)) == s
    core = pickle.loads(pickle.dumps(SEQUENCES[5]._core))
    assert core == SEQUENCES[5]._core
    a = RNG.uniform(-1, 1, (4, 3))
    with concurrent.futures.ProcessPoolExecutor(max_workers=2) as pool:
        results = list(pool.map(Sequence.body_to_base, SEQUENCES[:4], [a] * 4))
    for s, r in zip(SEQUENCES[:4], results):
        assert np.array_equal(r, s.body_to_base(a))
    assert Sequence(Sequence("3-2-1 body")) == Sequence("3-2-1 body")
    assert Sequence(SEQUENCES[0]) is not SEQUENCES[0] and Sequence(SEQUENCES[0]) == SEQUENCES[0]


def test_the_kernels_run_over_a_dask_array():
    if os.environ.get("KINEMATICS_REQUIRE_TOOLS"):
        import dask.array as da
    else:
        da = pytest.importorskip("dask.array")
    s = Sequence("3-2-1 body")
    a = RNG.uniform(-1, 1, (10_000, 3))
    chunked = da.from_array(a, chunks=(2_500, 3))
    # The example of the README: one kernel call per chunk, new axis for the matrix.
    m = chunked.map_blocks(s.body_to_base, new_axis=2, chunks=(2_500, 3, 3), dtype=a.dtype)
    assert np.array_equal(m.compute(), s.body_to_base(a))
    back = da.apply_gufunc(s.angles_from_body_to_base, "(i,j)->(i)", m, output_dtypes=a.dtype)
    np.testing.assert_allclose(back.compute(), a, atol=1e-14)


def test_arrays_as_they_come_from_files():
    s = Sequence("2-3-1 space")
    a = RNG.uniform(-1, 1, (6, 3))
    want = s.body_to_base(a)
    big = a.astype(">f8")
    assert np.array_equal(s.body_to_base(big), want)
    assert np.array_equal(s.body_to_base(a.astype(">f4")), s.body_to_base(a.astype(np.float32)))
    assert np.array_equal(s.body_to_base(a.astype(object)), want)
    assert np.array_equal(s.body_to_base(np.array([0.1, 2, np.float32(0.5)], dtype=object)), s.body_to_base([0.1, 2.0, 0.5]))
    for bad in (np.array(["0.1", "0.2", "0.3"], dtype=object), np.array([1j, 0, 0], dtype=object), np.array([None, 1, 2], dtype=object)):
        with pytest.raises(TypeError, match="real numbers"):
            s.body_to_base(bad)
    masked = np.ma.masked_array(a, mask=np.zeros_like(a, dtype=bool))
    with pytest.raises(TypeError, match="masked array"):
        s.body_to_base(masked)
    with pytest.raises(TypeError, match="masked array"):
        s.omega_body(a, masked)
    # A memmap-like subclass that is not masked takes the general path.
    class Tagged(np.ndarray):
        pass

    assert np.array_equal(s.body_to_base(a.view(Tagged)), want)


def test_out_may_alias_an_input():
    s = Sequence("3-2-1 body")
    a = RNG.uniform(-1, 1, (9, 3))
    w = RNG.uniform(-1, 1, (9, 3))
    want = s.omega_body(a, w)
    w_alias = w.copy()
    assert s.omega_body(a, w_alias, out=w_alias) is w_alias
    assert np.array_equal(w_alias, want)
    a_alias = a.copy()
    s.omega_body(a_alias, w, out=a_alias)
    assert np.array_equal(a_alias, want)
    rates = s.rates_from_omega_body(a, want)
    r_alias = want.copy()
    s.rates_from_omega_body(a, r_alias, out=r_alias)
    assert np.array_equal(r_alias, rates)
    # Extraction into the first three columns of the matrix buffer itself.
    m = s.body_to_base(a)
    view = m.reshape(9, 9)[:, :3]
    with pytest.raises(ValueError, match="C-contiguous"):
        s.angles_from_body_to_base(m, out=view)
    flat = np.empty(9 * 9)
    flat[:] = m.reshape(-1)
    out = flat[: 9 * 3].reshape(9, 3)
    s.angles_from_body_to_base(flat.reshape(9, 3, 3), out=out)
    np.testing.assert_allclose(out, a, atol=1e-14)


def test_check_refuses_what_is_not_a_rotation_with_its_index():
    s = Sequence("3-2-1 body")
    a = RNG.uniform(-1, 1, (2, 3, 3))
    m = s.base_to_body(a)
    assert np.array_equal(s.angles_from_base_to_body(m, check=True), s.angles_from_base_to_body(m))
    bad = m.copy()
    bad[1, 2] *= 2.0
    with pytest.raises(NotARotation) as e:
        s.angles_from_base_to_body(bad, check=True)
    assert e.value.index == (1, 2) and "R Rᵀ differs from the identity" in str(e.value)
    mirrored = m.copy()
    mirrored[0, 0] = -mirrored[0, 0]
    with pytest.raises(NotARotation, match=r"index \(0, 0\)") as e:
        s.angles_from_body_to_base(mirrored, check=True)
    assert "determinant" in e.value.reason
    # Without the check a multiple of a rotation still gives its angles.
    np.testing.assert_allclose(s.angles_from_base_to_body(m * 2.0), s.angles_from_base_to_body(m), atol=1e-15)
    assert issubclass(NotARotation, ValueError) and "NotARotation" in kinematics.__all__


@pytest.mark.parametrize("s", SEQUENCES, ids=str)
def test_mirror_convert_and_the_singular_factor(s):
    a = RNG.uniform(-1, 1, (20, 3))
    m = s.mirror()
    assert m.mirror() == s and m.FRAME != s.FRAME and m.AXES == s.AXES[::-1]
    np.testing.assert_allclose(m.body_to_base(a[:, ::-1]), s.body_to_base(a), atol=1e-15)
    for to in (SEQUENCES[0], SEQUENCES[13], SEQUENCES[23]):
        b = s.convert(a, to)
        want = Rotation.from_euler(scipy_name(s), a).as_euler(scipy_name(to))
        np.testing.assert_allclose(to.body_to_base(b), to.body_to_base(want), atol=1e-13)
        np.testing.assert_allclose(to.body_to_base(b), s.body_to_base(a), atol=1e-13)
    np.testing.assert_allclose(s.convert(np.rad2deg(a), s, degrees=True), np.rad2deg(s.convert(a, s)), atol=1e-12)
    f = s.singular_factor(a)
    assert f.shape == (20,)
    np.testing.assert_array_equal(f, np.sin(a[:, 1]) if s.SINGULAR_FACTOR == "sin θ2" else np.cos(a[:, 1]))
    assert s.SINGULARITY == s.SINGULAR_FACTOR + " = 0"
    lock = np.array([0.3, 0.0 if s.SINGULAR_FACTOR == "sin θ2" else np.pi / 2, 0.2])
    assert abs(s.singular_factor(lock)) < 1e-15 and s.is_singular(lock)


def test_continued_extraction_follows_the_path():
    s = Sequence("3-2-1 body")
    # Yaw turning through three full turns at a steady pitch.
    yaw = np.linspace(0, 6 * np.pi, 301)
    a = np.stack([yaw, np.full_like(yaw, 0.1), np.zeros_like(yaw)], axis=-1)
    for read, rotations in (
        (s.angles_from_quaternion_series, s.quaternion(a)),
        (s.angles_from_body_to_base_series, s.body_to_base(a)),
        (s.angles_from_base_to_body_series, s.base_to_body(a)),
    ):
        got = read(rotations)
        np.testing.assert_allclose(got, a, atol=1e-12)
        np.testing.assert_allclose(read(rotations, start=[0.0, 0.1, 0.0], degrees=False), a, atol=1e-12)
    np.testing.assert_allclose(s.angles_from_quaternion_series(s.quaternion(a), degrees=True), np.rad2deg(a), atol=1e-9)
    # Near: each row nearest its own previous triple, the other θ2 branch included.
    pitch_over = np.array([[0.4, np.pi - 0.3, 0.0], [0.4, 0.2, 2 * np.pi + 0.1]])
    prev = pitch_over + 0.01
    for near, rot in (
        (s.angles_from_body_to_base_near, s.body_to_base(pitch_over)),
        (s.angles_from_base_to_body_near, s.base_to_body(pitch_over)),
        (s.angles_from_quaternion_near, s.quaternion(pitch_over)),
    ):
        got = near(rot, prev)
        np.testing.assert_allclose(got, pitch_over, atol=1e-12)
        assert not np.allclose(s.angles_from_body_to_base(s.body_to_base(pitch_over)), pitch_over)
    with pytest.raises(ValueError, match="along the first axis"):
        s.angles_from_quaternion_series(np.zeros((2, 2, 4)) + [0, 0, 0, 1])
    with pytest.raises(ValueError, match="zero norm"):
        s.angles_from_quaternion_near(np.zeros(4), np.zeros(3))


def test_adaptive_propagation_meets_the_exact_turn():
    from kinematics import PropagationError, quaternion_adaptive

    s = Sequence("3-2-1 body")
    w = np.array([0.0, 0.0, 0.5])  # a steady yaw rate along body z, no pitch or roll
    times = np.linspace(0.0, 2.0, 11)
    t, angles = s.angles_adaptive([0.1, 0.0, 0.0], lambda _t: w, times)
    assert np.array_equal(t, times) and angles.shape == (11, 3)
    np.testing.assert_allclose(angles[:, 0], 0.1 + 0.5 * times, atol=1e-9)
    # Along base axes from a tilted start: against the quaternion propagator
    # and the exact rotation exp(ω t / 2) ⊗ q0.
    a0 = np.array([0.3, -0.4, 0.2])
    wb = np.array([0.2, -0.1, 0.3])
    _, angles = s.angles_adaptive(a0, lambda _t: wb, times, along="base", absolute=1e-12, relative=1e-12)
    q0 = s.quaternion(a0)
    _, qs = quaternion_adaptive(q0, lambda _t: wb, times, along="base", absolute=1e-12, relative=1e-12)
    exact = (Rotation.from_rotvec(times[:, None] * wb) * Rotation.from_quat(q0)).as_matrix()
    np.testing.assert_allclose(s.body_to_base(angles), exact, atol=1e-9)
    np.testing.assert_allclose(Rotation.from_quat(qs).as_matrix(), exact, atol=1e-10)
    _, first = quaternion_adaptive(np.roll(q0, 1), lambda _t: wb, times, along="base", scalar_first=True)
    np.testing.assert_allclose(np.roll(first, -1, axis=-1), qs, atol=1e-9)
    np.testing.assert_allclose(
        s.angles_adaptive(np.rad2deg(a0), lambda _t: wb, times, along="base", degrees=True)[1], np.rad2deg(angles), atol=1e-6
    )
    # Pitching up to end at gimbal lock: the Rust error, with the time reached
    # (a path that only crosses the singularity is carried through it).
    with pytest.raises(PropagationError, match="singularity") as e:
        s.angles_adaptive([0.0, 0.0, 0.0], lambda _t: [0.0, 1.0, 0.0], [0.0, 1.0, np.pi / 2])
    assert e.value.reason == "singular" and abs(e.value.time - np.pi / 2) < 1e-6
    _, crossing = s.angles_adaptive([0.0, 0.0, -1e-3], lambda _t: [0.0, 1.0, 0.0], [0.0, 2.0])
    exact_end = s.body_to_base([0.0, 0.0, -1e-3]) @ Rotation.from_rotvec([0.0, 2.0, 0.0]).as_matrix()
    np.testing.assert_allclose(s.body_to_base(crossing[1]), exact_end, atol=1e-8)
    # ω's own errors come through as they are.
    def broken(_t):
        raise KeyError("sensor dropout")

    with pytest.raises(KeyError, match="sensor dropout"):
        s.angles_adaptive([0.0, 0.0, 0.0], broken, [0.0, 1.0])
    with pytest.raises(ValueError, match="3 numbers"):
        s.angles_adaptive([0.0, 0.0, 0.0], lambda _t: [1.0, 2.0], [0.0, 1.0])
    with pytest.raises(ValueError, match="along must be"):
        s.angles_adaptive([0.0, 0.0, 0.0], lambda _t: w, [0.0, 1.0], along="inertial")
    with pytest.raises(ValueError, match="absolute must be positive"):
        s.angles_adaptive([0.0, 0.0, 0.0], lambda _t: w, [0.0, 1.0], absolute=0.0)


def test_transform_and_the_transforms3d_spelling():
    s = Sequence.from_transforms3d("rzyx")
    assert s == Sequence("3-2-1 body") and Sequence.from_transforms3d("sxyz") == Sequence("1-2-3 space")
    with pytest.raises(ValueError, match="transforms3d|axes"):
        Sequence.from_transforms3d("rzzx")
    a = RNG.uniform(-1, 1, (5, 3))
    o = RNG.uniform(-1, 1, (5, 3))
    t = s.transform(a, o)
    p = np.array([0.3, -0.2, 0.5])
    np.testing.assert_allclose(t[:, :3, :3] @ p + o, (t @ np.append(p, 1.0))[:, :3], atol=1e-15)
    np.testing.assert_array_equal(t[:, :3, :3], s.body_to_base(a))
    np.testing.assert_array_equal(t[:, 3], np.broadcast_to([0.0, 0.0, 0.0, 1.0], (5, 4)))
