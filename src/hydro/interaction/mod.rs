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
//! The data hold M = ⌈k·25.04 + 8⌉ (at most 31) orders; the model uses ⌈k·25.04 + 6⌉
//! ([`truncation`]): the partial waves above are below J_M(k·25 m) ≈ 10⁻⁴ of the leading ones. The single-body data are smooth in ω (their phases are referred to the
//! body's own centre) and are interpolated linearly on a 0.02 rad/s grid. Measured against a
//! direct 8-body BEM solution on the same mesh at frequencies between the grid points, see
//! `tests/hydro/interaction.rs` and `validation/interaction.md`.
//!
//! # Limits
//! - Deep water (k = ω²/g). The excitation uses this k even where the bridge analysis changes the
//!   wave number (Doppler shift by a current); the interaction correction is then approximate.
//! - Outside 0.1–2.0 rad/s ([`OMEGA_MAX`]) the interaction is zero; between 1.8 and 2.0 rad/s it
//!   is tapered linearly to zero, so A(ω), B(ω) stay continuous. Periods below 3.1 s carry no
//!   energy in the paper's sea states, and the far-field mesh is not accurate there.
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

/// Highest frequency at which the interaction is applied [rad/s]: the per-pontoon mesh of the
/// far field (ds = 1.5 m) is accurate to ~2 % up to 2.0 rad/s only (its energy check falls to
/// 0.8–0.9 in heave above), and the wave spectra of the paper carry no energy there.
pub const OMEGA_MAX: f64 = 2.0;

/// Width of the linear taper below [`OMEGA_MAX`] [rad/s].
pub const TAPER: f64 = 0.2;

/// Weight of the interaction at ω: 1 up to `omega_max − TAPER`, then linear to 0 at `omega_max`
/// (the smaller of [`OMEGA_MAX`] and the top of the data), so A(ω), B(ω) stay continuous.
pub fn taper(omega: f64, omega_max: f64) -> f64 {
    ((omega_max.min(OMEGA_MAX) - omega) / TAPER).clamp(0.0, 1.0)
}

/// Truncation order used at wave number k [rad/m]: ⌈k·25.04 m + 6⌉, at most the data's order.
/// The partial waves above it are below J_M(k·25 m) ≈ 10⁻⁴ of the leading ones at the body's
/// edge, and less at the centre; measured effect on the spot comparison < 0.01 % of the diagonal.
pub fn truncation(k: f64, data_order: usize) -> usize {
    ((k * 25.04 + 6.0).ceil() as usize).min(data_order)
}
