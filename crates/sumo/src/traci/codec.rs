//! The TraCI wire codec: typed values, a bounds-checked reader, the message writer
//! (short and long command framing) and subscription-result decoding. Pure byte
//! handling, no I/O: the client in the parent module sends and receives.

use super::{ty, Result, TraciError};

/// A typed TraCI value.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// 0x07.
    UByte(u8),
    /// 0x08.
    Byte(i8),
    /// 0x09.
    Int(i32),
    /// 0x0B.
    Double(f64),
    /// 0x0C.
    Str(String),
    /// 0x0E.
    StrList(Vec<String>),
    /// 0x0F.
    Compound(Vec<Value>),
    /// 0x10.
    DoubleList(Vec<f64>),
}

impl Value {
    /// The number, for int and double values.
    pub fn as_f64(&self) -> Result<f64> {
        match self {
            Value::Double(x) => Ok(*x),
            Value::Int(x) => Ok(*x as f64),
            other => Err(TraciError::Protocol(format!(
                "expected a number, got {other:?}"
            ))),
        }
    }

    /// The string.
    pub fn as_str(&self) -> Result<&str> {
        match self {
            Value::Str(s) => Ok(s),
            other => Err(TraciError::Protocol(format!(
                "expected a string, got {other:?}"
            ))),
        }
    }

    /// The string list.
    pub fn as_str_list(&self) -> Result<&[String]> {
        match self {
            Value::StrList(s) => Ok(s),
            other => Err(TraciError::Protocol(format!(
                "expected a string list, got {other:?}"
            ))),
        }
    }
}

/// Reads big-endian TraCI data from a byte slice, failing on truncation.
#[derive(Debug)]
pub struct Reader<'a> {
    buf: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    /// A reader over `buf`.
    pub fn new(buf: &'a [u8]) -> Self {
        Self { buf, pos: 0 }
    }

    /// Bytes left.
    pub fn remaining(&self) -> usize {
        self.buf.len() - self.pos
    }

    /// Current offset.
    pub fn pos(&self) -> usize {
        self.pos
    }

    fn take(&mut self, n: usize) -> Result<&'a [u8]> {
        if self.remaining() < n {
            return Err(TraciError::Protocol(format!(
                "truncated: needed {n} bytes at offset {}, {} left",
                self.pos,
                self.remaining()
            )));
        }
        let s = &self.buf[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }

    /// u8.
    pub fn u8(&mut self) -> Result<u8> {
        Ok(self.take(1)?[0])
    }

    /// i32.
    pub fn i32(&mut self) -> Result<i32> {
        Ok(i32::from_be_bytes(
            self.take(4)?.try_into().expect("4 bytes"),
        ))
    }

    /// f64.
    pub fn f64(&mut self) -> Result<f64> {
        Ok(f64::from_be_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }

    fn count(&mut self, what: &str) -> Result<usize> {
        let n = self.i32()?;
        if n < 0 || n as usize > self.remaining() {
            return Err(TraciError::Protocol(format!(
                "{what} length {n} at offset {}",
                self.pos
            )));
        }
        Ok(n as usize)
    }

    /// Length-prefixed string.
    pub fn string(&mut self) -> Result<String> {
        let n = self.count("string")?;
        let b = self.take(n)?;
        String::from_utf8(b.to_vec())
            .map_err(|e| TraciError::Protocol(format!("string not UTF-8: {e}")))
    }

    /// A typed value: the type tag, then the value.
    pub fn value(&mut self) -> Result<Value> {
        let t = self.u8()?;
        self.value_of(t)
    }

    fn value_of(&mut self, t: u8) -> Result<Value> {
        Ok(match t {
            ty::UBYTE => Value::UByte(self.u8()?),
            ty::BYTE => Value::Byte(self.u8()? as i8),
            ty::INT => Value::Int(self.i32()?),
            ty::DOUBLE => Value::Double(self.f64()?),
            ty::STRING => Value::Str(self.string()?),
            ty::STRING_LIST => {
                let n = self.count("string list")?;
                let mut v = Vec::with_capacity(n);
                for _ in 0..n {
                    v.push(self.string()?);
                }
                Value::StrList(v)
            }
            ty::COMPOUND => {
                let n = self.count("compound")?;
                let mut v = Vec::with_capacity(n);
                for _ in 0..n {
                    v.push(self.value()?);
                }
                Value::Compound(v)
            }
            ty::DOUBLE_LIST => {
                let n = self.count("double list")?;
                let mut v = Vec::with_capacity(n);
                for _ in 0..n {
                    v.push(self.f64()?);
                }
                Value::DoubleList(v)
            }
            other => {
                return Err(TraciError::Protocol(format!(
                    "unknown type 0x{other:02x} at offset {}",
                    self.pos - 1
                )))
            }
        })
    }

    /// A command header; returns `(command id, payload reader)` and advances past it.
    pub fn command(&mut self) -> Result<(u8, Reader<'a>)> {
        let start = self.pos;
        let short = self.u8()? as usize;
        let (len, header) = if short == 0 {
            (self.i32()? as usize, 5)
        } else {
            (short, 1)
        };
        if len < header + 1 || len - header > self.remaining() {
            return Err(TraciError::Protocol(format!(
                "command length {len} at offset {start}"
            )));
        }
        let id = self.u8()?;
        let body = self.take(len - header - 1)?;
        Ok((id, Reader::new(body)))
    }
}

/// Builds TraCI commands into a message buffer.
#[derive(Debug, Default, Clone)]
pub struct Writer {
    buf: Vec<u8>,
}

impl Writer {
    /// An empty message.
    pub fn new() -> Self {
        Self::default()
    }

    /// Appends a command with `id` and `payload`, short or long form by size.
    pub fn command(&mut self, id: u8, payload: &[u8]) -> &mut Self {
        let len = payload.len() + 2;
        if len <= 255 {
            self.buf.push(len as u8);
        } else {
            self.buf.push(0);
            self.buf
                .extend_from_slice(&((payload.len() + 6) as i32).to_be_bytes());
        }
        self.buf.push(id);
        self.buf.extend_from_slice(payload);
        self
    }

    /// The framed message (u32 total length first).
    pub fn finish(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(self.buf.len() + 4);
        out.extend_from_slice(&((self.buf.len() + 4) as u32).to_be_bytes());
        out.extend_from_slice(&self.buf);
        out
    }
}

/// Payload builder helpers.
#[derive(Debug, Default, Clone)]
pub struct Payload(pub Vec<u8>);

impl Payload {
    /// u8.
    pub fn u8(mut self, x: u8) -> Self {
        self.0.push(x);
        self
    }
    /// i32.
    pub fn i32(mut self, x: i32) -> Self {
        self.0.extend_from_slice(&x.to_be_bytes());
        self
    }
    /// f64.
    pub fn f64(mut self, x: f64) -> Self {
        self.0.extend_from_slice(&x.to_be_bytes());
        self
    }
    /// Untyped string.
    pub fn string(mut self, s: &str) -> Self {
        self.0.extend_from_slice(&(s.len() as i32).to_be_bytes());
        self.0.extend_from_slice(s.as_bytes());
        self
    }
    /// Typed double.
    pub fn typed_f64(self, x: f64) -> Self {
        self.u8(ty::DOUBLE).f64(x)
    }
    /// Typed string.
    pub fn typed_string(self, s: &str) -> Self {
        self.u8(ty::STRING).string(s)
    }
}

/// Results of one subscription in a step reply.
#[derive(Debug, Clone, PartialEq)]
pub enum SubscriptionResult {
    /// A variable subscription: object id and `(variable, value)` pairs.
    Variable {
        /// Response id (`0xe0..`).
        response: u8,
        /// Object.
        id: String,
        /// Values.
        values: Vec<(u8, Value)>,
    },
    /// A context subscription: the objects around the centre, each with its values.
    Context {
        /// Response id (`0x90..`).
        response: u8,
        /// Centre object.
        id: String,
        /// Objects with their values.
        objects: Vec<(String, Vec<(u8, Value)>)>,
    },
}

/// Decodes one subscription result command.
pub fn decode_subscription(id: u8, mut r: Reader<'_>) -> Result<SubscriptionResult> {
    let is_variable = (0xe0..=0xef).contains(&id);
    let is_context = (0x90..=0x9f).contains(&id);
    if !is_variable && !is_context {
        return Err(TraciError::Protocol(format!(
            "unexpected subscription response 0x{id:02x}"
        )));
    }
    let object = r.string()?;
    if is_variable {
        let n = r.u8()?;
        let mut values = Vec::with_capacity(n as usize);
        for _ in 0..n {
            let v = r.u8()?;
            let status = r.u8()?;
            let val = r.value()?;
            if status != 0 {
                return Err(TraciError::Refused {
                    cmd: id,
                    message: format!("{object} var 0x{v:02x}: {val:?}"),
                });
            }
            values.push((v, val));
        }
        return Ok(SubscriptionResult::Variable {
            response: id,
            id: object,
            values,
        });
    }
    let _domain = r.u8()?;
    let n_vars = r.u8()?;
    let n_obj = r.i32()?;
    if n_obj < 0 {
        return Err(TraciError::Protocol(format!(
            "negative object count {n_obj}"
        )));
    }
    let mut objects = Vec::with_capacity(n_obj as usize);
    for _ in 0..n_obj {
        let oid = r.string()?;
        let mut values = Vec::with_capacity(n_vars as usize);
        for _ in 0..n_vars {
            let v = r.u8()?;
            let status = r.u8()?;
            let val = r.value()?;
            if status != 0 {
                return Err(TraciError::Refused {
                    cmd: id,
                    message: format!("{oid} var 0x{v:02x}: {val:?}"),
                });
            }
            values.push((v, val));
        }
        objects.push((oid, values));
    }
    Ok(SubscriptionResult::Context {
        response: id,
        id: object,
        objects,
    })
}
