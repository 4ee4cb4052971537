//! A thin, strict TraCI client (SPEC Appendix B).
//!
//! Wire format: a message is a big-endian `u32` total length (counting itself) followed
//! by commands; a command is `[u8 len][u8 id][payload]`, or `[0][i32 len][id][payload]`
//! when longer than 255 bytes. SUMO answers every command with a status
//! `[len][id][0x00 ok | 0x01 not implemented | 0xFF error][string]`; a get is then
//! followed by `[id + 0x10][var][object id][type][value]`. Values are typed; an unknown
//! type is an error, never a silent skip.
//!
//! Subscriptions are the fast path: their results arrive with every `simulationStep`
//! reply and are decoded into [`SubscriptionResult`]s. Every read has a timeout, so a
//! SUMO that dies mid-run is a clear error, never a hang.

use std::io::{Read, Write};
use std::net::{SocketAddr, TcpStream};
use std::time::Duration;
use thiserror::Error;

mod codec;

/// TraCI command ids used by vclight.
pub mod cmd {
    /// getVersion.
    pub const GET_VERSION: u8 = 0x00;
    /// simulationStep.
    pub const SIM_STEP: u8 = 0x02;
    /// close.
    pub const CLOSE: u8 = 0x7F;
    /// Traffic-light get.
    pub const GET_TL: u8 = 0xa2;
    /// Traffic-light set.
    pub const SET_TL: u8 = 0xc2;
    /// Lane get.
    pub const GET_LANE: u8 = 0xa3;
    /// Lane context subscription.
    pub const SUB_LANE_CONTEXT: u8 = 0x83;
    /// Lane variable subscription.
    pub const SUB_LANE: u8 = 0xd3;
    /// Vehicle get.
    pub const GET_VEHICLE: u8 = 0xa4;
    /// Vehicle variable subscription.
    pub const SUB_VEHICLE: u8 = 0xd4;
    /// Simulation get.
    pub const GET_SIM: u8 = 0xab;
    /// Simulation variable subscription.
    pub const SUB_SIM: u8 = 0xdb;
    /// Junction context subscription.
    pub const SUB_JUNCTION_CONTEXT: u8 = 0x89;
}

/// TraCI variable ids used by vclight.
pub mod var {
    /// Id list.
    pub const ID_LIST: u8 = 0x00;
    /// Id count.
    pub const ID_COUNT: u8 = 0x01;
    /// Lane: vehicles last step.
    pub const LAST_STEP_VEHICLE_NUMBER: u8 = 0x10;
    /// Lane: vehicle ids last step.
    pub const LAST_STEP_VEHICLE_ID_LIST: u8 = 0x12;
    /// Lane: halting vehicles last step.
    pub const LAST_STEP_HALTING_NUMBER: u8 = 0x14;
    /// Traffic light: red/yellow/green state.
    pub const TL_RED_YELLOW_GREEN_STATE: u8 = 0x20;
    /// Traffic light: controlled lanes.
    pub const TL_CONTROLLED_LANES: u8 = 0x26;
    /// Vehicle speed.
    pub const SPEED: u8 = 0x40;
    /// Vehicle length.
    pub const LENGTH: u8 = 0x44;
    /// Vehicle lane id.
    pub const LANE_ID: u8 = 0x51;
    /// Vehicle position on its lane.
    pub const LANE_POSITION: u8 = 0x56;
    /// Vehicle fuel consumption (mg/s).
    pub const FUEL: u8 = 0x65;
    /// Simulation time (s).
    pub const TIME: u8 = 0x66;
    /// Departed vehicle ids.
    pub const DEPARTED_IDS: u8 = 0x74;
    /// Vehicles starting to teleport.
    pub const TELEPORT_STARTING_IDS: u8 = 0x76;
    /// Arrived vehicle ids.
    pub const ARRIVED_IDS: u8 = 0x7a;
    /// Vehicle waiting time.
    pub const WAITING_TIME: u8 = 0x7a;
    /// Minimum number of expected vehicles.
    pub const MIN_EXPECTED: u8 = 0x7d;
    /// Vehicle accumulated waiting time.
    pub const ACCUMULATED_WAITING_TIME: u8 = 0x87;
}

/// Type tags.
pub mod ty {
    /// Unsigned byte.
    pub const UBYTE: u8 = 0x07;
    /// Signed byte.
    pub const BYTE: u8 = 0x08;
    /// i32.
    pub const INT: u8 = 0x09;
    /// f64.
    pub const DOUBLE: u8 = 0x0B;
    /// String.
    pub const STRING: u8 = 0x0C;
    /// String list.
    pub const STRING_LIST: u8 = 0x0E;
    /// Compound.
    pub const COMPOUND: u8 = 0x0F;
    /// Double list.
    pub const DOUBLE_LIST: u8 = 0x10;
}

/// "From now" / "forever" in subscription begin/end times.
pub const INVALID_DOUBLE: f64 = -1073741824.0;

/// A TraCI failure.
#[derive(Debug, Error)]
pub enum TraciError {
    /// The connection failed, timed out or closed (SUMO exited or crashed).
    #[error("TraCI connection: {0}")]
    Io(#[from] std::io::Error),
    /// SUMO answered a command with an error status.
    #[error("SUMO refused command 0x{cmd:02x}: {message}")]
    Refused {
        /// Command id.
        cmd: u8,
        /// SUMO's message.
        message: String,
    },
    /// The bytes do not follow the protocol.
    #[error("TraCI protocol: {0}")]
    Protocol(String),
}

pub(crate) type Result<T> = std::result::Result<T, TraciError>;

pub use codec::*;

/// A TraCI connection.
#[derive(Debug)]
pub struct Client {
    stream: TcpStream,
    inbuf: Vec<u8>,
}

impl Client {
    /// Connects to SUMO at `addr`, retrying until `connect_timeout`; every later read and
    /// write times out after `io_timeout`.
    pub fn connect(
        addr: SocketAddr,
        connect_timeout: Duration,
        io_timeout: Duration,
    ) -> Result<Self> {
        let start = std::time::Instant::now();
        let stream = loop {
            match TcpStream::connect_timeout(&addr, Duration::from_millis(500)) {
                Ok(s) => break s,
                Err(e) if start.elapsed() < connect_timeout => {
                    let _ = e;
                    std::thread::sleep(Duration::from_millis(50));
                }
                Err(e) => return Err(TraciError::Io(e)),
            }
        };
        stream.set_nodelay(true)?;
        stream.set_read_timeout(Some(io_timeout))?;
        stream.set_write_timeout(Some(io_timeout))?;
        Ok(Self {
            stream,
            inbuf: Vec::new(),
        })
    }

    /// Sends one message and reads the reply message (without its length prefix).
    pub fn exchange(&mut self, msg: &Writer) -> Result<&[u8]> {
        self.stream.write_all(&msg.finish())?;
        let mut len = [0u8; 4];
        self.stream.read_exact(&mut len)?;
        let total = u32::from_be_bytes(len) as usize;
        if total < 4 {
            return Err(TraciError::Protocol(format!("message length {total}")));
        }
        self.inbuf.resize(total - 4, 0);
        self.stream.read_exact(&mut self.inbuf)?;
        Ok(&self.inbuf)
    }

    /// Reads and checks a status response for `cmd`.
    fn status(r: &mut Reader<'_>, cmd: u8) -> Result<()> {
        let (id, mut body) = r.command()?;
        if id != cmd {
            return Err(TraciError::Protocol(format!(
                "status for 0x{id:02x}, expected 0x{cmd:02x}"
            )));
        }
        let code = body.u8()?;
        let message = body.string()?;
        match code {
            0x00 => Ok(()),
            0x01 => Err(TraciError::Refused {
                cmd,
                message: format!("not implemented: {message}"),
            }),
            _ => Err(TraciError::Refused { cmd, message }),
        }
    }

    /// `getVersion`: (API version, SUMO's version string).
    pub fn version(&mut self) -> Result<(i32, String)> {
        let mut w = Writer::new();
        w.command(cmd::GET_VERSION, &[]);
        let reply = self.exchange(&w)?;
        let mut r = Reader::new(reply);
        Self::status(&mut r, cmd::GET_VERSION)?;
        let (id, mut body) = r.command()?;
        if id != cmd::GET_VERSION {
            return Err(TraciError::Protocol(format!("version reply 0x{id:02x}")));
        }
        Ok((body.i32()?, body.string()?))
    }

    /// A get command: `domain` (0xa2, 0xa3, …), variable, object id.
    pub fn get(&mut self, domain: u8, variable: u8, id: &str) -> Result<Value> {
        let mut w = Writer::new();
        w.command(domain, &Payload::default().u8(variable).string(id).0);
        let reply = self.exchange(&w)?;
        let mut r = Reader::new(reply);
        Self::status(&mut r, domain)?;
        let (rid, mut body) = r.command()?;
        if rid != domain + 0x10 {
            return Err(TraciError::Protocol(format!(
                "get reply 0x{rid:02x} for 0x{domain:02x}"
            )));
        }
        let v = body.u8()?;
        let oid = body.string()?;
        if v != variable || oid != id {
            return Err(TraciError::Protocol(format!(
                "get reply for {oid}/0x{v:02x}"
            )));
        }
        body.value()
    }

    /// Sends several commands in one message and checks every status; returns the
    /// responses that follow the statuses (subscription initial values).
    pub fn batch(&mut self, commands: &[(u8, Vec<u8>)]) -> Result<Vec<SubscriptionResult>> {
        let mut w = Writer::new();
        for (id, p) in commands {
            w.command(*id, p);
        }
        let reply = self.exchange(&w)?.to_vec();
        let mut r = Reader::new(&reply);
        let mut subs = Vec::new();
        for (id, _) in commands {
            Self::status(&mut r, *id)?;
            if (0x80..=0x8f).contains(id) || (0xd0..=0xdf).contains(id) {
                let (rid, body) = r.command()?;
                subs.push(decode_subscription(rid, body)?);
            }
        }
        Ok(subs)
    }

    /// Subscribes to variables of one object (`domain` 0xd3 lane, 0xd4 vehicle, 0xdb
    /// simulation), from now on forever.
    pub fn subscribe_payload(id: &str, vars: &[u8]) -> Vec<u8> {
        let mut p = Payload::default()
            .f64(INVALID_DOUBLE)
            .f64(INVALID_DOUBLE)
            .string(id)
            .u8(vars.len() as u8);
        for &v in vars {
            p = p.u8(v);
        }
        p.0
    }

    /// A context subscription payload: objects of `context_domain` within `range` m of
    /// object `id`.
    pub fn context_payload(id: &str, context_domain: u8, range: f64, vars: &[u8]) -> Vec<u8> {
        let mut p = Payload::default()
            .f64(INVALID_DOUBLE)
            .f64(INVALID_DOUBLE)
            .string(id)
            .u8(context_domain)
            .f64(range)
            .u8(vars.len() as u8);
        for &v in vars {
            p = p.u8(v);
        }
        p.0
    }

    /// The subscriptions both SUMO backends make: every vehicle on each of `lanes`
    /// (a lane-context subscription with a 1 m range, so neighbours 3 m away stay out)
    /// with its lane, position, speed, length and fuel; and the simulation's departed,
    /// arrived and teleporting ids.
    pub fn lane_vehicle_subscriptions<'a>(
        lanes: impl IntoIterator<Item = &'a str>,
    ) -> Vec<(u8, Vec<u8>)> {
        let veh_vars = [
            var::LANE_ID,
            var::LANE_POSITION,
            var::SPEED,
            var::LENGTH,
            var::FUEL,
        ];
        let sim_vars = [
            var::DEPARTED_IDS,
            var::ARRIVED_IDS,
            var::TELEPORT_STARTING_IDS,
        ];
        let mut commands: Vec<(u8, Vec<u8>)> = lanes
            .into_iter()
            .map(|l| {
                (
                    cmd::SUB_LANE_CONTEXT,
                    Self::context_payload(l, cmd::GET_VEHICLE, 1.0, &veh_vars),
                )
            })
            .collect();
        commands.push((cmd::SUB_SIM, Self::subscribe_payload("", &sim_vars)));
        commands
    }

    /// Sends `extra` commands (e.g. a signal change) followed by `simulationStep` in one
    /// message; returns the subscription results of the step.
    pub fn step_with(
        &mut self,
        extra: &[(u8, Vec<u8>)],
        out: &mut Vec<SubscriptionResult>,
    ) -> Result<()> {
        let mut w = Writer::new();
        for (id, p) in extra {
            w.command(*id, p);
        }
        w.command(cmd::SIM_STEP, &Payload::default().f64(0.0).0);
        let reply = self.exchange(&w)?;
        let mut r = Reader::new(reply);
        for (id, _) in extra {
            Self::status(&mut r, *id)?;
        }
        Self::status(&mut r, cmd::SIM_STEP)?;
        let n = r.i32()?;
        if n < 0 {
            return Err(TraciError::Protocol(format!(
                "negative subscription count {n}"
            )));
        }
        out.clear();
        for _ in 0..n {
            let (id, body) = r.command()?;
            out.push(decode_subscription(id, body)?);
        }
        Ok(())
    }

    /// The `setRedYellowGreenState` command payload.
    pub fn tl_state_payload(tls: &str, state: &str) -> Vec<u8> {
        Payload::default()
            .u8(var::TL_RED_YELLOW_GREEN_STATE)
            .string(tls)
            .typed_string(state)
            .0
    }

    /// Closes the connection (SUMO then exits).
    pub fn close(&mut self) -> Result<()> {
        let mut w = Writer::new();
        w.command(cmd::CLOSE, &[]);
        let reply = self.exchange(&w)?.to_vec();
        Self::status(&mut Reader::new(&reply), cmd::CLOSE)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_short_and_long_commands() {
        let mut w = Writer::new();
        w.command(0x02, &Payload::default().f64(0.0).0);
        // Recorded: simulationStep(0) = 00 00 00 0e | 0a 02 00..00 (8 bytes).
        assert_eq!(w.finish(), vec![0, 0, 0, 14, 10, 2, 0, 0, 0, 0, 0, 0, 0, 0]);
        let mut w = Writer::new();
        let big = vec![7u8; 300];
        w.command(0xc2, &big);
        let m = w.finish();
        assert_eq!(&m[..4], &(4u32 + 1 + 4 + 1 + 300).to_be_bytes());
        assert_eq!(m[4], 0);
        assert_eq!(&m[5..9], &306i32.to_be_bytes());
        assert_eq!(m[9], 0xc2);
        let mut r = Reader::new(&m[4..]);
        let (id, body) = r.command().unwrap();
        assert_eq!((id, body.remaining()), (0xc2, 300));
    }

    /// A recorded getVersion reply of SUMO 1.28 (API 22).
    #[test]
    fn decodes_version_reply() {
        let mut reply = vec![7, 0x00, 0x00, 0, 0, 0, 0];
        let name = b"SUMO 1.28.0";
        let mut body = vec![0x00];
        body.extend_from_slice(&22i32.to_be_bytes());
        body.extend_from_slice(&(name.len() as i32).to_be_bytes());
        body.extend_from_slice(name);
        reply.push((body.len() + 1) as u8);
        reply.extend_from_slice(&body);
        let mut r = Reader::new(&reply);
        Client::status(&mut r, 0x00).unwrap();
        let (id, mut b) = r.command().unwrap();
        assert_eq!(id, 0);
        assert_eq!(b.i32().unwrap(), 22);
        assert_eq!(b.string().unwrap(), "SUMO 1.28.0");
    }

    #[test]
    fn error_status_is_refused() {
        let msg = b"Unknown traffic light 'x'";
        let mut reply = vec![(2 + 1 + 4 + msg.len()) as u8, 0xc2, 0xff];
        reply.extend_from_slice(&(msg.len() as i32).to_be_bytes());
        reply.extend_from_slice(msg);
        let err = Client::status(&mut Reader::new(&reply), 0xc2).unwrap_err();
        assert!(err.to_string().contains("Unknown traffic light"), "{err}");
    }

    #[test]
    fn typed_values_and_unknown_type() {
        let mut b = vec![ty::STRING_LIST];
        b.extend_from_slice(&2i32.to_be_bytes());
        for s in ["a", "bc"] {
            b.extend_from_slice(&(s.len() as i32).to_be_bytes());
            b.extend_from_slice(s.as_bytes());
        }
        b.push(ty::DOUBLE);
        b.extend_from_slice(&2.5f64.to_be_bytes());
        b.push(ty::INT);
        b.extend_from_slice(&(-3i32).to_be_bytes());
        b.push(0x42);
        let mut r = Reader::new(&b);
        assert_eq!(
            r.value().unwrap(),
            Value::StrList(vec!["a".into(), "bc".into()])
        );
        assert_eq!(r.value().unwrap(), Value::Double(2.5));
        assert_eq!(r.value().unwrap(), Value::Int(-3));
        let e = r.value().unwrap_err();
        assert!(e.to_string().contains("unknown type 0x42"), "{e}");
        // Truncation is an error too.
        let mut r = Reader::new(&[ty::DOUBLE, 0, 0]);
        assert!(r.value().is_err());
        // A length beyond the buffer is refused before allocating.
        let mut r = Reader::new(&[ty::STRING, 0x7f, 0xff, 0xff, 0xff]);
        assert!(r.value().is_err());
    }

    #[test]
    fn decodes_variable_and_context_subscriptions() {
        // Lane "6to9_0": halting number (int 3).
        let mut p = Payload::default()
            .string("6to9_0")
            .u8(1)
            .u8(var::LAST_STEP_HALTING_NUMBER)
            .u8(0)
            .u8(ty::INT)
            .i32(3)
            .0;
        let r = decode_subscription(0xe3, Reader::new(&p)).unwrap();
        assert_eq!(
            r,
            SubscriptionResult::Variable {
                response: 0xe3,
                id: "6to9_0".into(),
                values: vec![(0x14, Value::Int(3))]
            }
        );
        // Junction "9" context: one vehicle "17" with speed 4.0.
        p = Payload::default()
            .string("9")
            .u8(0xa4)
            .u8(1)
            .i32(1)
            .string("17")
            .u8(var::SPEED)
            .u8(0)
            .u8(ty::DOUBLE)
            .f64(4.0)
            .0;
        match decode_subscription(0x99, Reader::new(&p)).unwrap() {
            SubscriptionResult::Context { objects, .. } => {
                assert_eq!(
                    objects,
                    vec![("17".to_string(), vec![(0x40, Value::Double(4.0))])]
                );
            }
            other => panic!("{other:?}"),
        }
        assert!(decode_subscription(0x42, Reader::new(&p)).is_err());
    }
}
