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
    let x = t - prog.offset;
    // Whole seconds (the simulators' steps, the files' durations) in integers: the
    // same value as `rem_euclid`, whose `fmod` is a library call, once per light and
    // step.
    // (`fract` would be a library call too: the baseline target has no `roundsd`.)
    let whole = |v: f64| v.abs() < 9.0e15 && (v as i64) as f64 == v;
    let mut pos = if whole(x) && whole(cycle) && cycle > 0.0 {
        (x as i64).rem_euclid(cycle as i64) as f64
    } else {
        x.rem_euclid(cycle)
    };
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

    /// The whole-second shortcut gives what `rem_euclid` gives: before the offset
    /// (negative positions), on cycle boundaries, and with a fractional offset (which
    /// takes the `rem_euclid` path).
    #[test]
    fn whole_seconds_agree_with_rem_euclid() {
        for offset in [0.0, 17.0, 2.5, 200.0] {
            let p = prog(offset);
            for k in 0..400 {
                let t = f64::from(k);
                let pos = (t - offset).rem_euclid(57.0);
                let at = program_at(&p, t);
                let (mut i, mut rest) = (0, pos);
                while rest >= p.phases[i].duration - 1e-9 {
                    rest -= p.phases[i].duration;
                    i += 1;
                }
                assert_eq!(at.phase, i, "offset {offset}, t {t}");
                assert_eq!(
                    at.remaining_s,
                    p.phases[i].duration - rest,
                    "offset {offset}, t {t}"
                );
            }
        }
    }
}
