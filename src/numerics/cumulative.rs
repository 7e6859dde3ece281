//! Running integrals from the values of one Gauss–Legendre rule: ∫_{−1}^{u} f for u on a
//! uniform grid, from f at the rule's n nodes, by integrating the polynomial through them
//! exactly. Where the rule integrates f to ε, the running integrals are as accurate (the
//! same interpolant); no further evaluation of f is needed.
//!
//! With ℓ_k the Lagrange basis on the nodes x_k and w_k the weights,
//! ℓ_k(u) = w_k Σ_{i<n} (2i+1)/2 P_i(x_k) P_i(u) (discrete orthogonality), and
//! ∫_{−1}^{u} P_0 = u + 1, ∫_{−1}^{u} P_i = (P_{i+1}(u) − P_{i−1}(u))/(2i + 1), so
//! W_jk = ∫_{−1}^{u_j} ℓ_k = (w_k/2)[u_j + 1 + Σ_{1≤i<n} P_i(x_k)(P_{i+1}(u_j) − P_{i−1}(u_j))].

use super::gauss_legendre::rule;
use crate::math::{PI, Real};
use std::sync::{Arc, Mutex};

/// Running-integral weights of the n-point rule on m uniform points u_j = −1 + 2j/(m − 1).
#[derive(Debug)]
pub struct CumulativeTable {
    /// Nodes of the rule.
    pub n: usize,
    /// sin²((u_j + 1)π/4): the overlap fraction s/s_max at u_j when [−1, 1] is mapped to
    /// φ ∈ [0, π/2] (the energy_quadrature substitution s = s_max sin²φ).
    pub sin2: Vec<Real>,
    /// W_jk, row j = grid point, column k = node.
    pub weights: Vec<Real>,
}

impl CumulativeTable {
    /// Build the table (m ≥ 2 points, n ≥ 1 nodes).
    pub fn new(n: usize, m: usize) -> Self {
        let r = rule(n);
        let m = m.max(2);
        // P_i(x_k) for i < n + 1
        let p_nodes: Vec<Vec<Real>> = r.nodes.iter().map(|&x| legendre_all(n, x)).collect();
        let mut weights = Vec::with_capacity(m * n);
        let mut sin2 = Vec::with_capacity(m);
        for j in 0..m {
            let u = -1.0 + 2.0 * j as Real / (m - 1) as Real;
            let pu = legendre_all(n, u);
            for (k, pk) in p_nodes.iter().enumerate() {
                let mut sum = u + 1.0;
                for i in 1..n {
                    sum += pk[i] * (pu[i + 1] - pu[i - 1]);
                }
                weights.push(0.5 * r.weights[k] * sum);
            }
            sin2.push((0.25 * PI * (u + 1.0)).sin().powi(2));
        }
        CumulativeTable { n, sin2, weights }
    }

    /// Grid points.
    pub fn points(&self) -> usize {
        self.sin2.len()
    }

    /// ∫_{−1}^{u_j} f from the values f(x_k) at the rule's nodes.
    #[inline]
    pub fn integral(&self, j: usize, values: &[Real]) -> Real {
        let row = &self.weights[j * self.n..(j + 1) * self.n];
        match (<&[Real; 24]>::try_from(row), <&[Real; 24]>::try_from(values)) {
            // the curve's rule (energy-quadrature's 24 nodes): unrolled at compile time
            (Ok(w), Ok(f)) => dot_fixed(w, f),
            _ => dot(row, values),
        }
    }

    /// t0 + h ∫_{−1}^{u_j} f for j in `rows`, written to `out` in the order of `rows`
    /// (one pass, no allocation; `out.len()` values).
    #[inline]
    pub fn integrals_into(
        &self,
        rows: impl Iterator<Item = usize>,
        values: &[Real],
        t0: Real,
        h: Real,
        out: &mut [Real],
    ) {
        const N: usize = 24;
        match <&[Real; N]>::try_from(values) {
            // the curve's rule: the rows' length known at compile time, the loop unrolled
            Ok(f) if self.n == N => rows_into(self.weights.as_chunks::<N>().0, rows, f, t0, h, out),
            _ => {
                for (o, j) in out.iter_mut().zip(rows) {
                    *o = t0 + h * self.integral(j, values);
                }
            }
        }
    }
}

/// Σ w_k f_k with four independent sums (no chain of dependent additions, room for SIMD).
#[inline]
fn dot(row: &[Real], values: &[Real]) -> Real {
    let mut acc = [0.0; 4];
    let (rows, values4) = (row.chunks_exact(4), values.chunks_exact(4));
    let tail: Real = rows
        .remainder()
        .iter()
        .zip(values4.remainder())
        .map(|(w, f)| w * f)
        .sum();
    for (w, f) in rows.zip(values4) {
        for l in 0..4 {
            acc[l] += w[l] * f[l];
        }
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

/// Σ w_k f_k for a length known at compile time (a multiple of 4): four sums, the lanes of
/// one four-wide (AVX) or two two-wide (SSE2) vector registers, added as
/// (s_0 + s_2) + (s_1 + s_3) so that either width gives the same bits.
#[inline(always)]
fn dot_fixed<const N: usize>(w: &[Real; N], f: &[Real; N]) -> Real {
    let mut acc = [0.0; 4];
    for i in (0..N).step_by(4) {
        for l in 0..4 {
            acc[l] += w[i + l] * f[i + l];
        }
    }
    (acc[0] + acc[2]) + (acc[1] + acc[3])
}

/// t0 + h Σ_k W_jk f_k for j in `rows`, into `out`: with AVX where the processor has it
/// (four products an instruction, no fused multiply–add: the same bits as without).
#[inline]
fn rows_into<const N: usize>(
    weights: &[[Real; N]],
    rows: impl Iterator<Item = usize>,
    f: &[Real; N],
    t0: Real,
    h: Real,
    out: &mut [Real],
) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx") {
        // SAFETY: the processor has AVX (detected just above).
        return unsafe { rows_into_avx(weights, rows, f, t0, h, out) };
    }
    rows_into_plain(weights, rows, f, t0, h, out);
}

/// `rows_into_plain` compiled for AVX.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx")]
fn rows_into_avx<const N: usize>(
    weights: &[[Real; N]],
    rows: impl Iterator<Item = usize>,
    f: &[Real; N],
    t0: Real,
    h: Real,
    out: &mut [Real],
) {
    rows_into_plain(weights, rows, f, t0, h, out);
}

#[inline(always)]
fn rows_into_plain<const N: usize>(
    weights: &[[Real; N]],
    rows: impl Iterator<Item = usize>,
    f: &[Real; N],
    t0: Real,
    h: Real,
    out: &mut [Real],
) {
    for (o, j) in out.iter_mut().zip(rows) {
        *o = t0 + h * dot_fixed(&weights[j], f);
    }
}

/// P_0(x) … P_n(x).
fn legendre_all(n: usize, x: Real) -> Vec<Real> {
    let mut p = Vec::with_capacity(n + 1);
    p.push(1.0);
    p.push(x);
    for i in 2..=n {
        let k = i as Real;
        p.push(((2.0 * k - 1.0) * x * p[i - 1] - (k - 1.0) * p[i - 2]) / k);
    }
    p.truncate(n + 1);
    p
}

/// Tables kept for reuse (the last few sizes asked for).
const KEPT: usize = 16;

/// Grids larger than this are built for the call and not kept.
const LARGEST_KEPT: usize = 2048;

/// The kept tables by (nodes, points).
type Kept = Vec<((usize, usize), Arc<CumulativeTable>)>;

/// The table for (n, m), built once per size and shared.
pub fn cumulative_table(n: usize, m: usize) -> Arc<CumulativeTable> {
    static CACHE: Mutex<Kept> = Mutex::new(Vec::new());
    let key = (n, m.max(2));
    if m > LARGEST_KEPT {
        return Arc::new(CumulativeTable::new(n, m));
    }
    let mut cache = CACHE.lock().unwrap_or_else(|e| e.into_inner());
    if let Some((_, t)) = cache.iter().find(|(k, _)| *k == key) {
        return t.clone();
    }
    let table = Arc::new(CumulativeTable::new(n, m));
    if cache.len() >= KEPT {
        cache.remove(0);
    }
    cache.push((key, table.clone()));
    table
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn running_integrals_of_smooth_functions_are_exact_to_the_rule() {
        // ∫_{−1}^{u} cos(x) dx = sin u + sin 1, from 12 values of cos at the nodes (the
        // interpolant of cos on 12 nodes is within ~1e-13)
        let t = CumulativeTable::new(12, 9);
        let values: Vec<Real> = rule(12).nodes.iter().map(|x| x.cos()).collect();
        for j in 0..t.points() {
            let u = -1.0 + 2.0 * j as Real / 8.0;
            let exact = u.sin() + 1f64.sin();
            assert!((t.integral(j, &values) - exact).abs() < 1e-12, "{u}");
        }
        // a polynomial of degree n − 1 exactly
        let values: Vec<Real> = rule(12).nodes.iter().map(|x| x.powi(11)).collect();
        assert!((t.integral(6, &values) - (0.5f64.powi(12) - 1.0) / 12.0).abs() < 1e-15);
        assert!((t.sin2[8] - 1.0).abs() < 1e-15 && t.sin2[0] == 0.0);
    }

    #[test]
    fn the_avx_rows_give_the_bits_of_the_plain_rows() {
        // determinism across processors: the four-wide path sums in the same order
        let t = CumulativeTable::new(24, 101);
        let values: Vec<Real> = rule(24).nodes.iter().map(|x| (3.0 * x).sin() + x.exp()).collect();
        let f: &[Real; 24] = values.as_slice().try_into().unwrap();
        let w = t.weights.as_chunks::<24>().0;
        let (mut a, mut b) = (vec![0.0; 101], vec![0.0; 101]);
        rows_into(w, 0..101, f, 1.0, 0.3, &mut a);
        rows_into_plain(w, 0..101, f, 1.0, 0.3, &mut b);
        assert!(a.iter().zip(&b).all(|(x, y)| x.to_bits() == y.to_bits()));
    }

    #[test]
    fn the_unrolled_rows_of_the_curve_rule_are_running_integrals() {
        // 24 nodes (the unrolled path): ∫_{−1}^{u} e^x dx = e^u − e^{−1} on 101 points,
        // written in reverse order, scaled and offset
        let t = CumulativeTable::new(24, 101);
        let values: Vec<Real> = rule(24).nodes.iter().map(|x| x.exp()).collect();
        let mut out = vec![0.0; 101];
        t.integrals_into((0..101).rev(), &values, 2.0, -0.5, &mut out);
        for (i, o) in out.iter().enumerate() {
            let u = -1.0 + 2.0 * (100 - i) as Real / 100.0;
            let exact = 2.0 - 0.5 * (u.exp() - (-1.0f64).exp());
            assert!((o - exact).abs() < 1e-14, "{u}: {o} vs {exact}");
        }
    }
}
