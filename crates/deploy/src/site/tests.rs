//! Sites: files read and refused, lane-id frames read and refused, the state against
//! the environment's, decisions as the layout's states through the guard (yellow,
//! fallback, maximum red), models of another layout refused.

use super::*;
use crate::{DeployConfig, Frame};
use rand::SeedableRng;
use vclight_core::guard::{GuardConfig, IntervalKind};
use vclight_core::layout::{JunctionLayout, LayoutConfig, LayoutSignature};
use vclight_core::netbackend::{NetStep, NetworkBackend, TlsView};
use vclight_core::netenv::{NetEnv, NetEnvConfig};
use vclight_core::partition::PartitionSpec;
use vclight_core::state::Normaliser;
use vclight_rl::checkpoint::{self, Agent, RngState, FORMAT};
use vclight_rl::ppo::{Design, PpoAgent, PpoConfig};

fn scenario(rel: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenarios")
        .join(rel)
        .display()
        .to_string()
}

/// Traffic light `tls` of a checked-in scenario as `vclight scenario site` writes it
/// (upstream detection, 500 m).
fn site_of(rel: &str, tls: &str) -> Site {
    netinfo_site(&scenario(rel), tls)
}

fn netinfo_site(path: &str, tls: &str) -> Site {
    vclight_core::netinfo::site(path, tls, &LayoutConfig::default(), None).unwrap()
}

fn spec(site: Site) -> SiteSpec {
    SiteSpec::new(site, None, "test.site.json").unwrap()
}

/// A PPO model (10 cells, default partition, green 15 s) trained, as far as its
/// checkpoint says, at layout `sig` (`None`: the testbed's node 9), saved in `dir`.
fn model(dir: &Path, sig: Option<LayoutSignature>, seed: u64) {
    model_with(dir, sig, seed, false)
}

/// [`model`], taking the phase features when `phase_obs`.
fn model_with(dir: &Path, sig: Option<LayoutSignature>, seed: u64, phase_obs: bool) {
    model_over(dir, (sig, Vec::new()), seed, phase_obs)
}

/// [`model_with`] at one layout, or shared over several (`layouts`: padded to the most
/// rows and actions).
fn model_over(
    dir: &Path,
    layouts: (Option<LayoutSignature>, Vec<LayoutSignature>),
    seed: u64,
    phase_obs: bool,
) {
    model_designed(dir, layouts, seed, phase_obs, Design::Cnn)
}

/// [`model_over`] with the networks of `design`.
fn model_designed(
    dir: &Path,
    (sig, layouts): (Option<LayoutSignature>, Vec<LayoutSignature>),
    seed: u64,
    phase_obs: bool,
    design: Design,
) {
    let (rows, actions) = match (&sig, layouts.is_empty()) {
        (Some(s), _) => (s.rows.len(), s.actions.len()),
        (None, false) => (
            layouts.iter().map(|l| l.rows.len()).max().unwrap(),
            layouts.iter().map(|l| l.actions.len()).max().unwrap(),
        ),
        (None, true) => (12, 8),
    };
    let mut extra = if phase_obs {
        vclight_core::phase_obs::n_phase_features(actions)
    } else {
        0
    };
    if design == Design::PhaseScoring {
        extra += rows * actions;
    }
    let ppo = PpoConfig {
        design,
        ..PpoConfig::default()
    };
    let agent = Agent::Ppo(PpoAgent::with_actions(ppo, rows, 10, extra, actions, seed).unwrap());
    let meta = Meta {
        format: FORMAT,
        algo: agent.algo(),
        partition: PartitionSpec::default(),
        range_m: 500.0,
        range_interval_m: None,
        phase_obs,
        exit_obs: false,
        layout: sig,
        layouts,
        green_s: 15.0,
        lanes: rows,
        cells: 10,
        normaliser: Normaliser {
            maxima: [4.0, 16.0, 1.1],
            frozen: false,
            clip: true,
        },
        episode: 1,
        rngs: vec![RngState::of(&rand_chacha::ChaCha8Rng::seed_from_u64(1))],
        optimizer_steps: 0,
        ppo: Some(ppo),
        dqn: None,
        replay: None,
        config: serde_json::Value::Null,
        summary: serde_json::Value::Null,
    };
    checkpoint::save(&dir.join("checkpoint"), &agent, &meta).unwrap();
}

/// A lane-id frame: `lanes` as (lane id, [(distance to the lane's end, speed)]).
fn frame(id: &str, t: f64, lanes: &[(&str, &[(f64, f64)])]) -> Frame {
    let lanes: Vec<serde_json::Value> = lanes
        .iter()
        .map(|(lane, vs)| {
            let vehicles: Vec<serde_json::Value> = vs
                .iter()
                .map(
                    |&(d, v)| serde_json::json!({"distance_m": d, "speed_mps": v, "length_m": 5.0}),
                )
                .collect();
            serde_json::json!({"lane": lane, "vehicles": vehicles})
        })
        .collect();
    serde_json::from_value(serde_json::json!({"intersection": id, "time_s": t, "lanes": lanes}))
        .unwrap()
}

/// The T junction's five row lanes, empty.
const T_ROWS: [&str; 5] = ["EC_1", "EC_0", "SC_0", "WC_1", "WC_0"];

fn t_frame(t: f64) -> Frame {
    let lanes: Vec<(&str, &[(f64, f64)])> = T_ROWS
        .iter()
        .map(|l| (*l, &[(12.0, 3.0), (40.0, 8.0)][..]))
        .collect();
    frame("C", t, &lanes)
}

/// A decider with a model of the T junction's layout serving its site.
fn t_decider(dir: &Path, cfg: DeployConfig) -> Decider {
    let site = site_of("tjunction/tjunction.sumocfg", "C");
    model(dir, Some(site.layout.signature()), 3);
    Decider::load_sites(dir, cfg, vec![spec(site)]).unwrap()
}

fn field_of(e: DeployError) -> (String, String) {
    match e {
        DeployError::BadFrame { field, message } => (field, message),
        other => panic!("expected a bad frame, got {other}"),
    }
}

/// A model shared over two layouts — the T junction's C (5 rows, 2 actions) and the
/// spider's centre A1 (5 rows, 3 actions), padded to 3 actions — serves a site of
/// each: each answer is one of the site's own actions with a probability per action
/// summing to 1, with the phase features padded too; a site of a third layout (a grid
/// light) is refused naming the model's layouts.
#[test]
fn a_padded_model_serves_sites_of_each_of_its_layouts() {
    let tmp = tempfile::tempdir().unwrap();
    let t = site_of("tjunction/tjunction.sumocfg", "C");
    let a1 = site_of("spider/spider.sumocfg", "A1");
    let sigs = vec![t.layout.signature(), a1.layout.signature()];
    model_over(tmp.path(), (None, sigs), 4, true);
    let a1_rows: Vec<String> = a1.layout.rows.iter().map(|r| r.lane.clone()).collect();
    let mut d =
        Decider::load_sites(tmp.path(), DeployConfig::default(), vec![spec(t), spec(a1)]).unwrap();
    for (at, out) in [
        (2, d.decide(&t_frame(0.0)).unwrap()),
        (
            3,
            d.decide(&frame(
                "A1",
                0.0,
                &a1_rows
                    .iter()
                    .map(|l| (l.as_str(), &[(20.0, 2.0)][..]))
                    .collect::<Vec<_>>(),
            ))
            .unwrap(),
        ),
    ] {
        assert_eq!(out.mode, "model");
        assert_eq!(out.probabilities.len(), at);
        assert!((out.probabilities.iter().sum::<f32>() - 1.0).abs() < 1e-5);
        assert!(usize::from(out.phase) < at);
    }
    let grid = site_of("grid4/grid4.sumocfg", "A0");
    let e = Decider::load_sites(tmp.path(), DeployConfig::default(), vec![spec(grid)])
        .err()
        .expect("a grid light is neither layout")
        .to_string();
    assert!(e.contains("none of the model's 2 layouts"), "{e}");
}

/// A site file as `vclight scenario site` writes it loads back to the same layout (its
/// network indices aside), by file or as `INTERSECTION=FILE`; a file that is not a
/// site, is missing, or is a light no model decides at is an error naming the file and
/// the problem.
#[test]
fn site_files_load_and_bad_ones_are_named() {
    let tmp = tempfile::tempdir().unwrap();
    let site = site_of("tjunction/tjunction.sumocfg", "C");
    let p = tmp.path().join("c.site.json");
    std::fs::write(&p, serde_json::to_string_pretty(&site).unwrap() + "\n").unwrap();
    let s = SiteSpec::load(&p, None).unwrap();
    assert_eq!(s.intersection(), "C");
    assert_eq!(s.site().layout.signature(), site.layout.signature());
    assert_eq!(s.site().layout.detection.len(), 5);
    assert_eq!(
        serde_json::to_value(s.site()).unwrap(),
        serde_json::to_value(&site).unwrap()
    );
    let arg = format!("main-and-5th={}", p.display());
    assert_eq!(
        SiteSpec::from_arg(&arg).unwrap().intersection(),
        "main-and-5th"
    );
    assert_eq!(
        SiteSpec::from_arg(&p.display().to_string())
            .unwrap()
            .intersection(),
        "C"
    );
    let e = SiteSpec::from_arg(&format!("={}", p.display()))
        .unwrap_err()
        .to_string();
    assert!(e.contains("intersection id before '=' is empty"), "{e}");

    let bad = tmp.path().join("bad.json");
    std::fs::write(&bad, "{\"scenario\": \"x\", \"range_m\": 500}").unwrap();
    let e = SiteSpec::load(&bad, None).unwrap_err().to_string();
    assert!(
        e.contains("bad.json") && e.contains("not a site file") && e.contains("missing field"),
        "{e}"
    );
    std::fs::write(&bad, "{\"scenario\": ").unwrap();
    let e = SiteSpec::load(&bad, None).unwrap_err().to_string();
    assert!(e.contains("bad.json") && e.contains("line 1"), "{e}");
    let e = SiteSpec::load(&tmp.path().join("none.json"), None)
        .unwrap_err()
        .to_string();
    assert!(e.contains("none.json"), "{e}");

    let mut off = site.clone();
    off.layout.controllable = false;
    let e = SiteSpec::new(off, None, "off.json")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("off.json") && e.contains("not controllable"),
        "{e}"
    );
    let mut short = site.clone();
    short.layout.actions[1] = "rrr".into();
    let e = SiteSpec::new(short, None, "s.json")
        .unwrap_err()
        .to_string();
    assert!(e.contains("s.json") && e.contains("actions: "), "{e}");
    let mut lost = site;
    lost.layout.detection[2][0].lane = "XX_0".into();
    let e = SiteSpec::new(lost, None, "l.json").unwrap_err().to_string();
    assert!(e.contains("row 2") && e.contains("\"SC_0\""), "{e}");
}

/// A backend showing every light the same detections, for [`NetEnv::state`].
struct Showing {
    t: f64,
    tls: Vec<TlsView>,
}

impl NetworkBackend for Showing {
    type Error = std::io::Error;
    fn time_s(&self) -> f64 {
        self.t
    }
    fn set_state(&mut self, _: usize, _: &str) {}
    fn step(&mut self) -> Result<NetStep, std::io::Error> {
        self.t += 1.0;
        Ok(NetStep {
            time_s: self.t,
            tls: self.tls.clone(),
            ..Default::default()
        })
    }
}

/// The arterial's A0 (upstream detection; each approach's two row lanes share the
/// lane feeding them, 45.6 m upstream; the east rows reach 9 lanes): a lane-id frame
/// gives exactly the state the environment gives when a backend reports the same
/// vehicles as distances to each row's stop line (written out here by hand: offset +
/// distance along the lane). By hand: the vehicle 10 m into the shared feeder
/// `top0A0_0` is at 55.6 m on rows 0 and 1 (cell 3, [47.47, 81.96) m, of the default
/// 10-cell VCL partition at 500 m), counted on both; the one 5 m into
/// `top2C0.150.00_0` (offset 492.23 m, 7.77 m covered) is at 497.23 m, in the last
/// cell of rows 2 and 3; one 7.9 m into it is past its covered stretch and the range,
/// and one at 480 m on the 37.2 m row lane is past its lane, both unseen.
#[test]
fn the_site_state_is_the_environments() {
    let path = scenario("arterial/arterial.sumocfg");
    let site = netinfo_site(&path, "A0");
    let s = spec(site.clone());
    let part = PartitionSpec::default().build(500.0).unwrap();
    assert_eq!(part.cell_of(55.6), Some(3));
    let (s3, e3) = part.cell_bounds(3);
    assert!(
        (s3 - 47.47).abs() < 0.01 && (e3 - 81.96).abs() < 0.01,
        "{s3} {e3}"
    );
    assert_eq!(part.cell_of(497.23), Some(9));
    let own: Vec<&str> = site.layout.rows.iter().map(|r| r.lane.as_str()).collect();
    let mut lanes: Vec<(&str, &[(f64, f64)])> = own.iter().map(|l| (*l, &[][..])).collect();
    lanes[0].1 = &[(2.0, 0.0), (9.5, 1.5), (480.0, 9.0)];
    lanes[3].1 = &[(30.0, 6.0)];
    lanes.push(("top0A0_0", &[(10.0, 5.0)]));
    lanes.push(("top2C0.150.00_0", &[(5.0, 12.0), (7.9, 12.0)]));
    lanes.push(("B0A0_0", &[(100.0, 11.0)]));
    let f = frame("A0", 0.0, &lanes);
    let got = s.encode(&f, part.clone()).unwrap();

    // The same vehicles as a backend reports them per row (distance to the stop line).
    let det = |d: f64, v: f64| Detection {
        distance_m: d,
        speed_mps: v,
        length_m: 5.0,
    };
    // The offsets as the site file has them (45.6 and 492.23 m by hand; the float sum
    // of the lengths upstream for the far one).
    let off = |row: usize, lane: &str| {
        site.layout.detection[row]
            .iter()
            .find(|d| d.lane == lane)
            .unwrap()
            .offset_m
    };
    let (feeder, far) = (off(0, "top0A0_0"), off(2, "top2C0.150.00_0"));
    assert!((feeder - 45.6).abs() < 1e-9 && (far - 492.23).abs() < 1e-9);
    assert_eq!(off(2, "B0A0_0"), feeder);
    let mut rows: Vec<Vec<Detection>> = vec![Vec::new(); 8];
    rows[0] = vec![det(2.0, 0.0), det(9.5, 1.5), det(feeder + 10.0, 5.0)];
    rows[1] = vec![det(feeder + 10.0, 5.0)];
    for r in [2, 3] {
        rows[r] = vec![det(feeder + 100.0, 11.0), det(far + 5.0, 12.0)];
    }
    rows[3].insert(0, det(30.0, 6.0));
    let s_net = vclight_net::Scenario::load(Path::new(&path)).unwrap();
    let layouts =
        JunctionLayout::all(&s_net.net, &LayoutConfig::default(), &Default::default()).unwrap();
    let k = layouts.iter().position(|l| l.id == "A0").unwrap();
    let mut tls = vec![TlsView::default(); layouts.len()];
    tls[k].rows = rows;
    let cfg = NetEnvConfig {
        partition: PartitionSpec::default(),
        ..Default::default()
    };
    let mut env = NetEnv::new(Showing { t: 0.0, tls }, &s_net, &layouts, cfg, 100.0).unwrap();
    let due: Vec<(usize, usize)> = env.due().into_iter().map(|a| (a, 0)).collect();
    env.step(&due).unwrap();
    let agent = env.agents().iter().position(|id| *id == "A0").unwrap();
    let want = env.state(agent);
    assert_eq!(got, want);
    // By hand (channel 0, counts): rows 0 and 1 see the shared feeder's vehicle in
    // cell 3; rows 2 and 3 the far one in cell 9; row 0 two vehicles near the line.
    let count = |row: usize, cell: usize| got.data[row * 10 + cell];
    assert_eq!((count(0, 3), count(1, 3)), (1.0, 1.0));
    assert_eq!((count(2, 9), count(3, 9)), (1.0, 1.0));
    let row0: f32 = (0..10).map(|c| count(0, c)).sum();
    assert_eq!(row0, 3.0);
    assert_eq!((0..10).map(|c| count(4, c)).sum::<f32>(), 0.0);
}

/// At the T junction: a lane-id frame gets a model decision whose one interval is the
/// chosen action's state string for the model's 15 s green; a frame 5 s later holds
/// the rest of it; after a silence past the watchdog the fallback runs the other
/// action through the guard's 3 s yellow (the layout's transition), then its green.
#[test]
fn a_lane_id_frame_gets_the_layouts_states() {
    let tmp = tempfile::tempdir().unwrap();
    let mut d = t_decider(tmp.path(), DeployConfig::default());
    let actions = ["GGgrrGGG", "rrrGGGrr"];
    let out = d.decide(&t_frame(0.0)).unwrap();
    assert_eq!(out.mode, "model");
    assert_eq!(out.probabilities.len(), 2);
    let a = usize::from(out.phase);
    assert_eq!(out.phase_name, actions[a]);
    assert_eq!(out.signal.len(), 1);
    let iv = &out.signal[0];
    assert_eq!((iv.kind.as_str(), iv.duration_s), ("green", 15.0));
    assert_eq!(iv.state.as_deref(), Some(actions[a]));
    let json = serde_json::to_value(&out).unwrap();
    assert!(json["signal"][0].get("movements").is_none(), "{json}");

    let hold = d.decide(&t_frame(5.0)).unwrap();
    assert_eq!((hold.mode.as_str(), hold.remaining_s), ("hold", Some(10.0)));
    assert_eq!(hold.signal[0].duration_s, 10.0);
    assert_eq!(hold.signal[0].state.as_deref(), Some(actions[a]));

    // Silent from 5 s to 50 s (watchdog 30 s): restart, the next action.
    let fb = d.decide(&t_frame(50.0)).unwrap();
    let b = 1 - a;
    assert_eq!((fb.mode.as_str(), usize::from(fb.phase)), ("fallback", b));
    let yellow = JunctionLayout::transition(actions[a], actions[b], 3.0, 0.0);
    assert_eq!(yellow.len(), 1);
    let got: Vec<(String, f64, Option<String>)> = fb
        .signal
        .iter()
        .map(|iv| (iv.kind.clone(), iv.duration_s, iv.state.clone()))
        .collect();
    assert_eq!(
        got,
        [
            ("yellow".into(), 3.0, Some(yellow[0].1.clone())),
            ("green".into(), 15.0, Some(actions[b].to_string())),
        ]
    );
    // Link 5 is green in both actions: it keeps its G through the yellow.
    assert_eq!(&yellow[0].1[5..6], "G");
    let plan = d.last_link_plan("C").unwrap();
    assert_eq!(plan.intervals[0].kind, IntervalKind::Yellow);
    // The model takes over at the next decision.
    assert_eq!(d.decide(&t_frame(68.0)).unwrap().mode, "model");
}

/// The maximum red at a site, tracked from the plans answered as the environment
/// tracks it: with no maximum green, empty frames (the model asks the same action
/// every time) extend that action at 15 and 30 s; at 45 s the other action's links
/// have been red 45 s ≥ the 40 s maximum, so the guard serves them (yellow, then
/// their green). Without the tracking the action would never change.
#[test]
fn the_maximum_red_holds_at_a_site() {
    let tmp = tempfile::tempdir().unwrap();
    let cfg = DeployConfig {
        guard: GuardConfig {
            max_green_s: None,
            max_red_s: Some(40.0),
            ..GuardConfig::deployment()
        },
        ..Default::default()
    };
    let mut d = t_decider(tmp.path(), cfg);
    let empty = |t: f64| {
        let lanes: Vec<(&str, &[(f64, f64)])> = T_ROWS.iter().map(|l| (*l, &[][..])).collect();
        frame("C", t, &lanes)
    };
    let first = d.decide(&empty(0.0)).unwrap().phase;
    for t in [15.0, 30.0] {
        let out = d.decide(&empty(t)).unwrap();
        assert_eq!((out.phase, out.signal.len()), (first, 1), "at {t} s");
    }
    let out = d.decide(&empty(45.0)).unwrap();
    assert_ne!(out.phase, first);
    assert_eq!(out.signal[0].kind, "yellow");
    assert!(d.last_link_plan("C").unwrap().forced.is_some());
}

/// A model trained at another layout is refused at start-up with the difference
/// named: the T junction's actions in the other order, the arterial's 8 rows, a
/// testbed model; and a site model without its site.
#[test]
fn a_model_of_another_layout_is_refused() {
    let site = site_of("tjunction/tjunction.sumocfg", "C");
    let cfg = DeployConfig::default();
    let tmp = tempfile::tempdir().unwrap();
    let mut swapped = site.layout.signature();
    swapped.actions.reverse();
    // As a checkpoint saved before actions recorded what they serve: no mapping.
    swapped.served.clear();
    model(tmp.path(), Some(swapped), 1);
    let e = Decider::load_sites(tmp.path(), cfg, vec![spec(site.clone())])
        .err()
        .unwrap()
        .to_string();
    assert!(
        e.contains("test.site.json")
            && e.contains("action 0")
            && e.contains("\"rrrGGGrr\"")
            && e.contains("\"GGgrrGGG\""),
        "{e}"
    );

    let tmp = tempfile::tempdir().unwrap();
    model(tmp.path(), Some(site.layout.signature()), 1);
    let arterial = spec(site_of("arterial/arterial.sumocfg", "A0"));
    let e = Decider::load_sites(tmp.path(), cfg, vec![arterial])
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("5 rows") && e.contains("\"A0\" has 8"), "{e}");
    let e = Decider::load(tmp.path(), cfg).err().unwrap().to_string();
    assert!(e.contains("\"C\"") && e.contains("--site"), "{e}");

    let tmp = tempfile::tempdir().unwrap();
    model(tmp.path(), None, 1);
    let e = Decider::load_sites(tmp.path(), cfg, vec![spec(site.clone())])
        .err()
        .unwrap()
        .to_string();
    assert!(
        e.contains("testbed's node 9") && e.contains("5 rows"),
        "{e}"
    );

    // Two sites for one intersection.
    let tmp = tempfile::tempdir().unwrap();
    model(tmp.path(), Some(site.layout.signature()), 1);
    let again = SiteSpec::new(site.clone(), None, "again.json").unwrap();
    let e = Decider::load_sites(tmp.path(), cfg, vec![spec(site), again])
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("again.json") && e.contains("already has"), "{e}");
}

/// Lane entries a site cannot read are errors naming the entry: an unknown lane id,
/// both naming styles, the testbed's style, a lane twice, a lane's own range, a row's
/// lane missing, a range past the site's; a frame for an intersection without a site.
#[test]
fn bad_lane_id_frames_are_clear_errors() {
    let tmp = tempfile::tempdir().unwrap();
    let mut d = t_decider(tmp.path(), DeployConfig::default());
    let with = |edit: &dyn Fn(&mut serde_json::Value)| {
        let mut v = serde_json::to_value(t_frame(0.0)).unwrap();
        edit(&mut v);
        serde_json::from_value::<Frame>(v).unwrap()
    };
    let mut check = |f: Frame, field: &str, words: &[&str]| {
        let (got, message) = field_of(d.decide(&f).unwrap_err());
        assert_eq!(got, field, "{message}");
        for w in words {
            assert!(message.contains(w), "{w:?} not in {message:?}");
        }
    };
    check(
        with(&|v| v["lanes"][2]["lane"] = "SC_9".into()),
        "lanes[2].lane",
        &["\"SC_9\"", "not a detection lane", "SC_0"],
    );
    check(
        with(&|v| v["lanes"][1]["approach"] = "E".into()),
        "lanes[1].lane",
        &["names its lane twice", "approach"],
    );
    let testbed_style = with(&|v| {
        v["lanes"][0] = serde_json::json!({"approach": "E", "movement": "left", "index": 0});
    });
    check(testbed_style, "lanes[0].approach", &["SUMO lane id"]);
    check(
        with(&|v| v["lanes"][4] = v["lanes"][0].clone()),
        "lanes[4].lane",
        &["\"EC_1\" given twice"],
    );
    check(
        with(&|v| v["lanes"][3]["detection_range_m"] = 200.0.into()),
        "lanes[3].detection_range_m",
        &["cannot override"],
    );
    check(
        with(&|v| {
            v["lanes"].as_array_mut().unwrap().remove(2);
        }),
        "lanes",
        &["SC_0", "required"],
    );
    check(
        with(&|v| v["detection_range_m"] = 600.0.into()),
        "detection_range_m",
        &["beyond the 500 m"],
    );
    check(
        with(&|v| v["intersection"] = "D".into()),
        "intersection",
        &["\"D\" has no site", "\"C\""],
    );
    // Nothing was kept of the refused frames: the first good one starts up.
    assert_eq!(d.decide(&t_frame(0.0)).unwrap().mode, "model");

    // A lane-id frame for a testbed model: it has no sites.
    let tmp = tempfile::tempdir().unwrap();
    model(tmp.path(), None, 2);
    let mut d = Decider::load(tmp.path(), DeployConfig::default()).unwrap();
    let mut v = serde_json::to_value(t_frame(0.0)).unwrap();
    v["intersection"] = "n9".into();
    let lanes: Vec<serde_json::Value> = (0..12).map(|_| v["lanes"][0].clone()).collect();
    v["lanes"] = lanes.into();
    let (field, message) = field_of(d.decide(&serde_json::from_value(v).unwrap()).unwrap_err());
    assert_eq!(field, "lanes[0].lane");
    assert!(
        message.contains("site file") && message.contains("\"n9\""),
        "{message}"
    );
}

/// A model taking the phase features (2 · 2 + 1 = 5 at the T junction) gets them at a
/// site, from the guard's link tracking: every decision is the model's, none falls
/// back for a missing or misshapen input.
#[test]
fn a_model_with_phase_features_runs_at_a_site() {
    let tmp = tempfile::tempdir().unwrap();
    let site = site_of("tjunction/tjunction.sumocfg", "C");
    model_with(tmp.path(), Some(site.layout.signature()), 4, true);
    let mut d = Decider::load_sites(tmp.path(), DeployConfig::default(), vec![spec(site)]).unwrap();
    assert_eq!(d.meta().extra(), 5);
    let mut t = 0.0;
    for _ in 0..6 {
        let out = d.decide(&t_frame(t)).unwrap();
        assert_eq!(out.mode, "model", "at {t} s");
        t += d.last_link_plan("C").unwrap().duration_s();
    }
    assert_eq!(d.health(std::time::Instant::now(), 1).model_errors, 0);
}

/// A model serves a site whose actions map onto its own by the movements they serve:
/// one model (one set of weights) trained at the T junction with its two green phases
/// listed the other way round serves both that junction and the T junction itself,
/// and at every decision both answer with the same link states and probabilities
/// (each in its own action order).
#[test]
fn a_model_serves_a_site_whose_actions_map() {
    let tmp = tempfile::tempdir().unwrap();
    let net = std::fs::read_to_string(scenario("tjunction/tjunction.net.xml")).unwrap();
    let (a, b) = (
        "        <phase duration=\"42\" state=\"GGgrrGGG\"/>\n        <phase duration=\"3\"  state=\"yyyrrGyy\"/>\n",
        "        <phase duration=\"42\" state=\"rrrGGGrr\"/>\n        <phase duration=\"3\"  state=\"rrryyGrr\"/>\n",
    );
    let other = net.replacen(&format!("{a}{b}"), &format!("{b}{a}"), 1);
    assert_ne!(other, net);
    let swapped_net = tmp.path().join("t.net.xml");
    std::fs::write(&swapped_net, other).unwrap();
    let own = site_of("tjunction/tjunction.sumocfg", "C");
    let swapped = netinfo_site(&swapped_net.display().to_string(), "C");
    assert_eq!(own.layout.actions, ["GGgrrGGG", "rrrGGGrr"]);
    assert_eq!(swapped.layout.actions, ["rrrGGGrr", "GGgrrGGG"]);
    let dir = tmp.path().join("m");
    model_with(&dir, Some(swapped.layout.signature()), 5, true);
    let cfg = DeployConfig::default();
    let mut at_own = Decider::load_sites(&dir, cfg, vec![spec(own)]).unwrap();
    let mut at_swapped = Decider::load_sites(&dir, cfg, vec![spec(swapped)]).unwrap();
    let mut t = 0.0;
    let mut seen = std::collections::BTreeSet::new();
    for k in 0..12 {
        let mut f = t_frame(t);
        // Traffic that changes, so the model's choices do.
        if k % 3 == 1 {
            let queue: &[(f64, f64)] = &[(5.0, 0.0), (12.0, 0.0), (19.0, 0.0)];
            let lanes: Vec<(&str, &[(f64, f64)])> = T_ROWS
                .iter()
                .map(|l| (*l, if *l == "SC_0" { queue } else { &[][..] }))
                .collect();
            f = frame("C", t, &lanes);
        }
        let x = at_own.decide(&f).unwrap();
        let y = at_swapped.decide(&f).unwrap();
        assert_eq!((x.mode.as_str(), y.mode.as_str()), ("model", "model"));
        assert_eq!(x.phase_name, y.phase_name, "at {t} s");
        assert_eq!(x.probabilities, [y.probabilities[1], y.probabilities[0]]);
        seen.insert(x.phase_name.clone());
        t += at_own.last_link_plan("C").unwrap().duration_s();
    }
    assert!(!seen.is_empty());
}

/// A model serves a site whose rows map onto its own by approach rank (NETWORKS §6):
/// one model trained at the T junction serves the T junction turned by 90°
/// ([`vclight_net::netxml::turned_quarter`]: the same lanes, its rows listed from the
/// west approach instead of the east one), and at every decision both sites answer
/// the same frames alike — what the model reads there is its own rows in its order.
#[test]
fn a_model_serves_a_turned_site() {
    let tmp = tempfile::tempdir().unwrap();
    let net = std::fs::read_to_string(scenario("tjunction/tjunction.net.xml")).unwrap();
    let turned_net = tmp.path().join("turned.net.xml");
    std::fs::write(
        &turned_net,
        vclight_net::netxml::turned_quarter(&net).unwrap(),
    )
    .unwrap();
    let own = site_of("tjunction/tjunction.sumocfg", "C");
    let turned = netinfo_site(&turned_net.display().to_string(), "C");
    let lanes =
        |s: &Site| -> Vec<String> { s.layout.rows.iter().map(|r| r.lane.clone()).collect() };
    assert_eq!(lanes(&own), T_ROWS);
    assert_eq!(lanes(&turned), ["WC_1", "WC_0", "EC_1", "EC_0", "SC_0"]);
    let dir = tmp.path().join("m");
    model_with(&dir, Some(own.layout.signature()), 7, true);
    let cfg = DeployConfig::default();
    let mut at_own = Decider::load_sites(&dir, cfg, vec![spec(own)]).unwrap();
    let mut at_turned = Decider::load_sites(&dir, cfg, vec![spec(turned)]).unwrap();
    let mut t = 0.0;
    let mut probabilities = std::collections::BTreeSet::new();
    for k in 0..12 {
        // A queue on one approach at a time, so the rows' order matters.
        let queue: &[(f64, f64)] = &[(5.0, 0.0), (12.0, 0.0), (19.0, 0.0)];
        let on = T_ROWS[k % 5];
        let lanes: Vec<(&str, &[(f64, f64)])> = T_ROWS
            .iter()
            .map(|l| (*l, if *l == on { queue } else { &[(30.0, 9.0)][..] }))
            .collect();
        let f = frame("C", t, &lanes);
        let x = at_own.decide(&f).unwrap();
        let y = at_turned.decide(&f).unwrap();
        assert_eq!((x.mode.as_str(), y.mode.as_str()), ("model", "model"));
        assert_eq!(x.phase_name, y.phase_name, "at {t} s");
        assert_eq!(x.probabilities, y.probabilities, "at {t} s");
        probabilities.insert(format!("{:?}", x.probabilities));
        t += at_own.last_link_plan("C").unwrap().duration_s();
    }
    assert!(probabilities.len() > 3, "{probabilities:?}");
}

/// A phase-scoring model serves a site whose layout it never saw (NETWORKS §6 without
/// a mapping): trained at a grid light (8 rows, its own actions), it serves the T
/// junction (5 rows, 2 actions) with the model's answers, its probabilities over the
/// site's own 2 actions; the CNN of the same layout is refused there.
#[test]
fn a_phase_scoring_model_serves_a_site_it_never_saw() {
    let tmp = tempfile::tempdir().unwrap();
    let grid = site_of("grid4/grid4.sumocfg", "A0");
    let sig = grid.layout.signature();
    let t = site_of("tjunction/tjunction.sumocfg", "C");
    let cnn = tmp.path().join("cnn");
    model_designed(&cnn, (Some(sig.clone()), Vec::new()), 6, true, Design::Cnn);
    let cfg = DeployConfig::default();
    assert!(Decider::load_sites(&cnn, cfg, vec![spec(t.clone())]).is_err());
    let ps = tmp.path().join("ps");
    model_designed(&ps, (Some(sig), Vec::new()), 6, true, Design::PhaseScoring);
    let mut d = Decider::load_sites(&ps, cfg, vec![spec(t)]).unwrap();
    let mut now = 0.0;
    for _ in 0..6 {
        let out = d.decide(&t_frame(now)).unwrap();
        assert_eq!(out.mode, "model", "at {now} s");
        assert_eq!(out.probabilities.len(), 2);
        assert!((out.probabilities.iter().sum::<f32>() - 1.0).abs() < 1e-5);
        now += d.last_link_plan("C").unwrap().duration_s();
    }
    assert_eq!(d.health(std::time::Instant::now(), 1).model_errors, 0);
    // A model that reads the exit features is refused: frames carry no exit lanes.
    let mut meta = vclight_rl::policy::ModelPolicy::load(&ps)
        .unwrap()
        .meta()
        .clone();
    meta.exit_obs = true;
    let t = site_of("tjunction/tjunction.sumocfg", "C");
    let e = crate::site::check_sites(&meta, vec![spec(t)])
        .unwrap_err()
        .to_string();
    assert!(e.contains("--exit-obs") && e.contains("frame"), "{e}");
}
