//! The material library against the paper's Tables 3–7 (tolerances as docs/PHYSICS.md §2–3
//! says they can be met; the values that cannot match are printed, not asserted).

use granulab::closed_form::restitution;
use granulab::contact::cyclic_hardening::CyclicHardening;
use granulab::contact::path_work::works_along_path;
use granulab::contact::plastic::{breakage_strength, compression_contact_radius};
use granulab::contact::{AnyLaw, History, Kinematics, NormalLaw};
use granulab::materials::{Material, library};
use granulab::math::rel_diff;
use granulab::numerics::roots::solve_increasing;

fn preset(id: &str) -> &'static Material {
    library().get(id).unwrap()
}

/// Total displacement at which the compression preset reaches `force` on first loading.
fn displacement_at(m: &Material, force: f64) -> f64 {
    let law = m.compression_contact();
    solve_increasing(
        |s| law.force(&Kinematics::at(s), &History::default()) - force,
        0.0,
        1e-5,
        1e-16,
    )
    .unwrap()
    .x
}

#[test]
fn library_has_every_preset_with_sources() {
    let lib = library();
    let ids: Vec<_> = lib.materials.iter().map(|m| m.id.as_str()).collect();
    assert_eq!(
        ids,
        [
            "gamma_alumina",
            "zeolite_4a",
            "zeolite_13x",
            "sodium_benzoate_fine",
            "sodium_benzoate_coarse",
            "zeolite_13x_table6"
        ]
    );
    // the granule fitted to Table 6 states where its law came from
    let t6 = preset("zeolite_13x_table6");
    assert!(
        t6.calibrations
            .iter()
            .all(|c| c.method.contains("fitted to Table 6") && c.method.contains("not the paper's law"))
    );
    assert!(rel_diff(t6.diameter.value, 1.62e-3) < 1e-15);
    let g = preset("gamma_alumina");
    assert_eq!(g.youngs_modulus.as_ref().unwrap().value, 14.5e9);
    assert_eq!(g.youngs_modulus.as_ref().unwrap().std, Some(0.31e9));
    assert!(rel_diff(g.yield_displacement.as_ref().unwrap().value, 12.5e-6) < 1e-15);
    assert!(g.poisson_ratio.source.contains("assumed"));
    assert!(rel_diff(g.stiffness_elastic_plastic.as_ref().unwrap().value, 1.819e6) < 1e-15);
    assert_eq!(lib.target.youngs_modulus.value, 210e9);
    assert_eq!(lib.air.density.value, 1.19);
    for m in &lib.materials {
        assert!(!m.calibrations.is_empty(), "{} reports its calibrations", m.id);
        assert!(!m.breakage_force.source.is_empty());
    }
}

#[test]
fn table3_elastic_stiffness_at_yield_within_4_percent() {
    for (id, table) in [("gamma_alumina", 2120e3), ("zeolite_4a", 983e3), ("zeolite_13x", 294e3)] {
        let m = preset(id);
        let ff = m.yield_force.as_ref().unwrap().value;
        let sf = m.yield_displacement.as_ref().unwrap().value;
        let law = m.compression_contact();
        // granule stiffness = 2 × rig stiffness (docs/PHYSICS.md §0.6), on the elastic side of s_F
        let k_g = 2.0 * law.stiffness(&Kinematics::moving(sf * (1.0 - 1e-12), 1.0), &History::default());
        assert!(rel_diff(k_g, 3.0 * ff / sf) < 1e-9, "{id}: Hertz gives 3F_F/s_F");
        assert!(rel_diff(k_g, table) < 0.04, "{id}: {k_g} vs Table 3 {table}");
    }
}

#[test]
fn table3_kappa_and_elastic_plastic_stiffness_at_098_fb_route_b() {
    // (id, κ_A table, k_el-pl,g table N/m, tolerance on k): 4A's k_el-pl,g is 11 % off by
    // route B (792 against 893 N/mm, docs/PHYSICS.md §2.1) and cannot meet 5 %.
    for (id, kappa_t, k_t, k_tol) in [
        ("gamma_alumina", 0.79, 1819e3, 0.05),
        ("zeolite_4a", 0.70, 893e3, 0.12),
        ("zeolite_13x", 0.81, 256e3, 0.05),
    ] {
        let m = preset(id);
        let sf = m.yield_displacement.as_ref().unwrap().value;
        let fb = m.breakage_force.value;
        let s = displacement_at(m, 0.98 * fb);
        let kappa = 1.0 - (sf / s).cbrt() / 3.0;
        let k_g = 2.0
            * m.compression_contact()
                .stiffness(&Kinematics::moving(s, 1.0), &History::default());
        println!(
            "{id}: kappa_A = {kappa:.3} (Table 3 {kappa_t}), k_el-pl,g = {:.0} N/mm (Table 3 {:.0})",
            k_g / 1e3,
            k_t / 1e3
        );
        assert!(rel_diff(kappa, kappa_t) < 0.05, "{id} kappa {kappa}");
        assert!(rel_diff(k_g, k_t) < k_tol, "{id} k {k_g}");
    }
    // docs/PHYSICS.md §2.1 values: 0.787 / 0.707 / 0.825 and 1750 / 792 / 265 N/mm
    for (id, kappa_p, k_p) in [
        ("gamma_alumina", 0.787, 1750e3),
        ("zeolite_4a", 0.707, 792e3),
        ("zeolite_13x", 0.825, 265e3),
    ] {
        let m = preset(id);
        let sf = m.yield_displacement.as_ref().unwrap().value;
        let s = displacement_at(m, 0.98 * m.breakage_force.value);
        assert!((1.0 - (sf / s).cbrt() / 3.0 - kappa_p).abs() < 0.0015, "{id}");
        let k_g = 2.0
            * m.compression_contact()
                .stiffness(&Kinematics::moving(s, 1.0), &History::default());
        assert!(rel_diff(k_g, k_p) < 0.003, "{id} {k_g}");
    }
}

#[test]
fn table4_contact_diameters_eq34_and_strength_eq53() {
    for (id, d_t, r_sb_t, sigma_t) in [
        ("sodium_benzoate_fine", 264e-6, 136e-6, 10.5e6),
        ("sodium_benzoate_coarse", 333e-6, 215e-6, 10.7e6),
    ] {
        let m = preset(id);
        let r1 = 0.5 * m.diameter.value;
        let d_k = 2.0 * compression_contact_radius(r1, 40e-6);
        assert!((d_k - d_t).abs() < 1e-6, "{id}: {d_k}");
        let s_b = if id.ends_with("fine") { 43e-6 } else { 66e-6 };
        assert!((compression_contact_radius(r1, s_b) - r_sb_t).abs() < 1.5e-6, "{id}");
        // Eq. 53 with the preset's p_F (from k_pl,g): within 1 % of Table 4's strength
        let sigma = breakage_strength(r1, s_b, m.yield_pressure.value);
        assert!(rel_diff(sigma, sigma_t) < 0.01, "{id}: sigma {sigma}");
        // Eq. 35 force at breakage ≈ F_B (Table 3)
        let f_b = m.compression_contact().force(&Kinematics::at(s_b), &History::default());
        println!("{id}: F(s_B) = {f_b:.2} N, Table 3 F_B = {}", m.breakage_force.value);
    }
    // Table 4's 114 MPa for the fine fraction gives 11.27 MPa in Eq. 53 (docs/PHYSICS.md §2.2)
    assert!((breakage_strength(0.435e-3, 43e-6, 114e6) - 11.27e6).abs() < 0.01e6);
}

#[test]
fn walton_braun_presets_reproduce_measured_restitution() {
    for (id, e_n) in [
        ("gamma_alumina", 0.735),
        ("zeolite_4a", 0.653),
        ("sodium_benzoate_coarse", 0.532),
        ("zeolite_13x", 0.644),
    ] {
        let AnyLaw::WaltonBraun(wb) = preset(id).drop_law else {
            panic!("{id}: drop law is Walton–Braun")
        };
        let e = restitution::walton_braun(wb.loading_stiffness, wb.unloading_stiffness(0.0));
        assert!((e - e_n).abs() < 0.002, "{id}: e = {e}");
    }
    // 13X is calibrated exactly, and the paper's own k_U would give 0.634
    let m = preset("zeolite_13x");
    let AnyLaw::WaltonBraun(wb) = m.drop_law else {
        unreachable!()
    };
    assert!((restitution::walton_braun(wb.loading_stiffness, wb.unloading_stiffness(0.0)) - 0.644).abs() < 1e-12);
    assert!((restitution::walton_braun(256e3, 636e3) - 0.6344).abs() < 1e-4);
    assert!(
        m.calibrations
            .iter()
            .any(|c| c.parameter == "drop_law.unloading_stiffness_n_per_m")
    );
}

#[test]
fn table5_energies_zeolite_4a_within_5_percent_and_report_others() {
    for id in ["gamma_alumina", "zeolite_4a", "zeolite_13x"] {
        let m = preset(id);
        let t5 = m.table5.as_ref().unwrap();
        let sf = m.yield_displacement.as_ref().unwrap().value;
        let s_u = displacement_at(m, t5.force_n);
        let law = m.compression_contact();
        let w_elel = works_along_path(&law, &[0.0, sf], 0.0).loading;
        let w_l = works_along_path(&law, &[0.0, s_u], 0.0).loading;
        let w_elpl = w_l - w_elel;
        let theor = |k: &str| t5.energies_j.iter().find(|e| e.0 == k).unwrap().2;
        println!(
            "{id}: W_el,el = {:.1} µJ (paper {:.1}), W_el-pl = {:.1} µJ (paper {:.1}), W_L = {:.1} µJ (paper {:.1})",
            w_elel * 1e6,
            theor("W_el_el") * 1e6,
            w_elpl * 1e6,
            theor("W_el_pl") * 1e6,
            w_l * 1e6,
            theor("W_L") * 1e6
        );
        // W_el,el = (2/5)F_F s_F (Eq. 38 with the route-B E*), independent of the preset's
        // construction: 42.5 / 328.0 / 4.0 µJ (docs/PHYSICS.md §3)
        let ff = m.yield_force.as_ref().unwrap().value;
        assert!(rel_diff(w_elel, 0.4 * ff * sf) < 1e-9, "{id}: W_el,el {w_elel}");
        if id == "zeolite_4a" {
            // Table 5 (theoretical) against these inputs: W_el,el −4.98 % (the paper's
            // column needs ν = 0.34, docs/PHYSICS.md §3), W_el-pl −1.8 %; asserted as the
            // deviations they are, not under a tolerance that happens to pass
            assert!(
                (w_elel / theor("W_el_el") - 1.0 + 0.0498).abs() < 0.0005,
                "4A W_el,el {w_elel}"
            );
            assert!(
                (w_elpl / theor("W_el_pl") - 1.0 + 0.018).abs() < 0.001,
                "4A W_el-pl {w_elpl}"
            );
        }
        // route B values of docs/PHYSICS.md §3 (198.4 / 169.8 / 203.3 µJ)
        let expected = match id {
            "gamma_alumina" => 198.4e-6,
            "zeolite_4a" => 169.8e-6,
            _ => 203.3e-6,
        };
        assert!(rel_diff(w_elpl, expected) < 0.002, "{id}: {w_elpl}");
    }
}

/// Calibration round trip: the compression presets' linear k_U were calibrated so that
/// e_eq equals Table 7 at Table 5's load; this checks the calibration and the works
/// along the path, not the physics (the compression rig reproduces Table 7 from
/// uncalibrated parameters).
#[test]
fn table7_equivalent_restitution_calibration_round_trip() {
    for (id, force, e_eq) in [
        ("gamma_alumina", 20.0, 0.57),
        ("zeolite_4a", 20.0, 0.50),
        ("zeolite_13x", 7.3, 0.52),
        ("sodium_benzoate_coarse", 11.5, 0.11),
    ] {
        let m = preset(id);
        let s_u = displacement_at(m, force);
        let w = works_along_path(&m.compression_contact(), &[0.0, s_u, 0.0], 0.0);
        let e = w.equivalent_restitution();
        assert!((e - e_eq).abs() < 0.02, "{id}: e_eq = {e}");
        assert!(w.final_force == 0.0 && w.stored.abs() < 1e-15);
        assert!(w.history.plastic_overlap > 0.0, "{id} keeps a permanent deformation");
    }
    // sodium benzoate: e_eq of the plastic preset does not depend on the load (Table 7 remark)
    let m = preset("sodium_benzoate_coarse");
    for f in [3.0, 8.0, 16.0] {
        let s_u = displacement_at(m, f);
        let e = works_along_path(&m.compression_contact(), &[0.0, s_u, 0.0], 0.0).equivalent_restitution();
        assert!((e - 0.11).abs() < 1e-6);
    }
}

#[test]
fn cyclic_hardening_eqs_54_to_60_over_25_cycles() {
    // zeolite 13X of Fig. 21/27: d = 1.68 mm, s_pl,1 = 22 µm, α = 2, F_cyc = 7 N
    let m = preset("zeolite_13x");
    let e_star = 2.0 * 2.3e9 / (1.0 - 0.25f64.powi(2));
    let alpha = m.cyclic_alpha.as_ref().unwrap().value;
    let spl1 = m.cyclic_first_plastic_displacement.as_ref().unwrap().value;
    let model = CyclicHardening::new(e_star, 1.68e-3, spl1, alpha).unwrap();
    let cycles = model.cycles(25, 7.0);
    assert_eq!(cycles.len(), 25);
    for w in cycles.windows(2) {
        // stiffness grows, plastic increments shrink, elastic displacement at the amplitude shrinks
        assert!(w[1].stiffness > w[0].stiffness);
        assert!(w[1].plastic_displacement < w[0].plastic_displacement);
        assert!(w[1].elastic_displacement < w[0].elastic_displacement);
        // the permanent displacement after unloading accumulates (Eq. 58)
        assert!(
            w[1].prior_plastic_displacement + w[1].plastic_displacement
                > w[0].prior_plastic_displacement + w[0].plastic_displacement
        );
    }
    for c in &cycles {
        // Eq. 54 at the amplitude reproduces 7 N; Eq. 57; Eq. 59; Eq. 60 = Eq. 55
        assert!(rel_diff(model.elastic_force(c.cycle, c.elastic_displacement), 7.0) < 1e-10);
        assert!(rel_diff(c.plastic_displacement, spl1 / (c.cycle as f64).powf(alpha)) < 1e-14);
        let sum: f64 = (1..=c.cycle).map(|i| spl1 / (i as f64).powf(alpha)).sum();
        assert!(rel_diff(c.total_displacement, c.elastic_displacement + sum) < 1e-12);
        let prior: f64 = (2..=c.cycle).map(|i| spl1 / ((i - 1) as f64).powf(alpha)).sum();
        let eq60 = 0.25 * e_star * (1.68e-3 * (c.elastic_displacement + prior)).sqrt();
        assert!(rel_diff(c.stiffness, eq60) < 1e-12);
        // stiffness is the derivative of Eq. 54
        let h = 1e-6 * c.elastic_displacement;
        let num = (model.elastic_force(c.cycle, c.elastic_displacement + h)
            - model.elastic_force(c.cycle, c.elastic_displacement - h))
            / (2.0 * h);
        assert!(rel_diff(num, c.stiffness) < 1e-6);
    }
    // first cycle is plain Hertz (Eq. 10)
    assert!(
        rel_diff(
            model.elastic_force(1, 10e-6),
            e_star * 1.68e-3f64.sqrt() * 10e-6f64.powf(1.5) / 6.0
        ) < 1e-12
    );
    // saturation: accumulated plastic displacement tends to s_pl,1 ζ(2) = 36.19 µm
    let total = model.cumulative_plastic_displacement(2000);
    assert!((total - spl1 * std::f64::consts::PI.powi(2) / 6.0).abs() < spl1 * 1e-3);
    // "saturation after ~15 cycles" for α = 2: s_pl,z below 0.5 % of s_pl,1 from z = 15
    assert_eq!(model.cycles_to_saturation(0.005), 15);
}
