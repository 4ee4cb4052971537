//! Issue 15's and 21's training options end to end: range-randomised training, the
//! physical state, the phase features and a reward by name, through train, evaluate
//! and the deployment path (`control`).

use super::{err, ok, vclight};

#[test]
fn range_randomised_physical_phase_model_trains_evaluates_and_deploys() {
    let tmp = tempfile::tempdir().unwrap();
    let m = tmp.path().join("m");
    let m = m.to_str().unwrap();
    let out = vclight(&[
        "train",
        "--range-min",
        "150",
        "--range-max",
        "600",
        "--features",
        "physical",
        "--phase-obs",
        "--reward",
        "0.5*queue+paper",
        "--episodes",
        "2",
        "--horizon",
        "120",
        "--envs",
        "1",
        "--quiet",
        "--out",
        m,
    ]);
    ok(&out);
    let cfg = std::fs::read_to_string(tmp.path().join("m/config.toml")).unwrap();
    for want in [
        "range_interval_m = [",
        "features = \"physical\"",
        "phase_obs = true",
        "reward_spec = \"paper+0.5*queue\"",
    ] {
        assert!(cfg.contains(want), "{want} not in\n{cfg}");
    }
    // Inside the interval: no warning; outside it: a warning, and the run still goes.
    for (range, warns) in [("400", false), ("800", true)] {
        let e = tmp.path().join(format!("e{range}"));
        let out = vclight(&[
            "evaluate",
            "--model",
            m,
            "--controller",
            "fixed",
            "--flows",
            "1000",
            "--runs",
            "1",
            "--duration",
            "300",
            "--warmup",
            "0",
            "--range",
            range,
            "--out",
            e.to_str().unwrap(),
        ]);
        ok(&out);
        let err = err(&out);
        assert_eq!(
            err.contains("trained on detection ranges 150–600 m"),
            warns,
            "{err}"
        );
    }
    // The deployment path computes the phase features from its own decisions.
    let out = vclight(&[
        "control",
        "--model",
        m,
        "--backend",
        "native",
        "--flow",
        "1200",
        "--duration",
        "300",
        "--range",
        "300",
    ]);
    ok(&out);
    assert!(String::from_utf8_lossy(&out.stdout).contains("decisions"));
}

#[test]
fn training_options_refuse_bad_values() {
    let tmp = tempfile::tempdir().unwrap();
    let m = tmp.path().join("m");
    let m = m.to_str().unwrap();
    for (args, says) in [
        (
            vec!["--range-min", "150"],
            "--range-min and --range-max go together",
        ),
        (
            vec!["--range-min", "600", "--range-max", "150"],
            "range_interval_m",
        ),
        (
            vec!["--range-min", "30", "--range-max", "600"],
            "infeasible VCL partition",
        ),
        (vec!["--reward", "speed"], "unknown term \"speed\""),
        (vec!["--features", "density"], "paper or physical"),
    ] {
        let mut a = vec!["train", "--episodes", "1", "--quiet", "--out", m];
        a.extend(&args);
        let out = vclight(&a);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", err(&out));
        assert!(err(&out).contains(says), "{args:?}: {}", err(&out));
    }
}

/// The range study end to end at a toy budget: every study model once per training
/// seed (the randomised one with its own episodes), every seed run at every study
/// range, and the report's rows, per-seed figures, cell counts and plot.
#[test]
fn range_study_trains_each_seed_and_reports_per_seed_gaps() {
    let tmp = tempfile::tempdir().unwrap();
    let mut cfg = vclight_eval::experiments::TransferConfig::ranges();
    cfg.ranges = vec![250.0];
    cfg.study_ranges = vec![150.0, 250.0];
    cfg.study_flows = vec![1000.0];
    cfg.randomised = Some([150.0, 250.0]);
    cfg.train_seeds = vec![0, 3];
    cfg.randomised_episodes = Some(2);
    cfg.train.episodes = 1;
    cfg.train.envs = 1;
    cfg.train.env.horizon_s = 120.0;
    cfg.runs = 1;
    cfg.duration_s = 240.0;
    cfg.warmup_s = 0.0;
    let c = tmp.path().join("study.toml");
    std::fs::write(&c, toml::to_string(&cfg).unwrap()).unwrap();
    let out_dir = tmp.path().join("out");
    let out = vclight(&[
        "experiment",
        "transfer",
        "--config",
        c.to_str().unwrap(),
        "--out",
        out_dir.to_str().unwrap(),
        "--jobs",
        "1",
    ]);
    ok(&out);
    // Two ranges and the randomised model, two seeds each.
    for (dir, episodes, seed) in [
        ("ppo-250m", 1, 0),
        ("ppo-250m-s3", 1, 3),
        ("ppo-150m-s3", 1, 3),
        ("ppo-150-250m", 2, 0),
        ("ppo-150-250m-s3", 2, 3),
    ] {
        let d = out_dir.join("models").join(dir);
        assert_eq!(
            vclight_eval::experiments::episodes_done(&d),
            episodes,
            "{dir}"
        );
        let t = std::fs::read_to_string(d.join("config.toml")).unwrap();
        assert!(t.contains(&format!("\nseed = {seed}\n")), "{dir}: {t}");
    }
    let md = std::fs::read_to_string(out_dir.join("report.md")).unwrap();
    assert!(md.contains("Training seeds [0, 3]"), "{md}");
    // At 150 m: the 250 m model and the randomised one, each seed's figure beside the
    // mean ("a / b"); at 250 m only the randomised one visits.
    let rows: Vec<&str> = md
        .lines()
        .filter(|l| l.starts_with("| 150 | 1000 |") || l.starts_with("| 250 | 1000 |"))
        .collect();
    assert_eq!(rows.len(), 3, "{md}");
    assert!(
        rows.iter().all(|r| r.matches(" / ").count() == 2),
        "{rows:?}"
    );
    assert!(
        md.contains("| PPO-150-250m | ") && md.contains(" of 2 |"),
        "{md}"
    );
    assert!(out_dir.join("plots/range_gap.png").is_file());
}
