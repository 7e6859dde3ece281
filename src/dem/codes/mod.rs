//! The DEM codes granulab exports to, each code's normal models as it implements them
//! for a granule–wall contact (its effective radius and mass of a wall, its damping
//! definitions and its quirks, each read off the code and checked by running the
//! Debian package: tests/dem_codes.rs), and a check script in its own input language.
//!
//! Versions: LAMMPS 7 Jan 2022 (Debian `lammps` 20220106), LIGGGHTS-PUBLIC 3.8.0
//! (Debian `liggghts`), Yade 2023.02a (Debian `yade`).

pub mod lammps;
pub mod liggghts;
pub mod yade;

use super::law::CodeLaw;
use crate::contact::geometry::ElasticBody;
use crate::math::{PI, Real};

/// A DEM code.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Code {
    /// LAMMPS (GRANULAR package).
    Lammps,
    /// LIGGGHTS-PUBLIC.
    Liggghts,
    /// Yade.
    Yade,
}

impl Code {
    /// Every code.
    pub const ALL: [Code; 3] = [Code::Lammps, Code::Liggghts, Code::Yade];

    /// API name.
    pub fn name(self) -> &'static str {
        match self {
            Code::Lammps => "lammps",
            Code::Liggghts => "liggghts",
            Code::Yade => "yade",
        }
    }

    /// From the API name.
    pub fn from_name(name: &str) -> Option<Code> {
        Code::ALL.into_iter().find(|c| c.name() == name)
    }

    /// The version whose behaviour granulab reproduces (and CI runs).
    pub fn version(self) -> &'static str {
        match self {
            Code::Lammps => "LAMMPS 7 Jan 2022 (Debian package lammps 20220106)",
            Code::Liggghts => "LIGGGHTS-PUBLIC 3.8.0 (Debian package liggghts 3.8.0)",
            Code::Yade => "Yade 2023.02a (Debian package yade 2023.02a)",
        }
    }

    /// The command that runs an input file.
    pub fn run_command(self, file: &str) -> String {
        match self {
            Code::Lammps => format!("lmp -in {file} -log none -nocite"),
            Code::Liggghts => format!("liggghts -in {file} -log none"),
            Code::Yade => format!("yade -n -x {file}"),
        }
    }

    /// File name of the check input of a contact.
    pub fn input_file(self, contact: Contact) -> &'static str {
        match (self, contact) {
            (Code::Yade, Contact::Wall) => "granulab_check.py",
            (Code::Yade, Contact::Particle) => "granulab_pair_check.py",
            (_, Contact::Wall) => "in.granulab_check",
            (_, Contact::Particle) => "in.granulab_pair_check",
        }
    }

    /// The models of this code.
    pub fn models(self) -> Vec<Model> {
        Model::ALL.into_iter().filter(|m| m.code() == self).collect()
    }
}

/// A normal contact model of one code.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Model {
    /// LAMMPS `hertz/material` with `damping tsuji`.
    LammpsHertzTsuji,
    /// LAMMPS `hertz/material` with `damping viscoelastic`.
    LammpsHertzViscoelastic,
    /// LAMMPS `hooke` with `damping mass_velocity`.
    LammpsHooke,
    /// LIGGGHTS `model hertz` (damping from the coefficient of restitution).
    LiggghtsHertz,
    /// LIGGGHTS `model hooke` (stiffness from the characteristic velocity).
    LiggghtsHooke,
    /// LIGGGHTS `model thornton_ning` (elastic-perfectly plastic, no surface energy).
    LiggghtsThorntonNing,
    /// LIGGGHTS `model hooke/hysteresis` (Walton–Braun-type, no adhesion, no dashpot).
    LiggghtsHysteresis,
    /// Yade `ViscElMat` with `Law2_ScGeom_ViscElPhys_Basic` (en, tc).
    YadeViscoelastic,
    /// Yade `FrictMat` with `Ip2_FrictMat_FrictMat_MindlinPhys(en)` and
    /// `Law2_ScGeom_MindlinPhys_Mindlin`.
    YadeHertzMindlin,
}

impl Model {
    /// Every model.
    pub const ALL: [Model; 9] = [
        Model::LammpsHertzTsuji,
        Model::LammpsHertzViscoelastic,
        Model::LammpsHooke,
        Model::LiggghtsHertz,
        Model::LiggghtsHooke,
        Model::LiggghtsThorntonNing,
        Model::LiggghtsHysteresis,
        Model::YadeViscoelastic,
        Model::YadeHertzMindlin,
    ];

    /// The code.
    pub fn code(self) -> Code {
        match self {
            Model::LammpsHertzTsuji | Model::LammpsHertzViscoelastic | Model::LammpsHooke => Code::Lammps,
            Model::LiggghtsHertz | Model::LiggghtsHooke | Model::LiggghtsThorntonNing | Model::LiggghtsHysteresis => {
                Code::Liggghts
            }
            Model::YadeViscoelastic | Model::YadeHertzMindlin => Code::Yade,
        }
    }

    /// API name (unique within its code).
    pub fn name(self) -> &'static str {
        match self {
            Model::LammpsHertzTsuji => "hertz_tsuji",
            Model::LammpsHertzViscoelastic => "hertz_viscoelastic",
            Model::LammpsHooke => "hooke",
            Model::LiggghtsHertz => "hertz",
            Model::LiggghtsHooke => "hooke",
            Model::LiggghtsThorntonNing => "thornton_ning",
            Model::LiggghtsHysteresis => "hooke_hysteresis",
            Model::YadeViscoelastic => "viscoelastic",
            Model::YadeHertzMindlin => "hertz_mindlin",
        }
    }

    /// From the code and the API name.
    pub fn from_names(code: Code, name: &str) -> Option<Model> {
        code.models().into_iter().find(|m| m.name() == name)
    }

    /// One line on what the model is in its code.
    pub fn description(self) -> &'static str {
        match self {
            Model::LammpsHertzTsuji => {
                "fix wall/gran granular hertz/material E e ν damping tsuji: Hertz spring, dashpot α(e)·√(m k_n) with k_n = (4/3)E_eff·√(Rδ) (Tsuji et al. 1992)"
            }
            Model::LammpsHertzViscoelastic => {
                "fix wall/gran granular hertz/material E η_n0 ν damping viscoelastic: Hertz spring, dashpot η_n0·m·√(Rδ)"
            }
            Model::LammpsHooke => {
                "fix wall/gran granular hooke k_n η_n0 damping mass_velocity: linear spring k_n, dashpot η_n0·m"
            }
            Model::LiggghtsHertz => {
                "pair/wall gran model hertz: Hertz spring (4/3)Y*√(Rδ), dashpot 2√(5/6)·β·√(S_n m), β from the coefficient of restitution"
            }
            Model::LiggghtsHooke => {
                "pair/wall gran model hooke: linear spring from Y* and characteristicVelocity, dashpot from the coefficient of restitution"
            }
            Model::LiggghtsThorntonNing => {
                "pair/wall gran model thornton_ning: elastic-perfectly plastic (Thornton & Ning 1998): Hertz up to the contact radius a_y = coefficientYieldRatio·R, a plastic slope 2Y*a_y beyond, Hertzian unloading; no surface energy, no normal damping"
            }
            Model::LiggghtsHysteresis => {
                "pair/wall gran model hooke/hysteresis: Walton–Braun-type linear loading k_n (hooke's, from characteristicVelocity) and unloading k_2 = k_n + (k_2max − k_n)δ_max/δ_lim; no adhesion, no dashpot"
            }
            Model::YadeViscoelastic => {
                "ViscElMat(en, tc) with Ip2_ViscElMat_ViscElMat_ViscElPhys and Law2_ScGeom_ViscElPhys_Basic: linear spring-dashpot from en and tc"
            }
            Model::YadeHertzMindlin => {
                "FrictMat with Ip2_FrictMat_FrictMat_MindlinPhys(en) and Law2_ScGeom_MindlinPhys_Mindlin: Hertz spring, dashpot 2β_n√(m k_n) with β_n from Thornton et al. (2013)"
            }
        }
    }

    /// How the contact time scales with the stiffness input p_k: t_c ∝ p_k^s (exact
    /// for a rigid wall; the fit iterates).
    pub fn contact_time_exponent(self) -> Real {
        match self {
            Model::LammpsHertzTsuji
            | Model::LammpsHertzViscoelastic
            | Model::LiggghtsHertz
            | Model::LiggghtsHooke
            | Model::LiggghtsThorntonNing
            | Model::LiggghtsHysteresis
            | Model::YadeHertzMindlin => -0.4,
            Model::LammpsHooke => -0.5,
            Model::YadeViscoelastic => 1.0,
        }
    }

    /// The damping input's range and whether the restitution rises with it.
    pub fn damping_range(self) -> DampingRange {
        match self {
            Model::LammpsHertzViscoelastic | Model::LammpsHooke => DampingRange::Coefficient,
            Model::LammpsHertzTsuji => DampingRange::Restitution { lowest: 0.001 },
            // LIGGGHTS refuses a coefficientRestitution of 0.05 or less
            Model::LiggghtsHertz | Model::LiggghtsHooke => DampingRange::Restitution { lowest: 0.0501 },
            Model::LiggghtsThorntonNing => DampingRange::YieldRatio,
            Model::LiggghtsHysteresis => DampingRange::StiffnessRatio,
            _ => DampingRange::Restitution { lowest: 1e-4 },
        }
    }

    /// The code's force law for this granule against this wall with these inputs.
    pub fn law(self, setup: &Setup, inputs: Inputs) -> CodeLaw {
        match self.code() {
            Code::Lammps => CodeLaw::Dashpot(lammps::law(self, setup, inputs)),
            Code::Liggghts => liggghts::law(self, setup, inputs),
            Code::Yade => CodeLaw::Dashpot(yade::law(self, setup, inputs)),
        }
    }

    /// A first guess of the stiffness input for a contact time `tc` (s) at `speed`.
    pub fn stiffness_guess(self, setup: &Setup, tc: Real, speed: Real) -> Real {
        // the Hertz modulus E* (usual) that gives tc for this granule on a rigid wall:
        // t_c = 2.94328·s_max/v with s_max = (15 m v²/(16 E* √R))^(2/5)
        let (m, r) = (setup.contact_mass(), setup.contact_radius());
        let s_max = tc * speed / 2.943_275;
        let e_usual = 15.0 * m * speed * speed / (16.0 * r.sqrt() * s_max.powf(2.5));
        let nu = setup.granule.poisson_ratio;
        match self {
            Model::LammpsHooke => {
                // ω = π/t_c
                m * (PI / tc).powi(2)
            }
            Model::YadeViscoelastic => tc,
            // E of the granule (same material for the wall or the other granule) giving
            // E_eff = E*
            _ => 2.0 * (1.0 - nu * nu) * e_usual,
        }
    }
}

/// The damping input of a model.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum DampingRange {
    /// A coefficient ≥ 0 (0: no damping); the restitution falls as it rises.
    Coefficient,
    /// A coefficient of restitution in [lowest, 1]; the realised one rises with it.
    Restitution {
        /// Smallest value tried.
        lowest: Real,
    },
    /// A yield contact radius over the granule's radius, in (0, ∞): the later the yield,
    /// the higher the restitution (1 for an impact that does not yield).
    YieldRatio,
    /// A ratio of unloading to loading stiffness ≥ 1 (1: elastic); the restitution falls
    /// as it rises.
    StiffnessRatio,
}

/// The granule as the DEM codes see it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GranuleData {
    /// Radius R, m.
    pub radius: Real,
    /// Density, kg/m³.
    pub density: Real,
    /// Mass m = ρ·(4/3)πR³, kg.
    pub mass: Real,
    /// ν1 (the codes' Hertz models need one).
    pub poisson_ratio: Real,
}

/// Which contact an export is for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Contact {
    /// The granule against the wall (LAMMPS `fix wall/gran`, LIGGGHTS `fix wall/gran`,
    /// Yade `utils.wall`): the code's wall conventions, m* = m, the wall's R.
    Wall,
    /// Two identical granules (LAMMPS `pair_style granular`, LIGGGHTS `pair_style gran`,
    /// Yade sphere–sphere): E/(2(1−ν²)), R* = R/2, m* = m/2, at the relative approach
    /// speed.
    Particle,
}

impl Contact {
    /// API name.
    pub fn name(self) -> &'static str {
        match self {
            Contact::Wall => "wall",
            Contact::Particle => "particle",
        }
    }
}

/// The granule and the wall.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Setup {
    /// The granule.
    pub granule: GranuleData,
    /// The wall (`None`: rigid).
    pub wall: Option<ElasticBody>,
    /// The check velocity, m/s (LIGGGHTS' hooke takes it as `characteristicVelocity`).
    pub reference_speed: Real,
    /// The contact exported.
    pub contact: Contact,
}

impl Setup {
    /// m* of the contact, kg: the granule's m against a wall, m/2 for two granules.
    pub fn contact_mass(&self) -> Real {
        match self.contact {
            Contact::Wall => self.granule.mass,
            Contact::Particle => 0.5 * self.granule.mass,
        }
    }

    /// R* of the contact as LAMMPS and LIGGGHTS see it, m: the granule's R against a
    /// wall, R/2 for two granules.
    pub fn contact_radius(&self) -> Real {
        match self.contact {
            Contact::Wall => self.granule.radius,
            Contact::Particle => 0.5 * self.granule.radius,
        }
    }

    /// The same granule in a contact of another kind.
    pub fn with_contact(&self, contact: Contact) -> Setup {
        Setup { contact, ..*self }
    }

    /// The wall as a material for codes that take one: a rigid wall becomes a wall a
    /// million times stiffer than the granule's stiffness input.
    pub fn wall_body(&self, granule_modulus: Real) -> ElasticBody {
        self.wall.unwrap_or(ElasticBody {
            youngs_modulus: 1e6 * granule_modulus,
            poisson_ratio: 0.25,
        })
    }

    /// The usual (Hertz) effective modulus of the contact with the granule's modulus
    /// `e1`, Pa: 1/((1−ν1²)/E1 + (1−ν2²)/E2) with the wall's E2 and ν2, or E1 and ν1 of
    /// the second granule (E1/(2(1−ν1²))).
    pub fn effective_modulus(&self, e1: Real) -> Real {
        let nu1 = self.granule.poisson_ratio;
        let w = match self.contact {
            Contact::Wall => self.wall_body(e1),
            Contact::Particle => ElasticBody {
                youngs_modulus: e1,
                poisson_ratio: nu1,
            },
        };
        1.0 / ((1.0 - nu1 * nu1) / e1 + (1.0 - w.poisson_ratio * w.poisson_ratio) / w.youngs_modulus)
    }
}

/// The two inputs the export fits: one sets the stiffness, one the damping.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inputs {
    /// Stiffness input (E, k_n or t_c, by model), SI.
    pub stiffness: Real,
    /// Damping input (a coefficient or a coefficient of restitution, by model).
    pub damping: Real,
}

/// One input parameter in the code's own name and units.
#[derive(Clone, Debug, PartialEq)]
pub struct Parameter {
    /// The code's name of it.
    pub name: String,
    /// Value, in `unit`.
    pub value: Real,
    /// Unit (SI).
    pub unit: &'static str,
    /// What it is and where it goes.
    pub meaning: String,
}

/// A convention of the code that changes a number, with its size for this export.
#[derive(Clone, Debug, PartialEq)]
pub struct Convention {
    /// Short name.
    pub name: &'static str,
    /// What the code does and what it changes.
    pub description: String,
    /// The relative change of the quantity it names, for this export.
    pub relative_size: Real,
    /// Whether the exported inputs already make up for it.
    pub compensated: bool,
}

/// Everything a check script needs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CheckRun {
    /// Impact speed, m/s.
    pub speed: Real,
    /// Step, s.
    pub dt: Real,
    /// Number of steps (past the end of the contact).
    pub steps: u64,
}

/// The code's parameters, in its own names.
pub fn parameters(model: Model, setup: &Setup, inputs: Inputs, check: &CheckRun) -> Vec<Parameter> {
    match model.code() {
        Code::Lammps => lammps::parameters(model, setup, inputs),
        Code::Liggghts => liggghts::parameters(model, setup, inputs, check),
        Code::Yade => yade::parameters(model, setup, inputs),
    }
}

/// A complete input that runs one impact and prints `granulab_check e=… tc=…`.
pub fn script(model: Model, setup: &Setup, inputs: Inputs, check: &CheckRun) -> String {
    match model.code() {
        Code::Lammps => lammps::script(model, setup, inputs, check),
        Code::Liggghts => liggghts::script(model, setup, inputs, check),
        Code::Yade => yade::script(model, setup, inputs, check),
    }
}

/// The end of a LAMMPS or LIGGGHTS check input: run `steps` steps counting those with a
/// contact force on granule 1, then print the restitution (granule 1's rebound over the
/// impact speed against a wall; the relative rebound of granules 2 and 1 for a pair) and
/// that count times the step.
pub fn run_and_print(steps: u64, contact: Contact) -> String {
    let e = match contact {
        Contact::Wall => "vz[1]/v_v",
        Contact::Particle => "(vz[2]-vz[1])/v_v",
    };
    format!(
        "# the contact time: the steps with a contact force on granule 1 (fz ≠ 0) times the step\n\
         variable on equal \"fz[1] != 0.0\"\n\
         fix contact all ave/time 1 {steps} {steps} v_on\n\
         thermo {steps}\n\
         run {steps}\n\
         variable tc equal f_contact*{steps}*dt\n\
         variable e equal {e}\n\
         print \"granulab_check e=${{e}} tc=${{tc}}\"\n"
    )
}

/// A number for an input file: 12 significant digits.
pub fn num(x: Real) -> String {
    format!("{x:.11e}")
}

impl Model {
    /// Why the exported stiffness input is not the granule's own modulus, in one line.
    pub fn stiffness_note(self) -> &'static str {
        match self {
            Model::LammpsHertzTsuji | Model::LammpsHertzViscoelastic => {
                "E is not the granule's Young's modulus: it is fitted so that LAMMPS' Hertz spring (which writes E/(2(1−ν)) and gives the wall the granule's E and ν) and its dashpot give granulab's contact time, which an elastic-plastic granule lengthens beyond an elastic Hertz contact at its true modulus"
            }
            Model::LammpsHooke => {
                "k_n is a linear spring fitted to granulab's contact time; a granule has no linear stiffness of its own"
            }
            Model::LiggghtsHertz | Model::LiggghtsHooke | Model::LiggghtsHysteresis | Model::LiggghtsThorntonNing => {
                "youngsModulus is not the granule's Young's modulus: it is fitted so that LIGGGHTS' spring (with the wall's material in Y*) gives granulab's contact time, which an elastic-plastic granule lengthens beyond an elastic contact at its true modulus"
            }
            Model::YadeViscoelastic => {
                "tc is the force duration of Yade's linear spring-dashpot, fitted to granulab's contact time; Yade's ViscElMat has no Young's modulus"
            }
            Model::YadeHertzMindlin => {
                "young is not the granule's Young's modulus: it is fitted so that Yade's Hertz spring (with Yade's own effective radius and modulus of a wall contact) gives granulab's contact time, which an elastic-plastic granule lengthens beyond an elastic Hertz contact at its true modulus"
            }
        }
    }
}
