//! The parsers on the generated scenarios (`scripts/gen-scenarios`) and on broken
//! input; routing on a hand-built network whose answer is worked out by hand.

use super::*;
use std::path::{Path, PathBuf};

fn scenario(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../scenarios")
        .join(name)
        .join(format!("{name}.sumocfg"))
}

/// Counts taken from the files themselves (`grep -c '<tlLogic'`, `grep -c '<trip '`).
#[test]
fn generated_scenarios_load() {
    for (name, tls, trips) in [
        ("grid4", 16, 1800),
        ("arterial", 5, 1440),
        ("spider", 11, 1200),
        ("rand", 25, 1200),
        ("tjunction", 1, 1200),
    ] {
        let path = scenario(name);
        let text =
            std::fs::read_to_string(path.with_extension("").with_extension("trips.xml")).unwrap();
        let want_trips = text.matches("<trip ").count();
        assert!(
            want_trips.abs_diff(trips) < trips / 4,
            "{name}: {want_trips}"
        );
        let s = Scenario::load(&path).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(s.net.tls.len(), tls, "{name}");
        assert_eq!(s.vehicles.len(), want_trips, "{name}");
        assert_eq!(s.routed_trips, want_trips, "{name}");
        assert_eq!((s.begin, s.end), (0.0, Some(3600.0)));
        // Every route is a connected path from the trip's first edge to its last.
        let r = routing::Router::new(&s.net, None);
        for v in &s.vehicles {
            assert!(r.connected(&v.route).is_ok(), "{name} {}", v.id);
        }
        s.check_native().unwrap();
    }
}

#[test]
fn request_bits_are_read_link_0_last() {
    let s = Scenario::load(&scenario("grid4")).unwrap();
    let j = &s.net.junctions[s.net.junction("B1").unwrap().ix()];
    assert_eq!(j.kind, JunctionKind::TrafficLight);
    assert!(!j.requests.is_empty());
    for r in &j.requests {
        assert_eq!(r.response.len(), j.requests.len());
        // A link never yields to itself.
        assert!(!r.response[r.index]);
    }
    // Link 0 of a netgenerate junction is a right turn: it yields to nothing.
    assert!(j.requests[0].response.iter().all(|b| !b));
}

/// A diamond a→{b, c}→d with equal free-flow times: the tie goes to the path through the
/// smaller edge id ("b1" < "c1"); making c faster flips it.
#[test]
fn routing_is_fastest_then_by_edge_id() {
    let lane = |id: &str, len: f64, speed: f64| {
        format!(r#"<lane id="{id}_0" index="0" speed="{speed}" length="{len}" shape="0,0 1,1"/>"#)
    };
    let net = |c_speed: f64| {
        format!(
            r#"<net>
  <edge id="a" from="J0" to="J1">{}</edge>
  <edge id="b1" from="J1" to="J2">{}</edge>
  <edge id="c1" from="J1" to="J3">{}</edge>
  <edge id="b2" from="J2" to="J4">{}</edge>
  <edge id="c2" from="J3" to="J4">{}</edge>
  <edge id="d" from="J4" to="J5">{}</edge>
  <junction id="J0" type="dead_end" x="0" y="0" incLanes="" intLanes=""/>
  <junction id="J1" type="priority" x="0" y="0" incLanes="a_0" intLanes=""/>
  <junction id="J2" type="priority" x="0" y="0" incLanes="b1_0" intLanes=""/>
  <junction id="J3" type="priority" x="0" y="0" incLanes="c1_0" intLanes=""/>
  <junction id="J4" type="priority" x="0" y="0" incLanes="b2_0 c2_0" intLanes=""/>
  <junction id="J5" type="dead_end" x="0" y="0" incLanes="d_0" intLanes=""/>
  <connection from="a" to="b1" fromLane="0" toLane="0" dir="r"/>
  <connection from="a" to="c1" fromLane="0" toLane="0" dir="l"/>
  <connection from="b1" to="b2" fromLane="0" toLane="0"/>
  <connection from="c1" to="c2" fromLane="0" toLane="0"/>
  <connection from="b2" to="d" fromLane="0" toLane="0"/>
  <connection from="c2" to="d" fromLane="0" toLane="0"/>
</net>"#,
            lane("a", 100.0, 10.0),
            lane("b1", 100.0, 10.0),
            lane("c1", 100.0, c_speed),
            lane("b2", 100.0, 10.0),
            lane("c2", 100.0, 10.0),
            lane("d", 100.0, 10.0),
        )
    };
    let route = |c_speed: f64| {
        let n = netxml::parse(Path::new("diamond.net.xml"), &net(c_speed)).unwrap();
        let r = routing::Router::new(&n, Some("passenger"));
        let p = r
            .route(n.edge("a").unwrap(), &[], n.edge("d").unwrap())
            .unwrap();
        p.iter()
            .map(|e| n.edges[e.ix()].id.clone())
            .collect::<Vec<_>>()
    };
    // Both ways 10 + 10 + 10 + 10 s: the tie goes to b.
    assert_eq!(route(10.0), ["a", "b1", "b2", "d"]);
    // c1 at 20 m/s is 5 s faster.
    assert_eq!(route(20.0), ["a", "c1", "c2", "d"]);
}

fn tmp_scenario(net: &str, routes: &str, additional: Option<&str>) -> (tempfile::TempDir, PathBuf) {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join("n.net.xml"), net).unwrap();
    std::fs::write(d.path().join("r.rou.xml"), routes).unwrap();
    let add = additional.map_or(String::new(), |a| {
        std::fs::write(d.path().join("a.add.xml"), a).unwrap();
        r#"<additional-files value="a.add.xml"/>"#.to_string()
    });
    let cfg = format!(
        r#"<configuration><input><net-file value="n.net.xml"/><route-files value="r.rou.xml"/>{add}</input><time><begin value="0"/><end value="100"/></time></configuration>"#
    );
    let p = d.path().join("s.sumocfg");
    std::fs::write(&p, cfg).unwrap();
    (d, p)
}

fn tjunction_net() -> String {
    std::fs::read_to_string(scenario("tjunction").with_file_name("tjunction.net.xml")).unwrap()
}

#[test]
fn bad_input_names_file_line_and_element() {
    let net = tjunction_net();
    // Truncated net.
    let cut = &net[..net.len() / 2];
    let e = netxml::parse(Path::new("cut.net.xml"), cut)
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("cut.net.xml:") && e.contains("truncated"),
        "{e}"
    );
    // Malformed.
    let bad = net.replacen("</edge>", "</edg>", 1);
    let e = netxml::parse(Path::new("bad.net.xml"), &bad)
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("bad.net.xml:") && e.contains("malformed"),
        "{e}"
    );
    // A program whose states are one link short.
    let short = net.replace("state=\"GGgrrGGG\"", "state=\"GGgrrGG\"");
    assert!(short != net, "the T junction's first phase is GGgrrGGG");
    let e = netxml::parse(Path::new("t.net.xml"), &short)
        .unwrap_err()
        .to_string();
    assert!(e.contains("<tlLogic> C") && e.contains("links"), "{e}");
    // A route through edges that are not connected (CW then CE).
    let routes = r#"<routes>
    <route id="r" edges="WC CE"/>
    <route id="bad" edges="CW CE"/>
</routes>"#;
    let (_d, p) = tmp_scenario(&net, routes, None);
    let e = Scenario::load(&p).unwrap_err().to_string();
    assert!(
        e.contains("r.rou.xml:3") && e.contains("<route>") && e.contains("not connected"),
        "{e}"
    );
    // An unknown edge.
    let (_d, p) = tmp_scenario(
        &net,
        r#"<routes><vehicle id="v" depart="0"><route edges="WC XX"/></vehicle></routes>"#,
        None,
    );
    let e = Scenario::load(&p).unwrap_err().to_string();
    assert!(e.contains("r.rou.xml:1") && e.contains("\"XX\""), "{e}");
    // A truncated route file.
    let (_d, p) = tmp_scenario(
        &net,
        "<routes>\n    <route id=\"r\" edges=\"WC CE\"/>\n",
        None,
    );
    let e = Scenario::load(&p).unwrap_err().to_string();
    assert!(e.contains("r.rou.xml") && e.contains("truncated"), "{e}");
    // Refused: a stop, a trip between districts.
    let (_d, p) = tmp_scenario(
        &net,
        r#"<routes><vehicle id="v" depart="0" route="x"><stop lane="WC_0" duration="5"/></vehicle></routes>"#,
        None,
    );
    assert!(Scenario::load(&p)
        .unwrap_err()
        .to_string()
        .contains("unsupported: <stop>"));
    let (_d, p) = tmp_scenario(
        &net,
        r#"<routes><trip id="v" depart="0" fromTaz="a" toTaz="b"/></routes>"#,
        None,
    );
    assert!(Scenario::load(&p)
        .unwrap_err()
        .to_string()
        .contains("fromTaz"));
    // An additional program for an unknown traffic light, and one of the wrong length.
    let (_d, p) = tmp_scenario(
        &net,
        "<routes/>",
        Some(
            r#"<additional><tlLogic id="Z" programID="1"><phase duration="5" state="GG"/></tlLogic></additional>"#,
        ),
    );
    let e = Scenario::load(&p).unwrap_err().to_string();
    assert!(
        e.contains("a.add.xml:1") && e.contains("no such traffic light"),
        "{e}"
    );
    let (_d, p) = tmp_scenario(
        &net,
        "<routes/>",
        Some(
            r#"<additional><tlLogic id="C" programID="1"><phase duration="5" state="GG"/></tlLogic></additional>"#,
        ),
    );
    let e = Scenario::load(&p).unwrap_err().to_string();
    assert!(
        e.contains("a.add.xml:1") && e.contains("has 2 links"),
        "{e}"
    );
}

#[test]
fn flows_distributions_and_additional_programs() {
    let net = tjunction_net();
    let n_links = netxml::parse(Path::new("t"), &net).unwrap().tls[0].links();
    let g = "G".repeat(n_links);
    let routes = r#"<routes>
    <vType id="car" length="4.5" accel="2.0" speedFactor="normc(1.1,0.2,0.2,2)"/>
    <vType id="truck" vClass="truck" length="12"/>
    <vTypeDistribution id="mix" vTypes="car truck" probabilities="0.5 0.5"/>
    <routeDistribution id="rd">
        <route id="r1" edges="WC CE" probability="1"/>
        <route id="r2" edges="WC CS" probability="3"/>
    </routeDistribution>
    <flow id="f" type="mix" route="rd" begin="0" end="100" vehsPerHour="360"/>
    <flow id="n" from="SC" to="CW" begin="10" end="50" number="4"/>
    <vehicle id="early" depart="0" route="r1"/>
    <person id="p" depart="0"><walk edges="WC"/></person>
</routes>"#;
    let add = format!(
        r#"<additional><tlLogic id="C" programID="x" offset="7"><phase duration="9" state="{g}"/></tlLogic><e1Detector id="d" lane="WC_0" pos="10" period="60" file="x.xml"/></additional>"#
    );
    let (_d, p) = tmp_scenario(&net, routes, Some(&add));
    let s = Scenario::load(&p).unwrap();
    // 360 veh/h over 100 s: departures at 0, 10, …, 90 (SUMO's f.0 … f.9).
    let f: Vec<&scenario::Vehicle> = s
        .vehicles
        .iter()
        .filter(|v| v.id.starts_with("f."))
        .collect();
    assert_eq!(f.len(), 10);
    assert_eq!(f[9].id, "f.9");
    assert_eq!(f[9].depart, 90.0);
    // number=4 over [10, 50): every 10 s from 10.
    let n: Vec<f64> = s
        .vehicles
        .iter()
        .filter(|v| v.id.starts_with("n."))
        .map(|v| v.depart)
        .collect();
    assert_eq!(n, [10.0, 20.0, 30.0, 40.0]);
    assert_eq!(s.routed_trips, 4);
    assert!(s.vehicles.iter().all(|v| v.vtype != "mix"));
    assert!(s.vtypes["car"].speed_factor == 1.1 && s.vtypes["car"].speed_dev == 0.2);
    assert_eq!(s.vtypes["car"].min_gap, 2.5, "SUMO's default where absent");
    assert_eq!(s.net.tls[0].program_id, "x");
    assert_eq!(s.net.tls[0].offset, 7.0);
    assert!(
        s.ignored.iter().any(|i| i.contains("detectors")),
        "{:?}",
        s.ignored
    );
    assert!(
        s.ignored.iter().any(|i| i.contains("persons")),
        "{:?}",
        s.ignored
    );
    let early = s.vehicles.iter().find(|v| v.id == "early").unwrap();
    assert_eq!(early.depart_lane, "first");
    assert_eq!(early.depart_speed, "0");
    // The truck may not use the native backend? It may: truck is supported.
    s.check_native().unwrap();
}

/// Scaling: 0.5 keeps about half (drawn), 2 doubles with ids `id.1`; bad factors refused.
#[test]
fn demand_scale() {
    let s = Scenario::load(&scenario("tjunction")).unwrap();
    let n = s.vehicles.len();
    let half = s.scaled(0.5, 1).unwrap();
    assert!(
        half.vehicles.len().abs_diff(n / 2) < n / 10,
        "{}",
        half.vehicles.len()
    );
    let double = s.scaled(2.0, 1).unwrap();
    assert_eq!(double.vehicles.len(), 2 * n);
    assert_eq!(double.vehicles[1].id, format!("{}.1", s.vehicles[0].id));
    assert_eq!(s.scaled(0.5, 1).unwrap().vehicles, half.vehicles);
    assert!(s.scaled(0.0, 1).is_err() && s.scaled(f64::NAN, 1).is_err());
}

/// A network turned by 90° clockwise ([`crate::netxml::turned_quarter`]), worked by
/// hand: (300, 300) → (300, −300), shape points (1, 2) → (2, −1) and (3, 4, 5) →
/// (4, −3, 5); the T junction turned parses to the same lanes with the same lengths,
/// its junction C at (300, −300); a coordinate that is not a number is named.
#[test]
fn turned_quarter_rotates_positions_and_shapes_only() {
    let t = crate::netxml::turned_quarter(
        r#"<junction id="C" x="300.00" y="300.00" shape="1,2 3,4,5"/><lane length="9.5"/>"#,
    )
    .unwrap();
    assert_eq!(
        t,
        r#"<junction id="C" x="300.00" y="-300.00" shape="2.00,-1.00 4.00,-3.00,5.00"/><lane length="9.5"/>"#
    );
    let path = scenario("tjunction").with_file_name("tjunction.net.xml");
    let text = std::fs::read_to_string(&path).unwrap();
    let (a, b) = (
        crate::netxml::parse(&path, &text).unwrap(),
        crate::netxml::parse(&path, &crate::netxml::turned_quarter(&text).unwrap()).unwrap(),
    );
    assert_eq!(a.lanes.len(), b.lanes.len());
    for (x, y) in a.lanes.iter().zip(&b.lanes) {
        assert_eq!((&x.id, x.length), (&y.id, y.length));
    }
    let c = |n: &crate::model::Network| {
        let j = n.junctions.iter().find(|j| j.id == "C").unwrap();
        (j.x, j.y)
    };
    assert_eq!(c(&a), (300.0, 300.0));
    assert_eq!(c(&b), (300.0, -300.0));
    let e = crate::netxml::turned_quarter(r#"<junction x="east" y="1"/>"#).unwrap_err();
    assert!(e.contains("\"east\""), "{e}");
}
