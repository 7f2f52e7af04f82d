#!/usr/bin/env python3
"""Writes core/tests/data/eigen_reference.json: test matrices for RotorLab's eigen-solver with
numpy's eigenvalues (LAPACK dgeev) as the independent reference, and, where known, the exact
eigenvalues.

Cases: random dense matrices (well and badly scaled), a defective matrix built as S J S^T from
Jordan blocks and an orthogonal S (exact eigenvalues known), a companion matrix of a polynomial
with known roots, and the seed-helicopter state matrices on which nalgebra's Schur iteration did
not converge (read from a JSON list of {name, n, a (row-major)} given as the first argument).

Run:  pip install numpy && python3 scripts/eigen_reference.py [failing.json]
"""
import json
import sys
from pathlib import Path

import numpy as np


def case(name, a, exact=None):
    a = np.asarray(a, dtype=float)
    ev = np.linalg.eigvals(a)
    out = {
        "name": name,
        "n": a.shape[0],
        "a": [float(x) for x in a.reshape(-1)],
        "numpy_re": [float(x) for x in ev.real],
        "numpy_im": [float(x) for x in ev.imag],
    }
    if exact is not None:
        exact = np.asarray(exact, dtype=complex)
        out["exact_re"] = [float(x) for x in exact.real]
        out["exact_im"] = [float(x) for x in exact.imag]
    return out


def jordan(lam, k):
    j = np.eye(k) * lam
    j += np.diag(np.ones(k - 1), 1)
    return j


def main():
    rng = np.random.default_rng(20261216)
    cases = []
    for n in (8, 20, 60):
        cases.append(case(f"random-{n}", rng.standard_normal((n, n))))
    n = 40
    r = np.arange(n)
    scale = 10.0 ** ((r[:, None] % 5) - (r[None, :] % 4))
    cases.append(case("random-badly-scaled-40", rng.standard_normal((n, n)) * scale))

    # Defective: Jordan blocks J(-0.5, 3), J(2, 2) and a complex pair 0.1 ± 5i, rotated by an
    # orthogonal S, so A = S J Sᵀ has these eigenvalues exactly (up to the rounding of the product).
    j = np.zeros((7, 7))
    j[0:3, 0:3] = jordan(-0.5, 3)
    j[3:5, 3:5] = jordan(2.0, 2)
    j[5:7, 5:7] = [[0.1, 5.0], [-5.0, 0.1]]
    s, _ = np.linalg.qr(rng.standard_normal((7, 7)))
    cases.append(
        case("defective-jordan-7", s @ j @ s.T, [-0.5, -0.5, -0.5, 2, 2, 0.1 + 5j, 0.1 - 5j])
    )

    # Companion matrix of (x+1)(x+2)...(x+6)(x²+4): roots -1..-6, ±2i.
    roots = [-1, -2, -3, -4, -5, -6, 2j, -2j]
    c = np.real(np.poly(roots))
    m = len(c) - 1
    comp = np.zeros((m, m))
    comp[0, :] = -c[1:] / c[0]
    comp[1:, :-1] = np.eye(m - 1)
    cases.append(case("companion-8", comp, roots))

    if len(sys.argv) > 1:
        for f in json.loads(Path(sys.argv[1]).read_text()):
            a = np.array(f["a"], dtype=float).reshape(f["n"], f["n"])
            cases.append(case(f["name"], a))

    out = Path(__file__).resolve().parent.parent / "core/tests/data/eigen_reference.json"
    out.write_text(json.dumps(cases, indent=None) + "\n")
    print(f"wrote {len(cases)} cases to {out}")


if __name__ == "__main__":
    main()
