//! LAMMPS 7 Jan 2022, `fix wall/gran granular` (GRANULAR package), as in
//! `src/GRANULAR/fix_wall_gran.cpp` of that version:
//!
//! * `hertz/material E η ν`: k = (4/3)·E/(2(1−ν)) — the code writes (1−ν) where Hertz
//!   has (1−ν²) — and the wall takes the granule's E and ν (the fix has no wall
//!   material); F_e = k·√(Rδ)·δ with R the granule's radius for a flat wall.
//! * `damping tsuji`: η = α(e)·√(m·k·√(Rδ)) with α from Tsuji's polynomial fit
//!   1.2728 − 4.2783e + 11.087e² − 22.348e³ + 27.467e⁴ − 18.022e⁵ + 4.8218e⁶.
//! * `damping viscoelastic`: η = η_n0·m·√(Rδ); `damping mass_velocity`: η = η_n0·m.
//! * m is the granule's mass (a wall is immovable); the dashpot may pull before the
//!   overlap closes (no `limit_damping` in this version).
//!
//! `pair_style granular` (`pair_granular.cpp`) for two identical granules writes Hertz'
//! own E_eff = E/(2(1−ν²)) (k = (4/3)E_eff), R* = R/2 and m* = m/2 in the spring and
//! every dashpot; `hooke`'s k_n is the spring itself.

use super::{CheckRun, Contact, Inputs, Model, Parameter, Setup, num, run_and_print};
use crate::dem::dashpot::PowerDashpot;
use crate::math::Real;

/// Tsuji's α(e) as LAMMPS evaluates it.
pub fn tsuji_alpha(e: Real) -> Real {
    let c = [1.2728, -4.2783, 11.087, -22.348, 27.467, -18.022, 4.8218];
    c.iter().rev().fold(0.0, |acc, &ci| acc * e + ci)
}

/// k of `hertz/material` from E and ν, Pa (the code's E/(2(1−ν))·4/3).
pub fn hertz_material_k(e: Real, nu: Real) -> Real {
    e / (2.0 * (1.0 - nu)) * 4.0 / 3.0
}

/// k of `pair_style granular hertz/material` for two granules of E and ν, Pa:
/// (4/3)·E/(2(1−ν²)).
pub fn pair_material_k(e: Real, nu: Real) -> Real {
    e / (2.0 * (1.0 - nu * nu)) * 4.0 / 3.0
}

/// The force law of a LAMMPS model (the wall's or the pair style's, by `setup.contact`).
pub fn law(model: Model, setup: &Setup, inputs: Inputs) -> PowerDashpot {
    let g = &setup.granule;
    let (m, r) = (setup.contact_mass(), setup.contact_radius());
    match model {
        Model::LammpsHooke => PowerDashpot {
            stiffness: inputs.stiffness,
            exponent: 1.0,
            damping: inputs.damping * m,
            damping_exponent: 0.0,
            no_tension: false,
        },
        _ => {
            let k = match setup.contact {
                Contact::Wall => hertz_material_k(inputs.stiffness, g.poisson_ratio),
                Contact::Particle => pair_material_k(inputs.stiffness, g.poisson_ratio),
            };
            let (damping, q) = if model == Model::LammpsHertzTsuji {
                (tsuji_alpha(inputs.damping) * (m * k * r.sqrt()).sqrt(), 0.25)
            } else {
                (inputs.damping * m * r.sqrt(), 0.5)
            };
            PowerDashpot {
                stiffness: k * r.sqrt(),
                exponent: 1.5,
                damping,
                damping_exponent: q,
                no_tension: false,
            }
        }
    }
}

/// The parameters in LAMMPS' names.
pub fn parameters(model: Model, setup: &Setup, inputs: Inputs) -> Vec<Parameter> {
    let nu = setup.granule.poisson_ratio;
    match model {
        Model::LammpsHooke => vec![
            Parameter {
                name: "k_n".into(),
                value: inputs.stiffness,
                unit: "N/m",
                meaning: "hooke normal stiffness (force/distance)".into(),
            },
            Parameter {
                name: "η_n0".into(),
                value: inputs.damping,
                unit: "1/s",
                meaning: "damping mass_velocity: the dashpot is η_n0·m".into(),
            },
        ],
        _ => vec![
            Parameter {
                name: "E".into(),
                value: inputs.stiffness,
                unit: "Pa",
                meaning: "hertz/material Young's modulus, used for granule and wall alike".into(),
            },
            if model == Model::LammpsHertzTsuji {
                Parameter {
                    name: "e".into(),
                    value: inputs.damping,
                    unit: "1",
                    meaning: "the restitution coefficient damping tsuji turns into α(e); the realised restitution differs (see conventions)".into(),
                }
            } else {
                Parameter {
                    name: "η_n0".into(),
                    value: inputs.damping,
                    unit: "1/(m·s)",
                    meaning: "damping viscoelastic: the dashpot is η_n0·m·√(Rδ)".into(),
                }
            },
            Parameter {
                name: "ν".into(),
                value: nu,
                unit: "1",
                meaning: "hertz/material Poisson ratio".into(),
            },
        ],
    }
}

/// The normal model's arguments (`fix wall/gran granular …` and `pair_coeff * * …` alike).
pub fn normal_args(model: Model, setup: &Setup, inputs: Inputs) -> String {
    let g = &setup.granule;
    match model {
        Model::LammpsHooke => format!(
            "hooke {} {} damping mass_velocity",
            num(inputs.stiffness),
            num(inputs.damping)
        ),
        Model::LammpsHertzTsuji => format!(
            "hertz/material {} {} {} damping tsuji",
            num(inputs.stiffness),
            num(inputs.damping),
            num(g.poisson_ratio)
        ),
        _ => format!(
            "hertz/material {} {} {} damping viscoelastic",
            num(inputs.stiffness),
            num(inputs.damping),
            num(g.poisson_ratio)
        ),
    }
}

/// The check input.
pub fn script(model: Model, setup: &Setup, inputs: Inputs, check: &CheckRun) -> String {
    let g = &setup.granule;
    let d = 2.0 * g.radius;
    let normal = normal_args(model, setup, inputs);
    if setup.contact == Contact::Particle {
        return pair_script(model, setup, &normal, check);
    }
    format!(
        "# granulab export: {desc}\n\
         # {version}; one granule hits the wall z = 0 at {v} m/s (no gravity, frictionless).\n\
         # Run: {run}   (another velocity: add -var v <m/s>; the run is long enough for faster impacts)\n\
         units si\n\
         atom_style sphere\n\
         atom_modify map array\n\
         boundary f f f\n\
         region box block {lo} {hi} {lo} {hi} {zlo} {zhi}\n\
         create_box 1 box\n\
         variable d equal {d}\n\
         variable R equal v_d/2\n\
         variable v index {v}\n\
         create_atoms 1 single 0 0 ${{R}}\n\
         set atom 1 diameter ${{d}} density {rho}\n\
         velocity all set 0 0 -${{v}}\n\
         pair_style zero {cut}\n\
         pair_coeff * *\n\
         neighbor {skin} bin\n\
         fix wall all wall/gran granular {normal} tangential linear_nohistory 0 0 zplane 0.0 NULL\n\
         fix integrate all nve/sphere\n\
         timestep {dt}\n\
         {check}",
        desc = model.description(),
        version = model.code().version(),
        run = model.code().run_command(model.code().input_file(setup.contact)),
        v = num(check.speed),
        d = num(d),
        rho = num(g.density),
        lo = num(-2.0 * d),
        hi = num(2.0 * d),
        zlo = num(-d),
        zhi = num(3.0 * d),
        cut = num(0.5 * d),
        skin = num(0.1 * d),
        dt = num(check.dt),
        check = run_and_print(check.steps, Contact::Wall),
    )
}

/// The check input of two granules colliding head-on.
fn pair_script(model: Model, setup: &Setup, normal: &str, check: &CheckRun) -> String {
    let g = &setup.granule;
    let d = 2.0 * g.radius;
    format!(
        "# granulab export (granule–granule): pair_style granular {normal}\n\
         # {version}; two granules collide head-on at the relative speed {v} m/s (no gravity, frictionless).\n\
         # Run: {run}   (another velocity: add -var v <m/s>; the run is long enough for faster impacts)\n\
         units si\n\
         atom_style sphere\n\
         atom_modify map array\n\
         comm_modify vel yes\n\
         boundary f f f\n\
         region box block {lo} {hi} {lo} {hi} {lo} {hi}\n\
         create_box 1 box\n\
         variable d equal {d}\n\
         variable R equal v_d/2\n\
         variable v index {v}\n\
         variable vh equal 0.5*${{v}}\n\
         create_atoms 1 single 0 0 -${{R}}\n\
         create_atoms 1 single 0 0 ${{R}}\n\
         set atom * diameter ${{d}} density {rho}\n\
         group one id 1\n\
         group two id 2\n\
         velocity one set 0 0 ${{vh}}\n\
         velocity two set 0 0 -${{vh}}\n\
         pair_style granular\n\
         pair_coeff * * {normal} tangential linear_nohistory 0 0\n\
         neighbor {skin} bin\n\
         fix integrate all nve/sphere\n\
         timestep {dt}\n\
         {check}",
        version = model.code().version(),
        run = model.code().run_command(model.code().input_file(setup.contact)),
        v = num(check.speed),
        d = num(d),
        rho = num(g.density),
        lo = num(-3.0 * d),
        hi = num(3.0 * d),
        skin = num(0.1 * d),
        dt = num(check.dt),
        check = run_and_print(check.steps, Contact::Particle),
    )
}
