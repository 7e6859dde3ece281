//! Table 6 (zeolite 13X, d = 1.62 mm, 2.2 / 5.2 / 8.2 / 11.2 N × 5 cycles): why the
//! paper's laws cannot reproduce it, with the numbers.
//!
//! The issue asks each amplitude's first-cycle e_eq within ±0.03 of Table 6 and W_L/m
//! within 15 %. Table 3's means do not give it (first test), and no parameter set of the
//! elastic-plastic law does either, with linear or Hertzian unloading and the hardening of
//! Eqs. 54–60 (second test, a Nelder–Mead fit run here). The reason (third test): the
//! energy the paper's granule dissipates in the first cycle of each new amplitude grows as
//! 1 : 3.2 : 5.2 : 7.8, while a plastic branch with a constant flow pressure p_F
//! (F = πR1 p_F κ_A s/2, Eq. 32, κ_A → 1) dissipates in proportion to F_k² − F_{k−1}²,
//! 1 : 4.6 : 8.3 : 12.0; the granule of Table 6 stiffens while it flows, which no law of
//! the paper does. The fitted granule is reported (README, "Choices").

mod common;

use common::http::post_json;
use common::table6::{AMPLITUDES, D, E_EQ, W_EL_UJ, W_L_PER_MASS, W_L_UJ, mass};
use granulab::contact::AnyLaw;
use granulab::contact::elastic_plastic::ElasticPlastic;
use granulab::contact::unloading::Unloading;
use granulab::contact::yield_point::YieldPoint;
use granulab::numerics::optimize::nelder_mead;
use granulab::rigs::compression::hardening::Hardening;
use granulab::rigs::compression::program::ExecutedStep;
use granulab::rigs::compression::{Breakage, Control, Machine, Program, Specimen, Step, Until, run};
use serde_json::{Value, json};

/// The issue's criterion: ±0.03 in e_eq and 15 % in W_L/m at every amplitude.
fn within_issue_tolerance(e: &[f64], w: &[f64]) -> bool {
    (0..4).all(|i| (e[i] - E_EQ[i]).abs() <= 0.03 && (w[i] / W_L_PER_MASS[i] - 1.0).abs() <= 0.15)
}

#[tokio::test]
async fn table3_means_miss_table6_through_the_rig() {
    let steps: Vec<Value> = AMPLITUDES
        .iter()
        .map(|f| {
            json!({"type": "cycle", "count": 5, "steps": [
                {"type": "load", "until": {"force_n": f}}, {"type": "unload", "until": {"force_n": 0}}]})
        })
        .collect();
    let body = json!({"material": "zeolite_13x", "diameter_m": D, "breakage": {"enabled": false},
        "program": {"steps": steps}});
    let (status, _, bytes) = post_json("/api/v1/compression", &body.to_string(), "application/json").await;
    let v: Value = serde_json::from_slice(&bytes).unwrap();
    assert_eq!(status, 200, "{v}");
    let cycles = v["cycles"].as_array().unwrap();
    assert_eq!(cycles.len(), 20);
    let first: Vec<&Value> = cycles.iter().step_by(5).collect();
    let e: Vec<f64> = first
        .iter()
        .map(|c| c["equivalent_restitution"].as_f64().unwrap())
        .collect();
    let w: Vec<f64> = first
        .iter()
        .map(|c| c["loading_work_j"].as_f64().unwrap() / mass())
        .collect();
    // measured 2026-12-14: e_eq 0.51 / 0.54 / 0.61 / 0.67, W_L/m 7.8 / 37.9 / 74.4 / 114.5 J/kg
    let expect_w = [7.8, 37.9, 74.4, 114.5];
    for i in 0..4 {
        assert!((w[i] / expect_w[i] - 1.0).abs() < 0.02, "W_L/m {w:?}");
    }
    // Table 3's granule is about twice as soft in plastic flow as Table 6's: from 5.2 N on
    // its loading work is 96–137 % above the table's
    assert!(!within_issue_tolerance(&e, &w), "e {e:?} W {w:?}");
    for i in 1..4 {
        assert!(
            w[i] > 1.9 * W_L_PER_MASS[i],
            "{i}: {} against {}",
            w[i],
            W_L_PER_MASS[i]
        );
    }
    // each amplitude's first cycle follows the hardened, flattened contact up to the
    // previous amplitude and flows plastically above it: its loading work is less than a
    // virgin granule's, and its plastic displacement larger than the last cycle before it
    for k in 1..4 {
        let before = &cycles[5 * k - 1];
        assert!(
            first[k]["plastic_displacement_m"].as_f64().unwrap()
                > 10.0 * before["plastic_displacement_m"].as_f64().unwrap()
        );
    }
}

/// The stepped program: five load–unload cycles at each amplitude.
fn stepped_program() -> Vec<ExecutedStep> {
    let steps = AMPLITUDES
        .iter()
        .map(|&a| Step::Cycle {
            count: 5,
            steps: vec![
                Step::Load {
                    control: Control::Position,
                    speed: 2e-5,
                    force_rate: 0.0,
                    until: Until::Force(a),
                },
                Step::Unload {
                    control: Control::Position,
                    speed: 2e-5,
                    force_rate: 0.0,
                    until: Until::Force(0.0),
                },
            ],
        })
        .collect();
    Program { pretest: None, steps }.expand().unwrap()
}

/// First-cycle e_eq and W_L/m1 of each amplitude for the elastic-plastic law with yield
/// point (F_F, s_F), the given unloading and the paper's α = 2 (Eq. 57).
fn first_cycles(ff: f64, sf: f64, unloading: Unloading, program: &[ExecutedStep]) -> Option<(Vec<f64>, Vec<f64>)> {
    let y = YieldPoint::from_compression_yield(ff, sf, D).ok()?;
    let law = AnyLaw::ElasticPlastic(ElasticPlastic::new(y, unloading).ok()?);
    let spec = Specimen {
        hardening: Hardening::of(&law, D, 2.0, None),
        law,
        diameter: D,
        mass: mass(),
    };
    let machine = Machine {
        sampling_hz: 200.0,
        ..Machine::default()
    };
    let r = run(&spec, None, program, &machine, &Breakage::default(), None);
    if r.cycles.len() != 20 {
        return None;
    }
    let first = || r.cycles.iter().step_by(5);
    Some((
        first().map(|c| c.equivalent_restitution).collect(),
        first().map(|c| c.loading_work_j / mass()).collect(),
    ))
}

/// The squared errors scaled by the issue's tolerances: ≤ 4 only if every amplitude is
/// within both.
fn misfit(r: Option<(Vec<f64>, Vec<f64>)>) -> f64 {
    match r {
        Some((e, w)) => (0..4)
            .map(|i| ((e[i] - E_EQ[i]) / 0.03).powi(2) + ((w[i] / W_L_PER_MASS[i]).ln() / 0.15).powi(2))
            .sum(),
        None => 1e9,
    }
}

#[test]
fn no_elastic_plastic_granule_reproduces_table6() {
    let program = stepped_program();
    // linear unloading: (F_F, s_F, k_U) on log scales
    let linear = |x: &[f64]| {
        first_cycles(
            x[0].exp(),
            x[1].exp(),
            Unloading::Linear { stiffness: x[2].exp() },
            &program,
        )
    };
    let x0 = [1.4f64.ln(), 8e-6f64.ln(), 1e6f64.ln()];
    let best_linear = nelder_mead(|x| misfit(linear(x)), &x0, &[0.3, 0.3, 0.3], 1e-10, 1500);
    // Hertzian unloading of the flattened contact (Thornton's construction): (F_F, s_F)
    let hertzian = |x: &[f64]| first_cycles(x[0].exp(), x[1].exp(), Unloading::Hertzian, &program);
    let best_hertzian = nelder_mead(|x| misfit(hertzian(x)), &x0[..2], &[0.3, 0.3], 1e-10, 1000);
    for (name, best, r) in [
        ("linear", &best_linear, linear(&best_linear.x)),
        ("hertzian", &best_hertzian, hertzian(&best_hertzian.x)),
    ] {
        let (e, w) = r.unwrap();
        // measured 2026-12-14: linear 21.0 (e 0.51/0.55/0.62/0.68, W_L/m 3.9/19.2/37.8/58.4);
        // Hertzian 14.4 at F_F 0.27 N, s_F 1.5 µm (e 0.63/0.56/0.57/0.59, W_L/m
        // 4.1/19.4/37.3/56.3): the small and the large amplitudes pull apart
        assert!(best.value > 10.0, "{name}: {best:?} e {e:?} W {w:?}");
        assert!(!within_issue_tolerance(&e, &w), "{name}: e {e:?} W {w:?}");
        // the misfit is at the ends: W_L too low at 2.2 N, too high at 11.2 N
        assert!(
            w[0] < 0.8 * W_L_PER_MASS[0] && w[3] > 1.15 * W_L_PER_MASS[3],
            "{name}: {w:?}"
        );
    }
}

#[test]
fn table6_granule_stiffens_while_it_flows() {
    // Table 6 is self-consistent: e_eq = √(W_el/W_L) and W_L/m1 with m1 at d = 1.62 mm
    for i in 0..4 {
        assert!(((W_EL_UJ[i] / W_L_UJ[i]).sqrt() - E_EQ[i]).abs() < 0.006);
        assert!((W_L_UJ[i] * 1e-6 / mass() / W_L_PER_MASS[i] - 1.0).abs() < 0.01);
    }
    // dissipated work of each amplitude's first cycle relative to the first amplitude's
    let dissipated: Vec<f64> = (0..4).map(|i| W_L_UJ[i] - W_EL_UJ[i]).collect();
    let paper: Vec<f64> = dissipated.iter().map(|w| w / dissipated[0]).collect();
    // a constant-p_F plastic branch F = k_pl s (k_pl = πR1 p_F/2 in total displacement)
    // dissipates ∫ F ds between the amplitudes, (F_k² − F_{k−1}²)/(2 k_pl)
    let mut previous = 0.0;
    let constant_pf: Vec<f64> = AMPLITUDES
        .iter()
        .map(|&f| {
            let w = f * f - previous * previous;
            previous = f;
            w / (AMPLITUDES[0] * AMPLITUDES[0])
        })
        .collect();
    // 1 : 3.2 : 5.2 : 7.8 against 1 : 4.6 : 8.3 : 12.0 (70 %, 63 %, 65 % of it)
    assert!(
        (paper[3] - 7.8).abs() < 0.05 && (constant_pf[3] - 12.0).abs() < 0.05,
        "{paper:?} {constant_pf:?}"
    );
    for k in 1..4 {
        assert!(
            paper[k] < 0.71 * constant_pf[k],
            "{k}: {paper:?} against {constant_pf:?}"
        );
    }
    // a plastic branch F ∝ s^n dissipates ∝ F_k^{1+1/n} − F_{k−1}^{1+1/n}: the table's
    // 7.8 at 11.2 N needs n between 1.2 and 1.3, a flow pressure rising with the contact size
    let ratio = |n: f64| {
        let p = 1.0 + 1.0 / n;
        (11.2f64.powf(p) - 8.2f64.powf(p)) / 2.2f64.powf(p)
    };
    assert!(ratio(1.0) > 1.4 * paper[3] && ratio(1.3) < paper[3] && ratio(1.2) > paper[3]);
}
