//! The first loading fitted as one model: a baseline force F0 before contact, the contact
//! point s0, Hertz between plates (Eq. 10, F = c·x^{3/2}, x = s − s0) up to the yield
//! displacement s_F, and the elastic-plastic branch of Eq. 32 beyond it with p_F tied to
//! the yield point by Eq. 26, F = (3/2)c√s_F·x·(1 − (1/3)(s_F/x)^{1/3}), continuous at s_F.
//! The fit window is the approach plus the loading up to `WINDOW`·s_F: found from the
//! detected yield, not from a fixed fraction of the largest force.

use super::lm::{LmFit, levenberg_marquardt};
use crate::math::Real;

/// The window of the fit beyond contact, in yield displacements.
pub const WINDOW: Real = 5.0;

/// The model's shape h(x; x_F) (F = F0 + c·h) and its derivatives ∂h/∂x, ∂h/∂x_F.
pub fn shape(x: Real, xf: Real) -> (Real, Real, Real) {
    if x <= 0.0 {
        (0.0, 0.0, 0.0)
    } else if x <= xf {
        let r = x.sqrt();
        (x * r, 1.5 * r, 0.0)
    } else {
        let (rf, q) = (xf.sqrt(), (xf / x).cbrt());
        let h = 1.5 * rf * x * (1.0 - q / 3.0);
        let dx = 1.5 * rf * (1.0 - 2.0 * q / 9.0);
        let dxf = 0.75 * x / rf - (5.0 / 12.0) * rf * x * q / xf;
        (h, dx, dxf)
    }
}

/// The first loading in the fit's units (u = (s − s_lo)/L, φ = F/F_top), and the fit.
#[derive(Clone, Copy, Debug)]
pub struct LoadingFit {
    /// Parameters [φ0, a, u0, u_F] (u_F = ∞: no yield in the loading).
    pub fit: LmFit<4>,
    /// Whether a yield point was found inside the loading.
    pub yielded: bool,
    /// Displacement scale L, m, and its origin s_lo, m.
    pub length: Real,
    /// Origin of u, m.
    pub origin: Real,
    /// Force scale, N.
    pub force: Real,
}

impl LoadingFit {
    /// c of Eq. 10, N/m^{3/2}, and its gradient in the parameters.
    pub fn hertz_constant(&self) -> (Real, [Real; 4]) {
        let k = self.force / self.length.powf(1.5);
        (self.fit.params[1] * k, [0.0, k, 0.0, 0.0])
    }
    /// The contact point s0, m, and its gradient.
    pub fn contact(&self) -> (Real, [Real; 4]) {
        (
            self.origin + self.fit.params[2] * self.length,
            [0.0, 0.0, self.length, 0.0],
        )
    }
    /// The baseline force F0, N, and its gradient.
    pub fn baseline(&self) -> (Real, [Real; 4]) {
        (self.fit.params[0] * self.force, [self.force, 0.0, 0.0, 0.0])
    }
    /// s_F (from contact), m; F_F = c·s_F^{3/2}, N; k_el = 3F_F/s_F, N/m; with gradients.
    pub fn yield_point(&self) -> [(Real, [Real; 4]); 3] {
        let [_, a, _, uf] = self.fit.params;
        let (l, f) = (self.length, self.force);
        let r = uf.sqrt();
        [
            (uf * l, [0.0, 0.0, 0.0, l]),
            (f * a * uf * r, [0.0, f * uf * r, 0.0, 1.5 * f * a * r]),
            (3.0 * f * a * r / l, [0.0, 3.0 * f * r / l, 0.0, 1.5 * f * a / (r * l)]),
        ]
    }
}

/// The best start on a coarse grid of (u0, u_F) with φ0 and a solved linearly, over a
/// subsample of at most 400 points.
fn start(u: &[Real], phi: &[Real]) -> Option<[Real; 4]> {
    let step = (u.len() / 400).max(1);
    let idx: Vec<usize> = (0..u.len()).step_by(step).collect();
    let u_half = u[phi.iter().position(|&p| p >= 0.5)?];
    let mut best: Option<(Real, [Real; 4])> = None;
    for i in 0..=40 {
        let u0 = -0.3 + (u_half + 0.3) * i as Real / 40.0;
        for j in 0..=24 {
            let uf = (1.0 - u0).max(1e-6) * 10f64.powf(-3.0 + 3.0 * j as Real / 24.0);
            let (mut n, mut sh, mut shh, mut sy, mut shy) = (0.0, 0.0, 0.0, 0.0, 0.0);
            for &k in &idx {
                let h = shape(u[k] - u0, uf).0;
                n += 1.0;
                sh += h;
                shh += h * h;
                sy += phi[k];
                shy += h * phi[k];
            }
            let det = n * shh - sh * sh;
            if det.abs() < 1e-300 {
                continue;
            }
            let a = (n * shy - sh * sy) / det;
            let p0 = (sy - a * sh) / n;
            let sse: Real = idx
                .iter()
                .map(|&k| (phi[k] - p0 - a * shape(u[k] - u0, uf).0).powi(2))
                .sum();
            if a > 0.0 && best.is_none_or(|b| sse < b.0) {
                best = Some((sse, [p0, a, u0, uf]));
            }
        }
    }
    best.map(|b| b.1)
}

/// Fit samples (s, F) of the first loading up to its largest force. None when no model
/// with a positive Hertz constant fits.
pub fn fit_first_loading(s: &[Real], f: &[Real]) -> Option<LoadingFit> {
    let origin = s.iter().cloned().fold(Real::INFINITY, Real::min);
    let length = s.iter().cloned().fold(Real::NEG_INFINITY, Real::max) - origin;
    let force = f.iter().cloned().fold(0.0, Real::max);
    if !(length > 0.0 && force > 0.0) {
        return None;
    }
    let u: Vec<Real> = s.iter().map(|v| (v - origin) / length).collect();
    let phi: Vec<Real> = f.iter().map(|v| v / force).collect();
    let mut p = start(&u, &phi)?;
    let mut yielded = true;
    let mut out = None;
    for _ in 0..3 {
        let end = p[2] + WINDOW * p[3];
        let n = u.iter().take_while(|&&x| x <= end).count().max(8).min(u.len());
        let fit = levenberg_marquardt(p, n, 60, |i, q| {
            let (h, dx, dxf) = shape(u[i] - q[2], q[3].max(1e-12));
            (phi[i] - q[0] - q[1] * h, [1.0, h, -q[1] * dx, q[1] * dxf])
        });
        let fit = match fit {
            Some(f) if f.params[1] > 0.0 && f.params[3] > 0.0 => f,
            _ => break,
        };
        p = fit.params;
        out = Some(fit);
        if p[2] + p[3] >= u[n - 1] {
            yielded = false;
            break;
        }
    }
    if !yielded || out.is_none() {
        // no yield within the loading: Hertz alone (u_F held beyond the data)
        let far = 1e6;
        let mut q0 = out.map(|f| f.params).unwrap_or(p);
        q0[3] = far;
        let hertz = levenberg_marquardt([q0[0], q0[1], q0[2]], u.len(), 60, |i, q| {
            let (h, dx, _) = shape(u[i] - q[2], far);
            (phi[i] - q[0] - q[1] * h, [1.0, h, -q[1] * dx])
        })?;
        let cov: [[Real; 4]; 4] =
            std::array::from_fn(|i| std::array::from_fn(|j| if i < 3 && j < 3 { hertz.cov[i][j] } else { 0.0 }));
        let [a, b, c] = hertz.params;
        out = Some(LmFit {
            params: [a, b, c, far],
            cov,
            sse: hertz.sse,
        });
        yielded = false;
    }
    let fit = out?;
    (fit.params[1] > 0.0).then_some(LoadingFit {
        fit,
        yielded,
        length,
        origin,
        force,
    })
}
