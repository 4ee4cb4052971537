//! One simulated hour of the testbed at 2000 veh/h under fixed-time control.
use criterion::{criterion_group, criterion_main, Criterion};
use vclight_core::control::{steps_of, FixedTime};
use vclight_core::demand::{generate, DemandConfig};
use vclight_core::guard::PhaseGuard;
use vclight_core::junction::lane_signals;
use vclight_core::testbed::Testbed;
use vclight_sim::{Engine, SimConfig};

fn hour(tb: &Testbed, trips: &[vclight_core::demand::Trip]) -> u64 {
    let mut e = Engine::new(tb, trips, 1, SimConfig::default()).unwrap();
    let mut ctl = FixedTime::paper(PhaseGuard::new(Default::default()).unwrap());
    while e.time() < 3600.0 {
        let plan = ctl.next_plan().unwrap();
        for iv in &plan.intervals {
            e.set_signals(&lane_signals(&iv.signals));
            for _ in 0..steps_of(iv.duration_s) {
                e.step();
            }
        }
    }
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
