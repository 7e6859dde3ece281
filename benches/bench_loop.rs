//! Runs an impact N times with a method, a number of curve points and a law (for profiling
//! with callgrind or perf; `valgrind --tool=callgrind` counts its instructions, which the
//! load of a shared machine does not change):
//!     cargo bench --bench bench_loop -- 100000 energy_quadrature 200 [LAW]
//! (`cargo bench` appends `--bench`, which is skipped.)
//! LAW is one of benches/impact_answer.rs' laws (default hertz: the benchmark impact at
//! 2 m/s; the others at 5 m/s); the accuracy printed is against Hertz's closed form.
use granulab::closed_form::hertz_impact::HertzImpact;
use granulab::contact::AnyLaw;
use granulab::contact::elastic_perfectly_plastic::ElasticPerfectlyPlastic;
use granulab::contact::elastic_plastic::ElasticPlastic;
use granulab::contact::geometry::sphere_mass;
use granulab::contact::hertz::Hertz;
use granulab::contact::plastic::Plastic;
use granulab::contact::thornton::Thornton;
use granulab::contact::unloading::Unloading;
use granulab::contact::walton_braun::WaltonBraun;
use granulab::contact::yield_point::YieldPoint;
use granulab::impact::{ImpactScene, MethodChoice, SolverOptions, simulate};

fn law(name: &str, e_star: f64, r: f64) -> AnyLaw {
    let y = YieldPoint::new(e_star, r, 700e6).unwrap();
    match name {
        "hertz" => AnyLaw::Hertz(Hertz::new(e_star, r).unwrap()),
        "elastic_plastic" => AnyLaw::ElasticPlastic(ElasticPlastic::new(y, Unloading::Hertzian).unwrap()),
        "plastic" => AnyLaw::Plastic(Plastic::new(r, 110e6, Unloading::Linear { stiffness: 4e6 }).unwrap()),
        "elastic_perfectly_plastic" => {
            AnyLaw::ElasticPerfectlyPlastic(ElasticPerfectlyPlastic::new(y, Unloading::Hertzian).unwrap())
        }
        "walton_braun" => AnyLaw::WaltonBraun(WaltonBraun::new(1.819e6, 3.368e6).unwrap()),
        "thornton" => AnyLaw::Thornton(Thornton::new(e_star / 2.0, r, 700e6).unwrap()),
        other => panic!(
            "law {other}: one of hertz, elastic_plastic, plastic, elastic_perfectly_plastic, walton_braun, thornton"
        ),
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).filter(|a| !a.starts_with("--")).collect();
    let n: usize = args.first().map(|s| s.parse().unwrap()).unwrap_or(10000);
    let method = args.get(1).cloned().unwrap_or_else(|| "auto".into());
    let name = args.get(3).cloned().unwrap_or_else(|| "hertz".into());
    let e_star = 2.0 * 14.5e9 / (1.0 - 0.0625);
    let m = sphere_mass(1.8e-3, 1040.0);
    let v = if name == "hertz" { 2.0 } else { 5.0 };
    let scene = ImpactScene::normal(law(&name, e_star, 0.9e-3), m, 0.9e-3, v).unwrap();
    let opts = SolverOptions {
        method: MethodChoice::from_name(&method).expect("method"),
        rtol: 1e-7,
        curve_points: args.get(2).map_or(0, |s| s.parse().unwrap()),
        ..Default::default()
    };
    let exact = HertzImpact {
        mass: m,
        velocity: 2.0,
        e_star,
        radius: 0.9e-3,
    }
    .contact_time();
    let t = std::time::Instant::now();
    let mut acc = 0.0;
    let mut last = None;
    for _ in 0..n {
        let r = simulate(&scene, &opts).unwrap();
        acc += r.restitution;
        last = Some(r);
    }
    let r = last.unwrap();
    println!(
        "{name}: {:.3} us/impact ({acc}); |de| = {:.2e}, |dtc|/tc = {:.2e}, evaluations {}",
        t.elapsed().as_secs_f64() / n as f64 * 1e6,
        (r.restitution - 1.0).abs(),
        (r.contact_time_s / exact - 1.0).abs(),
        r.solver.rhs_evaluations
    );
}
