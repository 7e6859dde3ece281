//! Property tests over random load–unload–reload paths for every law, point contact and
//! compression: the released work never exceeds the received work, forces are finite,
//! and only laws whose definition allows it pull (tension).

use granulab::contact::path_work::works_along_path;
use granulab::contact::{AnyLaw, Compressed, ContactEnd, History, Kinematics, NormalLaw};
use proptest::prelude::*;

mod common;
use common::all_laws;

fn allows_tension(law: &AnyLaw) -> bool {
    law.contact_end() == ContactEnd::ZeroOverlap
}

/// Walk the path point by point (20 substeps a segment), checking every force.
fn check_forces<L: NormalLaw>(law: &L, path: &[f64], speed: f64, tension_ok: bool) -> Result<(), TestCaseError> {
    let mut h = History::default();
    for w in path.windows(2) {
        for i in 1..=20 {
            let s = w[0] + (w[1] - w[0]) * i as f64 / 20.0;
            let rate = if w[1] >= w[0] { speed } else { -speed };
            let k = Kinematics {
                overlap: s,
                rate,
                internal: 0.0,
            };
            let f = law.force(&k, &h);
            prop_assert!(f.is_finite(), "force {f} at s = {s}");
            prop_assert!(law.stiffness(&k, &h).is_finite());
            if !tension_ok {
                prop_assert!(f >= 0.0, "tension {f} at s = {s}");
            }
            law.advance(&k, &mut h);
        }
    }
    Ok(())
}

fn check_works<L: NormalLaw>(law: &L, path: &[f64], speed: f64) -> Result<(), TestCaseError> {
    let w = works_along_path(law, path, speed);
    let tol = 1e-9 * w.loading.abs() + 1e-18;
    prop_assert!(w.loading.is_finite() && w.released.is_finite() && w.stored.is_finite());
    prop_assert!(w.released <= w.loading + tol, "W_el {} > W_L {}", w.released, w.loading);
    prop_assert!(w.stored >= -tol);
    prop_assert!(w.dissipated() >= -tol, "dissipated {}", w.dissipated());
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn no_law_releases_more_than_it_received(
        turns in prop::collection::vec(0.0f64..1.0, 2..12),
        scale_exp in -6.5f64..-3.8,
        speed in prop::sample::select(vec![0.0, 2e-5, 0.3, 4.0]),
    ) {
        let scale = 10f64.powf(scale_exp);
        let mut path = vec![0.0];
        path.extend(turns.iter().map(|t| t * scale));
        path.push(0.0);
        for law in all_laws() {
            check_works(&law, &path, speed)?;
            check_works(&Compressed(law), &path, speed)?;
            check_forces(&law, &path, speed, allows_tension(&law))?;
            check_forces(&Compressed(law), &path, speed, allows_tension(&law))?;
        }
    }
}

#[test]
fn elastic_laws_release_all_the_work_of_a_closed_path() {
    let laws = all_laws();
    let path = [0.0, 3e-5, 1e-5, 4e-5, 0.0];
    for law in &laws[..1] {
        let w = works_along_path(law, &path, 0.0);
        assert!((w.released - w.loading).abs() < 1e-12 * w.loading, "{}", law.name());
    }
    // a hysteretic law dissipates on the same path
    let w = works_along_path(&laws[1], &path, 0.0);
    assert!(w.dissipated() > 0.1 * w.loading);
}
