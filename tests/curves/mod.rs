//! Compression curves written by the tests from closed forms (not by the rig): Hertz
//! between plates (Eq. 10), the yield point (Eqs. 26–28 in compression), the
//! elastic-plastic branch of Eq. 32 and a Hertzian unloading, with the imperfections of a
//! measured curve: an approach segment, a zero shift, a force offset, a preload start,
//! a frame in series, units, noise, cycles and a break.
#![allow(dead_code)]

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr_free::normal;
use std::f64::consts::PI;

/// A Box–Muller normal deviate (the test's own, not the crate's).
mod rand_distr_free {
    use rand::Rng;
    pub fn normal(rng: &mut rand_chacha::ChaCha8Rng) -> f64 {
        let u1: f64 = rng.random::<f64>().max(1e-300);
        let u2: f64 = rng.random();
        (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
    }
}

/// A granule between plates.
#[derive(Clone, Copy, Debug)]
pub struct Granule {
    pub d: f64,
    pub e1: f64,
    pub nu: f64,
    pub p_f: f64,
    /// (1 − ν2²)/E2 of the plates, 1/Pa.
    pub plate: f64,
}

impl Granule {
    pub fn gamma_alumina() -> Self {
        Granule {
            d: 1.8e-3,
            e1: 14.5e9,
            nu: 0.25,
            p_f: 7.215e8,
            plate: 0.0,
        }
    }
    pub fn zeolite_13x() -> Self {
        Granule {
            d: 1.68e-3,
            e1: 3.6e9,
            nu: 0.25,
            p_f: 1.6e8,
            plate: 0.0,
        }
    }
    /// E* of Eq. 4 with the plates.
    pub fn e_star(&self) -> f64 {
        2.0 / ((1.0 - self.nu * self.nu) / self.e1 + self.plate)
    }
    /// c of Eq. 10.
    pub fn c(&self) -> f64 {
        self.e_star() * self.d.sqrt() / 6.0
    }
    /// Total yield displacement, s_F = 2π²R p_F²/E*².
    pub fn s_f(&self) -> f64 {
        2.0 * PI * PI * 0.5 * self.d * self.p_f.powi(2) / self.e_star().powi(2)
    }
    pub fn f_f(&self) -> f64 {
        self.c() * self.s_f().powf(1.5)
    }
    pub fn k_el(&self) -> f64 {
        3.0 * self.f_f() / self.s_f()
    }
    /// The virgin loading force at total displacement x.
    pub fn loading(&self, x: f64) -> f64 {
        let sf = self.s_f();
        if x <= 0.0 {
            0.0
        } else if x <= sf {
            self.c() * x.powf(1.5)
        } else {
            PI * 0.5 * self.d * self.p_f * (1.0 - (sf / x).cbrt() / 3.0) * x / 2.0
        }
    }
    /// The displacement where the virgin loading reaches F (bisection).
    pub fn displacement_at(&self, f: f64) -> f64 {
        let (mut lo, mut hi) = (0.0, self.d);
        for _ in 0..200 {
            let m = 0.5 * (lo + hi);
            if self.loading(m) < f { lo = m } else { hi = m }
        }
        0.5 * (lo + hi)
    }
    /// The Hertzian unloading from (x_m, F_m): F = c_u (x − x_p)^{3/2}, c_u = c√(x_m/s_F)
    /// (the flattened contact stiffer): (c_u, x_p).
    pub fn unloading(&self, x_m: f64, f_m: f64) -> (f64, f64) {
        let cu = self.c() * (x_m / self.s_f()).max(1.0).sqrt();
        (cu, x_m - (f_m / cu).powf(2.0 / 3.0))
    }
}

/// How the curve is measured.
#[derive(Clone, Debug)]
pub struct Measurement {
    pub samples_per_run: usize,
    /// Approach before contact, m (0: none).
    pub approach: f64,
    /// Added to every displacement, m.
    pub zero_shift: f64,
    /// Added to every force, N.
    pub force_offset: f64,
    /// Start in contact at this force, N (0: start at or before contact).
    pub preload: f64,
    /// Frame compliance, m/N: the recorded displacement includes C·F.
    pub frame: f64,
    pub force_noise: f64,
    pub displacement_noise: f64,
    pub seed: u64,
    /// Retraction past the residual displacement after an unload, m.
    pub retract: f64,
}

impl Default for Measurement {
    fn default() -> Self {
        Measurement {
            samples_per_run: 1500,
            approach: 20e-6,
            zero_shift: 0.0,
            force_offset: 0.0,
            preload: 0.0,
            frame: 0.0,
            force_noise: 0.01,
            displacement_noise: 5e-9,
            seed: 1,
            retract: 5e-6,
        }
    }
}

/// True (x, F) samples of a program: load to each amplitude in turn (the last may be
/// None: to a break at `break_force`), unloading after each but a break; the reloads go
/// back elastically along the unloading to the previous maximum, then on the virgin curve.
pub struct Truth {
    pub x: Vec<f64>,
    pub f: Vec<f64>,
    /// Per cycle: (x_max, F_max, x_p, k_U granule = 2·(3/2)F_max/(x_max − x_p)).
    pub cycles: Vec<(f64, f64, f64, f64)>,
}

pub fn program(g: &Granule, amplitudes: &[f64], break_force: Option<f64>, m: &Measurement) -> Truth {
    let n = m.samples_per_run;
    let (mut x, mut f) = (Vec::new(), Vec::new());
    let start = if m.preload > 0.0 {
        g.displacement_at(m.preload)
    } else {
        -m.approach
    };
    let mut cycles = Vec::new();
    let mut prev: Option<(f64, f64, f64)> = None; // (c_u, x_p, x_m)
    let mut from = start;
    let push_load = |x: &mut Vec<f64>, f: &mut Vec<f64>, a: f64, b: f64, prev: Option<(f64, f64, f64)>| {
        for i in 0..=n {
            let xi = a + (b - a) * i as f64 / n as f64;
            let fi = match prev {
                Some((cu, xp, xm)) if xi < xm => cu * (xi - xp).max(0.0).powf(1.5),
                _ => g.loading(xi),
            };
            x.push(xi);
            f.push(fi);
        }
    };
    for &amp in amplitudes {
        let xm = g.displacement_at(amp).max(prev.map(|p| p.2).unwrap_or(0.0));
        let fm = g.loading(xm).max(amp.min(g.loading(xm)));
        push_load(&mut x, &mut f, from, xm, prev);
        let (cu, xp) = g.unloading(xm, fm);
        cycles.push((xm, fm, xp, 3.0 * fm / (xm - xp)));
        let to = xp - m.retract;
        for i in 1..=n {
            let xi = xm + (to - xm) * i as f64 / n as f64;
            x.push(xi);
            f.push(cu * (xi - xp).max(0.0).powf(1.5));
        }
        prev = Some((cu, xp, xm));
        from = to;
    }
    if let Some(fb) = break_force {
        let xb = g.displacement_at(fb);
        push_load(&mut x, &mut f, from, xb, prev);
        // the fall: to a residual 5 % over 10 samples, then crushing at that level
        for i in 1..=n / 4 {
            let xi = xb + 1e-7 * i as f64;
            let w = (i as f64 / 10.0).min(1.0);
            x.push(xi);
            f.push(fb * (1.0 - 0.95 * w));
        }
    }
    Truth { x, f, cycles }
}

/// The measured curve: (s, F) with offsets, frame, noise, in m and N.
pub fn measure(t: &Truth, m: &Measurement) -> (Vec<f64>, Vec<f64>) {
    let mut rng = ChaCha8Rng::seed_from_u64(m.seed);
    let mut s = Vec::with_capacity(t.x.len());
    let mut f = Vec::with_capacity(t.x.len());
    for (xi, fi) in t.x.iter().zip(&t.f) {
        s.push(xi + m.zero_shift + m.frame * fi + m.displacement_noise * normal(&mut rng));
        f.push(fi + m.force_offset + m.force_noise * normal(&mut rng));
    }
    (s, f)
}
