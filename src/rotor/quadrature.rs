//! Radial and azimuthal quadrature rules.
//!
//! Radially the blade is integrated with Gauss-Legendre rules (exact for polynomial integrands of
//! degree 2n − 1; the classical linear blade-element integrands are polynomials of degree ≤ 4 in
//! r, so a handful of points is exact there and the nonlinear section model converges fast,
//! see `tests/integration/rotor_quadrature.rs`). Azimuthally the revolution is sampled at N equally spaced
//! points, the trapezoidal rule on a periodic integrand, which is exact for trigonometric
//! polynomials of degree < N and hence for the harmonic-balance projections.

/// Gauss-Legendre nodes and weights on [−1, 1] for `n` points (n ≥ 1).
///
/// Nodes are the roots of the Legendre polynomial P_n, found by Newton's method from the
/// asymptotic estimate x ≈ cos(π(i + 3/4)/(n + 1/2)); weights w = 2/((1 − x²) P_n′(x)²)
/// (Abramowitz & Stegun 25.4.29). Deterministic, converged to machine precision.
pub fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut nodes = vec![0.0; n];
    let mut weights = vec![0.0; n];
    for i in 0..n.div_ceil(2) {
        let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut derivative = 1.0;
        for _ in 0..100 {
            let (p, dp) = legendre_with_derivative(n, x);
            derivative = dp;
            let dx = p / dp;
            x -= dx;
            if dx.abs() < 1e-15 {
                let (_, dp) = legendre_with_derivative(n, x);
                derivative = dp;
                break;
            }
        }
        let w = 2.0 / ((1.0 - x * x) * derivative * derivative);
        nodes[i] = -x;
        nodes[n - 1 - i] = x;
        weights[i] = w;
        weights[n - 1 - i] = w;
    }
    if n % 2 == 1 {
        nodes[n / 2] = 0.0;
    }
    (nodes, weights)
}

/// P_n(x) and P_n′(x) by the three-term recurrence (k+1)P_{k+1} = (2k+1)xP_k − kP_{k−1}.
fn legendre_with_derivative(n: usize, x: f64) -> (f64, f64) {
    let (mut p_prev, mut p) = (1.0, x);
    if n == 0 {
        return (1.0, 0.0);
    }
    for k in 1..n {
        let kf = k as f64;
        let p_next = ((2.0 * kf + 1.0) * x * p - kf * p_prev) / (kf + 1.0);
        p_prev = p;
        p = p_next;
    }
    let dp = n as f64 * (x * p - p_prev) / (x * x - 1.0);
    (p, dp)
}

/// Gauss-Legendre points mapped to [a, b]: (abscissae, weights), weights summing to b − a.
pub fn gauss_legendre_on(n: usize, a: f64, b: f64) -> (Vec<f64>, Vec<f64>) {
    let (x, w) = gauss_legendre(n);
    let half = 0.5 * (b - a);
    let mid = 0.5 * (a + b);
    (
        x.iter().map(|xi| mid + half * xi).collect(),
        w.iter().map(|wi| wi * half).collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integrates_polynomials_exactly_to_degree_2n_minus_1() {
        // ∫_0^1 x^k dx = 1/(k+1): closed form.
        for n in 1..=12 {
            let (x, w) = gauss_legendre_on(n, 0.0, 1.0);
            for k in 0..(2 * n) {
                let sum: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(k as i32)).sum();
                assert!(
                    (sum - 1.0 / (k as f64 + 1.0)).abs() < 1e-13,
                    "n={n} k={k} sum={sum}"
                );
            }
        }
    }
}
