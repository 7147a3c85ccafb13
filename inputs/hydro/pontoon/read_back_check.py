#!/usr/bin/env python3
"""Read the written WAMIT files back (independently of the solver run), re-dimensionalise
them and print dimensional values at the reference periods.  Offline check only.

    ../.venv/bin/python read_back_check.py pontoon.1 pontoon.3 [mode_offset]
    ../.venv/bin/python read_back_check.py ../coupled/bridge8.1 ../coupled/bridge8.3 18

Units printed: tonne, kN s/m, tonne m^2, kN/m.
rho = 1.025 t/m^3, g = 9.81 m/s^2, ULEN = 1 m.
"""
import sys
import math
import numpy as np

RHO_T = 1.025
G = 9.81
PERIODS = [4.0, 5.0, 6.0, 7.0, 7.9, 10.0, 12.0]


def kexp(i, j):  # 1-based modes, multi-body aware
    return 3 + (1 if (i - 1) % 6 >= 3 else 0) + (1 if (j - 1) % 6 >= 3 else 0)


def read_1(path):
    rows = {}
    for line in open(path):
        t = line.split()
        if not t or t[0].startswith("#"):
            continue
        per, i, j = float(t[0]), int(t[1]), int(t[2])
        a = float(t[3])
        b = float(t[4]) if len(t) > 4 else 0.0
        rows.setdefault(per, {})[(i, j)] = (a, b)
    return rows


def dim_AB(rows, per, i, j):
    a, b = rows[per][(i, j)]
    k = kexp(i, j)
    w = 0.0 if per < 0 else (math.inf if per == 0 else 2 * math.pi / per)
    A = a * RHO_T                      # ULEN = 1 -> L^k = 1
    B = b * RHO_T * w if np.isfinite(w) else 0.0
    return A, B


def interp(rows, i, j, T):
    pers = sorted(p for p in rows if p > 0)
    w = np.array([2 * math.pi / p for p in pers])
    A = np.array([dim_AB(rows, p, i, j)[0] for p in pers])
    B = np.array([dim_AB(rows, p, i, j)[1] for p in pers])
    s = np.argsort(w)
    wt = 2 * math.pi / T
    return np.interp(wt, w[s], A[s]), np.interp(wt, w[s], B[s])


def read_3(path):
    out = {}
    for line in open(path):
        t = line.split()
        if not t:
            continue
        per, beta, i = float(t[0]), float(t[1]), int(t[2])
        re, im = float(t[5]), float(t[6])
        out[(per, beta, i)] = complex(re, im)
    return out


def main():
    f1, f3 = sys.argv[1], sys.argv[2]
    off = int(sys.argv[3]) if len(sys.argv) > 3 else 0
    rows = read_1(f1)
    print("%s: %d periods (incl. PER=-1: %s, PER=0: %s), %d (i,j) terms per period" % (
        f1, len(rows), -1.0 in rows, 0.0 in rows, len(next(iter(rows.values())))))
    hdr = ["A33", "B33", "A22", "B22", "A44", "B44", "A11", "B11", "A55"]
    pairs = [(3, 3), (3, 3), (2, 2), (2, 2), (4, 4), (4, 4), (1, 1), (1, 1), (5, 5)]
    print("  T[s]  " + " ".join("%10s" % h for h in hdr))
    for T in PERIODS:
        vals = []
        for h, (i, j) in zip(hdr, pairs):
            A, B = interp(rows, i + off, j + off, T)
            vals.append(A if h[0] == "A" else B)
        print("  %5.1f " % T + " ".join("%10.4g" % v for v in vals))
    for per, lab in [(-1.0, "w=0 (PER=-1)"), (0.0, "w=inf (PER=0)")]:
        if per in rows:
            print("  %s: " % lab + " ".join("A%d%d=%.4g" % (i, i, dim_AB(rows, per, i + off, i + off)[0])
                                           for i in range(1, 7)))
    X = read_3(f3)
    pers = sorted(set(k[0] for k in X))
    betas = sorted(set(k[1] for k in X))
    nmod = max(k[2] for k in X)
    print("%s: %d periods, %d headings, %d modes" % (f3, len(pers), len(betas), nmod))
    # low-frequency heave excitation (dimensional kN/m) at the longest period
    p = pers[-1]
    for b in [0.0, 90.0]:
        if b in betas:
            x = X[(p, b, 3 + off)] * RHO_T * G
            print("  T=%.2f s beta=%g: X3 = %.4g kN/m, phase %.2f deg (WAMIT e^{+iwt})" % (
                p, b, abs(x), math.degrees(np.angle(x))))


if __name__ == "__main__":
    main()
