#!/usr/bin/env python3
"""Offline generator of the COUPLED 8-pontoon hydrodynamic database (floatbridge).

OFFLINE tool only (the Rust product never runs Python).  The eight pontoons
of the bridge are solved together with Capytaine 3.0.0 (infinite depth), so
that hydrodynamic interaction between pontoons is included:

    bridge8.1   48 x 48 added mass / damping, WAMIT non-dimensional
    bridge8.3   48 excitation values per (period, heading), WAMIT non-dim.

Axes and modes:
  * global earth-fixed axes O_E X_E Y_E Z_E (origin mid-bridge at MWL, z up);
  * mode index m = 6*(p-1) + d (1-based), p = pontoon 1..8 (order of
    pontoon_positions.csv), d = 1..6 = surge, sway, heave, roll, pitch, yaw
    along / about the GLOBAL X, Y, Z axes, rotations about the pontoon's own
    water-plane centre (x_p, y_p, 0).  (This differs from WAMIT's multi-body
    default, where each body's modes are in its own rotated body axes.)
  * wave direction theta = propagation direction measured counter-clockwise
    from global +X; excitation phase is referenced to the incident wave
    elevation at the GLOBAL origin (so the phase lag of each pontoon's
    position is already included; do NOT apply exp(-i k x.e) again).

Uses the mirror symmetry of the layout about the global Y_E Z_E plane (x -> -x:
pontoon 9-p is the mirror of pontoon p) to halve the BEM cost; the hull of
every pontoon is the same mesh as in ../pontoon (make_pontoon_db.py), coarser.

Usage (from inputs/hydro/coupled):
    OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=2 CAPYTAINE_CACHE_DIR=../.cache \
    nice -n 10 ../.venv/bin/python make_coupled_db.py run [ds] [lid_ds]
    ...                         make_coupled_db.py timing [ds] [lid_ds]
"""
import os
import sys
import time
import math
import json
import csv

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "pontoon"))
os.environ.setdefault("CAPYTAINE_CACHE_DIR", os.path.join(HERE, "..", ".cache"))

import numpy as np
import make_pontoon_db as mp          # geometry, constants, WAMIT writers
from make_pontoon_db import RHO, G, DOF_NAMES

NB = 8


def read_positions():
    rows = []
    with open(os.path.join(HERE, "pontoon_positions.csv")) as f:
        for r in csv.DictReader(f):
            rows.append(dict(p=int(r["pontoon"]), x=float(r["x_m"]), y=float(r["y_m"]),
                             h=float(r["heading_deg"])))
    rows.sort(key=lambda r: r["p"])
    assert [r["p"] for r in rows] == list(range(1, NB + 1))
    return rows


def check_mirror_symmetry(pos, tol=1e-3):
    for r in pos:
        q = pos[NB - r["p"]]  # pontoon 9-p
        if not (abs(q["x"] + r["x"]) < tol and abs(q["y"] - r["y"]) < tol and abs(q["h"] + r["h"]) < 1e-4):
            return False
    return True


def place(mesh, x, y, h_deg):
    c, s = math.cos(math.radians(h_deg)), math.sin(math.radians(h_deg))
    R = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    return mesh.rotated_with_matrix(R).translated((x, y, 0.0))


def rigid_dof_arrays(centers, owner, pos):
    """48 dofs as (nb_faces, 3) arrays on the merged hull mesh (global axes)."""
    dofs = {}
    E = np.eye(3)
    for r in pos:
        p = r["p"]
        mask = (owner == p)[:, None]
        c = np.array([r["x"], r["y"], 0.0])
        for d in range(3):
            dofs["p%d__%s" % (p, DOF_NAMES[d])] = np.where(mask, np.tile(E[d], (len(owner), 1)), 0.0)
        for d in range(3):
            mot = np.cross(E[d], centers - c)
            dofs["p%d__%s" % (p, DOF_NAMES[3 + d])] = np.where(mask, mot, 0.0)
    return dofs


def build_system(ds, lid_ds, pos, use_symmetry=True):
    import capytaine as cpt
    hull1, lid1, info = mp.make_full_meshes(ds, lid_ds)
    if use_symmetry:
        assert check_mirror_symmetry(pos), "layout is not mirror symmetric about x = 0"
        right = [r for r in pos if r["x"] > 0]          # pontoons 5..8; mirrors are 4..1
        h_half = [place(hull1, r["x"], r["y"], r["h"]) for r in right]
        l_half = [place(lid1, r["x"], r["y"], r["h"]) for r in right]
        hh = h_half[0].join_meshes(*h_half[1:])
        lh = l_half[0].join_meshes(*l_half[1:])
        hull = cpt.ReflectionSymmetricMesh(hh, plane="yOz", name="bridge8")
        lid = cpt.ReflectionSymmetricMesh(lh, plane="yOz", name="bridge8_lid")
        nper = hull1.nb_faces
        owner_half = np.concatenate([[r["p"]] * nper for r in right])
        owner_mirror = np.array([NB + 1 - p for p in owner_half])
        owner = np.concatenate([owner_half, owner_mirror])
    else:
        hs = [place(hull1, r["x"], r["y"], r["h"]) for r in pos]
        ls = [place(lid1, r["x"], r["y"], r["h"]) for r in pos]
        hull = hs[0].join_meshes(*hs[1:])
        lid = ls[0].join_meshes(*ls[1:])
        owner = np.concatenate([[r["p"]] * hull1.nb_faces for r in pos])
    centers = hull.merged().faces_centers if use_symmetry else hull.faces_centers
    # sanity: owner assignment by proximity
    for r in pos:
        m = owner == r["p"]
        d = np.hypot(centers[m, 0] - r["x"], centers[m, 1] - r["y"])
        assert d.max() < 23.0, ("owner mismatch", r, d.max())
    dofs = rigid_dof_arrays(centers, owner, pos)
    body = cpt.FloatingBody(mesh=hull, lid_mesh=lid, dofs=dofs, name="bridge8")
    order = ["p%d__%s" % (p, d) for p in range(1, NB + 1) for d in DOF_NAMES]
    return body, order, dict(per_pontoon_hull=hull1.nb_faces, per_pontoon_lid=lid1.nb_faces,
                             total=body.mesh_including_lid.nb_faces, info=info)


def coupled_omegas():
    w = np.concatenate([np.arange(0.2, 0.6 - 1e-9, 0.1),
                        np.arange(0.6, 1.6 + 1e-9, 0.04),
                        np.arange(1.7, 2.0 + 1e-9, 0.1)])
    # Upper limit 2.0 rad/s (T >= 3.14 s): with the coarse per-pontoon mesh
    # (ds = 1.5 m) the single-body check against the fine mesh is within ~2 %
    # up to 2.0 rad/s but breaks down at 2.2-2.5 rad/s (see README).
    return np.round(w, 6)


def isolated(ds, lid_ds, omegas, betas):
    body, info = mp.make_symmetric_body(ds, lid_ds)
    dsx = mp.solve_frequencies(body, omegas, betas)
    return mp.dataset_arrays(dsx, DOF_NAMES)


def main():
    mode = sys.argv[1] if len(sys.argv) > 1 else "timing"
    ds = float(sys.argv[2]) if len(sys.argv) > 2 else 1.5
    lid_ds = float(sys.argv[3]) if len(sys.argv) > 3 else 2.0 * ds
    pos = read_positions()
    print("positions:", pos)
    print("mirror symmetric about x=0:", check_mirror_symmetry(pos))
    body, order, minfo = build_system(ds, lid_ds, pos)
    print("mesh:", minfo)
    betas_deg = np.arange(0.0, 360.0 - 1e-9, 15.0)
    if mode == "extra_headings":
        # Second pass: diffraction only, at the 7.5-degree offsets (7.5, 22.5, ..., 352.5),
        # so that the merged bridge8.3 has a 7.5-degree grid that contains the paper's
        # theta = -67.5 deg (= 292.5 deg) and -90 deg (= 270 deg) exactly.
        import capytaine as cpt
        extra = np.arange(7.5, 360.0, 15.0)
        raw = dict(np.load(os.path.join(HERE, "bridge8_raw.npz")))
        omegas = raw["X_omega"]
        res = []
        t0 = time.time()
        for n, w in enumerate(omegas):
            solver = cpt.BEMSolver(engine=cpt.DefaultMatrixEngine(green_function=cpt.Delhommeau()),
                                   method=mp.BEM_METHOD)
            t1 = time.time()
            pbs = [cpt.DiffractionProblem(body=body, wave_direction=b, omega=w, rho=RHO, g=G,
                                          water_depth=np.inf) for b in np.radians(extra)]
            res.extend(solver.solve_all(pbs, keep_details=False, progress_bar=False))
            print("  omega = %8.4f rad/s  (%3d/%3d)  %6.2f s   [elapsed %7.1f s]"
                  % (w, n + 1, len(omegas), time.time() - t1, time.time() - t0), flush=True)
        dx = cpt.assemble_dataset(res, hydrostatics=False)
        Xe = dx["excitation_force"].sel(influenced_dof=order).transpose(
            "omega", "wave_direction", "influenced_dof")
        assert np.allclose(Xe["omega"].values, omegas)
        beta = np.concatenate([raw["beta"], Xe["wave_direction"].values])
        X = np.concatenate([raw["X"], Xe.values], axis=1)
        s = np.argsort(beta)
        raw["beta"], raw["X"] = beta[s], X[:, s, :]
        np.savez_compressed(os.path.join(HERE, "bridge8_raw.npz"), **raw)
        mp.write_wamit_3(os.path.join(HERE, "bridge8.3"), omegas, np.degrees(raw["beta"]), raw["X"])
        print("extra headings pass: %.1f s for %d frequencies; bridge8.3 now has %d headings"
              % (time.time() - t0, len(omegas), len(beta)))
        return
    if mode == "timing":
        mp.solve_frequencies(body, [1.0], np.radians(betas_deg[:2]), dof_order=order)
        return
    omegas = coupled_omegas()
    all_w = np.concatenate([[0.0], omegas, [np.inf]])
    t0 = time.time()
    dsx = mp.solve_frequencies(body, all_w, np.radians(betas_deg), dof_order=order, new_solver_every=1)
    dt = time.time() - t0
    print("total coupled solve %.1f s for %d frequencies (%.1f s/frequency)" % (dt, len(all_w), dt / len(all_w)))
    arr = mp.dataset_arrays(dsx, order)
    mp.write_wamit_1(os.path.join(HERE, "bridge8.1"), arr["omega"], arr["A"], arr["B"], header=None)
    mp.write_wamit_3(os.path.join(HERE, "bridge8.3"), arr["X_omega"], np.degrees(arr["beta"]), arr["X"])
    np.savez_compressed(os.path.join(HERE, "bridge8_raw.npz"), **arr)
    # isolated pontoon, same mesh, same frequencies -> interaction effect only
    t1 = time.time()
    iso = isolated(ds, lid_ds, all_w, np.radians(betas_deg))
    dti = time.time() - t1
    np.savez_compressed(os.path.join(HERE, "isolated_same_mesh_raw.npz"), **iso)
    report(arr, iso, minfo, dt, dti, len(all_w))


def report(arr, iso, minfo, dt, dti, nfreq):
    om, A, B = arr["omega"], arr["A"], arr["B"]
    A = np.asarray(A); B = np.asarray(B)
    print("\nsymmetry: max|A-A^T|/max|A| = %.2e, max|B-B^T|/max|B| = %.2e" % (
        np.max(np.abs(A - A.transpose(0, 2, 1))) / np.max(np.abs(A)),
        np.max(np.abs(B - B.transpose(0, 2, 1))) / np.max(np.abs(B))))
    p4 = 6 * 3
    heave = [6 * p + 2 for p in range(NB)]
    coll = A[:, heave][:, :, heave].sum(axis=(1, 2)) / NB
    collB = B[:, heave][:, :, heave].sum(axis=(1, 2)) / NB
    res = {}
    for name, v in [("A33_p4", A[:, p4 + 2, p4 + 2]), ("B33_p4", B[:, p4 + 2, p4 + 2]),
                    ("A22_p4", A[:, p4 + 1, p4 + 1]), ("B22_p4", B[:, p4 + 1, p4 + 1]),
                    ("A44_p4", A[:, p4 + 3, p4 + 3]), ("A33_coll", coll), ("B33_coll", collB),
                    ("A33_iso", iso["A"][:, 2, 2]), ("B33_iso", iso["B"][:, 2, 2]),
                    ("A22_iso", iso["A"][:, 1, 1]), ("B22_iso", iso["B"][:, 1, 1]),
                    ("A44_iso", iso["A"][:, 3, 3])]:
        res[name] = mp.interp_at_periods(om, v / 1000)
    keys = list(res)
    print("\nAt table periods (tonne, kN s/m, tonne m^2); coupled (global axes) vs isolated (same mesh):")
    print("  T[s]  " + " ".join("%10s" % k for k in keys))
    for t, T in enumerate(mp.TABLE_PERIODS):
        print("  %5.1f " % T + " ".join("%10.4g" % res[k][t] for k in keys))
    for lab, w in [("w=0", 0.0), ("w=inf", np.inf)]:
        n = np.nonzero(om == w)[0]
        if len(n):
            n = n[0]
            print("  %s: A33_p4=%.4g coll=%.4g iso=%.4g" % (lab, A[n, p4 + 2, p4 + 2] / 1000, coll[n] / 1000,
                                                         iso["A"][n, 2, 2] / 1000))
    out = dict(minfo=minfo, time_s=dt, n_freq=nfreq, time_per_freq=dt / nfreq, iso_time_s=dti,
               table={k: list(map(float, res[k])) for k in keys}, periods=mp.TABLE_PERIODS)
    with open(os.path.join(HERE, "coupled_summary.json"), "w") as f:
        json.dump(out, f, indent=1, default=str)


if __name__ == "__main__":
    main()
