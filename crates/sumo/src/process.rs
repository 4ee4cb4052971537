//! Starting a SUMO process that listens for TraCI, and connecting to it: one place for
//! the testbed backend and the scenario runs.

use crate::locate::SumoTools;
use crate::traci::Client;
use std::net::{Ipv4Addr, SocketAddr, TcpListener};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::Duration;

/// A running SUMO and its TraCI connection; killed when dropped.
pub(crate) struct Running {
    pub(crate) child: Child,
    pub(crate) client: Client,
    pub(crate) log: PathBuf,
}

impl Drop for Running {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// Tries at most this many ports before giving up on a SUMO that finds each taken.
const PORT_TRIES: usize = 4;

/// Starts `sumo` (or `sumo-gui`) on `config` in `dir` with `args`, logging to
/// `dir/sumo.log`, on a free loopback port, and connects; a SUMO that exits or does not
/// accept the connection within `connect_timeout` is an error with its log's end.
///
/// A port is free when it is picked, but a parallel run can take it before SUMO binds
/// it; SUMO then exits saying the address is in use, and another port is tried.
pub(crate) fn launch(
    tools: &SumoTools,
    gui: bool,
    config: &Path,
    dir: &Path,
    args: &[String],
    io_timeout: Duration,
    connect_timeout: Duration,
) -> Result<Running, String> {
    let mut last = String::new();
    for _ in 0..PORT_TRIES {
        match launch_once(tools, gui, config, dir, args, io_timeout, connect_timeout) {
            Ok(r) => return Ok(r),
            Err((e, true)) => last = e,
            Err((e, false)) => return Err(e),
        }
    }
    Err(last)
}

/// One try of [`launch`]; the error says whether SUMO's port was taken.
fn launch_once(
    tools: &SumoTools,
    gui: bool,
    config: &Path,
    dir: &Path,
    args: &[String],
    io_timeout: Duration,
    connect_timeout: Duration,
) -> Result<Running, (String, bool)> {
    let port = TcpListener::bind((Ipv4Addr::LOCALHOST, 0))
        .and_then(|l| l.local_addr())
        .map_err(|e| (format!("no free port: {e}"), false))?
        .port();
    let log = dir.join("sumo.log");
    let log_file =
        std::fs::File::create(&log).map_err(|e| (format!("{}: {e}", log.display()), false))?;
    let prog = tools.tool(if gui { "sumo-gui" } else { "sumo" });
    let mut c = Command::new(&prog);
    c.arg("-c")
        .arg(config)
        .args(["--remote-port", &port.to_string()])
        .args(args)
        .current_dir(dir)
        .stdin(Stdio::null())
        .stdout(log_file.try_clone().map_err(|e| (e.to_string(), false))?)
        .stderr(log_file);
    let mut child = c
        .spawn()
        .map_err(|e| (format!("cannot start {}: {e}", prog.display()), false))?;
    let addr = SocketAddr::from((Ipv4Addr::LOCALHOST, port));
    let started = std::time::Instant::now();
    loop {
        match Client::connect(addr, Duration::from_millis(200), io_timeout) {
            Ok(client) => return Ok(Running { child, client, log }),
            Err(e) => {
                let exited = child.try_wait().ok().flatten();
                if exited.is_some() || started.elapsed() > connect_timeout {
                    let _ = child.kill();
                    let status = child.wait().map(|s| s.to_string()).unwrap_or_default();
                    let tail = std::fs::read_to_string(&log)
                        .map(|s| crate::export::tail(&s))
                        .unwrap_or_default();
                    let taken = exited.is_some() && tail.contains("Address already in use");
                    return Err((
                        format!(
                            "SUMO did not accept a TraCI connection ({status}): {e}; SUMO log: {tail}"
                        ),
                        taken,
                    ));
                }
            }
        }
    }
}
