//! Each code's conventions that change a number, sized for one export: the code's value
//! against the value the textbook reading of the same inputs would give, both computed
//! by [`collide`] at the check speed.

use super::codes::{Contact, Convention, Inputs, Model, Setup, lammps};
use super::collision::{Collision, CollisionError, collide};
use super::dashpot::PowerDashpot;
use super::law::CodeLaw;
use super::thornton_ning::ThorntonNing;
use crate::closed_form::restitution::{thornton, thornton_yield_velocity};
use crate::math::Real;
use std::time::Instant;

/// The conventions of `model` for these inputs at `speed`.
pub fn conventions(
    model: Model,
    setup: &Setup,
    inputs: Inputs,
    speed: Real,
    deadline: Option<Instant>,
) -> Result<Vec<Convention>, CollisionError> {
    let m = setup.contact_mass();
    let law = match model.law(setup, inputs) {
        CodeLaw::Dashpot(l) => l,
        CodeLaw::ThorntonNing(l) => return thornton_ning(&l, setup, speed, deadline),
        CodeLaw::Hysteresis(l) => {
            return Ok(vec![Convention {
                name: "characteristic_velocity",
                description: format!(
                    "model hooke/hysteresis loads with hooke's k_n = {:.4e} N/m set by characteristicVelocity (the check velocity), and unloads with k_2 rising with δ_max, so e = √(k_n/k_2) falls with the impact speed; see the mismatch table",
                    l.loading_stiffness
                ),
                relative_size: 0.0,
                compensated: true,
            }]);
        }
    };
    let code = collide(&law, m, speed, deadline)?;
    let c = Context {
        model,
        setup,
        inputs,
        law,
        code,
        speed,
        deadline,
    };
    let mut out = vec![tension(&c.law, &c.code, |l| c.run(l))?];
    if setup.contact == Contact::Particle {
        out.extend(pair(&c));
        return Ok(out);
    }
    out.extend(match model {
        Model::LammpsHertzTsuji | Model::LammpsHertzViscoelastic => lammps_hertz(&c)?,
        Model::LiggghtsHertz | Model::LiggghtsHooke => liggghts_dashpot(&c)?,
        Model::YadeViscoelastic => yade_viscoelastic(&c)?,
        Model::YadeHertzMindlin => yade_hertz_mindlin(&c)?,
        Model::LammpsHooke | Model::LiggghtsThorntonNing | Model::LiggghtsHysteresis => Vec::new(),
    });
    Ok(out)
}

/// What each code's conventions are sized from.
struct Context<'a> {
    model: Model,
    setup: &'a Setup,
    inputs: Inputs,
    law: PowerDashpot,
    code: Collision,
    speed: Real,
    deadline: Option<Instant>,
}

impl Context<'_> {
    /// The impact under another reading of the law.
    fn run(&self, l: &PowerDashpot) -> Result<Collision, CollisionError> {
        collide(l, self.setup.contact_mass(), self.speed, self.deadline)
    }
}

/// A granule–granule contact: the code's pair conventions (E/(2(1−ν²)), R/2, m/2) are
/// Hertz' own, so only the damping inputs' readings remain.
fn pair(c: &Context) -> Vec<Convention> {
    let (name, what) = match c.model {
        Model::LammpsHertzTsuji => ("tsuji_restitution", "damping tsuji's e turned into α(e)"),
        Model::LiggghtsHertz | Model::LiggghtsHooke => ("restitution_formula", "coefficientRestitution (1–1)"),
        Model::YadeViscoelastic => (
            "restitution_sphere_sphere",
            "ViscElMat's en on a sphere–sphere contact whose force is clipped at zero",
        ),
        Model::YadeHertzMindlin => (
            "thornton_restitution",
            "Ip2's en turned into β_n by Thornton et al.'s fit",
        ),
        _ => return Vec::new(),
    };
    vec![Convention {
        name,
        description: format!(
            "granule–granule contact: {what}; e = {:.6} in the input gives {:.6}; the exported value is chosen for the realised one",
            c.inputs.damping, c.code.restitution
        ),
        relative_size: c.code.restitution / c.inputs.damping - 1.0,
        compensated: true,
    }]
}

/// LAMMPS' hertz/material: its (1−ν), the wall without a material, Tsuji's polynomial.
fn lammps_hertz(c: &Context) -> Result<Vec<Convention>, CollisionError> {
    let mut out = Vec::new();
    let nu = c.setup.granule.poisson_ratio;
    // Hertz: (4/3)·E/(2(1−ν²)) for two bodies of the same material
    let textbook = PowerDashpot {
        stiffness: c.law.stiffness / (1.0 + nu),
        ..c.law
    };
    out.push(Convention {
        name: "hertz_material_poisson",
        description: format!(
            "hertz/material writes E/(2(1−ν)) where Hertz has E/(2(1−ν²)): with ν = {nu} the spring is {:.1} % stiffer than the modulus says, and the contact time changes by the amount given; the exported E makes up for it, so it is not the granule's Young's modulus",
            100.0 * nu
        ),
        relative_size: c.code.contact_time_s / c.run(&textbook)?.contact_time_s - 1.0,
        compensated: true,
    });
    let e_eff_code = lammps::hertz_material_k(c.inputs.stiffness, nu) * 0.75 / (1.0 + nu);
    let e_eff_wall = c.setup.effective_modulus(c.inputs.stiffness);
    let real_wall = PowerDashpot {
        stiffness: c.law.stiffness * e_eff_wall / e_eff_code,
        ..c.law
    };
    out.push(Convention {
        name: "wall_material",
        description: "fix wall/gran gives the wall the granule's E and ν (it has no wall material), so the target's own stiffness does not enter; the contact time differs from a wall of the target's material by the amount given, which the exported E makes up for".into(),
        relative_size: c.code.contact_time_s / c.run(&real_wall)?.contact_time_s - 1.0,
        compensated: true,
    });
    if c.model == Model::LammpsHertzTsuji {
        out.push(Convention {
            name: "tsuji_restitution",
            description: format!(
                "damping tsuji turns the e of the input into α(e) by Tsuji's polynomial fit; with this code's force law the restitution realised is not the e written: e = {:.4} in the input gives {:.4}; the exported e is chosen for the realised one",
                c.inputs.damping, c.code.restitution
            ),
            relative_size: c.code.restitution / c.inputs.damping - 1.0,
            compensated: true,
        });
    }
    Ok(out)
}

/// LIGGGHTS' hertz and hooke: the damping from e, hooke's characteristic velocity.
fn liggghts_dashpot(c: &Context) -> Result<Vec<Convention>, CollisionError> {
    let mut out = Vec::new();
    out.push(Convention {
        name: "restitution_formula",
        description: format!(
            "the damping is derived from coefficientRestitution; e = {:.6} in the input gives {:.6}",
            c.inputs.damping, c.code.restitution
        ),
        relative_size: c.code.restitution / c.inputs.damping - 1.0,
        compensated: true,
    });
    if c.model == Model::LiggghtsHooke {
        out.push(Convention {
            name: "characteristic_velocity",
            description: "model hooke sets one linear stiffness from characteristicVelocity (here the check velocity) for every impact: the contact time does not vary with the impact speed as a Hertzian contact's does; see the mismatch table".into(),
            relative_size: 0.0,
            compensated: true,
        });
    }
    Ok(out)
}

/// Yade's ViscElMat against a wall: halved kn and cn.
fn yade_viscoelastic(c: &Context) -> Result<Vec<Convention>, CollisionError> {
    let mut out = Vec::new();
    out.push(Convention {
        name: "wall_halves_stiffness_and_damping",
        description: format!(
            "a wall contact computes both bodies' kn and cn with the sphere's mass and puts them in series, which halves them (\"m/2\"): ViscElMat(tc = {:.4e} s, en = {:.4}) gives t_c = {:.4e} s and e = {:.4} against a wall; the exported tc and en are chosen for what the wall contact realises",
            c.inputs.stiffness, c.inputs.damping, c.code.contact_time_s, c.code.restitution
        ),
        relative_size: c.code.contact_time_s / c.inputs.stiffness - 1.0,
        compensated: true,
    });
    out.push(Convention {
        name: "restitution_against_wall",
        description: "the restitution a wall contact realises against the en of the material".into(),
        relative_size: c.code.restitution / c.inputs.damping - 1.0,
        compensated: true,
    });
    Ok(out)
}

/// Yade's Hertz–Mindlin against a wall: R* = R/2, Thornton's β_n.
fn yade_hertz_mindlin(c: &Context) -> Result<Vec<Convention>, CollisionError> {
    let mut out = Vec::new();
    let full_radius = PowerDashpot {
        stiffness: c.law.stiffness * 2.0_f64.sqrt(),
        damping: c.law.damping * 2.0_f64.sqrt().sqrt(),
        ..c.law
    };
    out.push(Convention {
        name: "wall_radius",
        description: "Ig2_Wall_Sphere_ScGeom gives the wall the sphere's radius, so the Hertz contact has R* = R/2 instead of a flat wall's R: the contact lasts longer by the amount given; the exported Young's modulus makes up for it".into(),
        relative_size: c.code.contact_time_s / c.run(&full_radius)?.contact_time_s - 1.0,
        compensated: true,
    });
    out.push(Convention {
        name: "thornton_restitution",
        description: format!(
            "β_n comes from Thornton et al.'s (2013) fit of the restitution: en = {:.6} gives {:.6}",
            c.inputs.damping, c.code.restitution
        ),
        relative_size: c.code.restitution / c.inputs.damping - 1.0,
        compensated: true,
    });
    Ok(out)
}

/// The dashpot's pull at the end of the contact (codes with tension) or its clip
/// (codes without): the restitution against the other reading.
fn tension(
    law: &PowerDashpot,
    code: &Collision,
    run: impl Fn(&PowerDashpot) -> Result<Collision, CollisionError>,
) -> Result<Convention, CollisionError> {
    let other = run(&PowerDashpot {
        no_tension: !law.no_tension,
        ..*law
    })?;
    Ok(if law.no_tension {
        Convention {
            name: "no_tension",
            description: "the code clips a pulling normal force to zero, so the contact's force ends before the overlap closes; with the dashpot allowed to pull the restitution would differ by the amount given".into(),
            relative_size: code.restitution / other.restitution - 1.0,
            compensated: true,
        }
    } else {
        Convention {
            name: "tension",
            description: "the dashpot may pull the granule back before the overlap closes (the force is not clipped at zero); against a clipped force the restitution differs by the amount given".into(),
            relative_size: code.restitution / other.restitution - 1.0,
            compensated: true,
        }
    })
}

/// thornton_ning's unloading against Thornton's (1997) with the same yield: the code
/// unloads with the radius unchanged; Thornton with the enlarged R_p.
fn thornton_ning(
    law: &ThorntonNing,
    setup: &Setup,
    speed: Real,
    deadline: Option<Instant>,
) -> Result<Vec<Convention>, CollisionError> {
    let code = super::rate_independent::collide(law, setup.contact_mass(), speed, deadline)?;
    // Thornton's v_y is written for a sphere on a wall; a pair is the same impact of the
    // body of m* and R*, whose density is m*/((4/3)πR*³)
    let r = setup.contact_radius();
    let density = setup.contact_mass() / (4.0 / 3.0 * crate::math::PI * r * r * r);
    let v_y = thornton_yield_velocity(law.yield_stress(), law.modulus, density);
    let textbook = thornton(speed, v_y);
    Ok(vec![
        Convention {
            name: "unloading_radius",
            description: format!(
                "thornton_ning unloads with the Hertz tangent of the current overlap and the granule's radius (with zero surface energy its modified radius is R), where Thornton (1997) unloads along a Hertz curve of the enlarged radius R_p: e = {:.4} against Thornton's {:.4} for the same yield (σ_y = {:.3e} Pa, v_y = {:.3} m/s); the exported yield ratio is chosen for the code's e",
                code.restitution,
                textbook,
                law.yield_stress(),
                v_y
            ),
            relative_size: code.restitution / textbook - 1.0,
            compensated: true,
        },
        Convention {
            name: "incremental_force",
            description: "the code integrates the force step by step (f += k_n·Δδ), so its result depends on the step to first order; see timestep".into(),
            relative_size: 0.0,
            compensated: false,
        },
    ])
}
