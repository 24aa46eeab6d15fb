//! Curving quantities of a canted curve (Shabana Section 1.5): balance speed, cant
//! deficiency and uncompensated lateral acceleration. Signs follow the layout: the
//! curvature κ is positive for a left-hand curve and the superelevation h is the height
//! of the right rail over the left; the results are stated in the direction of the
//! curve, so a train above the balance speed has a positive cant deficiency and a
//! positive uncompensated acceleration on curves of either hand.

use crate::constants::GRAVITY;

/// The side the curve turns to: +1 left, −1 right; on tangent track the side the
/// superelevation would balance (+1 for none).
fn hand(curvature: f64, superelevation: f64) -> f64 {
    if curvature != 0.0 {
        curvature.signum()
    } else if superelevation != 0.0 {
        superelevation.signum()
    } else {
        1.0
    }
}

/// Balance speed V_b = √(g R h / G) [m/s], at which gravity in the plane of the
/// rails balances the centrifugal force; zero where no speed balances (tangent
/// track, or cant against the curve).
pub fn balance_speed(curvature: f64, superelevation: f64, rail_distance: f64) -> f64 {
    if curvature * superelevation > 0.0 {
        (GRAVITY * superelevation / (curvature * rail_distance)).sqrt()
    } else {
        0.0
    }
}

/// Cant deficiency h_d = G V²/(g R) − h [m], in the direction of the curve (negative:
/// cant excess).
pub fn cant_deficiency(speed: f64, curvature: f64, superelevation: f64, rail_distance: f64) -> f64 {
    hand(curvature, superelevation) * (rail_distance * speed * speed * curvature / GRAVITY - superelevation)
}

/// Uncompensated lateral acceleration in the plane of the rails,
/// a = V²/R·cos θ − g·sin θ with sin θ = h/G [m/s²], in the direction of the curve;
/// to first order V²/R − g h/G = g h_d/G.
pub fn uncompensated_acceleration(speed: f64, curvature: f64, superelevation: f64, rail_distance: f64) -> f64 {
    let sin_cant = superelevation / rail_distance;
    let cos_cant = (1.0 - sin_cant * sin_cant).sqrt();
    hand(curvature, superelevation) * (speed * speed * curvature * cos_cant - GRAVITY * sin_cant)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn balance_speed_of_the_reference_curve() {
        // R = 1200 m, h = 150 mm, G = 1.5 m: V_b = √(9.80665·1200·0.1) = 34.30 m/s.
        let vb = balance_speed(1.0 / 1200.0, 0.15, 1.5);
        assert!((vb - (GRAVITY * 120.0).sqrt()).abs() < 1e-12 && (vb - 34.30).abs() < 0.01);
        // Mirrored curve, same speed; cant against the curve or tangent: none.
        assert_eq!(balance_speed(-1.0 / 1200.0, -0.15, 1.5), vb);
        assert_eq!(balance_speed(-1.0 / 1200.0, 0.15, 1.5), 0.0);
        assert_eq!(balance_speed(0.0, 0.0, 1.5), 0.0);
        assert!(cant_deficiency(vb, 1.0 / 1200.0, 0.15, 1.5).abs() < 1e-12);
        // In the plane of the rails the industry balance speed leaves the second-order
        // remainder g sin θ (cos θ − 1).
        let (st, ct) = (0.1, (1.0f64 - 0.01).sqrt());
        assert!((uncompensated_acceleration(vb, 1.0 / 1200.0, 0.15, 1.5) - GRAVITY * st * (ct - 1.0)).abs() < 1e-12);
    }

    #[test]
    fn deficiency_and_acceleration_above_and_below_balance() {
        let (k, h, g) = (1.0 / 1200.0, 0.15, 1.5);
        // 200 km/h on the reference curve: h_d = 1.5·55.56²/(9.80665·1200) − 0.15.
        let v = 200.0 / 3.6;
        let hd = g * v * v / (GRAVITY * 1200.0) - h;
        assert!((cant_deficiency(v, k, h, g) - hd).abs() < 1e-12);
        assert!((cant_deficiency(v, -k, -h, g) - hd).abs() < 1e-12, "right-hand curves read the same");
        // a ≈ g h_d / G to first order in the cant angle.
        let a = uncompensated_acceleration(v, k, h, g);
        assert!((a - GRAVITY * hd / g).abs() < 0.01 * a, "{a}");
        assert!(cant_deficiency(10.0, k, h, g) < 0.0, "cant excess at low speed");
        assert!((cant_deficiency(10.0, 0.0, 0.1, g) + 0.1).abs() < 1e-15, "cant on tangent track is excess");
    }
}
