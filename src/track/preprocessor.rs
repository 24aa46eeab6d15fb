//! The track preprocessor (Shabana Sections 3.6–4.2): the layout's curvature,
//! superelevation and grade become Euler angles as field variables of the arc length,
//!   yaw ψ(s) = ∫ κ ds,  pitch θ(s) = −atan g(s),  roll φ(s) = −asin(h(s)/G),
//! with the track frame A(s) = R_z(ψ) R_y(θ) R_x(φ) (x along the track, y to the left
//! in the plane of the rails, z normal to it; a positive superelevation lifts the right
//! rail, a positive grade raises the track). The centreline r(s) = ∫ A(s)·x̂ ds is
//! integrated once, by 5-point Gauss–Legendre on every interval between knots (at
//! most `ds` apart and at every layout station, where the curvature's slope may
//! jump), and queried by cubic Hermite interpolation with the exact tangents; the
//! rails are r(s) ± (gauge/2)·A(s)·ŷ.

use super::irregularity::RailDeviations;
use super::layout::Layout;
use crate::geometry::{CurveDerivatives, SpaceCurve};
use nalgebra::{Matrix3, Vector3};

/// Largest number of knots a track may need (about 220 MB).
const MAX_KNOTS: usize = 4_000_000;

/// Gauss–Legendre nodes and weights on [0, 1], 5 points (exact to degree 9).
const GL5: [(f64, f64); 5] = [
    (0.046_910_077_030_668_004, 0.118_463_442_528_094_54),
    (0.230_765_344_947_158_45, 0.239_314_335_249_683_23),
    (0.5, 0.284_444_444_444_444_45),
    (0.769_234_655_052_841_6, 0.239_314_335_249_683_23),
    (0.953_089_922_969_332, 0.118_463_442_528_094_54),
];

/// The geometry of the track at one station.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrackPoint {
    pub s: f64,
    /// Centreline position in the global frame [m].
    pub position: Vector3<f64>,
    /// Track frame: its columns are the track's x, y, z axes in the global frame.
    pub frame: Matrix3<f64>,
    pub yaw: f64,
    pub pitch: f64,
    pub roll: f64,
    pub curvature: f64,
    pub superelevation: f64,
    pub grade: f64,
}

#[derive(Clone, Copy, Debug)]
struct Knot {
    s: f64,
    r: Vector3<f64>,
    t: Vector3<f64>,
}

/// A preprocessed track: Euler angles, centreline and rails as functions of s.
#[derive(Clone, Debug)]
pub struct Preprocessor {
    layout: Layout,
    /// Distance between the rail-head centres G, for the roll angle [m].
    rail_distance: f64,
    /// Yaw at the start of each layout segment.
    yaw0: Vec<f64>,
    knots: Vec<Knot>,
}

/// Where the last query of a caller landed: with it, sequential queries cost O(1).
/// The caller holds it, so that one preprocessed track can be shared (it is `Sync`).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TrackCursor {
    knot: usize,
    segment: usize,
}

impl Preprocessor {
    /// Preprocesses `layout` from s = 0 (or its first station) to `length` (at least
    /// the last station) with knots at most `ds` apart.
    pub fn new(layout: Layout, rail_distance: f64, length: f64, ds: f64) -> Result<Self, String> {
        if !(rail_distance > 0.0) || !(ds > 0.0) || !length.is_finite() {
            return Err(format!("invalid preprocessing: rail distance {rail_distance} m, ds {ds} m, length {length} m"));
        }
        let rows = layout.rows();
        if let Some(r) = rows.iter().find(|r| r.superelevation.abs() >= rail_distance) {
            return Err(format!("superelevation {} m at s = {} m is not below the rail distance {rail_distance} m", r.superelevation, r.s));
        }
        let start = rows[0].s.min(0.0);
        let end = length.max(layout.end());
        let knots = ((end - start) / ds).ceil() + rows.len() as f64;
        if !(knots <= MAX_KNOTS as f64) {
            return Err(format!(
                "the track from s = {start} m to {end} m at {ds} m needs {knots:.0} knots, more than {MAX_KNOTS} (are the stations in metres?)"
            ));
        }
        let mut yaw0 = Vec::with_capacity(rows.len());
        let mut yaw = 0.0;
        for (i, r) in rows.iter().enumerate() {
            yaw0.push(yaw);
            if let Some(next) = rows.get(i + 1) {
                yaw += 0.5 * (r.curvature + next.curvature) * (next.s - r.s);
            }
        }
        let mut p = Preprocessor { layout, rail_distance, yaw0, knots: Vec::new() };
        // The global frame: x along the track direction at s = 0, so the yaw is zero there.
        let seg0 = p.layout.segment(0.0, 0);
        let ([yaw_at_0, _, _], _) = p.angles(0.0, seg0);
        p.yaw0.iter_mut().for_each(|y| *y -= yaw_at_0);
        // Knot stations: every layout station and at most ds apart in between.
        let mut stations = vec![start];
        let mut breaks: Vec<f64> = p.layout.rows().iter().map(|r| r.s).filter(|&s| s > start && s < end).collect();
        breaks.push(end);
        for b in breaks {
            let a = *stations.last().unwrap();
            let n = ((b - a) / ds).ceil().max(1.0) as usize;
            stations.extend((1..=n).map(|k| a + (b - a) * k as f64 / n as f64));
        }
        p.knots.reserve(stations.len());
        let mut r = Vector3::zeros();
        let mut seg = 0;
        for (k, &s) in stations.iter().enumerate() {
            if k > 0 {
                let a = stations[k - 1];
                let h = s - a;
                for (x, w) in GL5 {
                    let si = a + x * h;
                    seg = p.layout.segment(si, seg);
                    r += p.tangent(si, seg) * (w * h);
                }
            }
            seg = p.layout.segment(s, seg);
            p.knots.push(Knot { s, r, t: p.tangent(s, seg) });
        }
        // ... and the origin at s = 0.
        let origin = p.at(0.0).position;
        p.knots.iter_mut().for_each(|k| k.r -= origin);
        Ok(p)
    }

    pub fn layout(&self) -> &Layout {
        &self.layout
    }

    /// Distance between the rail-head centres G used for the roll angle [m].
    pub fn rail_distance(&self) -> f64 {
        self.rail_distance
    }

    /// The stations covered: the preprocessed range.
    pub fn range(&self) -> (f64, f64) {
        (self.knots[0].s, self.knots[self.knots.len() - 1].s)
    }

    fn angles(&self, s: f64, seg: usize) -> ([f64; 3], [f64; 3]) {
        let (v, rate) = self.layout.values(s, seg);
        let row = &self.layout.rows()[seg];
        let d = s - row.s;
        // ψ = ψ_i + κ_i d + ½ κ' d² (κ linear in the segment; constant, κ' = 0, before
        // the first and after the last station).
        let yaw = self.yaw0[seg] + row.curvature * d + 0.5 * rate[0] * d * d;
        let pitch = -v[2].atan();
        let roll = -(v[1] / self.rail_distance).asin();
        ([yaw, pitch, roll], v)
    }

    /// Unit tangent A·x̂ = (cos ψ cos θ, sin ψ cos θ, −sin θ).
    fn tangent(&self, s: f64, seg: usize) -> Vector3<f64> {
        let ([yaw, pitch, _], _) = self.angles(s, seg);
        let (sy, cy) = yaw.sin_cos();
        let (sp, cp) = pitch.sin_cos();
        Vector3::new(cy * cp, sy * cp, -sp)
    }

    fn locate(&self, cursor: &mut TrackCursor, s: f64) -> (usize, usize) {
        let TrackCursor { knot: k, segment: seg } = *cursor;
        let n = self.knots.len();
        // A cursor from another (longer) track is only a wrong hint.
        let k = k.min(n - 2);
        let inside = |k: usize| (k == 0 || s >= self.knots[k].s) && (k + 2 == n || s < self.knots[k + 1].s);
        // The cached interval or its successor (sequential queries), else bisection.
        let k = if inside(k) {
            k
        } else if k + 2 < n && inside(k + 1) {
            k + 1
        } else {
            self.knots.partition_point(|kn| kn.s <= s).clamp(1, n - 1) - 1
        };
        let seg = self.layout.segment(s, seg);
        *cursor = TrackCursor { knot: k, segment: seg };
        (k, seg)
    }

    /// Curvature, superelevation and grade at s and their rates d/ds (cheaper than
    /// [`Self::at_with`] when the positions are not needed).
    pub fn values_with(&self, cursor: &mut TrackCursor, s: f64) -> ([f64; 3], [f64; 3]) {
        cursor.segment = self.layout.segment(s, cursor.segment);
        self.layout.values(s, cursor.segment)
    }

    /// The track at station s, searched from scratch (O(log n)); see [`Self::at_with`].
    pub fn at(&self, s: f64) -> TrackPoint {
        self.at_with(&mut TrackCursor::default(), s)
    }

    /// The track at station s, starting the search where `cursor` last landed: O(1)
    /// for sequential queries. Outside the preprocessed range the end knots' tangent
    /// lines are followed.
    pub fn at_with(&self, cursor: &mut TrackCursor, s: f64) -> TrackPoint {
        let (k, seg) = self.locate(cursor, s);
        let (a, b) = (&self.knots[k], &self.knots[k + 1]);
        let h = b.s - a.s;
        let u = (s - a.s) / h;
        // Cubic Hermite basis with the exact tangents at both knots.
        let position = if (0.0..=1.0).contains(&u) {
            let (u2, u3) = (u * u, u * u * u);
            a.r * (2.0 * u3 - 3.0 * u2 + 1.0) + a.t * (h * (u3 - 2.0 * u2 + u)) + b.r * (-2.0 * u3 + 3.0 * u2) + b.t * (h * (u3 - u2))
        } else if u < 0.0 {
            a.r + a.t * (s - a.s)
        } else {
            b.r + b.t * (s - b.s)
        };
        let ([yaw, pitch, roll], v) = self.angles(s, seg);
        // nalgebra's roll-pitch-yaw convention is R_z(ψ) R_y(θ) R_x(φ).
        let frame = nalgebra::Rotation3::from_euler_angles(roll, pitch, yaw).into_inner();
        TrackPoint { s, position, frame, yaw, pitch, roll, curvature: v[0], superelevation: v[1], grade: v[2] }
    }

    /// r′, r″, r‴ of the centreline from the Euler angles (exact: ψ′ = κ, ψ″ = κ′,
    /// θ = −atan g, θ′ = −g′/(1+g²), θ″ = 2g g′²/(1+g²)² with g″ = 0 in a segment).
    fn centreline_derivatives(&self, s: f64, cursor: &mut TrackCursor) -> CurveDerivatives {
        let p = self.at_with(cursor, s);
        let ([k, _, g], [dk, _, dg]) = self.values_with(cursor, s);
        let q = 1.0 + g * g;
        let (d1p, d2p) = (k, dk);
        let (d1t, d2t) = (-dg / q, 2.0 * g * dg * dg / (q * q));
        let (sy, cy) = p.yaw.sin_cos();
        let (sp, cp) = p.pitch.sin_cos();
        // t(ψ, θ) = (cψ cθ, sψ cθ, −sθ) and its partial derivatives.
        let t_p = Vector3::new(-sy * cp, cy * cp, 0.0);
        let t_t = Vector3::new(-cy * sp, -sy * sp, -cp);
        let t_pp = Vector3::new(-cy * cp, -sy * cp, 0.0);
        let t_pt = Vector3::new(sy * sp, -cy * sp, 0.0);
        let t_tt = Vector3::new(-cy * cp, -sy * cp, sp);
        let r_s = p.frame.column(0).into_owned();
        let r_ss = t_p * d1p + t_t * d1t;
        let r_sss = t_pp * (d1p * d1p) + t_pt * (2.0 * d1p * d1t) + t_tt * (d1t * d1t) + t_p * d2p + t_t * d2t;
        CurveDerivatives { r: p.position, r_s, r_ss, r_sss }
    }

    /// Left and right rail points at station s for the given gauge (lateral distance
    /// between the two rail curves) [m].
    pub fn rails(&self, p: &TrackPoint, gauge: f64) -> (Vector3<f64>, Vector3<f64>) {
        self.irregular_rails(p, gauge, &RailDeviations::default())
    }

    /// The rails displaced by irregularities: each rail's lateral and vertical
    /// deviation along the track frame's y and z axes.
    pub fn irregular_rails(&self, p: &TrackPoint, gauge: f64, d: &RailDeviations) -> (Vector3<f64>, Vector3<f64>) {
        let (y, z) = (p.frame.column(1), p.frame.column(2));
        (p.position + y * (0.5 * gauge + d.left_lateral) + z * d.left_vertical, p.position + y * (-0.5 * gauge + d.right_lateral) + z * d.right_vertical)
    }
}

/// The centreline as a space curve of its arc length (Frenet frame, curvature and
/// torsion of the track in space).
impl SpaceCurve for Preprocessor {
    fn derivatives(&self, s: f64) -> CurveDerivatives {
        self.centreline_derivatives(s, &mut TrackCursor::default())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::fresnel::fresnel;
    use crate::track::layout::LayoutRow;

    fn row(s: f64, curvature: f64, superelevation: f64, grade: f64) -> LayoutRow {
        LayoutRow { s, curvature, superelevation, grade }
    }

    fn track(rows: Vec<LayoutRow>, length: f64) -> Preprocessor {
        Preprocessor::new(Layout::new(rows).unwrap(), 1.5, length, 1.0).unwrap()
    }

    #[test]
    fn tangent_track_is_a_straight_line() {
        let t = track(vec![row(0.0, 0.0, 0.0, 0.0)], 1000.0);
        for s in [0.0, 0.3, 517.25, 1000.0] {
            let p = t.at(s);
            // Summation over 1000 intervals: rounding of order 1e-12 relative.
            assert!((p.position - Vector3::new(s, 0.0, 0.0)).norm() < 1e-12 * s.max(1.0));
            assert!((p.frame - Matrix3::identity()).norm() < 1e-15);
        }
    }

    #[test]
    fn constant_curve_is_a_circle() {
        let radius = 300.0;
        let t = track(vec![row(0.0, 1.0 / radius, 0.0, 0.0)], 2000.0);
        for s in [0.0, 0.37, 100.0, 942.0, 1999.5] {
            let p = t.at(s);
            let exact = Vector3::new(radius * (s / radius).sin(), radius * (1.0 - (s / radius).cos()), 0.0);
            assert!((p.position - exact).norm() < 1e-7, "s = {s}: {}", (p.position - exact).norm());
            assert!((p.yaw - s / radius).abs() < 1e-12);
            // The track's x axis is the tangent, its y axis points to the centre.
            assert!((p.frame.column(0) - Vector3::new(p.yaw.cos(), p.yaw.sin(), 0.0)).norm() < 1e-12);
        }
    }

    #[test]
    fn spiral_is_a_clothoid() {
        // Curvature from 0 to 1/R over L: x + iy = A√π (C + iS)(s/(A√π)), A² = R L.
        let (radius, length) = (400.0, 120.0);
        let t = track(vec![row(0.0, 0.0, 0.0, 0.0), row(length, 1.0 / radius, 0.0, 0.0)], length);
        let a = (radius * length).sqrt();
        let k = a * std::f64::consts::PI.sqrt();
        for s in [10.0, 10.37, 60.5, 99.99, 119.0, 119.73, 120.0] {
            let (c, sn) = fresnel(s / k);
            let p = t.at(s);
            assert!((p.position - Vector3::new(k * c, k * sn, 0.0)).norm() < 1e-8, "s = {s}");
            assert!((p.yaw - s * s / (2.0 * a * a)).abs() < 1e-13);
        }
    }

    #[test]
    fn grade_raises_and_superelevation_tilts() {
        let (g, h) = (0.02, 0.15);
        let t = track(vec![row(0.0, 0.0, h, g)], 500.0);
        let p = t.at(400.0);
        assert!((p.position.z - 400.0 * g / (1.0 + g * g).sqrt()).abs() < 1e-9);
        assert!((p.pitch + g.atan()).abs() < 1e-15);
        // Rails at the rail-head distance: the right rail is h above the left (h cos θ
        // in global height on the grade).
        let (left, right) = t.rails(&p, 1.5);
        let dz = right.z - left.z;
        assert!((dz - h * (1.0 / (1.0 + g * g).sqrt())).abs() < 1e-3 * h, "{dz}");
        assert!(((left - right).norm() - 1.5).abs() < 1e-12);
        // The frame is orthonormal and right-handed.
        assert!((p.frame.transpose() * p.frame - Matrix3::identity()).norm() < 1e-14);
        assert!((p.frame.determinant() - 1.0).abs() < 1e-14);
    }

    #[test]
    fn quantities_interpolate_linearly_and_the_curve_is_smooth() {
        let rows = vec![row(0.0, 0.0, 0.0, 0.0), row(100.0, 1.0 / 1200.0, 0.15, 0.0), row(300.0, 1.0 / 1200.0, 0.15, 0.0), row(400.0, 0.0, 0.0, 0.0)];
        let t = track(rows, 600.0);
        let p = t.at(50.0);
        assert!((p.curvature - 0.5 / 1200.0).abs() < 1e-15 && (p.superelevation - 0.075).abs() < 1e-15);
        // Position and tangent continuous; |dr/ds| = 1 everywhere.
        let mut prev = t.at(0.0).position;
        let mut cursor = TrackCursor::default();
        for i in 1..=6000 {
            let s = i as f64 * 0.1;
            let r = t.at_with(&mut cursor, s).position;
            assert!(((r - prev).norm() - 0.1).abs() < 1e-9, "s = {s}");
            prev = r;
        }
        // Sequential queries through a cursor give the same as fresh searches.
        let mut cursor = TrackCursor::default();
        for i in 0..=600 {
            let s = i as f64;
            assert_eq!(t.at_with(&mut cursor, s), t.at(s));
        }
        assert_eq!(t.at_with(&mut cursor, 12.5), t.at(12.5));
    }

    #[test]
    fn a_closed_loop_returns_to_its_start() {
        // Four quarters of 100 m spiral, 500 m curve, 100 m spiral with 200 m tangents
        // between: the curvature integrates to 2π and the track closes.
        let (k, ls) = (1.0 / 500.0, 100.0);
        let lc = std::f64::consts::FRAC_PI_2 / k - ls;
        let mut rows = Vec::new();
        let mut s = 0.0;
        for _ in 0..4 {
            for (len, kk) in [(200.0, 0.0), (ls, 0.0), (lc, k), (ls, k)] {
                rows.push(row(s, kk, 0.0, 0.0));
                s += len;
            }
        }
        rows.push(row(s, 0.0, 0.0, 0.0));
        let t = track(rows, s);
        let end = t.at(s);
        assert!((end.yaw - 2.0 * std::f64::consts::PI).abs() < 1e-12);
        let km = s / 1000.0;
        // The issue asks for 1 mm per km; the quadrature closes to rounding.
        assert!(end.position.norm() < 1e-3 * km && end.position.norm() < 1e-9, "closure error {} m over {km:.2} km", end.position.norm());
    }

    #[test]
    fn curve_on_a_grade_is_a_helix() {
        // ψ = κs, θ = −atan g: a helix of radius cos θ/κ, curvature κ cos θ and torsion
        // κ sin|θ| (right-handed for a left curve going up).
        let (k, g) = (1.0 / 250.0, 0.04);
        let t = track(vec![row(0.0, k, 0.0, g)], 3000.0);
        let c = 1.0 / (1.0 + g * g).sqrt();
        for s in [10.0, 777.7, 2500.0] {
            let f = t.frenet(s);
            assert!((f.curvature - k * c).abs() < 1e-12, "κ = {}", f.curvature);
            assert!((f.torsion - k * g * c).abs() < 1e-12, "τ = {}", f.torsion);
            let p = t.at(s).position;
            let a = c / k;
            let helix = Vector3::new(a * (k * s).sin(), a * (1.0 - (k * s).cos()), g * c * s);
            assert!((p - helix).norm() < 1e-7, "{}", (p - helix).norm());
        }
    }

    #[test]
    fn rails_lie_at_half_the_gauge_in_the_tilted_plane() {
        let (h, gauge) = (0.12, 1.435);
        let t = track(vec![row(0.0, 1.0 / 800.0, h, 0.0)], 500.0);
        let p = t.at(321.0);
        let (l, r) = t.rails(&p, gauge);
        let local = |q: Vector3<f64>| p.frame.transpose() * (q - p.position);
        assert!((local(l) - Vector3::new(0.0, gauge / 2.0, 0.0)).norm() < 1e-12);
        assert!((local(r) - Vector3::new(0.0, -gauge / 2.0, 0.0)).norm() < 1e-12);
        // Tilted by the superelevation angle asin(h/G), the right rail up.
        let tilt = ((r.z - l.z) / gauge).asin();
        assert!((tilt - (h / 1.5).asin()).abs() < 1e-12);
        // Irregularities move each rail in the track frame: 4 mm wider gauge, 2 mm
        // cross level.
        let irr = crate::track::irregularity::Irregularity { alignment: 0.001, vertical: 0.0, cross_level: 0.002, gauge: 0.004 };
        let (li, ri) = t.irregular_rails(&p, gauge, &irr.rails());
        assert!((local(li) - Vector3::new(0.0, gauge / 2.0 + 0.003, -0.001)).norm() < 1e-12);
        assert!((local(ri) - Vector3::new(0.0, -gauge / 2.0 - 0.001, 0.001)).norm() < 1e-12);
    }

    #[test]
    fn the_origin_and_direction_are_those_at_s_zero() {
        // A layout that starts before and one that starts after s = 0, on a curve.
        for first in [-100.0, 100.0] {
            let t = track(vec![row(first, 0.01, 0.0, 0.0), row(first + 500.0, 0.01, 0.0, 0.0)], 600.0);
            let p = t.at(0.0);
            assert!(p.position.norm() < 1e-12 && p.yaw.abs() < 1e-15, "first station {first}");
        }
        let huge = Layout::new(vec![row(0.0, 0.0, 0.0, 0.0), row(1e9, 0.0, 0.0, 0.0)]).unwrap();
        assert!(Preprocessor::new(huge, 1.5, 1e9, 0.5).unwrap_err().contains("knots"));
    }

    #[test]
    fn rejects_bad_settings() {
        let l = Layout::new(vec![row(0.0, 0.0, 1.6, 0.0)]).unwrap();
        assert!(Preprocessor::new(l.clone(), 1.5, 100.0, 1.0).unwrap_err().contains("superelevation"));
        assert!(Preprocessor::new(l, 1.5, 100.0, 0.0).is_err());
    }
}
