//! Online wheel/rail contact search for a wheelset at lateral displacement y,
//! vertical displacement z, roll φ and yaw ψ relative to the track (Shabana Chapter
//! 4, the semi-analytical search on the wheel's profile coordinate).
//!
//! The rail is straight along the track within the contact (its curvature along x
//! is that of the track, negligible against the wheel's), so its surface normal has
//! no x component. A wheel point can only touch it where the wheel's normal has none
//! either: on the parallel circle of the profile coordinate y_w, at the angle v from
//! the lowest point that solves, with the wheelset's rotation A = R_z(ψ)R_x(φ) and the
//! wheel normal ∝ (sin v, s·z_w′, −cos v) in the wheelset frame,
//!   cos ψ sin v − sin ψ sin φ cos v = s sin ψ cos φ z_w′(y_w)
//! (closed form; v ≈ s ψ z_w′, which moves the contact point ahead of or behind the
//! axle by ≈ −ρ v, the 3D effect of yaw). Along this locus the vertical gap
//! g(y_w) = z_wheel − z_r(u) is stationary exactly where the two normals coincide, so
//! the contact points are the local minima of g: the wheel profile is scanned on a
//! grid and every minimum refined by Brent's method.
//!
//! - ECF (elastic): every minimum with g < 0 is a contact; its normal penetration is
//!   δ = −g cos δ_c (δ_c the contact angle), and the normal force follows from δ.
//! - CCF (constraint): z and φ are solved so that the lowest point of each wheel just
//!   touches (g = 0), Newton with the envelope derivatives ∂g/∂z = 1 and ∂g/∂φ.

use super::pair::{Side, WheelRailPair};
use crate::geometry::Cursor;
use crate::math::brent;
use nalgebra::{Matrix3, Vector3};

/// Position and orientation of the wheelset relative to the track frame.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Pose {
    /// Lateral displacement of the wheelset centre, positive to the left [m].
    pub y: f64,
    /// Vertical displacement from the reference height (the mean nominal radius) [m].
    pub z: f64,
    /// Roll about the track's x axis, positive lifting the left wheel [rad].
    pub roll: f64,
    /// Yaw about the track's z axis [rad].
    pub yaw: f64,
}

/// Curvatures at a contact point [1/m], positive where the surface is convex
/// towards the other body.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Curvatures {
    /// Wheel, along the rolling direction: 1/(ρ √(1 + z_w′²)), the normal curvature of
    /// the parallel circle (Meusnier).
    pub wheel_rolling: f64,
    /// Wheel profile, across: z_w″/(1 + z_w′²)^(3/2).
    pub wheel_lateral: f64,
    /// Rail profile, across: −z_r″/(1 + z_r′²)^(3/2) (the rail is straight along).
    pub rail_lateral: f64,
}

impl Curvatures {
    /// Hertz's relative curvatures (A along the rolling direction, B across),
    /// A = (κ_w1 + κ_r1)/2, B = (κ_w2 + κ_r2)/2 (Johnson, *Contact Mechanics*, §4.1).
    /// B is kept positive: a conformal pair has B → 0, outside Hertz's theory.
    pub fn relative(&self) -> (f64, f64) {
        let a = 0.5 * self.wheel_rolling;
        let b = 0.5 * (self.wheel_lateral + self.rail_lateral);
        (a, b.max(1e-3 * a))
    }
}

/// One contact point of a wheel with its rail.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ContactPoint {
    /// Position in the track frame [m] (x ahead of or behind the axle under yaw).
    pub position: Vector3<f64>,
    /// Canonical wheel profile coordinate (from the tread datum) [m].
    pub wheel_y: f64,
    /// Canonical rail profile coordinate (from the rail's origin, before inclination) [m].
    pub rail_y: f64,
    /// Vertical gap wheel − rail [m]; negative where the surfaces interpenetrate.
    pub gap: f64,
    /// Sine and cosine of the contact angle in the track's cross-section, positive
    /// when the normal force on the wheel points towards the track centre.
    pub sin_angle: f64,
    pub cos_angle: f64,
    /// Rolling radius: distance of the point from the axle [m].
    pub radius: f64,
    pub curvature: Curvatures,
    /// ∂g/∂φ and ∂g/∂y of the gap at this point (envelope derivatives).
    pub dgap_droll: f64,
    pub dgap_dy: f64,
}

impl ContactPoint {
    /// Normal penetration −g cos δ [m] (positive when penetrating).
    pub fn penetration(&self) -> f64 {
        -self.gap * self.cos_angle
    }

    /// Unit normal of the rail at the point in the track frame, the direction of the
    /// normal force on the wheel, for side s.
    pub fn normal(&self, s: f64) -> Vector3<f64> {
        Vector3::new(0.0, -s * self.sin_angle, self.cos_angle)
    }
}

/// The most contact points kept per wheel.
pub const MAX_POINTS: usize = 4;

/// The contact points of one wheel, lowest gap first.
#[derive(Clone, Copy, Debug, Default)]
pub struct WheelPoints {
    len: usize,
    points: [ContactPoint; MAX_POINTS],
}

impl WheelPoints {
    pub fn as_slice(&self) -> &[ContactPoint] {
        &self.points[..self.len]
    }

    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The point with the smallest gap.
    pub fn lowest(&self) -> Option<&ContactPoint> {
        self.as_slice().first()
    }

    fn push(&mut self, p: ContactPoint) {
        if self.len < MAX_POINTS {
            self.points[self.len] = p;
            self.len += 1;
        } else if let Some(worst) = self.points.iter_mut().max_by(|a, b| a.gap.total_cmp(&b.gap)) {
            if p.gap < worst.gap {
                *worst = p;
            }
        }
    }

    /// Changes every point in place.
    pub fn map(&mut self, f: impl FnMut(&mut ContactPoint)) {
        self.points[..self.len].iter_mut().for_each(f);
    }

    /// Adds a point, keeping the lowest first.
    pub fn insert(&mut self, p: ContactPoint) {
        self.push(p);
        self.sort();
    }

    fn sort(&mut self) {
        self.points[..self.len].sort_by(|a, b| a.gap.total_cmp(&b.gap));
    }

    /// Only the points with a gap below `limit`.
    pub fn below(&self, limit: f64) -> WheelPoints {
        let mut out = WheelPoints::default();
        for p in self.as_slice().iter().filter(|p| p.gap < limit) {
            out.push(*p);
        }
        out
    }
}

/// Tunable parameters of the search.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SearchOptions {
    /// Grid step along the wheel profile for bracketing the minima [m]: finer than
    /// the narrowest gap valley (a flange contact's is millimetres wide).
    pub step: f64,
    /// Tolerance of the refined wheel coordinate [m].
    pub tolerance: f64,
}

impl Default for SearchOptions {
    fn default() -> Self {
        SearchOptions { step: 0.5e-3, tolerance: 1e-9 }
    }
}

/// The wheelset's rotation and centre for a pose.
struct Placement {
    a: Matrix3<f64>,
    /// ∂A/∂φ.
    da: Matrix3<f64>,
    centre: Vector3<f64>,
    /// sin ψ, sin φ, cos φ.
    sy: f64,
    sr: f64,
    cr: f64,
    /// R = √(cos²ψ + sin²ψ sin²φ) and cos β = cos ψ/R, sin β = −sin ψ sin φ/R of the
    /// locus equation ([`Locus::at`]), the same for every point of the pose.
    r: f64,
    cb: f64,
    sb: f64,
}

impl Placement {
    fn new(pair: &WheelRailPair, pose: &Pose) -> Self {
        let (sy, cy) = pose.yaw.sin_cos();
        let (sr, cr) = pose.roll.sin_cos();
        let a = Matrix3::new(cy, -sy * cr, sy * sr, sy, cy * cr, -cy * sr, 0.0, sr, cr);
        let da = Matrix3::new(0.0, sy * sr, sy * cr, 0.0, -cy * sr, -cy * cr, 0.0, cr, -sr);
        let centre = Vector3::new(0.0, pose.y, pair.reference_height() + pose.z);
        // a and b of the locus equation.
        let (la, lb) = (cy, -sy * sr);
        let r = (la * la + lb * lb).sqrt();
        Placement { a, da, centre, sy, sr, cr, r, cb: la / r, sb: lb / r }
    }
}

/// A point of the locus: (gap, point in the track frame, side coordinate u, wheel
/// profile slope and curvature (z_w′, z_w″), radius, point in the wheelset frame).
type LocusSample = (f64, Vector3<f64>, f64, (f64, f64), f64, Vector3<f64>);

/// Evaluates the gap along one wheel's contact locus.
struct Locus<'a> {
    side: &'a Side,
    s: f64,
    at: &'a Placement,
    wheel_cursor: Cursor,
    rail_cursor: Cursor,
}

impl Locus<'_> {
    /// The locus point at profile coordinate y_w.
    fn at(&mut self, yw: f64) -> Option<LocusSample> {
        let (zw, dzw, d2zw) = self.side.wheel.evaluate_with(&mut self.wheel_cursor, yw);
        let rho = self.side.radius - zw;
        let eta = self.s * (self.side.datum + yw);
        let p = self.at;
        // a sin v + b cos v = c, a = cos ψ, b = −sin ψ sin φ, c = s sin ψ cos φ z_w′,
        // solved as v = w − β with R sin(v + β) = c (R, β of the placement).
        let (r, cb, sb) = (p.r, p.cb, p.sb);
        let sw = (self.s * p.sy * p.cr * dzw / r).clamp(-1.0, 1.0);
        let cw = (1.0 - sw * sw).sqrt();
        let (sv, cv) = (sw * cb - cw * sb, cw * cb + sw * sb);
        let local = Vector3::new(rho * sv, eta, -rho * cv);
        let point = p.centre + p.a * local;
        let u = self.s * point.y;
        let (u0, u1) = self.side.rail.domain();
        if !(u > u0 && u < u1) {
            return None;
        }
        let (zr, _, _) = self.side.rail.surface_with(&mut self.rail_cursor, u);
        Some((point.z - zr, point, u, (dzw, d2zw), rho, local))
    }

    fn gap(&mut self, yw: f64) -> f64 {
        self.at(yw).map_or(f64::INFINITY, |r| r.0)
    }

    fn point(&mut self, yw: f64) -> Option<ContactPoint> {
        let (gap, position, u, (dzw, d2zw), rho, local) = self.at(yw)?;
        let (_, dzr, d2zr) = self.side.rail.surface_with(&mut self.rail_cursor, u);
        let w1 = 1.0 + dzw * dzw;
        let r1 = 1.0 + dzr * dzr;
        let inv = 1.0 / r1.sqrt();
        let dp = self.at.da * local;
        Some(ContactPoint {
            position,
            wheel_y: yw,
            rail_y: self.side.rail.canonical(u),
            gap,
            sin_angle: dzr * inv,
            cos_angle: inv,
            radius: rho,
            curvature: Curvatures { wheel_rolling: 1.0 / (rho * w1.sqrt()), wheel_lateral: d2zw / (w1 * w1.sqrt()), rail_lateral: -d2zr / (r1 * r1.sqrt()) },
            dgap_droll: dp.z - dzr * self.s * dp.y,
            dgap_dy: -dzr * self.s,
        })
    }
}

/// All stationary points (local minima of the gap) of the wheel on side s (+1 left,
/// −1 right), lowest first, whatever their gap; filter with [`WheelPoints::below`].
pub fn wheel_minima(pair: &WheelRailPair, s: f64, pose: &Pose, options: &SearchOptions) -> WheelPoints {
    let placement = Placement::new(pair, pose);
    minima_with(pair, s, &placement, options)
}

fn minima_with(pair: &WheelRailPair, s: f64, placement: &Placement, options: &SearchOptions) -> WheelPoints {
    let side = pair.side(s);
    let mut locus = Locus { side, s, at: placement, wheel_cursor: Cursor::default(), rail_cursor: Cursor::default() };
    // Only the part of the wheel above its rail can touch it: u ≈ d + y_w + s·y + s·r·φ
    // (the roll swings the wheel's lowest points sideways), so scan that span, with
    // 5 mm to spare, rather than the whole profile.
    let (w0, w1) = side.wheel.domain();
    let (u0, u1) = side.rail.domain();
    let offset = side.datum + s * placement.centre.y + s * side.radius * placement.sr;
    let (y0, y1) = ((u0 - offset - 5e-3).max(w0), (u1 - offset + 5e-3).min(w1));
    if y1 <= y0 {
        return WheelPoints::default();
    }
    let n = ((y1 - y0) / options.step).ceil().max(2.0) as usize;
    let h = (y1 - y0) / n as f64;
    let mut out = WheelPoints::default();
    let (mut g_prev2, mut g_prev) = (f64::INFINITY, locus.gap(y0));
    for i in 1..=n {
        let g = locus.gap(y0 + h * i as f64);
        // A minimum bracketed by (i − 2, i): interior points only (an edge of either
        // profile is not a contact of the running surfaces).
        if g_prev < g_prev2 && g_prev <= g && g_prev2.is_finite() && g.is_finite() {
            let (lo, hi) = (y0 + h * (i - 2) as f64, y0 + h * i as f64);
            let (yw, _) = brent::minimize(|y| locus.gap(y), lo, hi, options.tolerance, 60);
            if let Some(p) = locus.point(yw) {
                out.push(p);
            }
        }
        (g_prev2, g_prev) = (g_prev, g);
    }
    out.sort();
    out
}

/// The contact points of both wheels at a pose: (left, right).
pub fn wheelset_minima(pair: &WheelRailPair, pose: &Pose, options: &SearchOptions) -> (WheelPoints, WheelPoints) {
    let placement = Placement::new(pair, pose);
    (minima_with(pair, 1.0, &placement, options), minima_with(pair, -1.0, &placement, options))
}

/// The result of the constraint (CCF) contact: the pose with both wheels touching.
#[derive(Clone, Copy, Debug)]
pub struct Constrained {
    pub pose: Pose,
    pub left: WheelPoints,
    pub right: WheelPoints,
}

/// CCF: the vertical displacement and roll at which the lowest point of each wheel
/// just touches its rail, for the given lateral displacement and yaw (Newton from the
/// `guess`'s z and roll). None when a wheel has no contact or Newton fails.
pub fn constrained(pair: &WheelRailPair, y: f64, yaw: f64, guess: Option<Pose>, options: &SearchOptions) -> Option<Constrained> {
    let mut pose = guess.unwrap_or_default();
    pose.y = y;
    pose.yaw = yaw;
    for _ in 0..40 {
        let (left, right) = wheelset_minima(pair, &pose, options);
        let (l, r) = (left.lowest()?, right.lowest()?);
        // [1 ∂g_L/∂φ; 1 ∂g_R/∂φ] (Δz, Δφ) = −(g_L, g_R)
        let det = r.dgap_droll - l.dgap_droll;
        if det.abs() < 1e-12 {
            return None;
        }
        let dphi = -(r.gap - l.gap) / det;
        let dz = -l.gap - l.dgap_droll * dphi;
        pose.z += dz;
        pose.roll += dphi;
        if dz.abs() < 1e-11 && dphi.abs() < 1e-11 {
            let (left, right) = wheelset_minima(pair, &pose, options);
            return Some(Constrained { pose, left, right });
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::pair::Setup;
    use crate::profile::{Kind, Profile};

    const GAMMA: f64 = 0.05;
    /// Crown radius of the knife-edge-like rail [m].
    const CROWN: f64 = 1e-3;

    fn cone() -> Profile {
        let y: Vec<f64> = (0..=110).map(|i| -0.05 + 1e-3 * i as f64).collect();
        let z: Vec<f64> = y.iter().map(|y| GAMMA * y).collect();
        Profile::from_points(Kind::Wheel, "cone", &y, &z).unwrap()
    }

    /// A parabolic crown z = −y²/(2R): a knife edge in the limit R → 0.
    fn knife(radius: f64) -> Profile {
        let half = (2.0 * radius * 0.02).sqrt();
        let y: Vec<f64> = (0..=1200).map(|i| half * (i as f64 / 600.0 - 1.0)).collect();
        let z: Vec<f64> = y.iter().map(|y| -y * y / (2.0 * radius)).collect();
        Profile::from_points(Kind::Rail, "knife", &y, &z).unwrap()
    }

    /// Knife edges at ±e = ±0.75 m under the tread datum, upright.
    fn knife_pair() -> WheelRailPair {
        let depth: f64 = 0.014;
        let gauge = 2.0 * (0.75 - (2.0 * CROWN * depth).sqrt());
        let setup = Setup { gauge, inclination: 0.0, ..Setup::default() };
        WheelRailPair::symmetric(cone(), &knife(CROWN), setup).unwrap()
    }

    #[test]
    fn the_rail_is_placed_at_the_gauge() {
        let pair = knife_pair();
        assert!((pair.left.rail.origin - 0.75).abs() < 1e-7, "{}", pair.left.rail.origin);
        assert!((pair.left.datum - 0.75).abs() < 1e-12);
    }

    #[test]
    fn cone_on_knife_edge_rails_gives_twice_the_conicity() {
        // At zero roll the contact sits where the crown's slope equals γ, the same
        // rail point on both sides, so Δr = 2γy exactly whatever the crown.
        let pair = knife_pair();
        for y in [-8e-3, -3e-3, 0.0, 1e-3, 5e-3, 9e-3] {
            let pose = Pose { y, ..Pose::default() };
            let (l, r) = wheelset_minima(&pair, &pose, &SearchOptions::default());
            assert_eq!((l.len(), r.len()), (1, 1));
            let (l, r) = (l.lowest().unwrap(), r.lowest().unwrap());
            let dr = l.radius - r.radius;
            assert!((dr - 2.0 * GAMMA * y).abs() < 1e-10, "y = {y}: Δr = {dr}");
            // The contact angle is the cone angle; the rail point is R·γ/√(1+γ²) to
            // the gauge side of the crown.
            assert!((l.sin_angle - GAMMA / (1.0 + GAMMA * GAMMA).sqrt()).abs() < 1e-7);
            let offset = -CROWN * GAMMA;
            assert!((l.rail_y - offset).abs() < 2e-7, "{}", l.rail_y);
        }
    }

    #[test]
    fn constraint_contact_rolls_the_wheelset_as_the_knife_edge_formula_says() {
        let pair = knife_pair();
        let exact = crate::contact::ConicalKnifeEdge::new(GAMMA, 0.46, 0.75);
        for y in [-6e-3, 2e-3, 6e-3] {
            let c = constrained(&pair, y, 0.0, None, &SearchOptions::default()).unwrap();
            let k = exact.evaluate(y).unwrap();
            // First order in y, and the crown radius R = 1 mm moves the contact by Rφ.
            assert!((c.pose.roll - k.sin_roll.asin()).abs() < 2e-3 * k.sin_roll.abs(), "{y}: {} vs {}", c.pose.roll, k.sin_roll);
            let (l, r) = (c.left.lowest().unwrap(), c.right.lowest().unwrap());
            assert!(l.gap.abs() < 1e-10 && r.gap.abs() < 1e-10);
            // The crown's contact lies Rγ to the gauge side, on a radius γ²R larger.
            let crown = GAMMA * GAMMA * CROWN;
            assert!((l.radius - k.left.radius - crown).abs() < 5e-8, "{} vs {}", l.radius, k.left.radius);
            assert!((r.radius - k.right.radius - crown).abs() < 5e-8, "{} vs {}", r.radius, k.right.radius);
        }
    }

    #[test]
    fn yaw_moves_the_contact_point_as_a_brute_force_search_finds() {
        // The closed-form locus against a plain minimisation of the vertical gap over
        // the whole wheel surface (profile coordinate and angle).
        let setup = Setup { inclination: 0.025, ..Setup::default() };
        let rail = knife(0.01);
        let gauge = 1.435;
        let pair = WheelRailPair::symmetric(cone(), &rail, Setup { gauge, ..setup }).unwrap();
        let pose = Pose { y: 2e-3, z: -1e-4, roll: 3e-3, yaw: 0.02 };
        let opts = SearchOptions::default();
        for s in [1.0, -1.0] {
            let p = *wheel_minima(&pair, s, &pose, &opts).lowest().unwrap();
            let placement = Placement::new(&pair, &pose);
            let side = pair.side(s);
            let gap = |yw: f64, v: f64| {
                let (zw, _, _) = side.wheel.evaluate(yw);
                let rho = side.radius - zw;
                let point = placement.centre + placement.a * Vector3::new(rho * v.sin(), s * (side.datum + yw), -rho * v.cos());
                let mut c = Cursor::default();
                (point.z - side.rail.surface_with(&mut c, s * point.y).0, point)
            };
            let mut best = (f64::INFINITY, 0.0, 0.0);
            // Coordinate descent on a shrinking grid.
            let (mut yc, mut vc, mut hy, mut hv) = (p.wheel_y + 2e-3, 0.0, 4e-3, 0.02);
            for _ in 0..60 {
                for i in -4..=4 {
                    for j in -4..=4 {
                        let (yw, v) = (yc + hy * i as f64 / 4.0, vc + hv * j as f64 / 4.0);
                        let (g, _) = gap(yw, v);
                        if g < best.0 {
                            best = (g, yw, v);
                        }
                    }
                }
                (yc, vc, hy, hv) = (best.1, best.2, hy * 0.6, hv * 0.6);
            }
            let (_, point) = gap(best.1, best.2);
            assert!((best.0 - p.gap).abs() < 1e-10, "gap {} vs {}", best.0, p.gap);
            assert!((point - p.position).norm() < 1e-6, "{point} vs {}", p.position);
            // Yaw moves the point off the axle's vertical plane by ρ sin v, sin v ≈
            // ψ (s z_w′ + φ) to first order (here about ±0.5 mm, ahead on the left
            // wheel for ψ > 0).
            let local = placement.a.transpose() * (p.position - placement.centre);
            let expected = p.radius * pose.yaw * (s * GAMMA + pose.roll);
            assert!((local.x - expected).abs() < 2e-3 * expected.abs(), "x {} vs {expected}", local.x);
        }
    }

    #[test]
    fn penetration_and_envelope_derivatives_agree_with_finite_differences() {
        let pair = knife_pair();
        let opts = SearchOptions::default();
        let pose = Pose { y: 3e-3, z: -1e-3, roll: 1e-3, yaw: 0.01 };
        let gap = |pose: &Pose| wheel_minima(&pair, 1.0, pose, &opts).lowest().unwrap().gap;
        let p = *wheel_minima(&pair, 1.0, &pose, &opts).lowest().unwrap();
        let h = 1e-7;
        let droll = (gap(&Pose { roll: pose.roll + h, ..pose }) - gap(&Pose { roll: pose.roll - h, ..pose })) / (2.0 * h);
        let dy = (gap(&Pose { y: pose.y + h, ..pose }) - gap(&Pose { y: pose.y - h, ..pose })) / (2.0 * h);
        let dz = (gap(&Pose { z: pose.z + h, ..pose }) - gap(&Pose { z: pose.z - h, ..pose })) / (2.0 * h);
        assert!((droll - p.dgap_droll).abs() < 1e-6 * p.dgap_droll.abs().max(1.0), "{droll} vs {}", p.dgap_droll);
        assert!((dy - p.dgap_dy).abs() < 1e-6, "{dy} vs {}", p.dgap_dy);
        assert!((dz - 1.0).abs() < 1e-6);
        assert!(p.gap < 0.0 && (p.penetration() - (-p.gap * p.cos_angle)).abs() < 1e-15);
    }
}
