"""Mesh convergence of the end-on sway excitation (validation/horizontal_response.md, section 5).

The production convergence study (convergence.txt) has the heave excitation but not the sway
force of waves along Y_P (beta = 90 deg), which drives the horizontal response of test 532.
This solves only the diffraction problems at beta = 90 deg for the frequencies around test 532's
spectral peak, on three meshes (ds = 1.0, 0.7 = production, 0.5 m), and prints |X_y| = |FK +
diffraction| per metre of amplitude with the change against the finest mesh, beside the
committed database (pontoon_raw.npz). Same mesh builder and solver settings as
make_pontoon_db.py.

    ../.venv/bin/python convergence_sway.py > convergence_sway.txt
"""
import time

import numpy as np

import make_pontoon_db as db

OMEGAS = [0.64, 0.76, 0.88, 1.00, 1.12, 1.24, 1.36]
MESHES = [1.0, 0.7, 0.5]


def sway_force(body, omega, solver):
    import capytaine as cpt
    from capytaine.bem.airy_waves import froude_krylov_force
    pb = cpt.DiffractionProblem(body=body, wave_direction=np.pi / 2, omega=omega, rho=db.RHO, g=db.G,
                                water_depth=np.inf)
    res = solver.solve(pb, keep_details=False)
    fk = froude_krylov_force(pb)["Sway"]
    return abs(fk + res.forces["Sway"]), abs(fk)


def main():
    import capytaine as cpt
    raw = np.load("pontoon_raw.npz")
    ib = int(np.argmin(abs(raw["beta"] - np.pi / 2)))
    committed = [abs(np.interp(w, raw["X_omega"], raw["X"][:, ib, 1].real)
                     + 1j * np.interp(w, raw["X_omega"], raw["X"][:, ib, 1].imag)) for w in OMEGAS]
    table = {}
    for ds in MESHES:
        body, _ = db.make_symmetric_body(ds)
        solver = cpt.BEMSolver(engine=cpt.DefaultMatrixEngine(green_function=cpt.Delhommeau()),
                               method=db.BEM_METHOD)
        t0 = time.time()
        table[ds] = [sway_force(body, w, solver) for w in OMEGAS]
        print("# ds = %.2f m: %d panels, %.0f s" % (ds, body.mesh.nb_faces, time.time() - t0), flush=True)
    print("omega [rad/s]  " + "  ".join("|X_y| ds=%.1f [kN/m]" % ds for ds in MESHES)
          + "  " + "  ".join("d%.1f-0.5 [%%]" % ds for ds in MESHES[:-1])
          + "  database [kN/m]  |F_FK| [kN/m]")
    for n, w in enumerate(OMEGAS):
        vals = [table[ds][n][0] for ds in MESHES]
        line = "%13.2f  " % w + "  ".join("%20.1f" % (v / 1e3) for v in vals)
        line += "  " + "  ".join("%13.2f" % (100 * (v / vals[-1] - 1)) for v in vals[:-1])
        line += "  %15.1f  %13.1f" % (committed[n] / 1e3, table[MESHES[-1]][n][1] / 1e3)
        print(line)


if __name__ == "__main__":
    main()
