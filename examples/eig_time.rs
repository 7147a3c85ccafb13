fn main() {
    let n = 600;
    let a = faer::Mat::<f64>::from_fn(n, n, |i, j| if i == j { 10.0 + i as f64 } else { 1.0 / (1.0 + (i as f64 - j as f64).abs()) });
    let t = std::time::Instant::now();
    let e = a.self_adjoint_eigen(faer::Side::Lower).unwrap();
    println!("eig {:?} {}", t.elapsed(), e.S().column_vector()[0]);
    let t = std::time::Instant::now();
    let l = a.llt(faer::Side::Lower).unwrap();
    println!("llt {:?} {}", t.elapsed(), l.L()[(0,0)]);
}
