//! The quasi-static wheelset: a wheelset pressed onto its rails by a vertical load on
//! each wheel, at a given lateral displacement and yaw, rolling freely at a speed V
//! (the operating point of a contact preprocessor and of steady curving).
//!
//! - Normal contact, elastic (ECF): every point where the surfaces interpenetrate
//!   carries the Hertz force N = K δ^(3/2) of its normal penetration δ (Hertz;
//!   Johnson, *Contact Mechanics*, Eq. 4.23), with K from the relative curvatures at
//!   the point. A wheel touching its rail in two zones (tread and flange root, or
//!   flange) has two such points, each with its own force and ellipse.
//! - Creepages (Shabana Section 5.4): the velocity of the wheel's material point at
//!   the contact relative to the rail, v = V x̂ + Ω â × (p − o) (â the axle), and the
//!   spin ω·n, over V: ξx = v·t₁/V, ξy = v·t₂/V, φ = Ω â·n/V with t₁ = x̂ along the
//!   rail, n the rail normal, t₂ = n × t₁.
//! - Equilibrium: the rail's force on the wheel at point i is Nᵢ nᵢ + Fxᵢ t₁ + Fyᵢ t₂ᵢ
//!   with nᵢ = (0, −s sin δᵢ, cos δᵢ) and t₂ᵢ = (0, cos δᵢ, s sin δᵢ) (s = +1 left,
//!   −1 right). Each wheel carries its load Q with the vertical components of all of
//!   it, normal and tangential:
//!
//!     Σᵢ (Nᵢ cos δᵢ + s Fyᵢ sin δᵢ) = Q                                        (1)
//!
//!   On a flange at full lateral slip, Fy = μN, (1) and the lateral force
//!   Y = Σᵢ (−s Nᵢ sin δᵢ + Fyᵢ cos δᵢ) give Nadal's Y/Q = (tan δ − μ)/(1 + μ tan δ);
//!   N cos δ alone would overestimate N by 1 + μ tan δ (+67 % at δ = 66°, μ = 0.3).
//!   The two equations (1) fix the vertical position z and the roll φ (equivalently,
//!   the total vertical force 2Q and the roll moment of the loads applied at the
//!   wheels); y is prescribed, so the lateral force is what holds the wheelset there,
//!   reported, not imposed.
//! - Rolling: the axle's angular velocity Ω is solved (secant, bracketed) so that the
//!   creep forces' net moment about the axle vanishes (free rolling); with
//!   independently rotating wheels each wheel has its own Ω and its own moment
//!   vanishes, which holds its longitudinal creep force near zero.
//! - Fixed point: the creep forces depend on the normal forces (ellipse, friction
//!   limit μN) and the normal forces on them through (1). Each point's traction ratio
//!   kᵢ = Fyᵢ/Nᵢ is held while z and φ are solved (Newton), then the creep law gives new
//!   forces, until (1) holds with the forces of the law. Holding the ratio rather than
//!   the force is what makes this converge on a flange: at saturation k = ±μ exactly,
//!   while holding F would iterate N ← (Q − F sin δ)/cos δ, F ← μN with the factor
//!   −μ tan δ, which diverges beyond μ tan δ = 1 (δ = 70°, μ = 0.5: 1.37).
//! - Folds: on a steep flank the equilibrium can have more than one solution at one
//!   displacement, every one of them exact: the flank point's ratio k decides how
//!   much of the load its normal force carries, that decides the pose, and on a
//!   nearly conformal flank the pose moves the point and its ellipse, hence the law's
//!   k. S1002/UIC60 at 1:40 has two stable ratios and an unstable one between at
//!   6.3500 mm (0.019, 0.068, 0.099), one at 6.3516 mm: a fold, where the branch
//!   continued from the centre ends and the forces jump. The iteration starts from
//!   k = 0 at every displacement, whatever the guess: it settles on the branch of
//!   smallest ratio, the one continued from the centre, where that branch contracts
//!   (not within the last micrometres before a fold, where it barely does: at
//!   6.4953 mm the ratios 0.0948 and 0.0952 are about to merge and the solve takes
//!   the third, 0.159).
//! - Contact jumps: where a point jumps along the profile (a flat, nearly conformal
//!   valley of the gap such as S1002's R13 flange root on UIC60's R13 gauge corner,
//!   whose Hertz point slides across and leaves it with a finite force), a wheel's
//!   vertical force jumps with its height and no pose carries the load with one set of
//!   points. Where Newton stalls, each wheel's height is bisected onto the jump and
//!   the load shared between the points on either side so that (1) holds: the convex
//!   combination of the two one-sided contacts (Filippov), a two-point contact.

use super::hertz::{Ellipse, Hertz, Material};
use super::pair::WheelRailPair;
use super::search::{constrained, wheel_minima, wheelset_minima, ContactPoint, Pose, SearchOptions, WheelPoints};
use crate::creep::{CreepForce, Creepage};
use nalgebra::Vector3;
use std::fmt;

/// The operating point.
#[derive(Clone, Copy, Debug)]
pub struct Operating {
    /// Vertical load on each wheel [N].
    pub load: f64,
    /// Rolling speed [m/s].
    pub speed: f64,
    /// Yaw of the wheelset [rad].
    pub yaw: f64,
    pub wheel: Material,
    pub rail: Material,
}

/// How the wheels roll.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Rolling {
    /// Both wheels on one rigid axle: their creep moments about it balance.
    #[default]
    Axle,
    /// Independently rotating wheels: the creep moment of each wheel vanishes.
    Independent,
}

impl Rolling {
    /// `axle` or `independent`.
    pub fn parse(name: &str) -> Result<Rolling, String> {
        match name.trim().to_ascii_lowercase().as_str() {
            "axle" => Ok(Rolling::Axle),
            "independent" => Ok(Rolling::Independent),
            other => Err(format!("unknown rolling '{other}': expected axle or independent")),
        }
    }
}

/// One loaded contact point.
#[derive(Clone, Copy, Debug)]
pub struct LoadedPoint {
    pub point: ContactPoint,
    pub normal: f64,
    pub ellipse: Ellipse,
    pub creepage: Creepage,
    /// Creep forces on the wheel in the contact frame (x along the rail, y = t₂).
    pub creep: CreepForce,
    /// The rail's whole force on the wheel at the point, N n + Fx t₁ + Fy t₂, in the
    /// track frame (y to the left, z up) [N].
    pub force: Vector3<f64>,
}

/// The loaded contact of one wheel.
#[derive(Clone, Debug, Default)]
pub struct LoadedWheel {
    pub points: Vec<LoadedPoint>,
}

impl LoadedWheel {
    pub fn normal(&self) -> f64 {
        self.points.iter().map(|p| p.normal).sum()
    }

    pub fn fx(&self) -> f64 {
        self.points.iter().map(|p| p.creep.fx).sum()
    }

    pub fn fy(&self) -> f64 {
        self.points.iter().map(|p| p.creep.fy).sum()
    }

    /// The rail's force on the wheel in the track frame, all points [N]: its y
    /// component is the lateral force Y, its z component the wheel load Q.
    pub fn force(&self) -> Vector3<f64> {
        self.points.iter().map(|p| p.force).sum()
    }

    /// The most loaded point.
    pub fn main(&self) -> Option<&LoadedPoint> {
        self.points.iter().max_by(|a, b| a.normal.total_cmp(&b.normal))
    }
}

/// The solved quasi-static wheelset.
#[derive(Clone, Debug)]
pub struct QuasiStatic {
    pub pose: Pose,
    /// Angular velocities of the left and right wheels about the axle [rad/s] (equal
    /// on a rigid axle).
    pub spin: (f64, f64),
    pub left: LoadedWheel,
    pub right: LoadedWheel,
}

/// Why the quasi-static wheelset has no solution at a displacement.
#[derive(Clone, Debug, PartialEq)]
pub enum Unsolved {
    /// The constraint contact, the start of the solve, fails: its Newton on z and φ
    /// found no pose with both wheels touching at this displacement and yaw.
    Constraint,
    /// This wheel ("left", "right") has no penetrating point once loaded.
    NoContact(&'static str),
    /// Newton on z and φ stalled, and so did the bisection of each wheel's height
    /// after it: the loads were not carried, by this much [N] on the left and right
    /// wheels.
    Load { left: f64, right: f64 },
    /// No height of this wheel within 5 mm of the start carries its load.
    Height(&'static str),
    /// No angular velocity within ±50 % of V/r makes the creep moment of this side
    /// ("axle", "left wheel", "right wheel") vanish.
    Rolling(&'static str),
    /// The creep forces and the normal forces did not settle: the loads still missed
    /// by this much [N] after the last pass.
    FixedPoint(f64),
}

impl fmt::Display for Unsolved {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Unsolved::Constraint => f.write_str("no constraint contact to start from: Newton on z and roll found no pose with both wheels touching"),
            Unsolved::NoContact(side) => write!(f, "the {side} wheel has no penetrating point under load"),
            Unsolved::Load { left, right } => write!(
                f,
                "the vertical balance failed: Newton on z and roll stalled, and 100 sweeps of bisection on each wheel's \
                 height (sharing the load where a contact point jumps) left {left:.1} N on the left wheel and {right:.1} N \
                 on the right from the loads"
            ),
            Unsolved::Height(side) => write!(f, "no height of the {side} wheel within 5 mm carries its load (Newton on z and roll had stalled before)"),
            Unsolved::Rolling(side) => write!(f, "no free-rolling speed of the {side} within ±50 % of V/r"),
            Unsolved::FixedPoint(miss) => write!(
                f,
                "creep and normal forces did not settle in 80 passes of the fixed point on the traction ratios \
                 ({miss:.3} N from the loads)"
            ),
        }
    }
}

impl std::error::Error for Unsolved {}

/// The Hertz normal force and ellipse at a penetration δ > 0: N = K δ^(3/2), with
/// K from the approach of a unit load (the approach grows as N^(2/3) exactly).
pub fn hertz_normal(point: &ContactPoint, delta: f64, wheel: Material, rail: Material) -> (f64, Ellipse) {
    let (a, b) = point.curvature.relative();
    let unit = Hertz::ellipse(1.0, a, b, wheel, rail);
    let n = (delta / unit.approach).powf(1.5);
    (n, Hertz::ellipse(n, a, b, wheel, rail))
}

/// Traction ratios k = Fy/N of the points of one wheel, by wheel profile coordinate.
type Traction = Vec<(f64, f64)>;

/// The ratio held for a point: that of the nearest point of the last pass within
/// 3 mm along the wheel profile, else none (a point just come into contact).
fn ratio(traction: &Traction, wheel_y: f64) -> f64 {
    traction.iter().filter(|(y, _)| (y - wheel_y).abs() < 3e-3).min_by(|a, b| (a.0 - wheel_y).abs().total_cmp(&(b.0 - wheel_y).abs())).map_or(0.0, |&(_, k)| k)
}

/// The penetrating points of one wheel with their Hertz normal forces [N].
type Loaded = Vec<(ContactPoint, f64)>;

fn loaded(points: &WheelPoints, op: &Operating) -> Loaded {
    points.as_slice().iter().filter(|p| p.gap < 0.0).map(|p| (*p, hertz_normal(p, p.penetration(), op.wheel, op.rail).0)).collect()
}

/// Vertical force (1) carried by the loaded points of the wheel of side s, with the
/// traction ratios held.
fn carried(points: &Loaded, s: f64, traction: &Traction) -> f64 {
    points.iter().map(|(p, n)| n * (p.cos_angle + s * ratio(traction, p.wheel_y) * p.sin_angle)).sum()
}

/// Largest change of z [m] (and of φ times a wheel's semi-distance) in one Newton
/// step: a tenth of a millimetre, the elastic range.
const MAX_STEP: f64 = 1e-4;

/// The miss of (1), relative to the load, at which a wheel carries its load.
const BALANCED: f64 = 1e-7;

/// Newton on (z, φ) from `pose` until each wheel carries the load by (1) with the
/// traction ratios held; backtracking keeps every step one that reduces the larger
/// miss (the vertical force is only C¹ where a point comes into contact).
fn newton(
    pair: &WheelRailPair,
    op: &Operating,
    options: &SearchOptions,
    traction: &[Traction; 2],
    mut pose: Pose,
) -> Result<(Pose, WheelPoints, WheelPoints), Unsolved> {
    let residual = |pose: &Pose| {
        let (l, r) = wheelset_minima(pair, pose, options);
        let miss = (carried(&loaded(&l, op), 1.0, &traction[0]) - op.load, carried(&loaded(&r, op), -1.0, &traction[1]) - op.load);
        (miss, l, r)
    };
    let h = 1e-8;
    let ((mut fl, mut fr), mut l, mut r) = residual(&pose);
    for _ in 0..100 {
        // 10⁻⁷ of the load: a few times the noise of the search's refined points (a
        // picometre of penetration).
        if fl.abs().max(fr.abs()) < BALANCED * op.load {
            return Ok((pose, l, r));
        }
        let ((zl, zr), _, _) = residual(&Pose { z: pose.z + h, ..pose });
        let ((pl, pr), _, _) = residual(&Pose { roll: pose.roll + h, ..pose });
        let (j11, j12, j21, j22) = ((zl - fl) / h, (pl - fl) / h, (zr - fr) / h, (pr - fr) / h);
        let det = j11 * j22 - j12 * j21;
        if !(det.abs() > 0.0) {
            break;
        }
        let dz = -(fl * j22 - fr * j12) / det;
        let dphi = -(j11 * fr - j21 * fl) / det;
        let scale = (MAX_STEP / dz.abs().max(dphi.abs() * 0.75)).min(1.0);
        let miss = fl.abs().max(fr.abs());
        let mut step = scale;
        let mut best = None;
        for _ in 0..12 {
            let trial = Pose { z: pose.z + dz * step, roll: pose.roll + dphi * step, ..pose };
            let ((tl, tr), tlp, trp) = residual(&trial);
            if tl.abs().max(tr.abs()) < miss {
                best = Some((trial, (tl, tr), tlp, trp));
                break;
            }
            step *= 0.5;
        }
        let Some((trial, (tl, tr), tlp, trp)) = best else {
            // No step reduces the miss any more: the noise floor of the search, if it
            // is this small.
            if miss < 10.0 * BALANCED * op.load {
                return Ok((pose, l, r));
            }
            break;
        };
        (pose, fl, fr, l, r) = (trial, tl, tr, tlp, trp);
    }
    Err(Unsolved::Load { left: fl, right: fr })
}

/// Points of one wheel closer than this along the profile are the same point [m].
const SAME_POINT: f64 = 1e-6;

/// The height of one wheel at which it carries its load with the other wheel's
/// height held, found by bisection: `excess(h)` gives the wheel's vertical force (1)
/// less the load at height h, and its loaded points. The force falls as the wheel
/// rises (to −load once it lifts off), but not always smoothly: where a contact point
/// jumps along the profile (the nearly conformal R13 flange root of S1002 against
/// the R13 gauge corner of UIC60, or a tread whose gap has two valleys) it jumps, and
/// no height carries the load with one set of points. The bisection then closes on
/// the jump, and the wheel is in two-point contact there: the load is shared between
/// the points below the jump (weight w) and those above it (1 − w) so that (1)
/// holds, the convex combination of the two one-sided contacts (Filippov's
/// convexification of a discontinuous force, as the constraint contact shares the
/// load between its two points at a jump). None when no bracket is found within 5 mm.
fn wheel_height(mut excess: impl FnMut(f64) -> (f64, Loaded), load: f64, h0: f64) -> Option<(f64, Loaded)> {
    let (f0, p0) = excess(h0);
    if f0.abs() < BALANCED * load {
        return Some((h0, p0));
    }
    // (a, b): f(a) > 0 > f(b), a the lower height; widened from a micrometre.
    let dir = f0.signum();
    let (mut a, mut fa, mut pa, mut b, mut fb, mut pb) = (h0, f0, p0.clone(), h0, f0, p0);
    let mut step = 1e-6;
    while (fa > 0.0) == (fb > 0.0) {
        if step > 5e-3 {
            return None;
        }
        let h = h0 + dir * step;
        let (f, p) = excess(h);
        if dir > 0.0 {
            (b, fb, pb) = (h, f, p);
        } else {
            (a, fa, pa) = (h, f, p);
        }
        step *= 2.0;
    }
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        // Down to the resolution of the heights (10⁻²⁰ m near zero): a femtometre of
        // penetration changes a Hertz force by micronewtons.
        if !(m > a && m < b) || b - a < 1e-15 {
            break;
        }
        let (f, p) = excess(m);
        if f.abs() < BALANCED * load {
            return Some((m, p));
        }
        if f > 0.0 {
            (a, fa, pa) = (m, f, p);
        } else {
            (b, fb, pb) = (m, f, p);
        }
    }
    if fa - fb < 10.0 * BALANCED * load {
        // No jump, only the last digits of a steep force.
        return Some(if fa < -fb { (a, pa) } else { (b, pb) });
    }
    let w = -fb / (fa - fb);
    let mut shared: Loaded = pa.into_iter().map(|(p, n)| (p, w * n)).collect();
    for (p, n) in pb {
        // A point on both sides of the jump (the other point is what jumps) is one
        // point: a femtometre apart, it carries both shares.
        match shared.iter_mut().find(|(q, _)| (q.wheel_y - p.wheel_y).abs() < SAME_POINT) {
            Some((_, m)) => *m += (1.0 - w) * n,
            None => shared.push((p, (1.0 - w) * n)),
        }
    }
    Some((0.5 * (a + b), shared))
}

/// The balance of [`newton`] where the wheels' vertical forces jump: Gauss–Seidel on
/// the two wheels, each one's height found by [`wheel_height`] along the direction
/// of (z, φ) that leaves the other wheel's lowest gap at the start unchanged to first
/// order (the envelope derivatives ∂g/∂z = 1, ∂g/∂φ of both lowest points, as in the
/// constraint contact's Newton), so that each sweep barely disturbs the wheel just
/// balanced;
/// until neither moves by more than a tenth of a nanometre.
fn balance_by_heights(
    pair: &WheelRailPair,
    op: &Operating,
    options: &SearchOptions,
    traction: &[Traction; 2],
    mut pose: Pose,
) -> Result<(Pose, [Loaded; 2]), Unsolved> {
    let excess = |s: f64, pose: Pose| {
        let side = if s > 0.0 { 0 } else { 1 };
        let points = loaded(&wheel_minima(pair, s, &pose, options), op);
        (carried(&points, s, &traction[side]) - op.load, points)
    };
    // The directions are those of the start, kept: where a wheel has two points of
    // nearly equal gap its lowest one alternates between them, and directions taken
    // afresh would alternate with it and never settle.
    let (l, r) = wheelset_minima(pair, &pose, options);
    let (dl, dr) = match (l.lowest(), r.lowest()) {
        (Some(l), Some(r)) => (l.dgap_droll, r.dgap_droll),
        _ => return Err(Unsolved::NoContact(if l.is_empty() { "left" } else { "right" })),
    };
    let det = dl - dr;
    // Moving t along (−∂g_other/∂φ, 1)/det raises this wheel's lowest point by t.
    let along = |pose: Pose, other: f64, det: f64, t: f64| Pose { z: pose.z - other * t / det, roll: pose.roll + t / det, ..pose };
    let mut right_settled = false;
    for _ in 0..100 {
        let (tl, left) = wheel_height(|t| excess(1.0, along(pose, dr, det, t)), op.load, 0.0).ok_or(Unsolved::Height("left"))?;
        pose = along(pose, dr, det, tl);
        let (tr, right) = wheel_height(|t| excess(-1.0, along(pose, dl, -det, t)), op.load, 0.0).ok_or(Unsolved::Height("right"))?;
        pose = along(pose, dl, -det, tr);
        // A tenth of a nanometre: the noise of the refined points' gaps, about
        // 0.1 N of a loaded wheel's force. The left wheel may keep moving by a few
        // nanometres while the right stays put: its height sits on a jump whose
        // place along the height shifts with the last digits of the pose (a flat
        // valley whose minimum comes and goes), and its bisection shares the load
        // across the jump wherever it lies; two sweeps in a row that leave the
        // right wheel balanced are the balance then (6.295 mm on S1002/UIC60 at
        // 1:40 alternated by ±4.4 nm on the left, 0.03 nm on the right).
        if tr.abs() < 1e-10 && (tl.abs() < 1e-10 || right_settled) {
            return Ok((pose, [left, right]));
        }
        right_settled = tr.abs() < 1e-10;
    }
    let (fl, _) = excess(1.0, pose);
    let (fr, _) = excess(-1.0, pose);
    Err(Unsolved::Load { left: fl, right: fr })
}

/// Each wheel carrying its load by (1), the traction ratios held: [`newton`] from
/// `pose`, and where it stalls (a vertical force jumps) [`balance_by_heights`] from
/// there. `newton_stalled` remembers a stall for the next pass of the fixed point.
fn balance(
    pair: &WheelRailPair,
    op: &Operating,
    options: &SearchOptions,
    traction: &[Traction; 2],
    pose: Pose,
    newton_stalled: &mut bool,
) -> Result<(Pose, [Loaded; 2]), Unsolved> {
    if !*newton_stalled {
        match newton(pair, op, options, traction, pose) {
            Ok((pose, l, r)) => return Ok((pose, [loaded(&l, op), loaded(&r, op)])),
            Err(Unsolved::Load { .. }) => *newton_stalled = true,
            Err(e) => return Err(e),
        }
    }
    balance_by_heights(pair, op, options, traction, pose)
}

/// The constraint pose (Newton from `guess`'s z and roll, else from zero) lowered by
/// the Hertz approach of the load: where Newton starts. None without contact.
fn start(pair: &WheelRailPair, y: f64, op: &Operating, options: &SearchOptions, guess: Option<Pose>) -> Option<Pose> {
    let c = constrained(pair, y, op.yaw, guess, options)?;
    let l = c.left.lowest()?;
    let (a, b) = l.curvature.relative();
    let approach = Hertz::ellipse(op.load, a, b, op.wheel, op.rail).approach;
    Some(Pose { z: c.pose.z - approach / l.cos_angle.max(0.2), ..c.pose })
}

/// The pose at which both wheels carry their load by their normal forces alone (no
/// creep forces: a wheelset at rest), by [`balance`]: where a contact point jumps
/// (S1002/UIC60 at 1:40, 6.25–6.30 mm) Newton stalls and the heights are bisected
/// onto the jump; the points returned are the search's at that pose. None without
/// contact or when both fail.
pub fn loaded_pose(pair: &WheelRailPair, y: f64, op: &Operating, options: &SearchOptions) -> Option<(Pose, WheelPoints, WheelPoints)> {
    let (pose, _) = balance(pair, op, options, &[Vec::new(), Vec::new()], start(pair, y, op, options, None)?, &mut false).ok()?;
    let (l, r) = wheelset_minima(pair, &pose, options);
    Some((pose, l, r))
}

/// Creepages of a contact point of side s at axle angular velocity `spin`.
pub fn creepage(pose: &Pose, centre_height: f64, point: &ContactPoint, s: f64, speed: f64, spin: f64) -> Creepage {
    let (sy, cy) = pose.yaw.sin_cos();
    let (sr, cr) = pose.roll.sin_cos();
    let axle = Vector3::new(-sy * cr, cy * cr, sr);
    let centre = Vector3::new(0.0, pose.y, centre_height + pose.z);
    let omega = axle * spin;
    let v = Vector3::new(speed, 0.0, 0.0) + omega.cross(&(point.position - centre));
    let n = point.normal(s);
    let t1 = Vector3::x();
    let t2 = n.cross(&t1);
    Creepage { x: v.dot(&t1) / speed, y: v.dot(&t2) / speed, spin: omega.dot(&n) / speed }
}

/// The angular velocity in which `moment` changes sign, bracketed from ±10 % about
/// `w0` out to ±50 %, then secant with the Illinois modification.
fn root(mut moment: impl FnMut(f64) -> f64, w0: f64) -> Option<f64> {
    let mut bracket = None;
    for width in [0.1, 0.2, 0.5] {
        let (lo, hi) = (w0 * (1.0 - width), w0 * (1.0 + width));
        let (mlo, mhi) = (moment(lo), moment(hi));
        if mlo.signum() != mhi.signum() {
            bracket = Some((lo, hi, mlo, mhi));
            break;
        }
    }
    let (mut lo, mut hi, mut mlo, mut mhi) = bracket?;
    let mut w = w0;
    for _ in 0..100 {
        w = if (mhi - mlo).abs() > 0.0 { lo - mlo * (hi - lo) / (mhi - mlo) } else { 0.5 * (lo + hi) };
        if !(w > lo && w < hi) {
            w = 0.5 * (lo + hi);
        }
        let m = moment(w);
        if m.signum() == mlo.signum() {
            (lo, mlo) = (w, m);
            // Illinois modification: keeps the secant from stalling on one side.
            mhi *= 0.5;
        } else {
            (hi, mhi) = (w, m);
            mlo *= 0.5;
        }
        if (hi - lo) < 1e-13 * w0 {
            break;
        }
    }
    Some(w)
}

/// One pass of the fixed point: the pose at which each wheel carries its load by (1)
/// with the traction ratios held ([`balance`] from `pose`), its normal forces and
/// ellipses, the free-rolling angular velocity, and the creep law's forces there.
#[allow(clippy::too_many_arguments)]
fn forces_with_ratios(
    pair: &WheelRailPair,
    op: &Operating,
    rolling: Rolling,
    options: &SearchOptions,
    traction: &[Traction; 2],
    pose: Pose,
    newton_stalled: &mut bool,
    creep: &mut impl FnMut(&Ellipse, f64, &Creepage) -> CreepForce,
) -> Result<QuasiStatic, Unsolved> {
    let (pose, [l, r]) = balance(pair, op, options, traction, pose, newton_stalled)?;
    let h0 = pair.reference_height();
    let centre = Vector3::new(0.0, pose.y, h0 + pose.z);
    let (sy, cy) = pose.yaw.sin_cos();
    let (sr, cr) = pose.roll.sin_cos();
    let axle = Vector3::new(-sy * cr, cy * cr, sr);
    // The ellipse of each point at its (possibly shared) normal force.
    let ellipses = |pts: Loaded| -> Vec<(ContactPoint, f64, Ellipse)> {
        pts.into_iter()
            .map(|(p, n)| {
                let (a, b) = p.curvature.relative();
                (p, n, Hertz::ellipse(n, a, b, op.wheel, op.rail))
            })
            .collect()
    };
    let sides = [(ellipses(l), 1.0), (ellipses(r), -1.0)];
    for ((pts, _), side) in sides.iter().zip(["left", "right"]) {
        if pts.is_empty() {
            return Err(Unsolved::NoContact(side));
        }
    }
    // One wheel at angular velocity Ω: its loaded points and creep moment about the axle.
    let mut wheel = |side: usize, spin: f64| -> (LoadedWheel, f64) {
        let (pts, s) = &sides[side];
        let mut moment = 0.0;
        let points = pts
            .iter()
            .map(|(p, n, e)| {
                let c = creepage(&pose, h0, p, *s, op.speed, spin);
                let f = creep(e, *n, &c);
                let normal = p.normal(*s);
                let tangential = Vector3::x() * f.fx + normal.cross(&Vector3::x()) * f.fy;
                moment += (p.position - centre).cross(&tangential).dot(&axle) + f.mz * normal.dot(&axle);
                LoadedPoint { point: *p, normal: *n, ellipse: *e, creepage: c, creep: f, force: normal * *n + tangential }
            })
            .collect();
        (LoadedWheel { points }, moment)
    };
    let radius = |side: usize| sides[side].0[0].0.radius;
    let spin = match rolling {
        Rolling::Axle => {
            let w = root(|w| wheel(0, w).1 + wheel(1, w).1, op.speed / (0.5 * (radius(0) + radius(1)))).ok_or(Unsolved::Rolling("axle"))?;
            (w, w)
        }
        Rolling::Independent => (
            root(|w| wheel(0, w).1, op.speed / radius(0)).ok_or(Unsolved::Rolling("left wheel"))?,
            root(|w| wheel(1, w).1, op.speed / radius(1)).ok_or(Unsolved::Rolling("right wheel"))?,
        ),
    };
    let (left, right) = (wheel(0, spin.0).0, wheel(1, spin.1).0);
    Ok(QuasiStatic { pose, spin, left, right })
}

/// The quasi-static, freely rolling wheelset at lateral displacement y; `guess` is
/// where the constraint contact that starts the solve begins its Newton (the
/// constraint pose of a neighbouring y, or of this y at zero yaw: far out on a flange
/// the wheelset rolls by milliradians, beyond the reach of a start from zero);
/// `creep` gives the creep forces of one point from its ellipse, normal force and
/// creepages.
pub fn solve(
    pair: &WheelRailPair,
    y: f64,
    op: &Operating,
    rolling: Rolling,
    options: &SearchOptions,
    guess: Option<Pose>,
    mut creep: impl FnMut(&Ellipse, f64, &Creepage) -> CreepForce,
) -> Result<QuasiStatic, Unsolved> {
    let mut pose = start(pair, y, op, options, guess).ok_or(Unsolved::Constraint)?;
    let mut traction: [Traction; 2] = [Vec::new(), Vec::new()];
    let mut miss = f64::INFINITY;
    let mut newton_stalled = false;
    for pass in 0..80 {
        let QuasiStatic { pose: p, spin, left, right } = forces_with_ratios(pair, op, rolling, options, &traction, pose, &mut newton_stalled, &mut creep)?;
        pose = p;
        // (1) with the law's forces at these normal forces: done when both loads hold.
        miss = (left.force().z - op.load).abs().max((right.force().z - op.load).abs());
        // The bisected heights settle to a tenth of a nanometre, about 0.1 N of a
        // wheel's force: ten times Newton's tolerance then.
        let tolerance = if newton_stalled { 100.0 } else { 10.0 } * BALANCED * op.load;
        if miss < tolerance {
            return Ok(QuasiStatic { pose, spin, left, right });
        }
        // After ten passes the new ratios are averaged with the held ones: where the
        // load is shared across a jump, the share and the ratios can alternate
        // between two states, and the mean damps the cycle; after thirty, with more
        // weight on the held ones, for a ratio on which the law's ratio falls steeply
        // (slopes to −4: S1002/UIC60 at 1:40, 6.4938 mm, near a fold).
        let damping = match pass {
            0..10 => 0.0,
            10..30 => 0.5,
            _ => 0.8,
        };
        let ratios = |w: &LoadedWheel, held: &Traction| {
            w.points.iter().map(|p| (p.point.wheel_y, (1.0 - damping) * p.creep.fy / p.normal + damping * ratio(held, p.point.wheel_y))).collect()
        };
        traction = [ratios(&left, &traction[0]), ratios(&right, &traction[1])];
    }
    Err(Unsolved::FixedPoint(miss))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::pair::Setup;
    use crate::profile::{Kind, Profile};

    const GAMMA: f64 = 0.05;

    fn pair() -> WheelRailPair {
        let y: Vec<f64> = (0..=110).map(|i| -0.05 + 1e-3 * i as f64).collect();
        let z: Vec<f64> = y.iter().map(|y| GAMMA * y).collect();
        let cone = Profile::from_points(Kind::Wheel, "cone", &y, &z).unwrap();
        // A rail head of crown radius 0.3 m over ±40 mm, its gauge point 2 mm down.
        let crown: f64 = 0.3;
        let ry: Vec<f64> = (0..=400).map(|i| -0.04 + 2e-4 * i as f64).collect();
        let rz: Vec<f64> = ry.iter().map(|y| -(crown - (crown * crown - y * y).sqrt())).collect();
        let depth: f64 = 0.002;
        let gauge = 2.0 * (0.75 - (crown * crown - (crown - depth).powi(2)).sqrt());
        let rail = Profile::from_points(Kind::Rail, "crown", &ry, &rz).unwrap();
        WheelRailPair::symmetric(cone, &rail, Setup { inclination: 0.0, gauge, gauge_height: depth, ..Setup::default() }).unwrap()
    }

    fn op() -> Operating {
        let steel = Material { young: 2.1e11, poisson: 0.28 };
        Operating { load: 50e3, speed: 30.0, yaw: 0.0, wheel: steel, rail: steel }
    }

    #[test]
    fn each_wheel_carries_its_load_and_rolls_freely() {
        let pair = pair();
        let f11 = 1e7;
        let linear = |_: &Ellipse, _: f64, c: &Creepage| CreepForce { fx: -f11 * c.x, fy: -f11 * c.y, mz: 0.0 };
        for y in [0.0, 2e-3, -4e-3] {
            let q = solve(&pair, y, &op(), Rolling::Axle, &SearchOptions::default(), None, linear).unwrap();
            // The normal and the creep forces together carry the load, (1).
            for (w, s) in [(&q.left, 1.0), (&q.right, -1.0)] {
                let vertical: f64 = w.points.iter().map(|p| p.normal * p.point.cos_angle + s * p.creep.fy * p.point.sin_angle).sum();
                assert!((vertical - 50e3).abs() < 1e-2, "{vertical}");
                assert!((w.force().z - vertical).abs() < 1e-6);
            }
            // Free rolling on unequal radii: ξx = ∓Δr/(r_L + r_R), to first order.
            let (l, r) = (q.left.main().unwrap(), q.right.main().unwrap());
            let expected = (l.point.radius - r.point.radius) / (l.point.radius + r.point.radius);
            assert!((l.creepage.x + expected).abs() < 1e-3 * expected.abs().max(1e-4), "{} vs {}", l.creepage.x, -expected);
            assert!((r.creepage.x - expected).abs() < 1e-3 * expected.abs().max(1e-4));
            // The net moment about the axle vanishes: Fx_L r_L + Fx_R r_R = 0 here.
            let m = q.left.fx() * l.point.radius + q.right.fx() * r.point.radius;
            assert!(m.abs() < 1e-3 * f11 * expected.abs().max(1e-6) * 0.46, "{m}");
            // Spin creepage of a cone: Ω â·n/V = −s (Ω/V) sin(δ − sφ), the contact angle
            // relative to the rolled axle (the normals tilt towards the track centre,
            // against the left-pointing axle on the left wheel).
            let w = q.spin.0 / 30.0;
            assert_eq!(q.spin.0, q.spin.1);
            for (p, s) in [(l, 1.0), (r, -1.0)] {
                let expected = -s * w * (p.point.sin_angle.asin() - s * q.pose.roll).sin();
                assert!((p.creepage.spin - expected).abs() < 1e-9, "{} vs {expected}", p.creepage.spin);
            }
        }
    }

    /// The forces of one solved row: normal, vertical and lateral of each wheel [N].
    fn forces(q: &QuasiStatic) -> [f64; 6] {
        let (l, r) = (q.left.force(), q.right.force());
        [q.left.normal(), l.z, l.y, q.right.normal(), r.z, r.y]
    }

    /// The points of a wheel that carry more than 5 % of the load, by profile
    /// coordinate: where this set changes (a point appears or leaves with load, or one
    /// moves by more than a millimetre) the contact point has jumped.
    fn carrying(w: &LoadedWheel, load: f64) -> Vec<f64> {
        let mut y: Vec<f64> = w.points.iter().filter(|p| p.normal > 0.05 * load).map(|p| p.point.wheel_y).collect();
        y.sort_by(f64::total_cmp);
        y
    }

    fn jumped(a: &[f64], b: &[f64]) -> bool {
        a.len() != b.len() || a.iter().zip(b).any(|(a, b)| (a - b).abs() > 1e-3)
    }

    fn polach(op: &Operating) -> impl Fn(&Ellipse, f64, &Creepage) -> CreepForce {
        let law = crate::creep::Law::parse("polach").unwrap();
        let (g, poisson, speed) = (op.wheel.shear_modulus(), op.wheel.poisson, op.speed);
        move |e: &Ellipse, normal: f64, c: &Creepage| {
            let patch = crate::creep::Patch { a: e.a, b: e.b, normal_force: normal, mu: 0.3, shear_modulus: g, poisson, speed };
            law.forces(&patch, c)
        }
    }

    /// The solve at y started from the constraint contact near `guess`.
    fn solved(name: &str, pair: &WheelRailPair, y: f64, guess: Option<Pose>) -> Result<QuasiStatic, String> {
        let (op, options) = (op(), SearchOptions::default());
        let c = constrained(pair, y, 0.0, guess, &options).unwrap_or_else(|| panic!("{name}: no contact at y = {y}"));
        let q = solve(pair, y, &op, Rolling::Axle, &options, Some(c.pose), polach(&op)).map_err(|e| format!("{name}: y = {:.4} mm: {e}", y * 1e3))?;
        for (w, side) in [(&q.left, "left"), (&q.right, "right")] {
            assert!((w.force().z - op.load).abs() < 1e-5 * op.load, "{name} y = {y}: {side} Q = {}", w.force().z);
        }
        Ok(q)
    }

    fn change(a: &QuasiStatic, b: &QuasiStatic) -> f64 {
        forces(a).iter().zip(forces(b)).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max)
    }

    fn jump(a: &QuasiStatic, b: &QuasiStatic) -> bool {
        let load = op().load;
        jumped(&carrying(&a.left, load), &carrying(&b.left, load)) || jumped(&carrying(&a.right, load), &carrying(&b.right, load))
    }

    /// The equilibria at y near the solved `q` along the one unknown that selects
    /// between them, the traction ratio k = Fs/N of the flanging wheel's main point
    /// (the other points' ratios held at q's): the zeros of G(k) − k, where G(k) is
    /// the creep law's ratio at the point once the wheels carry their loads by (1)
    /// with k held ([`forces_with_ratios`]), over |k| ≤ 0.2 in steps of 0.005 (a
    /// twentieth of the solved ratios on the flank, about 0.1), on the side of q's ratio.
    /// Returns the zeros, interpolated, and q's own ratio.
    fn equilibria(pair: &WheelRailPair, q: &QuasiStatic) -> (Vec<f64>, f64) {
        let (op, options) = (op(), SearchOptions::default());
        let law = polach(&op);
        let mut creep = |e: &Ellipse, n: f64, c: &Creepage| law(e, n, c);
        let angle = |w: &LoadedWheel| w.main().map_or(0.0, |p| p.point.sin_angle);
        let side = if angle(&q.left) >= angle(&q.right) { 0 } else { 1 };
        let wheels = [&q.left, &q.right];
        let main = *wheels[side].main().unwrap();
        let solved_k = main.creep.fy / main.normal;
        let sign = if solved_k < 0.0 { -1.0 } else { 1.0 };
        let held: [Traction; 2] = [0, 1].map(|i| wheels[i].points.iter().map(|p| (p.point.wheel_y, p.creep.fy / p.normal)).collect());
        let mut zeros = Vec::new();
        let mut last: Option<(f64, f64)> = None;
        for i in 0..=40 {
            let k = sign * 0.005 * i as f64;
            let mut traction = held.clone();
            for (y, r) in traction[side].iter_mut() {
                if (*y - main.point.wheel_y).abs() < 3e-3 {
                    *r = k;
                }
            }
            let Ok(r) = forces_with_ratios(pair, &op, Rolling::Axle, &options, &traction, q.pose, &mut false, &mut creep) else {
                last = None;
                continue;
            };
            let p = [&r.left, &r.right][side].main().unwrap();
            let miss = p.creep.fy / p.normal - k;
            if let Some((k0, m0)) = last {
                if (m0 > 0.0) != (miss > 0.0) {
                    zeros.push(k0 - m0 * (k - k0) / (miss - m0));
                }
            }
            last = Some((k, miss));
        }
        (zeros, solved_k)
    }

    /// A fold between the solved rows a and b: at one of them the traction ratio of
    /// the flanging point has more than one equilibrium.
    fn fold(pair: &WheelRailPair, a: &QuasiStatic, b: &QuasiStatic) -> bool {
        let ends = [equilibria(pair, a), equilibria(pair, b)];
        eprintln!("fold candidate at {:.5}–{:.5} mm: equilibria {:?}, {:?}", a.pose.y * 1e3, b.pose.y * 1e3, ends[0], ends[1]);
        ends.iter().any(|(zeros, _)| zeros.len() > 1)
    }

    /// A fold found by refining: the interval of y [m] and the jump of a force there [N].
    type Fold = (f64, f64, f64);

    /// Solves every y of the grid, marching the constraint contact's start outwards
    /// from the centre as `railfmu contact` does; panics on a row without an
    /// equilibrium. With `refine`, between neighbouring rows without a jump, a force
    /// that changes by more than 5 kN is checked for continuity by halving the interval five times
    /// (following the half with the larger change): a continuous force's change
    /// shrinks with the interval (to 1/32 where it is smooth), a hidden jump's stays,
    /// and a jump that stays must be a fold of the equilibrium ([`fold`]).
    /// Returns the number of jumps, the largest change between rows otherwise, and
    /// the folds found by refining.
    fn grid(name: &str, pair: &WheelRailPair, ys: &[f64], refine: bool) -> (usize, f64, Vec<Fold>) {
        let mut order: Vec<usize> = (0..ys.len()).collect();
        order.sort_by(|&i, &j| ys[i].abs().total_cmp(&ys[j].abs()));
        let mut rows: Vec<Option<QuasiStatic>> = vec![None; ys.len()];
        let mut guess = None;
        for i in order {
            let q = solved(name, pair, ys[i], guess).unwrap_or_else(|e| panic!("{e}"));
            guess = Some(q.pose);
            rows[i] = Some(q);
        }
        let rows: Vec<QuasiStatic> = rows.into_iter().map(Option::unwrap).collect();
        let (mut jumps, mut steepest, mut folds) = (0, 0.0_f64, Vec::new());
        for (i, (a, b)) in rows.iter().zip(&rows[1..]).enumerate() {
            if jump(a, b) {
                jumps += 1;
                continue;
            }
            let first = change(a, b);
            steepest = steepest.max(first);
            if !refine || first < 5e3 {
                continue;
            }
            let (mut lo, mut hi) = ((ys[i], a.clone()), (ys[i + 1], b.clone()));
            let mut last = first;
            for _ in 0..5 {
                let y = 0.5 * (lo.0 + hi.0);
                // Off the grid too every row converges.
                let mid = solved(name, pair, y, Some(lo.1.pose)).unwrap_or_else(|e| panic!("off the grid: {e}"));
                if jump(&lo.1, &mid) || jump(&mid, &hi.1) {
                    last = 0.0; // the contact point jumps inside the interval after all
                    break;
                }
                if change(&lo.1, &mid) > change(&mid, &hi.1) {
                    hi = (y, mid);
                } else {
                    lo = (y, mid);
                }
                last = change(&lo.1, &hi.1);
            }
            if last >= 0.2 * first {
                assert!(
                    fold(pair, &lo.1, &hi.1),
                    "{name}: a force jumps by {last:.0} N of {first:.0} N between y = {} and {} without a jump of the contact point or a fold",
                    lo.0,
                    hi.0
                );
                folds.push((lo.0, hi.0, last));
            }
        }
        (jumps, steepest, folds)
    }

    #[test]
    fn loaded_equilibrium_at_every_displacement_continuous_between_jumps() {
        // A 0.05 mm grid over ±10 mm: 401 solves per pair, a second in release. A debug
        // build is some 30 times slower: it keeps the 0.05 mm step (the tolerance is
        // tied to it) over the flange root and flank of the left wheel only, 5–8 mm,
        // where the contact point jumps and the load is shared across the jumps.
        let step = 5e-5;
        let (lo, hi): (f64, f64) = if cfg!(debug_assertions) { (5e-3, 8e-3) } else { (-10e-3, 10e-3) };
        let ys: Vec<f64> = (0..=((hi - lo) / step).round() as usize).map(|i| lo + step * i as f64).collect();
        let s1002 = || crate::profile::builtin("S1002").unwrap();
        let uic60 = crate::profile::builtin("UIC60").unwrap();
        let setup = |inclination: f64| Setup { inclination, gauge: 1.435, gauge_height: 0.014, flange_back: 1.360, ..Setup::default() };
        let mut pairs = vec![
            ("S1002/UIC60 1:40".to_string(), WheelRailPair::symmetric(s1002(), &uic60, setup(0.025)).unwrap()),
            ("S1002/UIC60 1:20".to_string(), WheelRailPair::symmetric(s1002(), &uic60, setup(0.05)).unwrap()),
        ];
        // The EN 15302 reference wheels on rail SUIC519A (already inclined 1:20), the
        // gauge point 14 mm below the rail's origin as in its Δr benchmark (see the
        // table's E1 test), where ../shared is present; not part of the repository.
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/reference/profiles");
        if dir.join("SUIC519A.dat").is_file() && !cfg!(debug_assertions) {
            let rail = Profile::read(dir.join("SUIC519A.dat"), Some(Kind::Rail)).unwrap();
            for w in ["A", "B", "H", "I"] {
                let wheel = Profile::read(dir.join(format!("RUIC519{w}.dat")), Some(Kind::Wheel)).unwrap();
                let setup = Setup { inclination: 0.0, gauge_height: 0.014 + 0.4917e-3, ..setup(0.0) };
                pairs.push((format!("RUIC519{w}/SUIC519A"), WheelRailPair::symmetric(wheel, &rail, setup).unwrap()));
            }
        } else {
            eprintln!("note: EN 15302 pairs skipped (../shared absent, or a debug build)");
        }
        let results: Vec<(usize, f64, Vec<Fold>)> = std::thread::scope(|scope| {
            let handles: Vec<_> = pairs.iter().map(|(name, pair)| scope.spawn(|| grid(name, pair, &ys, false))).collect();
            handles.into_iter().map(|h| h.join().unwrap()).collect()
        });
        for ((name, _), (jumps, steepest, _)) in pairs.iter().zip(&results) {
            eprintln!("{name}: {} rows converged, {jumps} jumps, largest change between neighbours otherwise {steepest:.0} N", ys.len());
            // Steep on the flange (the wheelset rolls by milliradians per millimetre
            // there), but within a lateral stiffness of 10⁹ N/m over a step.
            assert!(*steepest < 1e9 * step, "{name}: a force changes by {steepest} N in {step} m without a jump");
            assert!(*jumps > 0 && *jumps < 60, "{name}: {jumps} jumps");
        }
    }

    /// Refining the grid finds where the forces jump without a contact point moving:
    /// S1002/UIC60 at 1:40 has two such places on the flank, each a fold of the
    /// creep–normal-force equilibrium (three traction ratios of the flank point at one
    /// end, two stable and an unstable one between): 6.3500–6.3516 mm (ratios 0.019,
    /// 0.068, 0.099 at 6.3500 mm; the solve's branch, 0.019, ends there, 24 kN of the
    /// flank's normal force) and 6.4938–6.4953 mm (15.5 kN). Any other jump of a force
    /// that stays as the interval shrinks fails the test. A debug build (CI) refines
    /// 6.0–6.6 mm only.
    #[test]
    fn loaded_forces_are_continuous_between_jumps_on_refinement_except_at_folds() {
        let wheel = crate::profile::builtin("S1002").unwrap();
        let rail = crate::profile::builtin("UIC60").unwrap();
        let setup = Setup { inclination: 0.025, gauge: 1.435, gauge_height: 0.014, flange_back: 1.360, ..Setup::default() };
        let pair = WheelRailPair::symmetric(wheel, &rail, setup).unwrap();
        let (lo, n) = if cfg!(debug_assertions) { (6e-3, 12) } else { (4e-3, 80) };
        let ys: Vec<f64> = (0..=n).map(|i| lo + 5e-5 * i as f64).collect();
        let (_, _, folds) = grid("S1002/UIC60 1:40", &pair, &ys, true);
        eprintln!("folds (from, to, jump of a force): {folds:?}");
        assert_eq!(folds.len(), 2, "{folds:?}");
        for ((a, b, jump), (near, size)) in folds.iter().zip([(6.35e-3, 2.4e4), (6.494e-3, 1.5e4)]) {
            assert!((a - near).abs() < 2e-6 && b - a < 2e-6 && (jump - size).abs() < 0.1 * size, "{folds:?}");
        }
    }

    /// Off the 0.05 mm grid: every row of a 5 µm grid over 4–8 mm converges for
    /// S1002/UIC60 at 1:40 and 1:20 (1602 solves, some 10 s in release: run with
    /// --ignored). The row that failed before, 6.295 mm at 1:40 (the bisection of the
    /// left wheel's height alternated across a jump), runs in CI below.
    #[test]
    #[ignore = "1602 solves; a release build takes about 10 s"]
    fn loaded_equilibrium_on_a_5_micrometre_grid() {
        let uic60 = crate::profile::builtin("UIC60").unwrap();
        for inclination in [0.025, 0.05] {
            let setup = Setup { inclination, gauge: 1.435, gauge_height: 0.014, flange_back: 1.360, ..Setup::default() };
            let pair = WheelRailPair::symmetric(crate::profile::builtin("S1002").unwrap(), &uic60, setup).unwrap();
            let name = format!("S1002/UIC60 at {inclination}");
            let mut guess = None;
            let failed: Vec<String> = (0..=800)
                .filter_map(|i| match solved(&name, &pair, 4e-3 + 5e-6 * i as f64, guess) {
                    Ok(q) => {
                        guess = Some(q.pose);
                        None
                    }
                    Err(e) => Some(e),
                })
                .collect();
            assert!(failed.is_empty(), "{failed:#?}");
        }
    }

    #[test]
    fn loaded_equilibrium_where_the_height_bisection_alternated() {
        let setup = Setup { inclination: 0.025, gauge: 1.435, gauge_height: 0.014, flange_back: 1.360, ..Setup::default() };
        let pair = WheelRailPair::symmetric(crate::profile::builtin("S1002").unwrap(), &crate::profile::builtin("UIC60").unwrap(), setup).unwrap();
        let q = solved("S1002/UIC60 1:40", &pair, 6.295e-3, None).unwrap();
        // The flank carries the left wheel: at 70° its normal force is near
        // Q/(cos δ + k sin δ) with the solved ratio.
        let main = q.left.main().unwrap();
        let k = main.creep.fy / main.normal;
        let expected = 50e3 / (main.point.cos_angle + k * main.point.sin_angle);
        assert!(main.point.sin_angle > 0.9 && (q.left.normal() - expected).abs() < 0.05 * expected, "{} vs {expected}", q.left.normal());
        // The Wheelset FMU's static start there (no creep forces) balances as well.
        let (pose, l, r) = loaded_pose(&pair, 6.295e-3, &op(), &SearchOptions::default()).unwrap();
        assert!(l.lowest().unwrap().gap < 0.0 && r.lowest().unwrap().gap < 0.0 && pose.roll > 0.0);
    }

    #[test]
    fn hertz_force_grows_with_the_three_halves_power() {
        let pair = pair();
        let (l, _) = wheelset_minima(&pair, &Pose::default(), &SearchOptions::default());
        let p = l.lowest().unwrap();
        let m = Material { young: 2.1e11, poisson: 0.28 };
        let (n1, e1) = hertz_normal(p, 1e-5, m, m);
        let (n2, _) = hertz_normal(p, 2e-5, m, m);
        assert!((n2 / n1 - 2f64.powf(1.5)).abs() < 1e-9);
        assert!((e1.approach - 1e-5).abs() < 1e-12);
    }
}
