//! The one table of the normal laws: names, parameters with units, ranges and defaults,
//! equation numbers and validity. The request parser, `GET /api/v1/models`, the check of
//! openapi.yaml and the page's form all derive from it.

use crate::math::Real;

/// What values a parameter takes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ParamKind {
    /// A number in [min, max] (min excluded when `min_open`).
    Number {
        /// Smallest value.
        min: Real,
        /// Largest value.
        max: Real,
        /// Whether `min` itself is excluded.
        min_open: bool,
        /// Whether `max` itself is excluded.
        max_open: bool,
    },
    /// One of these names.
    Choice(&'static [&'static str]),
}

/// One parameter of a law.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamSpec {
    /// API name (SI, unit in the name where it could be guessed wrong).
    pub name: &'static str,
    /// Unit ("1" for dimensionless, "" for choices).
    pub unit: &'static str,
    /// Values.
    pub kind: ParamKind,
    /// What is used when the parameter is absent, in words.
    pub default: &'static str,
    /// Meaning, with the equation.
    pub description: &'static str,
}

/// One law of the table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LawEntry {
    /// API name (`type`).
    pub name: &'static str,
    /// Display name.
    pub title: &'static str,
    /// Equations of the paper (or the source) the law follows.
    pub equations: &'static str,
    /// Parameters.
    pub params: &'static [ParamSpec],
    /// Validity domain in words.
    pub validity: &'static str,
    /// The normal force F_n of Coulomb's limit |F_t| ≤ μF_n of an oblique impact, and why.
    pub friction_normal_force: &'static str,
}

impl LawEntry {
    /// The parameter of this name.
    pub fn param(&self, name: &str) -> Option<&'static ParamSpec> {
        self.params.iter().find(|p| p.name == name)
    }
}

const fn number(
    name: &'static str,
    unit: &'static str,
    min: Real,
    max: Real,
    min_open: bool,
    default: &'static str,
    description: &'static str,
) -> ParamSpec {
    ParamSpec {
        name,
        unit,
        kind: ParamKind::Number {
            min,
            max,
            min_open,
            max_open: false,
        },
        default,
        description,
    }
}

const fn choice(
    name: &'static str,
    values: &'static [&'static str],
    default: &'static str,
    description: &'static str,
) -> ParamSpec {
    ParamSpec {
        name,
        unit: "",
        kind: ParamKind::Choice(values),
        default,
        description,
    }
}

const E1: ParamSpec = number(
    "youngs_modulus_pa",
    "Pa",
    0.0,
    1e13,
    true,
    "the preset's E1 (Table 3; laws with a yield point: the route-B value implied by the measured yield point)",
    "granule Young's modulus E1; E* follows Eq. (4) with the target",
);
const NU1: ParamSpec = ParamSpec {
    name: "poisson_ratio",
    unit: "1",
    kind: ParamKind::Number {
        min: 0.0,
        max: 0.5,
        min_open: false,
        max_open: true,
    },
    default: "the preset's ν1 (0.25, assumed: the paper gives none)",
    description: "granule Poisson ratio ν1",
};
const P_F: ParamSpec = number(
    "yield_pressure_pa",
    "Pa",
    0.0,
    1e11,
    true,
    "the preset's p_F (route B, 6F_F/(π d s_F) at the granule's diameter d); with E1 or ν1 given, route C (Eq. 28 from the measured F_F)",
    "micro-yield pressure p_F (Eqs. 24–28)",
);
const UNLOADING: ParamSpec = choice(
    "unloading",
    &["hertzian", "linear", "rigid"],
    "linear when unloading_stiffness_n_per_m is given, else hertzian",
    "hertzian: Hertz from the flattened contact (R_p = (2/3)E* a³/F_max, docs/PHYSICS.md §5.7a); linear: k_U (§5.7b); rigid: no recovery",
);
const K_U: ParamSpec = number(
    "unloading_stiffness_n_per_m",
    "N/m",
    0.0,
    1e12,
    true,
    "none (linear unloading needs it)",
    "k_U of linear unloading, per contact; at least the plastic loading stiffness",
);
const STIFFNESS: ParamSpec = number(
    "stiffness_n_per_m",
    "N/m",
    0.0,
    1e12,
    true,
    "none (required)",
    "spring stiffness k",
);
const CONTACT_END: ParamSpec = choice(
    "contact_end",
    &["zero_force", "zero_overlap"],
    "zero_force",
    "zero_force: no tension, the contact ends where the force vanishes; zero_overlap: the force may turn tensile and the contact ends at s = 0 (docs/PHYSICS.md §5.8)",
);

/// Coulomb's normal force of a law without damping.
const FRICTION_WHOLE: &str = "the law's force (it has no viscous part), never negative";

/// Coulomb's normal force of a damped law.
const FRICTION_DAMPED: &str = "the whole force the law produces at that instant, its viscous part included, and none while it is zero or tensile: friction is limited by the traction the contact carries; the elastic part alone would let friction exceed μ times that traction while the dashpot unloads (LAMMPS' granular styles also take the whole force, as |F_n|, so a pulling contact keeps friction there)";

const SMALL_STRAIN: &str = "small strain: s_max/R well below 0.05 (warned above 0.05, refused above 0.5)";

/// Every law of the core.
pub const LAWS: &[LawEntry] = &[
    LawEntry {
        name: "hertz",
        title: "Hertz (elastic)",
        equations: "Eqs. 6, 8, 10–12",
        params: &[E1, NU1],
        validity: SMALL_STRAIN,
        friction_normal_force: FRICTION_WHOLE,
    },
    LawEntry {
        name: "elastic_plastic",
        title: "Antonyuk–Tomas elastic-plastic",
        equations: "Eqs. 22–32 (Hertz below s_F, Eq. 25 above)",
        params: &[E1, NU1, P_F, UNLOADING, K_U],
        validity: SMALL_STRAIN,
        friction_normal_force: FRICTION_WHOLE,
    },
    LawEntry {
        name: "plastic",
        title: "Perfectly plastic",
        equations: "Eqs. 33–36, 40 (F = 2πR p_F s per contact)",
        params: &[
            number(
                "yield_pressure_pa",
                "Pa",
                0.0,
                1e11,
                true,
                "the preset's p_F (k_n,pl,g/(2πR1), Table 3)",
                "plastic yield pressure p_F",
            ),
            choice(
                "unloading",
                &["linear", "rigid"],
                "linear when unloading_stiffness_n_per_m is given, else rigid",
                "linear: k_U ≥ 2πR p_F; rigid: no recovery (e = 0)",
            ),
            K_U,
        ],
        validity: SMALL_STRAIN,
        friction_normal_force: FRICTION_WHOLE,
    },
    LawEntry {
        name: "elastic_perfectly_plastic",
        title: "Elastic-perfectly plastic (force-continuous)",
        equations: "Eq. 41 made force-continuous, corrected Eq. 42 (docs/PHYSICS.md §5.9); F_max by Eq. 64 (hertz geometry) or its truncation counterpart",
        params: &[
            E1,
            NU1,
            P_F,
            UNLOADING,
            K_U,
            choice(
                "plastic_geometry",
                &["truncation", "hertz"],
                "truncation",
                "truncation: a² ≈ 2R s, plastic stiffness 2πR p_F per contact (Eqs. 33–36, 41; F_max = F_F√((12/5)(v/v_F)² − 7/5)); hertz: a² = R s, πR p_F (Thornton; Eq. 64)",
            ),
        ],
        validity: SMALL_STRAIN,
        friction_normal_force: FRICTION_WHOLE,
    },
    LawEntry {
        name: "walton_braun",
        title: "Walton–Braun (linear hysteresis)",
        equations: "Eq. 46 (e = √(k_L/k_U))",
        params: &[
            number(
                "loading_stiffness_n_per_m",
                "N/m",
                0.0,
                1e12,
                true,
                "the preset's k_n,el-pl,g (Table 3; docs/PHYSICS.md §2.7)",
                "loading stiffness k_L",
            ),
            number(
                "unloading_stiffness_n_per_m",
                "N/m",
                0.0,
                1e12,
                true,
                "the preset's k_U (§4.5.1, or calibrated to e_n)",
                "constant unloading stiffness k_U ≥ k_L",
            ),
            number(
                "unloading_slope_per_m",
                "1/m",
                0.0,
                1e9,
                false,
                "none (use a constant k_U)",
                "S of k_U = k_L + S F_max, instead of a constant k_U (docs/PHYSICS.md §4)",
            ),
        ],
        validity: SMALL_STRAIN,
        friction_normal_force: FRICTION_WHOLE,
    },
    LawEntry {
        name: "thornton",
        title: "Thornton (1997) elastic-perfectly plastic",
        equations: "Table 1, Thornton (1997): Hertz geometry, Hertzian unloading",
        params: &[
            E1,
            NU1,
            number(
                "yield_pressure_pa",
                "Pa",
                0.0,
                1e11,
                true,
                "the preset's p_F (as for the elastic-plastic law)",
                "limiting contact pressure p_y",
            ),
        ],
        validity: SMALL_STRAIN,
        friction_normal_force: FRICTION_WHOLE,
    },
    LawEntry {
        name: "kelvin_voigt",
        title: "Kelvin–Voigt (linear spring-dashpot)",
        equations: "Table 1 (Schäfer et al. 1996)",
        params: &[
            STIFFNESS,
            number(
                "damping_n_s_per_m",
                "N s/m",
                0.0,
                1e6,
                false,
                "none (required)",
                "dashpot η",
            ),
            CONTACT_END,
        ],
        validity: SMALL_STRAIN,
        friction_normal_force: FRICTION_DAMPED,
    },
    LawEntry {
        name: "maxwell",
        title: "Maxwell (spring and dashpot in series)",
        equations: "Table 1 (Stronge); e = exp(−π/√(4η²/(km) − 1))",
        params: &[
            STIFFNESS,
            number(
                "damping_n_s_per_m",
                "N s/m",
                0.0,
                1e6,
                true,
                "none (required)",
                "series dashpot η > 0 (η = 0 would be a rigid-plastic contact)",
            ),
        ],
        validity: SMALL_STRAIN,
        friction_normal_force: FRICTION_DAMPED,
    },
    LawEntry {
        name: "hertz_damped",
        title: "Viscoelastic Hertz (Brilliantov et al. 1996)",
        equations: "Table 1 (Brilliantov et al. 1996; docs/PHYSICS.md §4)",
        params: &[
            E1,
            NU1,
            number(
                "dissipation_time_s",
                "s",
                0.0,
                1e-2,
                false,
                "none (required)",
                "dissipative constant A",
            ),
            CONTACT_END,
        ],
        validity: SMALL_STRAIN,
        friction_normal_force: FRICTION_DAMPED,
    },
    LawEntry {
        name: "power_law_plastic",
        title: "Power-law plastic (beyond the paper; Edinburgh-type loading and unloading)",
        equations: "not the paper's: F = k₁δⁿ per contact, k₁ = 2πR p_F δ_ref^{1−n}, δ_ref = R/100 (mean pressure p_F(δ/δ_ref)^{n−1} on the truncated contact of Eq. 33; n = 1 is Eq. 35); unloading F = k₁/λ_P (δⁿ − δ_pⁿ), δ_pⁿ = (1 − λ_P)δ_maxⁿ (Thakur et al. 2014 without adhesion)",
        params: &[
            number(
                "flow_pressure_pa",
                "Pa",
                0.0,
                1e11,
                true,
                "the preset's (zeolite_13x_table6: fitted to Table 6)",
                "flow pressure p_F at the reference overlap δ_ref = R/100",
            ),
            number(
                "flow_exponent",
                "1",
                1.0,
                3.0,
                false,
                "the preset's",
                "exponent n of the loading branch F ∝ δⁿ: 1 constant flow pressure (Eq. 35), above 1 a pressure rising with the contact size",
            ),
            number(
                "plasticity_ratio",
                "1",
                0.0,
                1.0,
                true,
                "the preset's",
                "power unloading: λ_P = k₁/k₂, 1 nonlinear elastic, towards 0 rigid-plastic",
            ),
            choice(
                "unloading",
                &["power", "hertzian"],
                "power when plasticity_ratio is given, else the preset's",
                "power: F = k₁/λ_P (δⁿ − δ_pⁿ) (Edinburgh); hertzian: Hertz with E* from the flattened contact of radius a_max (R_p = 4E* a_max³/(3F_max))",
            ),
            E1,
            NU1,
            number(
                "modulus_exponent",
                "1",
                0.0,
                2.0,
                false,
                "the preset's, else 0",
                "hertzian unloading: β of the unloading modulus E*(a_max/(R/10))^β, rising with the contact size (0: constant E*)",
            ),
        ],
        friction_normal_force: FRICTION_WHOLE,
        validity: "small strain (as the plastic law); fitted to Table 6 for zeolite 13X between 2.2 and 11.2 N: outside the fitted force range the rise of the flow pressure is an extrapolation",
    },
];

/// The law of this name.
pub fn law(name: &str) -> Option<&'static LawEntry> {
    LAWS.iter().find(|l| l.name == name)
}

/// Every law name.
pub fn names() -> Vec<&'static str> {
    LAWS.iter().map(|l| l.name).collect()
}

/// A value given for a parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ParamValue {
    /// A number (SI).
    Number(Real),
    /// A choice.
    Choice(&'static str),
}

/// A law asked for: its table entry and the parameters given (checked against the
/// table's kinds and ranges by whoever builds it).
#[derive(Clone, Debug, PartialEq)]
pub struct LawParams {
    /// The law.
    pub law: &'static LawEntry,
    /// The given parameters.
    pub values: Vec<(&'static str, ParamValue)>,
}

impl LawParams {
    /// A law with no parameters given (everything from the preset).
    pub fn named(law: &'static LawEntry) -> Self {
        LawParams {
            law,
            values: Vec::new(),
        }
    }

    /// The number given for `name`.
    pub fn number(&self, name: &str) -> Option<Real> {
        self.values.iter().find_map(|(n, v)| match v {
            ParamValue::Number(x) if *n == name => Some(*x),
            _ => None,
        })
    }

    /// The choice given for `name`.
    pub fn choice(&self, name: &str) -> Option<&'static str> {
        self.values.iter().find_map(|(n, v)| match v {
            ParamValue::Choice(c) if *n == name => Some(*c),
            _ => None,
        })
    }

    /// With one more parameter.
    pub fn with(mut self, name: &'static str, value: ParamValue) -> Self {
        self.values.push((name, value));
        self
    }
}
