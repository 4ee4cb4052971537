//! Prints the internal (junction) lanes of nodes 6 and 9: length and speed.
use vclight_core::testbed::Testbed;
use vclight_sim::network::Network;
fn main() {
    let tb = Testbed::paper();
    let net = Network::build(&tb);
    for l in &net.links {
        if l.node == 9 || l.node == 6 || l.node == 5 {
            let via = &net.lanes[l.via as usize];
            let from = tb.edge(net.lanes[l.from_lane as usize].edge);
            println!(
                "node {} {} lane {} -> {} {:?}: length {:.2} speed {:.2}",
                l.node,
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
