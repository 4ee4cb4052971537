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
    let mut out: BTreeMap<String, EdgeData> = BTreeMap::new();
    for_each_element(path, |name, a| {
        if name == "edge" {
            let id = a.get("id").cloned().ok_or("edge without id")?;
            let get = |k: &str| a.get(k).and_then(|v| v.parse::<f64>().ok()).unwrap_or(0.0);
            let e = out.entry(id).or_default();
            e.entered += get("entered");
            e.left += get("left");
            e.waiting_time += get("waitingTime");
            e.sampled_seconds += get("sampledSeconds");
        }
        Ok(())
    })?;
    Ok(out)
}
