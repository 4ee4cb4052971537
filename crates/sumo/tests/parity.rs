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

/// A generated scenario (the T junction, its own program) run with vclight's routed
/// demand gives the network metrics plain `sumo -c` gives on the original files, the
/// mean delay computed the same way (NETWORKS §4). On the T junction every trip has one
/// path, so both runs hold the same vehicles on the same routes.
#[test]
fn routed_scenario_matches_plain_sumo_on_its_own_files() {
    let Some(tools) = tools() else { return };
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/tjunction");
    let s = vclight_net::Scenario::load(&root.join("tjunction.sumocfg")).unwrap();
    let tmp = tempfile::tempdir().unwrap();
    let (m, recs) =
        vclight_sumo::scenario::run_programs(&tools, &s, &tmp.path().join("ours"), 0.0, 900.0, 0.0)
            .unwrap();
    assert!(m.scheduled > 250.0 && m.arrived > 200.0, "{m:?}");
    assert!(m.mean_delay_s > 1.0 && m.mean_delay_s.is_finite(), "{m:?}");
    // Plain SUMO on the scenario's own files (it routes the trips itself).
    let plain = tmp.path().join("plain");
    std::fs::create_dir_all(&plain).unwrap();
    let st = std::process::Command::new(tools.tool("sumo"))
        .arg("-c")
        .arg(root.join("tjunction.sumocfg"))
        .args([
            "--end",
            "900",
            "--no-step-log",
            "true",
            "--tripinfo-output.write-unfinished",
            "true",
        ])
        .arg("--tripinfo-output")
        .arg(plain.join("tripinfo.xml"))
        .output()
        .unwrap();
    assert!(
        st.status.success(),
        "{}",
        String::from_utf8_lossy(&st.stderr)
    );
    let (theirs, _) = vclight_sumo::scenario::records(&s, &plain.join("tripinfo.xml")).unwrap();
    let t = vclight_core::netmetrics::NetworkMetrics::of(&theirs, 0.0, 900.0, m.teleports as u64);
    eprintln!("tjunction, 900 s, own program: vclight-routed {m:?}\nplain sumo {t:?}");
    assert_eq!(recs.len(), theirs.len());
    assert_eq!(m.arrived, t.arrived);
    assert!(
        (m.mean_delay_s - t.mean_delay_s).abs() <= 0.01 * t.mean_delay_s,
        "{} vs {}",
        m.mean_delay_s,
        t.mean_delay_s
    );
}

/// `program_at` replays a program as SUMO runs it: a program with offset 17 s given in
/// an additional file, a run beginning at 100 s; SUMO's SaveTLSStates output equals the
/// replayed state at every second.
#[test]
fn program_replay_matches_sumo_with_offset_and_begin() {
    let Some(tools) = tools() else { return };
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path();
    let net = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenarios/tjunction/tjunction.net.xml");
    std::fs::write(
        d.join("p.add.xml"),
        r#"<additional>
  <tlLogic id="C" type="static" programID="x" offset="17">
    <phase duration="30" state="GGgrrGGG"/>
    <phase duration="3" state="yyyrrGyy"/>
    <phase duration="20" state="rrrGGGrr"/>
    <phase duration="4" state="rrryyGrr"/>
  </tlLogic>
  <timedEvent type="SaveTLSStates" source="C" dest="tls.xml"/>
</additional>"#,
    )
    .unwrap();
    std::fs::write(
        d.join("s.sumocfg"),
        format!(
            r#"<configuration><input><net-file value="{}"/><additional-files value="p.add.xml"/></input><time><begin value="100"/><end value="400"/></time></configuration>"#,
            net.display()
        ),
    )
    .unwrap();
    let s = vclight_net::Scenario::load(&d.join("s.sumocfg")).unwrap();
    let prog = &s.net.tls[0];
    assert_eq!((prog.program_id.as_str(), prog.offset), ("x", 17.0));
    let st = std::process::Command::new(tools.tool("sumo"))
        .arg("-c")
        .arg(d.join("s.sumocfg"))
        .args(["--no-step-log", "true"])
        .current_dir(d)
        .output()
        .unwrap();
    assert!(
        st.status.success(),
        "{}",
        String::from_utf8_lossy(&st.stderr)
    );
    let text = std::fs::read_to_string(d.join("tls.xml")).unwrap();
    let mut n = 0;
    vclight_net::xml::walk(&d.join("tls.xml"), &text, |e| {
        if e.name == "tlsState" && e.get("programID") == Some("x") {
            let t = e.num("time")?;
            assert_eq!(
                vclight_core::program::program_at(prog, t).state,
                e.req("state")?,
                "t = {t}"
            );
            n += 1;
        }
        Ok(())
    })
    .unwrap();
    assert!(n >= 290, "{n} states");
}

/// Every traffic light driven over TraCI with its own program replayed by vclight
/// (`program_at`, offsets included) gives exactly the run SUMO gives under its own
/// programs: the T junction, and the 4×4 grid's 16 lights from 100 s on.
#[test]
fn driven_program_replay_equals_sumos_own_programs() {
    let Some(tools) = tools() else { return };
    for (name, begin, end) in [("tjunction", 0.0, 600.0), ("grid4", 100.0, 700.0)] {
        let (s, layouts) = scenario_layouts(name);
        let tmp = tempfile::tempdir().unwrap();
        let (own, _) = vclight_sumo::scenario::run_programs(
            &tools,
            &s,
            &tmp.path().join("own"),
            begin,
            end,
            0.0,
        )
        .unwrap();
        let mut run = vclight_sumo::driven::DrivenRun::start(
            &tools,
            &s,
            &layouts,
            &tmp.path().join("driven"),
            begin,
            end,
            0.0,
        )
        .unwrap();
        let mut seen = 0usize;
        while run.time_s() < end {
            for (k, l) in layouts.iter().enumerate() {
                let p = vclight_core::program::program_at(&s.net.tls[l.tls.ix()], run.time_s());
                run.set_state(k, p.state);
            }
            let st = run.step().unwrap();
            assert_eq!(st.tls.len(), layouts.len());
            seen += st
                .tls
                .iter()
                .map(|t| t.rows.iter().map(Vec::len).sum::<usize>())
                .sum::<usize>();
        }
        let (driven, queue, _) = run.finish(&s).unwrap();
        eprintln!("{name}: own programs {own:?}\ndriven replay {driven:?}, mean queue {queue:.2}");
        assert!(seen > 100, "{name}: vehicles were seen on the rows");
        assert_eq!(driven, own, "{name}");
        // The states set are what SUMO shows: all red holds every vehicle back.
        let mut red = vclight_sumo::driven::DrivenRun::start(
            &tools,
            &s,
            &layouts,
            &tmp.path().join("red"),
            begin,
            end,
            0.0,
        )
        .unwrap();
        while red.time_s() < end {
            for (k, l) in layouts.iter().enumerate() {
                red.set_state(k, &"r".repeat(l.links));
            }
            red.step().unwrap();
        }
        let (r, _, _) = red.finish(&s).unwrap();
        assert!(
            r.arrived < own.arrived / 2.0 && r.mean_delay_s > 2.0 * own.mean_delay_s,
            "{name}: {r:?}"
        );
    }
}

/// A generated scenario (`scenarios/NAME/NAME.sumocfg`) and the layouts of its lights.
fn scenario_layouts(
    name: &str,
) -> (
    vclight_net::Scenario,
    Vec<vclight_core::layout::JunctionLayout>,
) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenarios")
        .join(name)
        .join(format!("{name}.sumocfg"));
    let s = vclight_net::Scenario::load(&path).unwrap();
    let layouts = vclight_core::layout::JunctionLayout::all(
        &s.net,
        &vclight_core::layout::LayoutConfig::default(),
        &Default::default(),
    )
    .unwrap();
    (s, layouts)
}

/// A backend wrapper that records every state set, per traffic light, by time.
struct Recording {
    inner: vclight_sumo::driven::DrivenRun,
    states: Vec<Vec<(f64, String)>>,
}

impl vclight_core::netbackend::NetworkBackend for Recording {
    type Error = vclight_sumo::SumoError;
    fn time_s(&self) -> f64 {
        self.inner.time_s()
    }
    fn set_state(&mut self, k: usize, state: &str) {
        self.states[k].push((self.inner.time_s(), state.to_string()));
        self.inner.set_state(k, state)
    }
    fn step(&mut self) -> Result<vclight_core::netbackend::NetStep, Self::Error> {
        self.inner.step()
    }
}

/// Webster, actuated, max-pressure and SOTL at every light of the T junction and the 4×4
/// grid, through the one guard: every light's shown states never go green → red without
/// a 3 s yellow, never yellow → green, and no green is cut before 5 s; every run moves
/// traffic (delay far below all-red's).
#[test]
fn classical_controllers_on_any_junction_are_safe_in_sumo() {
    let Some(tools) = tools() else { return };
    let guard =
        vclight_core::guard::PhaseGuard::new(vclight_core::guard::GuardConfig::default()).unwrap();
    for name in ["tjunction", "grid4"] {
        let (s, layouts) = scenario_layouts(name);
        let end = 900.0;
        let tmp = tempfile::tempdir().unwrap();
        for ctl in ["fixed", "webster", "actuated", "max-pressure", "sotl"] {
            let controls = layouts
                .iter()
                .map(|l| {
                    vclight_core::netcontrol::controller(ctl, &s, l, &guard, 0.0, end).unwrap()
                })
                .collect();
            let inner = vclight_sumo::driven::DrivenRun::start(
                &tools,
                &s,
                &layouts,
                &tmp.path().join(ctl),
                0.0,
                end,
                0.0,
            )
            .unwrap();
            let mut rec = Recording {
                inner,
                states: vec![Vec::new(); layouts.len()],
            };
            vclight_core::netcontrol::run(&mut rec, &s, &layouts, controls, &guard, end, |_| {})
                .unwrap();
            for (k, seq) in rec.states.iter().enumerate() {
                let n = layouts[k].links;
                let mut since = vec![0.0f64; n];
                let mut prev: Vec<char> = vec!['r'; n];
                for (t, st) in seq {
                    for (i, c) in st.chars().enumerate() {
                        let p = prev[i];
                        let g = |x: char| matches!(x, 'G' | 'g');
                        if g(p) && c == 'r' {
                            panic!(
                                "{name} {ctl} {}: link {i} green -> red at {t}",
                                layouts[k].id
                            );
                        }
                        if p == 'y' && g(c) {
                            panic!(
                                "{name} {ctl} {}: link {i} yellow -> green at {t}",
                                layouts[k].id
                            );
                        }
                        if p == 'y' && c != 'y' && ctl != "fixed" {
                            assert!(
                                (t - since[i] - 3.0).abs() < 1e-9,
                                "{name} {ctl}: yellow {} s",
                                t - since[i]
                            );
                        }
                        if g(p) && c == 'y' && ctl != "fixed" && since[i] > 0.0 {
                            assert!(
                                t - since[i] >= 5.0 - 1e-9,
                                "{name} {ctl}: green cut at {}",
                                t - since[i]
                            );
                        }
                        if g(p) != g(c) || (p == 'y') != (c == 'y') {
                            since[i] = *t;
                        }
                    }
                    prev = st.chars().collect();
                }
            }
            let (m, q, _) = rec.inner.finish(&s).unwrap();
            eprintln!("{name} {ctl}: delay {:.1} s, trip {:.1} s, waiting {:.1} s, queue {q:.2}, arrived {}", m.mean_delay_s, m.mean_trip_time_s, m.mean_waiting_time_s, m.arrived);
            assert!(
                m.arrived > 0.6 * m.scheduled && m.mean_delay_s < 150.0,
                "{name} {ctl}: {m:?}"
            );
        }
    }
}

/// The multi-junction environment in SUMO on the 4×4 grid: 16 agents, each deciding
/// at its own times; a policy that always asks for action 0 starves the other
/// movements, and the guard's maximum red (120 s) serves them anyway — more vehicles
/// arrive than without it. States have each agent's row count.
#[test]
fn network_env_with_sixteen_agents_and_the_maximum_red() {
    let Some(tools) = tools() else { return };
    let (s, layouts) = scenario_layouts("grid4");
    let tmp = tempfile::tempdir().unwrap();
    let end = 900.0;
    let mut arrived = Vec::new();
    for max_red in [None, Some(120.0)] {
        let cfg = vclight_core::netenv::NetEnvConfig {
            guard: vclight_core::guard::GuardConfig {
                max_red_s: max_red,
                ..Default::default()
            },
            ..Default::default()
        };
        let run = vclight_sumo::driven::DrivenRun::start(
            &tools,
            &s,
            &layouts,
            &tmp.path().join(format!("{max_red:?}")),
            0.0,
            end,
            0.0,
        )
        .unwrap();
        let mut env = vclight_core::netenv::NetEnv::new(run, &s, &layouts, cfg, end).unwrap();
        assert_eq!(env.agents().len(), 16);
        let mut decisions = 0usize;
        let mut due = env.due();
        while !env.done() {
            for &k in &due {
                let st = env.state(k);
                assert_eq!(st.lanes, env.layout(k).rows.len());
                assert!(st.data.iter().all(|x| x.is_finite()));
            }
            let acts: Vec<(usize, usize)> = due.iter().map(|&k| (k, 0)).collect();
            decisions += acts.len();
            let out = env.step(&acts).unwrap();
            assert!(out.iter().all(|o| o.reward.is_finite()));
            due = out.iter().filter(|o| !o.done).map(|o| o.agent).collect();
        }
        let (m, _, _) = env.into_backend().finish(&s).unwrap();
        eprintln!("grid4, always action 0, max red {max_red:?}: {decisions} decisions, arrived {}, delay {:.1} s", m.arrived, m.mean_delay_s);
        arrived.push(m.arrived);
    }
    assert!(arrived[1] > arrived[0] * 1.2, "{arrived:?}");
}
