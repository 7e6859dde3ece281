//! The compression rig's core (src/rigs/compression): programs, equilibrium of the two
//! contacts in series with the frame, the sensor, breakage and its detection, cycles —
//! each checked against a closed form or an independent value.

use granulab::contact::hertz::Hertz;
use granulab::contact::{AnyLaw, Compressed, NormalLaw};
use granulab::materials::library;
use granulab::rigs::compression::result::EventKind;
use granulab::rigs::compression::{
    Breakage, Control, EndReason, Machine, Program, Specimen, Step, Until, estimate_samples, run,
};

const D: f64 = 1.8e-3;
const E_STAR: f64 = 2.0 * 14.5e9 / 0.9375;
const V: f64 = 2e-5;

fn hertz() -> Specimen {
    Specimen {
        law: AnyLaw::Hertz(Hertz::new(E_STAR, 0.5 * D).unwrap()),
        diameter: D,
        mass: std::f64::consts::PI / 6.0 * D.powi(3) * 1040.0,
        hardening: None,
    }
}

/// A library preset as the rig's specimen, cyclic hardening switched off.
fn preset_specimen(id: &str) -> Specimen {
    let m = library().get(id).unwrap();
    Specimen {
        law: m.compression_law,
        diameter: m.diameter.value,
        mass: m.mass(),
        hardening: None,
    }
}

fn load_unload(f: f64) -> Program {
    Program {
        pretest: None,
        steps: vec![
            Step::Load {
                control: Control::Position,
                speed: V,
                force_rate: 0.0,
                until: Until::Force(f),
            },
            Step::Unload {
                control: Control::Position,
                speed: V,
                force_rate: 0.0,
                until: Until::Force(0.0),
            },
        ],
    }
}

fn test(spec: &Specimen, p: &Program, m: &Machine, b: &Breakage) -> granulab::rigs::compression::CompressionResult {
    let steps = p.expand().unwrap();
    run(spec, p.pretest, &steps, m, b, None)
}

#[test]
fn hertz_compression_follows_eq10_and_the_punch_speed() {
    let r = test(&hertz(), &load_unload(5.0), &Machine::default(), &Breakage::default());
    assert_eq!(r.end_reason, EndReason::ProgramComplete);
    let c = &r.curve;
    let top = c.force_n.iter().cloned().fold(0.0, f64::max);
    assert!(
        (top - 5.0).abs() < 1e-12,
        "the load step ends exactly at its criterion: {top}"
    );
    let i_top = c.force_n.iter().position(|f| *f == top).unwrap();
    for i in 1..=i_top {
        // Eq. 10 inverted: s = (6F/(E*√d))^{2/3}, the paper's E*, total displacement
        let s = (6.0 * c.force_n[i] / (E_STAR * D.sqrt())).powf(2.0 / 3.0);
        assert!((c.displacement_m[i] - s).abs() < 1e-12 * s.max(1e-9), "sample {i}");
        // the time axis follows the punch speed
        assert!((c.time_s[i] - c.displacement_m[i] / V).abs() < 1e-9 * c.time_s[i].max(1e-6));
    }
    // 1 kHz at 0.02 mm/s: one sample per 20 nm
    assert!((c.displacement_m[2] - c.displacement_m[1] - 2e-8).abs() < 1e-15);
    // elastic: the cycle returns its work, W_L = (2/5) F s (Eq. 12 in compression)
    let cy = &r.cycles[0];
    let s_top = (6.0 * 5.0 / (E_STAR * D.sqrt())).powf(2.0 / 3.0);
    assert!(
        (cy.loading_work_j / (0.4 * 5.0 * s_top) - 1.0).abs() < 1e-5,
        "{}",
        cy.loading_work_j
    );
    assert!((cy.equivalent_restitution - 1.0).abs() < 1e-5);
    assert!(cy.plastic_displacement_m.abs() < 1e-15);
    let kinds: Vec<EventKind> = r.events.iter().map(|e| e.kind).collect();
    assert_eq!(kinds, vec![EventKind::Reversal, EventKind::Unloaded]);
    assert!(estimate_samples(&hertz(), &load_unload(5.0).expand().unwrap(), &Machine::default()) >= r.samples as f64);
}

#[test]
fn a_frame_in_series_adds_its_compliance() {
    let k = 1e6;
    let m = Machine {
        frame_stiffness: Some(k),
        ..Machine::default()
    };
    let r = test(&hertz(), &load_unload(5.0), &m, &Breakage::default());
    let c = &r.curve;
    for i in 1..c.force_n.len() / 2 {
        let s = (6.0 * c.force_n[i] / (E_STAR * D.sqrt())).powf(2.0 / 3.0);
        assert!(
            (c.displacement_m[i] - (s + c.force_n[i] / k)).abs() < 1e-12,
            "sample {i}"
        );
    }
}

#[test]
fn sodium_benzoate_loads_on_eq35_and_releases_f_squared_over_2k() {
    let m = library().get("sodium_benzoate_coarse").unwrap();
    let d = m.diameter.value;
    let spec = preset_specimen("sodium_benzoate_coarse");
    let AnyLaw::Plastic(p) = m.compression_law else {
        panic!("plastic preset")
    };
    let r = test(&spec, &load_unload(11.5), &Machine::default(), &Breakage::default());
    let c = &r.curve;
    let i_top = c.force_n.iter().position(|f| (*f - 11.5).abs() < 1e-12).unwrap();
    for i in 1..=i_top {
        // Eq. 35: F = π R1 p_F s with s the total displacement
        let f = std::f64::consts::PI * 0.5 * d * p.yield_pressure * c.displacement_m[i];
        assert!((c.force_n[i] - f).abs() < 1e-9 * f.max(1e-6), "sample {i}");
    }
    // linear unloading of both contacts in series: k_wgw = k_U/2, W_el = F_U²/(2 k_wgw)
    let k_u = match p.unloading {
        granulab::contact::unloading::Unloading::Linear { stiffness } => stiffness,
        _ => panic!("linear unloading"),
    };
    let w_el = 11.5f64.powi(2) / (2.0 * 0.5 * k_u);
    let cy = &r.cycles[0];
    assert!(
        (cy.elastic_work_j / w_el - 1.0).abs() < 1e-9,
        "{} vs {w_el}",
        cy.elastic_work_j
    );
    // W_L = ½ F_U s_U (Eq. 40), the trapezoid is exact on a straight line
    let s_u = 11.5 / (std::f64::consts::PI * 0.5 * d * p.yield_pressure);
    assert!((cy.loading_work_j / (0.5 * 11.5 * s_u) - 1.0).abs() < 1e-9);
    assert!((cy.accumulated_plastic_displacement_m - (s_u - 11.5 / (0.5 * k_u))).abs() < 1e-12);
}

#[test]
fn breakage_is_detected_as_a_drop_from_the_peak() {
    let m = library().get("gamma_alumina").unwrap();
    let spec = preset_specimen("gamma_alumina");
    let p = Program {
        pretest: None,
        steps: vec![Step::Load {
            control: Control::Position,
            speed: V,
            force_rate: 0.0,
            until: Until::Break,
        }],
    };
    let b = Breakage {
        force: Some(20.0),
        ..Breakage::default()
    };
    let r = test(&spec, &p, &Machine::default(), &b);
    assert_eq!(r.end_reason, EndReason::BreakDetected);
    assert_eq!(r.summary.breakage_force_n, Some(20.0));
    let peak = r.curve.force_n.iter().cloned().fold(0.0, f64::max);
    assert!((peak - 20.0).abs() < 1e-9, "{peak}");
    assert!(*r.curve.force_n.last().unwrap() < 0.2 * peak);
    let kinds: Vec<EventKind> = r.events.iter().map(|e| e.kind).collect();
    assert_eq!(
        kinds,
        vec![EventKind::Yield, EventKind::Break, EventKind::BreakDetected]
    );
    // the yield event at the preset's yield point: F_F = 8.5 N, s_F = 12.5 µm (Table 3)
    assert!((r.summary.yield_force_n.unwrap() - 8.5).abs() < 1e-9);
    assert!((r.summary.yield_displacement_m.unwrap() - 12.5e-6).abs() < 1e-15);
    // the work to breakage is the area under the loading curve up to F_B
    let w: f64 = r.cycles.iter().map(|c| c.loading_work_j).sum();
    assert!((r.summary.work_to_breakage_j.unwrap() - w).abs() < 1e-15 * w.max(1.0) + 1e-15);
    let exact = Compressed(m.compression_law)
        .closed_loading_work(r.summary.breakage_displacement_m.unwrap())
        .unwrap();
    assert!((w / exact - 1.0).abs() < 1e-4, "{w} vs {exact}");
}

#[test]
fn an_unreachable_force_ends_at_the_position_limit() {
    let r = test(&hertz(), &load_unload(9e3), &Machine::default(), &Breakage::default());
    assert_eq!(r.end_reason, EndReason::PositionLimit);
    assert!(r.end_detail.contains("9e-4 m"), "{}", r.end_detail);
    assert!((r.curve.displacement_m.last().unwrap() - 0.5 * D).abs() < 1e-15);
}

#[test]
fn the_sensor_is_seeded() {
    let noisy = |seed| Machine {
        force_noise: 0.01,
        force_resolution: 1e-3,
        seed,
        ..Machine::default()
    };
    let a = test(&hertz(), &load_unload(5.0), &noisy(3), &Breakage::default());
    let b = test(&hertz(), &load_unload(5.0), &noisy(3), &Breakage::default());
    let c = test(&hertz(), &load_unload(5.0), &noisy(4), &Breakage::default());
    assert_eq!(a.curve, b.curve);
    assert_ne!(a.curve.force_n, c.curve.force_n);
    // readings on the resolution grid, noise of the stated size around the true force
    let clean = test(&hertz(), &load_unload(5.0), &Machine::default(), &Breakage::default());
    let n = clean.curve.force_n.len().min(a.curve.force_n.len());
    let diffs: Vec<f64> = (0..n).map(|i| a.curve.force_n[i] - clean.curve.force_n[i]).collect();
    let rms = (diffs.iter().map(|d| d * d).sum::<f64>() / n as f64).sqrt();
    assert!((rms - 0.01).abs() < 0.002, "{rms}");
    assert!(
        a.curve
            .force_n
            .iter()
            .all(|f| ((f / 1e-3).round() * 1e-3 - f).abs() < 1e-12)
    );
}

#[test]
fn cycles_at_constant_amplitude_without_hardening() {
    // Without the cyclic hardening of Eqs. 54–60 (switched off here), reloading to the
    // same amplitude follows the unloading curve: plastic displacement in cycle 1 only,
    // e_eq = 1 after it.
    let spec = preset_specimen("zeolite_13x");
    let p = Program {
        pretest: None,
        steps: vec![Step::Cycle {
            count: 5,
            steps: load_unload(7.0).steps,
        }],
    };
    let r = test(&spec, &p, &Machine::default(), &Breakage::default());
    assert_eq!(r.cycles.len(), 5);
    assert!(r.cycles[0].plastic_displacement_m > 1e-7);
    for c in &r.cycles[1..] {
        assert!(c.plastic_displacement_m.abs() < 1e-12);
        assert!(
            (c.equivalent_restitution - 1.0).abs() < 1e-4,
            "{}",
            c.equivalent_restitution
        );
    }
    // the first cycle's e_eq is the preset's Table 7 calibration at its own load (7.3 N):
    // at 7 N it lies close to it
    assert!(
        (r.cycles[0].equivalent_restitution - 0.52).abs() < 0.03,
        "{}",
        r.cycles[0].equivalent_restitution
    );
}

#[test]
fn bad_programs_are_refused_with_the_step_and_field() {
    let load = |speed: f64, until: Until| Step::Load {
        control: Control::Position,
        speed,
        force_rate: 0.0,
        until,
    };
    let refused = |steps: Vec<Step>| Program { pretest: None, steps }.expand().expect_err("refused");
    let e = refused(vec![]);
    assert_eq!((e[0].path.clone(), e[0].field), (vec![], "steps"));
    let e = refused(vec![load(-1.0, Until::Force(1.0))]);
    assert_eq!((e[0].path.clone(), e[0].field), (vec![0], "speed_m_per_s"));
    let e = refused(vec![Step::Hold {
        duration: 1e7,
        control: Control::Position,
    }]);
    assert_eq!(e[0].field, "duration_s");
    let e = refused(vec![Step::Cycle {
        count: 1_000_000_000,
        steps: vec![load(V, Until::Force(1.0))],
    }]);
    assert_eq!((e[0].path.clone(), e[0].field), (vec![0], "count"));
    let e = refused(vec![Step::Unload {
        control: Control::Position,
        speed: V,
        force_rate: 0.0,
        until: Until::Break,
    }]);
    assert_eq!(e[0].field, "until");
    let nest = |inner: Vec<Step>| vec![Step::Cycle { count: 2, steps: inner }];
    let e = refused(nest(nest(nest(nest(vec![load(V, Until::Force(1.0))])))));
    assert!(e[0].message.contains("nested"), "{:?}", e);
    // 10 000 × 10 × 2 steps is refused before computing
    let e = refused(vec![Step::Cycle {
        count: 10_000,
        steps: vec![Step::Cycle {
            count: 10,
            steps: load_unload(1.0).steps,
        }],
    }]);
    assert!(e[0].message.contains("at most 20000"), "{:?}", e);
}

#[test]
fn holds_creep_with_the_stated_fraction_and_time() {
    use granulab::contact::{History, Kinematics};
    use granulab::rigs::compression::creep::{CREEP_FRACTION, CREEP_TIME};
    let m = library().get("gamma_alumina").unwrap();
    let spec = preset_specimen("gamma_alumina");
    let law = Compressed(m.compression_law);
    let g = |t: f64| 1.0 - (-t / CREEP_TIME).exp();
    let load = Step::Load {
        control: Control::Position,
        speed: V,
        force_rate: 0.0,
        until: Until::Force(20.0),
    };
    // the state of the law after loading to 20 N, computed here
    let s0 = granulab::numerics::roots::brent(
        |s| law.force(&Kinematics::at(s), &History::default()) - 20.0,
        0.0,
        1e-3,
        1e-16,
    )
    .unwrap()
    .x;
    let mut h = History::default();
    law.advance(&Kinematics::moving(s0, 1.0), &mut h);
    let p0 = law.permanent_overlap(&h);
    // a position hold: the force relaxes along the unloading curve by 5 % of the elastic part
    let p = Program {
        pretest: None,
        steps: vec![
            load.clone(),
            Step::Hold {
                duration: 30.0,
                control: Control::Position,
            },
        ],
    };
    let r = test(&spec, &p, &Machine::default(), &Breakage::default());
    let delta = CREEP_FRACTION * (s0 - p0) * g(30.0);
    let f_end = law.force(&Kinematics::moving(s0 - delta, -1.0), &h);
    assert!(
        (r.curve.force_n.last().unwrap() - f_end).abs() < 1e-6 * f_end,
        "{} vs {f_end}",
        r.curve.force_n.last().unwrap()
    );
    assert!(*r.curve.force_n.last().unwrap() < 20.0 * 0.99);
    // a force hold: the force stays and the punch advances by the creep
    let p = Program {
        pretest: None,
        steps: vec![
            load.clone(),
            Step::Hold {
                duration: 30.0,
                control: Control::Force,
            },
        ],
    };
    let r = test(&spec, &p, &Machine::default(), &Breakage::default());
    assert!((r.curve.force_n.last().unwrap() - 20.0).abs() < 1e-9);
    assert!(
        (r.curve.displacement_m.last().unwrap() - (s0 + delta)).abs() < 1e-12,
        "{}",
        r.curve.displacement_m.last().unwrap()
    );
    // unloaded: 5 % of the permanent deformation recovers; with the punch held at the old
    // permanent displacement the recovered granule presses on it along its unloading line
    let p = Program {
        pretest: None,
        steps: vec![
            load,
            Step::Unload {
                control: Control::Position,
                speed: V,
                force_rate: 0.0,
                until: Until::Force(0.0),
            },
            Step::Hold {
                duration: 10.0,
                control: Control::Position,
            },
        ],
    };
    let r = test(&spec, &p, &Machine::default(), &Breakage::default());
    let k_u = match m.compression_law {
        AnyLaw::ElasticPlastic(l) => match l.unloading {
            granulab::contact::unloading::Unloading::Linear { stiffness } => stiffness,
            _ => panic!("linear"),
        },
        _ => panic!("elastic_plastic"),
    };
    // two contacts in series: k_wgw = k_U/2
    let f_rec = 0.5 * k_u * CREEP_FRACTION * p0 * g(10.0);
    assert!(
        (r.curve.force_n.last().unwrap() - f_rec).abs() < 1e-6 * f_rec,
        "{} vs {f_rec}",
        r.curve.force_n.last().unwrap()
    );
}
