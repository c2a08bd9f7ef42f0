"""``kinematics.Chain`` against the Robotics Toolbox and Pinocchio.

For the PUMA 560, the Stanford arm and the Panda of rtb's ``models.DH``, the
chain is built three ways (``Chain.from_dh`` of rtb's own link parameters,
the chain language written from them here, and a URDF file written from
them here), and each gives rtb's ``fkine``, ``jacob0`` and ``jacobe`` to
1e-12; ``jacobian_base_dot`` is the central difference of rtb's ``jacob0``
along ``qd``. Pinocchio, from the URDF, gives ``oMf``,
``LOCAL_WORLD_ALIGNED`` and ``LOCAL`` frame Jacobians to 1e-12: the rows of
the conventions table.
"""

import importlib
import os
import pickle
import warnings

import numpy as np
import pytest

from kinematics import Chain, Sequence, Singularity

def _library(name):
    """A peer library: required where ``.ci/run`` installs it
    (``KINEMATICS_REQUIRE_TOOLS``), else skipped when missing."""
    if os.environ.get("KINEMATICS_REQUIRE_TOOLS"):
        return importlib.import_module(name)
    return pytest.importorskip(name)


rtb = _library("roboticstoolbox")
RNG = np.random.default_rng(20261217)
ROBOTS = ("Puma560", "Stanford", "Panda")


def robot(name):
    return getattr(rtb.models.DH, name)()


def rows_of(r):
    return [
        {
            "theta": L.theta,
            "d": L.d,
            "a": L.a,
            "alpha": L.alpha,
            "offset": L.offset,
            "joint": "P" if L.isprismatic else "R",
        }
        for L in r.links
    ]


def language_of(r):
    """The chain language for rtb's links, written independently of the
    Rust ``from_dh``: radians throughout, the base and tool as
    ``Tx Ty Tz Rz Ry Rx`` of SciPy's angles."""
    from scipy.spatial.transform import Rotation

    def rigid(m):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            zyx = [float(x) for x in Rotation.from_matrix(m[:3, :3]).as_euler("ZYX")]
        t = [float(x) for x in m[:3, 3]]
        return f"Tx({t[0]!r}) Ty({t[1]!r}) Tz({t[2]!r}) Rz({zyx[0]!r}) Ry({zyx[1]!r}) Rx({zyx[2]!r}) "

    text = rigid(r.base.A)
    for k, L in enumerate(r.links, start=1):
        theta0, d0, a, alpha, offset = (float(x) for x in (L.theta, L.d, L.a, L.alpha, L.offset))
        if L.isprismatic:
            theta, d = repr(theta0), f"q{k} + {offset!r}"
        else:
            theta, d = f"q{k} + {offset!r}", repr(d0)
        if r.mdh:
            text += f"MDH(alpha={alpha!r}, a={a!r}, theta={theta}, d={d}) "
        else:
            text += f"DH(theta={theta}, d={d}, a={a!r}, alpha={alpha!r}) "
    return text + rigid(r.tool.A)


def _xyz_rpy(m):
    from scipy.spatial.transform import Rotation

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # SciPy's gimbal-lock notice: the rotation is still exact
        yaw, pitch, roll = (float(x) for x in Rotation.from_matrix(m[:3, :3]).as_euler("ZYX"))
    return " ".join(repr(float(x)) for x in m[:3, 3]), f"{roll!r} {pitch!r} {yaw!r}"


def _rz(t):
    c, s = np.cos(t), np.sin(t)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def _rx(t):
    c, s = np.cos(t), np.sin(t)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def _t(x, y, z):
    m = np.eye(4)
    m[:3, 3] = (x, y, z)
    return m


def urdf_of(r):
    """A URDF of rtb's robot: each joint's origin is what comes before its
    motion (the previous row's remainder and this row's constant part), its
    axis z; a fixed joint carries the last remainder and the tool."""
    links = ['<link name="base"/>']
    joints = []
    before = r.base.A
    for k, L in enumerate(r.links, start=1):
        if r.mdh:
            before = before @ _rx(L.alpha) @ _t(L.a, 0, 0)
            if L.isprismatic:
                before, after = before @ _rz(L.theta) @ _t(0, 0, L.offset), np.eye(4)
            else:
                before, after = before @ _rz(L.offset), _t(0, 0, L.d)
        else:
            if L.isprismatic:
                before, after = before @ _rz(L.theta) @ _t(0, 0, L.offset), _t(L.a, 0, 0) @ _rx(L.alpha)
            else:
                before, after = before @ _rz(L.offset), _t(0, 0, L.d) @ _t(L.a, 0, 0) @ _rx(L.alpha)
        xyz, rpy = _xyz_rpy(before)
        kind = "prismatic" if L.isprismatic else "revolute"
        parent = "base" if k == 1 else f"link{k - 1}"
        links.append(f'<link name="link{k}"/>')
        joints.append(
            f'<joint name="j{k}" type="{kind}"><parent link="{parent}"/><child link="link{k}"/>'
            f'<origin xyz="{xyz}" rpy="{rpy}"/><axis xyz="0 0 1"/>'
            '<limit lower="-3" upper="3" effort="1" velocity="1"/></joint>'
        )
        before = after
    xyz, rpy = _xyz_rpy(before @ r.tool.A)
    links.append('<link name="tool"/>')
    joints.append(
        f'<joint name="tool" type="fixed"><parent link="link{len(r.links)}"/><child link="tool"/>'
        f'<origin xyz="{xyz}" rpy="{rpy}"/></joint>'
    )
    return '<robot name="r">' + "".join(links + joints) + "</robot>"


def configurations(r, n):
    q = RNG.uniform(-2.5, 2.5, (n, r.n))
    for k, L in enumerate(r.links):
        if L.isprismatic:
            q[:, k] = RNG.uniform(0.1, 0.8, n)
    return q


@pytest.fixture(scope="module", params=ROBOTS)
def built(request):
    r = robot(request.param)
    return r, {
        "from_dh": Chain.from_dh(rows_of(r), modified=bool(r.mdh), base=r.base.A, tool=r.tool.A),
        "language": Chain(language_of(r)),
        "urdf": Chain.from_urdf(urdf_of(r), "base", "tool"),
    }


def test_every_input_form_gives_rtbs_fkine_jacob0_and_jacobe(built):
    r, chains = built
    q = configurations(r, 20)
    want_t = np.array([r.fkine(x).A for x in q])
    want_j0 = np.array([r.jacob0(x) for x in q])
    want_je = np.array([r.jacobe(x) for x in q])
    for form, c in chains.items():
        assert c.dof == r.n
        np.testing.assert_allclose(c.tool_to_base(q), want_t, atol=1e-12, err_msg=form)
        np.testing.assert_allclose(c.jacobian_base(q), want_j0, atol=1e-12, err_msg=form)
        np.testing.assert_allclose(c.jacobian_tool(q), want_je, atol=1e-12, err_msg=form)
        # One configuration as a plain list gives unbatched shapes.
        assert c.tool_to_base(list(q[0])).shape == (4, 4)
        assert c.jacobian_base(list(q[0])).shape == (6, r.n)


def test_jacobian_base_dot_is_the_difference_of_jacob0(built):
    r, chains = built
    c = chains["from_dh"]
    h = 1e-6
    for x in configurations(r, 5):
        qd = RNG.uniform(-1, 1, r.n)
        numeric = (r.jacob0(x + h * qd) - r.jacob0(x - h * qd)) / (2 * h)
        np.testing.assert_allclose(c.jacobian_base_dot(x, qd), numeric, atol=1e-7)
        # The tool's velocity and acceleration are J q̇ and J q̈ + J̇ q̇.
        qdd = RNG.uniform(-1, 1, r.n)
        np.testing.assert_allclose(c.tool_velocity(x, qd), r.jacob0(x) @ qd, atol=1e-12)
        np.testing.assert_allclose(
            c.tool_acceleration(x, qd, qdd), r.jacob0(x) @ qdd + numeric @ qd, atol=1e-7
        )


def test_pinocchio_frames_are_the_conventions_table():
    pin = _library("pinocchio")
    r = robot("Panda")
    model = pin.buildModelFromXML(urdf_of(r))
    data = model.createData()
    frame = model.getFrameId("tool", pin.BODY)
    c = Chain.from_urdf(urdf_of(r), "base", "tool")
    for x in configurations(r, 10):
        pin.forwardKinematics(model, data, x)
        pin.updateFramePlacements(model, data)
        np.testing.assert_allclose(c.tool_to_base(x), data.oMf[frame].homogeneous, atol=1e-12)
        aligned = pin.computeFrameJacobian(model, data, x, frame, pin.LOCAL_WORLD_ALIGNED)
        local = pin.computeFrameJacobian(model, data, x, frame, pin.LOCAL)
        np.testing.assert_allclose(c.jacobian_base(x), aligned, atol=1e-12)
        np.testing.assert_allclose(c.jacobian_tool(x), local, atol=1e-12)


def test_broadcasting_batches_and_pickling():
    r = robot("Puma560")
    c = Chain.from_dh(rows_of(r), base=r.base.A, tool=r.tool.A)
    q = configurations(r, 12).reshape(3, 4, 6)
    assert c.tool_to_base(q).shape == (3, 4, 4, 4)
    assert c.jacobian_base(q).shape == (3, 4, 6, 6)
    assert c.link_to_base(q).shape == (3, 4, 6, 4, 4)
    qd = RNG.uniform(-1, 1, 6)  # one rate vector for every configuration
    assert c.jacobian_base_dot(q, qd).shape == (3, 4, 6, 6)
    np.testing.assert_array_equal(c.jacobian_base_dot(q, qd)[1, 2], c.jacobian_base_dot(q[1, 2], qd))
    np.testing.assert_allclose(c.link_to_base(q)[..., -1, :, :] @ r.tool.A, c.tool_to_base(q), atol=1e-14)
    t = c.tool_to_base(q)
    np.testing.assert_allclose(c.base_to_tool(q) @ t, np.broadcast_to(np.eye(4), t.shape), atol=1e-14)
    back = pickle.loads(pickle.dumps(c))
    np.testing.assert_array_equal(back.jacobian_base(q), c.jacobian_base(q))
    assert back.FORMULAS == c.FORMULAS
    named = Chain("Rz(q1) Tx(l1) Rz(q2) Tx(l2)", {"l1": 1.0, "l2": 0.5})
    np.testing.assert_array_equal(pickle.loads(pickle.dumps(named)).tool_to_base([0.3, 0.4]), named.tool_to_base([0.3, 0.4]))
    # float32 and integer joint values are read as float64.
    np.testing.assert_array_equal(c.tool_to_base(np.zeros(6, dtype=np.int64)), c.tool_to_base(np.zeros(6)))


def test_singularities_and_the_analytic_jacobian():
    r = robot("Puma560")
    c = Chain.from_dh(rows_of(r))
    assert [f.split(":")[0] for f in c.SINGULAR_FACTORS] == ["wrist", "shoulder", "elbow"]
    q = configurations(r, 8)
    f = c.singular_factors(q)
    assert f.shape == (8, 3)
    np.testing.assert_allclose(np.abs(np.prod(f, axis=-1)), np.abs(np.linalg.det(c.jacobian_base(q))), atol=1e-12)
    locked = q.copy()
    locked[:, 4] = 0.0
    assert c.is_singular(locked).all() and not c.is_singular(q).any()
    s = Sequence("3-2-1 body")
    a = c.tool_angles(q, s)
    np.testing.assert_allclose(s.body_to_base(a), c.tool_to_base(q)[..., :3, :3], atol=1e-14)
    ja = c.analytic_jacobian(q, s)
    h = 1e-6
    for k in range(6):
        e = np.zeros(6)
        e[k] = h
        da = np.unwrap(np.stack([c.tool_angles(q + e, s), c.tool_angles(q - e, s)]), axis=0)
        np.testing.assert_allclose(ja[:, 3:, k], (da[0] - da[1]) / (2 * h), atol=1e-6)
    # A tool pitched by q1 itself: body 3-2-1 is singular at q1 = π/2.
    pitcher = Chain("Ry(q1) Tx(1) Rx(q2)")
    with pytest.raises(Singularity, match="cos θ2 = 0"):
        pitcher.analytic_jacobian([np.pi / 2, 0.3], s)
    assert np.isnan(pitcher.analytic_jacobian([np.pi / 2, 0.3], s, singular="nan")[3:]).all()
    assert np.isfinite(pitcher.analytic_jacobian([1.0, 0.3], s)).all()


def test_bad_specs_and_inputs_raise_value_errors():
    with pytest.raises(ValueError, match=r"bytes 7\.\.9"):
        Chain("Rz(q1) Qx(2)")
    with pytest.raises(ValueError, match="`l1` has no value"):
        Chain("Rz(q1) Tx(l1)")
    with pytest.raises(ValueError, match="unknown keys"):
        Chain.from_dh([{"theta": 0, "lenght": 1}])
    with pytest.raises(ValueError, match="joint must be 'R' or 'P'"):
        Chain.from_dh([{"joint": "revolute"}])
    with pytest.raises(ValueError, match="4×4"):
        Chain.from_dh([{}], base=np.eye(3))
    c = Chain("Rz(q1) Tx(1) Rz(q2) Tx(0.5)")
    with pytest.raises(ValueError, match=r"q must have shape \(\.\.\., 2\)"):
        c.jacobian_base(np.zeros(3))
    with pytest.raises(ValueError, match="do not broadcast"):
        c.jacobian_base_dot(np.zeros((4, 2)), np.zeros((3, 2)))
    with pytest.raises(ValueError, match="cannot read"):
        Chain.from_urdf("/no/such.urdf", "a", "b")
