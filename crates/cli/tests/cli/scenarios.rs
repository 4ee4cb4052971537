//! The `vclight` commands on SUMO scenarios: `simulate --scenario`, `scenario site`.

use super::{ok, vclight};

fn scenario_file(name: &str) -> String {
    format!(
        "{}/../../scenarios/{name}/{name}.sumocfg",
        env!("CARGO_MANIFEST_DIR")
    )
}

/// `simulate --scenario` on the T junction in SUMO: NETWORKS §8's fields, the guard
/// stated, one junction; natively the same fields; an unknown backend, an unknown
/// `--tls` and `--begin` ≥ `--end` are clear errors (exit 2).
#[test]
fn simulate_a_scenario_in_sumo() {
    let t = scenario_file("tjunction");
    let out = vclight(&[
        "simulate",
        "--scenario",
        &t,
        "--backend",
        "sumo",
        "--controller",
        "webster",
        "--end",
        "600",
        "--warmup",
        "100",
        "--json",
    ]);
    ok(&out);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for k in [
        "mean_delay_s",
        "mean_trip_time_s",
        "mean_waiting_time_s",
        "mean_time_loss_s",
        "mean_delay_arrived_s",
        "arrived",
        "teleports",
        "mean_queue",
        "departed",
        "vehicle_steps",
        "wall_s",
    ] {
        assert!(v[k].is_number(), "{k}: {v}");
    }
    assert!(v["arrived"].as_f64().unwrap() > 100.0, "{v}");
    // Vehicle-steps count the running vehicles every second: each runs for ~a minute.
    assert!(
        v["vehicle_steps"].as_f64().unwrap() > 30.0 * v["departed"].as_f64().unwrap(),
        "{v}"
    );
    assert_eq!(v["guard"]["max_red_s"], 120.0);
    assert!(
        v["junctions"]["C"]["throughput"].as_f64().unwrap() > 100.0,
        "{v}"
    );
    // The same run on the native simulator: the same fields, its own backend name,
    // the same vehicles scheduled.
    let mut a: Vec<&str> = vec!["simulate", "--scenario", &t, "--backend", "native"];
    a.extend([
        "--controller",
        "webster",
        "--end",
        "600",
        "--warmup",
        "100",
        "--json",
    ]);
    let out = vclight(&a);
    ok(&out);
    let n: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(n["backend"], "native");
    assert_eq!(n["scheduled"], v["scheduled"]);
    for k in v.as_object().unwrap().keys() {
        assert!(n.get(k).is_some(), "{k} missing natively: {n}");
    }
    for (args, want) in [
        (vec!["--backend", "cityflow"], "unknown backend"),
        (
            vec!["--backend", "sumo", "--tls", "Q"],
            "--tls Q: no such traffic light",
        ),
        (
            vec!["--backend", "sumo", "--begin", "700", "--end", "600"],
            "before --end",
        ),
    ] {
        let mut a = vec!["simulate", "--scenario", &t];
        a.extend(args);
        let out = vclight(&a);
        assert_eq!(out.status.code(), Some(2));
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(want), "{err}");
    }
}

/// `scenario site` writes one light's layout as JSON (atomically with `--out`); an
/// unknown light is a clear error naming the ones there are.
#[test]
fn scenario_site_file() {
    let tmp = tempfile::tempdir().unwrap();
    let f = tmp.path().join("site.json");
    let t = scenario_file("tjunction");
    let out = vclight(&[
        "scenario",
        "site",
        &t,
        "--tls",
        "C",
        "--out",
        f.to_str().unwrap(),
    ]);
    ok(&out);
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&f).unwrap()).unwrap();
    assert_eq!(v["layout"]["id"], "C");
    assert_eq!(v["layout"]["rows"][0]["lane"], "EC_1");
    assert_eq!(v["layout"]["actions"].as_array().unwrap().len(), 2);
    assert_eq!(v["detection"], "upstream");
    let out = vclight(&["scenario", "site", "testbed", "--tls", "5"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("no traffic light \"5\" (it has 9)"), "{err}");
}

/// `evaluate --backend sumo` and `train --scenario --backend sumo` into a relative
/// `--out`: SUMO runs inside each run's folder, so the folder must not be handed over
/// relative to the caller's (it was: every run failed with "Could not access
/// configuration").
#[test]
fn sumo_evaluation_into_a_relative_folder() {
    let tmp = tempfile::tempdir().unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_vclight"))
        .args(["evaluate", "--backend", "sumo", "--controller", "fixed"])
        .args(["--flows", "500", "--runs", "1", "--duration", "300"])
        .args(["--warmup", "0", "--out", "rel/eval", "--jobs", "1"])
        .current_dir(tmp.path())
        .output()
        .unwrap();
    ok(&out);
    assert!(tmp.path().join("rel/eval/summary.csv").is_file());
    // Training at a scenario in SUMO, into a relative --out (it failed the same way).
    let t = scenario_file("tjunction");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_vclight"))
        .args([
            "train",
            "--scenario",
            &t,
            "--backend",
            "sumo",
            "--episodes",
            "1",
        ])
        .args(["--end", "120", "--quiet", "--out", "rel/train"])
        .current_dir(tmp.path())
        .output()
        .unwrap();
    ok(&out);
    assert!(tmp
        .path()
        .join("rel/train/checkpoint/checkpoint.json")
        .is_file());
}

/// A VCL-PPO trained at the T junction in SUMO (2 short episodes) records the
/// junction's layout in its checkpoint; `evaluate --scenario` runs it beside the
/// classical controllers through the same guard and writes NETWORKS §8's
/// `<metric>_mean`/`_std` columns; a rerun into the folder redoes nothing and gives the
/// same table. The model at the 4×4 grid's first light (another layout), an unknown
/// backend, an unknown `--tls` and training one policy over the spider's lights of
/// different layouts are clear errors (exit 2). `export --scenario` writes the run both backends would run.
#[test]
fn learned_controller_on_a_scenario() {
    let t = scenario_file("tjunction");
    let tmp = tempfile::tempdir().unwrap();
    let model = tmp.path().join("m");
    let m = model.to_str().unwrap();
    let out = vclight(&[
        "train",
        "--scenario",
        &t,
        "--backend",
        "sumo",
        "--episodes",
        "2",
        "--end",
        "300",
        "--out",
        m,
        "--quiet",
    ]);
    ok(&out);
    let meta: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(model.join("checkpoint/checkpoint.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(meta["layout"]["tls"], "C");
    assert_eq!(meta["layout"]["actions"].as_array().unwrap().len(), 2);
    assert_eq!(meta["lanes"], 5);
    let ev = tmp.path().join("ev");
    let e = ev.to_str().unwrap();
    let args = [
        "evaluate",
        "--scenario",
        &t,
        "--backend",
        "sumo",
        "--controller",
        "fixed,max-pressure",
        "--model",
        m,
        "--runs",
        "1",
        "--end",
        "300",
        "--out",
        e,
        "--jobs",
        "1",
    ];
    let out = vclight(&args);
    ok(&out);
    let summary = std::fs::read_to_string(ev.join("summary.csv")).unwrap();
    let head = summary.lines().next().unwrap();
    assert!(
        head.starts_with("controller,scale,runs,mean_delay_s_mean,mean_delay_s_std"),
        "{head}"
    );
    assert_eq!(summary.lines().count(), 4, "{summary}");
    assert!(
        summary
            .lines()
            .any(|l| l.starts_with(&format!("model:{m},1,1,"))),
        "{summary}"
    );
    let runs = std::fs::read_to_string(ev.join("runs.csv")).unwrap();
    // The same SUMO seed for every controller (common random numbers).
    assert!(
        runs.lines()
            .skip(1)
            .all(|l| l.split(',').nth(3) == Some("10000")),
        "{runs}"
    );
    let again = vclight(&args);
    assert!(again.status.success());
    assert_eq!(std::fs::read_to_string(ev.join("runs.csv")).unwrap(), runs);
    let g = scenario_file("grid4");
    let sp = scenario_file("spider");
    let e2 = tmp.path().join("ev2");
    for (args, want) in [
        (
            vec![
                "evaluate",
                "--scenario",
                &g,
                "--backend",
                "sumo",
                "--tls",
                "A0",
                "--models-only",
                "--model",
                m,
                "--out",
                e2.to_str().unwrap(),
            ],
            "rows",
        ),
        (
            vec!["evaluate", "--scenario", &t, "--backend", "cityflow"],
            "unknown backend \"cityflow\"",
        ),
        (
            vec![
                "train",
                "--scenario",
                &t,
                "--backend",
                "sumo",
                "--tls",
                "Q",
                "--out",
                e2.to_str().unwrap(),
            ],
            "--tls Q: no such traffic light",
        ),
        (
            vec![
                "train",
                "--scenario",
                &format!("testbed,{t}"),
                "--backend",
                "sumo",
                "--out",
                e2.to_str().unwrap(),
            ],
            "the testbed trains on its own",
        ),
        (
            vec![
                "train",
                "--scenario",
                &format!("{t},{sp}"),
                "--backend",
                "sumo",
                "--tls",
                "C",
                "--out",
                e2.to_str().unwrap(),
            ],
            "--tls names lights of one scenario",
        ),
        (
            vec![
                "evaluate",
                "--scenario",
                &t,
                "--backend",
                "sumo",
                "--flows",
                "1000",
            ],
            "--flows: not on a scenario",
        ),
        (
            vec!["train", "--tls", "C", "--out", e2.to_str().unwrap()],
            "only with --scenario",
        ),
        (
            vec![
                "evaluate",
                "--models-only",
                "--model",
                m,
                "--runs",
                "1",
                "--out",
                e2.to_str().unwrap(),
            ],
            "evaluate it with --scenario",
        ),
        (
            vec![
                "train",
                "--scenario",
                &t,
                "--backend",
                "cityflow",
                "--out",
                e2.to_str().unwrap(),
            ],
            "unknown backend \"cityflow\"",
        ),
    ] {
        let out = vclight(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(want), "{args:?}: {err}");
    }
    let ex = tmp.path().join("ex");
    let out = vclight(&[
        "export",
        "--scenario",
        &t,
        "--begin",
        "100",
        "--end",
        "400",
        "--out",
        ex.to_str().unwrap(),
    ]);
    ok(&out);
    let cfg = std::fs::read_to_string(ex.join("run.sumocfg")).unwrap();
    assert!(
        cfg.contains("<begin value=\"100\"/>") && cfg.contains("<end value=\"400\"/>"),
        "{cfg}"
    );
    assert!(std::fs::read_to_string(ex.join("routes.rou.xml"))
        .unwrap()
        .contains("<vehicle"));
}

/// `tune --scenario` ranks a grid by mean delay in SUMO and writes the winner's
/// settings, which `evaluate --scenario --classical` then runs (and records); Webster
/// (NETWORKS §5's own settings), an evaluation seed and `--flows` are refused.
#[test]
fn tune_on_a_scenario() {
    let t = scenario_file("tjunction");
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("tune");
    let o = out.to_str().unwrap();
    let base = [
        "tune",
        "--scenario",
        &t,
        "--end",
        "300",
        "--seeds",
        "1,2",
        "--jobs",
        "1",
        "--out",
        o,
    ];
    let mut args = base.to_vec();
    args.extend(["--controller", "max-pressure", "--grid", "interval_s=5,15"]);
    let r = vclight(&args);
    ok(&r);
    let csv = std::fs::read_to_string(out.join("tune_max-pressure.csv")).unwrap();
    assert!(
        csv.starts_with("rank,interval_s,score,delay_x1,teleports\n"),
        "{csv}"
    );
    assert_eq!(csv.lines().count(), 3, "{csv}");
    // The winner scores 1 (best at the only scale), the other at least 1.
    let scores: Vec<f64> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(2).unwrap().parse().unwrap())
        .collect();
    assert!((scores[0] - 1.0).abs() < 1e-9 && scores[1] >= 1.0, "{csv}");
    let best: f64 = csv
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .nth(1)
        .unwrap()
        .parse()
        .unwrap();
    let toml = std::fs::read_to_string(out.join("classical_max-pressure.toml")).unwrap();
    assert!(toml.contains(&format!("interval_s = {best:?}")), "{toml}");
    let ev = tmp.path().join("ev");
    let r = vclight(&[
        "evaluate",
        "--scenario",
        &t,
        "--backend",
        "sumo",
        "--controller",
        "max-pressure",
        "--runs",
        "1",
        "--end",
        "300",
        "--classical",
        out.join("classical_max-pressure.toml").to_str().unwrap(),
        "--out",
        ev.to_str().unwrap(),
    ]);
    ok(&r);
    let cfg = std::fs::read_to_string(ev.join("config.json")).unwrap();
    assert!(cfg.contains(&format!("\"interval_s\": {best:?}")), "{cfg}");
    for (extra, want) in [
        (
            vec!["--controller", "webster"],
            "keeps NETWORKS §5's settings",
        ),
        (
            vec!["--controller", "actuated", "--seeds", "10000"],
            "not a training seed",
        ),
        (
            vec!["--controller", "actuated", "--flows", "1000"],
            "--flows: not on a scenario",
        ),
    ] {
        let mut args = base.to_vec();
        args.retain(|a| *a != "--seeds" && *a != "1,2");
        args.extend(extra);
        let r = vclight(&args);
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(want), "{args:?}: {err}");
    }
}

/// The native backend on a scenario needs no SUMO: `evaluate --scenario --backend
/// native` with SUMO out of reach (no `SUMO_HOME`, a `PATH` without it) runs every
/// controller and writes the same tables as in SUMO.
#[test]
fn native_scenario_evaluation_without_sumo() {
    let t = scenario_file("spider");
    let tmp = tempfile::tempdir().unwrap();
    let out_dir = tmp.path().join("ev");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_vclight"))
        .args(["evaluate", "--scenario", &t, "--backend", "native"])
        .args([
            "--controller",
            "fixed,max-pressure",
            "--runs",
            "2",
            "--end",
            "900",
        ])
        .arg("--out")
        .arg(&out_dir)
        .env_remove("SUMO_HOME")
        .env("PATH", "/usr/bin:/bin")
        .output()
        .unwrap();
    ok(&out);
    let summary = std::fs::read_to_string(out_dir.join("summary.csv")).unwrap();
    assert_eq!(summary.lines().count(), 3, "{summary}");
    assert!(summary.lines().nth(1).unwrap().starts_with("fixed,1,2,"));
    let runs = std::fs::read_to_string(out_dir.join("runs.csv")).unwrap();
    assert_eq!(runs.lines().count(), 5, "{runs}");
}

/// `tune --scenario --backend native`: the same search on the native simulator (the
/// same table and winner's file, "natively" in the report); `--backend` without a
/// scenario is a clear error.
#[test]
fn tune_on_a_scenario_natively() {
    let t = scenario_file("spider");
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("tune");
    let r = vclight(&[
        "tune",
        "--scenario",
        &t,
        "--backend",
        "native",
        "--end",
        "600",
        "--seeds",
        "1,2",
        "--controller",
        "max-pressure",
        "--grid",
        "interval_s=5,15",
        "--out",
        out.to_str().unwrap(),
    ]);
    ok(&r);
    assert!(String::from_utf8_lossy(&r.stdout).contains("natively"));
    let csv = std::fs::read_to_string(out.join("tune_max-pressure.csv")).unwrap();
    assert_eq!(csv.lines().count(), 3, "{csv}");
    assert!(out.join("classical_max-pressure.toml").exists());
    let r = vclight(&["tune", "--controller", "actuated", "--backend", "native"]);
    assert_eq!(r.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&r.stderr).contains("on a scenario only"));
}

/// `--sim NAME=VALUE,…`: the native simulator's settings reach the engine in
/// `simulate`, `evaluate` and `train` on a scenario (the saturated T junction under
/// actuated control with SUMO's inside-crossing rule, and a training episode free of
/// dawdling, come out otherwise than under the defaults),
/// are recorded beside the results and the model, and are refused where they cannot
/// apply: an unknown name, a value of the wrong type, the testbed, SUMO.
#[test]
fn native_simulator_settings_on_a_scenario() {
    let t = scenario_file("tjunction");
    let x = "sumo_inside_crossings=true";
    let sim = |extra: &[&str]| {
        let mut args = vec![
            "simulate",
            "--scenario",
            &t,
            "--backend",
            "native",
            "--controller",
            "actuated",
            "--scale",
            "2",
            "--json",
        ];
        args.extend_from_slice(extra);
        let out = vclight(&args);
        ok(&out);
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        v["mean_delay_s"].as_f64().unwrap()
    };
    assert_ne!(sim(&[]), sim(&["--sim", x]));

    let tmp = tempfile::tempdir().unwrap();
    let ev = tmp.path().join("ev");
    let out = vclight(&[
        "evaluate",
        "--scenario",
        &t,
        "--backend",
        "native",
        "--controller",
        "actuated",
        "--runs",
        "1",
        "--end",
        "600",
        "--sim",
        x,
        "--out",
        ev.to_str().unwrap(),
    ]);
    ok(&out);
    let cfg = std::fs::read_to_string(ev.join("config.json")).unwrap();
    assert!(cfg.contains("\"sumo_inside_crossings\": true"), "{cfg}");
    let md = std::fs::read_to_string(ev.join("summary.md")).unwrap();
    assert!(
        md.contains("native simulator (sumo_inside_crossings = true)"),
        "{md}"
    );

    let train = |name: &str, extra: &[&str]| {
        let dir = tmp.path().join(name);
        let mut args = vec![
            "train",
            "--scenario",
            &t,
            "--episodes",
            "1",
            "--end",
            "600",
            "--quiet",
            "--out",
            dir.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        let out = vclight(&args);
        ok(&out);
        let curve = std::fs::read_to_string(dir.join("learning_curve.csv")).unwrap();
        let cfg = std::fs::read_to_string(dir.join("config.toml")).unwrap();
        (curve, cfg)
    };
    let (plain, plain_cfg) = train("plain", &[]);
    let (switched, switched_cfg) = train("switched", &["--sim", "sigma=0"]);
    assert!(
        plain_cfg.contains("[scenario.sim]") && !plain_cfg.contains("\nsigma = "),
        "{plain_cfg}"
    );
    assert!(switched_cfg.contains("sigma = 0.0"), "{switched_cfg}");
    assert_ne!(plain, switched);

    for (args, says) in [
        (
            vec![
                "simulate",
                "--scenario",
                &t,
                "--sim",
                "sumo_inside_crosings=true",
            ],
            "sumo_inside_crosings",
        ),
        (
            vec!["simulate", "--scenario", &t, "--sim", "sumo_clearing=1"],
            "sumo_clearing",
        ),
        (vec!["simulate", "--sim", x], "--scenario"),
        (
            vec![
                "simulate",
                "--scenario",
                &t,
                "--backend",
                "sumo",
                "--sim",
                x,
            ],
            "--backend sumo",
        ),
        (vec!["evaluate", "--sim", x], "--sim"),
        (vec!["train", "--sim", x, "--episodes", "1"], "--sim"),
        (
            vec!["export", "--scenario", &t, "--sim", x, "--out", "unused"],
            "--sim",
        ),
    ] {
        let r = vclight(&args);
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(says), "{args:?}: {err}");
    }
}
