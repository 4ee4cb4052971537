//! Layouts of the testbed (against SPEC §3/§4's tables), the generated T junction and
//! grid (upstream detection), and hand-edited programs (all-red phases, right on red,
//! a single stage); phase-set files with errors.

use super::*;
use crate::testbed::{Testbed, CONTROLLED_NODE};
use crate::testbed_layout::tests::{SPEC_ROWS, SPEC_STATES};
use std::path::PathBuf;
use vclight_net::{netxml, Scenario};

fn scenarios() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenarios")
}

/// The testbed's phase-set file holds SPEC §4's 8 phases in index order, as link
/// states of the exported net (link = approach·4 + SUMO lane), quoted from SPEC in
/// [`SPEC_STATES`]; regenerate with `UPDATE_GOLDEN=1`.
#[test]
fn testbed_phase_set_file_is_spec_4() {
    let path = scenarios().join("testbed/testbed.phases.json");
    let want: PhaseSets = [(
        "9".to_string(),
        SPEC_STATES.iter().map(|s| s.to_string()).collect(),
    )]
    .into();
    if std::env::var("UPDATE_GOLDEN").is_ok() {
        std::fs::write(&path, serde_json::to_string_pretty(&want).unwrap() + "\n").unwrap();
    }
    let net = netxml::read(&scenarios().join("testbed/testbed.net.xml")).unwrap();
    assert_eq!(read_phase_sets(&path, &net).unwrap(), want);
}

/// The testbed's layout, derived from its `.net.xml` and phase set like any other
/// junction's, is SPEC §3/§4 exactly: 12 rows N, E, S, W × lanes 3, 2, 1 (right-turn
/// lanes are `g` throughout and drop out) on the native builder's approach edges, the
/// 8 phases as actions, the fixed-time plan's four stages (transitions:
/// `testbed_layout::tests::transitions_are_spec_4`).
#[test]
fn testbed_layout_is_spec_3_and_4() {
    let net = netxml::read(&scenarios().join("testbed/testbed.net.xml")).unwrap();
    let sets = read_phase_sets(&scenarios().join("testbed/testbed.phases.json"), &net).unwrap();
    let cfg = LayoutConfig {
        detection: Detection::Lane,
        range_m: 500.0,
    };
    let all = JunctionLayout::all(&net, &cfg, &sets).unwrap();
    assert_eq!(all.len(), 1);
    let l = &all[0];
    assert_eq!(l.id, "9");
    assert!(l.controllable);
    assert_eq!(l.links, 16);
    let tb = Testbed::paper();
    let edge_of = |a| {
        tb.edges
            .iter()
            .find(|e| e.to == CONTROLLED_NODE && tb.approach_of(e.id) == Some(a))
            .unwrap()
            .name
            .clone()
    };
    assert_eq!(l.rows.len(), 12);
    for (row, r) in l.rows.iter().enumerate() {
        let (id, approach, sumo, movement, _) = SPEC_ROWS[row];
        assert_eq!(r.lane, id, "row {row}");
        assert_eq!(r.lane, format!("{}_{sumo}", edge_of(approach)), "row {row}");
        assert_eq!(
            r.links,
            vec![approach.index() * 4 + sumo as usize],
            "row {row}"
        );
        let dir = if movement == "left" { "l" } else { "s" };
        assert_eq!(r.movements, vec![dir.to_string()], "row {row}");
        // Headings 6→9 180°, 10→9 270°, 12→9 0°, 8→9 90° (NETWORKS §3).
        let bearing = [180.0, 270.0, 0.0, 90.0][row / 3];
        assert!(
            (r.bearing_deg - bearing).abs() < 1e-6,
            "row {row}: {}",
            r.bearing_deg
        );
        assert_eq!(l.detection[row].len(), 1);
        assert_eq!(l.detection[row][0].lane, r.lane);
    }
    assert_eq!(l.actions, SPEC_STATES);
    assert_eq!(l.stages, SPEC_STATES[..4]);
    assert_eq!(l.scoring_lanes.len(), 16);
}

/// The T junction: 8 links; WC_0's right turn (link 5) is green in every phase but its
/// through link is not, so every incoming lane is a row. Bearings: EC 270°, SC 0°,
/// WC 90°; EC and WC are equally near 180°, EC wins by id; then clockwise.
#[test]
fn t_junction_rows_stages_and_transitions() {
    let s = Scenario::load(&scenarios().join("tjunction/tjunction.sumocfg")).unwrap();
    let l = JunctionLayout::derive(&s.net, TlsIdx(0), &LayoutConfig::default(), None).unwrap();
    let lanes: Vec<&str> = l.rows.iter().map(|r| r.lane.as_str()).collect();
    assert_eq!(lanes, ["EC_1", "EC_0", "SC_0", "WC_1", "WC_0"]);
    assert_eq!(l.rows[0].movements, ["l", "s"]);
    assert_eq!(l.rows[2].movements, ["l", "r"]);
    assert_eq!(l.stages, ["GGgrrGGG", "rrrGGGrr"]);
    assert!(l.controllable);
    // GGgrrGGG -> rrrGGGrr: links 0,1,2,6,7 lose green; 5 (G in both) keeps it.
    let t = JunctionLayout::transition("GGgrrGGG", "rrrGGGrr", 3.0, 2.0);
    assert_eq!(
        t,
        [(3.0, "yyyrrGyy".to_string()), (2.0, "rrrrrGrr".to_string())]
    );
    // G -> g is no loss of green: no transition.
    assert!(JunctionLayout::transition("GG", "gG", 3.0, 0.0).is_empty());
    // 300 m approaches, a 500 m range: upstream detection stops at the dead ends.
    for d in &l.detection {
        assert_eq!(d.len(), 1);
        assert!((d[0].covered_m - s.net.lanes[d[0].lane_idx.ix()].length).abs() < 1e-9);
    }
}

/// Hand-edited programs on the T junction: an all-red phase and a right-on-red `s` are
/// no stages; a program with a single green phase is not controllable.
#[test]
fn all_red_right_on_red_and_single_stage_programs() {
    let text = std::fs::read_to_string(scenarios().join("tjunction/tjunction.net.xml")).unwrap();
    let program = |phases: &str| {
        let start = text.find("<tlLogic").unwrap();
        let end = text.find("</tlLogic>").unwrap();
        let t = format!(
            "{}<tlLogic id=\"C\" type=\"static\" programID=\"0\" offset=\"0\">{phases}{}",
            &text[..start],
            &text[end..]
        );
        let net = netxml::parse(Path::new("t.net.xml"), &t).unwrap();
        JunctionLayout::derive(&net, TlsIdx(0), &LayoutConfig::default(), None).unwrap()
    };
    let l = program(
        r#"<phase duration="30" state="GGgrrGGG"/><phase duration="3" state="yyyrrGyy"/><phase duration="2" state="rrrrrrrr"/><phase duration="20" state="rrrGsGrr"/><phase duration="3" state="rrryrGrr"/><phase duration="2" state="rrrrrrrr"/>"#,
    );
    assert_eq!(l.stages, ["GGgrrGGG", "rrrGsGrr"]);
    // Link 5 is red in the all-red phase now: WC_0 is a row for two reasons.
    assert_eq!(l.rows.len(), 5);
    let single = program(r#"<phase duration="30" state="GGgGGGGG"/>"#);
    assert!(!single.controllable);
    // Every link green in the only phase: no rows at all.
    assert!(single.rows.is_empty());
    assert_eq!(single.scoring_lanes.len(), 5);
}

/// Upstream detection on the 4×4 grid: a left-turn lane of 50-m turn bays (shorter than
/// the 200-m range) continues onto the lane feeding the bay, through the internal lane
/// of the split junction; every lane once, at increasing offsets, never beyond range;
/// the grid's loops do not make the search revisit a lane.
#[test]
fn upstream_detection_on_the_grid() {
    let s = Scenario::load(&scenarios().join("grid4/grid4.sumocfg")).unwrap();
    let cfg = LayoutConfig {
        detection: Detection::Upstream,
        range_m: 400.0,
    };
    let t = s.net.tl("B1").unwrap();
    let l = JunctionLayout::derive(&s.net, t, &cfg, None).unwrap();
    assert!(l.controllable);
    // Two lanes a bay, two rows an approach (the right turn shares lane 0 with through).
    assert_eq!(
        l.rows.len(),
        8,
        "{:?}",
        l.rows.iter().map(|r| &r.lane).collect::<Vec<_>>()
    );
    for (row, det) in l.rows.iter().zip(&l.detection) {
        let own = &s.net.lanes[row.lane_idx.ix()];
        assert!(own.length < 60.0, "a turn bay: {}", own.length);
        assert_eq!(det[0].lane, row.lane);
        assert_eq!(det[0].offset_m, 0.0);
        let mut seen = std::collections::BTreeSet::new();
        let mut last = 0.0;
        for d in det {
            assert!(seen.insert(d.lane.clone()), "{} twice", d.lane);
            assert!(d.offset_m >= last && d.offset_m < 400.0);
            assert!(d.offset_m + d.covered_m <= 400.0 + 1e-9);
            last = d.offset_m;
        }
        // The bay's feeder is covered right behind the bay and the internal lane.
        let feeder = &det[1];
        assert!(
            feeder.offset_m > own.length && feeder.offset_m < own.length + 15.0,
            "{feeder:?}"
        );
        assert!(
            det.len() > 2,
            "detection goes on past the upstream junction: {det:?}"
        );
    }
    // Lane mode sees the bay only.
    let lane = JunctionLayout::derive(
        &s.net,
        t,
        &LayoutConfig {
            detection: Detection::Lane,
            range_m: 400.0,
        },
        None,
    )
    .unwrap();
    assert!(lane.detection.iter().all(|d| d.len() == 1));
}

#[test]
fn phase_set_errors_name_file_line_and_light() {
    let net = netxml::read(&scenarios().join("tjunction/tjunction.net.xml")).unwrap();
    let tmp = tempfile::tempdir().unwrap();
    let p = tmp.path().join("p.json");
    std::fs::write(&p, "{\n  \"C\": [\"GGgrrGGG\"],\n  \"Z\": [\"GG\"]\n}\n").unwrap();
    let e = read_phase_sets(&p, &net).unwrap_err().to_string();
    assert!(
        e.contains("p.json:3") && e.contains("\"Z\"") && e.contains("not in the network"),
        "{e}"
    );
    std::fs::write(
        &p,
        "{\n  \"C\": [\n    \"GGgrrGGG\",\n    \"GGg\"\n  ]\n}\n",
    )
    .unwrap();
    let e = read_phase_sets(&p, &net).unwrap_err().to_string();
    assert!(
        e.contains("p.json:4") && e.contains("3 links") && e.contains("has 8"),
        "{e}"
    );
    std::fs::write(&p, "{\"C\": [\"GGgrrGGX\"]}").unwrap();
    assert!(read_phase_sets(&p, &net)
        .unwrap_err()
        .to_string()
        .contains("'X'"));
    std::fs::write(&p, "[1, 2]").unwrap();
    assert!(read_phase_sets(&p, &net)
        .unwrap_err()
        .to_string()
        .contains("expected"));
}

/// A 50-m lane fed by two 100-m lanes (a merge), upstream detection at 150 m, 4 fixed
/// cells of 37.5 m. The feeders end 50 + 2 m (the internal lane) behind the stop line.
/// Coverage by hand: cell 0 [0, 37.5) 37.5 m of the own lane; cell 1 [37.5, 75) 12.5 m
/// own + 2 × (75 − 52) m of the feeders = 58.5 m; cells 2, 3 2 × 37.5 = 75 m each. A
/// 5-m vehicle at 60 m lies in cell 1: occupancy 5 / 58.5.
#[test]
fn upstream_coverage_divides_occupancy_by_the_road_covered() {
    let lane = |id: &str, len: f64| {
        format!(r#"<lane id="{id}_0" index="0" speed="10" length="{len}" shape="0,{len} 0,0"/>"#)
    };
    let text = format!(
        r#"<net>
  <edge id=":M_0" function="internal">{}</edge>
  <edge id=":M_1" function="internal">{}</edge>
  <edge id="a" from="A" to="M">{}</edge>
  <edge id="b" from="B" to="M">{}</edge>
  <edge id="c" from="M" to="T">{}</edge>
  <edge id="d" from="T" to="Z">{}</edge>
  <tlLogic id="T" type="static" programID="0" offset="0"><phase duration="30" state="G"/><phase duration="3" state="y"/><phase duration="30" state="r"/></tlLogic>
  <junction id="A" type="dead_end" x="0" y="0" incLanes="" intLanes=""/>
  <junction id="B" type="dead_end" x="0" y="0" incLanes="" intLanes=""/>
  <junction id="M" type="priority" x="0" y="0" incLanes="a_0 b_0" intLanes=":M_0_0 :M_1_0"/>
  <junction id="T" type="traffic_light" x="0" y="0" incLanes="c_0" intLanes=""/>
  <junction id="Z" type="dead_end" x="0" y="0" incLanes="d_0" intLanes=""/>
  <connection from="a" to="c" fromLane="0" toLane="0" via=":M_0_0"/>
  <connection from="b" to="c" fromLane="0" toLane="0" via=":M_1_0"/>
  <connection from=":M_0" to="c" fromLane="0" toLane="0"/>
  <connection from=":M_1" to="c" fromLane="0" toLane="0"/>
  <connection from="c" to="d" fromLane="0" toLane="0" tl="T" linkIndex="0"/>
</net>"#,
        lane(":M_0", 2.0),
        lane(":M_1", 2.0),
        lane("a", 100.0),
        lane("b", 100.0),
        lane("c", 50.0),
        lane("d", 100.0),
    );
    let net = netxml::parse(Path::new("merge.net.xml"), &text).unwrap();
    let cfg = LayoutConfig {
        detection: Detection::Upstream,
        range_m: 150.0,
    };
    let l = JunctionLayout::derive(&net, net.tl("T").unwrap(), &cfg, None).unwrap();
    assert_eq!(l.rows.len(), 1);
    let det: Vec<(&str, f64, f64)> = l.detection[0]
        .iter()
        .map(|d| (d.lane.as_str(), d.offset_m, d.covered_m))
        .collect();
    assert_eq!(
        det,
        [("c_0", 0.0, 50.0), ("a_0", 52.0, 98.0), ("b_0", 52.0, 98.0)]
    );
    let p = crate::partition::Partition::fcl(150.0, 4).unwrap();
    let cover = l.coverage(0, &p);
    assert_eq!(cover, [37.5, 58.5, 75.0, 75.0]);
    let mut t = crate::state::StateTensor::zeros(1, 4);
    let v = crate::state::Detection {
        distance_m: 60.0,
        speed_mps: 3.0,
        length_m: 5.0,
    };
    crate::state::encode_row_covered(&mut t, 0, &[v], &p, &cover);
    assert_eq!(t.data[t.idx(0, 0, 1)], 1.0);
    assert!((t.data[t.idx(2, 0, 1)] - (5.0 / 58.5) as f32).abs() < 1e-7);
    // A full single-lane coverage is the plain encoder, bit for bit.
    let full: Vec<f64> = (0..4)
        .map(|k| p.cell_bounds(k).1 - p.cell_bounds(k).0)
        .collect();
    let (mut x, mut y) = (
        crate::state::StateTensor::zeros(1, 4),
        crate::state::StateTensor::zeros(1, 4),
    );
    crate::state::encode_row_covered(&mut x, 0, &[v], &p, &full);
    crate::state::encode_lane(&mut y, 0, &[v], &p);
    assert_eq!(x.data, y.data);
}

/// The testbed with all nine junctions signalised (`scenarios/testbed9`, netconvert's
/// `--tls.set` over the testbed's net): node 9 keeps SPEC §3's 12 rows in order (the
/// right turns, green in every phase of SUMO's program, drop out as on the testbed)
/// with the program's 4 green stages; the four middle junctions of the outer sides
/// (6, 8, 10, 12) are 4-way lights of 8 rows and 2 stages; the corners (5, 7, 11, 13),
/// whose programs have one green stage, are not agents.
#[test]
fn testbed_with_nine_lights() {
    let s = Scenario::load(&scenarios().join("testbed9/testbed9.sumocfg")).unwrap();
    let all = JunctionLayout::all(&s.net, &LayoutConfig::default(), &Default::default()).unwrap();
    assert_eq!(all.len(), 9);
    for l in &all {
        let (rows, stages, agent) = match l.id.as_str() {
            "9" => (12, 4, true),
            "6" | "8" | "10" | "12" => (8, 2, true),
            _ => (0, 1, false),
        };
        assert_eq!(
            (l.rows.len(), l.stages.len(), l.controllable),
            (rows, stages, agent),
            "{}",
            l.id
        );
    }
    let nine = all.iter().find(|l| l.id == "9").unwrap();
    for (row, r) in nine.rows.iter().enumerate() {
        assert_eq!(r.lane, SPEC_ROWS[row].0, "row {row}");
    }
}

/// The spider net's signalised centre has five legs: five approaches, ordered by
/// bearing from the one nearest 180° clockwise, every incoming lane a row.
#[test]
fn five_leg_junction() {
    let s = Scenario::load(&scenarios().join("spider/spider.sumocfg")).unwrap();
    let t = s.net.tl("A1").unwrap();
    let l = JunctionLayout::derive(&s.net, t, &LayoutConfig::default(), None).unwrap();
    let mut edges: Vec<&str> = l.rows.iter().map(|r| r.edge.as_str()).collect();
    edges.dedup();
    assert_eq!(edges.len(), 5, "{edges:?}");
    let bearings: Vec<f64> = l.rows.iter().map(|r| r.bearing_deg).collect();
    let start = bearings[0];
    // Nearest 180° first; then clockwise, i.e. (b − start) mod 360 ascending.
    assert!(bearings.iter().all(|b| {
        let d = |x: f64| (x - 180.0).abs().min(360.0 - (x - 180.0).abs());
        d(start) <= d(*b) + 1e-9
    }));
    let keys: Vec<f64> = bearings
        .iter()
        .map(|b| (b - start + 360.0) % 360.0)
        .collect();
    assert!(keys.windows(2).all(|w| w[0] <= w[1]), "{bearings:?}");
    assert_eq!(l.links, 20);
    assert_eq!(l.stages.len(), 3);
    assert!(l.controllable);
}

/// A model's layout against another: the first difference named (rows, then their
/// movements, then actions); identical layouts accepted. The T junction's own
/// signature against the grid's first light: different row counts.
#[test]
fn signature_differences_are_named() {
    let sig = |rows: &[&str], actions: &[&str]| LayoutSignature {
        tls: "C".into(),
        rows: rows
            .iter()
            .map(|r| r.chars().map(|c| c.to_string()).collect())
            .collect(),
        actions: actions.iter().map(|a| a.to_string()).collect(),
        served: Vec::new(),
        approaches: Vec::new(),
    };
    let t = sig(&["ls", "s", "lr"], &["GGr", "rrG"]);
    assert!(t.check(&t).is_ok());
    let e = t.check(&sig(&["ls", "s"], &["GGr", "rrG"])).unwrap_err();
    assert!(e.contains("3 rows") && e.contains("has 2"), "{e}");
    let e = t
        .check(&sig(&["ls", "s", "r"], &["GGr", "rrG"]))
        .unwrap_err();
    assert!(
        e.contains("row 2") && e.contains("\"lr\"") && e.contains("\"r\""),
        "{e}"
    );
    let e = t
        .check(&sig(&["ls", "s", "lr"], &["GGr", "rGG"]))
        .unwrap_err();
    assert!(e.contains("action 1") && e.contains("rGG"), "{e}");
    let tj = Scenario::load(&scenarios().join("tjunction/tjunction.sumocfg")).unwrap();
    let grid = Scenario::load(&scenarios().join("grid4/grid4.sumocfg")).unwrap();
    let cfg = LayoutConfig::default();
    let a = JunctionLayout::all(&tj.net, &cfg, &Default::default()).unwrap();
    let b = JunctionLayout::all(&grid.net, &cfg, &Default::default()).unwrap();
    let (a, b) = (a[0].signature(), b[0].signature());
    assert_eq!(a.rows.len(), 5);
    assert!(a.check(&b).is_err() && a.check(&a).is_ok());
}

/// Per-light ranges: on the 4×4 grid, light A0 with 200 m sensors covers no road past
/// 200 m on any row (its upstream detection stops there), while at the default 500 m it
/// reaches past 200 m on some row; the other lights keep 500 m. A light not in the
/// network or a bad range is refused naming it, and `--tls-range`'s text parses.
#[test]
fn per_light_ranges() {
    let s = Scenario::load(&scenarios().join("grid4/grid4.sumocfg")).unwrap();
    let cfg = LayoutConfig::default();
    let reach = |l: &JunctionLayout| {
        l.detection
            .iter()
            .flatten()
            .map(|d| d.offset_m + d.covered_m)
            .fold(0.0f64, f64::max)
    };
    let plain = JunctionLayout::all(&s.net, &cfg, &Default::default()).unwrap();
    let ranges = parse_ranges("A0=200").unwrap();
    let ranged = JunctionLayout::all_ranged(&s.net, &cfg, &Default::default(), &ranges).unwrap();
    for (p, r) in plain.iter().zip(&ranged) {
        if p.id == "A0" {
            assert_eq!(r.range_m, 200.0);
            assert!(
                reach(r) <= 200.0 + 1e-9 && reach(p) > 200.0,
                "{} {}",
                reach(r),
                reach(p)
            );
        } else {
            assert_eq!(p, r, "{}", p.id);
            assert_eq!(r.range_m, 500.0);
        }
    }
    let e = JunctionLayout::all_ranged(
        &s.net,
        &cfg,
        &Default::default(),
        &parse_ranges("Z9=300").unwrap(),
    )
    .unwrap_err();
    assert!(e.contains("Z9") && e.contains("A0"), "{e}");
    let e = JunctionLayout::all_ranged(
        &s.net,
        &cfg,
        &Default::default(),
        &parse_ranges("A0=-3").unwrap(),
    )
    .unwrap_err();
    assert!(e.contains("A0=-3"), "{e}");
    let two = parse_ranges("A0=200, B1=350.5").unwrap();
    assert_eq!(two.get("B1"), Some(&350.5));
    assert!(parse_ranges("A0").unwrap_err().contains("ID=METRES"));
    assert!(parse_ranges("A0=far").unwrap_err().contains("far"));
    assert!(parse_ranges("A0=1,A0=2").unwrap_err().contains("twice"));
}

/// Actions map by the movements they serve (NETWORKS §6): the T junction with its
/// program's two green phases listed the other way round has its actions swapped, so
/// its signature differs (refused by the exact check) but maps as [1, 0]; a junction
/// whose actions serve other movements (the grid's) maps to none, naming the action.
#[test]
fn actions_map_by_the_movements_they_serve() {
    let dir = tempfile::tempdir().unwrap();
    let t = scenarios().join("tjunction");
    let net = std::fs::read_to_string(t.join("tjunction.net.xml")).unwrap();
    let (a, b) = (
        "        <phase duration=\"42\" state=\"GGgrrGGG\"/>\n        <phase duration=\"3\"  state=\"yyyrrGyy\"/>\n",
        "        <phase duration=\"42\" state=\"rrrGGGrr\"/>\n        <phase duration=\"3\"  state=\"rrryyGrr\"/>\n",
    );
    assert_eq!(
        net.matches(a).count(),
        1,
        "the T junction's program as this test knows it"
    );
    let swapped = net.replacen(&format!("{a}{b}"), &format!("{b}{a}"), 1);
    assert_ne!(swapped, net);
    std::fs::write(dir.path().join("t.net.xml"), swapped).unwrap();
    let load = |p: &Path| {
        let s = Scenario::load(p).unwrap();
        JunctionLayout::all(&s.net, &LayoutConfig::default(), &Default::default())
            .unwrap()
            .remove(0)
    };
    let own = load(&t.join("tjunction.net.xml")).signature();
    let other = load(&dir.path().join("t.net.xml")).signature();
    assert_eq!(own.actions, ["GGgrrGGG", "rrrGGGrr"]);
    assert_eq!(other.actions, ["rrrGGGrr", "GGgrrGGG"]);
    assert!(own.check(&other).is_err());
    assert_eq!(own.mapping(&other).unwrap().actions, [1, 0]);
    assert_eq!(own.mapping(&own).unwrap(), LayoutMap::identity(5, 2));
    assert_eq!(own.mapping(&other).unwrap().rows, [0, 1, 2, 3, 4]);
    // Each action serves movements of the rows: phase 0 greens row 0's through.
    assert!(
        own.served[0].iter().any(|m| m.ends_with('s')),
        "{:?}",
        own.served
    );
    // The same rows with an action that serves something else: named.
    let mut odd = other.clone();
    odd.served[0] = vec!["9x".into()];
    let e = own.mapping(&odd).unwrap_err();
    assert!(e.contains("action") && e.contains("serves"), "{e}");
}

/// Rows map by approach rank and movement set (NETWORKS §6), worked by hand on a T
/// junction's signature: approaches E (rows `ls`, `s`), S (`lr`), W (`s`, `rs`); the
/// same junction seen from another start of the bearing order lists W, E, S — its
/// rows 0–1 are W's, 2–3 E's, 4 S's — with its links numbered otherwise (the main
/// road's phase second). The model's rows 0–4 read its rows 2, 3, 4, 0, 1, and its
/// main-road action (serving, in model rows, 0l 0s 1s 3s 4r 4s) is their action 1.
/// Approaches that match under no rotation, or actions serving other movements, are
/// refused naming the difference; a signature without ranks maps only in order.
#[test]
fn rows_map_by_approach_rank() {
    let v = |x: &[&str]| x.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    let rows = |x: &[&str]| {
        x.iter()
            .map(|r| r.chars().map(|c| c.to_string()).collect())
            .collect::<Vec<Vec<String>>>()
    };
    let model = LayoutSignature {
        tls: "C".into(),
        rows: rows(&["ls", "s", "lr", "s", "rs"]),
        actions: v(&["GGgrrGGG", "rrrGGGrr"]),
        served: vec![v(&["0l", "0s", "1s", "3s", "4r", "4s"]), v(&["2l", "2r"])],
        approaches: vec![0, 0, 1, 2, 2],
    };
    let turned = LayoutSignature {
        tls: "T".into(),
        rows: rows(&["s", "rs", "ls", "s", "lr"]),
        actions: v(&["GGrrrrrG", "rrGGGGGr"]),
        // Its rows: 0–1 W, 2–3 E, 4 S; action 0 the side road's.
        served: vec![v(&["4l", "4r"]), v(&["0s", "1r", "1s", "2l", "2s", "3s"])],
        approaches: vec![0, 0, 1, 1, 2],
    };
    assert!(model.check(&turned).is_err());
    let m = model.mapping(&turned).unwrap();
    assert_eq!(m.rows, [2, 3, 4, 0, 1]);
    assert_eq!(m.actions, [1, 0]);
    assert!(!m.rows_in_order());
    // The same approaches in order map one to one.
    assert!(model.mapping(&model).unwrap().rows_in_order());
    // An approach with other lanes: no rotation fits, the first row named.
    let mut other = turned.clone();
    other.rows[4] = vec!["r".into()];
    let e = model.mapping(&other).unwrap_err();
    assert!(e.contains("row 0"), "{e}");
    // Rows that map, an action that does not.
    let mut odd = turned.clone();
    odd.served[0] = v(&["4l"]);
    let e = model.mapping(&odd).unwrap_err();
    assert!(e.contains("action 1") && e.contains("2l 2r"), "{e}");
    // Without recorded ranks (an older checkpoint): rows only in order.
    let mut old = model.clone();
    old.approaches.clear();
    assert!(old.mapping(&turned).is_err());
}

/// A layout with its rows in another order ([`JunctionLayout::reordered`]): rows and
/// their sensors move together, each link's movements name the rows' new places, and
/// the signature of the result is the model's order of [`rows_map_by_approach_rank`]
/// (the actions and links untouched). A tensor's rows move as the model reads them
/// ([`crate::state::StateTensor::rows_in`]).
#[test]
fn reordered_layouts_and_tensors() {
    let s = Scenario::load(&scenarios().join("tjunction/tjunction.sumocfg")).unwrap();
    let l = JunctionLayout::all(&s.net, &LayoutConfig::default(), &Default::default())
        .unwrap()
        .remove(0);
    let order = [3, 4, 0, 1, 2];
    let r = l.reordered(&order);
    for (i, &k) in order.iter().enumerate() {
        assert_eq!(r.rows[i], l.rows[k]);
        assert_eq!(r.detection[i], l.detection[k]);
    }
    assert_eq!((&r.actions, r.links), (&l.actions, l.links));
    for (a, b) in l.link_movements.iter().zip(&r.link_movements) {
        let back: Vec<(usize, String)> =
            b.iter().map(|(row, d)| (order[*row], d.clone())).collect();
        assert_eq!(&back, a);
    }
    assert_eq!(r.reordered(&[2, 3, 4, 0, 1]), l);
    let (a, b) = (l.signature(), r.signature());
    assert_eq!(b.approaches, [0, 0, 1, 1, 2]);
    assert_eq!(a.mapping(&b).unwrap().rows, [2, 3, 4, 0, 1]);
    // Mapped: the rows in the model's order and the actions in its slots, so the
    // model's own signature comes back (the T junction's two actions swapped here).
    let m = LayoutMap {
        rows: vec![2, 3, 4, 0, 1],
        actions: vec![1, 0],
    };
    let mut swapped = r.clone();
    swapped.actions.reverse();
    let back = swapped.mapped(&m);
    assert_eq!(back.actions, l.actions);
    assert_eq!(back.rows, l.rows);
    assert_eq!(back.signature(), a);
    let mut t = crate::state::StateTensor::zeros(3, 2);
    for (i, x) in t.data.iter_mut().enumerate() {
        *x = i as f32;
    }
    // Channel c, row l, cell k at (c · 3 + l) · 2 + k.
    let u = t.rows_in(&[2, 0]);
    assert_eq!((u.lanes, u.cells), (2, 2));
    assert_eq!(
        u.data,
        [4., 5., 0., 1., 10., 11., 6., 7., 16., 17., 12., 13.]
    );
}
