//! Where a scenario's native run and SUMO part, edge by edge (fixed time, the same
//! routed vehicles): per edge, vehicles entered and waiting seconds, native beside SUMO,
//! the edges with the largest waiting difference first; and the running vehicles every
//! 300 s from SUMO's summary and the native engine. `LANES=T` adds the lanes' waiting
//! over [begin, T); `OD=1` arrivals, trip time and time loss by origin and destination.
//! `cargo run --release -p vclight-sumo --example scenario_edges -- FILE.sumocfg [scale] [seed] [rows]`
use std::process::Command;
use vclight_core::layout::{JunctionLayout, LayoutConfig};
use vclight_core::netbackend::NetworkBackend;
use vclight_core::program::program_at;
use vclight_sim::{NativeRun, SimConfig};
use vclight_sumo::locate::SumoTools;
use vclight_sumo::output::read_edgedata;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let scale: f64 = args.get(2).map_or(1.0, |a| a.parse().unwrap());
    let seed: u64 = args.get(3).map_or(1, |a| a.parse().unwrap());
    let rows: usize = args.get(4).map_or(25, |a| a.parse().unwrap());
    let mut s = vclight_net::Scenario::load(std::path::Path::new(&args[1])).unwrap();
    s.seed = seed;
    if scale != 1.0 {
        s = s.scaled(scale, seed).unwrap();
    }
    let cfg = LayoutConfig::from_names(None, 500.0, false).unwrap();
    let layouts = JunctionLayout::all(&s.net, &cfg, &Default::default()).unwrap();
    let (begin, end) = s.window(None, None).unwrap();
    let mut sim = NativeRun::start(
        &s,
        &layouts,
        (begin, end, 0.0),
        s.seed,
        SimConfig::default(),
    )
    .unwrap()
    .without_views();
    // LANES=T: also lane by lane, waiting seconds over [begin, T).
    let lanes_until: Option<f64> = std::env::var("LANES").ok().map(|x| x.parse().unwrap());
    let n_lanes = sim.engine().network().lanes.len();
    let mut lane_wait = vec![0.0; n_lanes];
    let mut native_running = Vec::new();
    while sim.time_s() < end {
        if lanes_until.is_some_and(|u| sim.time_s() < u) {
            for (l, w) in lane_wait.iter_mut().enumerate() {
                *w += sim
                    .engine()
                    .lane_vehicles(l as u32)
                    .filter(|v| v.speed_mps < 0.1)
                    .count() as f64;
            }
        }
        let t = sim.time_s();
        for (k, l) in layouts.iter().enumerate() {
            let st = program_at(&s.net.tls[l.tls.ix()], t).state.to_string();
            sim.set_state(k, &st);
        }
        sim.step().unwrap();
        if (t as i64 + 1) % 300 == 0 {
            let c = sim.engine().state_counts();
            native_running.push((t + 1.0, c.2, c.1, sim.engine().totals().teleports));
        }
    }
    let tools = SumoTools::find().unwrap();
    let dir = std::env::temp_dir().join(format!("vclight-edges-{}", std::process::id()));
    let f = vclight_sumo::scenario::write_run(&s, &dir, begin, end).unwrap();
    std::fs::write(
        dir.join("edges.add.xml"),
        format!(
            "<additional><edgeData id=\"e\" file=\"edges.xml\"/><laneData id=\"l\" file=\"lanes.xml\" begin=\"{begin}\" end=\"{}\"/></additional>\n",
            lanes_until.unwrap_or(end)
        ),
    )
    .unwrap();
    // `--additional-files` replaces the configuration's: keep the programs it names.
    let additional = if dir.join("programs.add.xml").is_file() {
        "programs.add.xml,edges.add.xml"
    } else {
        "edges.add.xml"
    };
    let st = Command::new(tools.tool("sumo"))
        .arg("-c")
        .arg(&f.config)
        .args([
            "--additional-files",
            additional,
            "--summary-output",
            "summary.xml",
        ])
        .args(["--no-warnings", "true"])
        .current_dir(&dir)
        .status()
        .unwrap();
    assert!(st.success());
    let sumo = read_edgedata(&dir.join("edges.xml")).unwrap();
    let summary = std::fs::read_to_string(dir.join("summary.xml")).unwrap();
    println!("time | running N / S | waiting to insert N / S | teleports N");
    for (t, run, pend, tel) in native_running {
        let key = format!("time=\"{t:.2}\"");
        let line = summary.lines().find(|l| l.contains(&key)).unwrap_or("");
        let get = |k: &str| {
            line.split(&format!(" {k}=\""))
                .nth(1)
                .and_then(|r| r.split('"').next())
                .unwrap_or("?")
                .to_string()
        };
        println!(
            "{t:>5} | {run:>5} / {:>5} | {pend:>5} / {:>5} | {tel}",
            get("running"),
            get("waiting")
        );
    }
    // By origin and destination: arrived, mean trip time, mean time loss.
    let (srec, _) = vclight_sumo::scenario::records(&s, &f.tripinfo).unwrap();
    let nrec = sim.records();
    // (arrived, Σ trip time, Σ time loss), native then SUMO.
    type Sums = [(usize, f64, f64); 2];
    let mut od: std::collections::BTreeMap<(String, String), Sums> = Default::default();
    for (k, recs) in [nrec, srec].iter().enumerate() {
        for (r, v) in recs.iter().zip(&s.vehicles) {
            let (Some(a), Some(i)) = (r.arrived_s, r.inserted_s) else {
                continue;
            };
            let key = (
                s.net.edges[v.route[0].ix()].id.clone(),
                s.net.edges[v.route.last().unwrap().ix()].id.clone(),
            );
            let e = &mut od.entry(key).or_default()[k];
            e.0 += 1;
            e.1 += a - i;
            e.2 += r.time_loss_s;
        }
    }
    if std::env::var("OD").is_ok() {
        println!(
            "{:>24} | {:>5} {:>5} | {:>7} {:>7} | {:>7} {:>7}",
            "from → to", "arr N", "arr S", "trip N", "trip S", "loss N", "loss S"
        );
        for ((a, b), [n, m]) in &od {
            let mean = |x: &(usize, f64, f64), y: f64| if x.0 > 0 { y / x.0 as f64 } else { 0.0 };
            println!(
                "{:>24} | {:>5} {:>5} | {:>7.1} {:>7.1} | {:>7.1} {:>7.1}",
                format!("{a} → {b}"),
                n.0,
                m.0,
                mean(n, n.1),
                mean(m, m.1),
                mean(n, n.2),
                mean(m, m.2)
            );
        }
    }
    let (_, imp) = vclight_sim::network::Network::from_net(&s.net).unwrap();
    let mut out = Vec::new();
    for (i, &m) in imp.edge_of.iter().enumerate() {
        let n = sim.engine().edge_stats()[i];
        let id = &s.net.edges[m.ix()].id;
        let d = sumo.get(id).cloned().unwrap_or_default();
        out.push((n.waiting_s - d.waiting_time, id.clone(), n, d));
    }
    out.sort_by(|a, b| b.0.abs().total_cmp(&a.0.abs()));
    println!(
        "{:>18} | {:>6} {:>6} | {:>6} {:>6} | {:>8} {:>8}",
        "edge", "ent N", "ent S", "left N", "left S", "wait N", "wait S"
    );
    for (_, id, n, d) in out.iter().take(rows) {
        println!(
            "{id:>18} | {:>6} {:>6.0} | {:>6} {:>6.0} | {:>8.0} {:>8.0}",
            n.entered, d.entered, n.left, d.left, n.waiting_s, d.waiting_time
        );
    }
    if lanes_until.is_some() {
        let text = std::fs::read_to_string(dir.join("lanes.xml")).unwrap();
        let mut sumo_lane = std::collections::HashMap::new();
        for line in text
            .lines()
            .filter(|l| l.trim_start().starts_with("<lane "))
        {
            let get = |k: &str| {
                line.split(&format!(" {k}=\""))
                    .nth(1)
                    .and_then(|r| r.split('"').next())
                    .unwrap_or("0")
                    .to_string()
            };
            sumo_lane.insert(get("id"), get("waitingTime").parse::<f64>().unwrap_or(0.0));
        }
        let mut rows_l = Vec::new();
        for (ml, sl) in imp.lane.iter().enumerate() {
            if let Some(sl) = sl {
                let id = &s.net.lanes[ml].id;
                let w = sumo_lane.get(id).copied().unwrap_or(0.0);
                rows_l.push((
                    lane_wait[*sl as usize] - w,
                    id.clone(),
                    lane_wait[*sl as usize],
                    w,
                ));
            }
        }
        rows_l.sort_by(|a, b| b.0.abs().total_cmp(&a.0.abs()));
        println!("{:>20} | {:>8} {:>8}", "lane", "wait N", "wait S");
        for (_, id, n, w) in rows_l.iter().take(rows) {
            println!("{id:>20} | {n:>8.0} {w:>8.0}");
        }
    }
    if std::env::var("KEEP").is_err() {
        let _ = std::fs::remove_dir_all(&dir);
    } else {
        println!("files in {}", dir.display());
    }
}
