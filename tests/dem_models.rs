//! Each code's force law as granulab models it, against numbers read off the codes
//! themselves: Debian's lammps 20220106, liggghts 3.8.0 and yade 2023.02a run by hand at
//! dt = 1e-9 s (10⁴ steps per contact) for a 1.8 mm, 1040 kg/m³ granule hitting a wall
//! at 1 m/s (inputs below). These pin the quirks even where the packages are absent;
//! tests/dem_codes.rs runs the packages on every export.

use granulab::contact::geometry::ElasticBody;
use granulab::dem::codes::{Contact, GranuleData, Inputs, Model, Setup};
use granulab::dem::collision::collide_law;
use granulab::math::PI;

fn setup(wall: Option<ElasticBody>) -> Setup {
    let (r, rho) = (0.9e-3, 1040.0);
    Setup {
        granule: GranuleData {
            radius: r,
            density: rho,
            mass: 4.0 / 3.0 * PI * r * r * r * rho,
            poisson_ratio: 0.25,
        },
        wall,
        reference_speed: 1.0,
        contact: Contact::Wall,
    }
}

fn check(model: Model, s: &Setup, inputs: Inputs, e_code: f64, tc_code: f64) {
    let c = collide_law(&model.law(s, inputs), s.granule.mass, 1.0, None).unwrap();
    // the codes' own discretisation at 1e-9 s is below 3e-5 in e; t_c is counted in steps
    // of 1e-9 s (up to 1.4e-4 of these contacts)
    assert!(
        (c.restitution / e_code - 1.0).abs() < 5e-5,
        "{model:?}: e {} against {e_code}",
        c.restitution
    );
    assert!(
        (c.contact_time_s / tc_code - 1.0).abs() < 2e-4,
        "{model:?}: t_c {} against {tc_code}",
        c.contact_time_s
    );
}

/// LAMMPS `hertz/material 1e10 0.7 0.25 damping tsuji`: the input e = 0.7 gives 0.7777 —
/// Tsuji's polynomial α(e) and the code's (1−ν) for (1−ν²).
#[test]
fn lammps_tsuji_damping_and_its_modulus() {
    let s = setup(None);
    let i = Inputs {
        stiffness: 1e10,
        damping: 0.7,
    };
    check(Model::LammpsHertzTsuji, &s, i, 0.77766875, 8.913e-06);
}

/// LIGGGHTS `model hertz`, Y = 1e10 / 2.1e11 Pa, ν = 0.25 / 0.3, e = 0.7.
#[test]
fn liggghts_hertz_with_a_wall_of_its_own() {
    let s = setup(Some(ElasticBody {
        youngs_modulus: 2.1e11,
        poisson_ratio: 0.3,
    }));
    let i = Inputs {
        stiffness: 1e10,
        damping: 0.7,
    };
    check(Model::LiggghtsHertz, &s, i, 0.699996856419776, 7.62e-06);
}

/// LIGGGHTS `model thornton_ning`, the same granule and wall, coefficientYieldRatio 0.02,
/// no surface energy (the step's first-order error in the incremental force is 7e-5).
#[test]
fn liggghts_thornton_ning_unloads_with_the_granules_radius() {
    let s = setup(Some(ElasticBody {
        youngs_modulus: 2.1e11,
        poisson_ratio: 0.3,
    }));
    let i = Inputs {
        stiffness: 1e10,
        damping: 0.02,
    };
    let c = collide_law(&Model::LiggghtsThorntonNing.law(&s, i), s.granule.mass, 1.0, None).unwrap();
    assert!((c.restitution / 0.604596039518184 - 1.0).abs() < 2e-4, "{c:?}");
    assert!((c.contact_time_s / 7.613e-06 - 1.0).abs() < 2e-4, "{c:?}");
}

/// Yade `ViscElMat(en=0.7, tc=1e-5)` against `utils.wall`: t_c = 1.41e-5 s and e = 0.788
/// ("m/2" and the clip at zero force).
#[test]
fn yade_viscoelastic_wall_contact_halves_stiffness() {
    let s = setup(None);
    let i = Inputs {
        stiffness: 1e-5,
        damping: 0.7,
    };
    check(Model::YadeViscoelastic, &s, i, 0.7876997335, 1.338e-05);
}

/// Yade `FrictMat(young=1e10, poisson=0.25)` for sphere and wall with
/// `Ip2_FrictMat_FrictMat_MindlinPhys(en=0.7)`: R* = R/2 and Thornton's β_n.
#[test]
fn yade_hertz_mindlin_wall_radius() {
    let s = setup(Some(ElasticBody {
        youngs_modulus: 1e10,
        poisson_ratio: 0.25,
    }));
    let i = Inputs {
        stiffness: 1e10,
        damping: 0.7,
    };
    check(Model::YadeHertzMindlin, &s, i, 0.6997712517, 1.0085e-05);
}
