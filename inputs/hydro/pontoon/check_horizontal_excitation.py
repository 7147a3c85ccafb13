"""Offline check of the database's end-on sway excitation (validation/horizontal_response.md, section 5).

Prints, for waves along Y_P (beta = 90 deg, the 45 m length), the database's |X_y| against the
Froude-Krylov force of the incident wave alone, |F_FK| = rho g (1 - exp(-kT)) |int_Awp exp(iky) dA|
(vertical walls, flat bottom, deep water), and the long-wave (G. I. Taylor) inertia force
omega^2 (rho V + A22). Needs numpy only; reads pontoon_raw.npz (SI units, per metre of amplitude).

    python3 check_horizontal_excitation.py
"""
import numpy as np

RHO, G, T = 1025.0, 9.81, 2.58

d = np.load("pontoon_raw.npz")
w, beta, X, A, om = d["X_omega"], d["beta"], d["X"], d["A"], d["omega"]
ib = int(np.argmin(abs(beta - np.pi / 2)))
# Water plane: 22 m (x) x 23 m (y) rectangle with half circles of radius 11 m at y = +-11.5 m.
xs, ys = np.linspace(-11, 11, 221), np.linspace(-22.5, 22.5, 451)
xg, yg = np.meshgrid(xs, ys)
da = (xs[1] - xs[0]) * (ys[1] - ys[0])
inside = (abs(yg) <= 11.5) | ((abs(yg) - 11.5) ** 2 + xg**2 <= 121.0)
volume = inside.sum() * da * T
print("omega [rad/s]  lambda [m]  |X_y| [kN/m]  |F_FK| [kN/m]  ratio  Taylor [kN/m]")
for i in range(0, len(w), 6):
    k = w[i] ** 2 / G
    fk = RHO * G * (1 - np.exp(-k * T)) * abs((np.exp(1j * k * yg) * inside).sum() * da)
    taylor = (RHO * volume + np.interp(w[i], om, A[:, 1, 1])) * w[i] ** 2
    x = abs(X[i, ib, 1])
    print(f"{w[i]:12.2f} {2 * np.pi / k:11.0f} {x / 1e3:13.0f} {fk / 1e3:14.0f} {x / fk:6.2f} {taylor / 1e3:14.0f}")
