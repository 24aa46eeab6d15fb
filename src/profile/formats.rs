//! Profile files: SIMPACK `.prw`/`.prr`, MiniProf `.whl`/`.ban` and plain
//! two-column text (`.txt`, `.dat`, `.csv`), read into the canonical convention of
//! [`super`] and written from it. All files hold millimetres unless they say
//! otherwise (SIMPACK's `units.len.f`).
//!
//! # SIMPACK (`.prw` wheel, `.prr` rail)
//! `!` (or `%`) starts a comment outside quotes. `header.begin` … `header.end` holds
//! `version` and `type` (0 rail, 1 wheel; it must agree with the extension and with a
//! kind the caller gives); `spline.begin` … `spline.end` holds keywords and
//! `point.begin` … `point.end` with one point `y z [weight]` a line (the weight is
//! ignored). The keywords are applied as CONTACT (Vtech CMCC) applies them, in this
//! order: `shift.y`, `shift.z` (user units); `bound.y.min/max` (points outside are
//! dropped) and `bound.z.min/max` (z is clipped), each only when min < max;
//! `mirror.y` (y → −y) and `mirror.z` (z → −z) when 1; `units.len.f` (user length
//! units per metre, default 1); `inversion` (reverses the point order, which the
//! cleaning of [`super::measured`] makes irrelevant). `rotate` ≠ 0 is refused, as by
//! CONTACT, since the sense of SIMPACK's rotation is not established.
//! `approx.smooth` and `point.dist.min` are ignored: the profile is always smoothed
//! with the reader's tolerance and merged at [`super::measured::MERGE_DY`]. The
//! result is CONTACT's canonical form (right side, y towards the field side, z
//! **downwards**), so z is negated into ours. Files are written in mm
//! (`units.len.f = 1000`) without any transformation keywords.
//!
//! # MiniProf (`.whl` wheel, `.ban` rail; Greenwood Engineering)
//! Header lines `Key=Value`, then the data after a blank line (or from the first line
//! that is not `Key=Value`), one point a line, in mm. Keys used: `ColumnDef` (the
//! columns, letters separated by commas: `X` lateral, `Y` vertical; others such as
//! `A` angle, `C` curvature, `K` are skipped; default `X,Y`), `XYPoints` (the number
//! of points, checked), `XOffset`/`Xoffset` and `YOffset`/`Yoffset` (added to X and
//! Y). All other keys (`Side`, `Gauge`, `Grade`, `SuperElevation`, alarm values,
//! calibration data, …) are read over: their effect on the coordinates is not
//! documented publicly, and the inclination keys describe the measurement, not the
//! profile. Neither the sense of the vertical axis nor the side is fixed by the
//! format, so, as CONTACT does, the reader decides from the shape: z is negated when
//! the profile's distinctive extremum (a wheel's flange tip, a rail's crown) is a
//! maximum for a wheel or a minimum for a rail, and a wheel whose flange lies at
//! positive y is mirrored. The origin is the file's (after the offsets).
//!
//! # Plain text (`.txt`, `.dat`, `.csv`)
//! Two columns y, z in mm, already in the canonical convention (as the EN 15302
//! reference profiles of A_WRCC), separated by blanks, TABs, commas or semicolons;
//! `#` starts a comment; one header line (a first line that is not numeric) is
//! allowed; further columns are ignored. The kind must be given or is recognised
//! from the shape (an interior minimum: a wheel's flange; an interior maximum: a
//! rail's crown).

use super::measured::DEFAULT_TOLERANCE;
use super::{Kind, Profile, ProfileError};
use std::fmt::Write as _;
use std::path::Path;

/// A profile file format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Simpack,
    MiniProf,
    Plain,
}

impl Format {
    /// The format and, where the extension fixes it, the kind, from a file name's
    /// extension (case-insensitive).
    pub fn from_path(path: &Path) -> Option<(Format, Option<Kind>)> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        Some(match ext.as_str() {
            "prw" => (Format::Simpack, Some(Kind::Wheel)),
            "prr" => (Format::Simpack, Some(Kind::Rail)),
            "whl" => (Format::MiniProf, Some(Kind::Wheel)),
            "ban" => (Format::MiniProf, Some(Kind::Rail)),
            "txt" | "dat" | "csv" => (Format::Plain, None),
            _ => return None,
        })
    }
}

/// Points read from a file: kind and canonical (y, z) [m] in file order.
#[derive(Clone, Debug, PartialEq)]
pub struct ProfilePoints {
    pub kind: Kind,
    pub name: String,
    pub y: Vec<f64>,
    pub z: Vec<f64>,
}

fn parse_error(source: &str, line: usize, message: impl Into<String>) -> ProfileError {
    ProfileError::Parse { source: source.to_string(), line, message: message.into() }
}

fn number(source: &str, line: usize, text: &str) -> Result<f64, ProfileError> {
    match text.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(parse_error(source, line, format!("\"{}\" is not a number", text.trim()))),
    }
}

/// The kind a caller gives, checked against the one a file states.
fn agree(source: &str, line: usize, given: Option<Kind>, stated: Option<Kind>) -> Result<Option<Kind>, ProfileError> {
    match (given, stated) {
        (Some(g), Some(s)) if g != s => {
            Err(parse_error(source, line, format!("a {} profile was expected, the file holds a {} profile", name_of(g), name_of(s))))
        }
        (g, s) => Ok(s.or(g)),
    }
}

fn name_of(kind: Kind) -> &'static str {
    match kind {
        Kind::Wheel => "wheel",
        Kind::Rail => "rail",
    }
}

/// Splits a data line at blanks, TABs, commas and semicolons.
fn fields(line: &str) -> Vec<&str> {
    line.split(|c: char| c.is_whitespace() || c == ',' || c == ';').filter(|s| !s.is_empty()).collect()
}

// ---------------------------------------------------------------------------------
// SIMPACK

/// The text before a `!` or `%` comment that is not inside single quotes; None when
/// a quote is not closed on its line (the rest of the file would be read as text).
fn strip_simpack_comment(line: &str) -> Option<&str> {
    let mut quoted = false;
    for (i, c) in line.char_indices() {
        match c {
            '\'' => quoted = !quoted,
            '!' | '%' if !quoted => return Some(&line[..i]),
            _ => {}
        }
    }
    (!quoted).then_some(line)
}

/// A SIMPACK switch: 0 or 1, nothing else.
fn flag(source: &str, line: usize, key: &str, value: &str) -> Result<bool, ProfileError> {
    match number(source, line, value)? {
        0.0 => Ok(false),
        1.0 => Ok(true),
        _ => Err(parse_error(source, line, format!("{key} = {value}: 0 or 1 expected"))),
    }
}

/// Reads a SIMPACK profile (module documentation); `kind` is what the caller (or
/// the extension) expects, if anything.
pub fn parse_simpack(text: &str, source: &str, kind: Option<Kind>) -> Result<ProfilePoints, ProfileError> {
    #[derive(PartialEq, Clone, Copy)]
    enum Section {
        Outside,
        Header,
        Spline,
        Points,
    }
    let mut section = Section::Outside;
    let mut seen_spline = false;
    let mut begin_line = 0;
    let mut stated: Option<(Kind, usize)> = None;
    let mut comment = String::new();
    let (mut shift_y, mut shift_z) = (0.0, 0.0);
    let (mut y_min, mut y_max, mut z_min, mut z_max) = (1.0, 0.0, 1.0, 0.0);
    let (mut mirror_y, mut mirror_z, mut inversion) = (false, false, false);
    let mut units = 1.0;
    let mut points: Vec<(f64, f64)> = Vec::new();
    let mut last_line = 0;
    for (index, raw) in text.lines().enumerate() {
        let line = index + 1;
        last_line = line;
        let content = strip_simpack_comment(raw).ok_or_else(|| parse_error(source, line, "a quote (') is not closed on this line"))?.trim();
        if content.is_empty() {
            continue;
        }
        let wrong = |what: &str| {
            let open = match section {
                Section::Outside => String::new(),
                Section::Header => {
                    format!(" (header.begin at line {begin_line} is not closed by header.end)")
                }
                Section::Spline => {
                    format!(" (spline.begin at line {begin_line} is not closed by spline.end)")
                }
                Section::Points => {
                    format!(" (point.begin at line {begin_line} is not closed by point.end)")
                }
            };
            parse_error(source, line, format!("{what} out of place{open}"))
        };
        match content {
            "header.begin" => {
                if section != Section::Outside {
                    return Err(wrong("header.begin"));
                }
                section = Section::Header;
                begin_line = line;
                continue;
            }
            "header.end" => {
                if section != Section::Header {
                    return Err(wrong("header.end"));
                }
                section = Section::Outside;
                continue;
            }
            "spline.begin" => {
                if section != Section::Outside || seen_spline {
                    return Err(wrong("spline.begin"));
                }
                section = Section::Spline;
                seen_spline = true;
                begin_line = line;
                continue;
            }
            "spline.end" => {
                if section != Section::Spline {
                    return Err(wrong("spline.end"));
                }
                section = Section::Outside;
                continue;
            }
            "point.begin" => {
                if section != Section::Spline {
                    return Err(wrong("point.begin"));
                }
                section = Section::Points;
                begin_line = line;
                continue;
            }
            "point.end" => {
                if section != Section::Points {
                    return Err(wrong("point.end"));
                }
                section = Section::Spline;
                continue;
            }
            _ => {}
        }
        if section == Section::Points {
            let f = fields(content);
            if f.len() < 2 || f.len() > 3 {
                return Err(parse_error(source, line, format!("a point needs y, z and an optional weight, found {} values", f.len())));
            }
            points.push((number(source, line, f[0])?, number(source, line, f[1])?));
            if f.len() == 3 {
                number(source, line, f[2])?;
            }
            continue;
        }
        let Some((key, value)) = content.split_once('=') else {
            return Err(parse_error(source, line, format!("unexpected \"{content}\"")));
        };
        let (key, value) = (key.trim(), value.trim());
        match (section, key) {
            (Section::Header, "version") => {
                // The profile format has had one version; another is not this format.
                if number(source, line, value)? != 1.0 {
                    return Err(parse_error(source, line, format!("version = {value}: only SIMPACK profile version 1 is known")));
                }
            }
            (Section::Header, "type") => {
                // An integer flag, though SIMPACK writers may print it as a real.
                let code = value.parse::<f64>().ok().filter(|c| c.fract() == 0.0);
                let k = match code.map(|c| c as i64) {
                    Some(0) => Kind::Rail,
                    Some(1) => Kind::Wheel,
                    _ => return Err(parse_error(source, line, format!("type = {value}: 0 (rail) or 1 (wheel) expected"))),
                };
                stated = Some((k, line));
            }
            (Section::Spline, "comment") => comment = value.trim_matches('\'').trim().to_string(),
            (Section::Spline, "shift.y") => shift_y = number(source, line, value)?,
            (Section::Spline, "shift.z") => shift_z = number(source, line, value)?,
            (Section::Spline, "bound.y.min") => y_min = number(source, line, value)?,
            (Section::Spline, "bound.y.max") => y_max = number(source, line, value)?,
            (Section::Spline, "bound.z.min") => z_min = number(source, line, value)?,
            (Section::Spline, "bound.z.max") => z_max = number(source, line, value)?,
            (Section::Spline, "mirror.y") => mirror_y = flag(source, line, key, value)?,
            (Section::Spline, "mirror.z") => mirror_z = flag(source, line, key, value)?,
            (Section::Spline, "inversion") => inversion = flag(source, line, key, value)?,
            (Section::Spline, "units.len.f") => {
                units = number(source, line, value)?;
                if units <= 0.0 {
                    return Err(parse_error(source, line, "units.len.f must be positive"));
                }
            }
            (Section::Spline, "units.ang.f") => {
                if number(source, line, value)? <= 0.0 {
                    return Err(parse_error(source, line, "units.ang.f must be positive"));
                }
            }
            (Section::Spline, "rotate") => {
                if number(source, line, value)? != 0.0 {
                    return Err(parse_error(source, line, "rotate ≠ 0 is not supported"));
                }
            }
            (Section::Spline, "approx.smooth" | "point.dist.min" | "file.mtime") => {
                number(source, line, value)?;
            }
            // Descriptive (file, type of the original data) or unknown: SIMPACK
            // writes more keywords than CONTACT knows, and none moves the points.
            (Section::Spline | Section::Header, _) => {}
            (_, _) => return Err(parse_error(source, line, format!("\"{key}\" outside a section"))),
        }
    }
    let missing = match section {
        Section::Outside => None,
        Section::Header => Some("header.end"),
        Section::Spline => Some("spline.end"),
        Section::Points => Some("point.end"),
    };
    if let Some(m) = missing {
        return Err(parse_error(source, last_line, format!("end of file without {m} (section opened at line {begin_line})")));
    }
    let kind = match stated {
        Some((k, line)) => agree(source, line, kind, Some(k))?.unwrap(),
        None => kind.ok_or_else(|| parse_error(source, 0, "no header type and no kind given"))?,
    };
    if points.is_empty() {
        return Err(parse_error(source, 0, "no points (point.begin … point.end)"));
    }
    for p in &mut points {
        p.0 += shift_y;
        p.1 += shift_z;
    }
    if y_min < y_max {
        points.retain(|p| p.0 >= y_min && p.0 <= y_max);
    }
    if z_min < z_max {
        for p in &mut points {
            p.1 = p.1.clamp(z_min, z_max);
        }
    }
    for p in &mut points {
        if mirror_y {
            p.0 = -p.0;
        }
        if mirror_z {
            p.1 = -p.1;
        }
        p.0 /= units;
        p.1 /= units;
    }
    if inversion {
        points.reverse();
    }
    Ok(ProfilePoints {
        kind,
        name: if comment.is_empty() { source.to_string() } else { comment },
        y: points.iter().map(|p| p.0).collect(),
        // CONTACT's z is downwards.
        z: points.iter().map(|p| -p.1).collect(),
    })
}

// ---------------------------------------------------------------------------------
// MiniProf

/// Reads a MiniProf profile (module documentation).
pub fn parse_miniprof(text: &str, source: &str, kind: Kind) -> Result<ProfilePoints, ProfileError> {
    let mut in_header = true;
    let mut seen_key = false;
    let mut column_x = 0;
    let mut column_y = 1;
    let mut columns = 2;
    let mut expected: Option<(usize, usize)> = None;
    let (mut x_offset, mut y_offset) = (0.0, 0.0);
    let mut name = String::new();
    let mut x = Vec::new();
    let mut y = Vec::new();
    for (index, raw) in text.lines().enumerate() {
        let line = index + 1;
        let content = raw.trim();
        if content.starts_with(['!', '%', '#']) {
            continue;
        }
        if content.is_empty() {
            if seen_key {
                in_header = false;
            }
            continue;
        }
        if let Some((key, value)) = content.split_once('=') {
            seen_key = true;
            if !in_header || !x.is_empty() {
                return Err(parse_error(source, line, format!("key \"{}\" after the data", key.trim())));
            }
            let (key, value) = (key.trim(), value.trim());
            match key {
                "ColumnDef" => {
                    let names: Vec<&str> = value.split(',').map(str::trim).collect();
                    let find = |c: &str| names.iter().position(|n| *n == c);
                    let (Some(cx), Some(cy)) = (find("X"), find("Y")) else {
                        return Err(parse_error(source, line, format!("ColumnDef \"{value}\" lacks X or Y")));
                    };
                    (column_x, column_y, columns) = (cx, cy, names.len());
                }
                "XYPoints" => {
                    let n = number(source, line, value)?;
                    if n < 0.0 || n.fract() != 0.0 {
                        return Err(parse_error(source, line, format!("XYPoints = {value}")));
                    }
                    expected = Some((n as usize, line));
                }
                "XOffset" | "Xoffset" => x_offset = number(source, line, value)?,
                "YOffset" | "Yoffset" => y_offset = number(source, line, value)?,
                "Filename" | "Comment" if name.is_empty() => name = value.to_string(),
                _ => {}
            }
            continue;
        }
        in_header = false;
        let f = fields(content);
        if f.len() < columns {
            return Err(parse_error(source, line, format!("{} values, the ColumnDef names {columns} columns", f.len())));
        }
        x.push(number(source, line, f[column_x])? + x_offset);
        y.push(number(source, line, f[column_y])? + y_offset);
    }
    if x.is_empty() {
        return Err(parse_error(source, 0, "no points"));
    }
    if let Some((n, line)) = expected {
        if n != x.len() {
            return Err(parse_error(source, line, format!("XYPoints = {n}, but {} points follow", x.len())));
        }
    }
    let mut z: Vec<f64> = y.iter().map(|v| v * 1e-3).collect();
    let mut y: Vec<f64> = x.iter().map(|v| v * 1e-3).collect();
    let (lowest, highest) = extrema(&z);
    let count = z.len();
    let interior = |i: usize| i > 0 && i + 1 < count;
    let flip = match kind {
        Kind::Wheel => interior(highest) && !interior(lowest),
        Kind::Rail => interior(lowest) && !interior(highest),
    };
    if flip {
        z.iter_mut().for_each(|v| *v = -*v);
    }
    if kind == Kind::Wheel {
        let tip = extrema(&z).0;
        let (a, b) = y.iter().fold((f64::MAX, f64::MIN), |(a, b), &v| (a.min(v), b.max(v)));
        if interior(tip) && y[tip] > 0.5 * (a + b) {
            y.iter_mut().for_each(|v| *v = -*v);
        }
    }
    Ok(ProfilePoints { kind, name: if name.is_empty() { source.to_string() } else { name }, y, z })
}

/// Indices of the minimum and the maximum.
fn extrema(v: &[f64]) -> (usize, usize) {
    let mut lo = 0;
    let mut hi = 0;
    for (i, &x) in v.iter().enumerate() {
        if x < v[lo] {
            lo = i;
        }
        if x > v[hi] {
            hi = i;
        }
    }
    (lo, hi)
}

// ---------------------------------------------------------------------------------
// Plain text

/// Reads plain two-column text (module documentation).
pub fn parse_plain(text: &str, source: &str, kind: Option<Kind>) -> Result<ProfilePoints, ProfileError> {
    let mut y = Vec::new();
    let mut z = Vec::new();
    let mut header_allowed = true;
    for (index, raw) in text.lines().enumerate() {
        let line = index + 1;
        let content = raw.split('#').next().unwrap_or("").trim().trim_start_matches('\u{feff}');
        if content.is_empty() {
            continue;
        }
        let f = fields(content);
        let first_is_number = f.first().is_some_and(|s| s.parse::<f64>().is_ok());
        if header_allowed && !first_is_number {
            header_allowed = false;
            continue;
        }
        header_allowed = false;
        if f.len() < 2 {
            return Err(parse_error(source, line, format!("two values y z expected, found {}", f.len())));
        }
        y.push(number(source, line, f[0])? * 1e-3);
        z.push(number(source, line, f[1])? * 1e-3);
    }
    if y.is_empty() {
        return Err(parse_error(source, 0, "no points"));
    }
    let kind = match kind {
        Some(k) => k,
        None => guess_kind(&z).ok_or_else(|| parse_error(source, 0, "cannot tell a wheel from a rail by the shape; give the kind"))?,
    };
    Ok(ProfilePoints { kind, name: source.to_string(), y, z })
}

/// A wheel has an interior minimum (the flange tip) and no interior maximum, a rail
/// the reverse (the crown), in the canonical convention.
fn guess_kind(z: &[f64]) -> Option<Kind> {
    let (lo, hi) = extrema(z);
    let interior = |i: usize| i > 0 && i + 1 < z.len();
    match (interior(lo), interior(hi)) {
        (true, false) => Some(Kind::Wheel),
        (false, true) => Some(Kind::Rail),
        _ => None,
    }
}

// ---------------------------------------------------------------------------------
// Profile: reading and writing

impl Profile {
    /// Reads a profile file, the format from the extension (`.prw`, `.prr`, `.whl`,
    /// `.ban`, `.txt`, `.dat`, `.csv`), the kind from the extension or the SIMPACK
    /// header, else `kind` (which, when given, must agree with them), smoothed with
    /// [`DEFAULT_TOLERANCE`].
    pub fn read(path: impl AsRef<Path>, kind: Option<Kind>) -> Result<Self, ProfileError> {
        Self::read_with_tolerance(path, kind, DEFAULT_TOLERANCE)
    }

    /// As [`Profile::read`] with a smoothing tolerance [m] (0 interpolates the
    /// cleaned points).
    pub fn read_with_tolerance(path: impl AsRef<Path>, kind: Option<Kind>, tolerance: f64) -> Result<Self, ProfileError> {
        let points = read_points(path.as_ref(), kind)?;
        Profile::from_measured(points.kind, &points.name, &points.y, &points.z, tolerance)
    }

    /// The profile's nodes and node values [m], as the writers write them.
    fn node_points(&self) -> (&[f64], &[f64]) {
        (self.spline.nodes(), self.spline.values())
    }

    /// The profile as a SIMPACK file (mm, CONTACT's orientation: z downwards).
    pub fn to_simpack(&self) -> String {
        let mut s = String::new();
        let kind = match self.kind {
            Kind::Rail => 0,
            Kind::Wheel => 1,
        };
        let _ = writeln!(s, "! SIMPACK profile written by railfmu: right side, y to the field side, z downwards, mm");
        let _ = writeln!(s, "header.begin\n  version = 1\n  type = {kind}\nheader.end");
        let _ = writeln!(s, "spline.begin\n  comment = '{}'", self.name.replace(['\'', '!', '%'], " "));
        let _ = writeln!(s, "  units.len.f = 1000\n  units.ang.f = 1\n  point.begin");
        let (y, z) = self.node_points();
        for (y, z) in y.iter().zip(z) {
            let _ = writeln!(s, "    {:.12e}\t{:.12e}", y * 1e3, -z * 1e3);
        }
        let _ = writeln!(s, "  point.end\nspline.end");
        s
    }

    /// The profile as a MiniProf file (mm, canonical orientation).
    pub fn to_miniprof(&self) -> String {
        let (y, z) = self.node_points();
        let mut s = format!("Filename={}\nColumnDef=X,Y\nXYPoints={}\n\n", self.name, y.len());
        for (y, z) in y.iter().zip(z) {
            let _ = writeln!(s, "{:.12e} {:.12e}", y * 1e3, z * 1e3);
        }
        s
    }

    /// The profile as plain text: `y z` in mm, canonical, after a comment line.
    pub fn to_plain(&self) -> String {
        let (y, z) = self.node_points();
        let mut s = format!("# {} ({}): y [mm] to the field side, z [mm] upwards\n", self.name.replace(['\n', '#'], " "), name_of(self.kind));
        for (y, z) in y.iter().zip(z) {
            let _ = writeln!(s, "{:.12e} {:.12e}", y * 1e3, z * 1e3);
        }
        s
    }

    /// Writes the profile in the format of the path's extension, which must suit the
    /// profile's kind.
    pub fn write(&self, path: impl AsRef<Path>) -> Result<(), ProfileError> {
        let path = path.as_ref();
        let source = path.display().to_string();
        let text = match Format::from_path(path) {
            Some((Format::Simpack, k)) => {
                agree(&source, 0, Some(self.kind), k)?;
                self.to_simpack()
            }
            Some((Format::MiniProf, k)) => {
                agree(&source, 0, Some(self.kind), k)?;
                self.to_miniprof()
            }
            Some((Format::Plain, _)) => self.to_plain(),
            None => return Err(parse_error(&source, 0, unknown_extension())),
        };
        write_text(path, &text)
    }
}

/// Writes a file; a failure is reported as a [`ProfileError::Parse`] naming it.
fn write_text(path: &Path, text: &str) -> Result<(), ProfileError> {
    std::fs::write(path, text).map_err(|e| parse_error(&path.display().to_string(), 0, format!("cannot write: {e}")))
}

fn unknown_extension() -> String {
    "unknown profile file extension; known: .prw, .prr (SIMPACK), .whl, .ban (MiniProf), .txt, .dat, .csv (plain)".to_string()
}

/// Largest profile file read [bytes]: a measured profile has a few thousand points
/// (about 100 kB); this also bounds the points the smoothing spline is fitted to
/// (see [`MAX_POINTS`]).
pub const MAX_FILE_BYTES: u64 = 4 << 20;
/// Most points of a profile: the contact tables and the smoothing spline grow with
/// them (160 000 points took 6 s to initialise).
pub const MAX_POINTS: usize = 20_000;

/// Whether points read from a file look like a real profile of their kind: a file
/// that parses may still be garbled (scaled by 1000, upside down, a rail given as a
/// wheel). Real profiles are 50 to 200 mm wide. A wheel has no point that stands
/// 10 mm or more above both ends (that is a rail's crown, or a flange upside down)
/// and is not flat (a flangeless cone is legitimate, a level line gives no contact
/// geometry); a rail has its crown, the highest point, inside the profile.
fn plausible(p: &ProfilePoints) -> Result<(), String> {
    let (n, y, z) = (p.y.len(), &p.y, &p.z);
    if n < 3 {
        return Ok(()); // the profile reader says what is missing
    }
    let range = |v: &[f64]| v.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| (a.min(x), b.max(x)));
    let ((y0, y1), (z0, z1)) = (range(y), range(z));
    let (width, height) = (y1 - y0, z1 - z0);
    if !(0.01..=0.5).contains(&width) || height > 0.3 {
        return Err(format!(
            "the profile is {:.1} mm wide and {:.1} mm high, outside the range of real profiles (50 to 200 mm wide): are its units right?",
            width * 1e3,
            height * 1e3
        ));
    }
    let ends = z[0].max(z[n - 1]);
    match p.kind {
        Kind::Wheel if z1 - ends >= 0.01 => Err(format!(
            "a wheel profile has its flange below the tread, but this one has a point {:.0} mm above both its ends: is it upside down, or a rail profile?",
            (z1 - ends) * 1e3
        )),
        Kind::Wheel if height < 1e-3 => Err("the wheel profile is flat (it rises by less than 1 mm over its width): no flange, no conicity".into()),
        Kind::Rail if z[0] == z1 || z[n - 1] == z1 => {
            Err("a rail profile has its crown, the highest point, inside the profile, but this one's lies at an end: is it upside down, or a wheel profile?"
                .into())
        }
        _ => Ok(()),
    }
}

/// The points of a profile file in the canonical convention, unsmoothed.
pub fn read_points(path: &Path, kind: Option<Kind>) -> Result<ProfilePoints, ProfileError> {
    let source = path.display().to_string();
    let Some((format, implied)) = Format::from_path(path) else {
        return Err(parse_error(&source, 0, unknown_extension()));
    };
    // Read first: a directory or a FIFO named *.prw is not "a wheel profile".
    let bytes = crate::input_file::read_bytes(path, "a profile file", MAX_FILE_BYTES).map_err(|e| parse_error(&source, 0, e))?;
    let kind = agree(&source, 0, kind, implied)?;
    let text = String::from_utf8_lossy(&bytes);
    let text = text.strip_prefix('\u{feff}').unwrap_or(&text);
    let points = match format {
        Format::Simpack => parse_simpack(text, &source, kind),
        Format::MiniProf => parse_miniprof(text, &source, kind.expect("MiniProf extensions fix the kind")),
        Format::Plain => parse_plain(text, &source, kind),
    }?;
    plausible(&points).map_err(|m| parse_error(&source, 0, m))?;
    if points.y.len() > MAX_POINTS {
        return Err(parse_error(
            &source,
            0,
            format!("{} points, more than the {MAX_POINTS} a profile may have (a measured profile has a few thousand): thin the points", points.y.len()),
        ));
    }
    Ok(points)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::profile::{conical, s1002, uic60};
    use std::path::PathBuf;

    /// A fresh path in the temporary folder for this test.
    fn temp(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("railfmu-profile-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        dir.join(name)
    }

    fn parse_err(r: Result<ProfilePoints, ProfileError>) -> (usize, String) {
        match r {
            Err(ProfileError::Parse { line, message, .. }) => (line, message),
            other => panic!("expected a parse error, got {other:?}"),
        }
    }

    /// Round trips through a file of each format reproduce the nodes, read without
    /// smoothing (and within the tolerance with it).
    #[test]
    fn round_trips() {
        for (profile, file) in [
            (s1002().unwrap(), "s1002.prw"),
            (uic60().unwrap(), "uic60.prr"),
            (s1002().unwrap(), "s1002.whl"),
            (uic60().unwrap(), "uic60.ban"),
            (s1002().unwrap(), "s1002.txt"),
            (uic60().unwrap(), "uic60.csv"),
            (conical(0.1).unwrap(), "cone.dat"),
        ] {
            let path = temp(file);
            profile.write(&path).unwrap();
            let kind = (file == "cone.dat").then_some(Kind::Wheel);
            let back = Profile::read_with_tolerance(&path, kind, 0.0).unwrap();
            assert_eq!(back.kind(), profile.kind(), "{file}");
            let (y, z) = (profile.spline().nodes(), profile.spline().values());
            assert_eq!(back.spline().nodes().len(), y.len(), "{file}");
            for (i, (&y, &z)) in y.iter().zip(z).enumerate() {
                let (by, bz) = (back.spline().nodes()[i], back.spline().values()[i]);
                assert!((by - y).abs() < 1e-14 && (bz - z).abs() < 1e-14, "{file} node {i}");
            }
            let smoothed = Profile::read(&path, kind).unwrap();
            // Normal to the profile, as the tolerance counts.
            let normal = |y: f64, z: f64| {
                let (v, d, _) = smoothed.evaluate(y);
                (v - z).abs() / (1.0 + d * d).sqrt()
            };
            let (worst, at) = y.iter().zip(z).map(|(&y, &z)| (normal(y, z), y)).fold((0.0, 0.0), |a, b| if b.0 > a.0 { b } else { a });
            assert!(worst < 0.5 * DEFAULT_TOLERANCE, "{file}: {worst} at {at}");
            std::fs::remove_file(&path).unwrap();
        }
    }

    /// Garbled profiles that parse are refused with what looks wrong (issue 15).
    #[test]
    fn implausible_profiles_are_refused() {
        let points = |p: &Profile, kind: Kind, f: &dyn Fn(f64, f64) -> (f64, f64)| {
            let (y, z): (Vec<f64>, Vec<f64>) = p.spline().nodes().iter().zip(p.spline().values()).map(|(&y, &z)| f(y, z)).unzip();
            ProfilePoints { kind, name: String::new(), y, z }
        };
        let (wheel, rail) = (s1002().unwrap(), uic60().unwrap());
        assert_eq!(plausible(&points(&wheel, Kind::Wheel, &|y, z| (y, z))), Ok(()));
        assert_eq!(plausible(&points(&rail, Kind::Rail, &|y, z| (y, z))), Ok(()));
        assert_eq!(plausible(&points(&conical(0.05).unwrap(), Kind::Wheel, &|y, z| (y, z))), Ok(()), "a cone is a wheel");
        let refused = |p: ProfilePoints, what: &str| assert!(plausible(&p).unwrap_err().contains(what), "{what}");
        refused(points(&wheel, Kind::Wheel, &|y, z| (1000.0 * y, 1000.0 * z)), "units");
        refused(points(&wheel, Kind::Wheel, &|y, z| (y, -z)), "upside down");
        refused(points(&rail, Kind::Wheel, &|y, z| (y, z)), "rail profile");
        refused(points(&wheel, Kind::Wheel, &|y, _| (y, 0.0)), "flat");
        refused(points(&rail, Kind::Rail, &|y, z| (y, -z)), "upside down");
        refused(points(&wheel, Kind::Rail, &|y, z| (y, z)), "wheel profile");
    }

    #[test]
    fn unknown_simpack_versions_switches_and_open_quotes_are_refused() {
        assert!(parse_simpack(WHEEL, "w.prw", None).is_ok());
        for (bad, what) in [
            (WHEEL.replace("version = 1", "version = 99"), "version"),
            (WHEEL.replace("mirror.y = 1", "mirror.y = 2"), "mirror.y"),
            (WHEEL.replace("inversion = 1", "inversion = 1 'open"), "quote"),
        ] {
            let e = parse_simpack(&bad, "w.prw", None).unwrap_err().to_string();
            assert!(e.contains(what), "{what}: {e}");
        }
    }

    const WHEEL: &str = "! a wheel, left side, z towards the flange tip
header.begin
  version = 1
  type = 1   ! wheel
header.end
spline.begin
  comment = 'test wheel ! not a comment'
  shift.y = 1.0
  shift.z = 0.0
  bound.y.min = 1
  bound.y.max = 0
  mirror.y = 1
  inversion = 1
  units.len.f = 1000.
  point.begin
    11.0\t-1.0
    6.0\t-0.5  0.7
    1.0\t0.0
    -4.0\t0.5
    -9.0\t1.0
  point.end
spline.end
";

    #[test]
    fn simpack_keywords_are_applied() {
        let p = parse_simpack(WHEEL, "w.prw", Some(Kind::Wheel)).unwrap();
        assert_eq!(p.kind, Kind::Wheel);
        assert_eq!(p.name, "test wheel ! not a comment");
        // Shifted by +1, mirrored, reversed, mm → m, z flipped to upwards.
        let y: Vec<f64> = [8.0, 3.0, -2.0, -7.0, -12.0].iter().map(|v| v * 1e-3).collect();
        let z: Vec<f64> = [-1.0, -0.5, 0.0, 0.5, 1.0].iter().map(|v| v * 1e-3).collect();
        for i in 0..5 {
            assert!((p.y[i] - y[i]).abs() < 1e-15 && (p.z[i] - z[i]).abs() < 1e-15, "{i}: {p:?}");
        }
        // Bounds apply when min < max, after the shift: of 12, 7, 2, −3, −8 those in
        // [−4, 8] are 7, 2, −3.
        let bounded = WHEEL.replace("bound.y.min = 1", "bound.y.min = -4").replace("bound.y.max = 0", "bound.y.max = 8");
        let b = parse_simpack(&bounded, "w.prw", None).unwrap();
        assert_eq!(b.y.len(), 3);
        // z clipping.
        let clipped = WHEEL.replace("shift.z = 0.0", "shift.z = 0.0\n  bound.z.min = -0.6\n  bound.z.max = 2");
        let c = parse_simpack(&clipped, "w.prw", None).unwrap();
        assert!(c.z.iter().all(|&z| z <= 0.6e-3 + 1e-18), "{:?}", c.z);
        // Without units.len.f the values are metres.
        let metres = WHEEL.replace("units.len.f = 1000.", "");
        assert!((parse_simpack(&metres, "w.prw", None).unwrap().y[0] - 8.0).abs() < 1e-12);
        // mirror.y = 0: the flange side stays as in the file.
        let unmirrored = WHEEL.replace("mirror.y = 1", "mirror.y = 0");
        let u = parse_simpack(&unmirrored, "w.prw", None).unwrap();
        assert!((u.y[0] + p.y[0]).abs() < 1e-15 && (u.z[0] - p.z[0]).abs() < 1e-15);
    }

    #[test]
    fn malformed_simpack_files() {
        let (line, m) = parse_err(parse_simpack(&WHEEL.replace("  point.end\n", ""), "w.prw", None));
        assert!(m.contains("point.end") && m.contains("line 15") && line == 21, "{line} {m}");
        let truncated = WHEEL.replace("  point.end\nspline.end\n", "");
        let (line, m) = parse_err(parse_simpack(&truncated, "w.prw", None));
        assert!(m.contains("end of file") && m.contains("point.end") && line == 20, "{line} {m}");
        let (line, m) = parse_err(parse_simpack(&WHEEL.replace("6.0\t-0.5", "6.0\tabc"), "w.prw", None));
        assert!(line == 17 && m.contains("abc"), "{line} {m}");
        let (line, m) = parse_err(parse_simpack(&WHEEL.replace("type = 1", "type = 2"), "w.prw", None));
        assert!(line == 4 && m.contains("type"), "{line} {m}");
        let (line, m) = parse_err(parse_simpack(WHEEL, "w.prr", Some(Kind::Rail)));
        assert!(line == 4 && m.contains("rail") && m.contains("wheel"), "{line} {m}");
        let (_, m) = parse_err(parse_simpack("", "e.prr", Some(Kind::Rail)));
        assert!(m.contains("no points"), "{m}");
        let (_, m) = parse_err(parse_simpack(&WHEEL.replace("type = 1", ""), "w.txt", None));
        assert!(m.contains("kind"), "{m}");
        let (line, _) = parse_err(parse_simpack(&WHEEL.replace("inversion = 1", "rotate = 0.1"), "w.prw", None));
        assert_eq!(line, 13);
        let (line, m) = parse_err(parse_simpack(&WHEEL.replace("-4.0\t0.5", "-4.0"), "w.prw", None));
        assert!(line == 19 && m.contains("1 values"), "{line} {m}");
        let (line, _) = parse_err(parse_simpack(&WHEEL.replace("header.end", "spline.end"), "w.prw", None));
        assert_eq!(line, 5);
        // A file that does not exist, or of an unknown extension, names itself.
        match Profile::read("/nonexistent/x.prr", None) {
            Err(ProfileError::Parse { source, .. }) => assert!(source.contains("x.prr")),
            other => panic!("{other:?}"),
        }
        assert!(matches!(Profile::read("x.foo", None), Err(ProfileError::Parse { message, .. }) if message.contains(".prw")));
    }

    #[test]
    fn miniprof_orientation_and_columns() {
        // S1002 as a left wheel measured with z downwards (towards the flange tip)
        // and extra columns: read back into the canonical right wheel.
        let s = s1002().unwrap();
        let (y, z) = (s.spline().nodes(), s.spline().values());
        let mut text = String::from("Side=Left\nColumnDef=A,X,Y\nXYPoints=");
        text += &format!("{}\nXOffset=1.5\n\n", y.len());
        for (y, z) in y.iter().zip(z) {
            text += &format!("0.0, {:.12}, {:.12}\n", -y * 1e3 - 1.5, -z * 1e3);
        }
        let p = parse_miniprof(&text, "w.whl", Kind::Wheel).unwrap();
        assert_eq!(p.y.len(), y.len());
        for i in (0..y.len()).step_by(97) {
            assert!((p.y[i] - y[i]).abs() < 1e-13 && (p.z[i] - z[i]).abs() < 1e-13, "{i}");
        }
        // A rail with z downwards is flipped too.
        let r = uic60().unwrap();
        let mut text = String::from("ColumnDef=X,Y\n\n");
        for (y, z) in r.spline().nodes().iter().zip(r.spline().values()) {
            text += &format!("{} {}\n", y * 1e3, -z * 1e3);
        }
        let q = parse_miniprof(&text, "r.ban", Kind::Rail).unwrap();
        assert!(q.z.iter().all(|&z| z <= 1e-15));
        // Malformed: the point count, a key after the data, too few columns, text.
        let (line, m) = parse_err(parse_miniprof("XYPoints=3\n\n1 2\n3 4\n", "a.ban", Kind::Rail));
        assert!(line == 1 && m.contains("XYPoints"), "{line} {m}");
        let (line, _) = parse_err(parse_miniprof("ColumnDef=X,Y\n\n1 2\nGauge=3\n", "a.ban", Kind::Rail));
        assert_eq!(line, 4);
        let (line, _) = parse_err(parse_miniprof("ColumnDef=X,Y,K\n\n1 2\n", "a.ban", Kind::Rail));
        assert_eq!(line, 3);
        let (line, m) = parse_err(parse_miniprof("ColumnDef=X,Y\n\n1 2\n1 x\n", "a.ban", Kind::Rail));
        assert!(line == 4 && m.contains('x'));
        let (_, m) = parse_err(parse_miniprof("ColumnDef=X,Y\n", "a.ban", Kind::Rail));
        assert!(m.contains("no points"));
        let (line, _) = parse_err(parse_miniprof("ColumnDef=A,C\n", "a.ban", Kind::Rail));
        assert_eq!(line, 1);
    }

    #[test]
    fn plain_text_separators_header_and_kind() {
        let text = "\u{feff}y;z  # mm\n# a comment\n-10;-1\n-5,\t0.5\n0 0\n5\t-0.5 # tail\n10 ; -2\n";
        let p = parse_plain(text.trim_start_matches('\u{feff}'), "r.csv", None).unwrap();
        assert_eq!(p.kind, Kind::Rail);
        assert_eq!(p.y, vec![-0.01, -0.005, 0.0, 0.005, 0.01]);
        assert_eq!(p.z, vec![-0.001, 0.0005, 0.0, -0.0005, -0.002]);
        let wheel = parse_plain("-10 -9\n-5 -28\n0 0\n30 1\n", "w.dat", None).unwrap();
        assert_eq!(wheel.kind, Kind::Wheel);
        let (_, m) = parse_err(parse_plain("0 0\n1 1\n2 2\n", "cone.txt", None));
        assert!(m.contains("kind"));
        assert_eq!(parse_plain("0 0\n1 1\n2 2\n", "cone.txt", Some(Kind::Wheel)).unwrap().kind, Kind::Wheel);
        let (line, m) = parse_err(parse_plain("y z\n0 0\nfoo bar\n", "a.txt", Some(Kind::Rail)));
        assert!(line == 3 && m.contains("foo"), "{line} {m}");
        let (line, _) = parse_err(parse_plain("0 0\n1\n", "a.txt", Some(Kind::Rail)));
        assert_eq!(line, 2);
        let (_, m) = parse_err(parse_plain("# nothing\n\n", "a.txt", Some(Kind::Rail)));
        assert!(m.contains("no points"));
        // The kind given must agree with the extension's.
        let path = temp("wrong.prw");
        s1002().unwrap().write(&path).unwrap();
        assert!(matches!(Profile::read(&path, Some(Kind::Rail)), Err(ProfileError::Parse { .. })));
        assert!(uic60().unwrap().write(temp("rail.prw")).is_err());
    }
}
