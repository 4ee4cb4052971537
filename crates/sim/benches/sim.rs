//! One simulated hour of the testbed at 2000 veh/h under fixed-time control.
use criterion::{criterion_group, criterion_main, Criterion};
use vclight_core::demand::{generate, DemandConfig};
use vclight_core::testbed::Testbed;
use vclight_sim::{Engine, SimConfig};

fn hour(tb: &Testbed, trips: &[vclight_core::demand::Trip]) -> u64 {
    let mut e = Engine::new(tb, trips, 1, SimConfig::default()).unwrap();
    vclight_sim::run_fixed_time(&mut e, 3600.0, |_| {});
    e.totals().vehicle_steps
}
fn bench(c: &mut Criterion) {
    let tb = Testbed::paper();
    let d = generate(
        &tb,
        &DemandConfig {
            flow_veh_h: 2000.0,
            ..Default::default()
        },
        1,
    )
    .unwrap();
    let mut g = c.benchmark_group("native");
    g.sample_size(10);
    g.bench_function("hour_2000vph_fixed", |b| b.iter(|| hour(&tb, &d.trips)));
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
