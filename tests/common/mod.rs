//! Shared fixtures of the integration tests.
#![allow(dead_code)]

use granulab::contact::elastic_perfectly_plastic::ElasticPerfectlyPlastic;
use granulab::contact::elastic_plastic::ElasticPlastic;
use granulab::contact::hertz::Hertz;
use granulab::contact::hertz_damped::HertzDamped;
use granulab::contact::kelvin_voigt::KelvinVoigt;
use granulab::contact::maxwell::Maxwell;
use granulab::contact::plastic::Plastic;
use granulab::contact::thornton::Thornton;
use granulab::contact::unloading::Unloading;
use granulab::contact::walton_braun::WaltonBraun;
use granulab::contact::yield_point::YieldPoint;
use granulab::contact::{AnyLaw, ContactEnd};

/// γ-Al2O3 of the issue: R = 0.9 mm, paper E* for E = 14.5 GPa, ν = 0.25, rigid wall.
pub mod binary;
pub mod http;
pub mod impact;
pub mod table6;

pub const R: f64 = 0.9e-3;
pub const E_STAR: f64 = 2.0 * 14.5e9 / (1.0 - 0.0625);

/// Every law of the core in a representative configuration, point contact.
pub fn all_laws() -> Vec<AnyLaw> {
    let y = YieldPoint::new(E_STAR, R, 700e6).unwrap();
    vec![
        AnyLaw::Hertz(Hertz::new(E_STAR, R).unwrap()),
        AnyLaw::ElasticPlastic(ElasticPlastic::new(y, Unloading::Hertzian).unwrap()),
        AnyLaw::ElasticPlastic(ElasticPlastic::new(y, Unloading::Linear { stiffness: 6e6 }).unwrap()),
        AnyLaw::ElasticPlastic(ElasticPlastic::new(y, Unloading::Rigid).unwrap()),
        AnyLaw::Plastic(Plastic::new(R, 110e6, Unloading::Linear { stiffness: 4e6 }).unwrap()),
        AnyLaw::Plastic(Plastic::new(R, 110e6, Unloading::Rigid).unwrap()),
        AnyLaw::ElasticPerfectlyPlastic(ElasticPerfectlyPlastic::new(y, Unloading::Hertzian).unwrap()),
        AnyLaw::ElasticPerfectlyPlastic(
            ElasticPerfectlyPlastic::new(y, Unloading::Linear { stiffness: 4.0e6 }).unwrap(),
        ),
        AnyLaw::WaltonBraun(WaltonBraun::new(1.819e6, 3.368e6).unwrap()),
        AnyLaw::WaltonBraun(WaltonBraun::force_dependent(1.819e6, 2e4).unwrap()),
        AnyLaw::Thornton(Thornton::new(E_STAR / 2.0, R, 700e6).unwrap()),
        AnyLaw::KelvinVoigt(KelvinVoigt::new(2e6, 0.5, ContactEnd::ZeroForce).unwrap()),
        AnyLaw::KelvinVoigt(KelvinVoigt::new(2e6, 0.5, ContactEnd::ZeroOverlap).unwrap()),
        AnyLaw::Maxwell(Maxwell::new(2e6, 5.0).unwrap()),
        AnyLaw::HertzDamped(HertzDamped::new(E_STAR, R, 1e-6, ContactEnd::ZeroForce).unwrap()),
        AnyLaw::HertzDamped(HertzDamped::new(E_STAR, R, 1e-6, ContactEnd::ZeroOverlap).unwrap()),
    ]
}
