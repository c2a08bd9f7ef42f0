"""Times the package against SciPy and a NumPy closed form, in one run.

    python bench/bench.py            # 1, 10, 10^3 and 10^6 orientations, body 3-2-1

First µs per call at 1 and 10 orientations against SciPy, NumPy and a
pure-Python ``math`` closed form; then the Panda's ``Chain.jacobian_base``
over 10^5 configurations and one call against the Robotics Toolbox's and
Pinocchio's per-call loops (skipped where they are not installed). Then for
each size: ns per orientation, best of several repeats, for
SciPy's ``Rotation.from_euler(...).as_matrix()``, ``as_euler``, ``as_quat``,
the body 3-2-1 matrix written with NumPy array operations, and this
package's ``body_to_base``, ``angles_from_body_to_base`` and ``quaternion``
(float64), each allocating its result or writing into a preallocated
``out=``, on all threads and on one (``KINEMATICS_THREADS=1``); the cost of a
new array alone; then the speed-ups. The threshold row times sizes around ``PARALLEL_ROWS`` with one
thread and with all, to show where splitting pays.
"""

import math
import os
import platform
import sys
import time
import timeit

import numpy as np
from scipy.spatial.transform import Rotation

import kinematics
from kinematics import _kinematics

S = kinematics.Sequence("3-2-1 body")


def best(f, n, repeats):
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return min(times) / n * 1e9


def numpy_matrix(a):
    s1, s2, s3 = np.sin(a[:, 0]), np.sin(a[:, 1]), np.sin(a[:, 2])
    c1, c2, c3 = np.cos(a[:, 0]), np.cos(a[:, 1]), np.cos(a[:, 2])
    m = np.empty((len(a), 3, 3))
    m[:, 0, 0] = c1 * c2
    m[:, 0, 1] = c1 * s2 * s3 - s1 * c3
    m[:, 0, 2] = c1 * s2 * c3 + s1 * s3
    m[:, 1, 0] = s1 * c2
    m[:, 1, 1] = s1 * s2 * s3 + c1 * c3
    m[:, 1, 2] = s1 * s2 * c3 - c1 * s3
    m[:, 2, 0] = -s2
    m[:, 2, 1] = c2 * s3
    m[:, 2, 2] = c2 * c3
    return m


def threads(count):
    if count is None:
        os.environ.pop("KINEMATICS_THREADS", None)
    else:
        os.environ["KINEMATICS_THREADS"] = str(count)


def math_matrix(a):
    """The body 3-2-1 body-to-base matrix in pure Python, one orientation."""
    s1, s2, s3 = math.sin(a[0]), math.sin(a[1]), math.sin(a[2])
    c1, c2, c3 = math.cos(a[0]), math.cos(a[1]), math.cos(a[2])
    return (
        (c1 * c2, c1 * s2 * s3 - s1 * c3, c1 * s2 * c3 + s1 * s3),
        (s1 * c2, s1 * s2 * s3 + c1 * c3, s1 * s2 * c3 - c1 * s3),
        (-s2, c2 * s3, c2 * c3),
    )


def math_omega_body(a, d):
    """ω along body axes for body 3-2-1 in pure Python, one orientation."""
    s2, c2 = math.sin(a[1]), math.cos(a[1])
    s3, c3 = math.sin(a[2]), math.cos(a[2])
    return (d[2] - s2 * d[0], c2 * s3 * d[0] + c3 * d[1], c2 * c3 * d[0] - s3 * d[1])


def per_call(rng):
    """µs per call at 1 and 10 orientations: where a simulation stepping one
    orientation at a time spends its time."""
    print("\nper call, µs (best of 7 x 20 000 calls)")
    for n in (1, 10):
        a = rng.uniform(-1, 1, (n, 3)) if n > 1 else rng.uniform(-1, 1, 3)
        d = rng.uniform(-1, 1, a.shape)
        out_m, out_v = np.empty(a.shape[:-1] + (3, 3)), np.empty(a.shape)
        rows = {
            "kinematics body_to_base": lambda: S.body_to_base(a),
            "kinematics body_to_base, out=": lambda: S.body_to_base(a, out=out_m),
            "kinematics omega_body": lambda: S.omega_body(a, d),
            "kinematics omega_body, out=": lambda: S.omega_body(a, d, out=out_v),
            "scipy from_euler + as_matrix": lambda: Rotation.from_euler("ZYX", a).as_matrix(),
            "numpy np.sin of the angles": lambda: np.sin(a),
            "numpy closed form (matrix)": lambda: numpy_matrix(a.reshape(-1, 3)),
        }
        if n == 1:
            rows["pure Python math, matrix"] = lambda: math_matrix(a)
            rows["pure Python math, omega_body"] = lambda: math_omega_body(a, d)
        print(f"  {n} orientation{'s' if n > 1 else ''}")
        for label, f in rows.items():
            t = min(timeit.repeat(f, number=20_000, repeat=7)) / 20_000 * 1e6
            print(f"    {label:<44} {t:8.2f}")


def chains(rng):
    """The Panda's jacobian_base over 10^5 configurations, and one call,
    against Pinocchio's and rtb's per-call Python loops (where installed)."""
    try:
        import roboticstoolbox as rtb
    except ImportError:
        print("\nchains: roboticstoolbox is not installed, skipped")
        return
    panda = rtb.models.DH.Panda()
    rows = [
        dict(theta=L.theta, d=L.d, a=L.a, alpha=L.alpha, offset=L.offset, joint="P" if L.isprismatic else "R")
        for L in panda.links
    ]
    chain = kinematics.Chain.from_dh(rows, modified=True, base=panda.base.A, tool=panda.tool.A)
    n = 100_000
    q = rng.uniform(-2, 2, (n, 7))
    one = q[0].copy()
    assert np.allclose(chain.jacobian_base(q[:5]), [panda.jacob0(x) for x in q[:5]], atol=1e-12)
    rows = {
        "kinematics jacobian_base, 10^5 at once": best(lambda: chain.jacobian_base(q), n, 5),
        "kinematics tool_to_base, 10^5 at once": best(lambda: chain.tool_to_base(q), n, 5),
    }
    m = 2_000
    rows["rtb jacob0, per-call loop"] = best(lambda: [panda.jacob0(x) for x in q[:m]], m, 3)
    rows["rtb fkine, per-call loop"] = best(lambda: [panda.fkine(x) for x in q[:m]], m, 3)
    try:
        import pinocchio as pin
    except ImportError:
        pin = None
    if pin is not None:
        # The URDF the test suite writes from rtb's rows (with joint limits,
        # which Pinocchio's reader requires).
        sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tests"))
        from test_chains import urdf_of

        model = pin.buildModelFromXML(urdf_of(panda))
        data = model.createData()
        frame = model.getFrameId("tool", pin.BODY)

        def pin_jacobian(x):
            pin.computeJointJacobians(model, data, x)
            pin.updateFramePlacements(model, data)
            return pin.getFrameJacobian(model, data, frame, pin.LOCAL_WORLD_ALIGNED)

        def pin_fk(x):
            pin.forwardKinematics(model, data, x)
            pin.updateFramePlacements(model, data)
            return data.oMf[frame]

        qp = np.zeros((m, model.nq))
        qp[:, :7] = q[:m]
        rows["pinocchio frame Jacobian, per-call loop"] = best(lambda: [pin_jacobian(x) for x in qp], m, 5)
        rows["pinocchio oMf, per-call loop"] = best(lambda: [pin_fk(x) for x in qp], m, 5)
    per = {
        "kinematics jacobian_base, one call": lambda: chain.jacobian_base(one),
        "kinematics tool_to_base, one call": lambda: chain.tool_to_base(one),
    }
    print("\nPanda (7 joints), ns per configuration")
    for label, v in rows.items():
        print(f"  {label:<46} {v:9.1f}")
    for label, f in per.items():
        t = min(timeit.repeat(f, number=20_000, repeat=7)) / 20_000 * 1e9
        print(f"  {label:<46} {t:9.1f}")
    ours = rows["kinematics jacobian_base, 10^5 at once"]
    print(f"  speed-up, jacobian_base vs rtb jacob0 loop    {rows['rtb jacob0, per-call loop'] / ours:8.1f}x")
    if pin is not None:
        print(f"  speed-up, jacobian_base vs pinocchio loop     {rows['pinocchio frame Jacobian, per-call loop'] / ours:8.1f}x")


def main():
    print(f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores, numpy {np.__version__}")
    rng = np.random.default_rng(1)
    per_call(rng)
    chains(rng)
    for n in (1_000, 1_000_000):
        repeats = 20 if n <= 1_000 else 5
        a = rng.uniform(-np.pi, np.pi, (n, 3))
        a[:, 1] /= 2
        r = Rotation.from_euler("ZYX", a)
        m = r.as_matrix()
        quat = r.as_quat()
        assert np.allclose(S.body_to_base(a), m, atol=1e-12)
        rows = {
            "scipy from_euler + as_matrix": best(lambda: Rotation.from_euler("ZYX", a).as_matrix(), n, repeats),
            "scipy from_matrix + as_euler": best(lambda: Rotation.from_matrix(m).as_euler("ZYX"), n, repeats),
            "scipy as_euler (rotation given)": best(lambda: r.as_euler("ZYX"), n, repeats),
            "scipy from_euler + as_quat": best(lambda: Rotation.from_euler("ZYX", a).as_quat(), n, repeats),
            "scipy from_quat + as_euler": best(lambda: Rotation.from_quat(quat).as_euler("ZYX"), n, repeats),
            "numpy closed form (matrix)": best(lambda: numpy_matrix(a), n, repeats),
        }
        out_m, out_v = np.empty((n, 3, 3)), np.empty((n, 3))
        for label, count in (("", None), (", 1 thread", 1)):
            threads(count)
            rows[f"kinematics body_to_base{label}"] = best(lambda: S.body_to_base(a), n, repeats)
            rows[f"kinematics body_to_base, out={label}"] = best(lambda: S.body_to_base(a, out=out_m), n, repeats)
            rows[f"kinematics angles_from_body_to_base{label}"] = best(lambda: S.angles_from_body_to_base(m), n, repeats)
            rows[f"kinematics angles_from_body_to_base, out={label}"] = best(
                lambda: S.angles_from_body_to_base(m, out=out_v), n, repeats
            )
            rows[f"kinematics quaternion{label}"] = best(lambda: S.quaternion(a), n, repeats)
            rows[f"kinematics angles_from_quaternion{label}"] = best(lambda: S.angles_from_quaternion(quat), n, repeats)
        threads(None)
        rows["numpy: a new (n, 3, 3) array, filled"] = best(lambda: np.empty((n, 3, 3)).fill(0.0), n, repeats)
        print(f"\n{n} orientations, ns each")
        for k, v in rows.items():
            print(f"  {k:<46} {v:9.1f}")
        print("  speed-ups:")
        print(f"    body_to_base vs from_euler+as_matrix      {rows['scipy from_euler + as_matrix'] / rows['kinematics body_to_base']:7.1f}x")
        print(f"    body_to_base, out= vs from_euler+as_matrix {rows['scipy from_euler + as_matrix'] / rows['kinematics body_to_base, out=']:7.1f}x")
        print(f"    body_to_base vs numpy closed form         {rows['numpy closed form (matrix)'] / rows['kinematics body_to_base']:7.1f}x")
        print(f"    angles_from_body_to_base vs as_euler      {rows['scipy as_euler (rotation given)'] / rows['kinematics angles_from_body_to_base']:7.1f}x")
        print(f"    angles_from_body_to_base, out= vs as_euler {rows['scipy as_euler (rotation given)'] / rows['kinematics angles_from_body_to_base, out=']:7.1f}x")
        print(f"    angles_from_body_to_base vs from_matrix+as_euler {rows['scipy from_matrix + as_euler'] / rows['kinematics angles_from_body_to_base']:7.1f}x")
        print(f"    quaternion vs from_euler+as_quat          {rows['scipy from_euler + as_quat'] / rows['kinematics quaternion']:7.1f}x")
        print(f"    angles_from_quaternion vs from_quat+as_euler {rows['scipy from_quat + as_euler'] / rows['kinematics angles_from_quaternion']:7.1f}x")
    print(f"\nsplitting over threads (PARALLEL_ROWS = {_kinematics.PARALLEL_ROWS}), ns each: rows, 1 thread, split")
    for n in (1_000, 4_000, 8_000, 16_000, 32_000, 128_000):
        a = rng.uniform(-1, 1, (n, 3))
        m = S.body_to_base(a)
        os.environ["KINEMATICS_PARALLEL_ROWS"] = "0"
        threads(1)
        one = best(lambda: S.angles_from_body_to_base(m), n, 50)
        threads(None)
        split = best(lambda: S.angles_from_body_to_base(m), n, 50)
        del os.environ["KINEMATICS_PARALLEL_ROWS"]
        print(f"  angles_from_body_to_base {n:>7} {one:8.1f} {split:8.1f}")
        threads(1)
        one = best(lambda: S.body_to_base(a), n, 50)
        threads(None)
        os.environ["KINEMATICS_PARALLEL_ROWS"] = "0"
        split = best(lambda: S.body_to_base(a), n, 50)
        del os.environ["KINEMATICS_PARALLEL_ROWS"]
        print(f"  body_to_base             {n:>7} {one:8.1f} {split:8.1f}")


if __name__ == "__main__":
    main()
