//! End-to-end tests of the `vclight` binary.

use std::process::Command;

// The checks of issue 13 (refusals, stale results, resume, rough edges).
#[path = "cli/checks.rs"]
mod checks;
#[path = "cli/ranges.rs"]
mod ranges;
#[path = "cli/scenarios.rs"]
mod scenarios;
#[path = "cli/sites.rs"]
mod sites;

/// What a run of the binary wrote to standard error.
fn err(out: &std::process::Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// Asserts the run succeeded, showing its standard error if not.
fn ok(out: &std::process::Output) {
    assert!(out.status.success(), "{}", err(out));
}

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
        ok(&out);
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
    assert!(String::from_utf8_lossy(&out.stderr).contains("--flow"));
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
    ok(&out);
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
        "controller,flow,seed,cumulative_queue_veh_s,cumulative_waiting_s,mean_waiting_per_vehicle_s,mean_travel_time_s,throughput,fuel_l,teleports"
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
        ok(&out);
        dirs.push(d);
    }
    let merged = tmp.path().join("merged");
    let mut args = vec!["merge", "--out", merged.to_str().unwrap()];
    args.extend(dirs.iter().map(|d| d.to_str().unwrap()));
    let out = vclight(&args);
    ok(&out);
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

#[test]
fn train_smoke_writes_every_output_and_resume_continues_exactly() {
    let tmp = tempfile::tempdir().unwrap();
    let base = |out: &std::path::Path, episodes: &str| {
        vec![
            "train".to_string(),
            "--algo".into(),
            "ppo".into(),
            "--episodes".into(),
            episodes.into(),
            "--horizon".into(),
            "300".into(),
            "--seed".into(),
            "5".into(),
            "--envs".into(),
            "1".into(),
            "--quiet".into(),
            "--out".into(),
            out.to_str().unwrap().to_string(),
        ]
    };
    let run = |args: Vec<String>| {
        let a: Vec<&str> = args.iter().map(|s| s.as_str()).collect();
        let out = vclight(&a);
        ok(&out);
    };
    let full = tmp.path().join("full");
    run(base(&full, "3"));
    for f in [
        "config.toml",
        "learning_curve.csv",
        "learning_curve.png",
        "summary.json",
        "checkpoint/weights.safetensors",
        "checkpoint/optimizer.safetensors",
        "checkpoint/checkpoint.json",
    ] {
        assert!(full.join(f).is_file(), "missing {f}");
    }
    let curve = read(&full.join("learning_curve.csv"));
    assert_eq!(curve.lines().count(), 4);
    // Two episodes, then resume to three: the same curve and the same weights.
    let part = tmp.path().join("part");
    run(base(&part, "2"));
    let mut resume = base(&part, "3");
    resume.push("--resume".into());
    run(resume);
    assert_eq!(read(&part.join("learning_curve.csv")), curve);
    assert_eq!(
        std::fs::read(part.join("checkpoint/weights.safetensors")).unwrap(),
        std::fs::read(full.join("checkpoint/weights.safetensors")).unwrap()
    );
    let meta = read(&part.join("checkpoint/checkpoint.json"));
    assert!(meta.contains("\"episode\": 3"), "{meta}");
    // The trained model evaluates through the same path as the classical controllers,
    // also at another detection range.
    let ev = tmp.path().join("ev");
    let out = vclight(&[
        "evaluate",
        "--model",
        full.to_str().unwrap(),
        "--controller",
        "fixed",
        "--flows",
        "800",
        "--runs",
        "1",
        "--duration",
        "600",
        "--warmup",
        "200",
        "--range",
        "300",
        "--out",
        ev.to_str().unwrap(),
    ]);
    ok(&out);
    assert!(read(&ev.join("runs.csv")).contains("model:"));
    // A truncated weights file is refused with a clear message.
    let w = full.join("checkpoint/weights.safetensors");
    let bytes = std::fs::read(&w).unwrap();
    std::fs::write(&w, &bytes[..bytes.len() / 3]).unwrap();
    let out = vclight(&[
        "evaluate",
        "--model",
        full.to_str().unwrap(),
        "--models-only",
        "--flows",
        "800",
        "--runs",
        "1",
        "--duration",
        "600",
        "--warmup",
        "200",
        "--out",
        ev.to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("weights.safetensors"), "{err}");
}

#[test]
fn train_dqn_smoke() {
    let tmp = tempfile::tempdir().unwrap();
    let out_dir = tmp.path().join("dqn");
    let out = vclight(&[
        "train",
        "--algo",
        "dqn",
        "--state",
        "fcl",
        "--episodes",
        "2",
        "--horizon",
        "300",
        "--quiet",
        "--out",
        out_dir.to_str().unwrap(),
    ]);
    ok(&out);
    assert!(out_dir.join("checkpoint/replay.safetensors").is_file());
    assert!(out_dir.join("checkpoint/target.safetensors").is_file());
    let out = vclight(&["train", "--algo", "a2c", "--out", out_dir.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn experiment_compare_runs_both_stages_and_reports() {
    let tmp = tempfile::tempdir().unwrap();
    let cfg = tmp.path().join("exp.toml");
    // The saved experiment.toml format, tiny budget.
    let out = vclight(&[
        "experiment",
        "compare",
        "--quick",
        "--stage",
        "train",
        "--out",
        tmp.path().join("probe").to_str().unwrap(),
        "--config",
        "/nonexistent.toml",
    ]);
    assert_eq!(out.status.code(), Some(2));
    std::fs::write(
        &cfg,
        r#"
classical = ["fixed", "actuated"]
flows = [800.0]
runs = 1
duration_s = 600.0
warmup_s = 200.0
seed = 1
backend = "native"

[[methods]]
name = "VCL-PPO"
algo = "ppo"
partition = { scheme = "vcl", cells = 10, first_cell_m = 7.0 }

[[methods]]
name = "VCL-DQN"
algo = "dqn"
partition = { scheme = "vcl", cells = 10, first_cell_m = 7.0 }
episodes = 1

[train]
episodes = 2
envs = 1
checkpoint_every = 1
env = { horizon_s = 300.0 }
"#,
    )
    .unwrap();
    let dir = tmp.path().join("cmp");
    let out = vclight(&[
        "experiment",
        "compare",
        "--config",
        cfg.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ]);
    ok(&out);
    let report = read(&dir.join("report.md"));
    assert!(
        report.contains("VCL-PPO vs fixed") && report.contains("VCL-PPO 2, VCL-DQN 1"),
        "{report}"
    );
    for fig in [
        "fig4_queue_dqn_vs_classical",
        "fig5_cumulative_queue",
        "fig6_cumulative_waiting",
    ] {
        assert!(dir.join(format!("plots/{fig}.png")).is_file(), "{fig}");
    }
    assert!(dir
        .join("models/vcl-dqn/checkpoint/checkpoint.json")
        .is_file());
    assert_eq!(read(&dir.join("eval/runs.csv")).lines().count(), 1 + 4);
    // Resumable: a second call trains nothing and redoes no run.
    let out = vclight(&[
        "experiment",
        "compare",
        "--config",
        cfg.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("already trained"));
    // The same models and controllers in real SUMO.
    let out = vclight(&[
        "experiment",
        "sumo-check",
        "--config",
        cfg.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ]);
    ok(&out);
    let sumo = read(&dir.join("report-sumo.md"));
    assert!(
        sumo.contains("sumo backend") && sumo.contains("VCL-DQN"),
        "{sumo}"
    );
    assert_eq!(read(&dir.join("sumo-eval/runs.csv")).lines().count(), 1 + 4);
}

#[test]
fn experiment_transfer_tiny() {
    let tmp = tempfile::tempdir().unwrap();
    let cfg = tmp.path().join("t.toml");
    std::fs::write(
        &cfg,
        r#"
flow = 1200.0
ranges = [300.0, 500.0]
stochastic = true
runs = 1
duration_s = 300.0
seed = 2

[train]
episodes = 2
envs = 1
checkpoint_every = 1
env = { horizon_s = 300.0 }
"#,
    )
    .unwrap();
    let dir = tmp.path().join("tr");
    let out = vclight(&[
        "experiment",
        "transfer",
        "--config",
        cfg.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ]);
    ok(&out);
    let report = read(&dir.join("report.md"));
    assert!(
        report.contains("PPO-300m at 500m")
            && report.contains("PPO-500m")
            && report.contains("fixed"),
        "{report}"
    );
    for f in [
        "plots/fig7_fig8_learning_curves.png",
        "plots/fig7_learning_curve_500m.png",
        "plots/fig8_learning_curve_300m.png",
        "plots/fig9_transfer_queue.png",
        "plots/fig10_stochastic_learning_curve.png",
    ] {
        assert!(dir.join(f).is_file(), "missing {f}");
    }
    // The evaluation stage shards (its runs are done: nothing is redone), and a bad
    // stage is refused.
    let base = [
        "experiment",
        "transfer",
        "--config",
        cfg.to_str().unwrap(),
        "--out",
        dir.to_str().unwrap(),
    ];
    let out = vclight(&[&base[..], &["--stage", "evaluate", "--shard", "1/2"]].concat());
    assert!(
        out.status.success() && String::from_utf8_lossy(&out.stderr).contains("shard done"),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let out = vclight(&[&base[..], &["--stage", "later"]].concat());
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn evaluate_with_sensor_noise_changes_what_controllers_see() {
    let tmp = tempfile::tempdir().unwrap();
    let run = |noise: Option<&str>, name: &str| {
        let dir = tmp.path().join(name);
        let mut args = vec![
            "evaluate",
            "--controller",
            "sotl",
            "--flows",
            "1500",
            "--runs",
            "1",
            "--duration",
            "900",
            "--warmup",
            "300",
            "--out",
            dir.to_str().unwrap(),
        ];
        if let Some(n) = noise {
            args.extend(["--sensor-noise", n]);
        }
        let out = vclight(&args);
        ok(&out);
        read(&dir.join("runs.csv"))
    };
    let exact = run(None, "exact");
    assert_eq!(exact, run(Some("position=0,speed=0,miss=0"), "zero"));
    assert_ne!(exact, run(Some("position=3,speed=1,miss=0.5"), "noisy"));
    let out = vclight(&[
        "evaluate",
        "--sensor-noise",
        "miss=2",
        "--out",
        "/tmp/never",
    ]);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn control_drives_live_sumo_and_native_through_the_frame_path() {
    // The model is trained on the SUMO backend (same code as native, slower).
    let tmp = tempfile::tempdir().unwrap();
    let m = tmp.path().join("m");
    let out = vclight(&[
        "train",
        "--backend",
        "sumo",
        "--episodes",
        "1",
        "--horizon",
        "300",
        "--envs",
        "1",
        "--quiet",
        "--out",
        m.to_str().unwrap(),
    ]);
    ok(&out);
    let curve = read(&m.join("learning_curve.csv"));
    let row: Vec<&str> = curve
        .lines()
        .nth(1)
        .expect("one episode")
        .split(',')
        .collect();
    // 300 s of 15 s greens and 3 s yellows: more than 10 decisions.
    assert!(row[5].parse::<usize>().unwrap() > 10, "{curve}");
    for backend in ["native", "sumo"] {
        let out = vclight(&[
            "control",
            "--model",
            m.to_str().unwrap(),
            "--backend",
            backend,
            "--flow",
            "1200",
            "--duration",
            "300",
            "--range",
            "300",
        ]);
        assert!(
            out.status.success(),
            "{backend}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(
            text.contains(&format!("on {backend}")) && text.contains("decisions"),
            "{text}"
        );
    }
}

#[test]
fn serve_names_the_bad_setting_and_the_busy_address() {
    let tmp = tempfile::tempdir().unwrap();
    let m = tmp.path().join("m");
    let out = vclight(&[
        "train",
        "--episodes",
        "1",
        "--horizon",
        "120",
        "--envs",
        "1",
        "--quiet",
        "--out",
        m.to_str().unwrap(),
    ]);
    ok(&out);
    // A zero watchdog is the flag's fault, not the model's.
    let out = vclight(&["serve", "--model", m.to_str().unwrap(), "--watchdog", "0"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--watchdog") && !err.contains(m.to_str().unwrap()),
        "{err}"
    );
    // An address in use is named.
    let busy = std::net::TcpListener::bind("127.0.0.1:0").unwrap();
    let addr = busy.local_addr().unwrap().to_string();
    let out = vclight(&["serve", "--model", m.to_str().unwrap(), "--addr", &addr]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains(&addr), "{err}");
}
