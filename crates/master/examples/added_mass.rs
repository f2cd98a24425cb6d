//! Added-mass estimate of a coupled scene at its initial configuration (docs/COUPLING.md, "Added
//! mass of the compliant sphere").
//!
//! ```text
//! cargo run --release -p master --example added_mass -- SCENE.toml [--set key=value ...]
//!     [--mstar 226,150,92,56,30,15,10,5,2]
//! ```
//!
//! (1) From the fluid's influence matrices: the BEM system at the initial bubble and the undisturbed
//! structure, solved for `phi_t` with `d(phi_t)/dn = -a_n` on the interface (unit normal acceleration
//! of one interface node, hat function, positive into the fluid) and `phi_t = 0` on the bubble (its
//! pressure does not respond). Column j of `A` is the gauge pressure `p = -rho phi_t` at the interface
//! nodes, so `p = A a_n` and the added-mass matrix on lumped nodal areas `W` is `M_a = W A`. With the
//! structure's mass per area behind each wetted node `m_if` (the structure's calculated parameters,
//! mapped to the fluid's interface nodes by arc length), `lambda` is the largest eigenvalue of
//! `diag(m_if)^-1 A` (power iteration), also given as the largest generalised eigenvalue of
//! `(sym(W A), diag(W m_if))` (Jacobi), with the asymmetry `|WA - (WA)^T| / |WA|`.
//! `lambda_uniform` is the Rayleigh quotient of a uniform a_n (the breathing pattern), and for a
//! spherical boundary the analytic breathing estimate `rho R_s / m_mean`.
//!
//! (2) Measured: one fluid step (the fluid library, the scene's own step) from the initial state with
//! the interface velocity ramping as `vn = a t` (a = 1e-3, uniform) against vn = 0; `-dp/da_n` is
//! the difference of the end-of-step interface pressures over `a`, compared with `A 1`.

use master::mapping::ArcLengthMap;
use master::system::{self, Backend};
use std::path::PathBuf;

fn arg_list(args: &[String], flag: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < args.len() {
        if args[i] == flag && i + 1 < args.len() {
            out.push(args[i + 1].clone());
            i += 2;
        } else {
            i += 1;
        }
    }
    out
}

/// Largest eigenvalues of a symmetric matrix (cyclic Jacobi), descending.
fn sym_eigenvalues(mut a: Vec<f64>, n: usize) -> Vec<f64> {
    for _sweep in 0..100 {
        let off: f64 = (0..n)
            .flat_map(|i| (0..n).filter(move |&j| j != i).map(move |j| (i, j)))
            .map(|(i, j)| a[i * n + j].powi(2))
            .sum();
        let diag: f64 = (0..n).map(|i| a[i * n + i].powi(2)).sum();
        if off <= 1e-28 * diag {
            break;
        }
        for p in 0..n {
            for q in p + 1..n {
                let apq = a[p * n + q];
                if apq.abs() < 1e-300 {
                    continue;
                }
                let theta = (a[q * n + q] - a[p * n + p]) / (2.0 * apq);
                let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                let t = if theta == 0.0 { 1.0 } else { t };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                for k in 0..n {
                    let akp = a[k * n + p];
                    let akq = a[k * n + q];
                    a[k * n + p] = c * akp - s * akq;
                    a[k * n + q] = s * akp + c * akq;
                }
                for k in 0..n {
                    let apk = a[p * n + k];
                    let aqk = a[q * n + k];
                    a[p * n + k] = c * apk - s * aqk;
                    a[q * n + k] = s * apk + c * aqk;
                }
            }
        }
    }
    let mut ev: Vec<f64> = (0..n).map(|i| a[i * n + i]).collect();
    ev.sort_by(|x, y| y.partial_cmp(x).unwrap());
    ev
}

/// Largest eigenvalue of a general matrix by power iteration (a real dominant eigenvalue).
fn power(b: &[f64], n: usize) -> (f64, Vec<f64>) {
    let mut x = vec![1.0; n];
    let mut lam = 0.0;
    for _ in 0..5000 {
        let y: Vec<f64> = (0..n)
            .map(|i| (0..n).map(|j| b[i * n + j] * x[j]).sum())
            .collect();
        let norm = y.iter().map(|v| v * v).sum::<f64>().sqrt();
        let new = y.iter().zip(&x).map(|(a, b)| a * b).sum::<f64>()
            / x.iter().map(|v| v * v).sum::<f64>();
        x = y.iter().map(|v| v / norm).collect();
        if (new - lam).abs() <= 1e-12 * new.abs() {
            lam = new;
            break;
        }
        lam = new;
    }
    (lam, x)
}

fn main() -> anyhow::Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let scene_path = PathBuf::from(args.first().ok_or_else(|| {
        anyhow::anyhow!("usage: added_mass SCENE.toml [--set k=v] [--mstar list]")
    })?);
    let sets = arg_list(&args, "--set");
    let mstars: Vec<Option<f64>> = match arg_list(&args, "--mstar").first() {
        Some(l) => l
            .split(',')
            .map(|s| s.trim().parse::<f64>().map(Some))
            .collect::<Result<_, _>>()?,
        None => vec![None],
    };
    println!(
        "scene {} {}",
        scene_path.display(),
        sets.iter()
            .map(|s| format!("--set {s}"))
            .collect::<Vec<_>>()
            .join(" ")
    );
    println!(
        "| M* | m_if mean (min / max) | lambda = max eig diag(m_if)^-1 A | lambda (sym. generalised) | 2nd, 3rd | asym. | lambda_uniform | rho R_s / m_mean | measured -dp/da_n mean (vs A 1: max rel. diff.) |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    for ms in mstars {
        let mut set = sets.clone();
        if let Some(m) = ms {
            set.push(format!("structure.fe.mass_ratio={m}"));
        }
        let plan = master::plan::Plan::load(&scene_path, &set)?;
        let sc = &plan.scene;
        // structure: the calculated parameters m_if, r_if, z_if through the in-process participant
        let mut sys = system::build(&plan, &Backend::InProcess)?;
        let link = sys
            .structure
            .as_mut()
            .ok_or_else(|| anyhow::anyhow!("the scene has no structure"))?;
        let ns = link.n;
        let mut m_s = vec![0.0; ns];
        link.participant.get_real(&link.m_vr, &mut m_s)?;
        let names = |b: &str| system::names::indexed(b, ns);
        let r_vr = master::participant::real_vrs(link.participant.as_ref(), &names("r_if"))?;
        let z_vr = master::participant::real_vrs(link.participant.as_ref(), &names("z_if"))?;
        let (mut r_s, mut z_s) = (vec![0.0; ns], vec![0.0; ns]);
        link.participant.get_real(&r_vr, &mut r_s)?;
        link.participant.get_real(&z_vr, &mut z_s)?;

        // fluid: the library itself
        let params = fluid::fmu::scene_params(sc);
        let rho = params.rho;
        let mut model = fluid::FluidModel::new(params.clone())?;
        let st0 = model.initial_state(None)?;
        let (rb, zb) = model.bubble_profile(&st0);
        let (rs, zs) = {
            let (a, b) = model.structure_nodes();
            (a.to_vec(), b.to_vec())
        };
        let nif = model.n_interface();
        let nb = rb.len();
        let nstr = rs.len();
        let map = ArcLengthMap::new(&r_s, &z_s, &rs, &zs);
        let mut m_f = vec![0.0; nif];
        map.apply(&m_s, &mut m_f);
        let (image, closure) = match params.boundary {
            fluid::Boundary::CompliantPatch { .. } => (true, fluid::bem::Closure::ImageHalfSpace),
            fluid::Boundary::CompliantSphere { .. } => (false, fluid::bem::Closure::FullSpace),
            _ => anyhow::bail!("added_mass needs a compliant patch or sphere"),
        };
        let mut bem = fluid::bem::Bem::new(
            nb,
            &rs,
            &zs,
            image,
            closure,
            fluid::kernel::PanelQuadrature::default(),
        );
        bem.assemble(&rb, &zb);
        bem.factor(None)
            .map_err(|e| anyhow::anyhow!("singular BEM matrix {e:?}"))?;
        // A[i][j]: gauge pressure at i per unit normal acceleration at j
        let mut a = vec![0.0; nif * nif];
        let zero_b = vec![0.0; nb];
        let mut qb = vec![0.0; nb];
        let mut phis = vec![0.0; nstr];
        for j in 0..nif {
            let mut q = vec![0.0; nstr];
            q[j] = -1.0; // d(phi_t)/dn = -a_n
            bem.solve(&zero_b, &q, &mut qb, &mut phis);
            for i in 0..nif {
                a[i * nif + j] = -rho * phis[i];
            }
        }
        let w = system::nodal_areas(&rs, &zs);
        // power iteration on diag(m)^-1 A
        let b: Vec<f64> = (0..nif * nif).map(|k| a[k] / m_f[k / nif]).collect();
        let (lam, _x) = power(&b, nif);
        // symmetric generalised: D^-1/2 sym(W A) D^-1/2, D = diag(W m)
        let wa: Vec<f64> = (0..nif * nif).map(|k| w[k / nif] * a[k]).collect();
        let mut asym = 0.0;
        let mut nrm = 0.0;
        let mut s = vec![0.0; nif * nif];
        for i in 0..nif {
            for j in 0..nif {
                asym += (wa[i * nif + j] - wa[j * nif + i]).powi(2);
                nrm += wa[i * nif + j].powi(2);
                let d = (w[i] * m_f[i] * w[j] * m_f[j]).sqrt();
                s[i * nif + j] = 0.5 * (wa[i * nif + j] + wa[j * nif + i]) / d;
            }
        }
        let ev = sym_eigenvalues(s, nif);
        // breathing (uniform) Rayleigh quotient
        let a1: Vec<f64> = (0..nif)
            .map(|i| (0..nif).map(|j| a[i * nif + j]).sum())
            .collect();
        let num: f64 = (0..nif).map(|i| w[i] * a1[i]).sum();
        let den: f64 = (0..nif).map(|i| w[i] * m_f[i]).sum();
        let area: f64 = w.iter().sum();
        let m_mean = den / area;
        let analytic = match params.boundary {
            fluid::Boundary::CompliantSphere { radius, .. } => {
                format!("{:.4}", rho * radius / m_mean)
            }
            _ => "-".into(),
        };
        // (2) one fluid step with vn = a t against vn = 0
        let acc = 1e-3;
        let dt = model.dt_next(&st0);
        let zeros = vec![0.0; nif];
        let ramp = vec![acc; nif];
        let mut s_a = st0.clone();
        let mut s_0 = st0.clone();
        model.step(&mut s_a, dt, &zeros, &ramp)?;
        let p_a = model.interface_pressure(&s_a).to_vec();
        model.step(&mut s_0, dt, &zeros, &zeros)?;
        let p_0 = model.interface_pressure(&s_0).to_vec();
        let dpda: Vec<f64> = p_a.iter().zip(&p_0).map(|(x, y)| (x - y) / acc).collect();
        let dp_mean: f64 = (0..nif).map(|i| w[i] * dpda[i]).sum::<f64>() / area;
        let a1max = a1.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let rel = (0..nif)
            .map(|i| (dpda[i] - a1[i]).abs() / a1max)
            .fold(0.0f64, f64::max);
        let mmin = m_f.iter().cloned().fold(f64::INFINITY, f64::min);
        let mmax = m_f.iter().cloned().fold(0.0, f64::max);
        println!(
            "| {} | {:.4} ({:.4} / {:.4}) | {:.4} | {:.4} | {:.4}, {:.4} | {:.1e} | {:.4} | {} | {:.4} ({:.1e}, dt = {:.2e}) |",
            ms.map(|m| format!("{m}")).unwrap_or_else(|| "scene".into()),
            m_mean,
            mmin,
            mmax,
            lam,
            ev[0],
            ev.get(1).copied().unwrap_or(f64::NAN),
            ev.get(2).copied().unwrap_or(f64::NAN),
            (asym / nrm).sqrt(),
            num / den,
            analytic,
            dp_mean,
            rel,
            dt
        );
        if std::env::var_os("ADDED_MASS_DETAIL").is_some() {
            println!("# i r z area m_if (A 1)_i measured_-dp/da_n");
            for i in 0..nif {
                println!(
                    "# {i} {:.5} {:.5} {:.5e} {:.5} {:.5} {:.5}",
                    rs[i], zs[i], w[i], m_f[i], a1[i], dpda[i]
                );
            }
        }
    }
    Ok(())
}
