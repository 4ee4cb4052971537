//! End-to-end tests of the `vclight` binary.

use std::process::Command;

fn vclight(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_vclight"))
        .args(args)
        .output()
        .expect("run vclight")
}

#[test]
fn partition_json_is_table_3() {
    let out = vclight(&["partition", "--range", "500", "--cells", "10", "--json"]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let rounded: Vec<f64> = v["rounded"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert_eq!(
        rounded,
        vec![7.0, 16.0, 25.0, 34.0, 44.0, 54.0, 64.0, 75.0, 85.0, 96.0]
    );
    assert!((v["a"].as_f64().unwrap() - -5.5769).abs() < 1e-4);
    assert!((v["b"].as_f64().unwrap() - 10.8656).abs() < 1e-4);
    let computed = v["computed"].as_array().unwrap();
    assert!((computed[9].as_f64().unwrap() - 95.28).abs() < 0.01);
}

#[test]
fn partition_fcl_has_null_coefficients() {
    let out = vclight(&[
        "partition",
        "--range",
        "300",
        "--cells",
        "6",
        "--scheme",
        "fcl",
        "--json",
    ]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v["a"].is_null() && v["b"].is_null());
    assert_eq!(v["rounded"][0].as_f64().unwrap(), 50.0);
}

#[test]
fn infeasible_partition_exits_2_with_one_line() {
    let out = vclight(&["partition", "--range", "70", "--cells", "10"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(err.contains("143.55"), "{err}");
    assert!(out.stdout.is_empty());
}

#[test]
fn demand_summary_and_json() {
    let out = vclight(&[
        "demand",
        "--flow",
        "1600",
        "--duration",
        "1800",
        "--seed",
        "3",
        "--json",
    ]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let trips = v["trips"].as_array().unwrap();
    assert_eq!(trips.len() as u64, v["summary"]["trips"].as_u64().unwrap());
    assert!(trips
        .iter()
        .all(|t| t["route"].as_array().unwrap().len() >= 4));
    let text = vclight(&["demand", "--flow", "1600", "--seed", "3"]);
    assert!(String::from_utf8_lossy(&text.stdout).contains("per source"));
}

#[test]
fn simulate_json_is_deterministic_and_seeds_differ() {
    let run = |seed: &str| {
        let out = vclight(&[
            "simulate",
            "--flow",
            "1000",
            "--duration",
            "900",
            "--seed",
            seed,
            "--json",
        ]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let mut v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        for key in [
            "departed",
            "arrived",
            "teleports",
            "vehicle_steps",
            "mean_travel_time_s",
            "node9_throughput",
            "node9_mean_waiting_s",
            "node9_cumulative_queue_veh_s",
            "wall_s",
        ] {
            assert!(v.get(key).is_some(), "missing {key}");
        }
        v.as_object_mut().unwrap().remove("wall_s");
        v
    };
    assert_eq!(run("4"), run("4"));
    assert_ne!(run("4"), run("5"));
}

#[test]
fn bad_arguments_are_clear_errors() {
    let out = vclight(&["simulate", "--backend", "carla"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("carla"));
    let out = vclight(&["demand", "--flow=-5"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("flow_veh_h"));
}

fn read(p: &std::path::Path) -> String {
    std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

#[test]
fn evaluate_small_grid_writes_everything_and_shards_merge_to_the_same() {
    let tmp = tempfile::tempdir().unwrap();
    let base = [
        "evaluate",
        "--controller",
        "fixed,max-pressure",
        "--flows",
        "800,1600",
        "--runs",
        "2",
        "--duration",
        "900",
        "--warmup",
        "300",
        "--seed",
        "7",
    ];
    let full = tmp.path().join("full");
    let out = vclight(&[&base[..], &["--out", full.to_str().unwrap()]].concat());
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for f in [
        "config.toml",
        "runs.csv",
        "summary.csv",
        "summary.md",
        "plots/cumulative_queue_veh_s.png",
        "plots/fuel_l.png",
    ] {
        assert!(full.join(f).is_file(), "missing {f}");
    }
    let runs = read(&full.join("runs.csv"));
    let mut lines = runs.lines();
    assert_eq!(
        lines.next().unwrap(),
        "controller,flow,seed,cumulative_queue_veh_s,cumulative_waiting_s,mean_waiting_per_vehicle_s,mean_travel_time_s,throughput,fuel_l"
    );
    assert_eq!(lines.count(), 8);
    let summary = read(&full.join("summary.csv"));
    assert!(summary
        .starts_with("controller,flow,cumulative_queue_veh_s_mean,cumulative_queue_veh_s_std,"));
    assert_eq!(summary.lines().count(), 5);
    assert_eq!(
        std::fs::read_dir(full.join("timelines")).unwrap().count(),
        8
    );
    // Three shards, merged, give the same runs and summary.
    let mut dirs = Vec::new();
    for i in 0..3 {
        let d = tmp.path().join(format!("shard{i}"));
        let shard = format!("{i}/3");
        let out = vclight(
            &[
                &base[..],
                &["--out", d.to_str().unwrap(), "--shard", &shard],
            ]
            .concat(),
        );
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        dirs.push(d);
    }
    let merged = tmp.path().join("merged");
    let mut args = vec!["merge", "--out", merged.to_str().unwrap()];
    args.extend(dirs.iter().map(|d| d.to_str().unwrap()));
    let out = vclight(&args);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(read(&merged.join("runs.csv")), runs);
    assert_eq!(read(&merged.join("summary.csv")), summary);
    // A rerun resumes: nothing is redone, the outputs stay the same.
    let out = vclight(&[&base[..], &["--out", full.to_str().unwrap()]].concat());
    assert!(out.status.success());
    assert_eq!(read(&full.join("runs.csv")), runs);
}

#[test]
fn evaluate_refuses_bad_input() {
    let out = vclight(&["evaluate", "--controller", "psychic", "--out", "/tmp/never"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("psychic"));
    let out = vclight(&["evaluate", "--range", "50", "--out", "/tmp/never"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("143.55"));
    let out = vclight(&["evaluate", "--shard", "3/3", "--out", "/tmp/never"]);
    assert_eq!(out.status.code(), Some(2));
}
