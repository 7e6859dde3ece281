//! granulab binary. Until the HTTP service lands it prints the built-in material
//! library and the presets' default laws; it does not serve.

use granulab::contact::{AnyLaw, NormalLaw};
use granulab::materials::library;

fn describe(law: &AnyLaw) -> String {
    match law {
        AnyLaw::WaltonBraun(w) => format!(
            "walton-braun k_L = {:.1} N/mm, k_U = {:.1} N/mm",
            w.loading_stiffness / 1e3,
            w.unloading_stiffness(0.0) / 1e3
        ),
        AnyLaw::ElasticPlastic(l) => format!(
            "elastic-plastic p_F = {:.1} MPa, E* = {:.3} GPa, s_F = {:.2} µm per contact, unloading {}",
            l.yield_point.yield_pressure / 1e6,
            l.yield_point.e_star / 1e9,
            l.yield_overlap() * 1e6,
            l.unloading.name()
        ),
        AnyLaw::Plastic(p) => format!(
            "plastic p_F = {:.1} MPa, unloading {}",
            p.yield_pressure / 1e6,
            p.unloading.name()
        ),
        other => other.name().to_string(),
    }
}

fn main() {
    let lib = library();
    println!(
        "granulab {} — material library (the HTTP service is not built yet)\n",
        env!("CARGO_PKG_VERSION")
    );
    for m in &lib.materials {
        println!(
            "{} ({}): d50 = {:.2} mm, rho = {} kg/m3",
            m.id,
            m.name,
            m.diameter.value * 1e3,
            m.density.value
        );
        println!("  drop rig:        {}", describe(&m.drop_law));
        println!("  compression rig: {}", describe(&m.compression_law));
        debug_assert!(!m.compression_law.can_create_energy());
        for c in &m.calibrations {
            println!(
                "    calibrated {} = {:.6e} {}: {}",
                c.parameter, c.value, c.unit, c.method
            );
        }
    }
    let t = &lib.target;
    println!(
        "\ntarget: steel E = {} GPa, nu = {}, rho = {} kg/m3, thickness {} mm",
        t.youngs_modulus.value / 1e9,
        t.poisson_ratio.value,
        t.density.value,
        t.thickness.value * 1e3
    );
    println!(
        "air: eta = {} Pa s, rho = {} kg/m3",
        lib.air.viscosity.value, lib.air.density.value
    );
}
