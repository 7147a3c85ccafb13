//! Hydrodynamic interaction between the pontoons, computed for any layout at any frequency from
//! the single pontoon's far field: Kagemoto & Yue's (1986) exact interaction theory with
//! diffraction transfer matrices (DTM) obtained from the isolated body's BEM solution (the route
//! of McNatt, Venugopal & Forehand 2015), propagating modes only, deep water.
//!
//! # Method
//! Outside its escribed circle (radius 25.04 m) every wave field of one pontoon is a sum of
//! cylindrical waves e^{kz} [a_n J_n(kr) + b_n H⁽¹⁾_n(kr)] e^{inθ} (local polar angle θ from the
//! pontoon's x axis). The isolated body is characterised per frequency by
//! - R (6 × N): the outgoing coefficients radiated by unit displacement in each mode,
//! - the DTM (N × N): outgoing coefficients scattered from each incoming partial wave,
//! - F (6 × N): the force of each incoming partial wave on the fixed body,
//!
//! with N = 2M + 1 terms. These come from the direct-method Capytaine solution of the single
//! pontoon by Green's second identity on the hull, b_m = (ik/2)∫_S (φ ∂ψ/∂n − ψ ∂φ/∂n) dS with
//! ψ = e^{kz} J_m(kr) e^{−imθ} (exact for the propagating part, no Kochin-function constants), and
//! Fourier transforms over 64 headings (`inputs/hydro/interaction/`). Graf's addition theorem
//! moves the outgoing waves of body l into regular waves about body j ([`system::translation`]);
//! the array's outgoing coefficients then solve one linear system of P·N unknowns per frequency
//! ([`system::ArraySolution`]). The results are the inter-pontoon blocks and the interaction change
//! of the diagonal blocks of A(ω), B(ω), and the interaction part of the excitation; the isolated
//! parts stay those of the pontoon's own database, so that the single-body limit is exact.
//!
//! # Why this method
//! - The spacing is 99–135 m between neighbours for 45 m long pontoons, i.e. kL = 3.6–27 at
//!   0.6–1.4 rad/s while the body spans ka ≈ 1–5: the plane-wave (Simon 1982) and wide-spacing
//!   (McIver & Evans 1984) approximations need kL ≫ 1 and L ≫ body size, and their error is of
//!   order (a/L) and 1/(kL) for the neighbour pairs, several per cent of the cross terms. The
//!   exact interaction theory has no spacing error as long as the escribed circles of two bodies
//!   do not overlap (L > 2·25.04 m, always true here) and the evanescent near field of a body is
//!   negligible at the next one (it decays like 1/(kL)² and is below 10⁻³ of the propagating wave
//!   at 99 m for ω ≥ 0.4 rad/s); the only approximation is the truncation at |n| ≤ M.
//! - The DTM is computed once per frequency for one body; any layout (the `pontoon_layout`
//!   calibration) then costs one small dense solve, and the frequency can be chosen freely, so the
//!   far-pair phases (d·2ω/g per rad/s) are never aliased, unlike a database on a fixed grid.
//!
//! # Truncation and accuracy
//! M = ⌈k·25.04 + 8⌉ (at most 31): the partial waves above M are smaller than J_M(k·25 m) ≲ 10⁻⁶
//! of the leading ones. The single-body data are smooth in ω (their phases are referred to the
//! body's own centre) and are interpolated linearly on a 0.02 rad/s grid. Measured against a
//! direct 8-body BEM solution on the same mesh at frequencies between the grid points, see
//! `tests/hydro/interaction.rs` and `validation/interaction.md`.
//!
//! # Limits
//! - Deep water (k = ω²/g). The excitation uses this k even where the bridge analysis changes the
//!   wave number (Doppler shift by a current); the interaction correction is then approximate.
//! - Outside the far-field data (0.1–2.5 rad/s) the interaction is zero; between 2.3 and 2.5
//!   rad/s it is tapered linearly to zero, so A(ω), B(ω) stay continuous. Periods below 2.5 s
//!   carry no energy in the paper's sea states.
//! - The ω → 0 and ω → ∞ limits are those of the isolated body: at ω → ∞ the interaction
//!   vanishes (the coupled BEM gives 0.3 % on the collective heave added mass), and the ω → 0
//!   limit is not used by the analyses (the modal analysis and the time domain use A(ω) at
//!   finite ω and A∞).
//!
//! # Conventions
//! Internally Capytaine's: time factor e^{−iωt}, SI units (kg, N, m, s), potentials as in
//! `inputs/hydro/interaction/make_interaction_data.py`. [`crate::hydro::PontoonHydro`] converts to
//! the crate's (e^{+iωt}: X = conj(X_capytaine); t, kN) and moves the local pontoon-axes modes to
//! the girder node DOFs with each pontoon's link.

pub mod bessel;
pub mod farfield;
pub mod reference;
pub mod system;

pub use farfield::{FarField, FarFieldFrame};
pub use system::{ArrayBody, ArraySolution};

/// Weight of the interaction at ω near the top of the far-field data `omega_max`: 1 up to
/// `omega_max − 0.2`, then linear to 0 (see the module documentation).
pub fn taper(omega: f64, omega_max: f64) -> f64 {
    ((omega_max - omega) / 0.2).clamp(0.0, 1.0)
}
