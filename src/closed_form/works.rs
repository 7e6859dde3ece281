//! Works of compression (wall–granule–wall, total displacement s): Eqs. 12, 38–40,
//! corrected 42, and Eq. 61. Point-contact works live with their laws.

use crate::math::{PI, Real, pow5_2};

/// Eq. (12), point contact: W_el = (4/15)E*√R s^{5/2}, J.
pub fn hertz_work_point(e_star: Real, radius: Real, s: Real) -> Real {
    4.0 / 15.0 * e_star * radius.sqrt() * pow5_2(s)
}

/// Eq. (38) generalised: elastic work of the compressed granule (Eq. 10 integrated),
/// W = (1/15)E*√d s^{5/2}, J; at s = s_F this is W_el,el = (2/5)F_F s_F.
pub fn hertz_work_compression(e_star: Real, diameter: Real, s: Real) -> Real {
    e_star * diameter.sqrt() * pow5_2(s) / 15.0
}

/// Eq. (39): elastic-plastic work from s_F to s (compression, total displacements),
/// W_el-pl = (πd p_F/8)[s² − (3/5)(1 + (2/3)(s/s_F)^{5/3})s_F²], J.
pub fn elastic_plastic_work_compression(yield_pressure: Real, diameter: Real, s_f: Real, s: Real) -> Real {
    PI * diameter * yield_pressure / 8.0 * (s * s - 0.6 * (1.0 + 2.0 / 3.0 * (s / s_f).powf(5.0 / 3.0)) * s_f * s_f)
}

/// Eq. (40): plastic work W_pl = ½πR1 p_F s² = ½F s (Eq. 35 integrated), J.
pub fn plastic_work_compression(yield_pressure: Real, radius: Real, s: Real) -> Real {
    0.5 * PI * radius * yield_pressure * s * s
}

/// Eq. (42) corrected (docs/PHYSICS.md §1) for Eq. (41) *as printed* (force drops to zero at
/// yield): W = (1/15)E*√(d s_F⁵)[1 + (15/4)x²], x = s/s_F − 1, J.
pub fn elastic_perfectly_plastic_work_as_printed(e_star: Real, diameter: Real, s_f: Real, s: Real) -> Real {
    let x = s / s_f - 1.0;
    hertz_work_compression(e_star, diameter, s_f) * (1.0 + 3.75 * x * x)
}

/// Eq. (42) for the force-continuous law F = F_F + πR1 p_F (s − s_F) (docs/PHYSICS.md §5.9):
/// W = (1/15)E*√(d s_F⁵)[1 + (5/2)x + (15/4)x²], J.
pub fn elastic_perfectly_plastic_work(e_star: Real, diameter: Real, s_f: Real, s: Real) -> Real {
    let x = s / s_f - 1.0;
    hertz_work_compression(e_star, diameter, s_f) * (1.0 + 2.5 * x + 3.75 * x * x)
}

/// Eq. (41) as printed: F = ½πd p_F (s − s_F) for s > s_F, Hertz (Eq. 10) below, N.
/// Discontinuous at s_F (docs/PHYSICS.md §1); kept only to reproduce Eq. (42).
pub fn elastic_perfectly_plastic_force_as_printed(e_star: Real, diameter: Real, s_f: Real, s: Real) -> Real {
    if s <= s_f {
        e_star * diameter.sqrt() * s.max(0.0).powf(1.5) / 6.0
    } else {
        let p_f = e_star / PI * (s_f / diameter).sqrt();
        0.5 * PI * diameter * p_f * (s - s_f)
    }
}

/// Eq. (61): equivalent restitution e_eq = √(W_el/W_L).
pub fn equivalent_restitution(released: Real, loading: Real) -> Real {
    (released / loading).sqrt()
}
