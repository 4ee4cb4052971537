//! Training at a SUMO scenario's traffic light: a run resumed from its checkpoint ends
//! with exactly the weights of the same run uninterrupted (PPO and DQN, two parallel
//! SUMOs per round, and on the native simulator), and the checkpoint records the
//! junction's layout.

use vclight_rl::checkpoint::Algo;
use vclight_train::scenario::{train_scenario, ScenarioTraining};
use vclight_train::{Observer, Quiet, Saving, TrainConfig};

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

fn cfg(algo: Algo, episodes: usize) -> TrainConfig {
    let mut c = TrainConfig::for_preset(vclight_train::Preset::Vclight);
    c.algo = algo;
    c.episodes = episodes;
    c.envs = 2;
    c.checkpoint_every = 2;
    c.backend = "sumo".into();
    c.dqn.batch = 8;
    c.dqn.replay = 256;
    c.dqn.train_steps_per_episode = 4;
    c.scenario = Some(ScenarioTraining {
        path: std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../scenarios/tjunction/tjunction.sumocfg"),
        tls: Vec::new(),
        begin: Some(60.0),
        end: Some(300.0),
        scale: [0.8, 1.5],
        also: Vec::new(),
        ranges: Default::default(),
        sim: Default::default(),
    });
    c
}

/// Fails the checkpoint at `self.0` episodes: a run killed just before it.
struct StopAt(usize);

impl Observer for StopAt {
    fn saving(&mut self, s: &Saving<'_>) -> vclight_train::Result<()> {
        if s.episode >= self.0 {
            return Err(vclight_train::Error::Other("killed".into()));
        }
        Ok(())
    }
}

/// The scenario at `path` over `[0, end)` s at its own demand, loaded for training.
fn prepared(path: std::path::PathBuf, end: f64) -> vclight_train::scenario::Prepared {
    let st = ScenarioTraining {
        path,
        tls: Vec::new(),
        begin: Some(0.0),
        end: Some(end),
        scale: [1.0, 1.0],
        also: Vec::new(),
        ranges: Default::default(),
        sim: Default::default(),
    };
    vclight_train::scenario::prepare(&st, 500.0, true)
        .unwrap()
        .remove(0)
}

/// A whole native run of `prep` over `[0, end)` s with `controls` under `guard`
/// (engine seed 3): every finished trip.
fn native_trips(
    prep: &vclight_train::scenario::Prepared,
    controls: Vec<vclight_core::netcontrol::Control>,
    guard: vclight_core::guard::GuardConfig,
    end: f64,
) -> Vec<vclight_core::netmetrics::TripRecord> {
    let guard = vclight_core::guard::PhaseGuard::new(guard).unwrap();
    let mut sim = vclight_sim::NativeRun::start(
        &prep.scenario,
        &prep.layouts,
        (0.0, end, 0.0),
        3,
        vclight_sim::SimConfig::default(),
    )
    .unwrap();
    vclight_core::netcontrol::run(
        &mut sim,
        &prep.scenario,
        &prep.layouts,
        controls,
        &guard,
        end,
        |_| {},
    )
    .unwrap();
    sim.records()
}

fn weights(dir: &std::path::Path) -> Vec<u8> {
    std::fs::read(dir.join("checkpoint/weights.safetensors")).unwrap()
}

#[test]
fn resumed_scenario_training_equals_uninterrupted() {
    if !sumo_present() {
        return;
    }
    for algo in [Algo::Ppo, Algo::Dqn] {
        let tmp = tempfile::tempdir().unwrap();
        let (whole, parts) = (tmp.path().join("whole"), tmp.path().join("parts"));
        let curve = train_scenario(&cfg(algo, 4), &whole, false, &mut Quiet).unwrap();
        assert_eq!(curve.len(), 4);
        // Episode demand: the scale drawn per episode, 1 200 veh/h × [0.8, 1.5).
        assert!(
            curve.iter().all(|r| r.flow > 700.0 && r.flow < 1900.0),
            "{curve:?}"
        );
        assert!(curve.windows(2).any(|w| w[0].flow != w[1].flow));
        // The same run killed after its checkpoint at episode 2 (the observer fails the
        // one at 4 before the model is written), then resumed.
        assert!(train_scenario(&cfg(algo, 4), &parts, false, &mut StopAt(4)).is_err());
        let meta = std::fs::read_to_string(parts.join("checkpoint/checkpoint.json")).unwrap();
        assert!(meta.contains("\"episode\": 2"), "{meta}");
        train_scenario(&cfg(algo, 4), &parts, true, &mut Quiet).unwrap();
        assert!(
            weights(&whole) == weights(&parts),
            "{algo}: resumed run differs"
        );
        let meta: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(whole.join("checkpoint/checkpoint.json")).unwrap(),
        )
        .unwrap();
        assert_eq!(meta["layout"]["tls"], "C");
        assert_eq!(meta["layout"]["rows"].as_array().unwrap().len(), 5);
    }
}

/// The same training on the native simulator (no SUMO needed): the grid's 16 lights,
/// the same seed twice gives the same weights, and a run killed after its checkpoint
/// and resumed ends with the weights of the run uninterrupted, PPO and DQN.
#[test]
fn native_scenario_training_repeats_and_resumes_bit_for_bit() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
    for algo in [Algo::Ppo, Algo::Dqn] {
        let mut c = cfg(algo, 4);
        c.backend = "native".into();
        let s = c.scenario.as_mut().unwrap();
        s.path = root.join("grid4/grid4.sumocfg");
        s.begin = Some(0.0);
        s.end = Some(240.0);
        let tmp = tempfile::tempdir().unwrap();
        let (a, b, parts) = (
            tmp.path().join("a"),
            tmp.path().join("b"),
            tmp.path().join("p"),
        );
        let ca = train_scenario(&c, &a, false, &mut Quiet).unwrap();
        let cb = train_scenario(&c, &b, false, &mut Quiet).unwrap();
        assert_eq!(ca, cb, "{algo}");
        assert!(ca.iter().all(|r| r.decisions >= 16 * 3), "{ca:?}");
        assert!(
            weights(&a) == weights(&b),
            "{algo}: same seed, other weights"
        );
        assert!(train_scenario(&c, &parts, false, &mut StopAt(4)).is_err());
        train_scenario(&c, &parts, true, &mut Quiet).unwrap();
        assert!(
            weights(&a) == weights(&parts),
            "{algo}: resumed run differs"
        );
    }
}

/// One policy over the 4×4 grid's 16 lights (one layout): every light decides (at
/// least every 63 s: the maximum green plus a yellow, so ≥ 16 × 3 decisions in the
/// 180 s window), each light's transitions a trajectory, and the same seed gives the
/// same weights twice over.
#[test]
fn one_policy_over_a_grid_of_lights() {
    if !sumo_present() {
        return;
    }
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
    let grid = |c: &mut TrainConfig| {
        let s = c.scenario.as_mut().unwrap();
        s.path = root.join("grid4/grid4.sumocfg");
        s.begin = Some(0.0);
        s.end = Some(180.0);
    };
    let tmp = tempfile::tempdir().unwrap();
    let mut c = cfg(Algo::Ppo, 2);
    grid(&mut c);
    let a = train_scenario(&c, &tmp.path().join("a"), false, &mut Quiet).unwrap();
    let b = train_scenario(&c, &tmp.path().join("b"), false, &mut Quiet).unwrap();
    assert!(a.iter().all(|r| r.decisions >= 16 * 3), "{a:?}");
    assert_eq!(a, b);
    assert!(weights(&tmp.path().join("a")) == weights(&tmp.path().join("b")));
    let meta = std::fs::read_to_string(tmp.path().join("a/checkpoint/checkpoint.json")).unwrap();
    assert!(meta.contains("\"lanes\": 8"), "{meta}");
}

/// One PPO over the spider's 11 lights of 9 layouts (4–5 rows, 2–3 actions; NETWORKS
/// §6): the model is padded to 5 rows and 3 actions, the checkpoint records the 9
/// layouts, every light decides, and the model then drives every spider light — a
/// 2-action light choosing between its own 2 (probabilities over them summing to 1) —
/// while a grid light, a layout it never saw, is refused naming the difference. The
/// DQN trains over the same lights with masked targets.
#[test]
fn one_padded_policy_over_mixed_layouts() {
    if !sumo_present() {
        return;
    }
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
    let spider = |c: &mut TrainConfig| {
        let s = c.scenario.as_mut().unwrap();
        s.path = root.join("spider/spider.sumocfg");
        s.begin = Some(0.0);
        s.end = Some(180.0);
    };
    let tmp = tempfile::tempdir().unwrap();
    let mut c = cfg(Algo::Ppo, 2);
    spider(&mut c);
    let curve = train_scenario(&c, &tmp.path().join("a"), false, &mut Quiet).unwrap();
    assert!(curve.iter().all(|r| r.decisions >= 11 * 3), "{curve:?}");
    let dir = tmp.path().join("a");
    let meta: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.join("checkpoint/checkpoint.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(meta["lanes"], 5);
    assert!(meta.get("layout").is_none(), "{meta}");
    assert_eq!(meta["layouts"].as_array().unwrap().len(), 9);
    let prep = vclight_train::scenario::prepare(c.scenario.as_ref().unwrap(), 500.0, true)
        .unwrap()
        .remove(0);
    assert_eq!((prep.shape.lanes, prep.shape.actions), (5, 3));
    let model = vclight_rl::policy::ModelPolicy::load(&dir).unwrap();
    for l in &prep.layouts {
        vclight_rl::link_policy::LinkModelController::new("m", model.clone(), l)
            .unwrap_or_else(|e| panic!("{}: {e}", l.id));
    }
    let two = prep.layouts.iter().find(|l| l.actions.len() == 2).unwrap();
    let pad = vclight_core::padding::Padding::new((two.rows.len(), 2), (5, 3)).unwrap();
    let cells = c.env.partition.n_cells();
    let (a, p) = model
        .act_padded(
            vclight_core::state::StateTensor::zeros(two.rows.len(), cells),
            (vec![1.0, 0.0, 0.5, 0.0, 0.3], &[]),
            &pad,
            &mut Vec::new(),
        )
        .unwrap();
    assert!(a < 2 && p.len() == 2, "{a} {p:?}");
    assert!((p.iter().sum::<f32>() - 1.0).abs() < 1e-5, "{p:?}");
    let mut g = cfg(Algo::Ppo, 1);
    g.scenario.as_mut().unwrap().path = root.join("grid4/grid4.sumocfg");
    let grid = vclight_train::scenario::prepare(g.scenario.as_ref().unwrap(), 500.0, true)
        .unwrap()
        .remove(0);
    let e = vclight_rl::link_policy::LinkModelController::new("m", model, &grid.layouts[0])
        .err()
        .expect("a grid light is not a spider layout")
        .to_string();
    assert!(e.contains("none of the model's 9 layouts"), "{e}");
    // The DQN over the same lights: its replay records each transition's next-state
    // actions (2 or 3; the targets' maximum runs over them), and the model runs at
    // every spider light.
    let mut d = cfg(Algo::Dqn, 2);
    d.dqn.replay = 4096;
    spider(&mut d);
    let dd = tmp.path().join("d");
    train_scenario(&d, &dd, false, &mut Quiet).unwrap();
    let (agent, meta) = vclight_rl::checkpoint::load(&dd.join("checkpoint")).unwrap();
    assert_eq!(meta.layouts.len(), 9);
    let vclight_rl::checkpoint::Agent::Dqn(q) = agent else {
        panic!("a DQN")
    };
    let seen = &q.replay.next_valid[..q.replay.len];
    assert!(seen.contains(&2) && seen.contains(&3), "{seen:?}");
    assert!(seen.iter().all(|&v| v == 2 || v == 3), "{seen:?}");
    let model = vclight_rl::policy::ModelPolicy::load(&dd).unwrap();
    for l in &prep.layouts {
        vclight_rl::link_policy::LinkModelController::new("q", model.clone(), l)
            .unwrap_or_else(|e| panic!("{}: {e}", l.id));
    }
}

/// One PPO over two scenarios at once (`--scenario A,B`): episodes take them in turn
/// (episode 0 the T junction's one light, episode 1 the spider's 11), the model is
/// shaped over both (5 rows, 3 actions) and records the T junction's layout beside the
/// spider's 9, and it runs at the lights of both.
#[test]
fn one_model_over_several_scenarios() {
    if !sumo_present() {
        return;
    }
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
    let mut c = cfg(Algo::Ppo, 2);
    {
        let s = c.scenario.as_mut().unwrap();
        s.also = vec![root.join("spider/spider.sumocfg")];
        s.begin = Some(0.0);
        s.end = Some(180.0);
        s.scale = [1.0, 1.0];
    }
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("m");
    let curve = train_scenario(&c, &dir, false, &mut Quiet).unwrap();
    // The T junction's 1 light decides at most every 5 s plus a switch: ≤ 36 + 1 in
    // 180 s; the spider's 11 lights at least 11 × 3.
    assert!(curve[0].decisions <= 37, "{curve:?}");
    assert!(curve[1].decisions >= 11 * 3, "{curve:?}");
    // 1 200 veh/h (T junction) and 1 200 veh/h (spider) scheduled per hour.
    assert!(curve.iter().all(|r| r.flow > 0.0), "{curve:?}");
    let meta: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.join("checkpoint/checkpoint.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(meta["lanes"], 5);
    assert_eq!(meta["layouts"].as_array().unwrap().len(), 10);
    let model = vclight_rl::policy::ModelPolicy::load(&dir).unwrap();
    let preps =
        vclight_train::scenario::prepare(c.scenario.as_ref().unwrap(), 500.0, true).unwrap();
    assert_eq!(preps.len(), 2);
    for p in &preps {
        for &i in &p.agents {
            let l = &p.layouts[i];
            vclight_rl::link_policy::LinkModelController::new("m", model.clone(), l)
                .unwrap_or_else(|e| panic!("{}: {e}", l.id));
        }
    }
}

/// A model runs at a junction whose layout maps onto its own (NETWORKS §6), and the run
/// is the same run there: every trip identical, on the native simulator with the same
/// seed —
/// - actions by the movements they serve: the T junction with its program's two green
///   phases listed the other way round (so its actions are swapped, refused by the
///   exact check);
/// - rows by approach rank and movement set: the T junction turned by 90°
///   ([`vclight_net::netxml::turned_quarter`]),
///   whose rows start at the west approach instead of the east one (the model's rows
///   0–4 read its rows 2, 3, 4, 0, 1).
#[test]
fn a_model_runs_where_its_actions_map() {
    use vclight_core::netcontrol::Control;
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/tjunction");
    let tmp = tempfile::tempdir().unwrap();
    let mut c = cfg(Algo::Ppo, 2);
    c.backend = "native".into();
    let dir = tmp.path().join("m");
    train_scenario(&c, &dir, false, &mut Quiet).unwrap();
    let model = vclight_rl::policy::ModelPolicy::load(&dir).unwrap();
    // The swapped scenario: the same files, the program's green phases reordered.
    let swapped = tjunction_copy(tmp.path(), "swapped", swapped_phases);
    let turn = tjunction_copy(tmp.path(), "turned", |n| {
        vclight_net::netxml::turned_quarter(n).unwrap()
    });
    let trips = |path: std::path::PathBuf| {
        let prep = prepared(path, 600.0);
        let ctl =
            vclight_rl::link_policy::LinkModelController::new("m", model.clone(), &prep.layouts[0])
                .unwrap();
        let controls = vec![Control::Guarded(Box::new(ctl))];
        let records = native_trips(&prep, controls, c.env.guard, 600.0);
        (prep.layouts[0].actions.clone(), records)
    };
    let (own_actions, own) = trips(root.join("tjunction.sumocfg"));
    let (swapped_actions, theirs) = trips(swapped.join("tjunction.sumocfg"));
    assert_eq!(
        own_actions,
        [swapped_actions[1].clone(), swapped_actions[0].clone()]
    );
    assert!(own.len() > 100, "{}", own.len());
    assert_eq!(own, theirs);
    // Turned: the same rows from another approach, so the row order differs.
    let (a, b) = (
        prepared(root.join("tjunction.sumocfg"), 600.0),
        prepared(turn.join("tjunction.sumocfg"), 600.0),
    );
    let (here, there) = (a.layouts[0].signature(), b.layouts[0].signature());
    assert_eq!(here.approaches, [0, 0, 1, 2, 2]);
    assert_ne!(here.rows, there.rows);
    assert!(here.check(&there).is_err());
    assert_eq!(here.mapping(&there).unwrap().rows, [2, 3, 4, 0, 1]);
    let (turned_actions, turned_trips) = trips(turn.join("tjunction.sumocfg"));
    assert_eq!(turned_actions, own_actions);
    assert_eq!(own, turned_trips);
    // And what the model reads there is what it reads at home, decision by decision
    // (both runs driven by the same action sequence): the rows in its own order.
    let ctl = |p: &vclight_train::scenario::Prepared| {
        vclight_rl::link_policy::LinkModelController::new("m", model.clone(), &p.layouts[0])
            .unwrap()
    };
    let (ca, cb) = (ctl(&a), ctl(&b));
    let (mut ea, mut eb) = (native_env(&a, &c, 600.0), native_env(&b, &c, 600.0));
    let mut decisions = 0usize;
    while !ea.done() {
        assert_eq!(ea.due(), eb.due());
        let mut acts = Vec::new();
        for k in ea.due() {
            let (xa, xb) = (ca.input(&ea.view(k)), cb.input(&eb.view(k)));
            assert_eq!(xa, xb, "decision {decisions}");
            acts.push((k, (decisions / 3) % 2));
            decisions += 1;
        }
        ea.step(&acts).unwrap();
        eb.step(&acts).unwrap();
    }
    assert!(decisions > 30, "{decisions} decisions");
}

/// A copy of the T junction under `dir`/`name`, its network edited by `edit`.
fn tjunction_copy(
    dir: &std::path::Path,
    name: &str,
    edit: impl Fn(&str) -> String,
) -> std::path::PathBuf {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios/tjunction");
    let out = dir.join(name);
    std::fs::create_dir_all(&out).unwrap();
    for f in ["tjunction.sumocfg", "tjunction.trips.xml"] {
        std::fs::copy(root.join(f), out.join(f)).unwrap();
    }
    let net = std::fs::read_to_string(root.join("tjunction.net.xml")).unwrap();
    std::fs::write(out.join("tjunction.net.xml"), edit(&net)).unwrap();
    out
}

/// The T junction's network with its program's two green phases (and their yellows)
/// in the other order: the same actions, listed the other way round.
fn swapped_phases(net: &str) -> String {
    let (a, b) = (
        "        <phase duration=\"42\" state=\"GGgrrGGG\"/>\n        <phase duration=\"3\"  state=\"yyyrrGyy\"/>\n",
        "        <phase duration=\"42\" state=\"rrrGGGrr\"/>\n        <phase duration=\"3\"  state=\"rrryyGrr\"/>\n",
    );
    let other = net.replacen(&format!("{a}{b}"), &format!("{b}{a}"), 1);
    assert_ne!(other, net, "the T junction's program as this test knows it");
    other
}

/// Fine-tuning where a model's rows and actions map in another order (issue 19,
/// NETWORKS §6): the T junction's model fine-tuned (`--init`) at the T junction turned
/// by 90°, and at the T junction with its phases listed the other way round, reads the
/// junction in its own rows and action slots, so it learns exactly what it learns
/// fine-tuned at home — the same weights, bit for bit (the native runs are the same
/// trips, and the inputs are equal decision by decision,
/// `a_model_runs_where_its_actions_map`) — and records the model's rows; resumed there, it goes on in that order. A junction it
/// does not map onto is refused naming the difference.
#[test]
fn a_model_fine_tunes_where_its_rows_map() {
    let tmp = tempfile::tempdir().unwrap();
    let mut c = cfg(Algo::Ppo, 2);
    c.backend = "native".into();
    let m = tmp.path().join("m");
    train_scenario(&c, &m, false, &mut Quiet).unwrap();
    let turn = tjunction_copy(tmp.path(), "turned", |n| {
        vclight_net::netxml::turned_quarter(n).unwrap()
    });
    let swapped = tjunction_copy(tmp.path(), "swapped", swapped_phases);
    let mut f = c.clone();
    f.init = Some(m.clone());
    f.episodes = 4;
    let home = tmp.path().join("home");
    train_scenario(&f, &home, false, &mut Quiet).unwrap();
    f.scenario.as_mut().unwrap().path = turn.join("tjunction.sumocfg");
    let there = tmp.path().join("there");
    train_scenario(&f, &there, false, &mut Quiet).unwrap();
    assert!(weights(&home) != weights(&m), "fine-tuning changed nothing");
    assert!(weights(&home) == weights(&there), "turned: other weights");
    // Its phases listed the other way round: the actions in the model's slots.
    f.scenario.as_mut().unwrap().path = swapped.join("tjunction.sumocfg");
    let other = tmp.path().join("other");
    train_scenario(&f, &other, false, &mut Quiet).unwrap();
    assert!(weights(&home) == weights(&other), "swapped: other weights");
    let layout = |d: &std::path::Path| {
        vclight_rl::checkpoint::load_meta(&d.join("checkpoint"))
            .unwrap()
            .layout
            .unwrap()
    };
    let (mine, theirs) = (layout(&m), layout(&there));
    assert_eq!((&theirs.rows, &theirs.served), (&mine.rows, &mine.served));
    // Stopped after its first round and resumed at the turned junction: the same end.
    let again = tmp.path().join("again");
    assert!(train_scenario(&f, &again, false, &mut StopAt(4)).is_err());
    train_scenario(&f, &again, true, &mut Quiet).unwrap();
    assert!(weights(&again) == weights(&there), "resumed: other weights");
    // The grid's lights have 8 rows: nothing maps.
    f.scenario.as_mut().unwrap().path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenarios/grid4/grid4.sumocfg");
    let e = train_scenario(&f, &tmp.path().join("grid"), false, &mut Quiet)
        .unwrap_err()
        .to_string();
    assert!(e.contains("--init") && e.contains("rows"), "{e}");
}

/// A padded shared model fine-tuned at some of its junctions only (issue 19): one PPO
/// over the T junction (5 rows, 2 actions) and the spider (5 rows, 3 actions at most),
/// fine-tuned at the T junction alone, keeps its shape (the junction padded to 3
/// actions, which its own check would refuse otherwise) and every layout it records,
/// so it still runs at each of the spider's lights; at the T junction turned it learns
/// the same weights, bit for bit.
#[test]
fn a_padded_model_fine_tunes_at_some_of_its_junctions() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
    let tmp = tempfile::tempdir().unwrap();
    let mut c = cfg(Algo::Ppo, 2);
    c.backend = "native".into();
    {
        let s = c.scenario.as_mut().unwrap();
        s.also = vec![root.join("spider/spider.sumocfg")];
        s.begin = Some(0.0);
        s.end = Some(180.0);
    }
    let m = tmp.path().join("m");
    train_scenario(&c, &m, false, &mut Quiet).unwrap();
    let mut f = c.clone();
    f.scenario.as_mut().unwrap().also.clear();
    f.init = Some(m.clone());
    let home = tmp.path().join("home");
    train_scenario(&f, &home, false, &mut Quiet).unwrap();
    assert!(weights(&home) != weights(&m), "fine-tuning changed nothing");
    let meta =
        |d: &std::path::Path| vclight_rl::checkpoint::load_meta(&d.join("checkpoint")).unwrap();
    let (before, after) = (meta(&m), meta(&home));
    assert_eq!((after.lanes, after.actions()), (5, 3));
    assert_eq!(after.layouts.len(), before.layouts.len());
    let names: Vec<&str> = after.layouts.iter().map(|l| l.tls.as_str()).collect();
    assert_eq!(after.layouts.len(), 10, "{names:?}");
    let model = vclight_rl::policy::ModelPolicy::load(&home).unwrap();
    let spider = prepared(root.join("spider/spider.sumocfg"), 180.0);
    for &i in &spider.agents {
        let l = &spider.layouts[i];
        // Each light read as it was trained, though B2 and B4 are B1 turned.
        let map = before.map_layout(&l.signature()).unwrap();
        assert!(map.rows_in_order(), "{}: {map:?}", l.id);
        vclight_rl::link_policy::LinkModelController::new("m", model.clone(), l)
            .unwrap_or_else(|e| panic!("{}: {e}", l.id));
    }
    let turn = tjunction_copy(tmp.path(), "turned", |n| {
        vclight_net::netxml::turned_quarter(n).unwrap()
    });
    f.scenario.as_mut().unwrap().path = turn.join("tjunction.sumocfg");
    let there = tmp.path().join("there");
    train_scenario(&f, &there, false, &mut Quiet).unwrap();
    assert!(weights(&home) == weights(&there), "turned: other weights");
}

/// The training environment over `prep`'s native run of `[0, end)` s (engine seed 3).
fn native_env(
    prep: &vclight_train::scenario::Prepared,
    c: &TrainConfig,
    end: f64,
) -> vclight_core::netenv::NetEnv<vclight_sim::NativeRun> {
    let run = vclight_sim::NativeRun::start(
        &prep.scenario,
        &prep.layouts,
        (0.0, end, 0.0),
        3,
        vclight_sim::SimConfig::default(),
    )
    .unwrap();
    vclight_core::netenv::NetEnv::new(
        run,
        &prep.scenario,
        &prep.layouts,
        vclight_train::scenario::net_env_config(&c.env),
        end,
    )
    .unwrap()
}

/// The phase-scoring design (issue 19): one PPO over the spider's 9 layouts trains the
/// same weights twice from one seed, records its design, and then drives junctions it
/// never saw at their own shape — every light of the 4×4 grid (8 rows, more than the
/// 5 it was trained with) and the T junction — in whole native runs where every
/// vehicle arrives or is still on its way. A DQN or the testbed with this design is
/// refused, naming it.
#[test]
fn a_phase_scoring_model_runs_at_any_junction() {
    use vclight_core::netcontrol::Control;
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios");
    let mut c = cfg(Algo::Ppo, 2);
    c.backend = "native".into();
    c.ppo.design = vclight_rl::ppo::Design::PhaseScoring;
    {
        let s = c.scenario.as_mut().unwrap();
        s.path = root.join("spider/spider.sumocfg");
        s.begin = Some(0.0);
        s.end = Some(180.0);
    }
    let tmp = tempfile::tempdir().unwrap();
    let (a, b) = (tmp.path().join("a"), tmp.path().join("b"));
    let curve = train_scenario(&c, &a, false, &mut Quiet).unwrap();
    assert!(curve.iter().all(|r| r.decisions >= 11 * 3), "{curve:?}");
    train_scenario(&c, &b, false, &mut Quiet).unwrap();
    assert!(weights(&a) == weights(&b), "same seed, other weights");
    let meta: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(a.join("checkpoint/checkpoint.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(meta["ppo"]["design"], "phase-scoring");
    assert_eq!(meta["lanes"], 5);
    let model = vclight_rl::policy::ModelPolicy::load(&a).unwrap();
    for (scenario, lights) in [
        ("grid4/grid4.sumocfg", 16),
        ("tjunction/tjunction.sumocfg", 1),
    ] {
        let prep = prepared(root.join(scenario), 300.0);
        assert_eq!(prep.agents.len(), lights, "{scenario}");
        let controls: Vec<Control> = prep
            .layouts
            .iter()
            .map(|l| {
                let m = vclight_rl::link_policy::LinkModelController::new("ps", model.clone(), l)
                    .unwrap_or_else(|e| panic!("{scenario} {}: {e}", l.id));
                Control::Guarded(Box::new(m))
            })
            .collect();
        let arrived = native_trips(&prep, controls, c.env.guard, 300.0).len();
        assert!(arrived > 20, "{scenario}: {arrived} trips");
    }
    let mut refuse = c.clone();
    refuse.algo = Algo::Dqn;
    let e = refuse.validate().unwrap_err().to_string();
    assert!(e.contains("phase-scoring"), "{e}");
    let mut testbed = TrainConfig::for_preset(vclight_train::Preset::Vclight);
    testbed.ppo.design = vclight_rl::ppo::Design::PhaseScoring;
    let e = testbed.validate().unwrap_err().to_string();
    assert!(e.contains("--scenario"), "{e}");
}

/// The exit features (`--exit-obs`): a phase-scoring model trained with them reads,
/// at every decision of a native run of the T junction, exactly what the training
/// environment builds for that moment — the evaluation path
/// (`LinkModelController::input`, what `evaluate --scenario` feeds the model) and
/// training's (`Prepared::input`) in lockstep, state and side inputs alike — and the
/// exits are not all empty. The checkpoint records the setting; the CNN refuses it.
#[test]
fn exit_features_are_the_same_in_training_and_evaluation() {
    let mut c = cfg(Algo::Ppo, 2);
    c.backend = "native".into();
    c.ppo.design = vclight_rl::ppo::Design::PhaseScoring;
    c.exit_obs = true;
    let tmp = tempfile::tempdir().unwrap();
    train_scenario(&c, tmp.path(), false, &mut Quiet).unwrap();
    let meta: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(tmp.path().join("checkpoint/checkpoint.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(meta["exit_obs"], true);
    let model = vclight_rl::policy::ModelPolicy::load(tmp.path()).unwrap();
    let path = c.scenario.as_ref().unwrap().path.clone();
    let mut preps = vec![prepared(path, 600.0)];
    vclight_train::scenario::with_exits(&mut preps);
    vclight_train::scenario::with_incidence(&mut preps);
    let prep = preps.remove(0);
    let layout = &prep.layouts[prep.agents[0]];
    let ctrl = vclight_rl::link_policy::LinkModelController::new("x", model, layout).unwrap();
    let mut env = native_env(&prep, &c, 600.0);
    let n = layout.actions.len();
    let (mut decisions, mut exits_seen) = (0usize, false);
    while !env.done() {
        let mut acts = Vec::new();
        for k in env.due() {
            let (state, side) = prep.input(&mut env, k);
            let (s, phase, after) = ctrl.input(&env.view(k));
            assert_eq!(state, s, "state at decision {decisions}");
            assert_eq!(
                side,
                [phase, after].concat(),
                "side at decision {decisions}"
            );
            exits_seen |= side[2 * n + 1..3 * n + 1].iter().any(|&x| x > 0.0);
            acts.push((k, decisions % n));
            decisions += 1;
        }
        env.step(&acts).unwrap();
    }
    assert!(decisions > 30 && exits_seen, "{decisions} decisions");
    let mut cnn = c.clone();
    cnn.ppo.design = vclight_rl::ppo::Design::Cnn;
    let e = cnn.validate().unwrap_err().to_string();
    assert!(e.contains("--exit-obs"), "{e}");
    // Fine-tuning it without them is refused, naming the difference.
    let mut plain = c.clone();
    plain.exit_obs = false;
    plain.init = Some(tmp.path().to_path_buf());
    let other = tempfile::tempdir().unwrap();
    let e = train_scenario(&plain, other.path(), false, &mut Quiet)
        .unwrap_err()
        .to_string();
    assert!(e.contains("exit features"), "{e}");
}

/// The stop-line and network reward terms at a scenario's lights: the training
/// configuration takes them, and over a native T-junction run (300 s, always action 0)
/// the environment's counts agree with the run's own trip records. Every route
/// crosses the junction once, so the throughput rewards sum to at least the arrived
/// trips and at most the scheduled ones; the last network reward is minus the trips scheduled
/// in the window that did not arrive (100 trips depart every 3 s from 0), / 100.
#[test]
fn throughput_and_network_rewards_at_a_scenario() {
    let mut c = cfg(Algo::Ppo, 2);
    c.backend = "native".into();
    c.env.reward_spec = vclight_core::rewards::RewardSpec::parse("paper+0.1*network").unwrap();
    c.validate().unwrap();
    let path = c.scenario.as_ref().unwrap().path.clone();
    let prep = prepared(path, 300.0);
    for name in ["throughput", "network"] {
        let run = vclight_sim::NativeRun::start(
            &prep.scenario,
            &prep.layouts,
            (0.0, 300.0, 0.0),
            3,
            vclight_sim::SimConfig::default(),
        )
        .unwrap();
        let mut env_cfg = vclight_train::scenario::net_env_config(&c.env);
        env_cfg.reward = vclight_core::rewards::RewardSpec::parse(name).unwrap();
        let mut env =
            vclight_core::netenv::NetEnv::new(run, &prep.scenario, &prep.layouts, env_cfg, 300.0)
                .unwrap();
        let (mut sum, mut last) = (0.0, 0.0);
        while !env.done() {
            let due: Vec<_> = env.due().into_iter().map(|k| (k, 0)).collect();
            for st in env.step(&due).unwrap() {
                sum += st.reward;
                last = st.reward;
            }
        }
        let (m, _, _) = env.into_backend().finish();
        assert_eq!(m.scheduled, 100.0);
        assert!(m.arrived > 10.0, "{}", m.arrived);
        if name == "throughput" {
            assert!(sum >= m.arrived && sum <= m.scheduled, "{sum} {m:?}");
        } else {
            assert!(
                (last + (100.0 - m.arrived) / 100.0).abs() < 1e-12,
                "{last} {m:?}"
            );
        }
    }
}
