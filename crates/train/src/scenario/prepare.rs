//! A scenario loaded for training and shaped for one model: its lights' layouts, the
//! agents among them, each agent's padding to the shared shape, and the side inputs
//! (phase features, exit features, incidence) the model reads; fitted to an `--init`
//! model's row order and shape.

use super::*;

/// A scenario loaded for training: the network, the window, every light's layout (only
/// the agents' controllable), the agents' and the shared model's shape.
pub struct Prepared {
    /// The scenario as the file gives it.
    pub scenario: Scenario,
    /// Every traffic light's layout, only the agents' controllable.
    pub layouts: Vec<JunctionLayout>,
    /// The agents' indices in `layouts` (NetEnv's agent order).
    pub agents: Vec<usize>,
    /// Begin and end (s).
    pub window: (f64, f64),
    /// The shared model's shape over the agents' layouts.
    pub shape: ModelShape,
    /// Per agent, how its input fits the shape.
    pub pads: Vec<Padding>,
    /// Per agent, its phase–row incidence in the shape (the phase-scoring design's
    /// input after the side features; empty for the CNN).
    pub incidence: Vec<Vec<f32>>,
    /// Whether the phase features follow the state (what [`prepare`] was given).
    pub phase_obs: bool,
    /// Whether the exit features follow the phase features ([`with_exits`]).
    pub exit_obs: bool,
    /// The native simulator's settings (the run's [`ScenarioTraining::sim`]).
    pub sim: vclight_sim::SimConfig,
}

impl Prepared {
    /// What agent `k` of `env` (a run of this scenario) sees now, in the shared
    /// shape: its raw state padded, and its side inputs — the phase features (with
    /// `phase_obs`) padded, its exit features (with [`with_exits`]) padded, then its
    /// incidence (phase-scoring) — before normalising.
    /// Training and the gym environments both observe through it.
    pub fn input<B: vclight_core::netbackend::NetworkBackend>(
        &self,
        env: &mut NetEnv<B>,
        k: usize,
    ) -> (vclight_core::state::StateTensor, Vec<f32>) {
        let pad = self.pads[k];
        let state = pad.state(env.state(k));
        let mut side = if self.phase_obs {
            pad.phase(env.phase_features(k))
        } else {
            Vec::new()
        };
        if self.exit_obs {
            side.extend(pad.per_action(env.exit_features(k)));
        }
        if let Some(inc) = self.incidence.get(k) {
            side.extend_from_slice(inc);
        }
        (state, side)
    }
}

/// Makes `preps` ([`prepare`]'s) inputs carry the exit features after the phase
/// features (`TrainConfig::exit_obs`), the shape's side inputs grown by one per action.
pub fn with_exits(preps: &mut [Prepared]) {
    for p in preps.iter_mut() {
        p.shape.extra += p.shape.actions;
        p.exit_obs = true;
    }
}

/// Makes `preps` ([`prepare`]'s) inputs of the phase-scoring design
/// (`vclight_rl::scoring`): each agent's phase–row incidence after its side features,
/// the shape's side inputs grown by it.
pub fn with_incidence(preps: &mut [Prepared]) {
    for p in preps.iter_mut() {
        p.shape.extra += p.shape.actions * p.shape.lanes;
        p.incidence = p
            .agents
            .iter()
            .zip(&p.pads)
            .map(|(&i, pad)| {
                let l = &p.layouts[i];
                let own: Vec<usize> = (0..l.actions.len()).collect();
                pad.incidence(&l.phase_rows(), &own)
            })
            .collect();
    }
}

/// Fits the agents' junctions to the model they will be fed to (`meta`: the `--init`
/// model, or the checkpoint a run resumes):
/// - **order:** a junction whose rows map onto the model's in another order, or whose
///   actions are the model's in other slots (NETWORKS §6,
///   [`vclight_core::layout::LayoutSignature::mapping`]), gets its layout
///   [`JunctionLayout::mapped`], so the environment feeds the model its own rows and
///   takes its own action numbers;
/// - **shape:** a padded shared model keeps its shape and every layout it records,
///   when the run trains at some of them only: the junctions are padded to its rows and
///   actions, and the fine-tuned model still runs at the others.
///
/// Returns one line per junction read in another order. A junction the model does not
/// map onto is left as it is (the model's check then names the difference).
pub fn fit_to_model(
    preps: &mut [Prepared],
    meta: &vclight_rl::checkpoint::Meta,
) -> Result<Vec<String>> {
    let mut mapped = Vec::new();
    for p in preps.iter_mut() {
        for &i in &p.agents {
            let l = &p.layouts[i];
            let Ok(map) = meta.map_layout(&l.signature()) else {
                continue;
            };
            if map.is_identity() {
                continue;
            }
            mapped.push(format!(
                "{}: traffic light {:?} read in the model's order (per model row, its row {:?}; per model action, its action {:?})",
                p.scenario.path.display(),
                l.id,
                map.rows,
                map.actions
            ));
            p.layouts[i] = l.mapped(&map);
        }
    }
    let phase_obs = preps.first().is_some_and(|p| p.phase_obs);
    let mine: Vec<&JunctionLayout> = preps
        .iter()
        .flat_map(|p| p.agents.iter().map(|&i| &p.layouts[i]))
        .collect();
    let mut shape = ModelShape::of_layouts(&mine, phase_obs);
    if !meta.layouts.is_empty() {
        for l in &meta.layouts {
            if !shape.layouts.iter().any(|r| r.check(l).is_ok()) {
                shape.layouts.push(l.clone());
            }
        }
        shape.lanes = shape.lanes.max(meta.lanes);
        shape.actions = shape.actions.max(meta.actions());
        if phase_obs {
            shape.extra = vclight_core::phase_obs::n_phase_features(shape.actions);
        }
    }
    reshape(preps, &shape)?;
    Ok(mapped)
}

/// Pads every agent of `preps` to `shape`, which becomes each scenario's.
fn reshape(preps: &mut [Prepared], shape: &ModelShape) -> Result<()> {
    for p in preps.iter_mut() {
        p.pads = p
            .agents
            .iter()
            .map(|&i| {
                let l = &p.layouts[i];
                Padding::new(
                    (l.rows.len(), l.actions.len()),
                    (shape.lanes, shape.actions),
                )
            })
            .collect::<std::result::Result<_, _>>()
            .map_err(Error::Other)?;
        p.shape = shape.clone();
    }
    Ok(())
}

/// Loads `t`'s scenarios (`path`, then `also`) with sensors of range `range_m` and
/// picks the agents' lights (`--tls`, or every controllable one) for one model with the
/// phase features or not, shaped over every agent of every scenario; a missing file, a
/// bad window, an unknown or uncontrollable light are [`Error::Input`]s naming the
/// problem.
pub fn prepare(t: &ScenarioTraining, range_m: f64, phase_obs: bool) -> Result<Vec<Prepared>> {
    let mut preps = t
        .paths()
        .map(|p| load(p, t, range_m))
        .collect::<Result<Vec<_>>>()?;
    let mine: Vec<&JunctionLayout> = preps
        .iter()
        .flat_map(|p| p.agents.iter().map(|&i| &p.layouts[i]))
        .collect();
    let shape = ModelShape::of_layouts(&mine, phase_obs);
    for p in &mut preps {
        p.phase_obs = phase_obs;
    }
    reshape(&mut preps, &shape)?;
    Ok(preps)
}

/// One scenario of `t`, its shape and padding still to be set.
fn load(path: &Path, t: &ScenarioTraining, range_m: f64) -> Result<Prepared> {
    let s = Scenario::load(path).map_err(|e| Error::Input(e.to_string()))?;
    let (begin, end) = s.window(t.begin, t.end).map_err(Error::Input)?;
    let cfg = LayoutConfig::from_names(None, range_m, false).map_err(Error::Input)?;
    let mut layouts = JunctionLayout::all_ranged(&s.net, &cfg, &Default::default(), &t.ranges)
        .map_err(|e| Error::Input(format!("{}: {e}", path.display())))?;
    JunctionLayout::select(&mut layouts, &t.tls).map_err(Error::Input)?;
    let agents: Vec<usize> = (0..layouts.len())
        .filter(|&i| layouts[i].controllable)
        .collect();
    if agents.is_empty() {
        return Err(Error::Input(format!(
            "{}: no controllable traffic light to train at",
            path.display()
        )));
    }
    Ok(Prepared {
        scenario: s,
        layouts,
        agents,
        window: (begin, end),
        shape: ModelShape::of_layouts(&[], false),
        pads: Vec::new(),
        incidence: Vec::new(),
        phase_obs: false,
        exit_obs: false,
        sim: t.sim,
    })
}
