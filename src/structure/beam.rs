//! Two-node 3D Euler–Bernoulli beam element: 12 DOFs (u, v, w, θx, θy, θz at each end) in the
//! element's local axes (x along the element, z up), consistent mass including torsional inertia.

use nalgebra::SMatrix;

/// 12×12 element matrix.
pub type Mat12 = SMatrix<f64, 12, 12>;

/// Cross-section properties of an element.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    /// Mass per length [t/m].
    pub mass: f64,
    /// Polar mass moment of inertia per length [t·m²/m].
    pub torsional_inertia: f64,
    /// EA \[kN\].
    pub ea: f64,
    /// EI about local y (bending in the x–z plane, the girder's weak axis) [kN·m²].
    pub ei_y: f64,
    /// EI about local z (bending in the x–y plane, the strong axis) [kN·m²].
    pub ei_z: f64,
    /// GJ [kN·m²/rad].
    pub gj: f64,
}

fn put(k: &mut Mat12, dofs: [usize; 4], block: [[f64; 4]; 4], scale: f64) {
    for (a, &i) in dofs.iter().enumerate() {
        for (b, &j) in dofs.iter().enumerate() {
            k[(i, j)] += scale * block[a][b];
        }
    }
}

fn put2(k: &mut Mat12, i: usize, j: usize, block: [[f64; 2]; 2], scale: f64) {
    let d = [i, j];
    for a in 0..2 {
        for b in 0..2 {
            k[(d[a], d[b])] += scale * block[a][b];
        }
    }
}

/// Local elastic stiffness of an element of length `l` \[m\].
pub fn stiffness(sec: &Section, l: f64) -> Mat12 {
    let mut k = Mat12::zeros();
    put2(&mut k, 0, 6, [[1.0, -1.0], [-1.0, 1.0]], sec.ea / l);
    put2(&mut k, 3, 9, [[1.0, -1.0], [-1.0, 1.0]], sec.gj / l);
    let (l2, l3) = (l * l, l * l * l);
    // v, θz (x–y plane): θz = dv/dx.
    let bz = [
        [12.0, 6.0 * l, -12.0, 6.0 * l],
        [6.0 * l, 4.0 * l2, -6.0 * l, 2.0 * l2],
        [-12.0, -6.0 * l, 12.0, -6.0 * l],
        [6.0 * l, 2.0 * l2, -6.0 * l, 4.0 * l2],
    ];
    put(&mut k, [1, 5, 7, 11], bz, sec.ei_z / l3);
    // w, θy (x–z plane): θy = −dw/dx.
    let by = [
        [12.0, -6.0 * l, -12.0, -6.0 * l],
        [-6.0 * l, 4.0 * l2, 6.0 * l, 2.0 * l2],
        [-12.0, 6.0 * l, 12.0, 6.0 * l],
        [-6.0 * l, 2.0 * l2, 6.0 * l, 4.0 * l2],
    ];
    put(&mut k, [2, 4, 8, 10], by, sec.ei_y / l3);
    k
}

/// Local consistent mass of an element of length `l` \[m\] (translational inertia with cubic
/// shape functions, torsional inertia with linear ones; rotary inertia of bending neglected).
pub fn mass(sec: &Section, l: f64) -> Mat12 {
    let mut m = Mat12::zeros();
    let ml = sec.mass * l;
    put2(&mut m, 0, 6, [[2.0, 1.0], [1.0, 2.0]], ml / 6.0);
    put2(&mut m, 3, 9, [[2.0, 1.0], [1.0, 2.0]], sec.torsional_inertia * l / 6.0);
    let l2 = l * l;
    let bz = [
        [156.0, 22.0 * l, 54.0, -13.0 * l],
        [22.0 * l, 4.0 * l2, 13.0 * l, -3.0 * l2],
        [54.0, 13.0 * l, 156.0, -22.0 * l],
        [-13.0 * l, -3.0 * l2, -22.0 * l, 4.0 * l2],
    ];
    put(&mut m, [1, 5, 7, 11], bz, ml / 420.0);
    let by = [
        [156.0, -22.0 * l, 54.0, 13.0 * l],
        [-22.0 * l, 4.0 * l2, -13.0 * l, -3.0 * l2],
        [54.0, -13.0 * l, 156.0, 22.0 * l],
        [13.0 * l, -3.0 * l2, 22.0 * l, 4.0 * l2],
    ];
    put(&mut m, [2, 4, 8, 10], by, ml / 420.0);
    m
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::SVector;

    fn sec() -> Section {
        Section { mass: 5.59, torsional_inertia: 6.69, ea: 5.48e9, ei_y: 1.1e9, ei_z: 2.57e9, gj: 1.07e8 }
    }

    #[test]
    fn rigid_body_modes_carry_no_strain_energy() {
        let l = 9.0;
        let k = stiffness(&sec(), l);
        // Translations and the three rigid rotations (θz: v = θ x; θy: w = −θ x).
        let mut modes: Vec<SVector<f64, 12>> = Vec::new();
        for d in 0..3 {
            let mut u = SVector::<f64, 12>::zeros();
            u[d] = 1.0;
            u[d + 6] = 1.0;
            modes.push(u);
        }
        let mut rz = SVector::<f64, 12>::zeros();
        rz[5] = 1.0;
        rz[11] = 1.0;
        rz[7] = l;
        let mut ry = SVector::<f64, 12>::zeros();
        ry[4] = 1.0;
        ry[10] = 1.0;
        ry[8] = -l;
        let mut rx = SVector::<f64, 12>::zeros();
        rx[3] = 1.0;
        rx[9] = 1.0;
        modes.extend([rx, ry, rz]);
        for u in modes {
            assert!((k * u).norm() < 1e-6 * k.norm(), "rigid mode strained");
        }
        assert!((k - k.transpose()).norm() < 1e-9 * k.norm());
    }

    #[test]
    fn consistent_mass_has_total_mass_and_torsional_inertia() {
        let l = 7.5;
        let m = mass(&sec(), l);
        let mut ones = SVector::<f64, 12>::zeros();
        ones[2] = 1.0;
        ones[8] = 1.0;
        assert!(((ones.transpose() * m * ones)[0] - 5.59 * l).abs() < 1e-10);
        let mut rx = SVector::<f64, 12>::zeros();
        rx[3] = 1.0;
        rx[9] = 1.0;
        assert!(((rx.transpose() * m * rx)[0] - 6.69 * l).abs() < 1e-10);
        assert!((m - m.transpose()).norm() < 1e-12);
    }
}
