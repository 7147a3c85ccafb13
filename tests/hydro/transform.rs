//! Rotation to global axes, reference-point shift, relative heading and wave phase.

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use crate::support::hydro as s;
use floatbridge::C64;
use floatbridge::frames::{body_rotation, rigid_offset};
use floatbridge::hydro::BodyPose;
use floatbridge::hydro::transform::{
    global_excitation, relative_heading, rotate_matrix, rotate_vector, shift_matrix, shift_vector, wave_phase,
};
use floatbridge::waves::{Depth, wave_number};
use nalgebra::{DMatrix, DVector, Vector3, Vector6};

const G: f64 = 9.81;

/// A symmetric positive definite 12x12 (two bodies) test matrix with inter-body coupling.
fn spd(n: usize) -> DMatrix<f64> {
    let m = DMatrix::from_fn(n, n, |i, j| ((i * 13 + j * 7) as f64).sin() + if i == j { 3.0 } else { 0.0 });
    &m * m.transpose()
}

fn cvec(n: usize) -> DVector<C64> {
    DVector::from_fn(n, |i, _| C64::new((i as f64 + 1.0).cos(), (2.0 * i as f64).sin()))
}

fn sorted_eigs(m: &DMatrix<f64>) -> Vec<f64> {
    let mut e: Vec<f64> = m.clone().symmetric_eigen().eigenvalues.iter().copied().collect();
    e.sort_by(f64::total_cmp);
    e
}

#[test]
fn rotation_by_a_full_turn_is_the_identity() {
    let m = spd(12);
    let r = rotate_matrix(&m, &[TAU, -TAU]).unwrap();
    assert!((&r - &m).amax() < 1e-12 * m.amax());
    let x = cvec(12);
    assert!((rotate_vector(&x, &[TAU, 2.0 * TAU]).unwrap() - &x).camax() < 1e-12);
}

#[test]
fn rotations_compose() {
    let m = spd(12);
    let (a, b) = ([0.3, -1.1], [2.0, 0.45]);
    let twice = rotate_matrix(&rotate_matrix(&m, &a).unwrap(), &b).unwrap();
    let once = rotate_matrix(&m, &[a[0] + b[0], a[1] + b[1]]).unwrap();
    assert!((&twice - &once).amax() < 1e-12 * m.amax());
    let x = cvec(12);
    let twice = rotate_vector(&rotate_vector(&x, &a).unwrap(), &b).unwrap();
    assert!((twice - rotate_vector(&x, &[a[0] + b[0], a[1] + b[1]]).unwrap()).camax() < 1e-12);
}

#[test]
fn rotation_keeps_symmetry_and_eigenvalues() {
    let m = spd(12);
    let r = rotate_matrix(&m, &[0.7, -2.3]).unwrap();
    assert!((&r - r.transpose()).amax() < 1e-12 * m.amax());
    for (x, y) in sorted_eigs(&r).iter().zip(sorted_eigs(&m)) {
        assert!((x - y).abs() < 1e-10 * m.amax());
    }
}

#[test]
fn rotation_by_90_degrees_maps_body_axes_to_global_axes() {
    // Body x along global +Y: a body surge force is a global +Y force, a body sway force a
    // global −X force, a body roll moment a global +Y moment.
    let t = body_rotation(FRAC_PI_2);
    let g = t * Vector6::new(1.0, 2.0, 3.0, 4.0, 5.0, 6.0);
    let expect = Vector6::new(-2.0, 1.0, 3.0, -5.0, 4.0, 6.0);
    assert!((g - expect).amax() < 1e-15);
}

#[test]
fn shift_and_back_is_the_identity_and_keeps_symmetry() {
    let m = spd(12);
    let r = [Vector3::new(0.5, -1.2, -6.6), Vector3::new(3.0, 0.2, 1.0)];
    let minus = [-r[0], -r[1]];
    let shifted = shift_matrix(&m, &r).unwrap();
    assert!((&shifted - shifted.transpose()).amax() < 1e-12 * shifted.amax());
    assert!((&shifted - &m).amax() > 1.0, "the shift changes the matrix");
    assert!((shift_matrix(&shifted, &minus).unwrap() - &m).amax() < 1e-11 * m.amax());
    let x = cvec(12);
    assert!((shift_vector(&shift_vector(&x, &r).unwrap(), &minus).unwrap() - &x).camax() < 1e-12);
    // A positive definite matrix stays positive definite (T_r is invertible).
    assert!(sorted_eigs(&shifted)[0] > 0.0);
}

#[test]
fn shift_follows_rigid_body_kinematics_and_statics() {
    // P is h below N: r = P − N = (0, 0, −h). A roll θ of the node moves P by θ × r = (0, θh, 0).
    let h = 6.6;
    let r = Vector3::new(0.0, 0.0, -h);
    let xn = Vector6::new(0.0, 0.0, 0.0, 0.01, 0.0, 0.0);
    let xp = rigid_offset(&r) * xn;
    assert!((xp - Vector6::new(0.0, 0.01 * h, 0.0, 0.01, 0.0, 0.0)).amax() < 1e-15);
    // A sway force F at P gives at N the same force and a roll moment r × F = (h F, 0, 0).
    let f = DVector::from_vec(vec![
        C64::new(0.0, 0.0),
        C64::new(100.0, 0.0),
        C64::new(0.0, 0.0),
        C64::new(0.0, 0.0),
        C64::new(0.0, 0.0),
        C64::new(0.0, 0.0),
    ]);
    let fnode = shift_vector(&f, &[r]).unwrap();
    assert!((fnode[1] - 100.0).norm() < 1e-12 && (fnode[3] - 100.0 * h).norm() < 1e-12);
    // Virtual work is invariant: F_N · x_N = F_P · x_P for any node motion.
    let f = cvec(6);
    let r = Vector3::new(1.5, -2.0, 0.7);
    let xn = Vector6::new(0.1, -0.3, 0.2, 0.05, -0.02, 0.03);
    let xp = rigid_offset(&r) * xn;
    let fnode = shift_vector(&f, &[r]).unwrap();
    let w_node: C64 = (0..6).map(|i| fnode[i] * xn[i]).sum();
    let w_point: C64 = (0..6).map(|i| f[i] * xp[i]).sum();
    assert!((w_node - w_point).norm() < 1e-12);
}

#[test]
fn rotation_and_shift_commute_with_a_rotated_offset() {
    // Shifting in body axes then rotating equals rotating then shifting by the rotated offset.
    let m = spd(6);
    let psi = 0.8;
    let r_body = Vector3::new(1.0, -0.5, -3.0);
    let r_global = floatbridge::frames::rotation_z(psi) * r_body;
    let a = rotate_matrix(&shift_matrix(&m, &[r_body]).unwrap(), &[psi]).unwrap();
    let b = shift_matrix(&rotate_matrix(&m, &[psi]).unwrap(), &[r_global]).unwrap();
    assert!((a - b).amax() < 1e-11 * m.amax());
}

#[test]
fn relative_heading_and_wave_phase_conventions() {
    assert!((relative_heading(-FRAC_PI_2, 0.25) - (TAU - FRAC_PI_2 - 0.25)).abs() < 1e-14);
    assert!(relative_heading(0.3, 0.3 + TAU).abs() < 1e-14);
    let w = 0.9;
    for depth in [Depth::Deep, Depth::Finite(20.0)] {
        let k = wave_number(w, depth, G).unwrap();
        let lambda = TAU / k;
        let theta: f64 = 0.6;
        let (c, s) = (theta.cos(), theta.sin());
        // Along the crest line the phase is that of the origin; one wavelength downstream too.
        let p = wave_phase(w, theta, -s * 37.0, c * 37.0, depth, G).unwrap();
        assert!((p - 1.0).norm() < 1e-12);
        let p = wave_phase(w, theta, c * lambda, s * lambda, depth, G).unwrap();
        assert!((p - 1.0).norm() < 1e-12);
        // Half a wavelength downstream the wave is in opposition; a quarter downstream it lags
        // by 90° (the crest arrives a quarter period later: factor e^{−iπ/2}).
        let p = wave_phase(w, theta, c * lambda / 2.0, s * lambda / 2.0, depth, G).unwrap();
        assert!((p + 1.0).norm() < 1e-12);
        let p = wave_phase(w, theta, c * lambda / 4.0, s * lambda / 4.0, depth, G).unwrap();
        assert!((p - C64::new(0.0, -1.0)).norm() < 1e-12);
    }
    // Finite depth: shorter waves than in deep water at the same frequency.
    assert!(wave_number(w, Depth::Finite(20.0), G).unwrap() > wave_number(w, Depth::Deep, G).unwrap());
}

#[test]
fn global_excitation_rotates_relabels_heading_and_adds_the_position_phase() {
    let db = s::database(6, &s::omegas(8, 0.3, 1.7), &s::headings_deg(15.0, 360.0), false, true);
    let (w, psi, beta) = (0.8, 1.2, 30f64.to_radians());
    let pose = BodyPose { x: 120.0, y: -40.0, heading: psi };
    // The wave reaching the rotated body at relative heading β travels towards θ = ψ + β.
    let theta = psi + beta;
    let x = global_excitation(&db, w, theta, &pose, Depth::Deep, G).unwrap();
    let phase = wave_phase(w, theta, pose.x, pose.y, Depth::Deep, G).unwrap();
    let local = db.excitation(w, beta).unwrap();
    let back = rotate_vector(&(x / phase), &[-psi]).unwrap();
    assert!((back - &local).camax() < 1e-9 * local.camax());
    // Heave is a scalar: only the phase changes.
    let x = global_excitation(&db, w, theta + 2.0 * PI, &pose, Depth::Deep, G).unwrap();
    assert!((x[2] - local[2] * phase).norm() < 1e-9 * local[2].norm());
}
