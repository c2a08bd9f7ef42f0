"""SymPy's operation counts for every quantity of the 24 sequences.

The comparison issue #6 sets: derive each quantity with SymPy, simplify, run
`cse`, and count the arithmetic of the result with `count_ops` (calls of
sin, cos and tan not counted; SymPy writes some rate maps with tan θ2). Prints one line per sequence and quantity, then
the totals, in the format of `kinematics/benches/sympy_ops.txt`, which
`tests/tests/generated.rs` compares with the engine's own counts.

    python3 -m pip install sympy==1.14.0
    python3 kinematics/benches/sympy_ops.py > kinematics/benches/sympy_ops.txt
"""

import itertools
import sympy as sp

t = sp.symbols("t")
th = [sp.Function(f"th{i}")(t) for i in (1, 2, 3)]
d = sp.symbols("d1 d2 d3")
dd = sp.symbols("dd1 dd2 dd3")
w = sp.symbols("w1 w2 w3")


def simple(axis, a):
    c, s = sp.cos(a), sp.sin(a)
    i = axis - 1
    j, k = (i + 1) % 3, (i + 2) % 3
    m = sp.zeros(3, 3)
    m[i, i] = 1
    m[j, j] = c
    m[k, k] = c
    m[j, k] = s
    m[k, j] = -s
    return m


def plain(e):
    """Angles as plain symbols, rates and accelerations as symbols."""
    e = e.subs({sp.Derivative(th[i], (t, 2)): dd[i] for i in range(3)})
    e = e.subs({sp.Derivative(th[i], t): d[i] for i in range(3)})
    return e.subs({th[i]: sp.Symbol(f"q{i + 1}") for i in range(3)})


def trig_calls(e):
    return sum(1 for f in sp.preorder_traversal(e) if isinstance(f, (sp.sin, sp.cos, sp.tan)))


def cost(exprs):
    repl, red = sp.cse([sp.simplify(e) for e in exprs])
    every = [e for _, e in repl] + list(red)
    return sum(sp.count_ops(e) - trig_calls(e) for e in every)


def quantities(axes, frame):
    a, b, c = axes
    ra, rb, rc = simple(a, th[0]), simple(b, th[1]), simple(c, th[2])
    r = rc * rb * ra if frame == "body" else ra * rb * rc
    skew = -r.diff(t) * r.T
    omega_body = sp.Matrix([skew[2, 1], skew[0, 2], skew[1, 0]]).applyfunc(sp.simplify)
    omega_base = (r.T * omega_body).applyfunc(sp.simplify)
    out = {"base_to_body": cost([plain(e) for e in r])}
    for name, om in (("body", omega_body), ("base", omega_base)):
        out[f"omega_{name}"] = cost([plain(e) for e in om])
        wmap = sp.Matrix(3, 3, lambda i, j: sp.diff(plain(om[i]), d[j]))
        rates = (wmap.inv() * sp.Matrix(w)).applyfunc(sp.simplify)
        out[f"rates_from_omega_{name}"] = cost(list(rates))
        out[f"omega_dot_{name}"] = cost([plain(e.diff(t)) for e in om])
    return out


def main():
    patterns = [p for p in itertools.product((1, 2, 3), repeat=3) if p[0] != p[1] and p[1] != p[2]]
    patterns.sort(key=lambda p: (p[0] == p[2], p))
    totals = {}
    for frame in ("body", "space"):
        for axes in patterns:
            q = quantities(axes, frame)
            name = f"{frame} {axes[0]}-{axes[1]}-{axes[2]}"
            for k, v in q.items():
                totals[k] = totals.get(k, 0) + v
                print(f"{name:<12} {k:<22} {v}", flush=True)
    for k, v in totals.items():
        print(f"{'total':<12} {k:<22} {v}")


if __name__ == "__main__":
    main()
