//! Yade 2023.02a for a sphere against `utils.wall`, as in `ViscoelasticPM.cpp` and
//! `HertzMindlin.cpp` of that version:
//!
//! * `ViscElMat(en, tc)`: each body's k = m_b(π² + ln²en)/tc² and c = −2m_b ln(en)/tc
//!   with m_b the sphere's mass for both (a wall has none), combined in series — so a
//!   wall contact gets half of each ("m/2"): its contact time is about √2·tc and its
//!   restitution is not en. The force is clipped at zero (no tension).
//! * `Ip2_FrictMat_FrictMat_MindlinPhys(en)`: k_n = (3/2)·k_no·√δ with
//!   k_no = (4/3)E*√R*, where a wall contributes the sphere's radius, so R* = R/2;
//!   the dashpot 2β_n√(m k_n) with β_n from Thornton et al. (2013), Eqs. B6–B7; the
//!   force is clipped at zero.
//! * Two spheres of one material: ViscElMat's k and c are computed with
//!   2m1m2/(m1+m2) = m for each and put in series, k = (m/2)(π² + ln²en)/tc², on the
//!   reduced mass m/2 — so a sphere–sphere contact realises tc and en (up to the clip);
//!   MindlinPhys has E* = E/(2(1−ν²)), R* = R/2 and the dashpot's mass m/2.

use super::{CheckRun, Contact, Inputs, Model, Parameter, Setup, num};
use crate::dem::dashpot::PowerDashpot;
use crate::math::{PI, Real};

/// β_n of Thornton et al. (2013), Eqs. B6–B7, as Yade evaluates it.
pub fn thornton_beta(en: Real) -> Real {
    if en >= 1.0 {
        return 0.0;
    }
    let h = [
        -6.918798, -16.41105, 146.8049, -796.4559, 2928.711, -7206.864, 11494.29, -11342.18, 6276.757, -1489.915,
    ];
    let alpha = en * h.iter().rev().fold(0.0, |acc, &hi| acc * en + hi);
    (1.0 / (1.0 - (1.0 + en).powi(2) * alpha.exp()) - 1.0).sqrt()
}

/// The force law of a Yade model.
pub fn law(model: Model, setup: &Setup, inputs: Inputs) -> PowerDashpot {
    let g = &setup.granule;
    let m = g.mass;
    match model {
        Model::YadeViscoelastic => {
            let (tc, en) = (inputs.stiffness, inputs.damping);
            let l = en.ln();
            PowerDashpot {
                stiffness: 0.5 * m * (PI * PI + l * l) / (tc * tc),
                exponent: 1.0,
                damping: 0.5 * m * (-2.0 * l) / tc,
                damping_exponent: 0.0,
                no_tension: true,
            }
        }
        _ => {
            let e_star = setup.effective_modulus(inputs.stiffness);
            let kno = 4.0 / 3.0 * e_star * (0.5 * g.radius).sqrt();
            let m_bar = setup.contact_mass();
            PowerDashpot {
                stiffness: kno,
                exponent: 1.5,
                damping: 2.0 * thornton_beta(inputs.damping) * (m_bar * 1.5 * kno).sqrt(),
                damping_exponent: 0.25,
                no_tension: true,
            }
        }
    }
}

/// The parameters in Yade's names.
pub fn parameters(model: Model, setup: &Setup, inputs: Inputs) -> Vec<Parameter> {
    match model {
        Model::YadeViscoelastic => vec![
            Parameter {
                name: "ViscElMat.tc".into(),
                value: inputs.stiffness,
                unit: "s",
                meaning: "contact time the material is set for (the wall contact lasts longer, see conventions)".into(),
            },
            Parameter {
                name: "ViscElMat.en".into(),
                value: inputs.damping,
                unit: "1",
                meaning: "normal restitution the material is set for (the wall contact realises another)".into(),
            },
        ],
        _ => {
            let w = setup.wall_body(inputs.stiffness);
            vec![
                Parameter {
                    name: "FrictMat.young (granule)".into(),
                    value: inputs.stiffness,
                    unit: "Pa",
                    meaning: "the granule material's Young's modulus".into(),
                },
                Parameter {
                    name: "FrictMat.poisson (granule)".into(),
                    value: setup.granule.poisson_ratio,
                    unit: "1",
                    meaning: "the granule material's Poisson ratio".into(),
                },
                Parameter {
                    name: "FrictMat.young (wall)".into(),
                    value: w.youngs_modulus,
                    unit: "Pa",
                    meaning: "the wall material (a rigid target: a million times stiffer)".into(),
                },
                Parameter {
                    name: "FrictMat.poisson (wall)".into(),
                    value: w.poisson_ratio,
                    unit: "1",
                    meaning: "the wall material's Poisson ratio".into(),
                },
                Parameter {
                    name: "Ip2_FrictMat_FrictMat_MindlinPhys.en".into(),
                    value: inputs.damping,
                    unit: "1",
                    meaning: "normal restitution, turned into β_n by Thornton et al.'s fit".into(),
                },
            ]
        }
    }
}

/// The check script (run with `yade -n -x`).
pub fn script(model: Model, setup: &Setup, inputs: Inputs, check: &CheckRun) -> String {
    let g = &setup.granule;
    let (materials, ip2, law2) = match model {
        Model::YadeViscoelastic => (
            format!(
                "mat = O.materials.append(ViscElMat(en={en}, et=1.0, tc={tc}, density={rho}, frictionAngle=0.0))\nwall_mat = mat\n",
                en = num(inputs.damping),
                tc = num(inputs.stiffness),
                rho = num(g.density)
            ),
            "Ip2_ViscElMat_ViscElMat_ViscElPhys()".to_string(),
            "Law2_ScGeom_ViscElPhys_Basic()",
        ),
        _ => {
            let w = setup.wall_body(inputs.stiffness);
            (
                format!(
                    "mat = O.materials.append(FrictMat(young={e1}, poisson={nu1}, density={rho}, frictionAngle=0.0))\n\
                     wall_mat = O.materials.append(FrictMat(young={e2}, poisson={nu2}, density=7800.0, frictionAngle=0.0))\n",
                    e1 = num(inputs.stiffness),
                    nu1 = num(g.poisson_ratio),
                    rho = num(g.density),
                    e2 = num(w.youngs_modulus),
                    nu2 = num(w.poisson_ratio)
                ),
                format!(
                    "Ip2_FrictMat_FrictMat_MindlinPhys(en=MatchMaker(algo='val', val={en}), es=MatchMaker(algo='val', val={en}))",
                    en = num(inputs.damping)
                ),
                "Law2_ScGeom_MindlinPhys_Mindlin()",
            )
        }
    };
    format!(
        "# granulab export: {desc}\n\
         # {version}; {scene} at {v} m/s (no gravity, frictionless).\n\
         # Run: {run}   (another velocity: add it after the file name, in m/s)\n\
         import sys\n\
         R = {r}\n\
         v = float(sys.argv[1]) if len(sys.argv) > 1 else {v}\n\
         {materials}\
         {bodies}\
         # the contact time: the steps with a wall force times the step\n\
         steps_with_force = [0]\n\
         def count_force():\n\
         \x20   if O.forces.f(ball)[2] != 0.0:\n\
         \x20       steps_with_force[0] += 1\n\
         O.engines = [\n\
         \x20   ForceResetter(),\n\
         \x20   InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()], verletDist=0),\n\
         \x20   InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()], [{ip2}], [{law2}]),\n\
         \x20   PyRunner(command='count_force()', iterPeriod=1),\n\
         \x20   NewtonIntegrator(damping=0, gravity=(0, 0, 0)),\n\
         ]\n\
         O.dt = {dt}\n\
         {start}\
         O.run({steps}, True)\n\
         tc = steps_with_force[0] * O.dt\n\
         print(\"granulab_check e=%.15g tc=%.15g\" % ({e}, tc))\n",
        desc = model.description(),
        scene = match setup.contact {
            Contact::Wall => "one sphere hits utils.wall z = 0",
            Contact::Particle => "two spheres of the material collide head-on at the relative speed",
        },
        bodies = match setup.contact {
            Contact::Wall =>
                "wall = O.bodies.append(utils.wall(0.0, axis=2, sense=1, material=wall_mat))\nball = O.bodies.append(utils.sphere((0, 0, R), R, material=mat))\n",
            Contact::Particle =>
                "ball = O.bodies.append(utils.sphere((0, 0, -R), R, material=mat))\nother = O.bodies.append(utils.sphere((0, 0, R), R, material=mat))\n",
        },
        start = match setup.contact {
            Contact::Wall => "O.bodies[ball].state.vel = (0, 0, -v)\n",
            Contact::Particle =>
                "O.bodies[ball].state.vel = (0, 0, 0.5 * v)\nO.bodies[other].state.vel = (0, 0, -0.5 * v)\n",
        },
        e = match setup.contact {
            Contact::Wall => "O.bodies[ball].state.vel[2] / v",
            Contact::Particle => "(O.bodies[other].state.vel[2] - O.bodies[ball].state.vel[2]) / v",
        },
        version = model.code().version(),
        run = model.code().run_command(model.code().input_file(setup.contact)),
        r = num(g.radius),
        v = num(check.speed),
        dt = num(check.dt),
        steps = check.steps,
    )
}
