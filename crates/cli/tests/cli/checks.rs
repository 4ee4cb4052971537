//! End-to-end checks that vclight refuses what would give wrong numbers, refuses
//! absurd input instead of crashing, and loses no work (issue 13).

use super::{err, ok, read, vclight};
use std::path::Path;
use std::process::Command;

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// A tiny PPO training into `out` (one-minute episodes); `extra` flags appended.
fn train(out: &Path, episodes: &str, extra: &[&str]) -> std::process::Output {
    let mut a = vec![
        "train",
        "--episodes",
        episodes,
        "--horizon",
        "60",
        "--envs",
        "1",
        "--quiet",
        "--out",
        s(out),
    ];
    a.extend_from_slice(extra);
    vclight(&a)
}

/// A one-run evaluation into `out`; flags in `extra` replace the defaults.
fn evaluate(out: &Path, extra: &[&str]) -> std::process::Output {
    let defaults = [
        ("--controller", "fixed"),
        ("--flows", "500"),
        ("--runs", "1"),
        ("--duration", "300"),
        ("--warmup", "0"),
    ];
    let mut a = vec!["evaluate", "--out", s(out)];
    for (f, v) in defaults {
        if !extra.contains(&f) {
            a.extend([f, v]);
        }
    }
    a.extend_from_slice(extra);
    vclight(&a)
}

/// Rerunning into an --out with another configuration used to mix its old runs into
/// the new summary; now it refuses, naming the fields. Only the grid may change, and
/// the summary then covers the requested grid.
#[test]
fn evaluate_refuses_an_out_holding_another_configuration() {
    let tmp = tempfile::tempdir().unwrap();
    let ev = tmp.path().join("ev");
    ok(&evaluate(&ev, &[]));
    for (flags, field) in [
        (&["--range", "300"][..], "env.range_m"),
        (&["--heavy-share", "0.2"][..], "heavy_share"),
        (&["--warmup", "60"][..], "env.warmup_s"),
        (&["--duration", "400"][..], "env.horizon_s"),
        (&["--sensor-noise", "position=1"][..], "env.sensor_noise"),
        (&["--seed", "3"][..], "seed"),
    ] {
        let out = evaluate(&ev, flags);
        assert_eq!(out.status.code(), Some(2), "{flags:?}: {}", err(&out));
        assert!(err(&out).contains(field), "{field}: {}", err(&out));
    }
    // Another controller and more runs into the same folder: allowed.
    ok(&evaluate(
        &ev,
        &["--controller", "fixed,sotl", "--runs", "2"],
    ));
    assert_eq!(read(&ev.join("runs.csv")).lines().count(), 5);
    // Back to the smaller grid: the summary holds only its run.
    ok(&evaluate(&ev, &[]));
    assert_eq!(read(&ev.join("runs.csv")).lines().count(), 2);
}

/// A model with n = 20 cells needs a range above ≈ 382 m: at 300 m every decision
/// used to fail silently (the run held its phase and was reported as the model's).
/// Now the evaluation refuses it up front, naming the smallest feasible range.
#[test]
fn evaluate_refuses_a_model_that_cannot_run_at_the_range() {
    let tmp = tempfile::tempdir().unwrap();
    let m = tmp.path().join("m20");
    ok(&train(&m, "1", &["--cells", "20"]));
    let ev = tmp.path().join("ev");
    let out = evaluate(&ev, &["--model", s(&m), "--models-only", "--range", "300"]);
    assert_eq!(out.status.code(), Some(2), "{}", err(&out));
    assert!(err(&out).contains("above 381.7 m"), "{}", err(&out));
    assert!(!ev.join("runs.csv").exists());
    ok(&evaluate(
        &ev,
        &["--model", s(&m), "--models-only", "--range", "400"],
    ));
}

/// `--resume` used to check only the algorithm and silently ignore other flags; a
/// plain `train` into a folder with a model overwrote it.
#[test]
fn train_resume_refuses_differing_flags_and_plain_train_needs_force() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path().join("t");
    ok(&train(&d, "1", &[]));
    for (flags, field) in [
        (&["--cells", "12"][..], "env.partition.cells"),
        (&["--algo", "dqn"][..], "algo"),
        (&["--state", "fcl"][..], "env.partition.scheme"),
        (&["--range", "400"][..], "env.range_m"),
    ] {
        let mut f = flags.to_vec();
        f.push("--resume");
        let out = train(&d, "2", &f);
        assert_eq!(out.status.code(), Some(2), "{flags:?}: {}", err(&out));
        assert!(err(&out).contains(field), "{}", err(&out));
    }
    // The same flags as saved, and more episodes: it resumes.
    ok(&train(&d, "2", &["--resume"]));
    assert!(read(&d.join("checkpoint/checkpoint.json")).contains("\"episode\": 2"));
    let out = train(&d, "1", &[]);
    assert_eq!(out.status.code(), Some(2));
    assert!(err(&out).contains("--force"), "{}", err(&out));
    ok(&train(&d, "1", &["--force"]));
    assert!(read(&d.join("checkpoint/checkpoint.json")).contains("\"episode\": 1"));
}

/// `--resume` on a folder whose run never reached a checkpoint starts it from the
/// beginning and says so (it used to fail with "no checkpoint.json here").
#[test]
fn train_resume_without_a_checkpoint_starts_from_the_beginning() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path().join("never");
    let out = train(&d, "1", &["--resume"]);
    ok(&out);
    assert!(
        err(&out).contains("starting it from the beginning"),
        "{}",
        err(&out)
    );
    assert!(d.join("checkpoint/checkpoint.json").is_file());
}

/// A run killed long before its first every-N-episodes checkpoint keeps the work of
/// its last `checkpoint_every_s` seconds, and `--resume` continues it.
#[test]
fn train_checkpoints_by_wall_time_so_a_kill_loses_little() {
    let tmp = tempfile::tempdir().unwrap();
    let cfg = tmp.path().join("c.toml");
    std::fs::write(
        &cfg,
        "checkpoint_every = 1000000\ncheckpoint_every_s = 0.5\n",
    )
    .unwrap();
    let d = tmp.path().join("t");
    let mut child = Command::new(env!("CARGO_BIN_EXE_vclight"))
        .args([
            "train",
            "--config",
            s(&cfg),
            "--episodes",
            "1000000",
            "--horizon",
            "60",
            "--envs",
            "1",
            "--quiet",
            "--out",
            s(&d),
        ])
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let meta = d.join("checkpoint/checkpoint.json");
    let t0 = std::time::Instant::now();
    while !meta.is_file() && t0.elapsed().as_secs() < 120 {
        std::thread::sleep(std::time::Duration::from_millis(100));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let m: serde_json::Value = serde_json::from_str(&read(&meta)).expect("a checkpoint by time");
    let done = m["episode"].as_u64().unwrap();
    assert!(done >= 1);
    let more = (done + 1).to_string();
    ok(&train(&d, &more, &["--resume", "--config", s(&cfg)]));
    let m: serde_json::Value = serde_json::from_str(&read(&meta)).unwrap();
    assert_eq!(m["episode"].as_u64(), Some(done + 1));
}

/// `summary.json` after a resume reports this process's timing, the earlier ones'
/// and the total (it used to cover only the resumed part).
#[test]
fn summary_timing_after_resume_reports_both_parts_and_the_total() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path().join("t");
    ok(&train(&d, "2", &[]));
    ok(&train(&d, "3", &["--resume"]));
    let v: serde_json::Value = serde_json::from_str(&read(&d.join("summary.json"))).unwrap();
    assert_eq!(v["timing"]["episodes"].as_u64(), Some(1));
    assert_eq!(v["timing_earlier"]["episodes"].as_u64(), Some(2));
    assert_eq!(v["timing_total"]["episodes"].as_u64(), Some(3));
    let total = v["timing_total"]["total_s"].as_f64().unwrap();
    let parts =
        v["timing"]["total_s"].as_f64().unwrap() + v["timing_earlier"]["total_s"].as_f64().unwrap();
    assert!((total - parts).abs() < 1e-9);
}

/// Learning settings out of their range are refused (they trained an all-NaN model
/// with exit 0).
#[test]
fn train_refuses_learning_settings_out_of_range() {
    let tmp = tempfile::tempdir().unwrap();
    for (line, name) in [
        ("[ppo]\nlr = nan\n", "ppo.lr"),
        ("[ppo]\nlr = -0.001\n", "ppo.lr"),
        ("[ppo]\ngamma = 1.5\n", "ppo.gamma"),
        ("[ppo]\nclip = -1.0\n", "ppo.clip"),
        ("[dqn]\nlr = nan\n", "dqn.lr"),
        ("checkpoint_every_s = 0.0\n", "checkpoint_every_s"),
    ] {
        let cfg = tmp.path().join("c.toml");
        std::fs::write(&cfg, line).unwrap();
        let d = tmp.path().join("never");
        let out = train(&d, "1", &["--config", s(&cfg)]);
        assert_eq!(out.status.code(), Some(2), "{line}: {}", err(&out));
        assert!(err(&out).contains(name), "{}", err(&out));
        assert!(!d.join("checkpoint").exists());
    }
}

/// Absurd sizes used to abort on allocation or grow for 30 s; now they are refused
/// up front with exit 2 and a short message (numbers not printed with 309 digits).
#[test]
fn absurd_sizes_are_refused_up_front() {
    let t0 = std::time::Instant::now();
    for args in [
        &["partition", "--range", "500", "--cells", "4000000000"][..],
        &["partition", "--range", "1e308", "--cells", "2"][..],
        &["demand", "--flow", "1e12"][..],
        &["demand", "--duration", "1e8"][..],
        &["simulate", "--duration", "1e9"][..],
        &["evaluate", "--duration", "1e9", "--out", "/tmp/never"][..],
        &["evaluate", "--flows", "1e12", "--out", "/tmp/never"][..],
        &["train", "--flow", "1e12", "--out", "/tmp/never"][..],
        &[
            "partition",
            "--range",
            "500",
            "--scheme",
            "lane",
            "--cells",
            "5",
        ][..],
        &[
            "train",
            "--state",
            "lane",
            "--cells",
            "5",
            "--out",
            "/tmp/never",
        ][..],
        &[
            "train",
            "--flow",
            "1000",
            "--stochastic",
            "--out",
            "/tmp/never",
        ][..],
    ] {
        let out = vclight(args);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", err(&out));
        let e = err(&out);
        assert!(
            e.len() < 400 && !e.contains("0000000000000000"),
            "{args:?}: {e}"
        );
    }
    assert!(t0.elapsed().as_secs() < 20, "refusals must be immediate");
}

/// The rough edges a new user hit: help that lists every bench target and shows the
/// training defaults, `simulate` taking every classical controller, one pedestrian
/// warning per command, and each experiment with its own default output folder.
#[test]
fn help_simulate_warnings_and_experiment_folders() {
    let h = String::from_utf8_lossy(&vclight(&["bench", "--help"]).stdout).into_owned();
    assert!(h.contains("`rl`") && h.contains("`deploy`"), "{h}");
    let h = String::from_utf8_lossy(&vclight(&["train", "--help"]).stdout).into_owned();
    for d in [
        "3000]",
        "[default: 0]",
        "[default: 2]",
        "[default: 3600]",
        "[default: native]",
    ] {
        assert!(h.contains(d), "{d}: {h}");
    }
    for c in ["fixed", "webster", "actuated", "max-pressure", "sotl"] {
        let out = vclight(&["simulate", "--controller", c, "--duration", "300", "--json"]);
        ok(&out);
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        assert!(v["departed"].as_u64().unwrap() > 0, "{c}");
    }
    let tmp = tempfile::tempdir().unwrap();
    let out = train(&tmp.path().join("t"), "2", &[]);
    ok(&out);
    let warnings: Vec<&str> = std::str::from_utf8(&out.stderr)
        .unwrap()
        .lines()
        .filter(|l| l.contains("pedestrian minimum"))
        .collect();
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert!(warnings[0].starts_with("warning: "), "{warnings:?}");
    for (name, file) in [
        ("transfer", "transfer.toml"),
        ("sumo-check", "experiment.toml"),
    ] {
        let out = Command::new(env!("CARGO_BIN_EXE_vclight"))
            .current_dir(tmp.path())
            .args([
                "experiment",
                name,
                "--stage",
                "evaluate",
                "--models",
                "none",
            ])
            .output()
            .unwrap();
        assert!(!out.status.success());
        assert!(
            tmp.path().join("runs").join(name).join(file).is_file(),
            "{name}: {}",
            err(&out)
        );
    }
    assert!(!tmp.path().join("runs/compare").exists());
}
