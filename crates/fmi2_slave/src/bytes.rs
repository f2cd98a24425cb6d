//! The one state serialiser of the project's FMUs: little-endian values without pointers
//! ([`Writer`], [`Reader`], the [`Encode`] / [`Decode`] traits) inside a sealed envelope
//! ([`seal`], [`open`]) that carries the model's identity, a format version and a checksum, so
//! that a state of another model, of another format version or a corrupted one is refused (the
//! runtime turns the error into fmi2Error).
//!
//! Envelope layout: magic `BCSTATE\0` (8 bytes), identity length u32 and its UTF-8 bytes, format
//! version u32, body length u64, the body, then the 64-bit FNV-1a checksum of everything before it.

/// Appends little-endian values to a byte vector.
#[derive(Default)]
pub struct Writer {
    /// The bytes written so far.
    pub buf: Vec<u8>,
}

impl Writer {
    /// An empty writer.
    pub fn new() -> Self {
        Self::default()
    }
    /// One byte.
    pub fn u8(&mut self, x: u8) -> &mut Self {
        self.buf.push(x);
        self
    }
    /// A little-endian u32.
    pub fn u32(&mut self, x: u32) -> &mut Self {
        self.buf.extend_from_slice(&x.to_le_bytes());
        self
    }
    /// A little-endian u64.
    pub fn u64(&mut self, x: u64) -> &mut Self {
        self.buf.extend_from_slice(&x.to_le_bytes());
        self
    }
    /// A little-endian f64 (bit pattern preserved, NaN included).
    pub fn f64(&mut self, x: f64) -> &mut Self {
        self.buf.extend_from_slice(&x.to_le_bytes());
        self
    }
    /// A length-prefixed f64 slice.
    pub fn f64s(&mut self, xs: &[f64]) -> &mut Self {
        self.u64(xs.len() as u64);
        for &x in xs {
            self.f64(x);
        }
        self
    }
    /// A length-prefixed byte blob.
    pub fn blob(&mut self, b: &[u8]) -> &mut Self {
        self.u64(b.len() as u64);
        self.buf.extend_from_slice(b);
        self
    }
    /// Any [`Encode`] value.
    pub fn put<T: Encode + ?Sized>(&mut self, x: &T) -> &mut Self {
        x.encode(self);
        self
    }
    /// The bytes.
    pub fn finish(self) -> Vec<u8> {
        self.buf
    }
}

/// Reads what [`Writer`] wrote; every read checks the remaining length.
pub struct Reader<'a> {
    b: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    /// Read from the start of `b`.
    pub fn new(b: &'a [u8]) -> Self {
        Reader { b, pos: 0 }
    }
    /// The next `n` bytes.
    pub fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self
            .pos
            .checked_add(n)
            .filter(|&e| e <= self.b.len())
            .ok_or_else(|| {
                format!(
                    "truncated state: need {n} bytes at offset {}, have {}",
                    self.pos,
                    self.b.len() - self.pos
                )
            })?;
        let s = &self.b[self.pos..end];
        self.pos = end;
        Ok(s)
    }
    /// One byte.
    pub fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }
    /// A little-endian u32.
    pub fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(
            self.take(4)?.try_into().expect("4 bytes"),
        ))
    }
    /// A little-endian u64.
    pub fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
    /// A little-endian f64.
    pub fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
    /// A length-prefixed f64 slice.
    pub fn f64s(&mut self) -> Result<Vec<f64>, String> {
        let n = self.u64()? as usize;
        if n > (self.b.len() - self.pos) / 8 {
            return Err(format!("truncated state: array of {n} reals"));
        }
        (0..n).map(|_| self.f64()).collect()
    }
    /// A length-prefixed byte blob.
    pub fn blob(&mut self) -> Result<&'a [u8], String> {
        let n = self.u64()?;
        let n = usize::try_from(n).map_err(|_| format!("blob of {n} bytes"))?;
        self.take(n)
    }
    /// Any [`Decode`] value.
    pub fn get<T: Decode>(&mut self) -> Result<T, String> {
        T::decode(self)
    }
    /// Error unless everything was read.
    pub fn finish(&self) -> Result<(), String> {
        if self.pos == self.b.len() {
            Ok(())
        } else {
            Err(format!(
                "{} trailing bytes in the state",
                self.b.len() - self.pos
            ))
        }
    }
}

/// A value that writes itself with a [`Writer`].
pub trait Encode {
    /// Append the value.
    fn encode(&self, w: &mut Writer);
}

/// A value that reads itself back from what its [`Encode`] wrote.
pub trait Decode: Sized {
    /// Read the value.
    fn decode(r: &mut Reader<'_>) -> Result<Self, String>;
}

impl Encode for f64 {
    fn encode(&self, w: &mut Writer) {
        w.f64(*self);
    }
}
impl Decode for f64 {
    fn decode(r: &mut Reader<'_>) -> Result<Self, String> {
        r.f64()
    }
}
impl Encode for u64 {
    fn encode(&self, w: &mut Writer) {
        w.u64(*self);
    }
}
impl Decode for u64 {
    fn decode(r: &mut Reader<'_>) -> Result<Self, String> {
        r.u64()
    }
}
impl Encode for bool {
    fn encode(&self, w: &mut Writer) {
        w.u8(*self as u8);
    }
}
impl Decode for bool {
    fn decode(r: &mut Reader<'_>) -> Result<Self, String> {
        match r.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(format!("bad boolean byte {b}")),
        }
    }
}
impl Encode for [f64] {
    fn encode(&self, w: &mut Writer) {
        w.f64s(self);
    }
}
impl Encode for Vec<f64> {
    fn encode(&self, w: &mut Writer) {
        w.f64s(self);
    }
}
impl Decode for Vec<f64> {
    fn decode(r: &mut Reader<'_>) -> Result<Self, String> {
        r.f64s()
    }
}
impl<T: Encode> Encode for Option<T> {
    fn encode(&self, w: &mut Writer) {
        match self {
            None => {
                w.u8(0);
            }
            Some(x) => {
                w.u8(1);
                x.encode(w);
            }
        }
    }
}
impl<T: Decode> Decode for Option<T> {
    fn decode(r: &mut Reader<'_>) -> Result<Self, String> {
        match r.u8()? {
            0 => Ok(None),
            1 => Ok(Some(T::decode(r)?)),
            b => Err(format!("bad option tag {b}")),
        }
    }
}

const ENVELOPE_MAGIC: &[u8; 8] = b"BCSTATE\0";

/// 64-bit FNV-1a of `b` (stable across platforms, no dependency).
pub fn checksum(b: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &x in b {
        h ^= x as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// Seal a state body: the model's `identity` (its modelIdentifier), the body's format `version`
/// and a checksum around `body`.
pub fn seal(identity: &str, version: u32, body: &[u8]) -> Vec<u8> {
    let mut w = Writer::new();
    w.buf.extend_from_slice(ENVELOPE_MAGIC);
    w.u32(identity.len() as u32);
    w.buf.extend_from_slice(identity.as_bytes());
    w.u32(version).blob(body);
    let sum = checksum(&w.buf);
    w.u64(sum);
    w.finish()
}

/// Seal the [`Encode`] value `x` (see [`seal`]).
pub fn seal_value<T: Encode + ?Sized>(identity: &str, version: u32, x: &T) -> Vec<u8> {
    let mut w = Writer::new();
    x.encode(&mut w);
    seal(identity, version, &w.buf)
}

/// Open what [`seal`] wrote: check the checksum (corruption), the identity (a state of another
/// model) and the version, and return the body.
pub fn open<'a>(identity: &str, version: u32, b: &'a [u8]) -> Result<&'a [u8], String> {
    if b.len() < ENVELOPE_MAGIC.len() + 8 || &b[..ENVELOPE_MAGIC.len()] != ENVELOPE_MAGIC {
        return Err("not a sealed bubble-cosim model state".into());
    }
    let (data, sum) = b.split_at(b.len() - 8);
    let sum = u64::from_le_bytes(sum.try_into().expect("8 bytes"));
    if checksum(data) != sum {
        return Err("the state is corrupted (checksum mismatch)".into());
    }
    let mut r = Reader::new(data);
    r.take(ENVELOPE_MAGIC.len())?;
    let n = r.u32()? as usize;
    let id = r.take(n)?;
    if id != identity.as_bytes() {
        return Err(format!(
            "a state of model {}, this model is {identity}",
            String::from_utf8_lossy(id)
        ));
    }
    let v = r.u32()?;
    if v != version {
        return Err(format!(
            "state format version {v}, this build reads {version}"
        ));
    }
    let body = r.blob()?;
    r.finish()?;
    Ok(body)
}

/// The identity written into a sealed envelope, read without any check (for messages: call it
/// after [`open`] refused the identity, when the checksum held); `None` if `b` is no envelope.
pub fn sealed_identity(b: &[u8]) -> Option<String> {
    let mut r = Reader::new(b.strip_prefix(ENVELOPE_MAGIC.as_slice())?);
    let n = r.u32().ok()? as usize;
    Some(String::from_utf8_lossy(r.take(n).ok()?).into_owned())
}

/// Open a sealed [`Encode`] value (see [`open`]); the whole body must be read.
pub fn open_value<T: Decode>(identity: &str, version: u32, b: &[u8]) -> Result<T, String> {
    let mut r = Reader::new(open(identity, version, b)?);
    let x = T::decode(&mut r)?;
    r.finish()?;
    Ok(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sealed_values_round_trip_and_refuse_others() {
        let x: (Vec<f64>, Option<f64>) = (vec![1.0, -0.0, f64::MAX], Some(2.5));
        let mut w = Writer::new();
        w.put(&x.0).put(&x.1);
        let b = seal("model_a", 3, &w.buf);
        let body = open("model_a", 3, &b).unwrap();
        let mut r = Reader::new(body);
        assert_eq!(r.get::<Vec<f64>>().unwrap(), x.0);
        assert_eq!(r.get::<Option<f64>>().unwrap(), x.1);
        r.finish().unwrap();
        assert!(open("model_b", 3, &b).unwrap_err().contains("model_a"));
        assert_eq!(sealed_identity(&b).as_deref(), Some("model_a"));
        assert_eq!(sealed_identity(b"not a state"), None);
        assert!(open("model_a", 4, &b).unwrap_err().contains("version"));
        for i in 0..b.len() {
            let mut c = b.clone();
            c[i] ^= 0x10;
            assert!(open("model_a", 3, &c).is_err(), "flipped byte {i} accepted");
        }
        assert!(open("model_a", 3, &b[..b.len() - 1]).is_err());
    }
}
