//! Lane changes of the engine, after SUMO's default model (LC2013) as far as parity
//! needs:
//! - **strategic**: a vehicle on a lane without a link to its next edge moves toward
//!   one that has it when the gaps are secure, urgently at the lane end, and two
//!   vehicles that block each other swap;
//! - **speed gain**: a vehicle that expects to drive faster on a neighbouring lane
//!   that leads as far along its route builds up a wish to change, as LC2013's
//!   `mySpeedGainProbability` (left over 0.2, right under −2, each divided by the
//!   vType's `lcSpeedGain`), and changes when the gaps are secure;
//! - **keep right**: a vehicle that could drive on at full speed on its right-hand
//!   lane builds up a wish to return there (LC2013's `myKeepRightProbability`,
//!   scaled by `lcKeepRight`).
//!
//! - **help for a blocked changer** (LC2013's `slowDownForBlocked` and
//!   `informFollower`, with [`super::SimConfig::sumo_cooperation`]): a strategic
//!   changer whose change has turned urgent asks the nearest vehicle behind it on the
//!   target lane to follow it, so the gap opens instead of closing.
//!
//! - **a blocked changer falls in behind** (LC2013's `informLeader`, `informFollower`
//!   and lane-end reservation, with [`super::SimConfig::sumo_changer_waits`], off by
//!   default): an urgent changer that cannot get ahead of the vehicle beside or ahead
//!   of it on the target lane brakes to follow it, and waits beside a standing queue
//!   instead of at its lane's end.
//!
//! Every change needs secure gaps on the target lane, and, where nothing is behind the
//! changer there, to the vehicle about to come onto it from the junction behind.
//!
//! Cooperative changes (a vehicle changing lanes to make room for a blocked changer),
//! a leader asked to speed up for a changer and the changer's speed advice to
//! overtake are not modelled (see `docs/native.md`).

use super::{Engine, Reach, Veh, LC_LANES, NONE, NO_REACH, ROUTE_LOOKAHEAD};
use crate::krauss::{self, FastMinMax};
use crate::network::LaneIdx;
use vclight_core::backend::HALTING_SPEED_MPS;

/// LC2013's normalisation of the relative speed gain (m/s).
const RELGAIN_MIN_SPEED: f64 = 10.0;
/// The wish above which a vehicle changes left for speed (LC2013, `lcSpeedGain` 1).
const SPEED_GAIN_LEFT: f64 = 0.2;
/// The wish (negated) below which it changes right for speed or to keep right
/// (LC2013's 0.2 / `lcSpeedGainRight` 0.1, `lcSpeedGain` 1).
const SPEED_GAIN_RIGHT: f64 = 2.0;
/// A speed-gain change needs this many seconds of driving left on the target lane.
const SPEED_GAIN_MIN_TIME_S: f64 = 20.0;
/// How much faster its own lane must be before a right-hand lane's gain decays (m/s).
const RIGHT_TOLERANCE_MPS: f64 = 5.0 / 3.6;
/// LC2013's strategic look-ahead (`LOOK_FORWARD`, s at the look-ahead speed) and its
/// factor for changes to the left (`lcLookaheadLeft`).
const LOOK_FORWARD_S: f64 = 10.0;
const LOOKAHEAD_LEFT: f64 = 2.0;
/// LC2013's keep-right acceptance time factor and averaging time (s).
const KEEP_RIGHT_ACCEPTANCE: f64 = 7.0;
const KEEP_RIGHT_TIME_S: f64 = 5.0;
/// LC2013's `URGENCY`: a blocked changer counts on half its remaining time per lane.
const URGENCY: f64 = 2.0;
/// LC2013's `MIN_FALLBEHIND` (7 km/h per s): the least a changer brakes to fall in
/// behind a target-lane leader it cannot overtake.
const MIN_FALLBEHIND: f64 = 7.0 / 3.6;
/// LC2013's room kept free at the lane end, with more than one lane to cross, for a
/// vehicle not seen yet that must change the other way (m): to the right, to the left.
const RESERVE_RIGHT_M: f64 = 20.0;
const RESERVE_LEFT_M: f64 = 40.0;

/// SUMO's POSITION_EPS (m).
const POSITION_EPS: f64 = 0.1;

/// What a blocked changer plans for the next step ([`Engine::fall_in_behind`]), for
/// the advice to its follower: its speed, and the seconds it counts on to change
/// (LC2013's `remainingSeconds`).
#[derive(Debug, Clone, Copy)]
struct Planned {
    speed: f64,
    remaining: f64,
}

/// The room [`Engine::fall_in_behind`] keeps at the lane end toward `left` (m).
fn reserve_m(left: bool) -> f64 {
    if left {
        RESERVE_LEFT_M
    } else {
        RESERVE_RIGHT_M
    }
}

impl Engine {
    /// Lane changes after the move: a vehicle on a lane without a link to its next edge
    /// moves one lane toward one that has it, when the gaps to the new leader and
    /// follower are secure (SUMO's `getSecureGap`); speed-gain and keep-right changes
    /// where its vType asks for them (the testbed's do not, SPEC §9). Every vehicle
    /// changes at most one lane a step.
    #[inline(never)]
    pub(super) fn change_lanes(&mut self) {
        let mut at = 0;
        while let Some(lane) = self.next_lane(at) {
            at = lane + 1;
            if self.net.lanes[lane].internal.is_some() {
                continue;
            }
            let mut qi = 0;
            while qi < self.lane_q[lane].len() {
                let v = self.lane_q[lane][qi] as usize;
                let x = &self.vehs[v];
                if x.changed_at == self.time {
                    // It changed onto this lane in this pass already: one lane a step,
                    // as in SUMO (the lanes are visited rightmost first).
                    qi += 1;
                    continue;
                }
                if x.next_link != NONE || x.route_idx + 1 >= x.route_len {
                    if self.cfg.sumo_best_lanes && x.route_idx + 1 < x.route_len {
                        if let Some(target) = self.toward_best_lane(lane as LaneIdx, qi, v) {
                            self.change_to(lane, qi, v, target);
                            self.vehs[v].changed_at = self.time;
                            continue;
                        }
                    }
                    let x = &self.vehs[v];
                    if x.lc_speed_gain > 0.0 || x.lc_keep_right > 0.0 {
                        if let Some(target) = self.speed_gain(lane as LaneIdx, qi, v) {
                            self.change_to(lane, qi, v, target);
                            let x = &mut self.vehs[v];
                            x.changed_at = self.time;
                            x.gain_wish = 0.0;
                            x.keep_right_wish = 0.0;
                            continue;
                        }
                    }
                    qi += 1;
                    continue;
                }
                let after = self.route_edge(x, x.route_idx + 1).expect("next edge");
                let edge = self.net.lanes[lane].edge;
                let me = self.net.lanes[lane].index as i32;
                let wanted = self.net.edge_lanes[edge.index()]
                    .iter()
                    .filter(|&&l| self.net.link_for(l, after, x.class).is_some())
                    .map(|&l| self.net.lanes[l as usize].index as i32)
                    .min_by_key(|&i| (i - me).abs())
                    .expect("some lane continues");
                let target_index = if wanted > me { me + 1 } else { me - 1 };
                let target = self.net.edge_lanes[edge.index()][target_index as usize];
                if !self.net.allows(target, x.class) {
                    // A lane it may not use lies between (a bus lane): no way across.
                    qi += 1;
                    continue;
                }
                if self.secure_on(target, v, None, self.urgent(v)) {
                    self.change_to(lane, qi, v, target);
                    self.vehs[v].changed_at = self.time;
                } else if let Some(u) = self.swap_partner(lane as LaneIdx, target, v) {
                    // Both want each other's lane and block each other: swap them, as
                    // SUMO's lane changer does, instead of a deadlock at the lane end.
                    let ui = self.lane_q[target as usize]
                        .iter()
                        .position(|&w| w == u)
                        .expect("partner");
                    self.lane_q[target as usize].remove(ui);
                    self.lane_q[lane].remove(qi);
                    self.enqueue(target, v as u32);
                    self.enqueue(lane as LaneIdx, u);
                    let link = self.route_link(v, target);
                    self.set_next_link(v, link);
                    let link = self.route_link(u as usize, lane as LaneIdx);
                    self.set_next_link(u as usize, link);
                    self.vehs[v].changed_at = self.time;
                    self.vehs[u as usize].changed_at = self.time;
                    self.totals.swaps += 1;
                    self.count_change(lane, target);
                    self.count_change(target as usize, lane as LaneIdx);
                } else {
                    let offset = (wanted - me).unsigned_abs() as f64;
                    let (lane, left) = (lane as LaneIdx, wanted > me);
                    if (self.cfg.sumo_cooperation || self.cfg.sumo_changer_waits)
                        && self.change_is_urgent(lane, target, v, offset, left)
                    {
                        self.help_blocked_changer(lane, target, v, offset, left);
                    }
                    qi += 1;
                }
            }
        }
    }

    /// Whether strategic changer `v` on `lane`, `offset` lanes from one that leads on,
    /// toward `target` (to the left when `left`), must change urgently (LC2013's
    /// `currentDistDisallows(usableDist, …)`): the free length ahead on its lane, less
    /// what stands ahead of it on the target lane (vehicles and their minGaps), per lane
    /// to cross, is below its look-ahead distance (`laDist`: 10 s at its look-ahead
    /// speed, twice that to the left, plus two of its lengths with minGap).
    fn change_is_urgent(
        &self,
        lane: LaneIdx,
        target: LaneIdx,
        v: usize,
        offset: f64,
        left: bool,
    ) -> bool {
        let x = &self.vehs[v];
        let la_dist = x.look_ahead_speed * LOOK_FORWARD_S * if left { LOOKAHEAD_LEFT } else { 1.0 }
            + 2.0 * (x.length + x.min_gap);
        let occupied: f64 = self.lane_q[target as usize]
            .iter()
            .map(|&u| &self.vehs[u as usize])
            .filter(|o| o.pos > x.pos)
            .map(|o| o.length + o.min_gap)
            .sum();
        let usable = self.net.lanes[lane as usize].length - x.pos - occupied;
        usable / offset < la_dist
    }

    /// LC2013's help for blocked changer `v` toward `target` whose change is urgent
    /// ([`Engine::change_is_urgent`]): the nearest vehicle behind it on the target
    /// lane, its front more than 0.1 m behind our back (with its minGap), is asked to
    /// follow it in the next step, if that needs no more than its decel.
    fn ask_for_help(&mut self, target: LaneIdx, v: usize) {
        let x = &self.vehs[v];
        let q = &self.lane_q[target as usize];
        let back = x.pos - x.length;
        // The queue runs front first: the first one far enough behind is the nearest.
        let Some(&u) = q.iter().find(|&&u| {
            let o = &self.vehs[u as usize];
            back - o.pos - o.min_gap > 0.1
        }) else {
            return;
        };
        let o = &self.vehs[u as usize];
        let gap = back - o.pos - o.min_gap;
        let r = krauss::follow_speed(&o.p, o.speed, gap, x.speed, x.p.decel);
        if r >= krauss::min_next_speed(&o.p, o.speed) {
            let f = &mut self.vehs[u as usize];
            f.help_cap = f.help_cap.mn(r);
        }
    }

    /// LC2013's own speed advice for blocked changer `v` on `lane` whose change is
    /// urgent (arguments as [`Engine::change_is_urgent`]; `informLeader` and
    /// `_patchSpeed`), as a cap on its speed in the next step:
    /// - with more than one lane to cross, it stops 40 m (to the left; 20 m to the
    ///   right) plus 1 m and its minGap before its lane's end, room kept for a vehicle
    ///   it cannot see yet that must cross its path;
    /// - its leader on the target lane is the nearest vehicle there whose front is
    ///   ahead of its own (beside it, the gap is negative). If that leader blocks the
    ///   change and cannot be overtaken (not slower than its planned speed, or not
    ///   enough room or time left to get ahead of it), it falls in behind it: it
    ///   brakes toward the speed that follows that leader in the next step, by at
    ///   least 7 km/h per s and at most its decel, and a standing one beside it holds
    ///   it standing. If the leader does not block, it keeps to the speed that
    ///   follows it.
    ///
    /// So a left turner that finds the left-turn lane full waits beside its queue, and
    /// not at its lane's end, where it would stop the through vehicles ahead that
    /// could go on (`docs/native.md`, the discharge example).
    fn fall_in_behind(
        &mut self,
        lane: LaneIdx,
        target: LaneIdx,
        v: usize,
        offset: f64,
        left: bool,
    ) -> Option<Planned> {
        let x = &self.vehs[v];
        let left_space = self.net.lanes[lane as usize].length - x.pos;
        let remaining =
            (left_space / x.look_ahead_speed.mx(krauss::NUMERICAL_EPS) / offset / URGENCY).mx(1.0);
        let mut cap = f64::INFINITY;
        let mut planned = x.speed;
        if offset > 1.0 {
            let space = left_space - reserve_m(left) - 1.0 - x.min_gap;
            if space > 0.0 {
                cap = krauss::stop_speed(&x.p, x.speed, space);
            }
            planned = planned.mn(krauss::stop_speed(
                &x.p,
                x.speed,
                left_space - reserve_m(left),
            ));
        }
        // The queue runs front first: the last one ahead of our front is the nearest.
        let nearest = self.lane_q[target as usize]
            .iter()
            .rev()
            .map(|&u| &self.vehs[u as usize])
            .find(|o| o.pos > x.pos);
        let mut result = Some(Planned {
            speed: planned,
            remaining,
        });
        if let Some(o) = nearest {
            let gap = o.pos - o.length - x.pos - x.min_gap;
            // SUMO assumes the leader brakes by at least 1 m/s in the next step.
            let next_speed = o.speed - (-o.accel).mx(1.0);
            let next_gap = gap + next_speed - planned;
            let target_speed = krauss::min_next_speed(&x.p, x.speed).mx(krauss::follow_speed(
                &x.p,
                x.speed,
                next_gap,
                next_speed.mx(0.0),
                o.p.decel,
            ));
            let b = x.p.decel.mx(o.p.decel);
            let need = krauss::secure_gap(x.speed, x.p.decel, x.p.tau, o.speed, b) + x.min_gap;
            if o.pos - o.length - x.pos < need {
                let overtake = gap
                    + o.length
                    + o.min_gap
                    + x.length
                    + krauss::secure_gap(o.speed, o.p.decel, o.p.tau, x.speed, x.p.decel);
                let dv = planned - o.speed;
                let room = left_space - if offset > 1.0 { reserve_m(left) } else { 0.0 };
                let cannot = dv <= 0.0
                    || room - krauss::brake_gap(x.speed, x.p.decel, x.p.tau) < overtake
                    || remaining < overtake / dv;
                if !cannot {
                    // It overtakes: no advice, and none for the follower (SUMO's -1).
                    result = None;
                } else if target_speed < x.speed {
                    let decel =
                        x.p.decel
                            .mn(MIN_FALLBEHIND.mx((x.speed - target_speed) / remaining));
                    let next = planned.mn((x.speed - decel).mx(0.0));
                    cap = cap.mn(next);
                    result = Some(Planned {
                        speed: next,
                        remaining,
                    });
                } else {
                    cap = cap.mn(target_speed);
                }
            } else {
                cap = cap.mn(target_speed);
                result = Some(Planned {
                    speed: planned.mn(target_speed),
                    remaining,
                });
            }
        }
        // Never harder than normal braking: the vehicles behind count on no more (SUMO
        // drops such advice, and lets the reservation brake up to the emergency decel).
        let x = &mut self.vehs[v];
        x.help_cap = x.help_cap.mn(cap.mx(krauss::min_next_speed(&x.p, x.speed)));
        result
    }

    /// LC2013's `informFollower` for blocked changer `v` toward `target` planning
    /// `planned` (with [`SimConfig::sumo_changer_waits`]; [`Engine::ask_for_help`]
    /// without it). Its follower there is the nearest vehicle whose front is not ahead
    /// of its own, so one beside it counts (its gap, our back less its front and minGap,
    /// negative). When that follower blocks the change:
    /// - if braking at its decel for a second leaves a secure gap behind our back, it is
    ///   asked to follow us as its leader (the speed that does, not below that braking);
    /// - else if we are faster than it would be after that braking, and the gap grows
    ///   to a secure one in the time left, it is asked to brake at its decel;
    /// - else it is left to pass us.
    ///
    /// So a changer standing beside a queue that starts to move gets in as soon as it
    /// moves: the vehicle beside it then brakes for it, instead of both following the
    /// same leader and neither giving way.
    ///
    /// [`SimConfig::sumo_changer_waits`]: super::SimConfig::sumo_changer_waits
    fn inform_follower(&mut self, target: LaneIdx, v: usize, planned: Planned) {
        let x = &self.vehs[v];
        let Some(&u) = self.lane_q[target as usize]
            .iter()
            .find(|&&u| self.vehs[u as usize].pos <= x.pos)
        else {
            return;
        };
        let o = &self.vehs[u as usize];
        let back_gap = x.pos - x.length - o.pos;
        if back_gap >= self.follower_need(x, o, false) {
            return;
        }
        let gap = back_gap - o.min_gap;
        let p = planned.speed;
        let new_speed = krauss::min_next_speed(&o.p, o.speed);
        let dv = p - new_speed;
        let decel_gap = gap + dv;
        let secure = krauss::secure_gap(new_speed, o.p.decel, o.p.tau, p.mx(0.0), x.p.decel);
        let cap = if decel_gap > 0.0 && decel_gap >= secure {
            let follow = |g: f64| krauss::follow_speed(&o.p, o.speed, g, p, x.p.decel);
            let v1 = new_speed.mx(follow(gap + p));
            new_speed.mx(follow(gap + p - v1))
        } else if dv > 0.0 && dv * planned.remaining > secure - decel_gap + POSITION_EPS {
            new_speed
        } else {
            return;
        };
        let f = &mut self.vehs[u as usize];
        f.help_cap = f.help_cap.mn(cap);
    }

    /// A vehicle beside `v` on `target` that wants to change into `v`'s lane `lane`,
    /// such that the two fit once swapped.
    fn swap_partner(&self, lane: LaneIdx, target: LaneIdx, v: usize) -> Option<u32> {
        let x = &self.vehs[v];
        let my_index = self.net.lanes[lane as usize].index as i32;
        let t_index = self.net.lanes[target as usize].index as i32;
        let edge = self.net.lanes[lane as usize].edge;
        self.lane_q[target as usize].iter().copied().find(|&u| {
            let o = &self.vehs[u as usize];
            if o.next_link != NONE
                || o.route_idx + 1 >= o.route_len
                || (o.pos - x.pos).abs() > x.length + o.length
            {
                return false;
            }
            let after = self.route_edge(o, o.route_idx + 1).expect("next edge");
            let wanted = self.net.edge_lanes[edge.index()]
                .iter()
                .filter(|&&l| self.net.link_for(l, after, o.class).is_some())
                .map(|&l| self.net.lanes[l as usize].index as i32)
                .min_by_key(|&i| (i - t_index).abs());
            let toward_me =
                wanted.is_some_and(|w| (w - t_index).signum() == (my_index - t_index).signum());
            toward_me
                && self.net.allows(lane, o.class)
                && self.net.allows(target, x.class)
                && self.secure_on(target, v, Some(u), self.urgent(v))
                && self.secure_on(lane, u as usize, Some(v as u32), self.urgent(u as usize))
        })
    }

    /// Moves vehicle `v`, `qi`-th on `lane`, onto `target` beside it, with the link it
    /// takes from there.
    fn change_to(&mut self, lane: usize, qi: usize, v: usize, target: LaneIdx) {
        self.count_change(lane, target);
        self.lane_q[lane].remove(qi);
        self.enqueue(target, v as u32);
        let link = self.route_link(v, target);
        self.set_next_link(v, link);
    }

    /// Counts one lane change from `lane` to `target` ([`Engine::lane_changes`]).
    fn count_change(&mut self, lane: usize, target: LaneIdx) {
        self.totals.lane_changes += 1;
        self.lane_changes[lane][0] += 1;
        self.lane_changes[target as usize][1] += 1;
    }

    /// Per lane (by index), the lane changes off it and onto it so far, as SUMO's
    /// `laneData` counts them (`laneChangedFrom`, `laneChangedTo`): every change the
    /// lane changer made, a swap as two, whatever the step the vehicle came onto the
    /// lane in.
    pub fn lane_changes(&self) -> &[[u32; 2]] {
        &self.lane_changes
    }

    /// Whether vehicle `v` waits at its lane's end for a strategic change (SUMO's urgent
    /// changes): it then only needs the follower on the target lane to be able to stop.
    fn urgent(&self, v: usize) -> bool {
        let x = &self.vehs[v];
        x.speed < HALTING_SPEED_MPS
            && self.net.lanes[x.lane as usize].length - x.pos < 2.0 * x.length
    }

    /// Sets what a vehicle that has just come onto `lane` (of a new route edge) needs:
    /// the link it takes at the lane's end and, where the lane-change model may use
    /// them, how far each lane of the edge leads along its route.
    pub(super) fn enter_edge(&mut self, vi: usize, lane: LaneIdx) {
        let link = self.route_link(vi, lane);
        self.set_next_link(vi, link);
        let x = &self.vehs[vi];
        if x.lc_speed_gain <= 0.0 && x.lc_keep_right <= 0.0 && !self.cfg.sumo_best_lanes {
            return;
        }
        let lanes = &self.net.edge_lanes[self.net.lanes[lane as usize].edge.index()];
        let mut reach = [NO_REACH; LC_LANES];
        if lanes.len() > 1 {
            let rest = self.route_rest(x);
            if self.cfg.sumo_best_lanes {
                // SUMO's own lengths: a lane one change from the best counts in full.
                let edge = self.net.lanes[lane as usize].edge;
                let lengths = self.net.best_lengths(edge, rest, x.class);
                for (r, metres) in reach.iter_mut().zip(lengths) {
                    *r = Reach { steps: 0, metres };
                }
            } else {
                for (r, &l) in reach.iter_mut().zip(lanes) {
                    *r = self.net.reach(l, rest, ROUTE_LOOKAHEAD, x.class);
                }
            }
        }
        self.vehs[vi].edge_reach = reach;
    }

    /// SUMO's best lanes for vehicle `v`, `qi`-th on `lane`, which leads on to its next
    /// edge ([`super::SimConfig::sumo_best_lanes`]): where another lane of the edge leads
    /// farther along its route (`edge_reach`), the neighbouring lane toward the nearest
    /// such lane, if the change is urgent (LC2013's `currentDistDisallows(usableDist,
    /// bestLaneOffset, laDist)`, `usableDist` the length its lane leads less its position
    /// and the best lane's occupation with that of the lane continuing it) or the target
    /// lane is faster (`relativeGain` > 0), and its gaps are secure. An urgent change
    /// that is blocked gets the help of [`Engine::change_lanes`]' strategic changes.
    pub(super) fn toward_best_lane(
        &mut self,
        lane: LaneIdx,
        qi: usize,
        v: usize,
    ) -> Option<LaneIdx> {
        let (lanes, me) = self.neighbour_lanes(lane)?;
        let x = &self.vehs[v];
        let mine = x.edge_reach[me];
        let usable = |k: usize| k < lanes.len().min(LC_LANES) && self.net.allows(lanes[k], x.class);
        let best = (0..lanes.len().min(LC_LANES))
            .filter(|&k| usable(k))
            .map(|k| x.edge_reach[k])
            .fold(mine, |b, r| if r.better_than(b) { r } else { b });
        if !best.better_than(mine) {
            return None;
        }
        let wanted = (0..lanes.len().min(LC_LANES))
            .filter(|&k| usable(k) && !best.better_than(x.edge_reach[k]))
            .min_by_key(|&k| k.abs_diff(me))?;
        let left = wanted > me;
        let step = if left { me + 1 } else { me - 1 };
        if !usable(step) {
            return None;
        }
        let target = lanes[step];
        let offset = wanted.abs_diff(me) as f64;
        // What stands on the best lane and on the lane it continues into.
        let best_lane = lanes[wanted];
        let mut occupation = self.brutto(best_lane);
        if let Some(k) = self.net.route_link(best_lane, self.route_rest(x), x.class) {
            occupation += self.brutto(self.net.links[k as usize].to_lane);
        }
        let la_dist = x.look_ahead_speed * LOOK_FORWARD_S * if left { LOOKAHEAD_LEFT } else { 1.0 }
            + 2.0 * (x.length + x.min_gap);
        let urgent = (mine.metres - x.pos - occupation) / offset < la_dist;
        let v_this = self.expected_own_speed(x, lane, qi);
        let faster = self.expected_speed(x, target).0 > v_this;
        if !(urgent || faster) {
            return None;
        }
        if self.secure_on(target, v, None, self.urgent(v)) {
            return Some(target);
        }
        if urgent {
            self.help_blocked_changer(lane, target, v, offset, left);
        }
        None
    }

    /// What a strategic changer `v` on `lane` whose change toward `target` is urgent and
    /// blocked gets (arguments as [`Engine::change_is_urgent`]): with
    /// [`super::SimConfig::sumo_changer_waits`] its own fall-in-behind and the advice to
    /// its follower there; otherwise, with [`super::SimConfig::sumo_cooperation`], the
    /// follower's help.
    fn help_blocked_changer(
        &mut self,
        lane: LaneIdx,
        target: LaneIdx,
        v: usize,
        offset: f64,
        left: bool,
    ) {
        if self.cfg.sumo_changer_waits {
            if let Some(planned) = self.fall_in_behind(lane, target, v, offset, left) {
                if self.cfg.sumo_cooperation {
                    self.inform_follower(target, v, planned);
                }
            }
        } else if self.cfg.sumo_cooperation {
            self.ask_for_help(target, v);
        }
    }

    /// The speed LC2013 expects vehicle `x`, `qi`-th on its own `lane`, to reach there
    /// behind its leader (the lane's limit for the front vehicle).
    fn expected_own_speed(&self, x: &Veh, lane: LaneIdx, qi: usize) -> f64 {
        let vmax = self.lane_max(x, lane);
        match qi {
            0 => vmax,
            _ => {
                let l = &self.vehs[self.lane_q[lane as usize][qi - 1] as usize];
                let gap = l.pos - l.length - x.pos - x.min_gap;
                krauss::anticipated_follow_speed(&x.p, gap.mx(0.0), l.speed, l.p.decel).mn(vmax)
            }
        }
    }

    /// The speed LC2013 expects vehicle `x` to reach on `lane` behind its leader there
    /// (the nearest vehicle whose front is ahead of `x`'s), and that leader's (gap,
    /// speed) if there is one.
    fn expected_speed(&self, x: &Veh, lane: LaneIdx) -> (f64, Option<(f64, f64)>) {
        let vmax = self.lane_max(x, lane);
        let q = &self.lane_q[lane as usize];
        let ahead = q.partition_point(|&u| self.vehs[u as usize].pos > x.pos);
        let Some(&u) = ahead.checked_sub(1).map(|i| &q[i]) else {
            return (vmax, None);
        };
        let l = &self.vehs[u as usize];
        let gap = l.pos - l.length - x.pos - x.min_gap;
        if gap < 0.0 {
            return (0.0, Some((gap, l.speed)));
        }
        let v = krauss::anticipated_follow_speed(&x.p, gap, l.speed, l.p.decel).mn(vmax);
        (v, Some((gap, l.speed)))
    }

    /// The lanes of `lane`'s edge and `lane`'s index among them, where it has a
    /// neighbour to change to and its index is one the best-lanes lengths cover.
    fn neighbour_lanes(&self, lane: LaneIdx) -> Option<(&[LaneIdx], usize)> {
        let info = &self.net.lanes[lane as usize];
        let lanes = &self.net.edge_lanes[info.edge.index()];
        let me = info.index as usize;
        (lanes.len() >= 2 && me < LC_LANES).then_some((lanes.as_slice(), me))
    }

    /// LC2013's speed-gain and keep-right decision for vehicle `v`, `qi`-th on `lane`
    /// (which leads on): updates its wishes and returns the neighbouring lane it
    /// changes to, if the wish is strong enough and the gaps are secure. Only lanes
    /// that lead at least as far along its route count.
    pub(super) fn speed_gain(&mut self, lane: LaneIdx, qi: usize, v: usize) -> Option<LaneIdx> {
        let (lanes, me) = self.neighbour_lanes(lane)?;
        let x = &self.vehs[v];
        let mine = x.edge_reach[me];
        let vmax = self.lane_max(x, lane);
        let v_this = self.expected_own_speed(x, lane, qi);
        let side = |k: usize| {
            let r = *x.edge_reach.get(k)?;
            (k < lanes.len() && self.net.allows(lanes[k], x.class) && !mine.better_than(r))
                .then(|| (lanes[k], r.metres))
        };
        let (right, left) = (me.checked_sub(1).and_then(side), side(me + 1));
        let time_left = |metres: f64| metres / x.speed.mx(0.1) > SPEED_GAIN_MIN_TIME_S;
        let mut wish = x.gain_wish;
        let mut keep = x.keep_right_wish;
        let mut want = None;
        if let Some((r, metres)) = right {
            let (v_r, lead) = self.expected_speed(x, r);
            let gain = (v_r - v_this) / v_r.mx(RELGAIN_MIN_SPEED);
            if v_this - RIGHT_TOLERANCE_MPS > v_r {
                if wish < 0.0 {
                    wish *= 0.5;
                }
            } else {
                if wish < 0.0 || gain > 0.0 {
                    wish -= gain;
                }
                // Keep right: how long it could drive on there at full speed.
                let accept = KEEP_RIGHT_ACCEPTANCE
                    * (vmax / self.net.lanes[lane as usize].speed.mx(0.1))
                    * x.speed.mx(1.0);
                let full = (metres - krauss::brake_gap(vmax, x.p.decel, x.p.tau)).mx(0.0);
                let mut secs = accept.mn(full / vmax.mx(0.1));
                if let Some((gap, v_lead)) = lead.filter(|l| l.1 < vmax) {
                    let secure = krauss::secure_gap(vmax, x.p.decel, x.p.tau, v_lead, x.p.decel);
                    let g = full.mn(gap - secure);
                    secs = secs.mn(g / (vmax - v_lead));
                }
                keep -= 2.0 * (secs / accept) / KEEP_RIGHT_TIME_S;
            }
            let by_gain = wish * x.lc_speed_gain < -SPEED_GAIN_RIGHT && time_left(metres);
            let by_keep = keep * x.lc_keep_right < -SPEED_GAIN_RIGHT;
            if by_gain || by_keep {
                want = Some(r);
            }
        }
        if let Some((l, metres)) = left.filter(|_| want.is_none()) {
            let (v_l, _) = self.expected_speed(x, l);
            let gain = (v_l - v_this) / v_l.mx(RELGAIN_MIN_SPEED);
            if v_this > v_l {
                if wish > 0.0 {
                    wish *= 0.5;
                }
            } else if v_this == v_l {
                if wish > 0.0 {
                    wish *= 0.8;
                }
            } else {
                wish += gain;
            }
            if wish * x.lc_speed_gain > SPEED_GAIN_LEFT && gain > 1e-3 && time_left(metres) {
                want = Some(l);
            }
        }
        let x = &mut self.vehs[v];
        x.gain_wish = wish;
        x.keep_right_wish = keep;
        want.filter(|&t| self.secure_on(t, v, None, false))
    }

    /// Whether vehicle `v` fits on lane `target` at its position with secure gaps,
    /// ignoring vehicle `exclude`; `urgent` ([`Engine::urgent`]) relaxes the follower's.
    pub(super) fn secure_on(
        &self,
        target: LaneIdx,
        v: usize,
        exclude: Option<u32>,
        urgent: bool,
    ) -> bool {
        let x = &self.vehs[v];
        let mut follower_on_lane = false;
        for &u in &self.lane_q[target as usize] {
            if Some(u) == exclude {
                continue;
            }
            let o = &self.vehs[u as usize];
            follower_on_lane |= o.pos < x.pos;
            if o.pos >= x.pos {
                // A leader: its back must be a secure gap ahead of our front.
                let gap = o.pos - o.length - x.pos;
                let b = x.p.decel.mx(o.p.decel);
                let need = krauss::secure_gap(x.speed, x.p.decel, x.p.tau, o.speed, b) + x.min_gap;
                if gap < need {
                    return false;
                }
            } else {
                // A follower: our back must be a secure gap ahead of its front. A vehicle
                // waiting at the lane end for this change (urgent, as SUMO's strategic
                // changes) only needs the follower to be able to stop in time.
                let gap = x.pos - x.length - o.pos;
                if gap < self.follower_need(x, o, urgent) {
                    return false;
                }
            }
        }
        follower_on_lane || self.secure_from_junction(target, x, exclude, urgent)
    }

    /// The gap follower `o` needs behind changer `x`'s back: a secure gap with its
    /// minGap, or, for a changer waiting at its lane's end (`urgent`), only what lets
    /// it stop in time.
    fn follower_need(&self, x: &Veh, o: &Veh, urgent: bool) -> f64 {
        if urgent {
            krauss::brake_gap(o.speed, o.p.emergency_decel, 0.0) + o.min_gap
        } else {
            let b = o.p.decel.mx(x.p.decel);
            krauss::secure_gap(o.speed, o.p.decel, o.p.tau, x.speed, b) + o.min_gap
        }
    }

    /// Whether changer `x` (ignoring vehicle `exclude`) is a secure gap ahead of the
    /// vehicles about to come onto `target` from the junction behind it (SUMO's
    /// followers on the lanes before: `getFollowersOnConsecutive`): per link into
    /// `target`, the front vehicle on its internal lane, or else the front vehicle of
    /// its lane bound for it. Without this a vehicle changing at the start of a lane
    /// lands in front of one leaving the junction at speed.
    fn secure_from_junction(
        &self,
        target: LaneIdx,
        x: &Veh,
        exclude: Option<u32>,
        urgent: bool,
    ) -> bool {
        let edge = self.net.lanes[target as usize].edge;
        self.net.edge_incoming_links[edge.index()]
            .iter()
            .all(|&lk| {
                let l = &self.net.links[lk as usize];
                if l.to_lane != target {
                    return true;
                }
                let via_len = self.net.lanes[l.via as usize].length;
                let on_via = self.lane_q[l.via as usize].first().map(|&u| (u, via_len));
                let before = || {
                    let &u = self.lane_q[l.from_lane as usize].first()?;
                    let from_len = self.net.lanes[l.from_lane as usize].length;
                    (self.vehs[u as usize].next_link == lk).then_some((u, via_len + from_len))
                };
                let Some((u, ahead_of_it)) = on_via.or_else(before) else {
                    return true;
                };
                if Some(u) == exclude {
                    return true;
                }
                let o = &self.vehs[u as usize];
                let gap = x.pos - x.length + ahead_of_it - o.pos;
                gap >= self.follower_need(x, o, urgent)
            })
    }
}
