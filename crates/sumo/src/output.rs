//! Reading SUMO's outputs: `tripinfo.xml` and `edgedata.xml`.

use crate::SumoError;
use quick_xml::events::Event;
use quick_xml::Reader;
use std::collections::BTreeMap;
use std::path::Path;

/// One completed trip from `tripinfo.xml`.
#[derive(Debug, Clone, PartialEq)]
pub struct TripInfo {
    /// Vehicle id.
    pub id: String,
    /// Actual departure (s).
    pub depart: f64,
    /// Arrival (s).
    pub arrival: f64,
    /// Travel time (s).
    pub duration: f64,
    /// Seconds with speed ≤ 0.1 m/s.
    pub waiting_time: f64,
}

/// Totals of one edge from `edgedata.xml` (summed over intervals).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct EdgeData {
    /// Vehicles that entered the edge.
    pub entered: f64,
    /// Vehicles that left it.
    pub left: f64,
    /// Σ seconds vehicles halted on it.
    pub waiting_time: f64,
    /// Vehicle-seconds spent on it.
    pub sampled_seconds: f64,
    /// Lane changes off it (`laneChangedFrom`; lanes, not edges, count them).
    pub lane_changed_from: f64,
    /// Lane changes onto it (`laneChangedTo`).
    pub lane_changed_to: f64,
}

fn attrs(e: &quick_xml::events::BytesStart<'_>) -> BTreeMap<String, String> {
    e.attributes()
        .flatten()
        .map(|a| {
            (
                String::from_utf8_lossy(a.key.as_ref()).into_owned(),
                String::from_utf8_lossy(&a.value).into_owned(),
            )
        })
        .collect()
}

fn for_each_element(
    path: &Path,
    mut f: impl FnMut(&str, BTreeMap<String, String>) -> Result<(), String>,
) -> Result<(), SumoError> {
    let text = std::fs::read_to_string(path).map_err(|e| SumoError::io(path, e))?;
    let mut r = Reader::from_str(&text);
    let perr = |message: String| SumoError::Parse {
        path: path.display().to_string(),
        message,
    };
    loop {
        match r.read_event() {
            Ok(Event::Start(e)) | Ok(Event::Empty(e)) => {
                let name = String::from_utf8_lossy(e.name().as_ref()).into_owned();
                f(&name, attrs(&e)).map_err(perr)?;
            }
            Ok(Event::Eof) => return Ok(()),
            Ok(_) => {}
            Err(e) => return Err(perr(e.to_string())),
        }
    }
}

fn num(a: &BTreeMap<String, String>, k: &str) -> Result<f64, String> {
    a.get(k)
        .ok_or_else(|| format!("missing attribute {k}"))?
        .parse::<f64>()
        .map_err(|e| format!("attribute {k}: {e}"))
}

/// Reads every `<tripinfo>`.
pub fn read_tripinfo(path: &Path) -> Result<Vec<TripInfo>, SumoError> {
    let mut out = Vec::new();
    for_each_element(path, |name, a| {
        if name == "tripinfo" {
            out.push(TripInfo {
                id: a.get("id").cloned().unwrap_or_default(),
                depart: num(&a, "depart")?,
                arrival: num(&a, "arrival")?,
                duration: num(&a, "duration")?,
                waiting_time: num(&a, "waitingTime")?,
            });
        }
        Ok(())
    })?;
    Ok(out)
}

/// Reads `<edge>` totals of an edge-data file, summed over its intervals.
pub fn read_edgedata(path: &Path) -> Result<BTreeMap<String, EdgeData>, SumoError> {
    read_totals(path, "edge")
}

/// Reads a `laneData` output (`lanedata.xml`): totals per lane id, summed over its
/// intervals, as [`read_edgedata`] reads edges.
pub fn read_lanedata(path: &Path) -> Result<BTreeMap<String, EdgeData>, SumoError> {
    read_totals(path, "lane")
}

/// The totals of every `element` (`edge` or `lane`) of a meandata output, by id.
fn read_totals(path: &Path, element: &str) -> Result<BTreeMap<String, EdgeData>, SumoError> {
    let mut out: BTreeMap<String, EdgeData> = BTreeMap::new();
    for_each_element(path, |name, a| {
        if name == element {
            let id = a.get("id").cloned().ok_or("element without id")?;
            let get = |k: &str| a.get(k).and_then(|v| v.parse::<f64>().ok()).unwrap_or(0.0);
            let e = out.entry(id).or_default();
            e.entered += get("entered");
            e.left += get("left");
            e.waiting_time += get("waitingTime");
            e.sampled_seconds += get("sampledSeconds");
            e.lane_changed_from += get("laneChangedFrom");
            e.lane_changed_to += get("laneChangedTo");
        }
        Ok(())
    })?;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A laneData output nests lanes in edges: the lanes are read, by lane id, and the
    /// intervals summed; the edge reader of the same file finds its bare edges only.
    #[test]
    fn lane_totals_sum_over_intervals() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("lanedata.xml");
        std::fs::write(
            &p,
            r#"<meandata>
    <interval begin="0.00" end="1800.00" id="lanes">
        <edge id="5to6">
            <lane id="5to6_0" sampledSeconds="100.5" waitingTime="40" entered="3" left="2" laneChangedTo="2"/>
            <lane id="5to6_1" sampledSeconds="10" waitingTime="0" entered="1" left="1"/>
        </edge>
    </interval>
    <interval begin="1800.00" end="3600.00" id="lanes">
        <edge id="5to6">
            <lane id="5to6_0" sampledSeconds="50" waitingTime="20.5" entered="1" left="2"/>
        </edge>
    </interval>
</meandata>
"#,
        )
        .unwrap();
        let lanes = read_lanedata(&p).unwrap();
        assert_eq!(lanes.len(), 2);
        let l0 = &lanes["5to6_0"];
        assert_eq!((l0.sampled_seconds, l0.waiting_time), (150.5, 60.5));
        assert_eq!((l0.entered, l0.left), (4.0, 4.0));
        assert_eq!((l0.lane_changed_from, l0.lane_changed_to), (0.0, 2.0));
        assert_eq!(lanes["5to6_1"].sampled_seconds, 10.0);
        let edges = read_edgedata(&p).unwrap();
        assert_eq!(
            edges["5to6"],
            EdgeData::default(),
            "no totals on the wrapping edge"
        );
    }
}
