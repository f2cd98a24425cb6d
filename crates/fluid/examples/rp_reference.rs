//! Rayleigh-Plesset reference figures of the docs/PHYSICS.md cases, and the first-order image model
//! near the rigid sphere and the flat wall (docs/PHYSICS.md, "Independent checks"):
//! `cargo run --release -p fluid --example rp_reference`.
use fluid::image_model::{self, k_flat_wall, k_rigid_sphere};
use fluid::rayleigh_plesset::integrate;
use fluid::GasModel;

fn main() {
    let vap = GasModel::Vapour { p_v: 0.0 };
    let r = integrate(vap, 1.0, 1.0, 1.0, 0.0, 5.0);
    println!("rayleigh: collapse time {:.6}", r.t_min);
    let v0 = vap.energy_start_speed(1.0, 1.0, 0.1, 1.0);
    let r = integrate(vap, 1.0, 1.0, 0.1, v0, 5.0);
    println!("vapour_growth: t_max {:.5} r_max {:.5}", r.t_max, r.r_max);
    let g = GasModel::Polytropic {
        p_g0: 1.5,
        gamma: 1.25,
    };
    let r = integrate(
        g,
        1.0,
        1.0,
        0.4,
        g.energy_start_speed(1.0, 1.0, 0.4, 1.0),
        5.0,
    );
    println!(
        "free_field: t_max {:.5} r_max {:.5} t_min {:.5} r_min {:.5}",
        r.t_max, r.r_max, r.t_min, r.r_min
    );
    let v0 = g.energy_start_speed(1.0, 1.0, 0.4, 1.0);
    for (name, k) in [
        ("free field", 0.0),
        ("rigid sphere a = 4, d = 5.5", k_rigid_sphere(4.0, 5.5)),
        ("flat wall h = 1.5", k_flat_wall(1.5)),
    ] {
        let v = image_model::energy_start_speed(v0, k, 0.4);
        let r = image_model::integrate(g, 1.0, 1.0, k, 0.4, v, 5.0);
        println!(
            "free_field, image model, {name}: k {k:.5}, t_max {:.5}, t_min {:.5}, r_min {:.5}",
            r.t_max, r.t_min, r.r_min
        );
    }
    let g = GasModel::Polytropic {
        p_g0: 100.0,
        gamma: 1.25,
    };
    let r = integrate(g, 1.0, 1.0, 0.148509, 0.0, 5.0);
    println!(
        "explosion_eps100: t_max {:.5} r_max {:.5} period {:.5}",
        r.t_max, r.r_max, r.t_min
    );
}
