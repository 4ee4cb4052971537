//! The native simulator against real SUMO on the generated scenarios (the issue "The
//! native simulator on any SUMO network"): the same files, the same routed vehicles,
//! the file's programs, SUMO seeds 1–3 (the native engine seeded alike). Per scenario
//! and demand level, over the three seeds: arrivals within 5 %, mean trip time within
//! 10 %, mean delay within 20 % of SUMO's; and where two controllers differ in SUMO by
//! more than twice their spread, the native backend ranks them the same.
//!
//! The levels here are the light (× 0.25) and medium ones (the file's demand; the T
//! junction's and the testbed's × 0.5; grid4 × 2), and the saturated levels where the
//! model holds: the T junction × 2 and × 3, grid4 × 2.5 and × 3, the arterial × 1.5
//! and the paper's testbed (its `.net.xml`, node 9 the only light) × 2, where SUMO's
//! vehicles wait for insertion and some teleport (grid4 × 2.5 and the arterial × 1.5
//! are where that starts: `docs/native.md`, "Where saturation starts"). Not asserted,
//! measured there: the T junction's file demand (delay −47 %: the native permitted
//! left turners still wait less), the testbed × 1 (delay −19 %), and the other
//! saturated levels, among them the arterial × 2, which jams more natively since
//! SUMO's merge check is in.

use std::path::PathBuf;
use vclight_eval::simulate::{simulate_scenario, ScenarioRun};

fn sumo_present() -> bool {
    match vclight_sumo::locate::SumoTools::find() {
        Ok(_) => true,
        Err(e) => {
            assert!(
                std::env::var("VCLIGHT_REQUIRE_SUMO").is_err(),
                "SUMO required but missing: {e}"
            );
            eprintln!("skipping: {e}");
            false
        }
    }
}

fn run(name: &str, scale: f64, seed: u64) -> ScenarioRun {
    ScenarioRun {
        path: PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("../../scenarios")
            .join(name)
            .join(format!("{name}.sumocfg")),
        tls: Vec::new(),
        begin: None,
        end: None,
        warmup: 0.0,
        scale,
        sumo_seed: Some(seed),
        range_m: 300.0,
        ranges: Default::default(),
        sim: Default::default(),
    }
}

/// Mean and standard deviation of `(arrived, trip time, delay)` over seeds 1–3.
type Stats = [(f64, f64); 3];

fn stats(name: &str, scale: f64, backend: &str, controller: &str) -> Stats {
    let xs: Vec<[f64; 3]> = (1..=3)
        .map(|seed| {
            let s = simulate_scenario(&run(name, scale, seed), backend, controller)
                .unwrap_or_else(|e| panic!("{name} ×{scale} {backend}: {e}"));
            let n = &s.network;
            [n.arrived, n.mean_trip_time_s, n.mean_delay_s]
        })
        .collect();
    std::array::from_fn(|k| {
        let m = xs.iter().map(|x| x[k]).sum::<f64>() / xs.len() as f64;
        let v = xs.iter().map(|x| (x[k] - m).powi(2)).sum::<f64>() / (xs.len() - 1) as f64;
        (m, v.sqrt())
    })
}

type Compared = (&'static str, f64, Stats, Stats);

/// Each case on both backends under fixed time.
fn compare(part: &[(&'static str, f64)]) -> Vec<Compared> {
    part.iter()
        .map(|&(n, s)| {
            (
                n,
                s,
                stats(n, s, "native", "fixed"),
                stats(n, s, "sumo", "fixed"),
            )
        })
        .collect()
}

#[test]
fn native_matches_sumo_at_light_medium_and_saturated_demand() {
    if !sumo_present() {
        return;
    }
    let cases: [(&'static str, &[f64]); 7] = [
        ("tjunction", &[0.25, 0.5, 2.0, 3.0]),
        ("spider", &[0.25, 1.0]),
        ("grid4", &[0.25, 1.0, 2.0, 2.5, 3.0]),
        ("arterial", &[0.25, 1.0, 1.5]),
        ("rand", &[0.25, 1.0]),
        ("testbed9", &[0.25, 1.0]),
        ("testbed", &[0.25, 0.5, 2.0]),
    ];
    let mut failures = Vec::new();
    let work: Vec<(&'static str, f64)> = cases
        .iter()
        .flat_map(|(n, scales)| scales.iter().map(move |&s| (*n, s)))
        .collect();
    // Two SUMOs at a time.
    let (a, b) = work.split_at(work.len() / 2);
    let results: Vec<Compared> = std::thread::scope(|sc| {
        let h = sc.spawn(|| compare(a));
        let mut r = compare(b);
        r.extend(h.join().unwrap());
        r
    });
    for (name, scale, nat, sumo) in results {
        for (k, (what, tol)) in [
            ("arrived", 0.05),
            ("mean trip time", 0.10),
            ("mean delay", 0.20),
        ]
        .iter()
        .enumerate()
        {
            let rel = (nat[k].0 - sumo[k].0) / sumo[k].0;
            eprintln!(
                "{name} ×{scale} {what}: native {:.1} ± {:.1}, SUMO {:.1} ± {:.1} ({:+.1} %)",
                nat[k].0,
                nat[k].1,
                sumo[k].0,
                sumo[k].1,
                100.0 * rel
            );
            if rel.abs() > *tol {
                failures.push(format!("{name} ×{scale} {what}: {:+.1} %", 100.0 * rel));
            }
        }
    }
    assert!(failures.is_empty(), "{failures:?}");
}

/// The controllers' ranking on the spider (its file demand): fixed, Webster, actuated
/// and max-pressure by mean delay; every pair SUMO separates by more than twice the
/// larger spread is in the same order natively. (Before the scenarios ran with
/// internal junctions, actuated and max-pressure were the other way round natively.)
#[test]
fn native_ranks_the_controllers_as_sumo_does() {
    if !sumo_present() {
        return;
    }
    let names = ["fixed", "webster", "actuated", "max-pressure"];
    let nat: Vec<(f64, f64)> = names
        .iter()
        .map(|c| stats("spider", 1.0, "native", c)[2])
        .collect();
    let sumo: Vec<(f64, f64)> = names
        .iter()
        .map(|c| stats("spider", 1.0, "sumo", c)[2])
        .collect();
    let mut separated = 0;
    let mut reversed = Vec::new();
    for i in 0..names.len() {
        for j in i + 1..names.len() {
            let d = sumo[i].0 - sumo[j].0;
            if d.abs() > 2.0 * sumo[i].1.max(sumo[j].1) {
                separated += 1;
                eprintln!(
                    "{} vs {}: SUMO {:.2} ± {:.2} / {:.2} ± {:.2}, native {:.2} ± {:.2} / {:.2} ± {:.2}",
                    names[i], names[j], sumo[i].0, sumo[i].1, sumo[j].0, sumo[j].1, nat[i].0,
                    nat[i].1, nat[j].0, nat[j].1
                );
                if (d > 0.0) != (nat[i].0 > nat[j].0) {
                    reversed.push((names[i], names[j]));
                }
            }
        }
    }
    assert!(
        reversed.is_empty(),
        "ranked otherwise natively: {reversed:?}"
    );
    // Fixed time against each adaptive one, and Webster against both actuated ones.
    assert!(separated >= 5, "{separated}");
}
