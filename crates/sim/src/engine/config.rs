//! The native simulator's behaviour parameters: SUMO's defaults and SUMO's own junction
//! rules, each a switch whose other setting is the native model before that rule was
//! ported (each measured in `docs/native.md`).

use serde::{Deserialize, Serialize};

/// Behaviour parameters of the native simulator (SUMO's defaults).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SimConfig {
    /// A lane's front vehicle stuck this long (consecutive waiting) is teleported (s).
    pub time_to_teleport_s: f64,
    /// Where vehicles stop before a red or yellow signal (m before the line;
    /// SUMO's `jmStoplineGap`).
    pub stop_line_gap_m: f64,
    /// Distance from which a vehicle at a minor link can see the foes (m); farther
    /// away it approaches as if to stop (netconvert's default visibility).
    pub minor_visibility_m: f64,
    /// Gap a minor vehicle keeps to foes before and after them (s): SUMO's
    /// `jmTimegapMinor`, 1 s. (The testbed's old geometric builder, which had no
    /// internal junctions, was calibrated with 0.5 s.)
    pub gap_acceptance_s: f64,
    /// Waiting time after which a minor vehicle is fully impatient (s).
    pub time_to_impatience_s: f64,
    /// Overrides every vehicle type's driver imperfection σ (0 makes runs free of
    /// dawdling, for scripted checks); `None` keeps the types' values.
    pub sigma: Option<f64>,
    /// Overrides the speed-factor deviation (0: every vehicle drives at the limit).
    pub speed_dev: Option<f64>,
    /// Whether a link with an internal junction (SUMO's `cont`) is entered without
    /// yielding at the stop line, its vehicles then waiting inside the junction for the
    /// links that cross them there, as in SUMO; otherwise they wait at the stop line
    /// for the whole path. A vehicle inside whose light turns red or yellow clears the
    /// junction, and the links crossing it wait for it. On by default.
    pub internal_junctions: bool,
    /// Insertion as SUMO's: a vehicle departs on the lane that leads farthest along its
    /// route (`departLane="best"`), and a lane that refused a vehicle in a step refuses
    /// the later ones only, the others may still enter the edge's other lanes (SUMO's
    /// per-lane failed-insertion memory). Otherwise (the native model before SUMO's
    /// rule) it departs on any lane with a link to its next edge and a refused vehicle
    /// holds up its whole source edge. On by default.
    pub sumo_insertion: bool,
    /// SUMO's junction blocking rule: only links with foes keep the junction clear, and
    /// the room behind counts the moving vehicles that will queue on the target lane and
    /// the lane after it (see `right_of_way`). Otherwise (the native model before SUMO's rule) the
    /// target lane's room up to a (nearly) standing last vehicle. On by default.
    pub sumo_keep_clear: bool,
    /// SUMO's estimate of how long a vehicle takes to cross a junction path (its length
    /// plus the vehicle's over the mean of its arrival and leave speeds), in the gaps a
    /// minor vehicle accepts; otherwise (the native model before SUMO's rule) the time accelerating
    /// across it. On by default.
    pub sumo_leave_times: bool,
    /// SUMO's requests: a vehicle that stops at its link for its right of way (a foe, an
    /// occupied junction, no room behind) does not count as approaching for the others,
    /// and a vehicle waiting inside a junction whose light has turned still yields there
    /// as before. Otherwise (the native model before SUMO's rule)
    /// every vehicle within its look-ahead counts, and one inside whose light turned
    /// clears the junction with priority, the links crossing it waiting for it. On by default.
    pub sumo_requests: bool,
    /// SUMO's merge check (`MSLink::blockedByFoe`): a minor vehicle does not merge in
    /// front of a foe whose braking distance at the link would exceed its own
    /// (`unsafeMergeSpeeds`), the foe expected to brake for it only at its decel ×
    /// the waiting vehicle's impatience; every moving vehicle registers at its next link
    /// however far away it is. Otherwise only foes within their look-ahead count and a
    /// gap in time suffices. On by default.
    pub sumo_merges: bool,
    /// LC2013's help for a blocked strategic changer (`slowDownForBlocked`, and
    /// `informFollower`'s "let it in"): a vehicle that must change lanes soon (SUMO's
    /// urgency: the lane's free length ahead, less what queues on the target lane,
    /// below its look-ahead distance) and finds the target lane's follower too close
    /// asks the nearest vehicle behind it there to follow it, as its leader, in the
    /// next step, when that takes no more than normal braking. Otherwise a changer on a
    /// queued lane waits at the lane end for a gap that the target queue closes again.
    /// On by default.
    pub sumo_cooperation: bool,
    /// LC2013's `informLeader`, `informFollower` and lane-end reservation for a
    /// strategic changer whose change is urgent and blocked: it cannot pass a standing
    /// or slower vehicle ahead of it on the target lane, so it falls in behind it,
    /// braking smoothly (at least 7 km/h per s), and stands beside a standing queue
    /// until it moves; the target lane's vehicle beside or behind it is then asked to
    /// brake for it, or to pass; with more than one lane still to cross it keeps 40 m
    /// (to the left) or 20 m (to the right) before its lane's end free. So a left
    /// turner that finds the left-turn lane full waits beside its queue, as in SUMO,
    /// and the through vehicles ahead of it keep leaving. Otherwise it drives on to its
    /// lane's end and waits there, stopping its lane, and only a follower wholly behind
    /// it is asked to let it in ([`SimConfig::sumo_cooperation`]). Off by default: it
    /// brings the discharge example to SUMO's, but under the testbed's DQN at
    /// 2500 veh/h 7 of 10 runs gridlock natively, none in SUMO (`docs/native.md`).
    pub sumo_changer_waits: bool,
    /// SUMO's estimate for a vehicle waiting at its internal junction
    /// (`MSVehicle::planMoveInternal`, `adaptToLeader`): it arrives from the speed it
    /// plans for this step (its speed plus its acceleration), not the speed it has, and
    /// a vehicle ahead on its way caps its leave speed at the speed that follows it, so
    /// behind a leader it leaves the conflict late and every foe then counts. Otherwise
    /// it arrives from its current speed and leaves as fast as its path allows. Off by
    /// default: with it, the T junction's permitted left turn comes
    /// closer to SUMO's, the saturated 4×4 grid and testbed farther (`docs/native.md`).
    pub sumo_inside_estimate: bool,
    /// SUMO's check of a vehicle inside the junction whose light has turned
    /// (`MSLink::blockedAtTime`, `lastWasContRed`): at yellow it still yields to every
    /// foe as before; at red to the moving ones only (a foe at 0.1 m/s or less is
    /// skipped). Otherwise it clears the junction as soon as its light turns. Off by
    /// default: with [`SimConfig::sumo_inside_estimate`] it brings the
    /// T junction's permitted left turn to SUMO's, but the saturated T junction and
    /// testbed9 jam more than in SUMO (`docs/native.md`).
    pub sumo_clearing: bool,
    /// SUMO's leaders across a lane split (`MSLink::setRequestInformation`'s internal
    /// lanes from the same source lane, `getLeaderInfo`'s `sameSource`): the front
    /// vehicle of a lane follows a vehicle on another path from its lane while that
    /// vehicle's back is still on the lane, and, where the lane only splits (a turn bay
    /// beginning: paths without foes, which run side by side to their end), until its back
    /// has left that path. So a left turner standing at the start of its full bay holds
    /// the through vehicle behind it, as in SUMO. Otherwise the front vehicle sees only
    /// its own path and passes through it. Off by default: it brings
    /// rand, the spider and the testbed closer to SUMO at saturation, the arterial and
    /// testbed9 farther (`docs/native.md`).
    pub sumo_split_leaders: bool,
    /// SUMO's best lanes (`MSVehicle::updateBestLanes`, [`crate::network::Network::best_lengths`])
    /// for the departure lane and the strategic choice: a lane one lane change from the
    /// lane needed further on counts as leading as far as it, so a vehicle turning left
    /// two junctions ahead departs on the left lane (`departLane="best"`); and a vehicle
    /// whose lane leads on, but not as far as another lane of its edge, changes toward
    /// that lane when the change turns urgent (LC2013's `_wantsChange`: the length its
    /// lane leads, less its position and what stands on the best lane and the lane that
    /// continues it, per lane to cross, below its look-ahead distance) or when the target
    /// lane is faster ("change towards the correct lane, speedwise it does not hurt"). So
    /// it leaves its lane on the edge before, as in SUMO. Otherwise lanes are ranked by
    /// the route steps and metres they lead without a change, and a vehicle looks at the
    /// next junction only. Off by default: it puts the lane changes where SUMO makes
    /// them, but takes the built-in testbed farther from SUMO (`docs/native.md`).
    #[serde(default)]
    pub sumo_best_lanes: bool,
    /// SUMO's view of a vehicle already inside the junction, for one waiting at an
    /// internal junction (`MSLink::getLeaderInfo`'s foe lanes, where SUMO checks those
    /// by the point where the paths cross, not by time): such a foe holds it only while
    /// its back is short of that point (half a lane, 1.6 m, beyond it), and not at all
    /// where the paths do not cross ([`crate::network::Cont::crossings`]). Otherwise
    /// (the native model before this rule) a foe inside holds it until its back has
    /// left the foe's whole path, its leave time estimated from its speed then. Off by
    /// default: it halves testbed9's excess delay near saturation, but takes the
    /// built-in testbed farther from SUMO (`docs/native.md`).
    #[serde(default)]
    pub sumo_inside_crossings: bool,
}

impl SimConfig {
    /// These settings with `spec`'s changes: comma-separated `name=value` pairs, each
    /// name a field of [`SimConfig`] and its value in TOML's syntax
    /// (`sumo_inside_crossings=true,time_to_teleport_s=200`), as `--sim` takes them, so
    /// a run can train or evaluate under SUMO's rules that are off by default. An
    /// unknown name, a value of the wrong type or a setting out of range is an error
    /// naming it; an empty `spec` changes nothing.
    pub fn with_settings(&self, spec: &str) -> Result<Self, String> {
        let mut table = toml::Table::try_from(self).map_err(|e| e.to_string())?;
        for pair in spec.split(',').map(str::trim).filter(|p| !p.is_empty()) {
            let (name, value) = pair
                .split_once('=')
                .ok_or_else(|| format!("simulator setting {pair:?}: expected name=value"))?;
            let name = name.trim();
            let value: toml::Value = format!("v = {}", value.trim())
                .parse::<toml::Table>()
                .ok()
                .and_then(|mut t| t.remove("v"))
                .ok_or_else(|| format!("simulator setting {name}: {value:?} is not a value"))?;
            table.insert(name.to_string(), value);
            // Checked pair by pair, so the error names the setting at fault.
            SimConfig::deserialize(table.clone())
                .map_err(|e| format!("simulator setting {name}: {}", e.message()))?;
        }
        let cfg = SimConfig::deserialize(table).map_err(|e| e.message().to_string())?;
        cfg.validate()?;
        Ok(cfg)
    }

    /// The default settings with `spec`'s changes ([`SimConfig::with_settings`]): what
    /// `--sim` parses.
    pub fn parse(spec: &str) -> Result<Self, String> {
        Self::default().with_settings(spec)
    }

    /// The settings that differ from the defaults, `name = value` each, comma-separated
    /// (empty for the defaults): what a report prints so its figures name the rules
    /// they were measured under.
    pub fn describe(&self) -> String {
        let (Ok(mine), Ok(def)) = (
            toml::Table::try_from(self),
            toml::Table::try_from(Self::default()),
        ) else {
            unreachable!("SimConfig is plain data that TOML represents");
        };
        mine.iter()
            .filter(|(k, v)| def.get(*k) != Some(*v))
            .map(|(k, v)| format!("{k} = {v}"))
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// Refuses settings other than the defaults for a run on `backend` other than
    /// `native`: SUMO would not read them, and a flag that does not apply is refused
    /// rather than ignored.
    pub fn only_native(&self, backend: &str) -> Result<(), String> {
        if backend != "native" && *self != Self::default() {
            return Err(format!(
                "--sim: the native simulator's settings, not with --backend {backend}"
            ));
        }
        Ok(())
    }

    /// Checks every setting is in its range (times and distances positive or zero,
    /// σ in [0, 1]); the first that is not is an error naming it.
    pub fn validate(&self) -> Result<(), String> {
        let non_negative = [
            ("time_to_teleport_s", self.time_to_teleport_s),
            ("stop_line_gap_m", self.stop_line_gap_m),
            ("minor_visibility_m", self.minor_visibility_m),
            ("gap_acceptance_s", self.gap_acceptance_s),
            ("time_to_impatience_s", self.time_to_impatience_s),
        ];
        for (name, v) in non_negative {
            // The teleport time may be infinite (never teleport), the others not.
            if !(v >= 0.0 && (v.is_finite() || name == "time_to_teleport_s")) {
                return Err(format!("simulator setting {name} = {v}: must be 0 or more"));
            }
        }
        if let Some(s) = self.sigma.filter(|s| !(0.0..=1.0).contains(s)) {
            return Err(format!("simulator setting sigma = {s}: must be in [0, 1]"));
        }
        if let Some(d) = self.speed_dev.filter(|d| !(d.is_finite() && *d >= 0.0)) {
            return Err(format!(
                "simulator setting speed_dev = {d}: must be 0 or more"
            ));
        }
        Ok(())
    }
}

impl Default for SimConfig {
    fn default() -> Self {
        Self {
            time_to_teleport_s: 300.0,
            stop_line_gap_m: 1.0,
            minor_visibility_m: 4.5,
            gap_acceptance_s: 1.0,
            time_to_impatience_s: 180.0,
            sigma: None,
            speed_dev: None,
            internal_junctions: true,
            sumo_insertion: true,
            sumo_keep_clear: true,
            sumo_leave_times: true,
            sumo_requests: true,
            sumo_merges: true,
            sumo_cooperation: true,
            sumo_changer_waits: false,
            sumo_inside_estimate: false,
            sumo_clearing: false,
            sumo_split_leaders: false,
            sumo_best_lanes: false,
            sumo_inside_crossings: false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::SimConfig;

    #[test]
    fn settings_change_what_they_name() {
        let d = SimConfig::default();
        assert_eq!(d.with_settings("").unwrap(), d);
        let c = d
            .with_settings("sumo_inside_crossings=true, time_to_teleport_s=200,sigma=0")
            .unwrap();
        assert!(c.sumo_inside_crossings);
        assert_eq!(
            c.describe(),
            "sigma = 0.0, sumo_inside_crossings = true, time_to_teleport_s = 200.0"
        );
        assert_eq!(d.describe(), "");
        assert_eq!(c.time_to_teleport_s, 200.0);
        assert_eq!(c.sigma, Some(0.0));
        // Everything else as it was.
        let back = SimConfig {
            sumo_inside_crossings: false,
            time_to_teleport_s: d.time_to_teleport_s,
            sigma: None,
            ..c
        };
        assert_eq!(back, d);
    }

    #[test]
    fn bad_settings_are_named() {
        let d = SimConfig::default();
        let err = |s: &str| d.with_settings(s).unwrap_err();
        assert!(err("sumo_inside_crosings=true").contains("sumo_inside_crosings"));
        assert!(err("sumo_inside_crossings").contains("name=value"));
        assert!(err("sumo_clearing=yes").contains("sumo_clearing"));
        assert!(err("time_to_teleport_s=true").contains("time_to_teleport_s"));
        assert!(err("gap_acceptance_s=-1").contains("gap_acceptance_s"));
        assert!(err("sigma=1.5").contains("sigma"));
    }
}
