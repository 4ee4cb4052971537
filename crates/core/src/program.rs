//! A traffic light's own program replayed exactly (NETWORKS.md §5's `fixed` on any
//! junction): at simulation time `t` a static program is at cycle position
//! `(t − offset) mod cycle`, whatever the simulation's begin — measured in SUMO 1.28
//! (SaveTLSStates with begin 0, 37 and 100 and offset 17; a SUMO-present test checks it
//! on every step).

use vclight_net::TlLogic;

/// Where a program is at time `t`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProgramPoint<'a> {
    /// Phase index.
    pub phase: usize,
    /// Its state.
    pub state: &'a str,
    /// Seconds until the next phase starts.
    pub remaining_s: f64,
}

/// The phase of `prog` at time `t` (s). Phases of an actuated or delay-based program
/// are replayed with their `duration`s.
pub fn program_at(prog: &TlLogic, t: f64) -> ProgramPoint<'_> {
    let cycle: f64 = prog.phases.iter().map(|p| p.duration).sum();
    let mut pos = (t - prog.offset).rem_euclid(cycle);
    for (i, p) in prog.phases.iter().enumerate() {
        // A hair of tolerance: positions land on whole seconds up to rounding.
        if pos < p.duration - 1e-9 {
            return ProgramPoint {
                phase: i,
                state: &p.state,
                remaining_s: p.duration - pos,
            };
        }
        pos -= p.duration;
    }
    let last = prog.phases.len() - 1;
    ProgramPoint {
        phase: last,
        state: &prog.phases[last].state,
        remaining_s: prog.phases[last].duration,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use vclight_net::TlPhase;

    fn prog(offset: f64) -> TlLogic {
        let ph = |d: f64, s: &str| TlPhase {
            duration: d,
            state: s.into(),
            min_dur: None,
            max_dur: None,
        };
        TlLogic {
            id: "C".into(),
            kind: "static".into(),
            program_id: "x".into(),
            offset,
            phases: vec![ph(30.0, "Gr"), ph(3.0, "yr"), ph(20.0, "rG"), ph(4.0, "ry")],
            source: String::new(),
        }
    }

    /// Cycle 57 s, offset 17: at t = 104, (104 − 17) mod 57 = 30 → phase 1 starts (as
    /// SUMO showed); at t = 0, 40 → phase 2 with 13 s left; at t = 17 phase 0 starts.
    #[test]
    fn positions_by_hand() {
        let p = prog(17.0);
        assert_eq!(program_at(&p, 104.0).phase, 1);
        assert_eq!(program_at(&p, 103.0).phase, 0);
        let at0 = program_at(&p, 0.0);
        assert_eq!((at0.phase, at0.state), (2, "rG"));
        assert!((at0.remaining_s - 13.0).abs() < 1e-12);
        assert_eq!(program_at(&p, 17.0).phase, 0);
        assert_eq!(program_at(&prog(0.0), 57.0 * 3.0 + 53.0).phase, 3);
    }
}
