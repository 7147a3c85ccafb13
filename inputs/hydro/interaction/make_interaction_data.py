#!/usr/bin/env python3
"""Offline generator of the single-pontoon FAR-FIELD data (cylindrical-wave coefficients) used
by floatbridge's interaction model (src/hydro/interaction), and of the DIRECT 8-body reference
solutions at spot frequencies.  OFFLINE tool only: the Rust product never runs Python.

Environment: ../pontoon/requirements.txt (Capytaine 3.0.0).  Raw outputs stay outside git
(BEMCACHE, default /work/bemcache); only the compact JSON files are committed.

Usage (from inputs/hydro/interaction):
  OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 nice -n 19 PY make_interaction_data.py farfield DS LID_DS TAG
  OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 nice -n 19 PY make_interaction_data.py direct W1 W2 ...

Conventions of the written files (Capytaine's, e^{-iωt}; SI units, rho = 1025 kg/m^3, g = 9.81):
  * pontoon axes (x along the 22 m beam = girder tangent, y along the 45 m length, z up),
    origin at the water-plane centre; polar angle theta from +x, r = sqrt(x^2 + y^2);
  * every potential outside the pontoon's escribed circle (r > 25.04 m), propagating part only:
        phi = e^{kz} sum_n [ a_n J_n(kr) + b_n H^(1)_n(kr) ] e^{i n theta}
    (a: regular/incoming, b: outgoing; deep water, k = omega^2/g);
  * R[d][n]:  b_n radiated by unit DISPLACEMENT amplitude in mode d (surge..yaw about the origin);
  * DTM[n][m]: b_n = sum_m DTM[n][m] a_m for the scattered wave of the fixed body;
  * F[d][m]:  force (N, N m) in mode d on the fixed body due to the incoming partial wave with a_m = 1
    (Froude-Krylov + diffraction, Capytaine's excitation force);
  * A, B: isolated 6x6 added mass [kg, kg m, kg m^2] and damping [N s/m ...], A[i][j] = force i / motion j.
  Coefficients are obtained by Green's second identity on the hull (no Kochin asymptotics):
        b_m = (i k / 2) * int_S (phi dpsi/dn - psi dphi/dn) dS,   psi = e^{kz} J_m(kr) e^{-i m theta},
  n out of the body, phi from the DIRECT boundary-integral solution (potential on the hull).
  The plane wave of heading beta is phi_0 = -i g/omega e^{kz} e^{ik(x cos b + y sin b)}, i.e.
  a_m(beta) = (-i g/omega) i^m e^{-i m beta}; DTM and F are Fourier transforms over 64 headings.
"""
import os, sys, time, json, math
import numpy as np
from scipy.special import jv, jvp

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "pontoon"))
sys.path.insert(0, os.path.join(HERE, "..", "coupled"))
BEMCACHE = os.environ.get("BEMCACHE", "/work/bemcache")
os.environ.setdefault("CAPYTAINE_CACHE_DIR", os.path.join(BEMCACHE, "cache"))
import make_pontoon_db as mp
from make_pontoon_db import RHO, G, DOF_NAMES

R_ESCRIBED = math.hypot(11.0, 22.5)   # m, radius of the circle enclosing the pontoon
N_BETA = 64
M_CAP = 31                          # |m| < N_BETA / 2


def truncation(k):
    return int(min(M_CAP, math.ceil(k * R_ESCRIBED + 8)))


def farfield_omegas():
    if os.environ.get("FF_OMEGAS"):   # testing only
        return np.array([float(v) for v in os.environ["FF_OMEGAS"].split(",")])
    w = np.concatenate([np.arange(0.10, 0.40 - 1e-9, 0.05), np.arange(0.40, 2.0 + 1e-9, 0.02),
                        np.arange(2.05, 2.5 + 1e-9, 0.05)])
    return np.round(w, 6)


def hull_faces(body):
    m = body.mesh_including_lid.merged()
    c, n, a = m.faces_centers, m.faces_normals, m.faces_areas
    lid = (np.abs(c[:, 2] - mp.Z_LID) < 1e-6) & (np.abs(n[:, 2]) > 0.9)
    return ~lid, c, n, a


def cyl_coeffs(k, M, c, n, a, phi, dphi):
    """b_m, m = -M..M, of an outgoing potential from its hull values (Green's identity)."""
    x, y, z = c.T
    r = np.hypot(x, y); th = np.arctan2(y, x); ez = np.exp(k * z)
    out = np.zeros((2 * M + 1,) + phi.shape[1:], complex)
    for i, m in enumerate(range(-M, M + 1)):
        e = np.exp(-1j * m * th)
        psi = ez * jv(m, k * r) * e
        gr = ez * k * jvp(m, k * r) * e
        gt = ez * (-1j) * k * 0.5 * (jv(m - 1, k * r) + jv(m + 1, k * r)) * e   # (1/r) d/dtheta
        psin = (np.cos(th) * gr - np.sin(th) * gt) * n[:, 0] + (np.sin(th) * gr + np.cos(th) * gt) * n[:, 1] \
            + k * psi * n[:, 2]
        w = (a * psin)[:, None] if phi.ndim == 2 else a * psin
        v = (a * psi)[:, None] if phi.ndim == 2 else a * psi
        out[i] = 0.5j * k * np.sum(phi * w - dphi * v, axis=0)
    return out


def farfield(ds, lid_ds, tag):
    import capytaine as cpt
    body, info = mp.make_symmetric_body(ds, lid_ds)
    hull, c, n, a = hull_faces(body)
    c, n, a = c[hull], n[hull], a[hull]
    betas = np.arange(N_BETA) * 2 * math.pi / N_BETA
    out = dict(tag=tag, ds=ds, lid_ds=lid_ds, hull_panels=int(hull.sum()), n_beta=N_BETA, rho=RHO, g=G,
               convention="capytaine e^{-i omega t}; see make_interaction_data.py", frequencies=[])
    t_all = time.time()
    for iw, w in enumerate(farfield_omegas()):
        t0 = time.time()
        solver = cpt.BEMSolver(engine=cpt.DefaultMatrixEngine(green_function=cpt.Delhommeau()), method="direct")
        k = w * w / G
        M = truncation(k)
        rad = [cpt.RadiationProblem(body=body, radiating_dof=d, omega=w, rho=RHO, g=G, water_depth=np.inf)
               for d in DOF_NAMES]
        dif = [cpt.DiffractionProblem(body=body, wave_direction=b, omega=w, rho=RHO, g=G, water_depth=np.inf)
               for b in betas]
        res = solver.solve_all(rad + dif, keep_details=True, progress_bar=False)
        rr, rd = res[:6], res[6:]
        if iw == 0:   # face order check: the diffraction boundary condition from the incident wave
            x, y, z = c.T
            p0 = -1j * G / w * np.exp(k * z) * np.exp(1j * k * (x * np.cos(betas[1]) + y * np.sin(betas[1])))
            bc = -p0 * (1j * k * np.cos(betas[1]) * n[:, 0] + 1j * k * np.sin(betas[1]) * n[:, 1] + k * n[:, 2])
            err = np.max(np.abs(bc - dif[1].boundary_condition[hull])) / np.max(np.abs(bc))
            assert err < 1e-10, ("hull face order", err)
        phi_r = np.stack([r.potential[hull] for r in rr], 1)
        dphi_r = np.stack([p.boundary_condition[hull] for p in rad], 1)
        R = cyl_coeffs(k, M, c, n, a, phi_r, dphi_r).T                       # (6, 2M+1)
        phi_d = np.stack([r.potential[hull] for r in rd], 1)
        dphi_d = np.stack([p.boundary_condition[hull] for p in dif], 1)
        bD = cyl_coeffs(k, M, c, n, a, phi_d, dphi_d)                        # (2M+1, n_beta)
        from capytaine.bem.airy_waves import froude_krylov_force
        fk = [froude_krylov_force(p) for p in dif]                          # incident-wave part
        X = np.array([[r.forces[d] + f[d] for d in DOF_NAMES] for r, f in zip(rd, fk)])   # (n_beta, 6)
        A = np.array([[r.added_masses[di] for r in rr] for di in DOF_NAMES])   # A[i][j]: force i, motion j
        B = np.array([[r.radiation_dampings[di] for r in rr] for di in DOF_NAMES])
        ms = np.arange(-M, M + 1)
        amp = (-1j * G / w) * (1j ** ms)                                      # a_m / e^{-i m beta}
        ft = np.exp(1j * np.outer(betas, ms)) / N_BETA                       # (n_beta, 2M+1)
        DTM = (bD @ ft) / amp[None, :]
        F = (X.T @ ft) / amp[None, :]
        S = np.eye(2 * M + 1) + 2 * DTM
        unit = float(np.max(np.abs(S.conj().T @ S - np.eye(2 * M + 1))))
        b_energy = 2 * RHO * np.sum(np.abs(R) ** 2, axis=1) / (w * k)
        fr = dict(omega=float(w), k=k, M=M, A=A.tolist(), B=B.tolist(),
                  R=[[r.real, r.imag] for r in R.flatten()], DTM=[[d.real, d.imag] for d in DTM.flatten()],
                  F=[[f.real, f.imag] for f in F.flatten()],
                  check=dict(unitarity=unit, energy_ratio=(b_energy / np.diag(B)).tolist()))
        out["frequencies"].append(compact(fr))
        print("  omega %.3f M %2d unitarity %.1e energy %s  %.1f s [%.0f s]" % (
            w, M, unit, np.round(b_energy / np.diag(B), 4), time.time() - t0, time.time() - t_all), flush=True)
    out["time_s"] = time.time() - t_all
    write_json(os.path.join(HERE, "farfield_%s.json" % tag), out)


def compact(fr, rel=1e-7):
    """Zero the coefficients below rel x the largest of their array (Bessel-small high orders), so
    that the committed file stays small; the dropped terms are below the BEM's own accuracy."""
    for key in ("R", "DTM", "F"):
        v = np.array(fr[key])
        tol = rel * np.max(np.hypot(v[:, 0], v[:, 1]))
        v[np.hypot(v[:, 0], v[:, 1]) < tol] = 0.0
        fr[key] = [[float("%.6g" % a) if a != 0 else 0, float("%.6g" % b) if b != 0 else 0] for a, b in v]
    return fr


def write_json(path, obj):
    def rnd(v):
        if isinstance(v, float):
            return float("%.7g" % v)
        if isinstance(v, list):
            return [rnd(x) for x in v]
        if isinstance(v, dict):
            return {k: rnd(x) for k, x in v.items()}
        return v
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(rnd(obj), f, separators=(",", ":"))
    os.replace(tmp, path)


def direct(omegas):
    import capytaine as cpt
    import make_coupled_db as mc
    pos = mc.read_positions()
    body, order, minfo = mc.build_system(1.5, 3.0, pos)
    betas = np.radians([270.0, 292.5])
    path = os.path.join(HERE, "direct_spot.json")
    out = json.load(open(path)) if os.path.exists(path) else dict(
        mesh=dict(ds=1.5, lid_ds=3.0, total_panels=int(minfo["total"])), positions=pos,
        convention="capytaine e^{-i omega t}, SI, global axes, dofs 6(p-1)+d, excitation phase at the global origin",
        headings_deg=[270.0, 292.5], frequencies=[])
    for w in omegas:
        t0 = time.time()
        dsx = mp.solve_frequencies(body, [w], betas, dof_order=order, new_solver_every=1)
        arr = mp.dataset_arrays(dsx, order)
        X = arr["X"][0]
        out["frequencies"] = [f for f in out["frequencies"] if abs(f["omega"] - w) > 1e-9]
        out["frequencies"].append(dict(omega=float(w), A=arr["A"][0].tolist(), B=arr["B"][0].tolist(),
                                       X=[[[v.real, v.imag] for v in row] for row in X],
                                       time_s=time.time() - t0))
        out["frequencies"].sort(key=lambda f: f["omega"])
        write_json(path, out)
        np.savez_compressed(os.path.join(BEMCACHE, "direct_%.3f.npz" % w), **arr)
        print("direct omega %.3f: %.1f s" % (w, time.time() - t0), flush=True)


if __name__ == "__main__":
    if sys.argv[1] == "farfield":
        farfield(float(sys.argv[2]), float(sys.argv[3]), sys.argv[4])
    elif sys.argv[1] == "compact":      # re-compact an existing file
        d = json.load(open(sys.argv[2]))
        d["frequencies"] = [compact(f) for f in d["frequencies"]]
        write_json(sys.argv[2], d)
    elif sys.argv[1] == "direct":
        direct([float(v) for v in sys.argv[2:]])
    else:
        raise SystemExit(__doc__)
