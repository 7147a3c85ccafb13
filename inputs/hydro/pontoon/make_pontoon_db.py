#!/usr/bin/env python3
"""Offline generator of the single-pontoon hydrodynamic database (floatbridge).

This is an OFFLINE tool: the Rust product never runs Python.  It meshes one
pontoon of the Bjornafjorden-type generic curved floating bridge (reference
paper, Table 2), solves the linear radiation/diffraction problems with
Capytaine 3.0.0 in infinite water depth, and writes WAMIT-style text files:

    pontoon.1    added mass and radiation damping   (non-dimensional, WAMIT)
    pontoon.3    wave excitation, diffraction method (FK + scattering), WAMIT
    pontoon.hst  water-plane hydrostatic stiffness   (non-dimensional, WAMIT)
    pontoon_props.toml   machine readable geometric / hydrostatic properties

Usage (from inputs/hydro/pontoon):
    OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=2 \
    CAPYTAINE_CACHE_DIR=/work/main/inputs/hydro/.cache \
    nice -n 10 ../.venv/bin/python make_pontoon_db.py props
    ...                       make_pontoon_db.py convergence   # mesh study
    ...                       make_pontoon_db.py production    # the database

Geometry (pontoon axes O_P X_P Y_P Z_P, origin at the water-plane centre,
z up): plan = rectangle 22 m (x) x 23 m (y) closed by two half circles of
radius 11 m centred at y = +-11.5 m, i.e. 22 m (x) x 45 m (y) overall; X_P is
along the girder, the 45 m length lies along Y_P.  Vertical walls, flat
bottom, draft 2.58 m.

Index convention of the written files (WAMIT): A(I,J), B(I,J) = force in mode
I due to unit motion in mode J.  In Capytaine's dataset this is
added_mass.sel(influenced_dof=I, radiating_dof=J).  (Capytaine 3.0.0's own
export_wamit_1 writes the indices swapped, which is why we do not use it.)

Time convention: Capytaine uses Re{X e^{-i w t}}, WAMIT uses Re{X e^{+i w t}};
the written excitation is therefore X_wamit = conj(X_capytaine).
"""
import os
import sys
import time
import math
import json

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "2")
os.environ.setdefault("CAPYTAINE_CACHE_DIR",
                      os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".cache"))

import numpy as np

# ---------------------------------------------------------------------------
# Constants (SI for Capytaine; products in tonne/kN/m/s are derived)
# ---------------------------------------------------------------------------
RHO = 1025.0          # kg/m^3  (1.025 t/m^3, paper: Froude scaling with density factor 1.025)
G = 9.81              # m/s^2
DRAFT = 2.58          # m       (paper Table 2)
HALF_B = 11.0         # m       half width along X_P (22 m)  == radius of the end half circles
HALF_RECT = 11.5      # m       half length of the rectangular middle part along Y_P (23 m)
RADIUS = 11.0         # m
ULEN = 1.0            # WAMIT length scale
Z_LID = -0.10         # m       irregular-frequency lid position.  z = -0.01 m was tried
                      #         first and gave spurious wiggles of B33/A33 at 2.0-2.5 rad/s
                      #         (lid panels too close to their free-surface image); -0.1 and
                      #         -0.3 m agree within 1 % and are smooth.

DOF_NAMES = ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]

HERE = os.path.dirname(os.path.abspath(__file__))


# ---------------------------------------------------------------------------
# Analytic water-plane properties
# ---------------------------------------------------------------------------
def analytic_properties():
    a, c, R, T = HALF_B, HALF_RECT, RADIUS, DRAFT
    # Area: rectangle (2a x 2c) + full disc (two half discs)
    A_rect = (2 * a) * (2 * c)
    A_disc = math.pi * R ** 2
    Awp = A_rect + A_disc
    # I_xx = int y^2 dA (roll, about X_P)
    Ixx_rect = (2 * a) * (2 * c) ** 3 / 12.0
    # half disc about its diameter: pi R^4/8, centroid 4R/(3pi) from diameter
    A_half = math.pi * R ** 2 / 2
    yc = 4 * R / (3 * math.pi)
    I_half_own = math.pi * R ** 4 / 8 - A_half * yc ** 2
    Ixx_half = I_half_own + A_half * (c + yc) ** 2
    Ixx = Ixx_rect + 2 * Ixx_half
    # I_yy = int x^2 dA (pitch, about Y_P)
    Iyy_rect = (2 * c) * (2 * a) ** 3 / 12.0
    Iyy_disc = math.pi * R ** 4 / 4
    Iyy = Iyy_rect + Iyy_disc
    vol = Awp * T
    props = dict(
        waterplane_area_m2=Awp, ixx_wp_m4=Ixx, iyy_wp_m4=Iyy, volume_m3=vol,
        z_cob_m=-T / 2.0, draft_m=T,
        displacement_t=RHO / 1000 * vol,
        c33_kN_per_m=RHO / 1000 * G * Awp,
        c44_wp_kNm_per_rad=RHO / 1000 * G * Ixx,
        c55_wp_kNm_per_rad=RHO / 1000 * G * Iyy,
    )
    return props


def print_properties(p):
    tab2 = dict(displacement_t=2.35e3, c33_kN_per_m=8.92e3,
                c44_wp_kNm_per_rad=1.25e6, c55_wp_kNm_per_rad=3.21e5)
    print("Analytic water-plane properties (rho = %.3f t/m3, g = %.2f m/s2)" % (RHO / 1000, G))
    for k in ["waterplane_area_m2", "ixx_wp_m4", "iyy_wp_m4", "volume_m3", "z_cob_m",
              "displacement_t", "c33_kN_per_m", "c44_wp_kNm_per_rad", "c55_wp_kNm_per_rad"]:
        s = "  %-22s = %12.5e" % (k, p[k])
        if k in tab2:
            s += "   (Table 2: %.3e, diff %+.2f %%)" % (tab2[k], 100 * (p[k] / tab2[k] - 1))
        print(s)


# ---------------------------------------------------------------------------
# Mesh: structured quarter mesh (x >= 0, y >= 0) + two reflection symmetries
# ---------------------------------------------------------------------------
STRETCH = 0.0   # 0 = uniform panels (used); 0.5 = half-way to cosine clustering at the edges (tested: only ~0.5 % gain on B33)


def _stretch_end(n, alpha=None):
    """n+1 nodes on [0,1], clustered towards 1 (blend of uniform and half-cosine)."""
    alpha = STRETCH if alpha is None else alpha
    s = np.linspace(0.0, 1.0, n + 1)
    return (1 - alpha) * s + alpha * np.sin(0.5 * np.pi * s)


def _stretch_both(n, alpha=None):
    """n+1 nodes on [0,1], clustered towards both ends (blend of uniform and cosine)."""
    alpha = STRETCH if alpha is None else alpha
    s = np.linspace(0.0, 1.0, n + 1)
    return (1 - alpha) * s + alpha * 0.5 * (1 - np.cos(np.pi * s))


def _plan_quarter(ds, z, nx=None):
    """Quarter of the plan shape (x>=0, y>=0) at height z.

    Returns (vertices, faces) with faces as lists of vertex indices (quads or
    triangles), orientation arbitrary (fixed later).  The rectangle part is a
    uniform nx x ny grid; the quarter disc is a polar grid whose radial nodes
    coincide with the rectangle's nodes on y = HALF_RECT and whose angular
    count is reduced towards the centre (non-conforming ring interfaces are
    harmless for a constant-panel BEM).
    """
    a, c, R = HALF_B, HALF_RECT, RADIUS
    if nx is None:
        nx = max(2, int(math.ceil(a / ds)))
    ny = max(2, int(math.ceil(c / ds)))
    nphi_out = max(2, int(math.ceil(0.5 * math.pi * R / ds)))
    verts, faces = [], []

    def add(p):
        verts.append(p)
        return len(verts) - 1

    # rectangle
    xs = a * _stretch_end(nx)          # dense towards the wall (x = a) / the arc (r = R)
    ys = np.linspace(0, c, ny + 1)
    idx = np.empty((nx + 1, ny + 1), dtype=int)
    for i in range(nx + 1):
        for j in range(ny + 1):
            idx[i, j] = add((xs[i], ys[j], z))
    for i in range(nx):
        for j in range(ny):
            faces.append([idx[i, j], idx[i + 1, j], idx[i + 1, j + 1], idx[i, j + 1]])
    # quarter disc centred (0, c), polar rings r_k = xs[k]
    centre = idx[0, ny]
    prev_nodes = None  # (phis, ids) of ring k
    for k in range(nx):
        r0, r1 = xs[k], xs[k + 1]
        rmid = 0.5 * (r0 + r1)
        n = max(1, min(nphi_out, int(math.ceil(0.5 * math.pi * rmid / ds))))
        if k == nx - 1:
            n = nphi_out
        phis = np.linspace(0, 0.5 * math.pi, n + 1)
        outer = []
        for m, ph in enumerate(phis):
            if m == 0:
                outer.append(idx[k + 1, ny])
            else:
                outer.append(add((r1 * math.cos(ph), c + r1 * math.sin(ph), z)))
        if k == 0:
            for m in range(n):
                faces.append([centre, outer[m], outer[m + 1]])
        else:
            # inner ring nodes at prev phis; build quads using the inner ring
            # of the same angular count (nodes on inner radius, possibly
            # hanging w.r.t. the previous ring)
            inner = []
            pphis, pids = prev_nodes
            for m, ph in enumerate(phis):
                match = np.nonzero(np.abs(pphis - ph) < 1e-9)[0]
                if m == 0:
                    inner.append(idx[k, ny])
                elif len(match):
                    inner.append(pids[match[0]])
                else:
                    inner.append(add((r0 * math.cos(ph), c + r0 * math.sin(ph), z)))
            for m in range(n):
                faces.append([inner[m], outer[m], outer[m + 1], inner[m + 1]])
        prev_nodes = (phis, outer)
    return np.array(verts), faces, dict(nx=nx, ny=ny, nphi=nphi_out)


def _walls_quarter(ds, nxyphi):
    a, c, R, T = HALF_B, HALF_RECT, RADIUS, DRAFT
    ny, nphi = nxyphi["ny"], nxyphi["nphi"]
    nz = max(2, int(math.ceil(T / ds)))
    zs = -T * _stretch_both(nz)        # dense towards the free surface and the bilge corner
    # waterline curve: straight x=a, y in [0,c], then arc
    pts = [(a, y) for y in np.linspace(0, c, ny + 1)]
    pts += [(R * math.cos(ph), c + R * math.sin(ph)) for ph in np.linspace(0, 0.5 * math.pi, nphi + 1)[1:]]
    verts, faces = [], []
    for (x, y) in pts:
        for z in zs:
            verts.append((x, y, z))
    nzv = nz + 1
    for p in range(len(pts) - 1):
        for q in range(nz):
            v0 = p * nzv + q
            faces.append([v0, v0 + 1, v0 + nzv + 1, v0 + nzv])
    return np.array(verts), faces, nz


def _orient(verts, faces, want):
    """Flip faces so that their normal points along `want(center)`."""
    out = []
    for f in faces:
        P = verts[f]
        ctr = P.mean(axis=0)
        if len(f) == 3:
            nrm = np.cross(P[1] - P[0], P[2] - P[0])
        else:
            nrm = np.cross(P[2] - P[0], P[3] - P[1])
        if np.dot(nrm, want(ctr)) < 0:
            f = list(reversed(f))
        out.append(f)
    return out


def _outward_wall_normal(p):
    x, y, _ = p
    if y <= HALF_RECT + 1e-9:
        return np.array([1.0, 0.0, 0.0])
    v = np.array([x, y - HALF_RECT, 0.0])
    return v / np.linalg.norm(v)


def make_quarter_meshes(ds, lid_ds=None):
    """Return (hull_quarter, lid_quarter) as capytaine Mesh objects."""
    import capytaine as cpt
    vb, fb, info = _plan_quarter(ds, -DRAFT)
    fb = _orient(vb, fb, lambda p: np.array([0, 0, -1.0]))
    vw, fw, nz = _walls_quarter(ds, info)
    fw = _orient(vw, fw, _outward_wall_normal)
    verts = np.vstack([vb, vw])
    faces = fb + [[i + len(vb) for i in f] for f in fw]
    hull = cpt.Mesh(verts, faces, name="pontoon_quarter")
    lid_ds = lid_ds if lid_ds is not None else 1.5 * ds
    vl, fl, _ = _plan_quarter(lid_ds, Z_LID)
    fl = _orient(vl, fl, lambda p: np.array([0, 0, -1.0]))
    lid = cpt.Mesh(vl, fl, name="lid_quarter", auto_check=False)
    info["nz"] = nz
    return hull, lid, info


def make_symmetric_body(ds, lid_ds=None, name="pontoon"):
    import capytaine as cpt
    hq, lq, info = make_quarter_meshes(ds, lid_ds)
    hull = cpt.ReflectionSymmetricMesh(cpt.ReflectionSymmetricMesh(hq, plane="xOz"), plane="yOz", name=name)
    lid = cpt.ReflectionSymmetricMesh(cpt.ReflectionSymmetricMesh(lq, plane="xOz"), plane="yOz", name=name + "_lid")
    body = cpt.FloatingBody(mesh=hull, lid_mesh=lid,
                            dofs=cpt.rigid_body_dofs(rotation_center=(0.0, 0.0, 0.0)), name=name)
    return body, info


def make_full_meshes(ds, lid_ds=None):
    """Full (non-symmetric) hull and lid Mesh objects of one pontoon at the origin."""
    hq, lq, info = make_quarter_meshes(ds, lid_ds)
    def full(m):
        h = m.join_meshes(m.mirrored("xOz"))
        return h.join_meshes(h.mirrored("yOz"))
    return full(hq), full(lq), info


def mesh_checks(body):
    """Numerical volume / water-plane checks of the hull mesh."""
    m = body.mesh.merged() if hasattr(body.mesh, "merged") else body.mesh
    n = m.faces_normals
    a = m.faces_areas
    ctr = m.faces_centers
    vol = np.sum(ctr[:, 2] * n[:, 2] * a)   # divergence theorem, normals out of the body (into fluid)
    vol_x = np.sum(ctr[:, 0] * n[:, 0] * a)
    bottom = n[:, 2] < -0.99
    awp = np.sum(a[bottom])
    return dict(nb_hull_faces=m.nb_faces, volume_z=vol, volume_x=vol_x, bottom_area=awp,
                nb_lid_faces=body.lid_mesh.nb_faces if body.lid_mesh is not None else 0)


# ---------------------------------------------------------------------------
# Solving
# ---------------------------------------------------------------------------
BEM_METHOD = "direct"   # direct BIE: A_ij = A_ji to <0.5 % (the indirect one gave 2-5 % on A15/A51)


def solve_frequencies(body, omegas, betas, log=print, dof_order=None, new_solver_every=10):
    """Solve radiation (all dofs) + diffraction (all betas) frequency by frequency.

    keep_details=False so that no potential/pressure arrays are kept, and a
    fresh solver (fresh engine, fresh matrix cache) is created every
    `new_solver_every` frequencies, so memory stays flat.
    Returns an xarray Dataset from capytaine.assemble_dataset.
    """
    import capytaine as cpt
    results = []
    solver = None
    dofs = list(body.dofs) if dof_order is None else dof_order
    t_all = time.time()
    for n, w in enumerate(omegas):
        if solver is None or n % new_solver_every == 0:
            solver = cpt.BEMSolver(engine=cpt.DefaultMatrixEngine(green_function=cpt.Delhommeau()),
                                   method=BEM_METHOD)
        t0 = time.time()
        pbs = [cpt.RadiationProblem(body=body, radiating_dof=d, omega=w, rho=RHO, g=G,
                                    water_depth=np.inf) for d in dofs]
        if 0.0 < w < np.inf:
            pbs += [cpt.DiffractionProblem(body=body, wave_direction=b, omega=w, rho=RHO, g=G,
                                           water_depth=np.inf) for b in betas]
        res = solver.solve_all(pbs, keep_details=False, progress_bar=False)
        results.extend(res)
        log("  omega = %8.4f rad/s  (%3d/%3d)  %6.2f s   [elapsed %7.1f s]"
            % (w, n + 1, len(omegas), time.time() - t0, time.time() - t_all))
        sys.stdout.flush()
    ds = cpt.assemble_dataset(results, hydrostatics=False)
    return ds


# ---------------------------------------------------------------------------
# WAMIT writers
# ---------------------------------------------------------------------------
def k_exp(i, j):
    """WAMIT length exponent for A/B: 3 (trans-trans), 4 (mixed), 5 (rot-rot).
    i, j are 0-based rigid-body dof indices (0..5)."""
    return 3 + (1 if i >= 3 else 0) + (1 if j >= 3 else 0)


def m_exp(i):
    """WAMIT length exponent for excitation: 2 for forces, 3 for moments (i 0-based)."""
    return 2 if i < 3 else 3


def wamit_period(w):
    if w == 0.0:
        return -1.0      # zero frequency = infinite period  -> PER = -1
    if np.isinf(w):
        return 0.0       # infinite frequency = zero period -> PER = 0
    return 2 * math.pi / w


def write_wamit_1(path, omegas, A, B, header, ndof_per_body=6):
    """A, B: arrays (n_omega, N, N) dimensional SI (kg, kg m, kg m^2 ; kg/s ...),
    A[n, i, j] = force in mode i due to motion of mode j (WAMIT A_ij).
    Mode index m (0-based) -> local rigid dof m % 6.
    Order: PER=-1 (w=0), PER=0 (w=inf), then increasing period."""
    N = A.shape[1]
    order = []
    for n, w in enumerate(omegas):
        if w == 0.0:
            order.append((0, -1.0, n))
        elif np.isinf(w):
            order.append((1, 0.0, n))
        else:
            order.append((2, 2 * math.pi / w, n))
    order.sort()
    with open(path, "w") as f:
        # NB: WAMIT numeric files have no header; a reader must skip lines
        # starting with '#'.  Keep the header in the README instead.
        for grp, per, n in order:
            w = omegas[n]
            for i in range(N):
                for j in range(N):
                    k = k_exp(i % ndof_per_body, j % ndof_per_body)
                    a = A[n, i, j] / (RHO * ULEN ** k)
                    if grp == 2:
                        b = B[n, i, j] / (RHO * w * ULEN ** k)
                        f.write("%14.6E %5d %5d %14.6E %14.6E\n" % (per, i + 1, j + 1, a, b))
                    else:
                        f.write("%14.6E %5d %5d %14.6E\n" % (per, i + 1, j + 1, a))


def write_wamit_3(path, omegas, betas_deg, X_cap, ndof_per_body=6):
    """X_cap: (n_omega, n_beta, N) complex, Capytaine convention (e^{-iwt}),
    dimensional SI per unit wave amplitude (N/m, N m/m).
    Written: X_wamit = conj(X_cap) / (rho g A ULEN^m), A = 1 m, phase in degrees,
    periods increasing, headings increasing."""
    N = X_cap.shape[2]
    per = 2 * math.pi / np.asarray(omegas)
    order = np.argsort(per)
    with open(path, "w") as f:
        for n in order:
            for b, beta in enumerate(betas_deg):
                for i in range(N):
                    mm = m_exp(i % ndof_per_body)
                    x = np.conj(X_cap[n, b, i]) / (RHO * G * 1.0 * ULEN ** mm)
                    f.write("%14.6E %10.4f %5d %14.6E %10.4f %14.6E %14.6E\n"
                            % (per[n], beta, i + 1, abs(x), math.degrees(np.angle(x)), x.real, x.imag))


def write_wamit_hst(path, C):
    """C: 6x6 dimensional SI (N/m, N, N m).  C_bar = C / (rho g ULEN^k), k = 2 for
    (3,3), 3 for (3,4),(3,5),(4,3),(5,3), 4 for (4..6,4..6)."""
    with open(path, "w") as f:
        for i in range(6):
            for j in range(6):
                k = (2 if i < 3 else 3) + (0 if j < 3 else 1)        # 33 -> 2, 34 -> 3, 44 -> 4
                f.write("%5d %5d %14.6E\n" % (i + 1, j + 1, C[i, j] / (RHO * G * ULEN ** k)))


# ---------------------------------------------------------------------------
# Helpers on the dataset
# ---------------------------------------------------------------------------
def dataset_arrays(ds, dof_order, betas_rad=None):
    A = ds["added_mass"].sel(influenced_dof=dof_order, radiating_dof=dof_order).transpose(
        "omega", "influenced_dof", "radiating_dof").values
    B = ds["radiation_damping"].sel(influenced_dof=dof_order, radiating_dof=dof_order).transpose(
        "omega", "influenced_dof", "radiating_dof").values
    om = ds["omega"].values
    out = dict(omega=om, A=A, B=B)
    if "excitation_force" in ds:
        fin = np.isfinite(ds["omega"].values) & (ds["omega"].values > 0)
        X = ds["excitation_force"].isel(omega=np.nonzero(fin)[0]).sel(influenced_dof=dof_order).transpose(
            "omega", "wave_direction", "influenced_dof")
        out["X_omega"] = X["omega"].values
        out["X"] = X.values
        out["beta"] = X["wave_direction"].values
    return out


def haskind_damping_check(omega, betas_rad, X_cap_w):
    """Deep-water energy relation B_jj = k w / (4 pi rho g^2) * int_0^2pi |X_j|^2 dbeta.
    betas must be uniform over the full circle (trapezoid = periodic rule)."""
    k = omega ** 2 / G
    dbeta = 2 * math.pi / len(betas_rad)
    integ = np.sum(np.abs(X_cap_w) ** 2, axis=0) * dbeta
    return k * omega / (4 * math.pi * RHO * G ** 2) * integ


# ---------------------------------------------------------------------------
# Frequency grids
# ---------------------------------------------------------------------------
def production_omegas():
    w = np.concatenate([np.arange(0.10, 0.40 - 1e-9, 0.05),
                        np.arange(0.40, 2.00 - 1e-9, 0.02),
                        np.arange(2.00, 3.00 + 1e-9, 0.05)])
    return np.round(w, 6)


TABLE_PERIODS = [4.0, 5.0, 6.0, 7.0, 7.9, 10.0, 12.0]


def interp_at_periods(omega, values, periods=TABLE_PERIODS):
    """Linear interpolation in omega of values(omega) (finite omegas only)."""
    m = np.isfinite(omega) & (omega > 0)
    o = omega[m]
    s = np.argsort(o)
    return np.array([np.interp(2 * math.pi / T, o[s], values[m][s]) for T in periods])


# ---------------------------------------------------------------------------
# Modes
# ---------------------------------------------------------------------------
def run_convergence(ds_list, omegas, betas_deg):
    rows = []
    for dsz in ds_list:
        body, info = make_symmetric_body(dsz)
        chk = mesh_checks(body)
        print("mesh ds=%.2f m: %d hull panels, %d lid panels, info=%s, volume=%.2f (analytic %.2f)"
              % (dsz, chk["nb_hull_faces"], chk["nb_lid_faces"], info, chk["volume_z"],
                 analytic_properties()["volume_m3"]))
        t0 = time.time()
        ds = solve_frequencies(body, omegas, np.radians(betas_deg))
        dt = time.time() - t0
        arr = dataset_arrays(ds, DOF_NAMES)
        ib90 = int(np.argmin(np.abs(arr["beta"] - math.pi / 2)))
        ib0 = int(np.argmin(np.abs(arr["beta"])))
        rows.append(dict(
            ds=dsz, nb_hull=chk["nb_hull_faces"], nb_lid=chk["nb_lid_faces"], time_s=dt,
            time_per_freq=dt / len(omegas),
            omega=list(arr["omega"]),
            A33=list(arr["A"][:, 2, 2] / 1000), B33=list(arr["B"][:, 2, 2] / 1000),
            A44=list(arr["A"][:, 3, 3] / 1000), A22=list(arr["A"][:, 1, 1] / 1000),
            B22=list(arr["B"][:, 1, 1] / 1000),
            X3_90=list(np.abs(arr["X"][:, ib90, 2]) / 1000),
            X3_0=list(np.abs(arr["X"][:, ib0, 2]) / 1000),
        ))
        print("  time %.1f s (%.2f s/frequency)" % (dt, dt / len(omegas)))
    with open(os.path.join(HERE, "convergence.json"), "w") as f:
        json.dump(rows, f, indent=1)
    # table
    lines = []
    for q in ["A33", "B33", "A44", "X3_90", "A22"]:
        lines.append("\n%s" % q)
        hdr = "omega  " + "  ".join("N=%-6d" % r["nb_hull"] for r in rows)
        hdr += "  " + "  ".join("d%d-%d[%%]" % (rows[i]["nb_hull"], rows[-1]["nb_hull"]) for i in range(len(rows) - 1))
        lines.append(hdr)
        for n, w in enumerate(rows[0]["omega"]):
            vals = [r[q][n] for r in rows]
            s = "%5.2f  " % w + "  ".join("%9.4g" % v for v in vals)
            s += "  " + "  ".join("%8.2f" % (100 * (vals[i] / vals[-1] - 1)) for i in range(len(vals) - 1))
            lines.append(s)
    txt = "\n".join(lines)
    print(txt)
    with open(os.path.join(HERE, "convergence.txt"), "w") as f:
        f.write(txt + "\n")


def run_production(dsz, betas_deg):
    props = analytic_properties()
    print_properties(props)
    body, info = make_symmetric_body(dsz)
    chk = mesh_checks(body)
    print("production mesh ds=%.2f m: %d hull panels, %d lid panels, %s" %
          (dsz, chk["nb_hull_faces"], chk["nb_lid_faces"], info))
    omegas = production_omegas()
    all_w = np.concatenate([[0.0], omegas, [np.inf]])
    t0 = time.time()
    ds = solve_frequencies(body, all_w, np.radians(betas_deg))
    dt = time.time() - t0
    print("total solve time %.1f s for %d frequencies (%.2f s/frequency)" % (dt, len(all_w), dt / len(all_w)))
    arr = dataset_arrays(ds, DOF_NAMES)
    # symmetric -> check
    om = arr["omega"]
    write_wamit_1(os.path.join(HERE, "pontoon.1"), om, arr["A"], arr["B"], header=None)
    write_wamit_3(os.path.join(HERE, "pontoon.3"), arr["X_omega"], np.degrees(arr["beta"]), arr["X"])
    C = np.zeros((6, 6))
    C[2, 2] = RHO * G * props["waterplane_area_m2"]
    C[3, 3] = RHO * G * props["ixx_wp_m4"]
    C[4, 4] = RHO * G * props["iyy_wp_m4"]
    write_wamit_hst(os.path.join(HERE, "pontoon.hst"), C)
    write_props_toml(props)
    # Save a compact npz for the README / checks (git-ignored? small: keep)
    np.savez_compressed(os.path.join(HERE, "pontoon_raw.npz"), omega=om, A=arr["A"], B=arr["B"],
                        X_omega=arr["X_omega"], beta=arr["beta"], X=arr["X"])
    checks(arr, props)
    summary = dict(ds=dsz, nb_hull=chk["nb_hull_faces"], nb_lid=chk["nb_lid_faces"], time_s=dt,
                   n_freq=len(all_w), n_beta=len(betas_deg), info=info, mesh_volume=chk["volume_z"])
    with open(os.path.join(HERE, "production_summary.json"), "w") as f:
        json.dump(summary, f, indent=1, default=float)


def checks(arr, props):
    om, A, B, Xo, X, beta = arr["omega"], arr["A"], arr["B"], arr["X_omega"], arr["X"], arr["beta"]
    print("\nSymmetry checks: max |A - A^T| / max|A| = %.2e ; max |B - B^T|/max|B| = %.2e" % (
        np.max(np.abs(A - A.transpose(0, 2, 1))) / np.max(np.abs(A)),
        np.max(np.abs(B - B.transpose(0, 2, 1))) / np.max(np.abs(B))))
    # low-frequency heave excitation
    n = int(np.argmin(Xo))
    xw = np.conj(X[n, :, 2])
    print("Heave excitation at w=%.3f: |X3|/(rho g Awp) = %.4f ... %.4f, phase(WAMIT) = %.2f ... %.2f deg"
          % (Xo[n], np.min(np.abs(xw)) / (RHO * G * props["waterplane_area_m2"]),
             np.max(np.abs(xw)) / (RHO * G * props["waterplane_area_m2"]),
             np.min(np.degrees(np.angle(xw))), np.max(np.degrees(np.angle(xw)))))
    # Haskind / energy check
    print("Energy (Haskind-type) check B_jj(from |X|^2) / B_jj(radiation):")
    for w_target in [0.4, 0.6, 0.8, 1.0, 1.2, 1.5, 2.0, 2.5]:
        nX = int(np.argmin(np.abs(Xo - w_target)))
        nA = int(np.argmin(np.abs(om - Xo[nX])))
        Bh = haskind_damping_check(Xo[nX], beta, X[nX])
        print("  w=%.2f " % Xo[nX] + " ".join("%s:%.4f" % (DOF_NAMES[j], Bh[j] / B[nA, j, j]) if B[nA, j, j] > 1e-6 * np.max(B[nA]) else "%s:  -   " % DOF_NAMES[j] for j in range(6)))
    # Table at periods
    print("\nValues at table periods (tonne, kN s/m, tonne m^2):")
    print("  T[s]   " + "  ".join("%10s" % s for s in ["A33", "B33", "A22", "B22", "A44", "B44", "A11", "A55"]))
    vals = {}
    for name, arrv in [("A33", A[:, 2, 2]), ("B33", B[:, 2, 2]), ("A22", A[:, 1, 1]), ("B22", B[:, 1, 1]),
                       ("A44", A[:, 3, 3]), ("B44", B[:, 3, 3]), ("A11", A[:, 0, 0]), ("A55", A[:, 4, 4])]:
        vals[name] = interp_at_periods(om, arrv / 1000)
    for t, T in enumerate(TABLE_PERIODS):
        print("  %5.1f  " % T + "  ".join("%10.4g" % vals[k][t] for k in vals))
    for lab, w in [("w=0", 0.0), ("w=inf", np.inf)]:
        n = int(np.nonzero(om == w)[0][0]) if np.any(om == w) else None
        if n is not None:
            print("  %s: A33=%.4g t  A22=%.4g t  A11=%.4g t  A44=%.4g t m2  A55=%.4g  A66=%.4g" % (
                lab, A[n, 2, 2] / 1000, A[n, 1, 1] / 1000, A[n, 0, 0] / 1000, A[n, 3, 3] / 1000,
                A[n, 4, 4] / 1000, A[n, 5, 5] / 1000))


def write_props_toml(p):
    src_a = "analytic, make_pontoon_db.py (plan: 22 m x 23 m rectangle + two R = 11 m half circles, paper Table 2 / sec. 2)"
    with open(os.path.join(HERE, "pontoon_props.toml"), "w") as f:
        f.write("# Single pontoon hydrostatic / geometric properties, pontoon axes (O_P at water-plane centre, z up).\n")
        f.write("# Units: m, tonne, s (rho in t/m^3). Generated by make_pontoon_db.py.\n\n")
        f.write("draft_m = %.6f\n" % p["draft_m"])
        f.write("draft_source = \"paper Table 2 (2.58 m, final draft including ballast)\"\n")
        f.write("volume_m3 = %.6f\n" % p["volume_m3"])
        f.write("volume_source = \"%s; = waterplane_area * draft (vertical walls)\"\n" % src_a)
        f.write("z_cob_m = %.6f\n" % p["z_cob_m"])
        f.write("z_cob_source = \"-draft/2 (vertical walls, flat bottom), relative to MWL\"\n")
        f.write("waterplane_area_m2 = %.6f\n" % p["waterplane_area_m2"])
        f.write("waterplane_area_source = \"%s\"\n" % src_a)
        f.write("ixx_wp_m4 = %.6f\n" % p["ixx_wp_m4"])
        f.write("ixx_wp_source = \"%s; integral of y^2 over the water plane (roll about X_P)\"\n" % src_a)
        f.write("iyy_wp_m4 = %.6f\n" % p["iyy_wp_m4"])
        f.write("iyy_wp_source = \"%s; integral of x^2 over the water plane (pitch about Y_P)\"\n" % src_a)
        f.write("rho = %.4f\n" % (RHO / 1000))
        f.write("rho_source = \"paper sec. 2: Froude scaling with water density factor 1.025 (t/m^3)\"\n")
        f.write("g = %.4f\n" % G)
        f.write("g_source = \"brief (9.81 m/s^2)\"\n")
        f.write("displacement_t = %.6f\n" % p["displacement_t"])
        f.write("displacement_source = \"rho * volume_m3 (paper Table 2: 2.35E+03 t)\"\n")


def main():
    mode = sys.argv[1] if len(sys.argv) > 1 else "props"
    if mode == "props":
        print_properties(analytic_properties())
        for dsz in [float(a) for a in sys.argv[2:]] or [1.5, 1.0, 0.7, 0.5]:
            body, info = make_symmetric_body(dsz)
            print(dsz, mesh_checks(body), info)
    elif mode == "convergence":
        dss = [float(a) for a in sys.argv[2:]] or [1.5, 1.0, 0.7, 0.5]
        omegas = np.array([0.4, 0.6, 0.8, 1.0, 1.2, 1.4, 1.7, 2.0, 2.5])
        run_convergence(dss, omegas, np.arange(0, 360, 15.0))
    elif mode == "production":
        dsz = float(sys.argv[2]) if len(sys.argv) > 2 else 0.7
        dbeta = float(sys.argv[3]) if len(sys.argv) > 3 else 7.5
        run_production(dsz, np.arange(0, 360 - 1e-9, dbeta))
    else:
        raise SystemExit("unknown mode " + mode)


if __name__ == "__main__":
    main()
