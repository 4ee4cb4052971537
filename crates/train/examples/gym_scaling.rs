//! How the stepped scenario environment scales over threads: n environments stepped
//! with random actions sequentially and with rayon, decisions per second.
use rayon::prelude::*;
use std::time::Instant;
use vclight_train::gym::{ScenarioEnvConfig, SingleAgentEnv};

fn main() {
    let path = std::env::args()
        .nth(1)
        .unwrap_or("scenarios/testbed9/testbed9.sumocfg".into());
    for n in [1usize, 2, 4] {
        let mut envs: Vec<SingleAgentEnv> = (0..n)
            .map(|k| {
                let mut c = ScenarioEnvConfig::new(&path);
                c.scenario.tls = vec!["10".into()];
                let mut e = SingleAgentEnv::scenario(c, k as u64).unwrap();
                e.reset(Some(k as u64)).unwrap();
                e
            })
            .collect();
        for par in [false, true] {
            let t = Instant::now();
            let mut steps = 0;
            for i in 0..300 {
                let f = |(k, e): (usize, &mut SingleAgentEnv)| {
                    let s = e.step((i + k) % 2).unwrap();
                    if s.truncated {
                        e.reset(None).unwrap();
                    }
                };
                if par {
                    envs.par_iter_mut().enumerate().for_each(f);
                } else {
                    envs.iter_mut().enumerate().for_each(f);
                }
                steps += n;
            }
            println!(
                "n {n} parallel {par}: {:.0} steps/s",
                steps as f64 / t.elapsed().as_secs_f64()
            );
        }
    }
}
