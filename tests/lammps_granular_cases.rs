//! The single-sphere cases of LAMMPS' GRANULAR unit tests (lammps/lammps,
//! `unittest/granular/tests/*.yaml`, checked by `unittest/granular/test_analytic_models.cpp`)
//! posed to granulab through HTTP, each with the mapping of LAMMPS' conventions to
//! granulab's laws written beside it, asserted against closed forms within LAMMPS' own
//! `analytic_tol` or better, and against numbers LAMMPS printed: the files' `run_vel` /
//! `run_pos` rows, or runs of Debian's `lmp` (20220106) whose inputs are written here.
//!
//! Mapping, for a sphere of mass m on a LAMMPS `zplane` wall (m_eff = m, R_eff = R):
//! * `hooke k_n` with `damping mass_velocity η_n0`, `gran/hooke/history k_n … γ_n`
//!   (damping m_eff γ_n ṡ) or `damping coeff_restitution e` (η = √(4 m k_n/(1 + (π/ln e)²)))
//!   → granulab's `kelvin_voigt` with `stiffness_n_per_m` = k_n, `damping_n_s_per_m` = η
//!   (η_n0 m, γ_n m or the formula) and `contact_end: zero_overlap` (LAMMPS' normal force may
//!   pull before the overlap closes).
//! * `tangential linear_history k_t 0 μ` (or `hooke/history`'s k_t = 2k_n/7 with dampflag 0)
//!   → `tangential.stiffness_ratio` = k_t/k_n (the Kelvin–Voigt stiffness is constant),
//!   `friction_coefficient` = μ.
//! * `hertz k_n` (F = k_n √(R δ) δ) → granulab's `hertz` with ν = 0 and E = (3/4)k_n against
//!   a rigid target (F = (4/3)E/(1 − ν²)√R δ^{3/2}).
//!
//! One convention differs on purpose: LAMMPS limits friction by |F_n|, so a dashpot that
//! pulls near the end of the contact still carries friction; granulab carries none there.
//! Both are written below as closed forms of the linear dashpot, and each code is held to
//! its own.

use serde_json::{Value, json};

mod common;
use common::http::post_json;

async fn impact(body: Value) -> Value {
    let (status, _, bytes) = post_json("/api/v1/impact", &body.to_string(), "application/json").await;
    let v: Value = serde_json::from_slice(&bytes).unwrap();
    assert_eq!(status, 200, "{v}");
    assert_eq!(v["solver"]["outcome"], "ok", "{v}");
    v
}

fn num(v: &Value, path: &str) -> f64 {
    v.pointer(path)
        .and_then(Value::as_f64)
        .unwrap_or_else(|| panic!("{path} in {v}"))
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

fn sphere_mass(d: f64, rho: f64) -> f64 {
    rho * std::f64::consts::PI / 6.0 * d * d * d
}

/// The linear spring-dashpot F = k s + c ṡ from s = 0, ṡ = v0 to s = 0 in closed form:
/// the restitution e = exp(−πζ/√(1 − ζ²)) and the impulse per unit mass of the pull
/// before the overlap closes, |ṡ(t_F)| − e v0, with t_F where F = 0 (s̈ = 0).
fn dashpot(m: f64, k: f64, c: f64, v0: f64) -> (f64, f64) {
    let w0 = (k / m).sqrt();
    let z = c / (2.0 * (k * m).sqrt());
    let wd = w0 * (1.0 - z * z).sqrt();
    let e = (-z * std::f64::consts::PI / (1.0 - z * z).sqrt()).exp();
    let t_f = (std::f64::consts::PI - (2.0 * z * w0 * wd / (wd * wd - z * z * w0 * w0)).atan()) / wd;
    let sdot = v0 * (-z * w0 * t_f).exp() * ((wd * t_f).cos() - z * w0 / wd * (wd * t_f).sin());
    (e, sdot.abs() - e * v0)
}

/// Gross sliding on the dashpot: Δv_t per unit mass with friction on max(F_n, 0)
/// (granulab) and on |F_n| (LAMMPS).
fn sliding_dvt(mu: f64, e: f64, pull: f64, vn: f64) -> (f64, f64) {
    let compressive = (1.0 + e) * vn + pull;
    (mu * compressive, mu * (compressive + pull))
}

/// Gross sliding through HTTP against the closed forms: e of the dashpot, Δv_t within
/// Coulomb's limit on the compressive impulse and, within `tol`, the sliding value (the
/// Cundall–Strack spring sticks for an instant at contact start, where the dashpot's force
/// jumps to c v_n before the spring carries anything, and withholds a little friction
/// there, as LAMMPS' spring does in its first steps); the spin from the angular momentum
/// about the contact point, Δω = (5/2)Δv_t/R.
fn assert_sliding(r: &Value, e: f64, ours: f64, vt: f64, w0: f64, radius: f64, tol: f64) -> f64 {
    assert!(rel(num(r, "/restitution"), e) < 1e-8, "e = {}", num(r, "/restitution"));
    let vx_out = num(r, "/tangential/tangential_rebound_velocity_m_per_s");
    let dvt = (vt - vx_out).abs();
    assert!(dvt <= ours * (1.0 + 1e-9), "Δv_t = {dvt} beyond Coulomb's {ours}");
    assert!(rel(dvt, ours) < tol, "Δv_t = {dvt} vs sliding's {ours}");
    let w = num(r, "/tangential/angular_velocity_rad_per_s");
    assert!(
        (w - (w0 - 2.5 * (vx_out - vt) / radius)).abs() < 1e-8 * w.abs().max(1.0),
        "ω = {w}"
    );
    vx_out
}

/// `dem03-hertz-peak-wall-3d-si.yaml` (`hertz_normal_impact`, analytic_tol 0.01): d = 5 mm,
/// ρ = 7000 kg/m³, `hertz 7.11111e10` with e = 1, 3.9 m/s onto the wall. At the peak
/// ½ m v² = (2/5) F_max s_max; the closed form s_max = (5 m v²/(4 k_n √R))^{2/5}; LAMMPS'
/// `run_pos` row 1 (z = 2.4773193520144258e-03 m with v_z = 9.3e-4 m/s, a step from the
/// peak) gives its peak overlap R − z.
#[tokio::test]
async fn hertz_wall_impact_peak_overlap_and_force() {
    let (d, rho, kn, v0) = (0.005, 7000.0, 7.11111e10, 3.9);
    let r = impact(json!({
        "diameter_m": d, "density_kg_m3": rho, "target": "rigid", "velocity_m_per_s": v0,
        "law": {"type": "hertz", "youngs_modulus_pa": 0.75 * kn, "poisson_ratio": 0.0},
    }))
    .await;
    let (m, radius) = (sphere_mass(d, rho), d / 2.0);
    let k = kn * radius.sqrt();
    let s_max = (5.0 * m * v0 * v0 / (4.0 * k)).powf(0.4);
    let (s, f) = (num(&r, "/max_overlap_m"), num(&r, "/max_force_n"));
    assert!(rel(s, s_max) < 1e-9, "s_max {s} vs {s_max}");
    assert!(rel(f, k * s_max.powf(1.5)) < 1e-9, "F_max {f}");
    assert!(rel(0.4 * f * s, 0.5 * m * v0 * v0) < 1e-9);
    let lammps_peak = radius - 2.477_319_352_014_426e-3;
    assert!(rel(s, lammps_peak) < 1e-4, "granulab {s} vs LAMMPS {lammps_peak}");
    assert!(rel(num(&r, "/restitution"), 1.0) < 1e-9);
}

/// `dem04-hookehistory-oblique-3d-si.yaml` (`oblique_impact`, analytic_tol 0.01; issue 17's
/// example): d = 5 mm, ρ = 2700 kg/m³, `hooke 2e7 0.98 tangential linear_history 5.7e6 0
/// 0.092 damping coeff_restitution`, (v_x, v_z) = (2.5069, −2.9876) m/s: gross sliding.
/// LAMMPS' `run_vel`/`run_omega` row 1: v_x = 1.9626463236052916, v_z = 2.9278279037320356,
/// ω_y = 544.25367639471085.
#[tokio::test]
async fn hooke_history_oblique_impact_slides_throughout() {
    let (d, rho, kn, kt, en, mu): (f64, f64, f64, f64, f64, f64) = (0.005, 2700.0, 2e7, 5.7e6, 0.98, 0.092);
    let (vx, vz): (f64, f64) = (2.5069, 2.9876);
    let m = sphere_mass(d, rho);
    let c = (4.0 * m * kn / (1.0 + (std::f64::consts::PI / en.ln()).powi(2))).sqrt();
    let r = impact(json!({
        "diameter_m": d, "density_kg_m3": rho, "target": "rigid",
        "velocity_m_per_s": (vx * vx + vz * vz).sqrt(), "angle_deg": (vx / vz).atan().to_degrees(),
        "law": {"type": "kelvin_voigt", "stiffness_n_per_m": kn, "damping_n_s_per_m": c, "contact_end": "zero_overlap"},
        "tangential": {"friction_coefficient": mu, "stiffness_ratio": kt / kn},
        "curve_points": 0,
    }))
    .await;
    let (e, pull) = dashpot(m, kn, c, vz);
    assert!(rel(e, en) < 1e-12, "the damping formula gives e = {e}");
    let (ours, theirs) = sliding_dvt(mu, e, pull, vz);
    let radius = d / 2.0;
    let vx_out = assert_sliding(&r, en, ours, vx, 0.0, radius, 1e-4);
    // LAMMPS' own analytic check, far within its tolerance
    assert!(rel(vx_out, vx - mu * (1.0 + en) * vz) < 1e-4);
    // LAMMPS' numbers (Verlet at 1e-8 s, ~930 steps a contact) against its convention
    assert!(rel(1.9626463236052916, vx - theirs) < 1e-4, "{}", vx - theirs);
    assert!(rel(2.9278279037320356, en * vz) < 1e-4);
    assert!(rel(544.253_676_394_710_9, 2.5 * theirs / radius) < 1e-3);
    assert!(rel(vx_out, 1.9626463236052916) < 1e-4, "granulab {vx_out} vs LAMMPS");
}

/// `dem05-hookehistory-grazing-3d.yaml` (LJ units; `gran/hooke/history 1e4 NULL 10 NULL 0.5
/// 1`, d = 1, ρ = 1, (v_x, v_z) = (4, −1), 76°): gross sliding, and the energy guard — the
/// rebound carries less kinetic energy than the impact. Scaled to SI with ρ = 1000 kg/m³
/// (k_n and the damping m γ_n scaled with the mass: the same dimensionless impact).
/// LAMMPS' `run_vel`/`run_omega` row 1 (dt 2e-5): v_x = 3.0520974691666085,
/// v_z = 0.89236611157415258, ω_y = 4.7395126541669219.
#[tokio::test]
async fn hooke_history_grazing_impact_slides_and_loses_energy() {
    let (mu, vx, vz, radius) = (0.5, 4.0, 1.0, 0.5);
    let m = sphere_mass(1.0, 1000.0);
    let (kn, c) = (1e4 * 1000.0, 10.0 * m);
    let r = impact(json!({
        "diameter_m": 1.0, "density_kg_m3": 1000.0, "target": "rigid",
        "velocity_m_per_s": (17.0f64).sqrt(), "angle_deg": (4.0f64).atan().to_degrees(),
        "law": {"type": "kelvin_voigt", "stiffness_n_per_m": kn, "damping_n_s_per_m": c, "contact_end": "zero_overlap"},
        "tangential": {"friction_coefficient": mu, "stiffness_ratio": 2.0 / 7.0},
        "curve_points": 0,
    }))
    .await;
    let (e, pull) = dashpot(m, kn, c, vz);
    let (ours, theirs) = sliding_dvt(mu, e, pull, vz);
    // the spring sticks for 1.8 % of the contact at its start (κ k |v_c| t = μ(c v_n + k v_n t))
    let vx_out = assert_sliding(&r, e, ours, vx, 0.0, radius, 2e-3);
    assert!(num(&r, "/dissipated_energy_j") > 0.0);
    // LAMMPS at dt = 2e-5 against its convention, at its analytic_tol 1e-3
    assert!(rel(3.0520974691666085, vx - theirs) < 1e-3, "{}", vx - theirs);
    assert!(rel(0.892_366_111_574_152_6, e * vz) < 1e-3);
    assert!(rel(4.739_512_654_166_922, 2.5 * theirs / radius) < 1e-2);
    assert!(rel(vx_out, 3.0520974691666085) < 1e-3, "granulab {vx_out} vs LAMMPS");
}

/// `dem05-hookehistory-oblique-3d.yaml` (LJ units; `gran/hooke/history 1e4 NULL 10 NULL 0.3`,
/// (v_x, v_z) = (1, −1), 45°): tan Θ = 1 < (7/2)μ(1 + e), so the contact sticks and slips.
/// Run by Debian's lmp 20220106 with dampflag 0 (granulab's spring has no tangential
/// dashpot) and dt 2e-5, the input:
///
/// ```text
/// units lj / atom_style sphere / atom_modify map array / boundary p p f
/// region box block -10 10 -2 2 -0.5 5 units box / create_box 1 box
/// create_atoms 1 single 0 0 0.55 units box / set group all diameter 1.0 density 1.0
/// velocity all set 1.0 0.0 -1.0 / comm_modify vel yes / neighbor 0.3 bin / timestep 2.0e-5
/// fix integr all nve/sphere
/// fix zwall all wall/gran hooke/history 1.0e4 NULL 10.0 NULL 0.3 0 zplane 0.0 NULL
/// run 8000, then print v_x, v_z and ω_y (compute property/atom omegay, reduce sum)
/// ```
///
/// printed v_x = 0.455888997089754, v_z = 0.892366111574153, ω_y = 2.72055501455124. (The
/// file's `run_vel` row, v_x = 0.9314, was generated by a later LAMMPS whose tangential
/// history differs; run_vel's v_z, 0.8937297535, is what 20220106 gives at the file's dt
/// 2e-4 too.)
#[tokio::test]
async fn hooke_history_oblique_impact_sticks_and_slips_as_lammps() {
    let (mu, vx, vz, radius) = (0.3, 1.0, 1.0, 0.5);
    let m = sphere_mass(1.0, 1000.0);
    let (kn, c) = (1e4 * 1000.0, 10.0 * m);
    let r = impact(json!({
        "diameter_m": 1.0, "density_kg_m3": 1000.0, "target": "rigid",
        "velocity_m_per_s": (2.0f64).sqrt(), "angle_deg": 45.0,
        "law": {"type": "kelvin_voigt", "stiffness_n_per_m": kn, "damping_n_s_per_m": c, "contact_end": "zero_overlap"},
        "tangential": {"friction_coefficient": mu, "stiffness_ratio": 2.0 / 7.0},
        "curve_points": 0,
    }))
    .await;
    let (e, _) = dashpot(m, kn, c, vz);
    assert!(rel(num(&r, "/restitution"), e) < 1e-8);
    assert_eq!(r["tangential"]["sliding_throughout"], false);
    let vx_out = num(&r, "/tangential/tangential_rebound_velocity_m_per_s");
    assert!(
        vx_out > vx - mu * (1.0 + e) * vz,
        "{vx_out}: less friction than gross sliding"
    );
    assert!(
        rel(vx_out, 0.455888997089754) < 2e-3,
        "granulab {vx_out} vs LAMMPS 0.455889"
    );
    let w = num(&r, "/tangential/angular_velocity_rad_per_s");
    assert!(rel(w, 2.72055501455124) < 5e-3, "granulab {w} vs LAMMPS 2.72056");
    assert!(
        rel(w, 2.5 * (vx - vx_out) / radius) < 1e-8,
        "angular momentum about the contact point"
    );
    assert!(rel(0.892366111574153, e * vz) < 1e-3);
}

/// The spinning sphere of LAMMPS' `spin_impact` check (test_analytic_models.cpp: a sphere
/// spinning at ω0 lands normally at v_in and slides throughout: v_x = μ(1 + e)v_in,
/// ω = ω0 − (5/2)μ(1 + e)v_in/R), with a 0.2 m sphere. Run by Debian's lmp 20220106:
///
/// ```text
/// units si / atom_style sphere / atom_modify map array / boundary f f f
/// region box block -1 1 -1 1 -0.05 1 units box / create_box 1 box
/// create_atoms 1 single 0.0 0.0 0.1001 units box / set group all diameter 0.2 density 2500
/// velocity all set 0.0 0.0 -1.0 / set group all omega 0.0 50.0 0.0 / comm_modify vel yes
/// neighbor 0.001 bin / neigh_modify delay 0 / timestep 1.0e-7 / fix integr all nve/sphere
/// fix zwall all wall/gran granular hooke 1.0e7 50.0 tangential linear_history 2.857e6 0.0 0.3 damping mass_velocity zplane 0.0 NULL
/// run 50000, then print v_x, v_z and ω_y
/// ```
///
/// printed v_x = 0.577446635648486, v_z = 0.922745241145329, ω_y = 35.5638341087875.
#[tokio::test]
async fn a_spinning_0_2_m_sphere_lands_in_gross_sliding() {
    let (d, rho, kn, eta0, kt, mu, v0, w0) = (0.2, 2500.0, 1e7, 50.0, 2.857e6, 0.3, 1.0, 50.0);
    let (m, radius) = (sphere_mass(d, rho), d / 2.0);
    let c = eta0 * m;
    let r = impact(json!({
        "diameter_m": d, "density_kg_m3": rho, "target": "rigid", "velocity_m_per_s": v0,
        "spin_rad_per_s": w0,
        "law": {"type": "kelvin_voigt", "stiffness_n_per_m": kn, "damping_n_s_per_m": c, "contact_end": "zero_overlap"},
        "tangential": {"friction_coefficient": mu, "stiffness_ratio": kt / kn},
        "curve_points": 0,
    }))
    .await;
    let (e, pull) = dashpot(m, kn, c, v0);
    let (ours, theirs) = sliding_dvt(mu, e, pull, v0);
    let vx_out = assert_sliding(&r, e, ours, 0.0, w0, radius, 1e-3);
    // LAMMPS' analytic check at its tolerance, and its numbers against its convention
    assert!(rel(vx_out, mu * (1.0 + e) * v0) < 0.01);
    assert!(rel(0.577446635648486, theirs) < 1e-3, "{theirs}");
    assert!(rel(0.922745241145329, e * v0) < 1e-4);
    assert!(rel(35.5638341087875, w0 - 2.5 * theirs / radius) < 1e-3);
    assert!(rel(vx_out, 0.577446635648486) < 1e-3, "granulab {vx_out} vs LAMMPS");
}
