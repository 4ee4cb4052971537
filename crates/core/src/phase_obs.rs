//! The signal's own state as features beside the VCL tensor (issue 15's observation):
//! which phase is green (one-hot), for how long, and how long ago each phase was last
//! served. The paper's state has none of this, so its agent cannot see what a switch
//! costs (a yellow and the minimum green) or that a movement has waited long; sumo-rl
//! and RESCO feed the phase one-hot and the minimum-green flag for the same reason.
//!
//! For `n` phases the features are `2n + 1` values in `[0, 1]`, in this order:
//! - `n`: the one-hot of the phase now green (all 0 before the first green, and during
//!   a yellow or all-red of a switch, the next phase counts as green once its green
//!   starts);
//! - 1: its elapsed green / 60 s (the comparison guard's maximum green), clipped to 1;
//! - `n`: per phase, seconds since it was last green / 120 s (the comparison guard's
//!   maximum red), clipped to 1; 0 for the phase now green.
//!
//! Fixed scales, not fitted ones, so the features mean the same under any guard and
//! range. The networks take them after the flatten, beside the convolutions' features
//! (`vclight_rl::nets`).

use crate::guard::Running;

/// The elapsed green that reads as 1 (s).
pub const ELAPSED_SCALE_S: f64 = 60.0;

/// The time since a phase was served that reads as 1 (s).
pub const SINCE_SERVED_SCALE_S: f64 = 120.0;

/// Number of features for `phases` phases.
pub fn n_phase_features(phases: usize) -> usize {
    2 * phases + 1
}

/// Side inputs per state a testbed model takes: the phase features of its 8 phases
/// when it was trained with them (`phase_obs`), else none.
pub fn side_inputs(phase_obs: bool) -> usize {
    if phase_obs {
        n_phase_features(crate::junction::N_PHASES)
    } else {
        0
    }
}

/// The features of a signal whose running phase is `running` and whose phases were
/// each last green `since_served_s[p]` seconds ago, appended to `out`.
pub fn phase_features(running: Option<Running>, since_served_s: &[f64], out: &mut Vec<f32>) {
    let n = since_served_s.len();
    let green = running.map(|r| r.phase.index());
    out.extend((0..n).map(|p| if green == Some(p) { 1.0 } else { 0.0 }));
    let elapsed = running.map_or(0.0, |r| r.green_elapsed_s);
    out.push((elapsed / ELAPSED_SCALE_S).clamp(0.0, 1.0) as f32);
    out.extend(since_served_s.iter().enumerate().map(|(p, &s)| {
        if green == Some(p) {
            0.0
        } else {
            (s / SINCE_SERVED_SCALE_S).clamp(0.0, 1.0) as f32
        }
    }));
}

/// The features of a junction of any layout ([`crate::guard::ActionSet`]), from what
/// its guard tracks ([`crate::guard::LinkRunning`]): the running action's one-hot and
/// elapsed green, and per action the seconds since it was last served — the longest
/// red among the links it makes green (a link green in the running action reads 0).
/// `2n + 1` values for `n` actions, as [`phase_features`].
pub fn link_phase_features(
    actions: &crate::guard::ActionSet,
    running: Option<&crate::guard::LinkRunning>,
    out: &mut Vec<f32>,
) {
    let n = actions.len();
    let green = running.map(|r| r.action);
    out.extend((0..n).map(|a| if green == Some(a) { 1.0 } else { 0.0 }));
    let elapsed = running.map_or(0.0, |r| r.green_elapsed_s);
    out.push((elapsed / ELAPSED_SCALE_S).clamp(0.0, 1.0) as f32);
    let red = running.map_or(&[][..], |r| r.red_s.as_slice());
    out.extend((0..n).map(|a| {
        if green == Some(a) {
            return 0.0;
        }
        let since = actions
            .state(a)
            .iter()
            .enumerate()
            .filter(|(_, &c)| c == 'G' || c == 'g')
            .map(|(l, _)| red.get(l).copied().unwrap_or(0.0))
            .fold(0.0, f64::max);
        (since / SINCE_SERVED_SCALE_S).clamp(0.0, 1.0) as f32
    }));
}

/// Per action, how full the lanes its green links enter are: the mean, over the
/// action's green links with an exit lane (`link_exit_m[l] > 0`, its length), of the
/// vehicles on that lane × [`crate::state::JAM_SPACING_M`] / its length, clipped to 1
/// (1: a standing queue); 0 for an action without such a link. `n` values for `n`
/// actions, appended to `out`.
///
/// The exit features (`--exit-obs`): the VCL state sees only the roads into a
/// junction, so a policy cannot tell that a green would send vehicles into a lane with
/// no room left — the spillback that gridlocks a saturated network, and what
/// max-pressure avoids by counting the vehicles on each link's exit.
pub fn exit_features(
    actions: &crate::guard::ActionSet,
    link_exit_m: &[f64],
    link_out_vehicles: &[u32],
    out: &mut Vec<f32>,
) {
    out.extend((0..actions.len()).map(|a| {
        let (sum, n) = actions
            .state(a)
            .iter()
            .enumerate()
            .filter(|(_, &c)| crate::guard::green(c))
            .filter_map(|(l, _)| {
                let len = link_exit_m.get(l).copied().unwrap_or(0.0);
                (len > 0.0).then(|| {
                    let v = f64::from(link_out_vehicles.get(l).copied().unwrap_or(0));
                    (v * crate::state::JAM_SPACING_M / len).min(1.0)
                })
            })
            .fold((0.0, 0usize), |(s, n), f| (s + f, n + 1));
        if n == 0 {
            0.0
        } else {
            (sum / n as f64) as f32
        }
    }));
}

/// Seconds since each of `N` signal groups was last green, advanced interval by
/// interval: the environment keeps one per phase (the phase features) and one per
/// movement (the guard's maximum red). The deployment service, whose frames come at
/// any time, keeps the ends of the greens instead and counts to the frame's time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ServedClock<const N: usize = { crate::junction::N_PHASES }> {
    /// Per group, seconds since it was last green.
    pub since_s: [f64; N],
}

impl<const N: usize> Default for ServedClock<N> {
    fn default() -> Self {
        Self { since_s: [0.0; N] }
    }
}

impl<const N: usize> ServedClock<N> {
    /// After an interval of `duration_s` in which the groups `green` says were green.
    pub fn advance_where(&mut self, green: impl Fn(usize) -> bool, duration_s: f64) {
        for (k, s) in self.since_s.iter_mut().enumerate() {
            *s = if green(k) { 0.0 } else { *s + duration_s };
        }
    }

    /// After an interval of `duration_s` in which group `green` (if any) was green.
    pub fn advance(&mut self, green: Option<usize>, duration_s: f64) {
        self.advance_where(|k| Some(k) == green, duration_s);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::junction::Phase;

    /// The T junction's two actions (links 0–7): action 0 `GGgrrGGG`, action 1
    /// `rrrGGGrr`. Action 1 green for 15 s; the guard's red times: links 0,1,2,6,7 red
    /// 18 s (15 s green + 3 s yellow), links 3,4 0 s, link 5 (green in both) 0 s. By
    /// hand: one-hot [0, 1]; 15 / 60 = 0.25; action 0 served 18 / 120 = 0.15 ago (the
    /// longest red of its links), action 1 running → 0.
    #[test]
    fn link_features_by_hand() {
        let actions = crate::guard::ActionSet::new(&["GGgrrGGG", "rrrGGGrr"]).unwrap();
        let running = crate::guard::LinkRunning {
            action: 1,
            green_elapsed_s: 15.0,
            red_s: vec![18.0, 18.0, 18.0, 0.0, 0.0, 0.0, 18.0, 18.0],
        };
        let mut out = Vec::new();
        link_phase_features(&actions, Some(&running), &mut out);
        assert_eq!(out.len(), n_phase_features(2));
        let want = [0.0, 1.0, 0.25, 0.15, 0.0];
        for (a, b) in out.iter().zip(want) {
            assert!((a - b).abs() < 1e-6, "{out:?}");
        }
        // Before the first decision: nothing green, nothing tracked.
        out.clear();
        link_phase_features(&actions, None, &mut out);
        assert_eq!(out, [0.0; 5]);
    }

    /// The T junction's two actions; exits (m) 100, 100, 50, 75, 100, 50, 100 and none
    /// for link 7; vehicles on them 4, 2, 10, 0, 5, 1, 8, 3. By hand, × 7.5 m / length:
    /// link 0 0.3, 1 0.15, 2 1.5 → 1, 3 0, 4 0.375, 5 0.15, 6 0.6, 7 skipped (no exit).
    /// Action 0 (links 0, 1, 2, 5, 6, 7): (0.3 + 0.15 + 1 + 0.15 + 0.6) / 5 = 0.44.
    /// Action 1 (links 3, 4, 5): (0 + 0.375 + 0.15) / 3 = 0.175.
    #[test]
    fn exit_features_by_hand() {
        let actions = crate::guard::ActionSet::new(&["GGgrrGGG", "rrrGGGrr"]).unwrap();
        let exits = [100.0, 100.0, 50.0, 75.0, 100.0, 50.0, 100.0, 0.0];
        let vehicles = [4, 2, 10, 0, 5, 1, 8, 3];
        let mut out = Vec::new();
        exit_features(&actions, &exits, &vehicles, &mut out);
        assert_eq!(out.len(), 2);
        assert!((out[0] - 0.44).abs() < 1e-6, "{out:?}");
        assert!((out[1] - 0.175).abs() < 1e-6, "{out:?}");
        // No vehicles, or no exits known (a site file's layout): all 0.
        out.clear();
        exit_features(&actions, &exits, &[0; 8], &mut out);
        exit_features(&actions, &[], &vehicles, &mut out);
        assert_eq!(out, [0.0; 4]);
    }

    /// Phase 2 green for 30 s; phase 0 last green 60 s ago, phase 5 300 s ago, the
    /// rest 0 s: one-hot at 2; 30 / 60 = 0.5; since-served 60 / 120 = 0.5 at 0, 0 at 2
    /// (green), 300 / 120 clipped to 1 at 5.
    #[test]
    fn features_by_hand() {
        let mut since = [0.0; 8];
        since[0] = 60.0;
        since[5] = 300.0;
        since[2] = 45.0;
        let r = Running {
            phase: Phase::new(2).unwrap(),
            green_elapsed_s: 30.0,
        };
        let mut out = Vec::new();
        phase_features(Some(r), &since, &mut out);
        assert_eq!(out.len(), n_phase_features(8));
        assert_eq!(&out[..8], &[0., 0., 1., 0., 0., 0., 0., 0.]);
        assert_eq!(out[8], 0.5);
        assert_eq!(&out[9..], &[0.5, 0., 0., 0., 0., 1., 0., 0.]);
        // Before the first green: no one-hot, no elapsed green.
        out.clear();
        phase_features(None, &since, &mut out);
        assert!(out[..9].iter().all(|&x| x == 0.0));
        assert_eq!(out[11], 45.0 / 120.0);
        // The clock: a 3 s yellow (no green), then 10 s of phase 4.
        let mut c: ServedClock = ServedClock { since_s: since };
        c.advance(None, 3.0);
        c.advance(Some(4), 10.0);
        assert_eq!(c.since_s[0], 73.0);
        assert_eq!(c.since_s[4], 0.0);
    }
}
