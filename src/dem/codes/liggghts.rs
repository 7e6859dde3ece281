//! LIGGGHTS-PUBLIC 3.8.0, `pair gran` / `fix wall/gran` normal models as in
//! `normal_model_hertz.h` and `normal_model_hooke.h`:
//!
//! * Y* = 1/((1−ν1²)/Y1 + (1−ν2²)/Y2) with the wall's own material (type 2); a wall's
//!   effective radius is the granule's R and its effective mass the granule's m.
//! * `hertz`: k_n = (4/3)Y*√(Rδ), γ_n = −2√(5/6)·β·√(S_n m) with S_n = 2Y*√(Rδ) and
//!   β = ln e/√(ln²e + π²).
//! * `hooke`: k_n = (16/15)√R·Y*·(15 m V²/(16√R Y*))^(1/5) with V the
//!   `characteristicVelocity`, γ_n = √(4 m k_n/(1 + (π/ln e)²)).
//! * The dashpot may pull before the overlap closes (`limitForce` is off by default).
//! * Two granules (`pair gran`): the same formulas with Y* = Y/(2(1−ν²)),
//!   R* = R/2 and m* = m/2.

use super::{CheckRun, Contact, Inputs, Model, Parameter, Setup, num, run_and_print};
use crate::dem::dashpot::PowerDashpot;
use crate::dem::hysteresis::Hysteresis;
use crate::dem::law::CodeLaw;
use crate::dem::thornton_ning::ThorntonNing;
use crate::math::{PI, Real};

/// coefficientPlasticityDepth of the hysteresis export: δ_lim is at least a tenth of the
/// radius, beyond the overlaps of the impacts exported.
pub const PLASTICITY_DEPTH: Real = 0.05;

/// k_n of `model hooke` (and hooke/hysteresis), N/m.
pub fn hooke_stiffness(setup: &Setup, youngs_modulus: Real) -> Real {
    let (m, r) = (setup.contact_mass(), setup.contact_radius());
    let y = setup.effective_modulus(youngs_modulus);
    let v = setup.reference_speed;
    16.0 / 15.0 * r.sqrt() * y * (15.0 * m * v * v / (16.0 * r.sqrt() * y)).powf(0.2)
}

/// LIGGGHTS' β from the coefficient of restitution (≤ 0).
pub fn beta(e: Real) -> Real {
    if e >= 1.0 {
        return 0.0;
    }
    let l = e.ln();
    l / (l * l + PI * PI).sqrt()
}

/// The force law of a LIGGGHTS model.
pub fn law(model: Model, setup: &Setup, inputs: Inputs) -> CodeLaw {
    let (m, r) = (setup.contact_mass(), setup.contact_radius());
    let y = setup.effective_modulus(inputs.stiffness);
    let e = inputs.damping;
    match model {
        Model::LiggghtsHooke => {
            let v = setup.reference_speed;
            let kn = 16.0 / 15.0 * r.sqrt() * y * (15.0 * m * v * v / (16.0 * r.sqrt() * y)).powf(0.2);
            let gamma = if e >= 1.0 {
                0.0
            } else {
                (4.0 * m * kn / (1.0 + (PI / e.ln()).powi(2))).sqrt()
            };
            CodeLaw::Dashpot(PowerDashpot {
                stiffness: kn,
                exponent: 1.0,
                damping: gamma,
                damping_exponent: 0.0,
                no_tension: false,
            })
        }
        Model::LiggghtsHysteresis => CodeLaw::Hysteresis(Hysteresis::new(
            hooke_stiffness(setup, inputs.stiffness),
            inputs.damping,
            PLASTICITY_DEPTH,
            r,
        )),
        // the yield contact radius is coefficientYieldRatio times the granule's radius,
        // against a wall and another granule alike (tests/dem_codes.rs)
        Model::LiggghtsThorntonNing => CodeLaw::ThorntonNing(ThorntonNing {
            modulus: y,
            radius: r,
            yield_radius: inputs.damping * setup.granule.radius,
        }),
        _ => CodeLaw::Dashpot(PowerDashpot {
            stiffness: 4.0 / 3.0 * y * r.sqrt(),
            exponent: 1.5,
            damping: 2.0 * (5.0_f64 / 6.0).sqrt() * (-beta(e)) * (2.0 * y * r.sqrt() * m).sqrt(),
            damping_exponent: 0.25,
            no_tension: false,
        }),
    }
}

/// The parameters in LIGGGHTS' names.
pub fn parameters(model: Model, setup: &Setup, inputs: Inputs, check: &CheckRun) -> Vec<Parameter> {
    let w = setup.wall_body(inputs.stiffness);
    let mut p = vec![
        Parameter {
            name: "youngsModulus (type 1, granule)".into(),
            value: inputs.stiffness,
            unit: "Pa",
            meaning: "fix property/global youngsModulus peratomtype".into(),
        },
        Parameter {
            name: "youngsModulus (type 2, wall)".into(),
            value: w.youngs_modulus,
            unit: "Pa",
            meaning: "the target's modulus (a rigid target: a wall a million times stiffer)".into(),
        },
        Parameter {
            name: "poissonsRatio (type 1, granule)".into(),
            value: setup.granule.poisson_ratio,
            unit: "1",
            meaning: "fix property/global poissonsRatio peratomtype".into(),
        },
        Parameter {
            name: "poissonsRatio (type 2, wall)".into(),
            value: w.poisson_ratio,
            unit: "1",
            meaning: "the target's Poisson ratio".into(),
        },
    ];
    if model == Model::LiggghtsThorntonNing {
        p.push(Parameter {
            name: "coefficientYieldRatio (type 1)".into(),
            value: inputs.damping,
            unit: "1",
            meaning: "fix property/global coefficientYieldRatio peratomtype: the contact radius at yield over the granule's radius".into(),
        });
        p.push(Parameter {
            name: "surfaceEnergy (1–2)".into(),
            value: 0.0,
            unit: "J/m²",
            meaning: "fix property/global surfaceEnergy peratomtypepair: no adhesion".into(),
        });
        p.push(Parameter {
            name: "coefficientRestitution (1–2)".into(),
            value: 1.0,
            unit: "1",
            meaning: "required by the model for its tangential damping only; the normal force has no dashpot".into(),
        });
    } else if model == Model::LiggghtsHysteresis {
        for (name, value, meaning) in [
            (
                "coefficientMaxElasticStiffness (1–2)",
                inputs.damping,
                "k_2max/k_n: sets the unloading stiffness k_2 = k_n + (k_2max − k_n)δ_max/δ_lim",
            ),
            (
                "coefficientPlasticityDepth (1–2)",
                PLASTICITY_DEPTH,
                "φ_F: δ_lim = k_2max/(k_2max − k_n)·φ_F·2R, here beyond every overlap of the range",
            ),
            ("coefficientAdhesionStiffness (1–2)", 0.0, "k_c/k_n: no adhesion"),
            (
                "coefficientRestitution (1–2)",
                1.0,
                "1: no dashpot (the hysteresis alone dissipates)",
            ),
        ] {
            p.push(Parameter {
                name: name.into(),
                value,
                unit: "1",
                meaning: meaning.into(),
            });
        }
    } else {
        p.push(Parameter {
            name: "coefficientRestitution (1–2)".into(),
            value: inputs.damping,
            unit: "1",
            meaning: "fix property/global coefficientRestitution peratomtypepair".into(),
        });
    }
    if model == Model::LiggghtsHooke || model == Model::LiggghtsHysteresis {
        p.push(Parameter {
            name: "characteristicVelocity".into(),
            value: check.speed,
            unit: "m/s",
            meaning: "fix property/global characteristicVelocity scalar: the speed hooke's stiffness is set for".into(),
        });
    }
    p
}

/// The check input.
pub fn script(model: Model, setup: &Setup, inputs: Inputs, check: &CheckRun) -> String {
    let g = &setup.granule;
    let d = 2.0 * g.radius;
    let w = setup.wall_body(inputs.stiffness);
    let name = match model {
        Model::LiggghtsHooke => "hooke",
        Model::LiggghtsThorntonNing => "thornton_ning",
        Model::LiggghtsHysteresis => "hooke/hysteresis",
        _ => "hertz",
    };
    // thornton_ning has no normal dashpot; its coefficientRestitution damps the tangential
    // force only, and the export's impacts are frictionless
    let e = num(
        if matches!(model, Model::LiggghtsThorntonNing | Model::LiggghtsHysteresis) {
            1.0
        } else {
            inputs.damping
        },
    );
    let char_vel = match model {
        Model::LiggghtsHooke => format!(
            "fix m5 all property/global characteristicVelocity scalar {}\n",
            num(check.speed)
        ),
        Model::LiggghtsHysteresis => format!(
            "fix m5 all property/global characteristicVelocity scalar {v}\n\
             fix m6 all property/global coefficientMaxElasticStiffness peratomtypepair 2 {r} {r} {r} {r}\n\
             fix m7 all property/global coefficientAdhesionStiffness peratomtypepair 2 0.0 0.0 0.0 0.0\n\
             fix m8 all property/global coefficientPlasticityDepth peratomtypepair 2 {p} {p} {p} {p}\n",
            v = num(check.speed),
            r = num(inputs.damping),
            p = num(PLASTICITY_DEPTH)
        ),
        Model::LiggghtsThorntonNing => format!(
            "fix m5 all property/global surfaceEnergy peratomtypepair 2 0.0 0.0 0.0 0.0\n\
             fix m6 all property/global coefficientYieldRatio peratomtype {} {}\n",
            num(inputs.damping),
            num(inputs.damping)
        ),
        _ => String::new(),
    };
    format!(
        "# granulab export: {desc}\n\
         # {version}; {scene} at {v} m/s (no gravity, frictionless).\n\
         # Run: {run}   (another velocity: add -var v <m/s>; the run is long enough for faster impacts)\n\
         atom_style granular\n\
         atom_modify map array\n\
         boundary f f f\n\
         newton off\n\
         communicate single vel yes\n\
         units si\n\
         hard_particles yes\n\
         region reg block {lo} {hi} {lo} {hi} {zlo} {zhi} units box\n\
         create_box 2 reg\n\
         neighbor {skin} bin\n\
         neigh_modify delay 0\n\
         fix m1 all property/global youngsModulus peratomtype {y1} {y2}\n\
         fix m2 all property/global poissonsRatio peratomtype {nu1} {nu2}\n\
         fix m3 all property/global coefficientRestitution peratomtypepair 2 {e} {e} {e} {e}\n\
         fix m4 all property/global coefficientFriction peratomtypepair 2 0.0 0.0 0.0 0.0\n\
         {char_vel}\
         pair_style gran model {name} tangential history\n\
         pair_coeff * *\n\
         timestep {dt}\n\
         {bodies}\
         fix integrate all nve/sphere\n\
         {check}",
        desc = model.description(),
        scene = match setup.contact {
            Contact::Wall => "one granule (type 1) hits the wall z = 0 (type 2)",
            Contact::Particle => "two granules (type 1) collide head-on (pair gran) at the relative speed",
        },
        version = model.code().version(),
        run = model.code().run_command(model.code().input_file(setup.contact)),
        v = num(check.speed),
        lo = num(-3.0 * d),
        hi = num(3.0 * d),
        zlo = num(-3.0 * d),
        zhi = num(3.0 * d),
        skin = num(0.1 * d),
        dt = num(check.dt),
        check = run_and_print(check.steps, setup.contact),
        bodies = bodies(setup, name, check.speed),
        y1 = num(inputs.stiffness),
        y2 = num(w.youngs_modulus),
        nu1 = num(g.poisson_ratio),
        nu2 = num(w.poisson_ratio),
    )
}

/// The wall and the granule, or the two granules, with their velocities.
fn bodies(setup: &Setup, name: &str, speed: Real) -> String {
    let g = &setup.granule;
    let head = format!(
        "variable d equal {d}\n\
         variable R equal v_d/2\n\
         variable v index {v}\n",
        d = num(2.0 * g.radius),
        v = num(speed)
    );
    match setup.contact {
        Contact::Wall => format!(
            "fix wall all wall/gran model {name} tangential history primitive type 2 zplane 0.0\n\
             {head}\
             create_atoms 1 single 0 0 ${{R}}\n\
             set atom 1 diameter ${{d}} density {rho}\n\
             velocity all set 0 0 -${{v}}\n",
            rho = num(g.density)
        ),
        Contact::Particle => format!(
            "{head}\
             variable vh equal 0.5*${{v}}\n\
             create_atoms 1 single 0 0 -${{R}}\n\
             create_atoms 1 single 0 0 ${{R}}\n\
             set atom 1 diameter ${{d}} density {rho}\n\
             set atom 2 diameter ${{d}} density {rho}\n\
             group one id 1\n\
             group two id 2\n\
             velocity one set 0 0 ${{vh}}\n\
             velocity two set 0 0 -${{vh}}\n",
            rho = num(g.density)
        ),
    }
}
