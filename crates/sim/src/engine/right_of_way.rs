//! Right of way (step phase 1 and the junction checks of phase 2): approach
//! registrations on the links, foes, occupied junctions and room behind them.

use super::*;

/// Half of SUMO's default lane width (3.2 m): how far beyond the point where two paths
/// cross a foe's back must be before it is clear of the crossing.
const HALF_LANE_M: f64 = 1.6;

impl Engine {
    /// Phase 1: target lanes after the junction and approach registrations.
    #[inline(never)]
    pub(super) fn register_approaches(&mut self) {
        for a in &mut self.approaches {
            a.clear();
        }
        let mut at = 0;
        while let Some(lane) = self.next_lane(at) {
            at = lane + 1;
            let info = &self.net.lanes[lane];
            for qi in 0..self.lane_q[lane].len() {
                let v = self.lane_q[lane][qi] as usize;
                let x = &mut self.vehs[v];
                let lmax = (info.speed * x.factor)
                    .mn(x.p.max_speed)
                    .mx(krauss::min_next_speed(&x.p, x.speed));
                let max_v = krauss::max_next_speed(&x.p, x.speed).mn(lmax);
                x.lmax = lmax;
                x.look = max_v + krauss::brake_gap(max_v, x.p.decel, x.p.tau);
                let x = &self.vehs[v];
                if let Some(link) = info.internal {
                    if !self.watched[link as usize] {
                        continue;
                    }
                    // On the junction: committed, leaves when its back clears the path.
                    let rest = info.length - x.pos + x.length;
                    let leave = self.time + rest / x.speed.mx(0.5);
                    self.approaches[link as usize].push(ApproachRec {
                        arrival: x.junction_entry,
                        arrival_braking: x.junction_entry,
                        leave,
                        leave_speed: x.speed,
                        arrival_speed_braking: x.speed,
                        dist: 0.0,
                        decel: x.p.decel,
                        speed: x.speed,
                        back: x.pos - x.length,
                    });
                    continue;
                }
                if x.next_link == NONE {
                    continue;
                }
                let seen = info.length - x.pos;
                let lane_max = x.lmax;
                // SUMO registers a moving vehicle at its next link from any distance.
                let afar = self.cfg.sumo_merges && x.speed > 0.1;
                if seen > x.look && !afar {
                    continue;
                }
                let link = x.next_link;
                if !self.watched[link as usize] {
                    continue;
                }
                let lk = &self.net.links[link as usize];
                let can_brake =
                    seen > krauss::brake_gap(x.speed, x.p.decel, 0.0) || x.speed < x.p.decel;
                let will_pass = !(self.cfg.sumo_requests && x.holds)
                    && match lk.control {
                        Control::Signal(k) => match self.signals[k as usize] {
                            SignalState::Red => false,
                            SignalState::Yellow => !can_brake,
                            _ => true,
                        },
                        Control::Priority(_) => true,
                    };
                if !will_pass {
                    continue;
                }
                let via = &self.net.lanes[lk.via as usize];
                let v_link = lane_max.mn(via.speed * x.factor);
                let arrival = self.time + arrival_time(seen, x.speed, x.p.accel, v_link);
                let (arrival_speed, leave_speed) =
                    link_speeds(x, seen, via.length, (v_link, via.speed * x.factor));
                let cross = self.crossing_time_from(
                    x,
                    arrival_speed,
                    via.length + x.length,
                    via.speed * x.factor,
                    v_link.mn(x.speed.mx(v_link)),
                );
                // SUMO's minimal arrival speed of a vehicle that can no longer stop.
                let arrival_speed_braking = if can_brake {
                    0.0
                } else if seen < x.speed {
                    arrival_speed
                } else {
                    (x.speed * x.speed - 2.0 * x.p.decel * (seen - x.speed * x.p.tau))
                        .mx(0.0)
                        .sqrt()
                        .mn(arrival_speed)
                };
                self.approaches[link as usize].push(ApproachRec {
                    arrival,
                    arrival_braking: if can_brake { arrival + 30.0 } else { arrival },
                    leave: arrival + cross,
                    leave_speed,
                    arrival_speed_braking,
                    dist: seen,
                    decel: x.p.decel,
                    speed: x.speed,
                    back: f64::NEG_INFINITY,
                });
            }
        }
    }

    /// How long vehicle `x`, `seen` m before a link, takes to cross `len` m of it (its
    /// path and its own length), arriving at most at `v_link` and leaving at most at
    /// `v_path`. SUMO's estimate (`MSLink::getLeaveTime`, with
    /// `SimConfig::sumo_leave_times`): `len` over the mean of the arrival speed
    /// (accelerating over `seen`) and the speed after accelerating over `len`; otherwise
    /// the first native model's estimate (`sumo_leave_times` off), accelerating from
    /// `v0`.
    pub(super) fn crossing_time(
        &self,
        x: &Veh,
        (seen, len): (f64, f64),
        (v_link, v_path): (f64, f64),
        v0: f64,
    ) -> f64 {
        let v_arr = if self.cfg.sumo_leave_times {
            arrival_speed(x.speed, x.p.accel, seen, v_link)
        } else {
            0.0
        };
        self.crossing_time_from(x, v_arr, len, v_path, v0)
    }

    /// [`Self::crossing_time`] for a caller that has the arrival speed `v_arr` at hand
    /// (as [`link_speeds`] gives it): one square root fewer per registration.
    #[inline]
    pub(super) fn crossing_time_from(
        &self,
        x: &Veh,
        v_arr: f64,
        len: f64,
        v_path: f64,
        v0: f64,
    ) -> f64 {
        if !self.cfg.sumo_leave_times {
            return arrival_time(len, v0, x.p.accel, v_path);
        }
        let v_leave = leave_speed(v_arr, x.p.accel, len, v_path);
        len / (0.5 * (v_arr + v_leave)).mx(1e-3)
    }

    /// Whether a foe this minor link yields to is due at the conflict too soon.
    pub(super) fn blocked_by_foes(&self, x: &Veh, lane_max: f64, seen: f64) -> bool {
        let lk = &self.net.links[x.next_link as usize];
        let via = &self.net.lanes[lk.via as usize];
        let v_link = lane_max.mn(via.speed * x.factor);
        let arrival = self.time + arrival_time(seen, x.speed, x.p.accel, v_link);
        let speeds = link_speeds(x, seen, via.length, (v_link, via.speed * x.factor));
        let leave = arrival
            + self.crossing_time_from(
                x,
                speeds.0,
                via.length + x.length,
                via.speed * x.factor,
                x.speed.mn(v_link),
            );
        for f in &lk.foes {
            let yields = match (lk.control, self.net.links[f.link as usize].control) {
                (Control::Signal(_), Control::Signal(k)) => {
                    self.signals[k as usize] == SignalState::Green
                }
                _ => f.yields,
            };
            let merge = f.kind == ConflictKind::Merge;
            if yields
                && self.foe_due(
                    x,
                    f.link,
                    merge,
                    (arrival, leave),
                    speeds,
                    false,
                    f64::INFINITY,
                )
            {
                return true;
            }
        }
        false
    }

    /// Whether a vehicle of foe link `foe` is due at the conflict too soon for `x`,
    /// which would be there over `(arrival, leave)` at speeds `(v_arr, v_leave)`;
    /// `merge`: both end on one lane; `moving_only`: standing foes do not count (a
    /// vehicle inside whose light turned red, `SimConfig::sumo_clearing`);
    /// `inside_until`: a foe already on its path counts while its back is short of this
    /// point of it (m; `INFINITY`: while it is on the path).
    #[allow(clippy::too_many_arguments)]
    pub(super) fn foe_due(
        &self,
        x: &Veh,
        foe: LinkIdx,
        merge: bool,
        (arrival, leave): (f64, f64),
        (v_arr, v_leave): (f64, f64),
        moving_only: bool,
        inside_until: f64,
    ) -> bool {
        let impatience = (x.wait_consec / self.cfg.time_to_impatience_s).clamp(0.0, 1.0);
        let look = self.cfg.gap_acceptance_s;
        let foes = self.approaches[foe as usize]
            .iter()
            .filter(|a| !moving_only || a.speed > HALTING_SPEED_MPS)
            .filter(|a| a.back == f64::NEG_INFINITY || a.back < inside_until);
        if self.cfg.sumo_merges {
            // SUMO's `MSLink::blockedByFoe`.
            let unsafe_merge = |v_lead: f64, v_follow: f64, b_lead: f64, b_follow: f64| {
                v_lead * v_lead / b_lead <= v_follow * v_follow / b_follow
            };
            return foes.into_iter().any(|a| {
                let (mut foe_arrival, mut foe_braking_speed) = (a.arrival, a.arrival_speed_braking);
                if impatience > 0.0 && arrival < a.arrival {
                    let (t, v) = self.foe_arrival_braking(arrival, a, impatience);
                    foe_arrival = (1.0 - impatience) * a.arrival + impatience * t;
                    foe_braking_speed = v;
                }
                if a.leave < arrival {
                    merge
                        && (arrival - a.leave < look
                            || unsafe_merge(a.leave_speed, v_arr, a.decel, x.p.decel))
                } else if foe_arrival > leave + look {
                    merge && unsafe_merge(v_leave, foe_braking_speed, x.p.decel, a.decel)
                } else {
                    true
                }
            });
        }
        foes.into_iter().any(|a| {
            let foe_arrival = (1.0 - impatience) * a.arrival + impatience * a.arrival_braking;
            if a.leave < arrival {
                merge && arrival - a.leave < look
            } else {
                foe_arrival <= leave + look
            }
        })
    }

    /// Whether a vehicle on `link`'s path, `to_wait` m before its internal junction,
    /// must wait there: a link crossing it there has a vehicle due too soon. `v_ahead`:
    /// the speed that follows the vehicles ahead of it (its leave speed's cap with
    /// `SimConfig::sumo_inside_estimate`).
    pub(super) fn blocked_inside(
        &self,
        x: &Veh,
        link: LinkIdx,
        to_wait: f64,
        v_ahead: f64,
    ) -> bool {
        let lk = &self.net.links[link as usize];
        let Some(c) = &lk.cont else {
            return false;
        };
        let turned = self.clearing(link);
        if turned && !self.cfg.sumo_clearing {
            // Its light turned: it clears the junction, the crossing links wait for it.
            return false;
        }
        // At red only moving foes still count (SUMO's `lastWasContRed`).
        let red = turned
            && matches!(lk.control, Control::Signal(k) if self.signals[k as usize] == SignalState::Red);
        let via = &self.net.lanes[lk.via as usize];
        let v_link = x.lmax.mn(via.speed * x.factor);
        let v_path = via.speed * x.factor;
        let len = via.length - c.at_m;
        let (arrival, leave, speeds) = if self.cfg.sumo_inside_estimate {
            // From the speed it plans for this step; a leader caps its leave speed.
            let v0 = krauss::max_next_speed(&x.p, x.speed).mn(v_link);
            let arrival = self.time + arrival_time(to_wait, v0, x.p.accel, v_link);
            let (v_arr, v_leave) = speeds_from(v0, x.p.accel, to_wait, len, (v_link, v_path));
            let v_leave = v_leave.mn(v_ahead.mx(0.0));
            let leave = arrival + (len + x.length) / (0.5 * (v_arr + v_leave)).mx(1e-3);
            (arrival, leave, (v_arr, v_leave))
        } else {
            let arrival = self.time + arrival_time(to_wait, x.speed, x.p.accel, v_link);
            let leave = arrival
                + self.crossing_time(
                    x,
                    (to_wait, len + x.length),
                    (v_link, v_path),
                    x.speed.mn(v_link),
                );
            (
                arrival,
                leave,
                link_speeds(x, to_wait, len, (v_link, v_path)),
            )
        };
        c.foes.iter().zip(&c.crossings).any(|(&f, &crossing)| {
            let merge = self.net.links[f as usize].to_lane == lk.to_lane;
            let inside_until = match crossing {
                _ if merge || !self.cfg.sumo_inside_crossings => f64::INFINITY,
                Some(at) => at + HALF_LANE_M,
                None => f64::NEG_INFINITY,
            };
            self.foe_due(x, f, merge, (arrival, leave), speeds, red, inside_until)
        })
    }

    /// When foe `a` would reach its link, and at what speed, if it braked from now on
    /// at its decel × `impatience` for a vehicle arriving at `arrival` (SUMO's
    /// `MSLink::computeFoeArrivalTimeBraking`); a foe that can stop in time is 30 s
    /// later at speed 0.
    pub(super) fn foe_arrival_braking(
        &self,
        arrival: f64,
        a: &ApproachRec,
        impatience: f64,
    ) -> (f64, f64) {
        if arrival.floor() == a.arrival.floor() {
            return (a.arrival, a.arrival_speed_braking);
        }
        // SUMO stamps arrivals from the step's start (t − 1 at its `SIMSTEP` t), so its
        // `dist / (foeArrival − SIMSTEP + 1)` is the foe's own speed, and it rounds the
        // waiting vehicle's arrival up to a step.
        let arrival = arrival.ceil();
        let m = a.decel * impatience;
        let dt = a.arrival - arrival;
        let d = dt * m;
        let area = dt * d / 2.0;
        let v = a.dist / (a.arrival - self.time).mx(1e-3);
        let dist2 = a.dist - v * (arrival - self.time - 1.0);
        if v * v / (2.0 * m) <= dist2 {
            return (a.arrival + 30.0, 0.0);
        }
        let t = (v - d - 0.5 * (4.0 * (v - d) * (v - d) - 8.0 * m * area).mx(0.0).sqrt()) / m;
        (a.arrival + t, v - (dt + t) * m)
    }

    /// Whether `link`'s light shows red or yellow: its vehicles still inside the
    /// junction are clearing it.
    fn clearing(&self, link: LinkIdx) -> bool {
        match self.net.links[link as usize].control {
            Control::Signal(k) => matches!(
                self.signals[k as usize],
                SignalState::Red | SignalState::Yellow
            ),
            Control::Priority(_) => false,
        }
    }

    /// Whether a vehicle is on a path crossing this link's (it entered first). With
    /// internal junctions, a vehicle waiting before the internal junction of its path
    /// does not occupy the links it yields to there, and a link with an internal
    /// junction leaves those to the check inside.
    pub(super) fn junction_occupied(&self, link: LinkIdx) -> bool {
        let lk = &self.net.links[link as usize];
        let inside = self.cfg.internal_junctions;
        let mine = lk.cont.as_ref().filter(|_| inside);
        lk.foes.iter().any(|f| {
            if f.kind != ConflictKind::Cross || mine.is_some_and(|c| c.foes.contains(&f.link)) {
                return false;
            }
            let fl = &self.net.links[f.link as usize];
            let q = &self.lane_q[fl.via as usize];
            match fl
                .cont
                .as_ref()
                .filter(|c| inside && c.foes.contains(&link))
            {
                Some(c) if !self.clearing(f.link) => {
                    q.iter().any(|&u| self.vehs[u as usize].pos > c.at_m)
                }
                _ => !q.is_empty(),
            }
        })
    }

    /// Whether the vehicle fits behind the junction (SUMO's junction blocking rule): the
    /// space on its target lane up to a (nearly) standing last vehicle, minus what the
    /// vehicles already on the junction toward it need, holds its length + minGap.
    pub(super) fn room_behind(&self, x: &Veh) -> bool {
        let target = x.next_lane;
        if target == NONE {
            return true;
        }
        if self.cfg.sumo_keep_clear {
            return self.room_behind_keep_clear(x);
        }
        let mut space = match self.lane_q[target as usize].last() {
            Some(&u) => {
                let l = &self.vehs[u as usize];
                if l.speed < 1.0 {
                    l.pos - l.length
                } else {
                    f64::INFINITY
                }
            }
            None => f64::INFINITY,
        };
        let edge = self.net.lanes[target as usize].edge;
        for &lk in &self.net.edge_incoming_links[edge.index()] {
            for &u in &self.lane_q[self.net.links[lk as usize].via as usize] {
                let l = &self.vehs[u as usize];
                if l.next_lane == target {
                    space -= l.length + l.min_gap;
                }
            }
        }
        space >= x.length + x.min_gap
    }
}

impl Engine {
    /// SUMO's junction blocking rule (`MSVehicle::checkRewindLinkLanes`): a vehicle does
    /// not enter a junction it would have to stop on. Only links with foes keep the
    /// junction clear (a lane splitting into a turn bay does not). The space counts from
    /// the junction path on: minus the vehicles on its own path, then the target lane up
    /// to its upstream-most standing vehicle minus the moving ones behind that will
    /// queue there too; where nothing stands on the target lane, its free length and,
    /// the same way, the next lane along the route. Only where a standing vehicle was
    /// found can the space run out.
    fn room_behind_keep_clear(&self, x: &Veh) -> bool {
        let lk = &self.net.links[x.next_link as usize];
        if lk.foes.is_empty() {
            return true;
        }
        let mut space = -self.brutto(lk.via);
        let target = x.next_lane;
        let (s1, stopped) = self.space_till_standing(target);
        space += s1;
        let stopped = stopped || {
            // Nothing stands on the target lane: look one lane further along the route.
            let rest = self.route_rest(x);
            let further = rest
                .get(1..)
                .and_then(|r| self.net.route_link(target, r, x.class))
                .map(|l| &self.net.links[l as usize]);
            match further {
                Some(l2) if self.passable(l2) => {
                    let (s2, stopped2) = self.space_till_standing(l2.to_lane);
                    space += self.net.lanes[l2.via as usize].length - self.brutto(l2.via) + s2;
                    stopped2
                }
                // A red or yellow light at its end: everybody on it will stop there.
                Some(_) => true,
                None => false,
            }
        };
        !stopped || space >= x.length + x.min_gap
    }

    /// Whether a link lets vehicles through now (not red or yellow).
    fn passable(&self, l: &crate::network::Link) -> bool {
        match l.control {
            Control::Signal(k) => !matches!(
                self.signals[k as usize],
                SignalState::Red | SignalState::Yellow
            ),
            Control::Priority(_) => true,
        }
    }

    /// Σ length + minGap of the vehicles on a lane.
    pub(super) fn brutto(&self, lane: LaneIdx) -> f64 {
        self.lane_q[lane as usize]
            .iter()
            .map(|&u| {
                let l = &self.vehs[u as usize];
                l.length + l.min_gap
            })
            .sum()
    }

    /// SUMO's `getSpaceTillLastStanding`: from the lane's upstream end, the space up to
    /// the first standing vehicle (< 0.1 m/s) minus the length + minGap of the moving
    /// vehicles behind it, and `true`; with nothing standing, the lane's length minus
    /// every vehicle's length + minGap, and `false`.
    fn space_till_standing(&self, lane: LaneIdx) -> (f64, bool) {
        let mut moving = 0.0;
        for &u in self.lane_q[lane as usize].iter().rev() {
            let l = &self.vehs[u as usize];
            if l.speed < HALTING_SPEED_MPS {
                return (l.pos - l.length - moving, true);
            }
            moving += l.length + l.min_gap;
        }
        (self.net.lanes[lane as usize].length - moving, false)
    }
}

/// Vehicle `x`'s speed arriving at a link `seen` m ahead (accelerating, at most
/// `v_link`) and leaving `len` m of its path (at most `v_path`).
fn link_speeds(x: &Veh, seen: f64, len: f64, limits: (f64, f64)) -> (f64, f64) {
    speeds_from(x.speed, x.p.accel, seen, len, limits)
}

/// [`link_speeds`] from speed `v0`, accelerating at `a`.
fn speeds_from(v0: f64, a: f64, seen: f64, len: f64, (v_link, v_path): (f64, f64)) -> (f64, f64) {
    let v_arr = arrival_speed(v0, a, seen, v_link);
    (v_arr, leave_speed(v_arr, a, len, v_path))
}

/// The speed at a link `seen` m ahead from `v0`, accelerating at `a`, at most `v_link`.
#[inline]
fn arrival_speed(v0: f64, a: f64, seen: f64, v_link: f64) -> f64 {
    (v0 * v0 + 2.0 * a * seen.mx(0.0)).sqrt().mn(v_link)
}

/// The speed after `len` m of a path entered at `v_arr`, accelerating at `a`, at most
/// `v_path`.
#[inline]
fn leave_speed(v_arr: f64, a: f64, len: f64, v_path: f64) -> f64 {
    (v_arr * v_arr + 2.0 * a * len).sqrt().mn(v_path)
}

/// Time to cover `d` metres from speed `v0`, accelerating at `a` up to `vmax`.
fn arrival_time(d: f64, v0: f64, a: f64, vmax: f64) -> f64 {
    if d <= 0.0 {
        return 0.0;
    }
    let vmax = vmax.mx(0.1);
    if v0 >= vmax {
        return d / v0.mx(0.1);
    }
    let t_acc = (vmax - v0) / a;
    let d_acc = (v0 + vmax) / 2.0 * t_acc;
    if d <= d_acc {
        ((v0 * v0 + 2.0 * a * d).sqrt() - v0) / a
    } else {
        t_acc + (d - d_acc) / vmax
    }
}
