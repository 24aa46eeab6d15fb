//! Track irregularities: the deviations of the built track from its design geometry,
//! four quantities of the arc length s after EN 13848-1, read from a measured record
//! (CSV) or synthesised from the standard one-sided power spectral densities (FRA
//! track classes 1–6, ERRI B176 low and high level).
//!
//! # Quantities and signs
//!
//! Track frame as in the layout: x along the track, y to the left, z up. EN 13848-1
//! measures longitudinal level and alignment per rail; this module carries the
//! track's values, the means of the two rails, and the two differences:
//!
//! - `alignment` \[m\]: lateral deviation of the track centreline, the mean of the two
//!   rails' lateral deviations, positive to the left (+y).
//! - `vertical` \[m\]: vertical deviation (longitudinal level) of the centreline, the
//!   mean of the two rails' vertical deviations, positive upwards.
//! - `cross_level` \[m\]: height of the right rail minus the left rail, the EN 13848-1
//!   cross level as a height difference (over the rail-centre distance, 1500 mm for
//!   standard gauge), with the sign of the layout's superelevation: an irregularity
//!   added to the design superelevation.
//! - `gauge` \[m\]: deviation of the track gauge (EN 13848-1: distance between the gauge
//!   faces 14 mm below the running surface) from nominal, positive when wider.
//!
//! Hence the deviations of the rails ([`Irregularity::rails`]):
//!
//! ```text
//! left lateral  = alignment + gauge/2        right lateral  = alignment − gauge/2
//! left vertical = vertical − cross_level/2   right vertical = vertical + cross_level/2
//! ```
//!
//! # Measured records
//!
//! CSV with the header `s,alignment,vertical,cross_level,gauge` (SI units, m); `#`
//! starts a comment line; s strictly increasing; finite values. Between rows each
//! quantity is linear in s; before the first and after the last row it keeps the end
//! value. Sequential queries cost O(1) through a cached segment index (an atomic hint,
//! so one record can be shared between threads and FMU states).
//!
//! # Spectra
//!
//! All spectra are one-sided in the angular wavenumber Ω \[rad/m\] (Ω = 2π/λ): the
//! variance of a quantity in a band is ∫ S dΩ over it, and S is in m²/(rad/m). A
//! table per cycle/m is 2π times larger.
//!
//! **FRA classes 1–6** (US Federal Railroad Administration; Hamid, Rasmussen, Baluja
//! and Yang, *Analytical Descriptions of Track Geometry Variations*, FRA,
//! <https://www.fra.dot.gov/eLib/details/L16793>; the table as reproduced by Garg &
//! Dukkipati, *Dynamics of Railway Vehicle Systems*, 1984, and by many later papers):
//!
//! ```text
//! vertical      S = k A_v Ω_c² / (Ω² (Ω² + Ω_c²))
//! alignment     S = k A_a Ω_c² / (Ω² (Ω² + Ω_c²))
//! cross level,
//! gauge         S = 4 k A_v Ω_c² / ((Ω² + Ω_c²)(Ω² + Ω_s²))
//! ```
//!
//! with k = 0.25 (the factor used with this table) and, per class, A_v, A_a
//! \[cm²·rad/m\] and Ω_s, Ω_c \[rad/m\] from [`FRA_TABLE`]; 1 cm² = 10⁻⁴ m² gives S in
//! m²/(rad/m). The table agrees digit for digit with a second, independent
//! reproduction of it, classes 1 and 6 checked by the tests. The FRA fits
//! were made for wavelengths of 1.524–304.8 m (5–1000 ft).
//!
//! Both families give vertical and lateral spectra that their users apply to the track
//! as a whole; here they are the centreline's `vertical` and `alignment`.
//!
//! **ERRI B176 low and high level** (ORE/ERRI B176, used for European lines;
//! identical to the "German" (DB) spectra of the Chinese and German literature):
//!
//! ```text
//! vertical      S = A_v Ω_c² / ((Ω² + Ω_r²)(Ω² + Ω_c²))
//! alignment     S = A_a Ω_c² / ((Ω² + Ω_r²)(Ω² + Ω_c²))
//! cross level   S = (2b)² · (A_v/b²) Ω_c² Ω² / ((Ω² + Ω_r²)(Ω² + Ω_c²)(Ω² + Ω_s²))
//! gauge         S = A_g Ω_c² Ω² / ((Ω² + Ω_r²)(Ω² + Ω_c²)(Ω² + Ω_s²))
//! ```
//!
//! with Ω_c = 0.8246, Ω_r = 0.0206, Ω_s = 0.4380 rad/m, b = 0.75 m and A \[m·rad\] from
//! [`ERRI_LOW`], [`ERRI_HIGH`]. Sources and where they disagree:
//!
//! - Values sometimes quoted as one A per level, 2.119·10⁻⁷ (low) and 4.032·10⁻⁷
//!   (high) m·rad for vertical and alignment alike, are the low level's alignment and
//!   vertical values: every source found (GENSYS below, and the ERRI and
//!   German-spectrum implementations in public code) gives one A per quantity: low
//!   level A_v = 4.032·10⁻⁷, A_a = 2.119·10⁻⁷, high level A_v = 1.080·10⁻⁶,
//!   A_a = 6.125·10⁻⁷. The high level is confirmed independently by the ORE
//!   B176 high-level table of GENSYS (<http://www.gensys.se/doc_html/trc_ipsd.html>,
//!   m²/(1/m) at 314, 50, 10, 5 and 0.01 m), which these formulas reproduce to its
//!   five digits (a test checks it). This module uses the per-quantity values.
//! - The cross-level formula with A_v/b² has the unit rad²/(rad/m): it is the PSD of
//!   the cross-level *angle* Δh/(2b), b being half the distance between the rail
//!   contact points. Here cross level is a height difference in m, so the angle's PSD
//!   is multiplied by (2b)²; then at short wavelengths S_cross → 4 S_vertical, the
//!   limit of two uncorrelated rails, exactly as in the FRA formulas.
//! - Gauge is not in the ORE B176 vertical/lateral pair; A_g = 5.32·10⁻⁸ (low) and
//!   1.032·10⁻⁷ (high) m·rad are the German spectrum's. GENSYS's B176 gauge table is
//!   its own assumption (half the lateral PSD at short wavelengths) and is not used.
//!
//! # Synthetic records
//!
//! A spec string (the FMU parameter `track.irregularities`, see [`Synthetic::parse`])
//! names a spectrum, a seed and a wavelength band \[λ_min, λ_max\] (default 1–120 m:
//! EN 13848-1's D1 and D2 ranges, 3–70 m, and most of D3, down to the 1 m below which
//! irregularities are rail roughness rather than geometry). Each quantity is a sum of
//! cosines,
//!
//! ```text
//! q(s) = Σ_k a_k cos(Ω_k s + φ_k),   a_k = √(2 ∫_{cell k} S dΩ) ≈ √(2 S(Ω_k) ΔΩ),
//! ```
//!
//! over the harmonics Ω_k = k ΔΩ inside the band, each carrying the exact power of its
//! cell \[Ω_k − ΔΩ/2, Ω_k + ΔΩ/2\] (the end cells reach the band edges), so the record's
//! variance over one period is ∫ S dΩ over the band for any ΔΩ. The phases φ_k are
//! independent and uniform on [0, 2π) from xoshiro256** seeded by SplitMix64; the four
//! quantities are mutually independent. The sum is evaluated exactly at the samples
//! s_j = j Δs, Δs = λ_min/16, by inverse FFTs of size M (a power of two; two
//! quantities per complex FFT), and linear interpolation in between; the record is periodic with period
//! P = M Δs ≥ max(length, 64 λ_max), so ΔΩ = 2π/P puts at least 64 harmonics into the
//! lowest octave (and into the band) and the record is defined at every s.
//!
//! Cost: generation O(M log M), two complex FFTs of size M for the four quantities;
//! memory 32 bytes per sample, 16 samples per λ_min (0.5 MB per km at λ_min = 1 m; by
//! default a period of 8.192 km, 131072 samples, 4 MB, about 10 ms to generate in a
//! release build); a query is O(1) at any s. At most 2²² samples.
//!
//! **Run-in.** A synthetic record starts where the model's leading wheelset starts
//! (the RailVehicle's at `init.s` plus its offset, the Wheelset's at s = 0): ideal track
//! up to there, then the record faded in over the spec's `runin` (default 50 m) by the
//! C2 smoothstep window of [`Irregularities::faded_in`]. The vehicle starts in its
//! static equilibrium on ideal track and meets the full amplitude after the run-in;
//! placed at full amplitude instead (`runin=0`), its wheelsets would start several
//! millimetres off their equilibria on the rougher classes, some in flange contact
//! (FRA4 at 30 m/s left the Manchester vehicle's trailing wheelsets unloaded on their
//! flanges at t = 0). Statistics of a run belong to the stretch after the run-in.
//!
//! # The FMU parameter
//!
//! `track.irregularities` ([`Source::parse`]): empty or `none` for none, a name ending
//! in `.csv` for a measured record (relative to the FMU's resources), anything else a
//! spec string.

use nalgebra::Complex;
use std::f64::consts::PI;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

/// The header the CSV format requires (first non-comment line).
pub const CSV_HEADER: &str = "s,alignment,vertical,cross_level,gauge";

/// The FMU parameter that selects the irregularities (see [`Source::parse`]).
pub const PARAMETER: &str = "track.irregularities";

/// The four irregularities at one station \[m\] (signs in the module documentation).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Irregularity {
    /// Lateral deviation of the centreline, positive to the left.
    pub alignment: f64,
    /// Vertical deviation of the centreline, positive upwards.
    pub vertical: f64,
    /// Height of the right rail minus the left rail, added to the superelevation.
    pub cross_level: f64,
    /// Deviation of the gauge from nominal, positive when wider.
    pub gauge: f64,
}

/// Lateral (positive to the left) and vertical (positive upwards) deviations of the
/// two rails \[m\].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RailDeviations {
    pub left_lateral: f64,
    pub left_vertical: f64,
    pub right_lateral: f64,
    pub right_vertical: f64,
}

impl Irregularity {
    fn from_array(v: [f64; 4]) -> Self {
        Irregularity { alignment: v[0], vertical: v[1], cross_level: v[2], gauge: v[3] }
    }

    fn to_array(self) -> [f64; 4] {
        [self.alignment, self.vertical, self.cross_level, self.gauge]
    }

    /// The value of one quantity.
    pub fn get(&self, q: Quantity) -> f64 {
        self.to_array()[q as usize]
    }

    /// The deviations of the two rails: left/right lateral = alignment ± gauge/2,
    /// left/right vertical = vertical ∓ cross_level/2.
    pub fn rails(&self) -> RailDeviations {
        RailDeviations {
            left_lateral: self.alignment + 0.5 * self.gauge,
            left_vertical: self.vertical - 0.5 * self.cross_level,
            right_lateral: self.alignment - 0.5 * self.gauge,
            right_vertical: self.vertical + 0.5 * self.cross_level,
        }
    }

    /// The inverse of [`Self::rails`]: means and differences of the two rails.
    pub fn from_rails(r: &RailDeviations) -> Self {
        Irregularity {
            alignment: 0.5 * (r.left_lateral + r.right_lateral),
            vertical: 0.5 * (r.left_vertical + r.right_vertical),
            cross_level: r.right_vertical - r.left_vertical,
            gauge: r.left_lateral - r.right_lateral,
        }
    }
}

/// One of the four irregularities (the order of the CSV columns).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Quantity {
    Alignment = 0,
    Vertical = 1,
    CrossLevel = 2,
    Gauge = 3,
}

impl Quantity {
    pub const ALL: [Quantity; 4] = [Quantity::Alignment, Quantity::Vertical, Quantity::CrossLevel, Quantity::Gauge];
}

/// One row of a record.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IrregularityRow {
    /// Station (arc length along the centreline) \[m\].
    pub s: f64,
    pub value: Irregularity,
}

#[derive(Clone, Debug, PartialEq)]
enum Grid {
    /// Measured: strictly increasing stations, one per row; the ends are held.
    Stations(Vec<f64>),
    /// Synthetic: s_j = j·step for j < M, periodic with period M·step.
    Periodic { step: f64 },
}

/// A record of irregularities along the track, linear in s between its samples.
#[derive(Debug)]
pub struct Irregularities {
    grid: Grid,
    values: Vec<[f64; 4]>,
    /// Second derivatives d²/ds² at the samples of the C2 cubic spline through them
    /// (natural at the ends of a measured record, periodic for a synthetic one), made
    /// on the first smooth query (only the vehicle's contact needs them).
    moments: std::sync::OnceLock<Vec<[f64; 4]>>,
    /// The segment of the last query (a hint: sequential queries cost O(1)). Atomic,
    /// so that one record can be shared between threads and FMU states.
    cursor: AtomicUsize,
    /// The run-in: ideal track up to a station, then the record faded in (see
    /// [`Irregularities::faded_in`]); None: the record everywhere.
    fade: Option<Fade>,
}

/// A run-in of a record: zero up to `start`, the record times the quintic smoothstep
/// w(t) = 10t³ − 15t⁴ + 6t⁵, t = (s − start)/length, over the next `length` \[m\],
/// the record beyond. The window has w′ = w″ = 0 at both ends, so the faded record
/// stays C2 like its spline: the rails gain no kink and no jump of curvature there.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Fade {
    start: f64,
    length: f64,
}

impl Fade {
    /// w, dw/ds and d²w/ds² at s.
    fn window(&self, s: f64) -> (f64, f64, f64) {
        let t = (s - self.start) / self.length;
        if t >= 1.0 {
            (1.0, 0.0, 0.0)
        } else if t > 0.0 {
            let l = self.length;
            let w = t * t * t * (10.0 + t * (-15.0 + 6.0 * t));
            let dw = 30.0 * t * t * (1.0 - t) * (1.0 - t) / l;
            let ddw = 60.0 * t * (1.0 - t) * (1.0 - 2.0 * t) / (l * l);
            (w, dw, ddw)
        } else {
            // Also for NaN: no irregularity rather than a NaN one.
            (0.0, 0.0, 0.0)
        }
    }
}

/// The moments (second derivatives at the samples) of the C2 cubic spline through the
/// samples: natural at the ends of measured stations (Thomas' algorithm), periodic with
/// the period of a synthetic record (the cyclic system M_(i−1) + 4 M_i + M_(i+1) =
/// 6 Δ²y/h², diagonally dominant, by Gauss–Seidel passes, each of which divides the
/// error by four or more). See [`Irregularities::sample_smooth`].
fn spline_moments(grid: &Grid, values: &[[f64; 4]]) -> Vec<[f64; 4]> {
    let n = values.len();
    let mut moments = vec![[0.0; 4]; n];
    match grid {
        Grid::Stations(st) if n >= 3 => {
            for c in 0..4 {
                // Rows 1..n−2 of h_(i−1) M_(i−1) + 2(h_(i−1) + h_i) M_i + h_i M_(i+1) = r_i.
                let m = n - 2;
                let (mut diag, mut rhs) = (vec![0.0; m], vec![0.0; m]);
                let mut upper = vec![0.0; m];
                for k in 0..m {
                    let i = k + 1;
                    let (h0, h1) = (st[i] - st[i - 1], st[i + 1] - st[i]);
                    diag[k] = 2.0 * (h0 + h1);
                    upper[k] = h1;
                    rhs[k] = 6.0 * ((values[i + 1][c] - values[i][c]) / h1 - (values[i][c] - values[i - 1][c]) / h0);
                }
                for k in 1..m {
                    let lower = st[k + 1] - st[k];
                    let w = lower / diag[k - 1];
                    diag[k] -= w * upper[k - 1];
                    rhs[k] -= w * rhs[k - 1];
                }
                for k in (0..m).rev() {
                    let next = if k + 1 < m { moments[k + 2][c] } else { 0.0 };
                    moments[k + 1][c] = (rhs[k] - upper[k] * next) / diag[k];
                }
            }
        }
        Grid::Periodic { step } if n >= 3 => {
            let r: Vec<[f64; 4]> = (0..n)
                .map(|i| {
                    let (a, b, c) = (values[(i + n - 1) % n], values[i], values[(i + 1) % n]);
                    std::array::from_fn(|k| 6.0 * (a[k] - 2.0 * b[k] + c[k]) / (step * step))
                })
                .collect();
            // Gauss–Seidel in place: the error falls by a factor of four or more per pass.
            for _ in 0..16 {
                for i in 0..n {
                    let (a, c) = (moments[(i + n - 1) % n], moments[(i + 1) % n]);
                    moments[i] = std::array::from_fn(|k| (r[i][k] - a[k] - c[k]) / 4.0);
                }
            }
        }
        _ => {}
    }
    moments
}

impl Clone for Irregularities {
    fn clone(&self) -> Self {
        Irregularities {
            grid: self.grid.clone(),
            values: self.values.clone(),
            moments: self.moments.clone(),
            cursor: AtomicUsize::new(self.cursor.load(Ordering::Relaxed)),
            fade: self.fade,
        }
    }
}

impl PartialEq for Irregularities {
    /// Equal data; the cursor is only a search hint.
    fn eq(&self, other: &Self) -> bool {
        self.grid == other.grid && self.values == other.values && self.fade == other.fade
    }
}

impl Irregularities {
    /// A record from rows; errors name the offending row (1-based).
    pub fn new(rows: Vec<IrregularityRow>) -> Result<Self, String> {
        if rows.is_empty() {
            return Err("the irregularity record has no rows".into());
        }
        for (i, r) in rows.iter().enumerate() {
            if !r.s.is_finite() || !r.value.to_array().iter().all(|v| v.is_finite()) {
                return Err(format!("row {}: a value is not a finite number", i + 1));
            }
            if i > 0 && r.s <= rows[i - 1].s {
                return Err(format!("row {}: station s = {} does not increase (previous {})", i + 1, r.s, rows[i - 1].s));
            }
        }
        Ok(Irregularities::with_moments(Grid::Stations(rows.iter().map(|r| r.s).collect()), rows.iter().map(|r| r.value.to_array()).collect()))
    }

    /// No irregularities: zero everywhere.
    pub fn none() -> Self {
        Irregularities::with_moments(Grid::Stations(vec![0.0]), vec![[0.0; 4]])
    }

    /// Parses the CSV format (module documentation); `origin` names the source in
    /// error messages, which read `origin:line: ...`.
    pub fn parse_csv(text: &str, origin: &str) -> Result<Self, String> {
        let rows: Vec<IrregularityRow> = super::csv::parse_table(text, origin, CSV_HEADER)?
            .into_iter()
            .map(|(_, v)| IrregularityRow { s: v[0], value: Irregularity::from_array([v[1], v[2], v[3], v[4]]) })
            .collect();
        if rows.is_empty() {
            return Err(format!("{origin}: no rows after the header"));
        }
        Irregularities::new(rows).map_err(|e| format!("{origin}: {e}"))
    }

    /// Reads a CSV record file.
    pub fn read_csv(path: &Path) -> Result<Self, String> {
        let text = crate::input_file::read_text(path, "an irregularity record", MAX_FILE_BYTES)?;
        Self::parse_csv(&text, &path.display().to_string())
    }

    /// The record as CSV text that [`Self::parse_csv`] reads back exactly (shortest
    /// round-trip decimal form). A periodic record gets a closing row at s = period.
    pub fn to_csv(&self) -> String {
        let mut out = format!("{CSV_HEADER}\n");
        for r in self.rows() {
            let v = r.value;
            out.push_str(&format!("{},{},{},{},{}\n", r.s, v.alignment, v.vertical, v.cross_level, v.gauge));
        }
        out
    }

    /// Writes [`Self::to_csv`] to a file.
    pub fn write_csv(&self, path: &Path) -> Result<(), String> {
        std::fs::write(path, self.to_csv()).map_err(|e| format!("{}: {e}", path.display()))
    }

    /// The samples, in increasing s (a periodic record ends with the first sample
    /// repeated at s = period).
    pub fn rows(&self) -> impl Iterator<Item = IrregularityRow> + '_ {
        let n = self.values.len();
        let count = if self.period().is_some() { n + 1 } else { n };
        (0..count).map(move |i| IrregularityRow { s: self.station(i), value: Irregularity::from_array(self.values[i % n]) })
    }

    fn station(&self, i: usize) -> f64 {
        match &self.grid {
            Grid::Stations(s) => s[i],
            Grid::Periodic { step } => i as f64 * step,
        }
    }

    /// The number of samples.
    pub fn len(&self) -> usize {
        self.values.len()
    }

    /// Whether the record has no samples (never: a record has at least one).
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// The period of a synthetic record (None for a measured one).
    pub fn period(&self) -> Option<f64> {
        match self.grid {
            Grid::Stations(_) => None,
            Grid::Periodic { step } => Some(step * self.values.len() as f64),
        }
    }

    /// The stations covered by the samples (one period for a synthetic record).
    pub fn range(&self) -> (f64, f64) {
        match &self.grid {
            Grid::Stations(s) => (s[0], s[s.len() - 1]),
            Grid::Periodic { .. } => (0.0, self.period().unwrap_or(0.0)),
        }
    }

    /// Samples i and j around s and the weight t of j (value = v_i + t (v_j − v_i)),
    /// with 1/(s_j − s_i), 0 where the record is held constant.
    fn locate(&self, s: f64) -> (usize, usize, f64, f64) {
        match &self.grid {
            Grid::Periodic { step } => {
                let n = self.values.len();
                let u = s.rem_euclid(step * n as f64) / step;
                let j = u.floor();
                let i = (j as usize) % n;
                (i, (i + 1) % n, u - j, 1.0 / step)
            }
            Grid::Stations(st) => {
                let n = st.len();
                // `!(s >= st[0])` also holds the first value for NaN.
                if n == 1 || !(s >= st[0]) {
                    return (0, 0, 0.0, 0.0);
                }
                if s >= st[n - 1] {
                    return (n - 1, n - 1, 0.0, 0.0);
                }
                // Now n ≥ 2 and st[0] ≤ s < st[n-1]: segment i with st[i] ≤ s < st[i+1].
                let inside = |i: usize| i + 1 < n && st[i] <= s && s < st[i + 1];
                let hint = self.cursor.load(Ordering::Relaxed);
                let i = if inside(hint) {
                    hint
                } else if inside(hint + 1) {
                    hint + 1
                } else {
                    st.partition_point(|&x| x <= s) - 1
                };
                self.cursor.store(i, Ordering::Relaxed);
                let h = st[i + 1] - st[i];
                (i, i + 1, (s - st[i]) / h, 1.0 / h)
            }
        }
    }

    /// A record of samples on a grid; its spline's moments are made on first use.
    fn with_moments(grid: Grid, values: Vec<[f64; 4]>) -> Self {
        Irregularities { grid, values, moments: std::sync::OnceLock::new(), cursor: AtomicUsize::new(0), fade: None }
    }

    /// The record with a run-in: ideal track (zero) up to station `start`, then faded in
    /// over `length` \[m\] by a C2 window ([`Fade`]), the record itself beyond. A
    /// vehicle placed behind `start` starts on ideal track, in its static equilibrium,
    /// and meets the irregularities' full amplitude only after the run-in, as in a
    /// test run that enters the measured section from good track. `length` ≤ 0 (or
    /// not finite) leaves the record as it is.
    pub fn faded_in(mut self, start: f64, length: f64) -> Self {
        self.fade = (length > 0.0 && length.is_finite() && start.is_finite()).then_some(Fade { start, length });
        self
    }

    /// The spline's moments (see [`spline_moments`]).
    fn moments(&self) -> &[[f64; 4]] {
        self.moments.get_or_init(|| spline_moments(&self.grid, &self.values))
    }

    /// The irregularities at station s, their rates d/ds and their second derivatives
    /// d²/ds², on the C2 cubic spline through the samples. Unlike the linear
    /// [`Self::sample`], rails built from it have neither a kink nor a jump of
    /// curvature at a sample: a wheel running over them meets no velocity jump, and
    /// the accelerations of the vehicle's constraint contact, which need the rails'
    /// curvature, stay continuous in time.
    pub fn sample_smooth(&self, s: f64) -> (Irregularity, Irregularity, Irregularity) {
        let (value, rate, curvature) = self.spline(s);
        let Some(fade) = &self.fade else {
            return (Irregularity::from_array(value), Irregularity::from_array(rate), Irregularity::from_array(curvature));
        };
        // The product rule: (wq)′ = w′q + wq′, (wq)″ = w″q + 2w′q′ + wq″.
        let (w, dw, ddw) = fade.window(s);
        let v = std::array::from_fn(|c| w * value[c]);
        let r = std::array::from_fn(|c| dw * value[c] + w * rate[c]);
        let k = std::array::from_fn(|c| ddw * value[c] + 2.0 * dw * rate[c] + w * curvature[c]);
        (Irregularity::from_array(v), Irregularity::from_array(r), Irregularity::from_array(k))
    }

    /// The spline's value, rate and second derivative at s, before the run-in's window.
    fn spline(&self, s: f64) -> ([f64; 4], [f64; 4], [f64; 4]) {
        let (i, j, t, inv_h) = self.locate(s);
        if inv_h == 0.0 {
            return (self.values[i], [0.0; 4], [0.0; 4]);
        }
        let h = 1.0 / inv_h;
        let moments = self.moments();
        let (y0, y1, m0, m1) = (&self.values[i], &self.values[j], &moments[i], &moments[j]);
        let (a, b) = (1.0 - t, t);
        let value = std::array::from_fn(|c| a * y0[c] + b * y1[c] + ((a * a * a - a) * m0[c] + (b * b * b - b) * m1[c]) * h * h / 6.0);
        let rate = std::array::from_fn(|c| (y1[c] - y0[c]) * inv_h - ((3.0 * a * a - 1.0) * m0[c] - (3.0 * b * b - 1.0) * m1[c]) * h / 6.0);
        let curvature = std::array::from_fn(|c| a * m0[c] + b * m1[c]);
        (value, rate, curvature)
    }

    /// The irregularities at station s.
    pub fn at(&self, s: f64) -> Irregularity {
        self.sample(s).0
    }

    /// The irregularities at station s and their rates d/ds \[m/m\] (constant in each
    /// segment, zero where the ends are held).
    pub fn sample(&self, s: f64) -> (Irregularity, Irregularity) {
        let (i, j, t, inv_h) = self.locate(s);
        let (a, b) = (&self.values[i], &self.values[j]);
        let value: [f64; 4] = std::array::from_fn(|k| a[k] + t * (b[k] - a[k]));
        let rate: [f64; 4] = std::array::from_fn(|k| (b[k] - a[k]) * inv_h);
        let (w, dw) = self.fade.map_or((1.0, 0.0), |f| {
            let (w, dw, _) = f.window(s);
            (w, dw)
        });
        if w == 1.0 && dw == 0.0 {
            return (Irregularity::from_array(value), Irregularity::from_array(rate));
        }
        (Irregularity::from_array(value.map(|v| w * v)), Irregularity::from_array(std::array::from_fn(|k| dw * value[k] + w * rate[k])))
    }
}

// ---------------------------------------------------------------------------------
// Spectra

/// FRA track classes 1–6: (A_v, A_a) \[cm²·rad/m\], Ω_s, Ω_c \[rad/m\] (Hamid et al.;
/// Garg & Dukkipati 1984).
pub const FRA_TABLE: [(f64, f64, f64, f64); 6] = [
    (1.2107, 3.3634, 0.6046, 0.8245),
    (1.0181, 1.2107, 0.9308, 0.8245),
    (0.6816, 0.4128, 0.8520, 0.8245),
    (0.5376, 0.3027, 1.1312, 0.8245),
    (0.2095, 0.0762, 0.8209, 0.8245),
    (0.0339, 0.0339, 0.4380, 0.8245),
];
/// The FRA spectra's factor k (0.25 in the standard use of the table).
pub const FRA_K: f64 = 0.25;
const CM2: f64 = 1e-4;

/// ERRI B176 / German spectra: Ω_c, Ω_r, Ω_s \[rad/m\] and the half distance b \[m\]
/// between the rail contact points.
pub const ERRI_OMEGA_C: f64 = 0.8246;
pub const ERRI_OMEGA_R: f64 = 0.0206;
pub const ERRI_OMEGA_S: f64 = 0.4380;
pub const ERRI_B: f64 = 0.75;
/// (A_v, A_a, A_g) \[m·rad\] of the low and the high level.
pub const ERRI_LOW: (f64, f64, f64) = (4.032e-7, 2.119e-7, 5.32e-8);
pub const ERRI_HIGH: (f64, f64, f64) = (1.080e-6, 6.125e-7, 1.032e-7);

/// A standard track-irregularity spectrum.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Spectrum {
    Fra1,
    Fra2,
    Fra3,
    Fra4,
    Fra5,
    Fra6,
    ErriLow,
    ErriHigh,
}

/// S(Ω) = gain · (Ω²)^m / Π_i (Ω² + r_i²) with m ∈ {0, 1} and distinct r_i ≥ 0.
#[derive(Clone, Copy, Debug)]
struct Rational {
    gain: f64,
    omega2_numerator: bool,
    poles: [f64; 3],
    n: usize,
}

impl Rational {
    fn eval(&self, omega: f64) -> f64 {
        let x = omega * omega;
        let mut v = if self.omega2_numerator { self.gain * x } else { self.gain };
        for r in &self.poles[..self.n] {
            v /= x + r * r;
        }
        v
    }

    /// Partial fractions S = Σ_i c_i / (Ω² + r_i²): the residues in x = Ω² at −r_i².
    fn residues(&self) -> [f64; 3] {
        let poles = &self.poles[..self.n];
        std::array::from_fn(|i| match poles.get(i) {
            None => 0.0,
            Some(ri) => {
                let ri2 = ri * ri;
                let v = if self.omega2_numerator { -self.gain * ri2 } else { self.gain };
                poles.iter().enumerate().filter(|&(j, _)| j != i).fold(v, |v, (_, rj)| v / (rj * rj - ri2))
            }
        })
    }

    /// ∫_a^b S dΩ for 0 < a ≤ b (a = 0 allowed without a pole at the origin), in closed
    /// form: ∫ dΩ/Ω² = −1/Ω, ∫ dΩ/(Ω² + r²) = atan(Ω/r)/r, the differences written
    /// without cancellation (atan(b/r) − atan(a/r) = atan(r(b − a)/(r² + ab))).
    fn integral(&self, a: f64, b: f64) -> f64 {
        let c = self.residues();
        (0..self.n)
            .map(|i| {
                let r = self.poles[i];
                c[i] * if r == 0.0 { (b - a) / (a * b) } else { (r * (b - a)).atan2(r * r + a * b) / r }
            })
            .sum()
    }
}

impl Spectrum {
    pub const ALL: [Spectrum; 8] =
        [Spectrum::Fra1, Spectrum::Fra2, Spectrum::Fra3, Spectrum::Fra4, Spectrum::Fra5, Spectrum::Fra6, Spectrum::ErriLow, Spectrum::ErriHigh];

    /// The name in spec strings: `FRA1` … `FRA6`, `ERRI-low`, `ERRI-high`.
    pub fn name(self) -> &'static str {
        ["FRA1", "FRA2", "FRA3", "FRA4", "FRA5", "FRA6", "ERRI-low", "ERRI-high"][self as usize]
    }

    fn rational(self, q: Quantity) -> Rational {
        let r2 = |gain, a, b| Rational { gain, omega2_numerator: false, poles: [a, b, 0.0], n: 2 };
        let r3 = |gain| Rational { gain, omega2_numerator: true, poles: [ERRI_OMEGA_R, ERRI_OMEGA_C, ERRI_OMEGA_S], n: 3 };
        let erri = |(a_v, a_a, a_g): (f64, f64, f64)| {
            let wc2 = ERRI_OMEGA_C * ERRI_OMEGA_C;
            match q {
                Quantity::Vertical => r2(a_v * wc2, ERRI_OMEGA_R, ERRI_OMEGA_C),
                Quantity::Alignment => r2(a_a * wc2, ERRI_OMEGA_R, ERRI_OMEGA_C),
                // The angle Δh/(2b) has the PSD (A_v/b²)…; Δh = 2b × angle.
                Quantity::CrossLevel => r3((2.0 * ERRI_B).powi(2) * (a_v / (ERRI_B * ERRI_B)) * wc2),
                Quantity::Gauge => r3(a_g * wc2),
            }
        };
        match self {
            Spectrum::ErriLow => erri(ERRI_LOW),
            Spectrum::ErriHigh => erri(ERRI_HIGH),
            fra => {
                let (a_v, a_a, ws, wc) = FRA_TABLE[fra as usize];
                let wc2 = wc * wc;
                match q {
                    Quantity::Vertical => r2(FRA_K * a_v * CM2 * wc2, 0.0, wc),
                    Quantity::Alignment => r2(FRA_K * a_a * CM2 * wc2, 0.0, wc),
                    Quantity::CrossLevel | Quantity::Gauge => r2(4.0 * FRA_K * a_v * CM2 * wc2, wc, ws),
                }
            }
        }
    }

    /// One-sided PSD of quantity q at the angular wavenumber Ω \[rad/m\], in m²/(rad/m).
    pub fn psd(self, q: Quantity, omega: f64) -> f64 {
        self.rational(q).eval(omega)
    }

    /// ∫_{Ω_a}^{Ω_b} S dΩ \[m²\]: the variance of q in that band (0 < Ω_a ≤ Ω_b; Ω_a = 0
    /// is finite only where S is, as for ERRI), in closed form.
    pub fn band_power(self, q: Quantity, omega_a: f64, omega_b: f64) -> f64 {
        self.rational(q).integral(omega_a, omega_b)
    }
}

// ---------------------------------------------------------------------------------
// Synthesis

/// Default wavelength band \[m\] and seed of a spec string.
pub const DEFAULT_LAMBDA_MIN: f64 = 1.0;
pub const DEFAULT_LAMBDA_MAX: f64 = 120.0;
pub const DEFAULT_SEED: u64 = 0;
/// Default run-in of a synthetic record \[m\] (see [`Irregularities::faded_in`]):
/// long enough that the window's slope, at most 1.9/L, adds little to the record's
/// own (the shortest wavelengths' rates are of order 2πσ/λ_min), and that a vehicle
/// at 30 m/s meets the full amplitude after 1.7 s.
pub const DEFAULT_RUN_IN: f64 = 50.0;
/// Samples per shortest wavelength (linear interpolation then loses at most 1.9 % of
/// the amplitude at λ_min, midway between samples).
const SAMPLES_PER_LAMBDA_MIN: f64 = 16.0;
/// Least number of harmonics in the lowest octave (and in the band).
const MIN_HARMONICS: f64 = 64.0;
/// Longest run-in \[m\].
const MAX_RUN_IN: f64 = 10_000.0;
/// Largest synthetic record (samples; 32 bytes each).
const MAX_SAMPLES: usize = 1 << 22;
/// Largest irregularity record file read [bytes]: 100 km sampled every 0.25 m.
pub const MAX_FILE_BYTES: u64 = 64 << 20;

/// A synthetic irregularity: spectrum, seed, wavelength band and run-in.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Synthetic {
    pub spectrum: Spectrum,
    pub seed: u64,
    /// Shortest and longest wavelength \[m\].
    pub lambda_min: f64,
    pub lambda_max: f64,
    /// Length over which the record fades in from ideal track \[m\], from the station
    /// the model starts at ([`Source::load`]); 0: the full record from the start.
    pub run_in: f64,
}

impl Synthetic {
    /// Parses `NAME[:key=value]...`: NAME is `FRA1` … `FRA6`, `ERRI-low` or
    /// `ERRI-high` (any case); keys `seed` (unsigned integer, default 0), `lmin` and
    /// `lmax` (the wavelength band in m, default 1 and 120, 0 < lmin < lmax), `runin`
    /// (the run-in in m, default [`DEFAULT_RUN_IN`], 0 for none). Examples:
    /// `FRA4:seed=7`, `FRA6:seed=1:lmin=1:lmax=120`, `ERRI-low:seed=3:runin=0`, `ERRI-high`.
    /// Errors quote the parameter text.
    pub fn parse(text: &str) -> Result<Self, String> {
        let err = |what: String| format!("{PARAMETER} = '{text}': {what}");
        let mut parts = text.trim().split(':');
        let name = parts.next().unwrap_or("").trim();
        let spectrum = Spectrum::ALL
            .into_iter()
            .find(|s| s.name().eq_ignore_ascii_case(name))
            .ok_or_else(|| err(format!("unknown spectrum '{name}' (expected FRA1 … FRA6, ERRI-low, ERRI-high, or the name of a .csv file)")))?;
        let mut spec = Synthetic { spectrum, seed: DEFAULT_SEED, lambda_min: DEFAULT_LAMBDA_MIN, lambda_max: DEFAULT_LAMBDA_MAX, run_in: DEFAULT_RUN_IN };
        let mut seen: Vec<String> = Vec::new();
        for part in parts {
            let (key, value) = part.split_once('=').ok_or_else(|| err(format!("option '{part}' is not key=value")))?;
            let (key, value) = (key.trim().to_ascii_lowercase(), value.trim());
            if seen.contains(&key) {
                return Err(err(format!("option '{key}' is given twice")));
            }
            let length = |v: &str| match v.parse::<f64>() {
                Ok(x) if x.is_finite() && x > 0.0 => Ok(x),
                _ => Err(err(format!("{key} = '{v}' is not a positive length in m"))),
            };
            match key.as_str() {
                "seed" => spec.seed = value.parse().map_err(|_| err(format!("seed = '{value}' is not an unsigned integer")))?,
                "lmin" => spec.lambda_min = length(value)?,
                "lmax" => spec.lambda_max = length(value)?,
                "runin" => {
                    spec.run_in = match value.parse::<f64>() {
                        Ok(x) if (0.0..=MAX_RUN_IN).contains(&x) => x,
                        _ => return Err(err(format!("runin = '{value}' is not a length from 0 to {MAX_RUN_IN} m"))),
                    }
                }
                _ => return Err(err(format!("unknown option '{key}' (expected seed, lmin, lmax, runin)"))),
            }
            seen.push(key);
        }
        if spec.lambda_min >= spec.lambda_max {
            return Err(err(format!("the wavelength band needs lmin < lmax, got {} m and {} m", spec.lambda_min, spec.lambda_max)));
        }
        Ok(spec)
    }

    /// The band \[Ω_min, Ω_max\] = \[2π/λ_max, 2π/λ_min\] \[rad/m\].
    pub fn band(&self) -> (f64, f64) {
        (2.0 * PI / self.lambda_max, 2.0 * PI / self.lambda_min)
    }

    /// The variance of quantity q of the record: ∫ S dΩ over the band \[m²\].
    pub fn variance(&self, q: Quantity) -> f64 {
        let (a, b) = self.band();
        self.spectrum.band_power(q, a, b)
    }

    /// A periodic record covering at least `length` \[m\] from s = 0 (module
    /// documentation: sum of cosines by inverse FFT, sampled at λ_min/16).
    pub fn generate(&self, length: f64) -> Result<Irregularities, String> {
        let (w_lo, w_hi) = self.band();
        if !(length.is_finite() && length >= 0.0 && w_lo > 0.0 && w_lo < w_hi && w_hi.is_finite()) {
            return Err(format!("synthetic irregularities: invalid length {length} m or band {}–{} m", self.lambda_min, self.lambda_max));
        }
        let step = self.lambda_min / SAMPLES_PER_LAMBDA_MIN;
        // Period: the length, and enough harmonics in the lowest octave and the band.
        let span = length.max(MIN_HARMONICS * self.lambda_max).max(MIN_HARMONICS * 2.0 * PI / (w_hi - w_lo));
        let needed = (span / step).ceil();
        if needed > MAX_SAMPLES as f64 {
            return Err(format!(
                "synthetic irregularities {}: {needed:.0} samples needed for {span} m at {step} m, more than {MAX_SAMPLES}; shorten the track or raise lmin",
                self.spectrum.name()
            ));
        }
        let m = (needed as usize).next_power_of_two().max(2);
        let d_omega = 2.0 * PI / (m as f64 * step);
        let (k_lo, k_hi) = ((w_lo / d_omega).ceil() as usize, (w_hi / d_omega).floor() as usize);
        let mut rng = Xoshiro256::new(self.seed);
        let mut values = vec![[0.0; 4]; m];
        // c_k = a_k e^{iφ_k}, quantity after quantity, harmonic after harmonic.
        let harmonics = Quantity::ALL.map(|q| {
            let psd = self.spectrum.rational(q);
            (k_lo..=k_hi)
                .map(|k| {
                    let lo = if k == k_lo { w_lo } else { (k as f64 - 0.5) * d_omega };
                    let hi = if k == k_hi { w_hi } else { (k as f64 + 0.5) * d_omega };
                    Complex::from_polar((2.0 * psd.integral(lo, hi)).sqrt(), 2.0 * PI * rng.uniform())
                })
                .collect::<Vec<_>>()
        });
        // Two real records per inverse FFT: with the Hermitian spectra X_k = c_k/2,
        // X_{M−k} = c̄_k/2 (and Y likewise, 0 < k < M/2), z_j = Σ_k (X_k + iY_k) e^{+2πi jk/M}
        // = x_j + i y_j with x_j = Σ a_k cos(Ω_k s_j + φ_k).
        let fft = Fft::new(m);
        for pair in [0, 2] {
            let mut z = vec![Complex::new(0.0, 0.0); m];
            let i_unit = Complex::new(0.0, 1.0);
            for (i, k) in (k_lo..=k_hi).enumerate() {
                let (c, d) = (harmonics[pair][i] * 0.5, harmonics[pair + 1][i] * 0.5);
                z[k] = c + i_unit * d;
                z[m - k] = c.conj() + i_unit * d.conj();
            }
            fft.run(&mut z, true);
            for (v, z) in values.iter_mut().zip(&z) {
                v[pair] = z.re;
                v[pair + 1] = z.im;
            }
        }
        Ok(Irregularities::with_moments(Grid::Periodic { step }, values))
    }
}

/// Where the irregularities come from: the text of the FMU parameter
/// `track.irregularities`.
#[derive(Clone, Debug, PartialEq)]
pub enum Source {
    /// Empty text or `none`: no irregularities.
    None,
    /// Text ending in `.csv` (any case): a measured record.
    File(PathBuf),
    /// Anything else: a spec string ([`Synthetic::parse`]).
    Synthetic(Synthetic),
}

impl Source {
    pub fn parse(text: &str) -> Result<Self, String> {
        let t = text.trim();
        if t.is_empty() || t.eq_ignore_ascii_case("none") {
            Ok(Source::None)
        } else if t.to_ascii_lowercase().ends_with(".csv") {
            Ok(Source::File(PathBuf::from(t)))
        } else {
            Synthetic::parse(t).map(Source::Synthetic)
        }
    }

    /// The record: a relative file name is looked up in `base` (e.g. the FMU's
    /// resources folder); a synthetic record covers at least `length` \[m\] and fades
    /// in over its run-in from station `start` (where the model's leading wheelset
    /// starts: every wheelset starts on ideal track). A measured record is taken as it
    /// is, from its first row.
    pub fn load(&self, base: Option<&Path>, length: f64, start: f64) -> Result<Irregularities, String> {
        match self {
            Source::None => Ok(Irregularities::none()),
            Source::File(p) => Irregularities::read_csv(&match base {
                Some(b) if p.is_relative() => b.join(p),
                _ => p.clone(),
            }),
            Source::Synthetic(s) => Ok(s.generate(length)?.faded_in(start, s.run_in)),
        }
    }
}

// ---------------------------------------------------------------------------------
// Pseudo-random numbers: xoshiro256** (Blackman & Vigna 2018) seeded by SplitMix64.

fn splitmix64(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

struct Xoshiro256([u64; 4]);

impl Xoshiro256 {
    fn new(seed: u64) -> Self {
        let mut sm = seed;
        Xoshiro256(std::array::from_fn(|_| splitmix64(&mut sm)))
    }

    fn next_u64(&mut self) -> u64 {
        let s = &mut self.0;
        let result = s[1].wrapping_mul(5).rotate_left(7).wrapping_mul(9);
        let t = s[1] << 17;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = s[3].rotate_left(45);
        result
    }

    /// Uniform on [0, 1) with 53 random bits.
    fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

// ---------------------------------------------------------------------------------
// FFT: iterative radix-2 (Cooley–Tukey), twiddles computed directly (no recurrence).

struct Fft {
    n: usize,
    /// e^{−2πi j/n}, j < n/2.
    twiddles: Vec<Complex<f64>>,
}

impl Fft {
    fn new(n: usize) -> Self {
        assert!(n.is_power_of_two(), "FFT size {n} is not a power of two");
        Fft { n, twiddles: (0..n / 2).map(|j| Complex::from_polar(1.0, -2.0 * PI * j as f64 / n as f64)).collect() }
    }

    /// In place: X_k = Σ_j x_j e^{∓2πi jk/n} (− forward, + inverse), unnormalised.
    fn run(&self, x: &mut [Complex<f64>], inverse: bool) {
        let n = x.len();
        assert_eq!(n, self.n, "FFT size mismatch");
        if n < 2 {
            return;
        }
        let bits = n.trailing_zeros();
        for i in 0..n {
            let j = i.reverse_bits() >> (usize::BITS - bits);
            if j > i {
                x.swap(i, j);
            }
        }
        let mut len = 2;
        while len <= n {
            let stride = n / len;
            let half = len / 2;
            for chunk in x.chunks_exact_mut(len) {
                let (lo, hi) = chunk.split_at_mut(half);
                for (j, (u, v)) in lo.iter_mut().zip(hi.iter_mut()).enumerate() {
                    let w = self.twiddles[j * stride];
                    let wi = if inverse { -w.im } else { w.im };
                    let (vr, vi) = (v.re * w.re - v.im * wi, v.re * wi + v.im * w.re);
                    (v.re, v.im) = (u.re - vr, u.im - vi);
                    (u.re, u.im) = (u.re + vr, u.im + vi);
                }
            }
            len *= 2;
        }
    }
}

#[cfg(test)]
mod tests {
    /// The smooth record passes through every sample, its rate and curvature are
    /// continuous across a sample, and they are the derivatives of its value.
    #[test]
    fn smooth_sampling_is_c2_through_the_samples() {
        let irr = Synthetic::parse("ERRI-high:seed=7").unwrap().generate(300.0).unwrap();
        let rows: Vec<IrregularityRow> = irr.rows().take(40).collect();
        for r in &rows[1..30] {
            let (v, _, _) = irr.sample_smooth(r.s);
            assert!((v.alignment - r.value.alignment).abs() < 1e-15 && (v.cross_level - r.value.cross_level).abs() < 1e-15);
            let (_, before, cb) = irr.sample_smooth(r.s - 1e-9);
            let (_, after, ca) = irr.sample_smooth(r.s + 1e-9);
            assert!((before.vertical - after.vertical).abs() < 1e-6 * (1e-3 + before.vertical.abs()), "rate jumps at {}", r.s);
            assert!((cb.alignment - ca.alignment).abs() < 1e-5 * (1e-3 + cb.alignment.abs()), "curvature jumps at {}", r.s);
        }
        for s in [10.137, 55.5511, 123.4567] {
            let h = 1e-6;
            let ((p, dp, _), (m, dm, _), (_, d, c)) = (irr.sample_smooth(s + h), irr.sample_smooth(s - h), irr.sample_smooth(s));
            assert!(((p.alignment - m.alignment) / (2.0 * h) - d.alignment).abs() < 1e-6 * (1e-3 + d.alignment.abs()));
            assert!(((dp.vertical - dm.vertical) / (2.0 * h) - c.vertical).abs() < 1e-4 * (1e-3 + c.vertical.abs()));
        }
    }

    use super::*;

    fn row(s: f64, a: f64, v: f64, c: f64, g: f64) -> IrregularityRow {
        IrregularityRow { s, value: Irregularity { alignment: a, vertical: v, cross_level: c, gauge: g } }
    }

    fn rel(a: f64, b: f64) -> f64 {
        (a - b).abs() / b.abs()
    }

    #[test]
    fn csv_round_trip() {
        let rows = vec![row(-3.5, 1e-3, -2e-3, 0.1 / 3.0, 7e-4), row(0.0, 0.0, 0.0, 0.0, 0.0), row(12.25, -1.234_567_890_123e-3, 5e-4, -3e-3, -1e-9)];
        let rec = Irregularities::new(rows.clone()).unwrap();
        let text = rec.to_csv();
        assert!(text.starts_with(CSV_HEADER));
        let back = Irregularities::parse_csv(&format!("# measured\n\n{text}# end\n"), "t.csv").unwrap();
        assert_eq!(back, rec);
        assert_eq!(back.rows().collect::<Vec<_>>(), rows);
        // Spaces around the header's names and the values are accepted.
        let spaced = Irregularities::parse_csv("s, alignment, vertical, cross_level, gauge\n 1 , 2e-3 ,0,0,0\r\n", "t.csv").unwrap();
        assert_eq!(spaced.at(1.0).alignment, 2e-3);
        // Through a file.
        let path = std::env::temp_dir().join(format!("railfmu-irr-{}.csv", std::process::id()));
        rec.write_csv(&path).unwrap();
        let from_file = Irregularities::read_csv(&path);
        std::fs::remove_file(&path).unwrap();
        assert_eq!(from_file.unwrap(), rec);
    }

    #[test]
    fn csv_errors_name_file_and_line() {
        let h = CSV_HEADER;
        let e = Irregularities::read_csv(Path::new("/nonexistent/irr.csv")).unwrap_err();
        assert!(e.starts_with("/nonexistent/irr.csv:"), "{e}");
        let e = Irregularities::parse_csv("# c\ns,alignment,vertical,crosslevel,gauge\n0,0,0,0,0\n", "x.csv").unwrap_err();
        assert!(e.starts_with("x.csv:2:") && e.contains("header"), "{e}");
        let e = Irregularities::parse_csv(&format!("{h}\n0,0,0,0,0\n# c\n\n0,1,0,0,0\n"), "x.csv").unwrap_err();
        assert!(e.starts_with("x.csv:5:") && e.contains("does not increase"), "{e}");
        let e = Irregularities::parse_csv(&format!("{h}\n0,0,0,0,0\n1,0,0,0,0\n0.5,0,0,0,0\n"), "x.csv").unwrap_err();
        assert!(e.starts_with("x.csv:4:") && e.contains("does not increase"), "{e}");
        for bad in ["NaN", "inf", "-inf"] {
            let e = Irregularities::parse_csv(&format!("{h}\n0,0,0,{bad},0\n"), "x.csv").unwrap_err();
            assert!(e.starts_with("x.csv:2:") && e.contains("finite"), "{e}");
        }
        let e = Irregularities::parse_csv(&format!("{h}\nNaN,0,0,0,0\n"), "x.csv").unwrap_err();
        assert!(e.starts_with("x.csv:2:") && e.contains("finite"), "{e}");
        let e = Irregularities::parse_csv(&format!("{h}\n0,0,abc,0,0\n"), "x.csv").unwrap_err();
        assert!(e.starts_with("x.csv:2:") && e.contains("'abc' is not a number"), "{e}");
        for (line, found) in [("0,0,0,0", 4), ("0,0,0,0,0,0", 6)] {
            let e = Irregularities::parse_csv(&format!("{h}\n{line}\n"), "x.csv").unwrap_err();
            assert!(e.starts_with("x.csv:2:") && e.contains(&format!("expected 5 comma-separated values, found {found}")), "{e}");
        }
        assert!(Irregularities::parse_csv("# nothing\n", "x.csv").unwrap_err().contains("x.csv: no header"));
        assert!(Irregularities::parse_csv(&format!("{h}\n# only comments\n"), "x.csv").unwrap_err().contains("x.csv: no rows"));
        assert!(Irregularities::new(vec![row(1.0, 0.0, 0.0, 0.0, 0.0), row(1.0, 0.0, 0.0, 0.0, 0.0)]).unwrap_err().starts_with("row 2:"));
        assert!(Irregularities::new(vec![row(0.0, f64::NAN, 0.0, 0.0, 0.0)]).unwrap_err().starts_with("row 1:"));
    }

    #[test]
    fn linear_interpolation_rates_and_held_ends() {
        // Rows on a quadratic, so that each segment's chord differs from its neighbours'.
        let f = |s: f64| [1e-3 * s * s, -2e-4 * s, 3e-5 * s * s - 1e-3, 1e-4 * (s - 2.0)];
        let st = [0.0, 0.5, 2.0, 2.25, 7.0, 10.0];
        let rec = Irregularities::new(st.iter().map(|&s| IrregularityRow { s, value: Irregularity::from_array(f(s)) }).collect()).unwrap();
        // Reference: the chord of the segment holding s, found without the cursor.
        let expect = |s: f64| {
            let i = (0..st.len() - 1).find(|&i| st[i] <= s && s < st[i + 1]).unwrap();
            let (a, b) = (f(st[i]), f(st[i + 1]));
            let t = (s - st[i]) / (st[i + 1] - st[i]);
            (std::array::from_fn::<f64, 4, _>(|k| a[k] + t * (b[k] - a[k])), std::array::from_fn::<f64, 4, _>(|k| (b[k] - a[k]) / (st[i + 1] - st[i])))
        };
        // Forward in small steps, backwards, and by jumps: the cursor must never be stale.
        let forward: Vec<f64> = (0..1000).map(|i| i as f64 * 0.01).collect();
        let backward: Vec<f64> = forward.iter().rev().copied().collect();
        let jumps = [9.9, 0.1, 5.0, 2.1, 2.2, 0.6, 9.99, 0.0, 2.0];
        for &s in forward.iter().chain(&backward).chain(&jumps) {
            let (v, r) = rec.sample(s);
            let (ev, er) = expect(s);
            for k in 0..4 {
                assert!((v.to_array()[k] - ev[k]).abs() <= 1e-15, "s = {s}, k = {k}");
                assert!((r.to_array()[k] - er[k]).abs() <= 1e-13, "s = {s}, k = {k}");
            }
        }
        // At the stations the rows are reproduced exactly; outside, the ends are held.
        for &s in &st {
            assert_eq!(rec.at(s).to_array(), f(s));
        }
        assert_eq!(rec.sample(-4.0), (Irregularity::from_array(f(0.0)), Irregularity::default()));
        assert_eq!(rec.sample(1e9), (Irregularity::from_array(f(10.0)), Irregularity::default()));
        assert_eq!(rec.range(), (0.0, 10.0));
        assert_eq!(rec.period(), None);
        assert_eq!(Irregularities::none().at(123.0), Irregularity::default());
    }

    #[test]
    fn rail_deviations_from_the_four_quantities() {
        let irr = Irregularity { alignment: 2e-3, vertical: -1e-3, cross_level: 4e-3, gauge: 6e-3 };
        let r = irr.rails();
        // Gauge widening moves the left rail left and the right rail right by half each;
        // a positive cross level lifts the right rail and lowers the left by half each.
        assert_eq!(r, RailDeviations { left_lateral: 5e-3, left_vertical: -3e-3, right_lateral: -1e-3, right_vertical: 1e-3 });
        assert_eq!(r.left_lateral - r.right_lateral, irr.gauge);
        assert_eq!(r.right_vertical - r.left_vertical, irr.cross_level);
        let back = Irregularity::from_rails(&r);
        for q in Quantity::ALL {
            assert!((back.get(q) - irr.get(q)).abs() < 1e-18, "{q:?}");
        }
    }

    #[test]
    fn fra_spectra_follow_the_table_in_si_units() {
        // The class 6 and class 1 rows of the FRA table, and the formulas written out in cm².
        for (spectrum, a_v, a_a, ws, wc) in [(Spectrum::Fra6, 0.0339, 0.0339, 0.4380, 0.8245), (Spectrum::Fra1, 1.2107, 3.3634, 0.6046, 0.8245)] {
            for omega in [0.02, 0.1, 0.5, 0.8245, 2.0, 6.0] {
                let (w2, wc2, ws2) = (omega * omega, wc * wc, ws * ws);
                let cm2 = |a: f64| 0.25 * a * wc2 / (w2 * (w2 + wc2));
                let cross = 4.0 * 0.25 * a_v * wc2 / ((w2 + wc2) * (w2 + ws2));
                assert!(rel(spectrum.psd(Quantity::Vertical, omega), cm2(a_v) * 1e-4) < 1e-14);
                assert!(rel(spectrum.psd(Quantity::Alignment, omega), cm2(a_a) * 1e-4) < 1e-14);
                assert!(rel(spectrum.psd(Quantity::CrossLevel, omega), cross * 1e-4) < 1e-14);
                assert!(rel(spectrum.psd(Quantity::Gauge, omega), cross * 1e-4) < 1e-14);
            }
        }
        // Rougher classes have more power at every wavelength (vertical: A_v decreases).
        for omega in [0.05, 0.5, 5.0] {
            let v: Vec<f64> = Spectrum::ALL[..6].iter().map(|s| s.psd(Quantity::Vertical, omega)).collect();
            assert!(v.windows(2).all(|w| w[0] > w[1]), "{v:?}");
        }
    }

    #[test]
    fn erri_high_matches_the_gensys_ore_b176_table() {
        // GENSYS TRC_IPSD, "ORE B176 high level" [m²/(1/m)] at wavelengths [m]: an
        // independent tabulation; per cycle/m = 2π × per rad/m.
        let table = [
            (314.16, 8.2268e-3, 4.6657e-3),
            (50.0, 4.0897e-4, 2.3194e-4),
            (10.0, 1.0863e-5, 6.1608e-6),
            (5.0, 1.2931e-6, 7.3333e-7),
            (0.01, 2.9605e-17, 1.6790e-17),
        ];
        for (lambda, vert, lat) in table {
            let omega = 2.0 * PI / lambda;
            assert!(rel(2.0 * PI * Spectrum::ErriHigh.psd(Quantity::Vertical, omega), vert) < 1e-4, "vertical at {lambda} m");
            assert!(rel(2.0 * PI * Spectrum::ErriHigh.psd(Quantity::Alignment, omega), lat) < 1e-4, "lateral at {lambda} m");
        }
    }

    #[test]
    fn erri_cross_level_is_the_angle_spectrum_times_2b_squared() {
        // A_v, A_a, A_g [m·rad] as published (low, high level).
        for (spectrum, (a_v, a_a, a_g)) in [(Spectrum::ErriLow, (4.032e-7, 2.119e-7, 5.32e-8)), (Spectrum::ErriHigh, (1.080e-6, 6.125e-7, 1.032e-7))] {
            for omega in [0.01, 0.1, 0.4380, 1.0, 6.0] {
                let (w2, wc2, wr2, ws2) = (omega * omega, 0.8246f64.powi(2), 0.0206f64.powi(2), 0.4380f64.powi(2));
                let two = |a: f64| a * wc2 / ((w2 + wr2) * (w2 + wc2));
                let angle = (a_v / 0.75f64.powi(2)) * wc2 * w2 / ((w2 + wr2) * (w2 + wc2) * (w2 + ws2));
                let gauge = a_g * wc2 * w2 / ((w2 + wr2) * (w2 + wc2) * (w2 + ws2));
                assert!(rel(spectrum.psd(Quantity::Vertical, omega), two(a_v)) < 1e-14);
                assert!(rel(spectrum.psd(Quantity::Alignment, omega), two(a_a)) < 1e-14);
                assert!(rel(spectrum.psd(Quantity::CrossLevel, omega), 1.5f64.powi(2) * angle) < 1e-14);
                assert!(rel(spectrum.psd(Quantity::Gauge, omega), gauge) < 1e-14);
            }
        }
        // Both families: S_cross / S_vertical = 4 Ω²/(Ω² + Ω_s²) (uncorrelated rails at
        // short wavelengths), so the two conversions agree.
        for (spectrum, ws) in [(Spectrum::ErriLow, ERRI_OMEGA_S), (Spectrum::Fra3, FRA_TABLE[2].2)] {
            for omega in [0.05, 0.5, 5.0] {
                let ratio = spectrum.psd(Quantity::CrossLevel, omega) / spectrum.psd(Quantity::Vertical, omega);
                assert!(rel(ratio, 4.0 * omega * omega / (omega * omega + ws * ws)) < 1e-13, "{spectrum:?}");
            }
        }
    }

    /// ∫_a^b f dΩ by composite Simpson in u = ln Ω (dΩ = Ω du), n even.
    fn simpson_log(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
        let (ua, h) = (a.ln(), (b.ln() - a.ln()) / n as f64);
        let g = |i: usize| {
            let w = (ua + i as f64 * h).exp();
            f(w) * w
        };
        let inner: f64 = (1..n).map(|i| if i % 2 == 1 { 4.0 * g(i) } else { 2.0 * g(i) }).sum();
        (g(0) + inner + g(n)) * h / 3.0
    }

    #[test]
    fn band_power_is_the_integral_of_the_psd() {
        let bands = [(2.0 * PI / 300.0, 2.0 * PI / 150.0), (2.0 * PI / 120.0, 2.0 * PI), (0.4, 0.41), (1.0, 60.0)];
        for spectrum in Spectrum::ALL {
            for q in Quantity::ALL {
                for (a, b) in bands {
                    let exact = spectrum.band_power(q, a, b);
                    let numeric = simpson_log(|w| spectrum.psd(q, w), a, b, 4000);
                    assert!(rel(exact, numeric) < 1e-10, "{spectrum:?} {q:?} [{a}, {b}]: {exact} vs {numeric}");
                }
                // Additive over adjacent bands.
                let (a, m, b) = (0.05, 0.3, 3.0);
                assert!(rel(spectrum.band_power(q, a, m) + spectrum.band_power(q, m, b), spectrum.band_power(q, a, b)) < 1e-13);
            }
        }
        // The ERRI spectra are finite at Ω = 0: ∫_0^∞ S_vertical = π A_v Ω_c / (2 Ω_r (Ω_r + Ω_c)).
        let (wc, wr) = (ERRI_OMEGA_C, ERRI_OMEGA_R);
        let total = Spectrum::ErriLow.band_power(Quantity::Vertical, 0.0, 1e12);
        assert!(rel(total, PI * ERRI_LOW.0 * wc / (2.0 * wr * (wr + wc))) < 1e-10, "{total}");
    }

    fn dft(x: &[Complex<f64>], inverse: bool) -> Vec<Complex<f64>> {
        let n = x.len();
        let sign = if inverse { 1.0 } else { -1.0 };
        (0..n).map(|k| x.iter().enumerate().map(|(j, &v)| v * Complex::from_polar(1.0, sign * 2.0 * PI * ((j * k) % n) as f64 / n as f64)).sum()).collect()
    }

    #[test]
    fn fft_matches_the_direct_dft() {
        let mut rng = Xoshiro256::new(42);
        for n in [1usize, 2, 4, 8, 64, 256] {
            let x: Vec<Complex<f64>> = (0..n).map(|_| Complex::new(rng.uniform() - 0.5, rng.uniform() - 0.5)).collect();
            let fft = Fft::new(n);
            for inverse in [false, true] {
                let mut y = x.clone();
                fft.run(&mut y, inverse);
                let d = dft(&x, inverse);
                let err = y.iter().zip(&d).map(|(a, b)| (a - b).norm()).fold(0.0, f64::max);
                assert!(err < 1e-12 * n as f64, "n = {n}: {err}");
            }
            // Inverse after forward is n times the identity.
            let mut y = x.clone();
            fft.run(&mut y, false);
            fft.run(&mut y, true);
            let err = y.iter().zip(&x).map(|(a, b)| (a / n as f64 - b).norm()).fold(0.0, f64::max);
            assert!(err < 1e-14, "n = {n}: {err}");
        }
    }

    #[test]
    fn prng_reference_value_and_uniformity() {
        // SplitMix64 from state 0 (Vigna's reference implementation).
        let mut state = 0;
        assert_eq!(splitmix64(&mut state), 0xE220_A839_7B1D_CDAF);
        // 2^16 uniforms: mean, variance and 16-bin counts within 4.5 standard deviations.
        let mut rng = Xoshiro256::new(7);
        let n = 1 << 16;
        let u: Vec<f64> = (0..n).map(|_| rng.uniform()).collect();
        assert!(u.iter().all(|&x| (0.0..1.0).contains(&x)));
        let mean = u.iter().sum::<f64>() / n as f64;
        let var = u.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
        assert!((mean - 0.5).abs() < 4.5 * (1.0 / 12.0 / n as f64).sqrt(), "{mean}");
        assert!((var - 1.0 / 12.0).abs() < 4.5 * (1.0 / 180.0 / n as f64).sqrt(), "{var}");
        let mut bins = [0usize; 16];
        u.iter().for_each(|&x| bins[(x * 16.0) as usize] += 1);
        let e = n as f64 / 16.0;
        assert!(bins.iter().all(|&c| (c as f64 - e).abs() < 4.5 * (e * 15.0 / 16.0).sqrt()), "{bins:?}");
    }

    /// Octave bands \[Ω_min 2^i, Ω_min 2^(i+1)\] up to Ω_max (the last one shorter).
    fn octaves(w_lo: f64, w_hi: f64) -> Vec<(f64, f64)> {
        let mut v = Vec::new();
        let mut a = w_lo;
        while a < w_hi * (1.0 - 1e-12) {
            v.push((a, (2.0 * a).min(w_hi)));
            a *= 2.0;
        }
        v
    }

    /// One-sided band powers of samples x (step h) by the periodogram of the whole
    /// sequence with window w: Σ over bins with centre in the band of 2|X_m|²/(n Σw²).
    fn band_powers(x: &[f64], h: f64, window: impl Fn(usize, usize) -> f64, bands: &[(f64, f64)]) -> Vec<f64> {
        let n = x.len();
        let w: Vec<f64> = (0..n).map(|j| window(j, n)).collect();
        let mean = x.iter().sum::<f64>() / n as f64;
        let mut z: Vec<Complex<f64>> = x.iter().zip(&w).map(|(v, w)| Complex::new((v - mean) * w, 0.0)).collect();
        Fft::new(n).run(&mut z, false);
        let norm = 2.0 / (n as f64 * w.iter().map(|w| w * w).sum::<f64>());
        let d_omega = 2.0 * PI / (n as f64 * h);
        bands.iter().map(|&(a, b)| (1..n / 2).filter(|&m| (a..b).contains(&(m as f64 * d_omega))).map(|m| z[m].norm_sqr() * norm).sum()).collect()
    }

    #[test]
    fn record_psd_matches_the_target_in_every_octave() {
        // The track issue's acceptance test, for every spectrum and quantity in the default
        // band: the periodogram of one period of the record, sampled through `at` at
        // 0.25 m off the generator's grid (so linear interpolation is included). The
        // issue asks for 10 %; over an exact period only the interpolation's loss at
        // the short-wave end remains (under 2 %), so 3 % is required.
        for spectrum in Spectrum::ALL {
            let syn = Synthetic { spectrum, seed: 11, lambda_min: 1.0, lambda_max: 120.0, run_in: 0.0 };
            let rec = syn.generate(0.0).unwrap();
            let period = rec.period().unwrap();
            let h = 0.25;
            let n = (period / h).round() as usize;
            assert_eq!(n as f64 * h, period);
            let bands = octaves(2.0 * PI / 120.0, 2.0 * PI);
            assert_eq!(bands.len(), 7);
            for q in Quantity::ALL {
                let x: Vec<f64> = (0..n).map(|j| rec.at(0.03 + j as f64 * h).get(q)).collect();
                let est = band_powers(&x, h, |_, _| 1.0, &bands);
                for (&(a, b), p) in bands.iter().zip(&est) {
                    let target = spectrum.band_power(q, a, b);
                    assert!(rel(*p, target) < 0.03, "{spectrum:?} {q:?} band {:.1}–{:.1} m: {p:e} vs {target:e}", 2.0 * PI / b, 2.0 * PI / a);
                }
            }
        }
    }

    #[test]
    fn welch_estimate_averaged_over_seeds_matches_the_target() {
        // Independent of the record's period: Hann-windowed segments (half the period,
        // 50 % overlap) averaged over segments and 8 seeds.
        for spectrum in [Spectrum::Fra4, Spectrum::ErriHigh] {
            let bands = octaves(2.0 * PI / 120.0, 2.0 * PI);
            let mut sum = vec![[0.0; 4]; bands.len()];
            let mut count = 0.0;
            for seed in 100..108 {
                let rec = Synthetic { spectrum, seed, lambda_min: 1.0, lambda_max: 120.0, run_in: 0.0 }.generate(0.0).unwrap();
                let h = 0.25;
                let n = (rec.period().unwrap() / h) as usize / 2;
                for start in [0, n / 2, n] {
                    for q in Quantity::ALL {
                        let x: Vec<f64> = (0..n).map(|j| rec.at(0.1 + (start + j) as f64 * h).get(q)).collect();
                        let hann = |j: usize, n: usize| 0.5 - 0.5 * (2.0 * PI * j as f64 / n as f64).cos();
                        for (i, p) in band_powers(&x, h, hann, &bands).into_iter().enumerate() {
                            sum[i][q as usize] += p;
                        }
                    }
                    count += 1.0;
                }
            }
            for (i, &(a, b)) in bands.iter().enumerate() {
                for q in Quantity::ALL {
                    let (p, target) = (sum[i][q as usize] / count, spectrum.band_power(q, a, b));
                    assert!(rel(p, target) < 0.10, "{spectrum:?} {q:?} band {:.1}–{:.1} m: {p:e} vs {target:e}", 2.0 * PI / b, 2.0 * PI / a);
                }
            }
        }
    }

    #[test]
    fn record_variance_is_the_band_power() {
        for spectrum in [Spectrum::Fra1, Spectrum::Fra6, Spectrum::ErriLow] {
            let syn = Synthetic { spectrum, seed: 5, lambda_min: 2.0, lambda_max: 60.0, run_in: 0.0 };
            let rec = syn.generate(5000.0).unwrap();
            assert!(rec.period().unwrap() >= 5000.0);
            for q in Quantity::ALL {
                // At the generator's samples, over one period: exact (Parseval).
                let x: Vec<f64> = rec.rows().take(rec.len()).map(|r| r.value.get(q)).collect();
                let mean = x.iter().sum::<f64>() / x.len() as f64;
                let var = x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64;
                assert!(mean.abs() < 1e-12 * var.sqrt(), "{spectrum:?} {q:?}: mean {mean}");
                assert!(rel(var, syn.variance(q)) < 1e-9, "{spectrum:?} {q:?}: {var} vs {}", syn.variance(q));
                // Through `at`, off the grid (0.3 m steps over one period, starting 0.05 m
                // past a sample): linear interpolation loses at most 2 % at λ_min, where
                // these spectra hold little power.
                let period = rec.period().unwrap();
                let n = (period / 0.3).floor() as usize;
                let y: Vec<f64> = (0..n).map(|j| rec.at(0.05 + j as f64 * period / n as f64).get(q)).collect();
                let mean = y.iter().sum::<f64>() / n as f64;
                let var = y.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n as f64;
                assert!(rel(var, syn.variance(q)) < 0.01, "{spectrum:?} {q:?}: {var} vs {}", syn.variance(q));
            }
        }
    }

    #[test]
    fn seeds_reproduce_and_differ() {
        let syn = Synthetic::parse("FRA4:seed=7").unwrap();
        let (a, b) = (syn.generate(500.0).unwrap(), syn.generate(500.0).unwrap());
        assert_eq!(a, b);
        let c = Synthetic { seed: 8, ..syn }.generate(500.0).unwrap();
        assert_eq!(c.len(), a.len());
        for q in Quantity::ALL {
            let (x, y): (Vec<f64>, Vec<f64>) = a.rows().zip(c.rows()).map(|(r, s)| (r.value.get(q), s.value.get(q))).unzip();
            let dot = |u: &[f64], v: &[f64]| u.iter().zip(v).map(|(p, q)| p * q).sum::<f64>();
            let corr = dot(&x, &y) / (dot(&x, &x) * dot(&y, &y)).sqrt();
            assert!(corr.abs() < 0.5, "{q:?}: correlation {corr} between seeds 7 and 8");
        }
        // The quantities of one record are independent draws, not copies (FRA cross
        // level and gauge share one PSD).
        let (x, y): (Vec<f64>, Vec<f64>) = a.rows().map(|r| (r.value.cross_level, r.value.gauge)).unzip();
        let dot = |u: &[f64], v: &[f64]| u.iter().zip(v).map(|(p, q)| p * q).sum::<f64>();
        let corr = dot(&x, &y) / (dot(&x, &x) * dot(&y, &y)).sqrt();
        assert!(corr.abs() < 0.5, "cross level and gauge: correlation {corr}");
    }

    #[test]
    fn synthetic_records_are_periodic_and_continuous() {
        let syn = Synthetic::parse("ERRI-high:seed=3:lmin=0.5:lmax=40").unwrap();
        let rec = syn.generate(100.0).unwrap();
        let p = rec.period().unwrap();
        assert_eq!(rec.range(), (0.0, p));
        for s in [0.0, 0.37, 17.1, p - 0.01] {
            let (a, b, c) = (rec.at(s), rec.at(s + 3.0 * p), rec.at(s - 2.0 * p));
            for q in Quantity::ALL {
                let tol = 1e-9 * syn.variance(q).sqrt();
                assert!((a.get(q) - b.get(q)).abs() < tol && (a.get(q) - c.get(q)).abs() < tol, "{q:?} at {s}");
            }
        }
        // Across the wrap: the last segment runs from the last sample to the first.
        let step = p / rec.len() as f64;
        let (v, r) = rec.sample(p - 0.5 * step);
        let (first, last) = (rec.at(0.0), rec.at(p - step));
        for q in Quantity::ALL {
            assert!((v.get(q) - 0.5 * (first.get(q) + last.get(q))).abs() < 1e-15);
            assert!((r.get(q) - (first.get(q) - last.get(q)) / step).abs() < 1e-12);
        }
        // The CSV export reads back as a measured record equal on [0, period].
        let back = Irregularities::parse_csv(&rec.to_csv(), "export.csv").unwrap();
        assert_eq!(back.len(), rec.len() + 1);
        for s in [0.0, 1.234, 0.5 * p, p - 0.3 * step, p] {
            for q in Quantity::ALL {
                assert!((back.at(s).get(q) - rec.at(s).get(q)).abs() < 1e-15, "{q:?} at {s}");
            }
        }
    }

    #[test]
    fn spec_strings_parse_with_defaults() {
        let s = Synthetic::parse("FRA4:seed=7").unwrap();
        assert_eq!(s, Synthetic { spectrum: Spectrum::Fra4, seed: 7, lambda_min: DEFAULT_LAMBDA_MIN, lambda_max: DEFAULT_LAMBDA_MAX, run_in: DEFAULT_RUN_IN });
        let s = Synthetic::parse("FRA6:seed=1:lmin=1:lmax=120").unwrap();
        assert_eq!(s, Synthetic { spectrum: Spectrum::Fra6, seed: 1, lambda_min: 1.0, lambda_max: 120.0, run_in: DEFAULT_RUN_IN });
        assert_eq!(Synthetic::parse("ERRI-low:seed=3").unwrap().spectrum, Spectrum::ErriLow);
        let s = Synthetic::parse(" erri-HIGH ").unwrap();
        assert_eq!(s, Synthetic { spectrum: Spectrum::ErriHigh, seed: DEFAULT_SEED, lambda_min: 1.0, lambda_max: 120.0, run_in: DEFAULT_RUN_IN });
        let s = Synthetic::parse("fra2: LMAX = 300 :lmin=2.5:Seed=18446744073709551615").unwrap();
        assert_eq!((s.spectrum, s.seed, s.lambda_min, s.lambda_max), (Spectrum::Fra2, u64::MAX, 2.5, 300.0));
        for spectrum in Spectrum::ALL {
            assert_eq!(Synthetic::parse(spectrum.name()).unwrap().spectrum, spectrum);
        }
        let (a, b) = s.band();
        assert!(rel(a, 2.0 * PI / 300.0) < 1e-15 && rel(b, 2.0 * PI / 2.5) < 1e-15);
    }

    #[test]
    fn spec_string_errors_quote_the_parameter() {
        let cases = [
            ("FRA7:seed=1", "unknown spectrum 'FRA7'"),
            ("FRA0", "unknown spectrum 'FRA0'"),
            ("ERRI-mid", "unknown spectrum 'ERRI-mid'"),
            ("", "unknown spectrum ''"),
            ("FRA4:seed=-1", "seed = '-1' is not an unsigned integer"),
            ("FRA4:seed=abc", "seed = 'abc' is not an unsigned integer"),
            ("FRA4:seed=1.5", "seed = '1.5' is not an unsigned integer"),
            ("FRA4:lmin=0", "lmin = '0' is not a positive length"),
            ("FRA4:lmin=-2", "lmin = '-2' is not a positive length"),
            ("FRA4:lmax=NaN", "lmax = 'NaN' is not a positive length"),
            ("FRA4:lmax=inf", "lmax = 'inf' is not a positive length"),
            ("FRA4:lmin=x", "lmin = 'x' is not a positive length"),
            ("FRA4:lmin=50:lmax=20", "lmin < lmax"),
            ("FRA4:lmin=200", "lmin < lmax"),
            ("FRA4:speed=3", "unknown option 'speed'"),
            ("FRA4:seed", "option 'seed' is not key=value"),
            ("FRA4:", "option '' is not key=value"),
            ("FRA4:seed=1:seed=2", "option 'seed' is given twice"),
        ];
        for (text, message) in cases {
            let e = Synthetic::parse(text).unwrap_err();
            assert!(e.starts_with(&format!("{PARAMETER} = '{text}': ")) && e.contains(message), "{text}: {e}");
        }
        // Too many samples for the record is an error, not an allocation failure.
        let e = Synthetic::parse("FRA4:lmin=0.01").unwrap().generate(1e6).unwrap_err();
        assert!(e.contains("raise lmin"), "{e}");
        assert!(Synthetic::parse("FRA4").unwrap().generate(f64::NAN).is_err());
    }

    #[test]
    fn source_parses_files_specs_and_none() {
        assert_eq!(Source::parse("").unwrap(), Source::None);
        assert_eq!(Source::parse(" None ").unwrap(), Source::None);
        assert_eq!(Source::parse("track/irr.CSV").unwrap(), Source::File(PathBuf::from("track/irr.CSV")));
        assert_eq!(Source::parse("FRA5:seed=2").unwrap(), Source::Synthetic(Synthetic::parse("FRA5:seed=2").unwrap()));
        assert!(Source::parse("irregularities.txt").unwrap_err().contains("unknown spectrum 'irregularities.txt'"));
        // A relative file is found in the base folder (the FMU's resources).
        let dir = std::env::temp_dir().join(format!("railfmu-irr-src-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("m.csv"), format!("{CSV_HEADER}\n0,1e-3,0,0,0\n10,3e-3,0,0,0\n")).unwrap();
        let rec = Source::parse("m.csv").unwrap().load(Some(&dir), 0.0, 0.0);
        let missing = Source::parse("m.csv").unwrap().load(None, 0.0, 0.0);
        std::fs::remove_dir_all(&dir).unwrap();
        assert!((rec.unwrap().at(5.0).alignment - 2e-3).abs() < 1e-18);
        assert!(missing.unwrap_err().starts_with("m.csv:"));
        let syn = Source::parse("FRA5:seed=2").unwrap().load(None, 9000.0, 0.0).unwrap();
        assert!(syn.period().unwrap() >= 9000.0);
        assert_eq!(Source::None.load(None, 1.0, 0.0).unwrap(), Irregularities::none());
    }

    #[test]
    fn run_in_fades_the_record_in_smoothly() {
        // FRA4 from station 30 m with the default run-in of 50 m, against the record
        // itself (runin=0): zero up to 30 m, w·q over the run-in, q beyond.
        let full = Source::parse("FRA4:seed=1:runin=0").unwrap().load(None, 500.0, 30.0).unwrap();
        let faded = Source::parse("FRA4:seed=1").unwrap().load(None, 500.0, 30.0).unwrap();
        let (start, l) = (30.0, DEFAULT_RUN_IN);
        for s in [-20.0, 0.0, 29.999, 30.0] {
            assert_eq!(faded.sample_smooth(s).0, Irregularity::default(), "ideal track at {s}");
            assert_eq!(faded.at(s), Irregularity::default(), "ideal track at {s} (linear)");
        }
        for s in [start + l, start + l + 0.37, 250.0] {
            assert_eq!(faded.sample_smooth(s), full.sample_smooth(s), "the record itself at {s}");
            assert_eq!(faded.sample(s), full.sample(s));
        }
        // Midway the smoothstep is ½, its slope 15/(8L), its curvature 0.
        let mid = start + 0.5 * l;
        let (q, dq, ddq) = full.sample_smooth(mid);
        let (v, r, k) = faded.sample_smooth(mid);
        assert!((v.alignment - 0.5 * q.alignment).abs() < 1e-18);
        assert!((r.alignment - (15.0 / (8.0 * l) * q.alignment + 0.5 * dq.alignment)).abs() < 1e-15);
        assert!((k.alignment - (2.0 * 15.0 / (8.0 * l) * dq.alignment + 0.5 * ddq.alignment)).abs() < 1e-13);
        // The rates are the derivatives of the values (central differences), also
        // across the window's ends, where value, slope and curvature stay continuous.
        for s in [start + 1e-3, start + 7.3, start + 0.5 * l, start + l - 1e-3, start + l + 0.05] {
            let d = 1e-4;
            let (a, b) = (faded.sample_smooth(s - d), faded.sample_smooth(s + d));
            let (_, r, k) = faded.sample_smooth(s);
            for (num, exact, scale) in [
                ((b.0.alignment - a.0.alignment) / (2.0 * d), r.alignment, r.alignment.abs() + 1e-6),
                ((b.1.vertical - a.1.vertical) / (2.0 * d), k.vertical, k.vertical.abs() + 1e-4),
            ] {
                assert!((num - exact).abs() < 1e-3 * scale, "at {s}: {num} against {exact}");
            }
        }
        // The linear sample carries the window too.
        let (v, _) = faded.sample(mid);
        assert!((v.gauge - 0.5 * full.sample(mid).0.gauge).abs() < 1e-18);
        // Bad run-ins are refused with the reason.
        for bad in ["FRA4:runin=-1", "FRA4:runin=x", "FRA4:runin=1e9"] {
            assert!(Synthetic::parse(bad).unwrap_err().contains("runin"), "{bad}");
        }
    }
}
