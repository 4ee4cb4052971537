//! Prints an imported network's links at one junction: lanes, control, foes.
//! `cargo run -p vclight-sim --example dump_scenario_net -- FILE.net.xml JUNCTION`
use vclight_sim::network::Network;
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let s = vclight_net::Scenario::load(std::path::Path::new(&a[1])).unwrap();
    let (net, imp) = Network::from_net(&s.net).unwrap();
    let j = s.net.junction(&a[2]).unwrap().0;
    let lane_id = |l: u32| {
        let m = imp.lane.iter().position(|x| *x == Some(l)).unwrap();
        s.net.lanes[m].id.clone()
    };
    for (i, l) in net.links.iter().enumerate() {
        if l.node != j {
            continue;
        }
        let via = &net.lanes[l.via as usize];
        println!(
            "link {i}: {} -> {} {:?} via {:.1} m {:.1} m/s; foes {:?}",
            lane_id(l.from_lane),
            lane_id(l.to_lane),
            l.control,
            via.length,
            via.speed,
            l.foes
                .iter()
                .map(|f| (f.link, f.kind, f.yields))
                .collect::<Vec<_>>()
        );
    }
}
