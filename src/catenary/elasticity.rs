//! The static elasticity of a catenary: how far the contact wire rises under a
//! constant upward force at each point of a span (the classic elasticity curve of
//! overhead lines, measured with 100 N at 0.5 m intervals), and its non-uniformity
//! factor u = (e_max − e_min)/(e_max + e_min). A soft mid-span and a stiff support
//! give the curve its hump; a uniform line (small u) lets a pantograph run at a more
//! even contact force (Kiessling, Puschmann, Schmieder & Schneider, *Contact Lines
//! for Electric Railways*, 3rd ed. 2018, on elasticity and its uniformity).
//!
//! Each point is the nonlinear static equilibrium of the mesh (tension-only droppers
//! exact, so a dropper that the force unloads completely goes slack) under the force
//! added to the weight, from the form-found static state ([`statics::solve`]).

use super::mesh::Mesh;
use super::statics;

/// The force of the classic elasticity curve [N].
pub const FORCE: f64 = 100.0;
/// Its spacing [m].
pub const INTERVAL: f64 = 0.5;

/// An elasticity curve along a stretch of the contact wire.
#[derive(Clone, Debug, PartialEq)]
pub struct Elasticity {
    /// Positions along the line [m].
    pub x: Vec<f64>,
    /// Static uplift of the contact wire at each, under [`FORCE`] there [m].
    pub uplift: Vec<f64>,
    /// The force [N].
    pub force: f64,
}

impl Elasticity {
    /// Uplift per newton at each point [m/N].
    pub fn per_newton(&self) -> impl Iterator<Item = f64> + '_ {
        self.uplift.iter().map(move |u| u / self.force)
    }

    /// Least and largest uplift per newton [m/N].
    pub fn range(&self) -> (f64, f64) {
        self.per_newton().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), e| (lo.min(e), hi.max(e)))
    }

    /// The non-uniformity factor (e_max − e_min)/(e_max + e_min) [–].
    pub fn non_uniformity(&self) -> f64 {
        let (lo, hi) = self.range();
        (hi - lo) / (hi + lo)
    }

    /// Mean uplift per newton over the points [m/N].
    pub fn mean(&self) -> f64 {
        self.per_newton().sum::<f64>() / self.uplift.len() as f64
    }
}

/// The points from `a` to `b` (inclusive) at `interval`; `b` is added where the
/// stretch is not a whole number of intervals.
pub fn stations(a: f64, b: f64, interval: f64) -> Vec<f64> {
    let n = ((b - a) / interval + 1e-9).floor() as usize;
    let mut x: Vec<f64> = (0..=n).map(|k| a + k as f64 * interval).collect();
    if b - x[n] > 1e-9 {
        x.push(b);
    }
    x
}

/// The static uplift of wire `wire` of `mesh` at each of `xs` under an upward point
/// force `force` [N] there, from its static state `q_static`.
pub fn uplift_curve(mesh: &Mesh, q_static: &[f64], wire: usize, xs: &[f64], force: f64) -> Result<Elasticity, String> {
    let height = |q: &[f64], shape: &[(usize, f64); 4]| shape.iter().map(|&(i, s)| s * q[i]).sum::<f64>();
    let mut uplift = Vec::with_capacity(xs.len());
    let mut load = vec![0.0; mesh.ndof()];
    for &x in xs {
        let shape = mesh.vertical_shape(wire, x).ok_or_else(|| format!("elasticity: x = {x} m is not on the wire"))?;
        for &(i, s) in &shape {
            load[i] = force * s;
        }
        let eq = statics::solve(mesh, q_static, &load, &[]).map_err(|e| format!("elasticity at x = {x} m: {e}"))?;
        uplift.push(height(&eq.q, &shape) - height(q_static, &shape));
        for &(i, _) in &shape {
            load[i] = 0.0;
        }
    }
    Ok(Elasticity { x: xs.to_vec(), uplift, force })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::catenary::ancf::Section;

    /// A pinned wire of tension T and bending stiffness EI under a point force P at
    /// `a`: it rises there by P/T·(a(L−a)/L − sinh(μ(L−a))·sinh(μa)/(μ·sinh(μL))),
    /// μ = √(T/EI) (Timoshenko & Gere, *Theory of Elastic Stability*, 2nd ed.,
    /// beam-column in tension under a lateral point load). The first term is the taut
    /// string's P·a(L−a)/(T·L); bending takes off at most P/(2Tμ).
    #[test]
    fn a_single_wire_matches_the_closed_form() {
        let (len, t, p) = (20.0, 2.0e4, FORCE);
        // A low EA keeps the geometric stiffening (ΔT ≈ EA·(2w/L)²/2, w ≈ 25 mm)
        // below 1e-4 of T.
        for ei in [195.0, 1e-2] {
            let sec = Section { mass_per_length: 1.35, ea: 2.0e5, ei };
            let mesh = Mesh::single_wire(0.0, len, 0.0, 160, sec, t);
            let xs = stations(0.0, len, INTERVAL);
            assert_eq!(xs.len(), 41);
            let curve = uplift_curve(&mesh, &mesh.initial, 0, &xs, p).unwrap();
            let mu = (t / ei).sqrt();
            let peak = p * len / (4.0 * t);
            let mut worst = 0.0f64;
            for (&a, &w) in xs.iter().zip(&curve.uplift) {
                let string = p * a * (len - a) / (t * len);
                let beam = p / t * (a * (len - a) / len - ((mu * (len - a)).sinh() * (mu * a).sinh()) / (mu * (mu * len).sinh()));
                let beam = if beam.is_finite() { beam } else { string - p / (2.0 * t * mu) };
                worst = worst.max((w - beam).abs());
                // Below the string by at most the bending's P/(2Tμ), up to the mesh's error.
                assert!(w <= string + 1e-9 && string - w <= p / (2.0 * t * mu) + 2e-3 * peak, "EI {ei}, x {a}: {w} vs string {string}");
            }
            eprintln!("EI {ei}: worst error {worst:.2e} m of {peak:.4} m");
            assert!(worst < 2e-3 * peak, "EI {ei}: worst error {worst} m");
            // The string's curve: 0 at the anchors, largest mid-span, u = 1.
            assert!(curve.uplift[0].abs() < 1e-12 && curve.uplift[40].abs() < 1e-12);
            assert!((curve.non_uniformity() - 1.0).abs() < 1e-9);
        }
    }

    #[test]
    fn stations_cover_the_stretch() {
        assert_eq!(stations(10.0, 11.0, 0.5), vec![10.0, 10.5, 11.0]);
        assert_eq!(stations(0.0, 1.2, 0.5), vec![0.0, 0.5, 1.0, 1.2]);
        let e = Elasticity { x: vec![0.0, 1.0, 2.0], uplift: vec![2.0, 6.0, 4.0], force: 2.0 };
        assert_eq!(e.range(), (1.0, 3.0));
        assert_eq!(e.non_uniformity(), 0.5);
        assert_eq!(e.mean(), 2.0);
    }
}

#[cfg(test)]
mod dropper_tests {
    use super::*;
    use crate::catenary::design::en50318_2018_simple_catenary;
    use crate::catenary::dynamics::{Catenary, Options};

    /// Droppers that do not go slack (`"slack": false`): the same static state as
    /// wire droppers (all are taut at rest), but under a pull larger than their
    /// static forces the nearest ones push (negative force) instead of going slack,
    /// and the line is stiffer.
    #[test]
    fn rod_droppers_push_where_wire_droppers_go_slack() {
        let mut uplifts = Vec::new();
        for slack in [true, false] {
            let mut d = en50318_2018_simple_catenary();
            d.set_span_count(2).unwrap();
            d.evaluated_spans = 0..2;
            d.dropper_slack = slack;
            let cat = Catenary::new(&d, Options::default()).unwrap();
            let (mesh, q) = (cat.mesh(), &cat.static_state().q);
            let x = 55.0 + 27.5;
            let shape = mesh.vertical_shape(0, x).unwrap();
            let mut load = vec![0.0; mesh.ndof()];
            for &(i, s) in &shape {
                load[i] = 600.0 * s;
            }
            let eq = statics::solve(mesh, q, &load, &[]).unwrap();
            let least = (0..mesh.droppers.len()).map(|i| mesh.dropper_tension(i, &eq.q)).fold(f64::INFINITY, f64::min);
            eprintln!("slack {slack}: least dropper force {least:.1} N");
            assert!(if slack { least == 0.0 } else { least < -10.0 }, "slack {slack}: {least}");
            uplifts.push(shape.iter().map(|&(i, s)| s * (eq.q[i] - q[i])).sum::<f64>());
            assert!(cat.static_dropper_forces().iter().all(|&f| f > 0.0));
        }
        assert!(uplifts[1] < uplifts[0], "{uplifts:?}");
    }
}
