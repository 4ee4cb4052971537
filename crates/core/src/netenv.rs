//! The signal-control environment over many junctions (NETWORKS.md §4): every
//! controllable traffic light an agent with its own next decision time.
//!
//! A decision picks one of the agent's actions; the guard turns it into a plan (a
//! switch: minimum-green hold, yellow, all-red, then `green_s`; re-choosing the running
//! action extends it by `green_s`, no yellow), which the agent's light then shows
//! second by second. [`NetEnv::step`] takes the actions of the agents due, runs the
//! network to the next second at which at least one agent is due, and returns for each
//! agent due then its reward since its last decision (NETWORKS §4's rewards over its
//! scoring lanes); [`NetEnv::state`] is an agent's VCL tensor (its rows, its
//! partition, occupancy over the road its sensors cover). Lights that are not agents
//! replay their programs.

use crate::guard::{ActionSet, GuardConfig, GuardError, LinkSchedule, PhaseGuard};
use crate::layout::JunctionLayout;
use crate::netbackend::{NetStep, NetworkBackend, TlsView};
use crate::partition::{Partition, PartitionError, PartitionSpec};
use crate::program::program_at;
use crate::reward::RewardConfig;
use crate::rewards::{score, JunctionSample, RewardMemory, RewardSpec};
use crate::state::{encode_row_covered, StateTensor};
use serde::{Deserialize, Serialize};
use thiserror::Error;
use vclight_net::Scenario;

/// Settings of the environment.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct NetEnvConfig {
    /// Green of a decision (s).
    pub green_s: f64,
    /// The guard.
    pub guard: GuardConfig,
    /// The reward.
    pub reward: RewardSpec,
    /// The paper reward's constants.
    pub reward_constants: RewardConfig,
    /// The partition along each row, built over each light's own sensor range
    /// ([`JunctionLayout::range_m`]): junctions whose sensors differ share one model,
    /// the paper's transfer property across junctions.
    pub partition: PartitionSpec,
}

impl Default for NetEnvConfig {
    fn default() -> Self {
        Self {
            green_s: 15.0,
            guard: GuardConfig::default(),
            reward: RewardSpec::paper(),
            reward_constants: RewardConfig::default(),
            partition: PartitionSpec::default(),
        }
    }
}

/// A failed environment operation.
#[derive(Debug, Error)]
pub enum NetEnvError<E: std::error::Error + 'static> {
    /// The backend failed.
    #[error(transparent)]
    Backend(E),
    /// A bad setting, partition or action set.
    #[error("{0}")]
    Guard(#[from] GuardError),
    /// The partition does not fit the range.
    #[error("{0}")]
    Partition(#[from] PartitionError),
    /// An action for an agent that is not due, or out of range.
    #[error("agent {agent}: {message}")]
    BadAction {
        /// The agent.
        agent: usize,
        /// What is wrong.
        message: String,
    },
}

/// One agent's outcome at its decision time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AgentStep {
    /// The agent (index into [`NetEnv::agents`]).
    pub agent: usize,
    /// Reward since its last decision.
    pub reward: f64,
    /// Whether the run has ended.
    pub done: bool,
}

struct Agent {
    layout: usize,
    actions: ActionSet,
    schedule: LinkSchedule,
    next_s: f64,
    memory: RewardMemory,
    encoder: LayoutEncoder,
    /// Vehicles that left its scoring lanes into the junction since its last reward.
    crossed: usize,
}

/// A junction's VCL state from what its sensors see: the one encoder of a layout's
/// rows, which the environment, the learned controller on a scenario and the
/// deployment of a site all run. Holds the partition and, per row, the road each cell
/// covers ([`JunctionLayout::coverage`]).
#[derive(Debug, Clone, PartialEq)]
pub struct LayoutEncoder {
    partition: Partition,
    coverage: Vec<Vec<f64>>,
}

impl LayoutEncoder {
    /// The encoder of `layout`'s rows under `partition`.
    pub fn new(layout: &JunctionLayout, partition: Partition) -> Self {
        let coverage = (0..layout.rows.len())
            .map(|r| layout.coverage(r, &partition))
            .collect();
        Self {
            partition,
            coverage,
        }
    }

    /// The partition along each row.
    pub fn partition(&self) -> &Partition {
        &self.partition
    }

    /// The raw state `[3, rows, cells]` of the detections on each row (distance to
    /// the row's stop line along the road; a missing row reads as empty).
    pub fn encode(&self, rows: &[Vec<crate::state::Detection>]) -> StateTensor {
        let n = self.coverage.len();
        let mut t = StateTensor::zeros(n, self.partition.n_cells());
        for (r, cover) in self.coverage.iter().enumerate() {
            let dets = rows.get(r).map(Vec::as_slice).unwrap_or(&[]);
            encode_row_covered(&mut t, r, dets, &self.partition, cover);
        }
        t
    }
}

/// The environment.
pub struct NetEnv<B: NetworkBackend> {
    backend: B,
    /// Per layout, the program a light that is not an agent replays.
    programs: Vec<Option<vclight_net::TlLogic>>,
    layouts: Vec<JunctionLayout>,
    agents: Vec<Agent>,
    guard: PhaseGuard,
    cfg: NetEnvConfig,
    last: NetStep,
    shown: Vec<String>,
    end_s: f64,
    /// Scheduled departures of the run's vehicles, ascending.
    departs: Vec<f64>,
    /// Vehicles arrived since the start.
    arrived: usize,
}

impl<B: NetworkBackend> NetEnv<B> {
    /// An environment over a started `backend` running `scenario` with `layouts` (in
    /// the backend's order) until `end_s`.
    pub fn new(
        backend: B,
        scenario: &Scenario,
        layouts: &[JunctionLayout],
        cfg: NetEnvConfig,
        end_s: f64,
    ) -> Result<Self, NetEnvError<B::Error>> {
        let guard = PhaseGuard::new(cfg.guard)?;
        let now = backend.time_s();
        // The vehicles the run inserts, by scheduled departure: the network reward's
        // count of vehicles still to arrive includes those waiting to enter.
        let mut departs: Vec<f64> = scenario
            .vehicles
            .iter()
            .map(|v| v.depart)
            .filter(|&d| d >= now - 1e-9 && d < end_s)
            .collect();
        departs.sort_by(f64::total_cmp);
        let mut agents = Vec::new();
        for (i, l) in layouts.iter().enumerate() {
            if !l.controllable {
                continue;
            }
            agents.push(Agent {
                layout: i,
                actions: ActionSet::new(&l.actions)?,
                schedule: LinkSchedule::default(),
                next_s: now,
                memory: RewardMemory::default(),
                crossed: 0,
                encoder: LayoutEncoder::new(l, cfg.partition.build(l.range_m)?),
            });
        }
        let programs = layouts
            .iter()
            .map(|l| (!l.controllable).then(|| scenario.net.tls[l.tls.ix()].clone()))
            .collect();
        Ok(Self {
            backend,
            programs,
            layouts: layouts.to_vec(),
            agents,
            guard,
            cfg,
            last: NetStep {
                tls: vec![TlsView::default(); layouts.len()],
                ..Default::default()
            },
            shown: vec![String::new(); layouts.len()],
            end_s,
            departs,
            arrived: 0,
        })
    }

    /// The agents' traffic-light ids, in agent order.
    pub fn agents(&self) -> Vec<&str> {
        self.agents
            .iter()
            .map(|a| self.layouts[a.layout].id.as_str())
            .collect()
    }

    /// Agent `k`'s number of actions.
    pub fn n_actions(&self, k: usize) -> usize {
        self.agents[k].actions.len()
    }

    /// Agent `k`'s layout.
    pub fn layout(&self, k: usize) -> &JunctionLayout {
        &self.layouts[self.agents[k].layout]
    }

    /// The agents due for a decision now.
    pub fn due(&self) -> Vec<usize> {
        let t = self.backend.time_s();
        (0..self.agents.len())
            .filter(|&k| self.agents[k].next_s <= t + 1e-9)
            .collect()
    }

    /// Simulation time (s).
    pub fn time_s(&self) -> f64 {
        self.backend.time_s()
    }

    /// Whether the run has reached its end.
    pub fn done(&self) -> bool {
        self.backend.time_s() >= self.end_s - 1e-9
    }

    /// Agent `k`'s state: `[3, rows, cells]`, raw (not normalised).
    pub fn state(&self, k: usize) -> StateTensor {
        let a = &self.agents[k];
        a.encoder.encode(&self.last.tls[a.layout].rows)
    }

    /// Agent `k`'s phase features now ([`crate::phase_obs::link_phase_features`]).
    pub fn phase_features(&mut self, k: usize) -> Vec<f32> {
        let t = self.backend.time_s();
        let a = &mut self.agents[k];
        let mut out = Vec::new();
        crate::phase_obs::link_phase_features(&a.actions, a.schedule.running_at(t), &mut out);
        out
    }

    /// What a controller at agent `k` sees now ([`crate::netcontrol::LinkView`]: the
    /// latest observation of its light, its running action), as the run loop of
    /// [`crate::netcontrol::run`] shows it: so a controller's decision can be checked
    /// against the environment's observation of the same moment.
    pub fn view(&mut self, k: usize) -> crate::netcontrol::LinkView<'_> {
        let t = self.backend.time_s();
        let a = &mut self.agents[k];
        crate::netcontrol::LinkView {
            time_s: t,
            layout: &self.layouts[a.layout],
            view: &self.last.tls[a.layout],
            running: a.schedule.running_at(t),
        }
    }

    /// Agent `k`'s exit features now ([`crate::phase_obs::exit_features`]), from the
    /// latest observation of its links' exit lanes.
    pub fn exit_features(&self, k: usize) -> Vec<f32> {
        let a = &self.agents[k];
        let layout = &self.layouts[a.layout];
        let mut out = Vec::with_capacity(a.actions.len());
        crate::phase_obs::exit_features(
            &a.actions,
            &layout.link_exit_m,
            &self.last.tls[a.layout].link_out_vehicles,
            &mut out,
        );
        out
    }

    /// The latest observation.
    pub fn last(&self) -> &NetStep {
        &self.last
    }

    /// The backend (for its metrics at the end).
    pub fn into_backend(self) -> B {
        self.backend
    }

    /// Applies the actions `(agent, action)` of the agents due, runs to the next time
    /// an agent is due (or the end), and returns the outcome of every agent due then.
    pub fn step(
        &mut self,
        actions: &[(usize, usize)],
    ) -> Result<Vec<AgentStep>, NetEnvError<B::Error>> {
        let t = self.backend.time_s();
        for &(k, a) in actions {
            let ag = self
                .agents
                .get_mut(k)
                .ok_or_else(|| NetEnvError::BadAction {
                    agent: k,
                    message: "no such agent".into(),
                })?;
            if ag.next_s > t + 1e-9 {
                return Err(NetEnvError::BadAction {
                    agent: k,
                    message: format!("not due until {} s (now {t} s)", ag.next_s),
                });
            }
            if a >= ag.actions.len() {
                return Err(NetEnvError::BadAction {
                    agent: k,
                    message: format!("action {a} of {}", ag.actions.len()),
                });
            }
            let plan = ag
                .schedule
                .decide(&self.guard, &ag.actions, t, a, self.cfg.green_s)?;
            ag.next_s = t + plan.duration_s();
        }
        if let Some(k) = self.due().first() {
            return Err(NetEnvError::BadAction {
                agent: *k,
                message: "is due but got no action".into(),
            });
        }
        loop {
            self.one_second()?;
            let due = self.due();
            if !due.is_empty() || self.done() {
                let done = self.done();
                let who: Vec<usize> = if done {
                    (0..self.agents.len()).collect()
                } else {
                    due
                };
                let network = self.in_network();
                return Ok(who
                    .into_iter()
                    .map(|k| {
                        let a = &mut self.agents[k];
                        let view = &self.last.tls[a.layout];
                        let sample = JunctionSample {
                            incoming: &view.scored,
                            outgoing: view.outgoing,
                            paper: None,
                            crossed: std::mem::take(&mut a.crossed),
                            network,
                        };
                        AgentStep {
                            agent: k,
                            reward: score(
                                &self.cfg.reward,
                                &self.cfg.reward_constants,
                                &sample,
                                &mut a.memory,
                            ),
                            done,
                        }
                    })
                    .collect());
            }
        }
    }

    /// Shows every light's state for one second.
    fn one_second(&mut self) -> Result<(), NetEnvError<B::Error>> {
        let t = self.backend.time_s();
        let mut agent_of = vec![None; self.layouts.len()];
        for (k, a) in self.agents.iter().enumerate() {
            agent_of[a.layout] = Some(k);
        }
        for (i, agent) in agent_of.into_iter().enumerate() {
            let state = match agent {
                None => {
                    let prog = self.programs[i].as_ref().expect("a light that is no agent");
                    program_at(prog, t).state.to_string()
                }
                Some(k) => self.agents[k].schedule.show(t),
            };
            if state != self.shown[i] {
                self.backend.set_state(i, &state);
                self.shown[i] = state;
            }
        }
        self.last = self.backend.step().map_err(NetEnvError::Backend)?;
        self.arrived += self.last.arrived;
        for a in &mut self.agents {
            a.crossed += self.last.tls[a.layout].crossed_waiting.len();
        }
        Ok(())
    }

    /// The vehicles on the network or waiting to enter it now: those scheduled to
    /// depart before now that have not arrived (the `network` reward's count, as the
    /// testbed's environment counts it).
    fn in_network(&self) -> usize {
        let t = self.backend.time_s();
        let scheduled = self.departs.partition_point(|&d| d < t - 1e-9);
        scheduled.saturating_sub(self.arrived)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::layout::LayoutConfig;
    use std::path::Path;

    /// A backend that shows nothing and records what it was told; `counting`: its light
    /// 0 sends 2 vehicles into the junction every second, and one vehicle arrives every
    /// 4 s.
    struct Fake {
        t: f64,
        lights: usize,
        told: Vec<(f64, usize, String)>,
        counting: bool,
    }

    impl Fake {
        fn new(lights: usize, counting: bool) -> Self {
            Self {
                t: 0.0,
                lights,
                told: Vec::new(),
                counting,
            }
        }
    }

    /// The T junction's scenario and layouts.
    fn tjunction() -> (Scenario, Vec<JunctionLayout>) {
        let s = Scenario::load(
            &Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("../../scenarios/tjunction/tjunction.sumocfg"),
        )
        .unwrap();
        let layouts =
            JunctionLayout::all(&s.net, &LayoutConfig::default(), &Default::default()).unwrap();
        (s, layouts)
    }

    impl NetworkBackend for Fake {
        type Error = std::io::Error;
        fn time_s(&self) -> f64 {
            self.t
        }
        fn set_state(&mut self, k: usize, state: &str) {
            self.told.push((self.t, k, state.to_string()));
        }
        fn step(&mut self) -> Result<NetStep, std::io::Error> {
            self.t += 1.0;
            let mut tls = vec![TlsView::default(); self.lights];
            if self.counting {
                tls[0].crossed_waiting = vec![0.0, 3.0];
            }
            Ok(NetStep {
                time_s: self.t,
                tls,
                arrived: usize::from(self.counting && (self.t as u64).is_multiple_of(4)),
                ..Default::default()
            })
        }
    }

    /// The T junction, green 15 s, guard defaults (min green 5, yellow 3): decide 0 at
    /// t = 0 (green 15 → due at 15); 0 again (extension, due at 30); 1 (yellow 3 + 15,
    /// due at 48). States by hand: GGgrrGGG from 0, yyyrrGyy at 30, rrrGGGrr at 33.
    #[test]
    fn decision_times_and_states_by_hand() {
        let (s, layouts) = tjunction();
        let fake = Fake::new(1, false);
        let mut env = NetEnv::new(fake, &s, &layouts, NetEnvConfig::default(), 100.0).unwrap();
        assert_eq!(env.agents(), ["C"]);
        assert_eq!(env.due(), [0]);
        assert_eq!(env.state(0).lanes, 5);
        let out = env.step(&[(0, 0)]).unwrap();
        assert_eq!((env.time_s(), out.len(), out[0].done), (15.0, 1, false));
        // The paper reward of an empty junction: +0.2.
        assert!((out[0].reward - 0.2).abs() < 1e-12);
        env.step(&[(0, 0)]).unwrap();
        assert_eq!(env.time_s(), 30.0);
        env.step(&[(0, 1)]).unwrap();
        assert_eq!(env.time_s(), 48.0);
        // Not due: refused.
        assert!(env.step(&[]).is_err());
        let told = env.into_backend().told;
        assert_eq!(
            told,
            [
                (0.0, 0, "GGgrrGGG".to_string()),
                (30.0, 0, "yyyrrGyy".to_string()),
                (33.0, 0, "rrrGGGrr".to_string()),
            ]
        );
    }

    /// The throughput and network rewards at a scenario's light, by hand. The T
    /// junction's trips depart every 3 s from 0; decisions every 15 s. Over [0, 15):
    /// 2 × 15 = 30 vehicles crossed; 5 departures before 15 s (0, 3, 6, 9, 12), 3
    /// arrivals (at 4, 8, 12 s): 2 vehicles in the network, reward −2 / 100. Over
    /// [15, 30): 30 crossed again (the count restarts); 10 departures, 7 arrivals: −0.03.
    #[test]
    fn throughput_and_network_rewards_by_hand() {
        let (s, layouts) = tjunction();
        for (name, first, second) in [("throughput", 30.0, 30.0), ("network", -0.02, -0.03)] {
            let cfg = NetEnvConfig {
                reward: RewardSpec::parse(name).unwrap(),
                ..Default::default()
            };
            let mut env = NetEnv::new(Fake::new(1, true), &s, &layouts, cfg, 100.0).unwrap();
            let r1 = env.step(&[(0, 0)]).unwrap()[0].reward;
            let r2 = env.step(&[(0, 0)]).unwrap()[0].reward;
            assert_eq!(env.time_s(), 30.0);
            assert!((r1 - first).abs() < 1e-12, "{name}: {r1}");
            assert!((r2 - second).abs() < 1e-12, "{name}: {r2}");
        }
    }

    /// Each agent's partition is built over its own light's range: the T junction's
    /// light with 200 m sensors has a VCL partition ending at 200 m, the same cell
    /// count as at the default 500 m, and a range too short for the partition (10 VCL
    /// cells need 7 + 2·7·… > 50 m) is refused naming the partition.
    #[test]
    fn each_agent_partitions_its_own_range() {
        let (s, far) = tjunction();
        let ranged = |r: f64| {
            let ranges = [("C".to_string(), r)].into_iter().collect();
            JunctionLayout::all_ranged(
                &s.net,
                &LayoutConfig::default(),
                &Default::default(),
                &ranges,
            )
            .unwrap()
        };
        let env_of = |layouts: &[JunctionLayout]| {
            NetEnv::new(
                Fake::new(1, false),
                &s,
                layouts,
                NetEnvConfig::default(),
                100.0,
            )
        };
        let near = ranged(200.0);
        assert_eq!(near[0].range_m, 200.0);
        let env = env_of(&near).unwrap();
        let p = env.agents[0].encoder.partition();
        assert_eq!((p.range_m(), p.n_cells()), (200.0, 10));
        assert_eq!(p.cell_bounds(9).1, 200.0);
        assert_eq!(
            env_of(&far).unwrap().agents[0]
                .encoder
                .partition()
                .range_m(),
            500.0
        );
        assert!(env_of(&ranged(50.0)).is_err());
    }
}
