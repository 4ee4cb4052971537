//! `vclight serve --site` and `vclight decide --site`: site files read and checked
//! against the model at start-up.

use super::{ok, vclight};

/// A testbed model given the T junction's site (written by `vclight scenario site`)
/// is refused at start-up, by `serve` and by `decide` (`INTERSECTION=FILE` form),
/// naming the site file and the difference; a missing site file is named (exit 2).
#[test]
fn serve_checks_its_sites_against_the_model() {
    let tmp = tempfile::tempdir().unwrap();
    let m = tmp.path().join("m");
    let out = vclight(&[
        "train",
        "--episodes",
        "1",
        "--horizon",
        "120",
        "--envs",
        "1",
        "--quiet",
        "--out",
        m.to_str().unwrap(),
    ]);
    ok(&out);
    let site = tmp.path().join("c.site.json");
    let t = format!(
        "{}/../../scenarios/tjunction/tjunction.sumocfg",
        env!("CARGO_MANIFEST_DIR")
    );
    let out = vclight(&[
        "scenario",
        "site",
        &t,
        "--tls",
        "C",
        "--out",
        site.to_str().unwrap(),
    ]);
    ok(&out);
    let m = m.to_str().unwrap();
    let s = site.to_str().unwrap();
    let out = vclight(&["serve", "--model", m, "--site", s, "--addr", "127.0.0.1:0"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("c.site.json") && err.contains("testbed's node 9") && err.contains("5 rows"),
        "{err}"
    );
    let frame = tmp.path().join("f.json");
    std::fs::write(&frame, "{}").unwrap();
    let arg = format!("junction-c={s}");
    let f = frame.to_str().unwrap();
    let out = vclight(&["decide", "--model", m, "--site", &arg, "--frame", f]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("\"junction-c\"") && err.contains("testbed's node 9"),
        "{err}"
    );
    let gone = tmp.path().join("gone.json");
    let out = vclight(&["serve", "--model", m, "--site", gone.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--site: site file") && err.contains("gone.json"),
        "{err}"
    );
}
