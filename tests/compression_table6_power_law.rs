//! Table 6 (zeolite 13X, d = 1.62 mm, 2.2 / 5.2 / 8.2 / 11.2 N × 5 cycles) reproduced by
//! the power-law plastic law (beyond the paper), fitted to the table's first cycles.

mod common;

use common::table6::{AMPLITUDES, D, E_EQ, W_EL_UJ, W_L_PER_MASS, W_L_UJ, mass};
use granulab::rigs::compression::fit::{Family, Problem, Row, Scales, fit, program};
use granulab::rigs::compression::hardening::Hardening;
use granulab::rigs::compression::{Breakage, Machine, Specimen, run};

fn table6_problem() -> Problem {
    Problem {
        rows: (0..4)
            .map(|i| Row {
                amplitude: AMPLITUDES[i],
                repeats: 5,
                loading_work: Some(W_L_UJ[i] * 1e-6),
                elastic_work: Some(W_EL_UJ[i] * 1e-6),
                restitution: None,
                plastic_displacement: None,
            })
            .collect(),
        diameter: D,
        mass: mass(),
        family: Family::PowerLawPlasticHertzian,
        alpha: Some(2.0),
        scales: Scales {
            relative: 0.05,
            restitution: 0.01,
        },
        max_evaluations: 800,
        deadline: None,
    }
}

#[test]
fn the_fitted_power_law_granule_reproduces_table6() {
    let f = fit(&table6_problem()).expect("fit");
    eprintln!("{:?}", f.parameters);
    for i in 0..4 {
        let r = f.rows[i];
        let e = r.restitution;
        let w = r.loading_work / mass();
        eprintln!("{i}: e {e:.3} W_L/m {w:.2} W_el {:.2} µJ", r.elastic_work * 1e6);
    }
    // Figs. 29–30 with the preset's α = 2: e_eq drops at each new amplitude and recovers
    // within its five cycles
    let spec = Specimen {
        law: f.law,
        diameter: D,
        mass: mass(),
        hardening: Hardening::of(&f.law, D, 2.0, None),
    };
    let machine = Machine {
        sampling_hz: 200.0,
        ..Machine::default()
    };
    let r = run(
        &spec,
        None,
        &program(&table6_problem().rows),
        &machine,
        &Breakage::default(),
        None,
    );
    let e: Vec<f64> = r.cycles.iter().map(|c| c.equivalent_restitution).collect();
    assert_eq!(e.len(), 20);
    for k in 0..4 {
        assert!(e[5 * k + 4] > e[5 * k] + 0.2, "{k}: {e:?}");
        assert!((1..5).all(|j| e[5 * k + j] > e[5 * k + j - 1]), "{k}: {e:?}");
        if k > 0 {
            assert!(e[5 * k] < e[5 * k - 1] - 0.2, "{k}: {e:?}");
        }
    }
    for i in 0..4 {
        let r = f.rows[i];
        assert!((r.restitution - E_EQ[i]).abs() <= 0.03, "{i}: {r:?}");
        assert!(
            (r.loading_work / mass() / W_L_PER_MASS[i] - 1.0).abs() <= 0.15,
            "{i}: {r:?}"
        );
        assert!((r.elastic_work * 1e6 / W_EL_UJ[i] - 1.0).abs() <= 0.15, "{i}: {r:?}");
    }
}
