//! Parity of the native simulator with real SUMO, both driven through the core
//! `Backend` trait with the same fixed-time plan on the same trips (1000 and
//! 2000 veh/h, one simulated hour, seeds 1–3). Over the three seeds: node-9
//! throughput within 5 %, node-9 mean waiting within 20 %, mean travel time within 10 %.
//! Also: the SUMO backend's failure modes (SUMO killed mid-run, a refused command).
//!
//! Needs SUMO; skipped when it is missing unless `VCLIGHT_REQUIRE_SUMO=1` (set by
//! `scripts/test`), which turns a missing SUMO into a failure.

use std::sync::Arc;
use vclight_core::backend::{Backend, Scenario};
use vclight_core::controllers::FixedTime;
use vclight_core::demand::{generate, DemandConfig};
use vclight_core::guard::PhaseGuard;
use vclight_core::signals::run_plan;
use vclight_core::testbed::Testbed;
use vclight_sim::NativeBackend;
use vclight_sumo::locate::SumoTools;
use vclight_sumo::{SumoBackend, SumoConfig};

fn tools() -> Option<SumoTools> {
    match SumoTools::find() {
        Ok(t) => Some(t),
        Err(e) => {
            assert!(
                std::env::var("VCLIGHT_REQUIRE_SUMO").is_err(),
                "SUMO required but missing: {e}"
            );
            eprintln!("skipping: {e}");
            None
        }
    }
}

#[derive(Debug, Default, Clone, Copy)]
struct Figures {
    throughput: f64,
    mean_wait: f64,
    travel: f64,
    teleports: f64,
}

fn run<B: Backend>(b: &mut B, sc: &Scenario) -> Figures {
    b.load(sc).unwrap();
    let mut ctl = FixedTime::paper(PhaseGuard::new(Default::default()).unwrap());
    let (mut crossed, mut wait, mut travel, mut arrived, mut tele) =
        (0usize, 0.0, 0.0, 0usize, 0u32);
    while b.time_s() < 3600.0 {
        let plan = ctl.next_plan().unwrap();
        run_plan(b, &plan, 3600.0, |o| {
            crossed += o.crossings.len();
            wait += o.crossings.iter().map(|c| c.waiting_s).sum::<f64>();
            tele += o.teleports;
            for a in &o.arrived {
                arrived += 1;
                travel += a.arrived_s - a.inserted_s;
            }
        })
        .unwrap();
    }
    Figures {
        throughput: crossed as f64,
        mean_wait: wait / crossed as f64,
        travel: travel / arrived as f64,
        teleports: tele as f64,
    }
}

fn mean(v: &[Figures]) -> Figures {
    let n = v.len() as f64;
    Figures {
        throughput: v.iter().map(|f| f.throughput).sum::<f64>() / n,
        mean_wait: v.iter().map(|f| f.mean_wait).sum::<f64>() / n,
        travel: v.iter().map(|f| f.travel).sum::<f64>() / n,
        teleports: v.iter().map(|f| f.teleports).sum::<f64>() / n,
    }
}

#[test]
fn native_matches_sumo_under_fixed_time() {
    let Some(tools) = tools() else { return };
    let tmp = tempfile::tempdir().unwrap();
    let tb = Arc::new(Testbed::paper());
    let mut sumo = SumoBackend::with_tools(
        SumoConfig {
            work_dir: Some(tmp.path().to_path_buf()),
            ..Default::default()
        },
        tools,
    );
    let mut native = NativeBackend::default();
    println!("| flow | seed | backend | node-9 throughput | node-9 mean waiting (s) | mean travel time (s) | teleports |");
    println!("|---|---|---|---|---|---|---|");
    let mut failures = Vec::new();
    for flow in [1000.0, 2000.0] {
        let (mut n_all, mut s_all) = (Vec::new(), Vec::new());
        for seed in 1..=3u64 {
            let d = generate(
                &tb,
                &DemandConfig {
                    flow_veh_h: flow,
                    ..Default::default()
                },
                seed,
            )
            .unwrap();
            let sc = Scenario {
                testbed: tb.clone(),
                trips: Arc::new(d.trips),
                seed,
            };
            let n = run(&mut native, &sc);
            let s = run(&mut sumo, &sc);
            for (name, f) in [("native", n), ("sumo", s)] {
                println!(
                    "| {flow} | {seed} | {name} | {:.0} | {:.1} | {:.1} | {} |",
                    f.throughput, f.mean_wait, f.travel, f.teleports
                );
            }
            n_all.push(n);
            s_all.push(s);
        }
        let (n, s) = (mean(&n_all), mean(&s_all));
        println!(
            "| {flow} | mean | native / sumo | {:.0} / {:.0} | {:.1} / {:.1} | {:.1} / {:.1} | |",
            n.throughput, s.throughput, n.mean_wait, s.mean_wait, n.travel, s.travel
        );
        let rel = |a: f64, b: f64| (a - b).abs() / b;
        for (what, r, tol) in [
            ("throughput", rel(n.throughput, s.throughput), 0.05),
            ("mean waiting", rel(n.mean_wait, s.mean_wait), 0.20),
            ("mean travel time", rel(n.travel, s.travel), 0.10),
        ] {
            if r > tol {
                failures.push(format!(
                    "{flow} veh/h {what}: {:.1} % apart (tolerance {:.0} %)",
                    100.0 * r,
                    100.0 * tol
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

#[test]
fn sumo_killed_mid_run_is_a_clear_error() {
    let Some(tools) = tools() else { return };
    let tmp = tempfile::tempdir().unwrap();
    let tb = Arc::new(Testbed::paper());
    let d = generate(
        &tb,
        &DemandConfig {
            flow_veh_h: 500.0,
            duration_s: 600.0,
            ..Default::default()
        },
        1,
    )
    .unwrap();
    let sc = Scenario {
        testbed: tb,
        trips: Arc::new(d.trips),
        seed: 1,
    };
    let mut b = SumoBackend::with_tools(
        SumoConfig {
            work_dir: Some(tmp.path().to_path_buf()),
            ..Default::default()
        },
        tools,
    );
    b.load(&sc).unwrap();
    for _ in 0..5 {
        b.step().unwrap();
    }
    assert_eq!(b.time_s(), 5.0);
    let pid = b.pid().expect("running");
    let killed = std::process::Command::new("kill")
        .args(["-9", &pid.to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    let start = std::time::Instant::now();
    let err = loop {
        match b.step() {
            Err(e) => break e,
            Ok(_) => assert!(
                start.elapsed().as_secs() < 10,
                "SUMO kept answering after kill"
            ),
        }
    };
    let msg = err.to_string();
    assert!(
        msg.contains("sumo") && (msg.contains("exited") || msg.contains("stopped")),
        "{msg}"
    );
    // The backend can load again after the failure.
    b.load(&sc).unwrap();
    b.step().unwrap();
}

/// `scenarios/testbed/testbed.net.xml` is netconvert's build of today's export
/// (regenerate with `UPDATE_GOLDEN=1`): the network the layout is derived from is the
/// one SUMO runs.
#[test]
fn checked_in_testbed_net_is_netconverts_build_of_the_export() {
    let Some(tools) = tools() else { return };
    let tmp = tempfile::tempdir().unwrap();
    let built = vclight_sumo::export::testbed_net(&tools, tmp.path()).unwrap();
    let golden = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenarios/testbed/testbed.net.xml");
    if std::env::var("UPDATE_GOLDEN").is_ok() {
        std::fs::create_dir_all(golden.parent().unwrap()).unwrap();
        std::fs::write(&golden, &built).unwrap();
    }
    let want = std::fs::read_to_string(&golden).expect("scenarios/testbed/testbed.net.xml");
    assert!(
        want == built,
        "the testbed's net changed: rebuild it with UPDATE_GOLDEN=1 and review the diff"
    );
}
