//! Detections → the paper's 3-channel state (§2.2, SPEC §3).
//!
//! The encoder takes plain detections (each vehicle's distance from the stop line, speed
//! and length), never simulator objects, so the same code serves simulation and
//! deployment. Its output is a `[3, lanes, cells]` array, row-major:
//! - channel 0: vehicle count (a vehicle is counted in the cell holding its front);
//! - channel 1: mean speed of the vehicles counted in the cell (m/s, 0 when empty);
//! - channel 2: space occupancy = Σ length of the vehicle parts inside the cell / cell
//!   length (a vehicle straddling a boundary contributes the part inside each cell).
//!
//! A vehicle occupies distances `[front, front + length)`; only vehicles whose front is
//! within `[0, range)` are seen, and only the parts of them inside the range count.
//!
//! [`Normaliser`] implements eq. 6, `x / x_maxhist`, per channel.

use crate::partition::Partition;
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// Number of state channels.
pub const N_CHANNELS: usize = 3;

/// Road length one vehicle takes in a standing queue (m): SUMO's default passenger car,
/// 5 m long with a 2.5 m minimum gap. A cell of length `L` holds `L / 7.5` vehicles at
/// jam density.
pub const JAM_SPACING_M: f64 = 7.5;

/// The speed the physical features divide by (m/s): the testbed's speed limit, and the
/// paper reward's speed normaliser.
pub const PHYSICAL_SPEED_MPS: f64 = 20.0;

/// What the three channels hold.
///
/// - `paper` (SPEC §3): vehicle count, mean speed (m/s), occupancy, normalised by the
///   historical maxima of eq. 6 — which are fitted to the range trained at: at a longer
///   range the last cells are longer, their counts exceed the maxima and clip to 1.
/// - `physical`: the same three quantities in units that mean the same at any range and
///   need no fitted maxima: the count as a density relative to jam density
///   (`count · 7.5 m / cell length`, 1 for a standing queue), the mean speed over 20 m/s,
///   and the occupancy as it is. A model trained with these carries the fixed normaliser
///   [`Normaliser::physical`], so the state does not depend on the range trained at.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Features {
    /// Counts, speeds, occupancies; historical-max normaliser (the paper's).
    #[default]
    Paper,
    /// Jam-relative densities, speed / 20 m/s, occupancies; fixed normaliser.
    Physical,
}

impl Features {
    /// Whether these are the paper's features (left out of saved files, which then read
    /// as the paper's).
    pub fn is_paper(&self) -> bool {
        *self == Features::Paper
    }
}

impl std::fmt::Display for Features {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Features::Paper => "paper",
            Features::Physical => "physical",
        })
    }
}

impl std::str::FromStr for Features {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "paper" => Ok(Features::Paper),
            "physical" => Ok(Features::Physical),
            other => Err(format!(
                "unknown state features {other:?} (paper or physical)"
            )),
        }
    }
}

/// One detected vehicle on one lane (also a deployment frame's vehicle, whose JSON
/// refuses unknown fields).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Detection {
    /// Distance of the front bumper upstream of the stop line (m).
    pub distance_m: f64,
    /// Speed (m/s).
    pub speed_mps: f64,
    /// Vehicle length (m).
    pub length_m: f64,
}

/// A detection or frame the encoder refuses.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum FrameError {
    /// The frame does not have one entry per tensor row.
    #[error("frame has {got} lanes, expected {want}")]
    LaneCount {
        /// Lanes given.
        got: usize,
        /// Lanes expected.
        want: usize,
    },
    /// A number that must be finite and non-negative is not.
    #[error("lane {lane} vehicle {vehicle}: {field} must be finite and {expect}, got {value}")]
    BadValue {
        /// Lane row.
        lane: usize,
        /// Vehicle index within the lane.
        vehicle: usize,
        /// Which field.
        field: &'static str,
        /// What it must be.
        expect: &'static str,
        /// What it is.
        value: f64,
    },
}

impl Detection {
    /// Checks that every field is finite, distance and speed non-negative and length
    /// positive; `lane` and `vehicle` only name the detection in the error.
    pub fn validate(&self, lane: usize, vehicle: usize) -> Result<(), FrameError> {
        let bad = |field, expect, value| {
            Err(FrameError::BadValue {
                lane,
                vehicle,
                field,
                expect,
                value,
            })
        };
        if !(self.distance_m.is_finite() && self.distance_m >= 0.0) {
            return bad("distance_m", "non-negative", self.distance_m);
        }
        if !(self.speed_mps.is_finite() && self.speed_mps >= 0.0) {
            return bad("speed_mps", "non-negative", self.speed_mps);
        }
        if !(self.length_m.is_finite() && self.length_m > 0.0) {
            return bad("length_m", "positive", self.length_m);
        }
        Ok(())
    }
}

/// A `[3, lanes, cells]` state, row-major, raw (not normalised) unless said otherwise.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StateTensor {
    /// Number of lane rows.
    pub lanes: usize,
    /// Number of cells per lane.
    pub cells: usize,
    /// `3 · lanes · cells` values, index `(c · lanes + l) · cells + k`.
    pub data: Vec<f32>,
}

impl StateTensor {
    /// An all-zero tensor.
    pub fn zeros(lanes: usize, cells: usize) -> Self {
        Self {
            lanes,
            cells,
            data: vec![0.0; N_CHANNELS * lanes * cells],
        }
    }

    /// Flat index of `(channel, lane, cell)`.
    #[inline]
    pub fn idx(&self, channel: usize, lane: usize, cell: usize) -> usize {
        (channel * self.lanes + lane) * self.cells + cell
    }

    /// Value at `(channel, lane, cell)`.
    pub fn get(&self, channel: usize, lane: usize, cell: usize) -> f32 {
        self.data[self.idx(channel, lane, cell)]
    }

    /// The values of one channel.
    pub fn channel(&self, c: usize) -> &[f32] {
        let n = self.lanes * self.cells;
        &self.data[c * n..(c + 1) * n]
    }

    /// The same cells with the rows in another order: row `i` of the result is row
    /// `order[i]` here, in every channel (a model reading a junction's rows in its own
    /// order, [`crate::layout::LayoutMap`]).
    pub fn rows_in(&self, order: &[usize]) -> StateTensor {
        let mut out = StateTensor::zeros(order.len(), self.cells);
        for c in 0..N_CHANNELS {
            for (i, &r) in order.iter().enumerate() {
                let (to, from) = (out.idx(c, i, 0), self.idx(c, r, 0));
                out.data[to..to + self.cells].copy_from_slice(&self.data[from..from + self.cells]);
            }
        }
        out
    }
}

/// Encodes one lane's detections into row `lane` of `out` (which must be zeroed there).
/// Vehicles with non-finite or out-of-range fronts are ignored; use
/// [`Detection::validate`] first where bad input must be an error.
pub fn encode_lane(out: &mut StateTensor, lane: usize, vehicles: &[Detection], p: &Partition) {
    encode_row(out, lane, vehicles, p, None);
}

/// Encodes one row whose sensor covers, per cell, `cover[k]` metres of road in all
/// (the row's lane and, with upstream detection, the lanes feeding it, each counted
/// once — see `layout::JunctionLayout::coverage`): occupancy divides by that instead
/// of the cell length; a cell covering no road stays empty.
pub fn encode_row_covered(
    out: &mut StateTensor,
    lane: usize,
    vehicles: &[Detection],
    p: &Partition,
    cover: &[f64],
) {
    assert_eq!(cover.len(), p.n_cells(), "one coverage per cell");
    encode_row(out, lane, vehicles, p, Some(cover));
}

fn encode_row(
    out: &mut StateTensor,
    lane: usize,
    vehicles: &[Detection],
    p: &Partition,
    cover: Option<&[f64]>,
) {
    debug_assert_eq!(out.cells, p.n_cells());
    let range = p.range_m();
    let cells = out.cells;
    let base_count = out.idx(0, lane, 0);
    let base_speed = out.idx(1, lane, 0);
    let base_occ = out.idx(2, lane, 0);
    for v in vehicles {
        let Some(k) = p.cell_of(v.distance_m) else {
            continue;
        };
        if cover.is_some_and(|c| c[k] <= 0.0) {
            continue;
        }
        out.data[base_count + k] += 1.0;
        out.data[base_speed + k] += v.speed_mps as f32;
        // Spread the body [front, front + length) ∩ [0, range) over the cells.
        let rear = (v.distance_m + v.length_m.max(0.0)).min(range);
        let mut j = k;
        while j < cells {
            let (s, e) = p.cell_bounds(j);
            if s >= rear {
                break;
            }
            let part = rear.min(e) - v.distance_m.max(s);
            let road = cover.map_or(e - s, |c| c[j]);
            if part > 0.0 && road > 0.0 {
                out.data[base_occ + j] += (part / road) as f32;
            }
            j += 1;
        }
    }
    for k in 0..cells {
        let n = out.data[base_count + k];
        if n > 0.0 {
            out.data[base_speed + k] /= n;
        }
    }
    if p.features() == Features::Physical {
        for k in 0..cells {
            let (s, e) = p.cell_bounds(k);
            let road = cover.map_or(e - s, |c| c[k]);
            if road > 0.0 {
                out.data[base_count + k] =
                    (out.data[base_count + k] as f64 * JAM_SPACING_M / road) as f32;
            }
            out.data[base_speed + k] =
                (out.data[base_speed + k] as f64 / PHYSICAL_SPEED_MPS) as f32;
        }
    }
}

/// Encodes a frame (one detection list per tensor row) with one partition for all
/// lanes.
pub fn encode<L: AsRef<[Detection]>>(lanes: &[L], p: &Partition) -> StateTensor {
    let mut out = StateTensor::zeros(lanes.len(), p.n_cells());
    for (l, v) in lanes.iter().enumerate() {
        encode_lane(&mut out, l, v.as_ref(), p);
    }
    out
}

/// Encodes a frame whose lanes each have their own partition (a sensor per approach
/// with its own range); every partition must have the same number of cells.
pub fn encode_with<L: AsRef<[Detection]>>(lanes: &[L], partitions: &[&Partition]) -> StateTensor {
    assert_eq!(lanes.len(), partitions.len(), "one partition per lane");
    let cells = partitions.first().map_or(1, |p| p.n_cells());
    let mut out = StateTensor::zeros(lanes.len(), cells);
    for (l, (v, p)) in lanes.iter().zip(partitions).enumerate() {
        assert_eq!(p.n_cells(), cells, "partitions differ in cell count");
        encode_lane(&mut out, l, v.as_ref(), p);
    }
    out
}

/// The smallest maximum a channel starts at, so that normalising never divides by zero.
pub const NORMALISER_FLOOR: f32 = 1e-6;

/// Per-channel historical maxima (eq. 6): updated while training, frozen for
/// evaluation and deployment, saved with the model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Normaliser {
    /// Historical maximum of each channel.
    pub maxima: [f32; N_CHANNELS],
    /// When frozen, [`Normaliser::observe`] changes nothing.
    pub frozen: bool,
    /// Clip normalised values to at most 1 (values above a frozen maximum, e.g. a model
    /// trained at 300 m run at 500 m, where the last cell is longer).
    pub clip: bool,
}

impl Default for Normaliser {
    fn default() -> Self {
        Self {
            maxima: [NORMALISER_FLOOR; N_CHANNELS],
            frozen: false,
            clip: true,
        }
    }
}

impl Normaliser {
    /// The fixed normaliser of [`Features::Physical`]: every maximum 1 and frozen, so
    /// the features pass unchanged (clipped to 1: denser than jam, faster than 20 m/s).
    pub fn physical() -> Self {
        Self {
            maxima: [1.0; N_CHANNELS],
            frozen: true,
            clip: true,
        }
    }

    /// The normaliser a fresh training run of `features` starts from.
    pub fn for_features(features: Features) -> Self {
        match features {
            Features::Paper => Self::default(),
            Features::Physical => Self::physical(),
        }
    }

    /// Raises each channel's maximum to the largest value in `raw` (unless frozen).
    pub fn observe(&mut self, raw: &StateTensor) {
        if self.frozen {
            return;
        }
        for c in 0..N_CHANNELS {
            let m = raw.channel(c).iter().copied().fold(0.0f32, f32::max);
            if m > self.maxima[c] {
                self.maxima[c] = m;
            }
        }
    }

    /// Writes `raw / maxima` into `out` (same shape), clipped to 1 when configured.
    pub fn normalise_into(&self, raw: &StateTensor, out: &mut [f32]) {
        self.normalise_slice(&raw.data, out);
    }

    /// [`Normaliser::normalise_into`] on flat `[3, lanes, cells]` data (channel-major).
    pub fn normalise_slice(&self, raw: &[f32], out: &mut [f32]) {
        assert_eq!(out.len(), raw.len());
        assert_eq!(raw.len() % N_CHANNELS, 0, "data is not 3 channels");
        let n = raw.len() / N_CHANNELS;
        for c in 0..N_CHANNELS {
            let m = self.maxima[c].max(NORMALISER_FLOOR);
            for (o, &x) in out[c * n..(c + 1) * n]
                .iter_mut()
                .zip(&raw[c * n..(c + 1) * n])
            {
                let v = x / m;
                *o = if self.clip { v.min(1.0) } else { v };
            }
        }
    }

    /// [`Normaliser::normalise_slice`] on an input whose last `extra` values are side
    /// features (the phase features, already in `[0, 1]`): those are copied unchanged.
    pub fn normalise_input(&self, raw: &[f32], extra: usize, out: &mut [f32]) {
        let n = raw.len() - extra;
        self.normalise_parts(&raw[..n], &raw[n..], out);
    }

    /// The network input of a raw `state` and its `side` features, written into `out`
    /// (`state.len() + side.len()` values): the state normalised, the side copied.
    pub fn normalise_parts(&self, state: &[f32], side: &[f32], out: &mut [f32]) {
        let n = state.len();
        self.normalise_slice(state, &mut out[..n]);
        out[n..].copy_from_slice(side);
    }

    /// `raw / maxima` as a new tensor.
    pub fn normalise(&self, raw: &StateTensor) -> StateTensor {
        let mut out = StateTensor::zeros(raw.lanes, raw.cells);
        self.normalise_into(raw, &mut out.data);
        out
    }

    /// Merges another normaliser's maxima (parallel environments), taking the larger.
    pub fn merge(&mut self, other: &Normaliser) {
        if self.frozen {
            return;
        }
        for c in 0..N_CHANNELS {
            self.maxima[c] = self.maxima[c].max(other.maxima[c]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn d(distance_m: f64, speed_mps: f64, length_m: f64) -> Detection {
        Detection {
            distance_m,
            speed_mps,
            length_m,
        }
    }

    /// FCL 4 × 25 m over 100 m, one lane:
    /// - car A front 3 m, 0 m/s, 5 m long: cell 0, body [3, 8) → occ0 += 5/25 = 0.2
    /// - car B front 22 m, 2 m/s, 5 m: cell 0, body [22, 27) → occ0 += 3/25, occ1 += 2/25
    /// - truck C front 40 m, 10 m/s, 12 m: cell 1, body [40, 52) → occ1 += 10/25, occ2 += 2/25
    /// - car D front 98 m, 14 m/s, 5 m: cell 3, body [98, 100) inside range → occ3 += 2/25
    /// - car E front 100 m: beyond the range, ignored.
    ///
    /// count = [2, 1, 0, 1]; speed = [(0+2)/2, 10, 0, 14] = [1, 10, 0, 14];
    /// occ = [0.2+0.12, 0.08+0.4, 0.08, 0.08] = [0.32, 0.48, 0.08, 0.08].
    #[test]
    fn fcl_hand_built_frame() {
        let p = Partition::fcl(100.0, 4).unwrap();
        let lane = vec![
            d(3.0, 0.0, 5.0),
            d(22.0, 2.0, 5.0),
            d(40.0, 10.0, 12.0),
            d(98.0, 14.0, 5.0),
            d(100.0, 5.0, 5.0),
        ];
        let t = encode(&[lane], &p);
        assert_eq!(t.channel(0), &[2.0, 1.0, 0.0, 1.0]);
        assert_eq!(t.channel(1), &[1.0, 10.0, 0.0, 14.0]);
        let want = [0.32, 0.48, 0.08, 0.08];
        for (g, w) in t.channel(2).iter().zip(want) {
            assert!((g - w).abs() < 1e-6, "{g} vs {w}");
        }
    }

    /// The same frame with the physical features: counts × 7.5 m / 25 m = [0.6, 0.3, 0,
    /// 0.3] (a cell of 25 m holds 25 / 7.5 = 3.33 cars at jam density); speeds / 20 m/s
    /// = [0.05, 0.5, 0, 0.7]; occupancies unchanged. The physical normaliser passes them
    /// through, clipping only what exceeds 1.
    #[test]
    fn physical_features_by_hand() {
        let p = Partition::fcl(100.0, 4)
            .unwrap()
            .with_features(Features::Physical);
        let lane = vec![
            d(3.0, 0.0, 5.0),
            d(22.0, 2.0, 5.0),
            d(40.0, 10.0, 12.0),
            d(98.0, 14.0, 5.0),
        ];
        let t = encode(&[lane], &p);
        let close = |got: &[f32], want: [f32; 4]| {
            for (g, w) in got.iter().zip(want) {
                assert!((g - w).abs() < 1e-6, "{got:?} vs {want:?}");
            }
        };
        close(t.channel(0), [0.6, 0.3, 0.0, 0.3]);
        close(t.channel(1), [0.05, 0.5, 0.0, 0.7]);
        close(t.channel(2), [0.32, 0.48, 0.08, 0.08]);
        let n = Normaliser::for_features(Features::Physical);
        assert_eq!(n.normalise(&t), t);
        let mut over = t.clone();
        over.data[0] = 1.4;
        assert_eq!(n.normalise(&over).data[0], 1.0);
        // Frozen: training observes nothing into it.
        let mut m = n.clone();
        m.observe(&over);
        assert_eq!(m, n);
        // The same queue reads the same density in a cell twice as long: a standing
        // queue at 7.5 m spacing fills any cell to 1, at 300 m or at 600 m alike.
        for range in [300.0, 600.0] {
            let p = Partition::fcl(range, 1)
                .unwrap()
                .with_features(Features::Physical);
            let queue: Vec<Detection> = (0..(range / 7.5) as usize)
                .map(|i| d(i as f64 * 7.5, 0.0, 5.0))
                .collect();
            assert!((encode(&[queue], &p).data[0] - 1.0).abs() < 1e-6);
        }
        assert_eq!("physical".parse::<Features>(), Ok(Features::Physical));
        assert!("density"
            .parse::<Features>()
            .unwrap_err()
            .contains("paper or physical"));
    }

    /// VCL at d = 500, n = 10: cell 0 is [0, 7), cell 1 [7, 22.6).
    /// A 12 m bus with its front at 5 m covers [5, 17): 2 m of cell 0 (2/7) and 10 m of
    /// cell 1 (10/15.6); it is counted in cell 0. A car on the second lane at exactly
    /// 7 m lies in cell 1 (boundaries belong to the next cell).
    #[test]
    fn vcl_straddling_and_boundary() {
        let p = Partition::vcl(500.0, 10, 7.0).unwrap();
        let t = encode(&[vec![d(5.0, 3.0, 12.0)], vec![d(7.0, 1.5, 5.0)]], &p);
        assert_eq!(t.get(0, 0, 0), 1.0);
        assert_eq!(t.get(1, 0, 0), 3.0);
        let l1 = p.cell_bounds(1).1 - p.cell_bounds(1).0;
        assert!((t.get(2, 0, 0) - 2.0 / 7.0).abs() < 1e-6);
        assert!((t.get(2, 0, 1) as f64 - 10.0 / l1).abs() < 1e-6);
        assert_eq!(t.get(0, 1, 0), 0.0);
        assert_eq!(t.get(0, 1, 1), 1.0);
        assert_eq!(t.get(1, 1, 1), 1.5);
        assert!((t.get(2, 1, 1) as f64 - 5.0 / l1).abs() < 1e-6);
    }

    #[test]
    fn one_cell_per_lane_and_shape() {
        let p = Partition::lane(300.0).unwrap();
        let t = encode(&vec![vec![d(10.0, 4.0, 5.0), d(20.0, 6.0, 5.0)]; 12], &p);
        assert_eq!((t.lanes, t.cells, t.data.len()), (12, 1, 36));
        assert_eq!(t.get(0, 11, 0), 2.0);
        assert_eq!(t.get(1, 11, 0), 5.0);
        assert!((t.get(2, 11, 0) - 10.0 / 300.0).abs() < 1e-7);
    }

    #[test]
    fn normaliser_observe_freeze_clip() {
        let p = Partition::fcl(100.0, 4).unwrap();
        let t = encode(&[vec![d(3.0, 8.0, 5.0), d(4.0, 2.0, 5.0)]], &p);
        let mut n = Normaliser::default();
        n.observe(&t);
        assert_eq!(n.maxima, [2.0, 5.0, 0.4]);
        let out = n.normalise(&t);
        assert_eq!(out.channel(0), &[1.0, 0.0, 0.0, 0.0]);
        n.frozen = true;
        let t2 = encode(&[vec![d(3.0, 10.0, 5.0); 4]], &p);
        n.observe(&t2);
        assert_eq!(n.maxima, [2.0, 5.0, 0.4]);
        assert_eq!(n.normalise(&t2).channel(0)[0], 1.0);
        n.clip = false;
        assert_eq!(n.normalise(&t2).channel(0)[0], 2.0);
        let empty = StateTensor::zeros(1, 4);
        let z = Normaliser::default().normalise(&empty);
        assert!(z.data.iter().all(|v| *v == 0.0));
    }

    #[test]
    fn validate_names_the_field() {
        let e = d(-1.0, 0.0, 5.0).validate(3, 1).unwrap_err();
        assert!(e.to_string().contains("distance_m"), "{e}");
        assert!(d(1.0, f64::NAN, 5.0).validate(0, 0).is_err());
        assert!(d(1.0, 1.0, 0.0).validate(0, 0).is_err());
        assert!(d(1.0, 1.0, 4.0).validate(0, 0).is_ok());
    }
}
