//! Prints the internal (junction) lanes of nodes 6 and 9: length and speed.
use vclight_core::testbed::Testbed;
fn main() {
    let tb = Testbed::paper();
    let net = vclight_sim::testbed::testbed_network(&tb).unwrap();
    for l in &net.links {
        let node = tb.edge(net.lanes[l.from_lane as usize].edge).to.0;
        if node == 9 || node == 6 || node == 5 {
            let via = &net.lanes[l.via as usize];
            let from = tb.edge(net.lanes[l.from_lane as usize].edge);
            println!(
                "node {} {} lane {} -> {} {:?}: length {:.2} speed {:.2}",
                node,
                from.name,
                net.lanes[l.from_lane as usize].index,
                tb.edge(l.to_edge).name,
                l.turn,
                via.length,
                via.speed
            );
        }
    }
}
