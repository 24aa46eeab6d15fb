//! The serialized FMU state: a versioned, self-checking byte format.
//!
//! Layout (little endian):
//! `magic "RAILFMU\0"` · `u32 format version` · `u32 GUID length` · GUID bytes ·
//! `u64 payload length` · payload · `u32 CRC-32 (IEEE 802.3) of everything before it`.
//! The payload is written by the instance (time, variables) and the model (its state).

const MAGIC: &[u8; 8] = b"RAILFMU\0";
const VERSION: u32 = 1;

/// Appends primitive values to a byte buffer.
#[derive(Default)]
pub struct StateWriter {
    buf: Vec<u8>,
}

impl StateWriter {
    pub fn new() -> Self {
        Self::default()
    }
    pub fn f64(&mut self, x: f64) {
        self.buf.extend_from_slice(&x.to_le_bytes());
    }
    pub fn f64s(&mut self, xs: &[f64]) {
        self.u64(xs.len() as u64);
        for &x in xs {
            self.f64(x);
        }
    }
    pub fn u64(&mut self, x: u64) {
        self.buf.extend_from_slice(&x.to_le_bytes());
    }
    pub fn u32(&mut self, x: u32) {
        self.buf.extend_from_slice(&x.to_le_bytes());
    }
    pub fn i32(&mut self, x: i32) {
        self.buf.extend_from_slice(&x.to_le_bytes());
    }
    pub fn bool(&mut self, x: bool) {
        self.buf.push(x as u8);
    }
    pub fn bytes(&mut self, b: &[u8]) {
        self.u64(b.len() as u64);
        self.buf.extend_from_slice(b);
    }
    pub fn str(&mut self, s: &str) {
        self.bytes(s.as_bytes());
    }
    pub fn into_inner(self) -> Vec<u8> {
        self.buf
    }
}

/// Reads what a [`StateWriter`] wrote; every read checks the remaining length.
pub struct StateReader<'a> {
    buf: &'a [u8],
    pos: usize,
}

impl<'a> StateReader<'a> {
    pub fn new(buf: &'a [u8]) -> Self {
        StateReader { buf, pos: 0 }
    }
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        if self.buf.len() - self.pos < n {
            return Err(format!("FMU state is truncated: needed {} more bytes at offset {}", n, self.pos));
        }
        let s = &self.buf[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }
    pub fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.take(8)?.try_into().unwrap()))
    }
    pub fn f64s_into(&mut self, out: &mut [f64]) -> Result<(), String> {
        let n = self.u64()? as usize;
        if n != out.len() {
            return Err(format!("FMU state holds {} numbers where {} are expected", n, out.len()));
        }
        for x in out.iter_mut() {
            *x = self.f64()?;
        }
        Ok(())
    }
    pub fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.take(8)?.try_into().unwrap()))
    }
    pub fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into().unwrap()))
    }
    pub fn i32(&mut self) -> Result<i32, String> {
        Ok(i32::from_le_bytes(self.take(4)?.try_into().unwrap()))
    }
    pub fn bool(&mut self) -> Result<bool, String> {
        match self.take(1)?[0] {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(format!("FMU state holds {b} where a boolean is expected")),
        }
    }
    pub fn bytes(&mut self) -> Result<&'a [u8], String> {
        let n = self.u64()?;
        let n = usize::try_from(n).map_err(|_| "FMU state length out of range".to_string())?;
        self.take(n)
    }
    pub fn string(&mut self) -> Result<String, String> {
        String::from_utf8(self.bytes()?.to_vec()).map_err(|_| "FMU state holds a string that is not UTF-8".into())
    }
    pub fn finish(&self) -> Result<(), String> {
        if self.pos == self.buf.len() {
            Ok(())
        } else {
            Err(format!("FMU state has {} unexpected trailing bytes", self.buf.len() - self.pos))
        }
    }
}

/// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320), bitwise: states are small.
pub fn crc32(data: &[u8]) -> u32 {
    let mut crc = 0xFFFF_FFFFu32;
    for &b in data {
        crc ^= b as u32;
        for _ in 0..8 {
            let mask = (crc & 1).wrapping_neg();
            crc = (crc >> 1) ^ (0xEDB8_8320 & mask);
        }
    }
    !crc
}

/// Wraps a payload in the self-checking envelope.
pub fn seal(guid: &str, payload: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(payload.len() + guid.len() + 32);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&VERSION.to_le_bytes());
    out.extend_from_slice(&(guid.len() as u32).to_le_bytes());
    out.extend_from_slice(guid.as_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(payload);
    let crc = crc32(&out);
    out.extend_from_slice(&crc.to_le_bytes());
    out
}

/// Checks the envelope and returns the payload.
pub fn open<'a>(guid: &str, bytes: &'a [u8]) -> Result<&'a [u8], String> {
    if bytes.len() < MAGIC.len() + 4 || &bytes[..MAGIC.len()] != MAGIC {
        return Err("these bytes are not a railfmu FMU state (bad magic)".into());
    }
    if bytes.len() < MAGIC.len() + 8 + 8 + 4 {
        return Err(format!("FMU state is truncated ({} bytes)", bytes.len()));
    }
    let (body, crc) = bytes.split_at(bytes.len() - 4);
    let mut r = StateReader::new(&body[MAGIC.len()..]);
    let version = r.u32()?;
    if version != VERSION {
        return Err(format!("FMU state format version {version} is not supported (expected {VERSION})"));
    }
    let glen = r.u32()? as usize;
    let g = r.take(glen).map_err(|_| "FMU state is truncated in its GUID".to_string())?;
    if g != guid.as_bytes() {
        return Err(format!("FMU state belongs to model GUID {} and cannot be restored into GUID {}", String::from_utf8_lossy(g), guid));
    }
    let plen = r.u64()? as usize;
    let payload = r.take(plen).map_err(|_| format!("FMU state is truncated: payload of {plen} bytes announced"))?;
    r.finish().map_err(|_| "FMU state length does not match its header".to_string())?;
    let expected = u32::from_le_bytes(crc.try_into().unwrap());
    if crc32(body) != expected {
        return Err("FMU state checksum mismatch: the bytes are corrupted".into());
    }
    Ok(payload)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crc32_check_value() {
        // The standard check value of CRC-32/ISO-HDLC.
        assert_eq!(crc32(b"123456789"), 0xCBF4_3926);
    }

    #[test]
    fn envelope_round_trip_and_rejections() {
        let sealed = seal("{abc}", b"payload");
        assert_eq!(open("{abc}", &sealed).unwrap(), b"payload");
        assert!(open("{xyz}", &sealed).unwrap_err().contains("GUID"));
        for n in 0..sealed.len() {
            assert!(open("{abc}", &sealed[..n]).is_err(), "truncated at {n} accepted");
        }
        let mut flipped = sealed.clone();
        flipped[20] ^= 0x10;
        assert!(open("{abc}", &flipped).is_err());
        assert!(open("{abc}", b"garbage garbage garbage garbage").unwrap_err().contains("magic"));
    }
}
