//! What a run starts from: the shape of the model's input and output, a fresh agent or
//! the `--init` model, and the check that a model takes the state a run feeds it.

use super::*;

/// The agent and normaliser a fresh run starts from: freshly initialised from the
/// run's seed, or with `init` the trained model in that folder — its weights, its
/// optimiser's state (and a DQN's replay) and its normaliser, which keeps adapting —
/// so a natively trained model can be fine-tuned, in SUMO say. The model must be of
/// the run's algorithm and state shape (partition); otherwise an [`Error::Input`]
/// naming the difference.
pub fn initial_agent(cfg: &TrainConfig) -> Result<(Agent, Normaliser)> {
    initial_agent_for(cfg, &ModelShape::testbed(cfg.phase_obs))
}

/// What the networks take and give: rows, actions and side inputs per state, and the
/// junction layouts they come from (none: the testbed's node 9; several: a shared
/// model padded to the most rows and actions, NETWORKS.md §6).
#[derive(Debug, Clone, PartialEq)]
pub struct ModelShape {
    /// Input rows.
    pub lanes: usize,
    /// Actions.
    pub actions: usize,
    /// Side inputs per state (the phase features, or 0).
    pub extra: usize,
    /// The distinct layouts (a SUMO scenario's traffic lights), none for the testbed.
    pub layouts: Vec<vclight_core::layout::LayoutSignature>,
}

impl ModelShape {
    /// The testbed's: 12 rows, 8 phases.
    pub fn testbed(phase_obs: bool) -> Self {
        Self {
            lanes: vclight_core::junction::N_CONTROLLED_LANES,
            actions: vclight_core::junction::N_PHASES,
            extra: vclight_core::phase_obs::side_inputs(phase_obs),
            layouts: Vec::new(),
        }
    }

    /// A scenario junction's.
    pub fn of_layout(layout: &vclight_core::layout::JunctionLayout, phase_obs: bool) -> Self {
        Self::of_layouts(&[layout], phase_obs)
    }

    /// One shared model's over junctions `layouts` (at least one): the most rows and
    /// actions among them, each distinct layout (rows and actions; the first light of
    /// each names it) recorded once.
    pub fn of_layouts(layouts: &[&vclight_core::layout::JunctionLayout], phase_obs: bool) -> Self {
        let mut distinct: Vec<vclight_core::layout::LayoutSignature> = Vec::new();
        for l in layouts {
            let s = l.signature();
            if !distinct.iter().any(|d| d.check(&s).is_ok()) {
                distinct.push(s);
            }
        }
        let actions = layouts.iter().map(|l| l.actions.len()).max().unwrap_or(0);
        Self {
            lanes: layouts.iter().map(|l| l.rows.len()).max().unwrap_or(0),
            actions,
            extra: if phase_obs {
                vclight_core::phase_obs::n_phase_features(actions)
            } else {
                0
            },
            layouts: distinct,
        }
    }
}

/// [`initial_agent`] for networks of `shape`.
pub fn initial_agent_for(cfg: &TrainConfig, shape: &ModelShape) -> Result<(Agent, Normaliser)> {
    let (lanes, actions, extra) = (shape.lanes, shape.actions, shape.extra);
    let cells = cfg.env.partition.n_cells();
    let Some(dir) = &cfg.init else {
        let init = train_seed(cfg.seed, 2, 0);
        let agent = match cfg.algo {
            Algo::Ppo => Agent::Ppo(PpoAgent::with_actions(
                cfg.ppo, lanes, cells, extra, actions, init,
            )?),
            Algo::Dqn => Agent::Dqn(DqnAgent::with_actions(
                cfg.dqn, lanes, cells, extra, actions, init,
            )?),
        };
        return Ok((agent, Normaliser::for_features(cfg.env.partition.features)));
    };
    let ck = crate::checkpoint_dir(dir);
    let (agent, meta) = checkpoint::load(&ck)
        .map_err(|e| Error::Input(format!("--init {}: {}", dir.display(), crate::chain(&e))))?;
    let refuse = |what: String| Error::Input(format!("--init {}: {what}", dir.display()));
    if meta.algo != cfg.algo {
        return Err(refuse(format!(
            "the model is {} but this run trains {}",
            meta.algo, cfg.algo
        )));
    }
    if let Some(d) = state_difference(&meta, cfg, shape) {
        return Err(refuse(d));
    }
    let mut norm = meta.normaliser;
    // The historical maxima keep adapting; the physical normaliser stays fixed.
    norm.frozen = cfg.env.partition.features == vclight_core::state::Features::Physical;
    Ok((agent, norm))
}

/// How the state a model takes (`meta`) differs from the one a run feeds (`cfg`):
/// partition, shape and phase features; `None` when they agree.
pub(crate) fn state_difference(
    meta: &Meta,
    cfg: &TrainConfig,
    shape: &ModelShape,
) -> Option<String> {
    if shape.layouts.is_empty() {
        if let Some(l) = meta.layout.as_ref().or(meta.layouts.first()) {
            return Some(format!(
                "the model was trained at traffic light {:?} of a scenario, this run trains on the testbed",
                l.tls
            ));
        }
    }
    let design = |d: vclight_rl::ppo::Design| d.name();
    let theirs = meta.ppo.map_or(vclight_rl::ppo::Design::Cnn, |p| p.design);
    if meta.algo == Algo::Ppo && theirs != cfg.ppo.design {
        return Some(format!(
            "the model's networks are the {} design, this run's the {} (--design)",
            design(theirs),
            design(cfg.ppo.design)
        ));
    }
    // Each junction as the run reads it ([`crate::scenario::fit_to_model`]): in the
    // model's rows and action slots, whatever its link numbering.
    for at in &shape.layouts {
        match meta.map_layout(at) {
            Ok(map) if map.is_identity() => {}
            Ok(map) => {
                return Some(format!(
                    "{:?} maps onto the model only with its rows read as {:?} and its actions as {:?}, and this run reads them in its own order",
                    at.tls, map.rows, map.actions
                ))
            }
            Err(e) => return Some(e),
        }
    }
    if meta.actions() != shape.actions {
        return Some(format!(
            "the model chooses between {} actions, this run's junctions need {}",
            meta.actions(),
            shape.actions
        ));
    }
    let lanes = shape.lanes;
    let cells = cfg.env.partition.n_cells();
    if meta.partition != cfg.env.partition || (meta.lanes, meta.cells) != (lanes, cells) {
        return Some(format!(
            "the model's state is {} lanes × {} cells ({:?}), this run's {lanes} × {cells} ({:?})",
            meta.lanes, meta.cells, meta.partition, cfg.env.partition
        ));
    }
    let takes = |model: bool, run: bool, what: &str| {
        (model != run).then(|| {
            format!(
                "the model {} the {what}, this run {}",
                if model { "takes" } else { "does not take" },
                if run { "does" } else { "does not" }
            )
        })
    };
    takes(meta.phase_obs, cfg.phase_obs, "phase features")
        .or_else(|| takes(meta.exit_obs, cfg.exit_obs, "exit features (--exit-obs)"))
}
