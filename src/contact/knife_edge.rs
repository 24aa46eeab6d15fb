//! Contact geometry of a conical wheelset on knife-edge rails (Shabana Section 1.3,
//! Chapter 6; Wickens). Each rail touches its wheel in one point at the lateral
//! semi-distance e from the track centreline; the treads are cones of conicity
//! γ = tan δ₀ and radius r0 at e. A lateral shift y rolls the wheelset, and the roll
//! moves the contact points across the treads; both contact conditions together give,
//! to first order in y (the constraint solved for roll and centre height),
//!   φ = γ y/(e − r0 γ),   r_L,R = r0 ± γ e y/(e − r0 γ),
//! i.e. Δr = 2γy at zero roll and an effective conicity γe/(e − r0γ) at the
//! equilibrium roll. The contact normals tilt by the cone angle plus the roll, which
//! yields the gravitational stiffness.

/// Where and how one wheel touches its rail.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WheelContact {
    /// Rolling radius [m].
    pub radius: f64,
    /// Sine and cosine of the contact angle in the track frame, positive when the
    /// normal force on the wheel points towards the track centre.
    pub sin_angle: f64,
    pub cos_angle: f64,
}

/// The contact geometry of both wheels for a given lateral displacement.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConicalKnifeEdge {
    pub conicity: f64,
    pub radius: f64,
    pub semi_distance: f64,
    /// sin and cos of the cone angle δ0 = atan γ.
    sin_d0: f64,
    cos_d0: f64,
    /// Roll per lateral displacement γ/(e − r0γ) and effective conicity γe/(e − r0γ).
    roll_coefficient: f64,
    effective_conicity: f64,
}

/// Result of a contact evaluation.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WheelsetContact {
    pub left: WheelContact,
    pub right: WheelContact,
    /// Sine and cosine of the roll angle of the wheelset relative to the track plane.
    pub sin_roll: f64,
    pub cos_roll: f64,
    /// dφ/dy [rad/m], to turn lateral velocity into roll rate.
    pub roll_per_y: f64,
}

impl ConicalKnifeEdge {
    pub fn new(conicity: f64, radius: f64, semi_distance: f64) -> Self {
        let d0 = conicity.atan();
        let lever = semi_distance - radius * conicity;
        ConicalKnifeEdge {
            conicity,
            radius,
            semi_distance,
            sin_d0: d0.sin(),
            cos_d0: d0.cos(),
            roll_coefficient: conicity / lever,
            effective_conicity: conicity * semi_distance / lever,
        }
    }

    /// Contact at lateral displacement `y` of the wheelset relative to the rails
    /// (positive to the left). `None` when the roll would be undefined (|γy| ≥ e).
    pub fn evaluate(&self, y: f64) -> Option<WheelsetContact> {
        let sin_roll = self.roll_coefficient * y;
        if !(sin_roll.abs() < 1.0) {
            return None;
        }
        let cos_roll = (1.0 - sin_roll * sin_roll).sqrt();
        let (s0, c0) = (self.sin_d0, self.cos_d0);
        // δ_L = δ0 + φ, δ_R = δ0 − φ (angle sums, no further trigonometric calls).
        let left = WheelContact {
            radius: self.radius + self.effective_conicity * y,
            sin_angle: s0 * cos_roll + c0 * sin_roll,
            cos_angle: c0 * cos_roll - s0 * sin_roll,
        };
        let right = WheelContact {
            radius: self.radius - self.effective_conicity * y,
            sin_angle: s0 * cos_roll - c0 * sin_roll,
            cos_angle: c0 * cos_roll + s0 * sin_roll,
        };
        Some(WheelsetContact { left, right, sin_roll, cos_roll, roll_per_y: self.roll_coefficient / cos_roll })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Solves the exact contact conditions of both cones on their knife edges for the
    /// roll φ and the centre height z: the rail edge (±e, 0) lies on the cone surface
    /// ρ(η) = r0 + γ(e − |η|) of the rolled, shifted wheelset (Newton, 2 unknowns).
    fn exact(c: &ConicalKnifeEdge, y: f64) -> (f64, f64, f64) {
        let (g, e, r0) = (c.conicity, c.semi_distance, c.radius);
        let residual = |phi: f64, z: f64| {
            let side = |s: f64| {
                let (dy, dz) = (s * e - y, -z);
                let eta = dy * phi.cos() + dz * phi.sin();
                let zeta = -dy * phi.sin() + dz * phi.cos();
                (-zeta - (r0 + g * (e - eta.abs())), r0 + g * (e - eta.abs()))
            };
            let ((fl, rl), (fr, rr)) = (side(1.0), side(-1.0));
            (fl, fr, rl, rr)
        };
        let (mut phi, mut z) = (0.0, r0);
        for _ in 0..50 {
            let (f1, f2, _, _) = residual(phi, z);
            let h = 1e-9;
            let (a1, a2, _, _) = residual(phi + h, z);
            let (b1, b2, _, _) = residual(phi, z + h);
            let (j11, j21, j12, j22) = ((a1 - f1) / h, (a2 - f2) / h, (b1 - f1) / h, (b2 - f2) / h);
            let det = j11 * j22 - j12 * j21;
            phi -= (f1 * j22 - f2 * j12) / det;
            z -= (j11 * f2 - j21 * f1) / det;
        }
        let (_, _, rl, rr) = residual(phi, z);
        (phi, rl, rr)
    }

    #[test]
    fn first_order_geometry_matches_the_exact_contact_conditions() {
        for gamma in [0.05, 0.2] {
            let c = ConicalKnifeEdge::new(gamma, 0.46, 0.75);
            for y in [1e-4, -2e-4] {
                let w = c.evaluate(y).unwrap();
                let (phi, rl, rr) = exact(&c, y);
                // Errors are of second order in y: relative 1e-5 at 0.1 mm.
                assert!((w.sin_roll.asin() - phi).abs() < 1e-5 * phi.abs(), "γ={gamma} y={y}: φ {} vs {phi}", w.sin_roll.asin());
                assert!(((w.left.radius - w.right.radius) - (rl - rr)).abs() < 1e-5 * (rl - rr).abs());
            }
        }
    }

    #[test]
    fn contact_angles_are_cone_angle_plus_and_minus_roll() {
        let c = ConicalKnifeEdge::new(0.05, 0.46, 0.75);
        for y in [-0.008, -0.001, 0.0, 0.003, 0.01] {
            let w = c.evaluate(y).unwrap();
            let (dl, dr) = (w.left.sin_angle.asin(), w.right.sin_angle.asin());
            assert!((dl + dr - 2.0 * 0.05f64.atan()).abs() < 1e-12);
            assert!((dl - dr - 2.0 * w.sin_roll.asin()).abs() < 1e-12);
            assert!((w.left.sin_angle.powi(2) + w.left.cos_angle.powi(2) - 1.0).abs() < 1e-15);
        }
        assert!(c.evaluate(20.0).is_none());
    }
}
