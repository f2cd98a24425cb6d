//! Rayleigh-Plesset reference figures of the PHYSICS.md cases:
//! `cargo run --release -p fluid --example rp_reference`.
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
