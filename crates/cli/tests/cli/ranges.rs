//! Issue 15's and 21's training options end to end: range-randomised training, the
//! physical state, the phase features and a reward by name, through train, evaluate
//! and the deployment path (`control`).

use super::vclight;

fn stderr(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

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
    assert!(out.status.success(), "{}", stderr(&out));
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
        assert!(out.status.success(), "{}", stderr(&out));
        let err = stderr(&out);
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
    assert!(out.status.success(), "{}", stderr(&out));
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
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        assert!(stderr(&out).contains(says), "{args:?}: {}", stderr(&out));
    }
}
