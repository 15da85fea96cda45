#!/usr/bin/env python3
"""Peers of `amdm solve` on the paper's rocket: cone alpha = 1/4 (beta = 3/4),
free-free, lambda2 = 0, the first three Omega = sqrt(lambda1).

Two independent computations of the same eigenvalues of Eq. (17),

    (p phi'')'' - lambda1 q phi = 0,   p = (1 - beta eta)^4,  q = (1 - beta eta)^2,

with free ends (p phi'' = 0 and (p phi'')' = 0 at eta = 0 and eta = 1):

  flint   the power series of docs/method.md §2 in exact rationals (python-flint
          fmpq_poly in lambda1), the determinant D_n of the two free end
          conditions at eta = 1, divided by lambda1^2 (the rigid modes), its
          roots by Arb (complex_roots); n grows by a quarter until the first
          three roots agree to digits + 3 between two orders.  Nothing is
          proved about the truncation: it is the plain series.
  mpmath  shooting: the first-order system (phi, phi', p phi'', (p phi'')')
          integrated from eta = 0 to 1 by mpmath.odefun (Taylor series at the
          working precision) for the two free starts, the 2x2 determinant of
          the end conditions solved by the secant method from amdm's value
          rounded to 4 significant digits.  It proves nothing.

Each run is one whole process; its CPU (user) time comes from getrusage of
the child, like benches/scaling.sh.  The digits of each peer are compared with
amdm's certified enclosures (`amdm solve --digits D`).

Usage: benches/peers/run.sh [DIGITS ...]      (installs the peers itself)
       peers.py worker METHOD DIGITS          (one computation; prints Omegas)
"""
import os
import re
import resource
import subprocess
import sys
import time
from fractions import Fraction

BETA = Fraction(3, 4)
MODES = 3


def flint_omegas(digits):
    """The first MODES Omegas from the exact series, as decimal strings."""
    import flint

    lam = flint.fmpq_poly([0, 1])
    b = flint.fmpq(BETA.numerator, BETA.denominator)
    # coefficients of p = (1 - b eta)^4 and q = (1 - b eta)^2 in eta
    p = [flint.fmpq(1), -4 * b, 6 * b**2, -4 * b**3, b**4]
    q = [flint.fmpq(1), -2 * b, b**2]

    def basis(start, n):
        # eta^j coefficient of (p phi'')'' = lambda1 q phi (docs/method.md M3
        # at lambda2 = 0) gives C_{j+4}; a free end at 0 has C_2 = C_3 = 0.
        c = [flint.fmpq_poly([0])] * n
        c[start] = flint.fmpq_poly([1])
        for j in range(n - 4):
            rhs = flint.fmpq_poly([0])
            for k, qk in enumerate(q):
                if j - k >= 0 and c[j - k] != 0:
                    rhs += qk * c[j - k]
            rhs = rhs * lam
            acc = flint.fmpq_poly([0])
            for k in range(1, len(p)):
                m = j + 4 - k
                if m >= 2 and c[m] != 0:
                    acc += p[k] * (m * (m - 1)) * c[m]
            # (j+2)(j+1) [p_0 (j+4)(j+3) C_{j+4} + acc] = rhs
            c[j + 4] = (rhs / ((j + 2) * (j + 1)) - acc) / ((j + 4) * (j + 3))
        return c

    def end_rows(c):
        d2 = sum((c[m] * (m * (m - 1)) for m in range(2, len(c))), flint.fmpq_poly([0]))
        d3 = sum((c[m] * (m * (m - 1) * (m - 2)) for m in range(3, len(c))), flint.fmpq_poly([0]))
        return d2, d3

    def roots(n):
        a2, a3 = end_rows(basis(0, n))
        b2, b3 = end_rows(basis(1, n))
        # p(1) != 0, so the free end at 1 is phi''(1) = phi'''(1) = 0
        det = a2 * b3 - a3 * b2
        det = det // (lam * lam)
        flint.ctx.dps = digits + 10
        found = []
        for r in det.complex_roots():
            z = r[0] if isinstance(r, tuple) else r
            if z.imag == 0 and z.real > 0:
                found.append(z.real)
        found.sort(key=lambda x: float(x))
        return [x.sqrt() for x in found[:MODES]]

    def agree(xs, ys):
        if len(xs) < MODES or len(ys) < MODES:
            return False
        tol = flint.arb(10) ** (-(digits + 3))
        return all(float(abs(x - y) / y) < float(tol) for x, y in zip(xs, ys))

    n = 60
    prev = roots(n)
    while True:
        n += n // 4
        cur = roots(n)
        if agree(prev, cur):
            flint.ctx.dps = digits + 5
            return n, [x.str(digits + 5, radius=False) for x in cur]
        prev = cur


def mpmath_omegas(digits, guesses):
    """The first MODES Omegas by shooting, as decimal strings."""
    import mpmath as mp

    mp.mp.dps = digits + 10
    beta = mp.mpf(BETA.numerator) / BETA.denominator

    def det(lam1):
        def rhs(eta, y):
            s = 1 - beta * eta
            return [y[1], y[2] / s**4, y[3], lam1 * s**2 * y[0]]

        ends = []
        for y0 in ([1, 0, 0, 0], [0, 1, 0, 0]):
            y = mp.odefun(rhs, 0, [mp.mpf(v) for v in y0])(1)
            ends.append((y[2], y[3]))
        return ends[0][0] * ends[1][1] - ends[0][1] * ends[1][0]

    out = []
    for g in guesses:
        lam1 = mp.findroot(det, mp.mpf(g) ** 2, solver="secant", tol=mp.mpf(10) ** (-2 * digits - 4))
        out.append(mp.nstr(mp.sqrt(lam1), digits + 5))
    return out


def amdm_enclosures(binary, digits):
    """amdm's certified Omega enclosures (lo, hi) as Fractions, and its CPU time."""
    out, cpu = child([binary, "solve", "--digits", str(digits)])
    encl = []
    for line in out.splitlines():
        m = re.search(r"certified: Ω ∈ \[([0-9.eE+-]+), ([0-9.eE+-]+)\]", line)
        if m:
            encl.append((Fraction(m.group(1)), Fraction(m.group(2))))
    if len(encl) < MODES:
        sys.exit(f"peers: amdm printed fewer than {MODES} certified modes:\n{out}")
    return encl[:MODES], cpu


def child(argv, timeout=None):
    """Runs argv as a whole process; returns its stdout and its CPU (user) seconds."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime
    done = subprocess.run(argv, capture_output=True, text=True, timeout=timeout)
    after = resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(argv)} failed ({done.returncode}): {done.stderr.strip()}")
    return done.stdout, after - before


def agreed_digits(value, lo, hi):
    """Significant digits of value that the enclosure [lo, hi] confirms."""
    v = Fraction(value)
    if lo <= v <= hi:
        err = hi - lo
    else:
        err = max(abs(v - lo), abs(v - hi))
    if err == 0:
        return 99
    rel = err / abs(v)
    d = 0
    while rel < Fraction(1, 10 ** (d + 1)):
        d += 1
    return d


def main():
    if len(sys.argv) >= 4 and sys.argv[1] == "worker":
        method, digits = sys.argv[2], int(sys.argv[3])
        if method == "flint":
            n, om = flint_omegas(digits)
            print(f"n = {n}")
        else:
            om = mpmath_omegas(digits, sys.argv[4:])
        print("\n".join(om))
        return
    binary = os.environ.get("AMDM", "target/release/amdm")
    timeout = float(os.environ.get("PEER_TIMEOUT", "600"))
    digits_list = [int(a) for a in sys.argv[1:]] or [20, 100, 300]
    print(f"# cone α = 1/4, free–free, λ2 = 0, {MODES} modes; CPU (user) s, whole process")
    print("digits,method,seconds,ratio_to_amdm,min_digits_agreeing,note")
    for digits in digits_list:
        encl, t_amdm = amdm_enclosures(binary, digits)
        print(f"{digits},amdm,{t_amdm:.2f},1.0,{digits},certified", flush=True)
        guesses = [f"{float(lo):.4g}" for lo, _ in encl]
        for method in ("flint", "mpmath"):
            argv = [sys.executable, __file__, "worker", method, str(digits)]
            if method == "mpmath":
                argv += guesses
            start = time.time()
            try:
                out, t = child(argv, timeout)
            except subprocess.TimeoutExpired:
                print(f"{digits},{method},>{timeout:.0f},>{timeout / max(t_amdm, 1e-3):.0f},,"
                      f"not finished in {timeout:.0f} s wall", flush=True)
                continue
            lines = out.split()
            note = ""
            if method == "flint":
                note = " ".join(lines[:3])
                lines = lines[3:]
            agree = min(agreed_digits(v, lo, hi) for v, (lo, hi) in zip(lines, encl))
            wall = time.time() - start
            print(f"{digits},{method},{t:.2f},{t / max(t_amdm, 1e-3):.1f},{agree},"
                  f"{note + '; ' if note else ''}wall {wall:.1f} s", flush=True)


if __name__ == "__main__":
    main()
