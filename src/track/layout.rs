//! The industry description of a track: at the stations where its geometry changes,
//! the horizontal curvature, the superelevation and the grade. Between two rows each
//! quantity varies linearly, so tangents, constant curves and spirals (clothoids with
//! linear superelevation ramps) all follow from the same rows.

use serde::{Deserialize, Serialize};
use std::path::Path;

/// One row of the layout (also the element of the JSON format).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LayoutRow {
    /// Station (arc length along the centreline) [m].
    pub s: f64,
    /// Horizontal curvature [1/m], positive for a curve to the left.
    pub curvature: f64,
    /// Superelevation [m]: height of the right rail over the left rail, so a left-hand
    /// curve (positive curvature) has positive superelevation.
    pub superelevation: f64,
    /// Grade [-]: rise over run.
    pub grade: f64,
}

/// A validated layout: stations strictly increasing, values finite.
#[derive(Clone, Debug, PartialEq)]
pub struct Layout {
    rows: Vec<LayoutRow>,
}

/// The header the CSV format requires (first non-comment line).
pub const CSV_HEADER: &str = "s,curvature,superelevation,grade";

/// Largest layout file read [bytes]: a layout lists the stations where curvature,
/// superelevation or grade change, a few per kilometre.
pub const MAX_FILE_BYTES: u64 = 16 << 20;

/// Steepest grade accepted (rise over run): the steepest rack railway (Pilatus)
/// climbs 0.48, adhesion lines stay below 0.1; a larger grade is a unit mistake.
pub const MAX_GRADE: f64 = 0.5;

impl Layout {
    /// The stations of the rows in (a, b] (where the rates of curvature,
    /// superelevation and grade may jump), by bisection.
    pub fn stations_in(&self, a: f64, b: f64) -> impl Iterator<Item = f64> + '_ {
        let from = self.rows.partition_point(|r| r.s <= a);
        let to = self.rows.partition_point(|r| r.s <= b);
        self.rows[from..to.max(from)].iter().map(|r| r.s)
    }

    /// A layout from rows; errors name the offending row (1-based).
    pub fn new(rows: Vec<LayoutRow>) -> Result<Self, String> {
        if rows.is_empty() {
            return Err("the track layout has no rows".into());
        }
        for (i, r) in rows.iter().enumerate() {
            if ![r.s, r.curvature, r.superelevation, r.grade].iter().all(|v| v.is_finite()) {
                return Err(format!("row {}: a value is not a finite number", i + 1));
            }
            if r.grade.abs() > MAX_GRADE {
                return Err(format!(
                    "row {}: grade {} is steeper than {MAX_GRADE} (rise over run), steeper than any railway: is it in per mille?",
                    i + 1,
                    r.grade
                ));
            }
            if i > 0 && !(r.s > rows[i - 1].s) {
                return Err(format!("row {}: station s = {} does not increase (previous {})", i + 1, r.s, rows[i - 1].s));
            }
        }
        Ok(Layout { rows })
    }

    /// Tangent track of the given length (a single row means a straight line).
    pub fn tangent() -> Self {
        Layout { rows: vec![LayoutRow { s: 0.0, curvature: 0.0, superelevation: 0.0, grade: 0.0 }] }
    }

    /// Parses the CSV format: `#` starts a comment line, the first other line is
    /// exactly `s,curvature,superelevation,grade`, then one row per line. `origin`
    /// names the source in error messages.
    pub fn parse_csv(text: &str, origin: &str) -> Result<Self, String> {
        let table = super::csv::parse_table(text, origin, CSV_HEADER)?;
        // The table parser has checked values and stations with their line numbers;
        // what remains for `Layout::new` is an empty table.
        let rows = table.into_iter().map(|(_, v)| LayoutRow { s: v[0], curvature: v[1], superelevation: v[2], grade: v[3] }).collect();
        Layout::new(rows).map_err(|e| format!("{origin}: {e}"))
    }

    /// Reads a CSV layout file.
    pub fn read_csv(path: &Path) -> Result<Self, String> {
        let text = crate::input_file::read_text(path, "a track layout file", MAX_FILE_BYTES)?;
        Self::parse_csv(&text, &path.display().to_string())
    }

    /// Parses the same content as JSON: `{"rows": [{"s": 0, "curvature": 0,
    /// "superelevation": 0, "grade": 0}, …]}` or the bare array of rows.
    pub fn parse_json(text: &str, origin: &str) -> Result<Self, String> {
        #[derive(Deserialize)]
        #[serde(deny_unknown_fields)]
        struct Doc {
            rows: Vec<LayoutRow>,
        }
        let at = |e: serde_json::Error| format!("{origin}:{}:{}: {e}", e.line(), e.column());
        // Two shapes, told apart by their first character so that errors keep their line.
        let rows = if text.trim_start().starts_with('[') {
            serde_json::from_str::<Vec<LayoutRow>>(text).map_err(at)?
        } else {
            serde_json::from_str::<Doc>(text).map_err(at)?.rows
        };
        Layout::new(rows).map_err(|e| format!("{origin}: {e}"))
    }

    /// Reads a layout file: JSON when its name ends in `.json`, CSV otherwise.
    pub fn read(path: &Path) -> Result<Self, String> {
        if path.extension().is_some_and(|e| e.eq_ignore_ascii_case("json")) {
            let text = crate::input_file::read_text(path, "a track layout file", MAX_FILE_BYTES)?;
            Self::parse_json(&text, &path.display().to_string())
        } else {
            Self::read_csv(path)
        }
    }

    /// The layout as JSON (the format [`Layout::parse_json`] reads).
    pub fn to_json(&self) -> String {
        serde_json::json!({ "rows": self.rows }).to_string()
    }

    pub fn rows(&self) -> &[LayoutRow] {
        &self.rows
    }

    /// The last station (the layout continues with its last row beyond it).
    pub fn end(&self) -> f64 {
        self.rows[self.rows.len() - 1].s
    }

    /// Index of the segment [s_i, s_i+1) holding s (0 before the first station):
    /// O(1) when s lies in the segment `hint` or the next one (sequential queries),
    /// O(log n) otherwise.
    pub fn segment(&self, s: f64, hint: usize) -> usize {
        let n = self.rows.len();
        let inside = |i: usize| (i == 0 || s >= self.rows[i].s) && (i + 1 == n || s < self.rows[i + 1].s);
        let i = hint.min(n - 1);
        if inside(i) {
            i
        } else if i + 1 < n && inside(i + 1) {
            i + 1
        } else {
            self.rows.partition_point(|r| r.s <= s).max(1) - 1
        }
    }

    /// Curvature, superelevation and grade at s in segment `i` (linear between rows,
    /// constant before the first and after the last) and their rates d/ds.
    pub fn values(&self, s: f64, i: usize) -> ([f64; 3], [f64; 3]) {
        let a = &self.rows[i];
        let Some(b) = self.rows.get(i + 1).filter(|_| s >= a.s) else {
            return ([a.curvature, a.superelevation, a.grade], [0.0; 3]);
        };
        let l = b.s - a.s;
        let rate = [(b.curvature - a.curvature) / l, (b.superelevation - a.superelevation) / l, (b.grade - a.grade) / l];
        let d = s - a.s;
        ([a.curvature + rate[0] * d, a.superelevation + rate[1] * d, a.grade + rate[2] * d], rate)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_comments_header_and_rows() {
        let l = Layout::parse_csv("# a curve\ns,curvature,superelevation,grade\n0,0,0,0\n# spiral\n100,0.001,0.15,0.002\n", "t.csv").unwrap();
        assert_eq!(l.rows().len(), 2);
        assert_eq!(l.rows()[1], LayoutRow { s: 100.0, curvature: 0.001, superelevation: 0.15, grade: 0.002 });
        let (v, rate) = l.values(50.0, l.segment(50.0, 0));
        assert!((v[0] - 0.0005).abs() < 1e-15 && (rate[1] - 0.0015).abs() < 1e-15);
    }

    #[test]
    fn a_grade_steeper_than_any_railway_is_refused() {
        let row = |grade| LayoutRow { s: 0.0, curvature: 0.0, superelevation: 0.0, grade };
        assert!(Layout::new(vec![row(0.48)]).is_ok(), "the Pilatus railway");
        assert!(Layout::new(vec![row(1e308)]).unwrap_err().contains("steeper"));
        assert!(Layout::new(vec![row(-0.6)]).unwrap_err().contains("steeper"));
    }

    #[test]
    fn errors_name_file_and_line() {
        let e = Layout::parse_csv("s,curv,superelevation,grade\n", "x.csv").unwrap_err();
        assert!(e.contains("x.csv:1") && e.contains("header"), "{e}");
        let e = Layout::parse_csv("s,curvature,superelevation,grade\n0,0,0,0\n\n#c\n0,0,0,0\n", "x.csv").unwrap_err();
        assert!(e.starts_with("x.csv:5:") && e.contains("does not increase"), "{e}");
        let e = Layout::parse_csv("s,curvature,superelevation,grade\n0,0,NaN,0\n", "x.csv").unwrap_err();
        assert!(e.starts_with("x.csv:2:") && e.contains("finite"), "{e}");
        let e = Layout::parse_csv("s,curvature,superelevation,grade\n0,0,abc,0\n", "x.csv").unwrap_err();
        assert!(e.contains("'abc' is not a number"), "{e}");
        let e = Layout::parse_csv("s,curvature,superelevation,grade\n0,0,0\n", "x.csv").unwrap_err();
        assert!(e.contains("x.csv:2") && e.contains("4 comma-separated"), "{e}");
        assert!(Layout::parse_csv("# nothing\n", "x.csv").unwrap_err().contains("no header"));
        assert!(Layout::read_csv(Path::new("/nonexistent/track.csv")).unwrap_err().contains("/nonexistent/track.csv"));
    }

    #[test]
    fn json_round_trip_and_errors() {
        let csv = Layout::parse_csv("s,curvature,superelevation,grade\n0,0,0,0\n100,0.001,0.15,0.002\n", "t.csv").unwrap();
        let json = csv.to_json();
        assert_eq!(Layout::parse_json(&json, "t.json").unwrap(), csv);
        let bare = r#"[{"s": 0, "curvature": 0, "superelevation": 0, "grade": 0}]"#;
        assert_eq!(Layout::parse_json(bare, "b.json").unwrap(), Layout::tangent());
        let e = Layout::parse_json("{\"rows\": [\n{\"s\": 0, \"curvature\": 0, \"grade\": 0}]}", "m.json").unwrap_err();
        assert!(e.starts_with("m.json:"), "{e}");
        let e = Layout::parse_json(
            r#"[{"s": 5, "curvature": 0, "superelevation": 0, "grade": 0}, {"s": 5, "curvature": 0, "superelevation": 0, "grade": 0}]"#,
            "n.json",
        )
        .unwrap_err();
        assert!(e.contains("n.json") && e.contains("row 2") && e.contains("does not increase"), "{e}");
        let e = Layout::parse_json("[{\"s\": 0, \"curvature\": 0, \"superelevation\": 0, \"grade\": 0, \"cant\": 1}]", "u.json").unwrap_err();
        assert!(e.contains("cant"), "{e}");
    }

    #[test]
    fn segment_search_is_sequential_and_clamped() {
        let rows = (0..10).map(|i| LayoutRow { s: 10.0 * i as f64, curvature: 0.0, superelevation: 0.0, grade: 0.0 }).collect();
        let l = Layout::new(rows).unwrap();
        assert_eq!(l.segment(-5.0, 3), 0);
        assert_eq!(l.segment(35.0, 0), 3);
        assert_eq!(l.segment(35.0, 9), 3);
        assert_eq!(l.segment(1e6, 2), 9);
        assert_eq!(l.segment(90.0, 0), 9);
    }
}
