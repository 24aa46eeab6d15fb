//! The single-wheelset model as a configuration of the engine: one wheelset under a
//! frame guided along the track centreline at the prescribed speed (Shabana,
//! Sections 1.3–1.5; Wickens 1965), joined by the primary suspension, two axlebox
//! spring–dampers at ±b. The frame's weight and centrifugal force reach the axle
//! quasi-statically (its share m_f = W_frame/g, see [`Carried`]), as in
//! [`crate::dynamics::wheelset`]; the wheelset's own inertia is the engine's exact
//! one in the moving track frame.
//!
//! Coordinates: the wheelset's y, spin θ and yaw ψ (and z, φ on the elastic contact);
//! the frame has none. The state in [`crate::dynamics::wheelset`]'s layout maps onto
//! the engine's by [`Layout`].
//!
//! Where the two differ (the tests below measure each; the engine's is the better
//! physics in every case):
//! - the constraint contact's vertical inertia: the Wheelset's vertical equation is
//!   quasi-static, the engine's carries m z̈, z̈ = z′ÿ + z″ẏ² of the contact geometry
//!   (first order: near the flange root of S1002/UIC60 the wheel loads differ by up
//!   to 5 % at ẏ = 0.05 m/s, and ÿ by up to 4 %); the frame's share stays
//!   quasi-static in both;
//! - on a canted curve the track frame turns at Vκ cos θ about its normal (the
//!   Wheelset takes Vκ): the curving creepage is smaller by cos θ;
//! - terms of second order in the small displacements: the yaw spring's sin ψ cos ψ,
//!   roll about the yawed axis, the spin–yaw coupling I_y sin φ of the inertia, the
//!   exact gyroscopic moments (below 10⁻³ of the accelerations in the tests);
//! - the engine's wheelset is a spinning rigid body: with I_x ≠ I_z its inertia would
//!   turn with the spin angle θ; the Wheelset's I_x (roll) and I_z (yaw) may differ.
//!   θ stays zero here ([`Layout::engine`]), so the inertia is the Wheelset's as long
//!   as θ is not integrated;
//! - irregularities: the Wheelset applies the cross level as cant (its gravity tilts,
//!   the frame's load included) and ignores the vertical profile; the engine rolls and
//!   lifts the rails (vertical included, with the inertia above), from the smooth
//!   samples of [`crate::track::irregularity::Irregularities::sample_smooth`].

use super::body::{Body, Role, PITCH, ROLL, Y, YAW, Z};
use super::element::{Element, Kind, SpringDamper, WheelRail};
use super::vehicle::{Carried, Coordinate, Vehicle};
use crate::dynamics::wheelset::{self as ws, ContactModel, Params, State};
use nalgebra::{DVector, Matrix3, Vector3};

/// Index of the frame and of the wheelset among the bodies.
pub const FRAME: usize = 0;
pub const WHEELSET: usize = 1;

/// The engine's vehicle of the single-wheelset model with parameters `p`.
pub fn vehicle(p: &Params) -> Result<Vehicle, String> {
    let r0 = p.contact.radius();
    let frame_mass = p.frame_load / p.gravity;
    // The frame runs on the centreline (its loads act at the axle: no roll moment from
    // the height of its centre of gravity); its inertia plays no part.
    let frame = Body { name: "frame".into(), role: Role::Bogie, mass: frame_mass, inertia: Matrix3::identity(), x: 0.0, height: 0.0 };
    let wheelset = Body {
        name: "wheelset".into(),
        role: Role::Wheelset,
        mass: p.mass,
        inertia: Matrix3::from_diagonal(&Vector3::new(p.ixx, p.iyy, p.izz)),
        x: 0.0,
        height: r0,
    };
    // Axlebox springs and dampers: longitudinal k_x, c_x and lateral k_y, c_y at ±b,
    // none vertically (the frame's load is carried).
    let axlebox = |name: &str, side: f64| Element {
        name: name.into(),
        a: FRAME,
        b: WHEELSET,
        kind: Kind::SpringDamper(SpringDamper {
            arm_a: Vector3::new(0.0, side * p.semi_spacing, r0),
            arm_b: Vector3::new(0.0, side * p.semi_spacing, 0.0),
            stiffness: Vector3::new(p.kx, p.ky, 0.0),
            damping: Vector3::new(p.cx, p.cy, 0.0),
            preload: Vector3::zeros(),
        }),
    };
    let mut contact = WheelRail::new(WHEELSET, p.contact.clone(), p.creep.clone(), p.mu, p.irregularities.clone(), p.rail_distance)?;
    contact.set_static_load(0.5 * (p.frame_load + p.mass * p.gravity))?;
    let elements = vec![axlebox("primary.left", 1.0), axlebox("primary.right", -1.0)];
    let mut v = Vehicle::new("wheelset".into(), vec![frame, wheelset], elements, vec![contact], None, p.track.clone(), p.gravity)?;
    v.guide(FRAME);
    v.carried.push(Carried { body: FRAME, to: WHEELSET });
    Ok(v)
}

/// Where each state of [`crate::dynamics::wheelset`]'s layout lies in the engine's.
#[derive(Clone, Copy, Debug)]
pub struct Layout {
    /// Indices into p of y, θ, ψ and, on the elastic contact, z and φ.
    y: usize,
    spin: usize,
    yaw: usize,
    z: Option<usize>,
    roll: Option<usize>,
    n: usize,
    /// The search's pose z of the engine's z = 0 (elastic contact).
    pose_z: f64,
}

impl Layout {
    pub fn of(v: &Vehicle) -> Self {
        let c = v.coordinates(WHEELSET);
        let free = |i: usize| match c[i] {
            Coordinate::Free(k) => Some(k),
            _ => None,
        };
        let pose_z = v.wheelsets[0].nominal_pose_z();
        Layout { y: free(Y).unwrap(), spin: free(PITCH).unwrap(), yaw: free(YAW).unwrap(), z: free(Z), roll: free(ROLL), n: v.n_free(), pose_z }
    }

    /// The engine's state of the Wheelset's x. The spin angle θ is zero (an
    /// axisymmetric wheelset's equations do not depend on it). The Wheelset's Ω is
    /// the engine's θ̇, the spin relative to the track frame: in a canted curve the
    /// frame itself turns about the axle at V w·ŷ′ and the centre, r0 above the
    /// rails, runs at V (1 + r0 w·ŷ), both of which the Wheelset leaves out; the
    /// creepages are the same (pure rolling is Ω = V/r0 in both).
    pub fn engine(&self, x: &State) -> DVector<f64> {
        let n = self.n;
        let mut e = DVector::zeros(2 * n + 1);
        for (k, (q, qd)) in [(self.y, (ws::Y, ws::VY)), (self.yaw, (ws::YAW, ws::YAW_RATE))] {
            (e[k], e[n + k]) = (x[q], x[qd]);
        }
        e[n + self.spin] = x[ws::OMEGA];
        if let (Some(z), Some(roll)) = (self.z, self.roll) {
            (e[z], e[n + z]) = (x[ws::Z] - self.pose_z, x[ws::VZ]);
            (e[roll], e[n + roll]) = (x[ws::ROLL], x[ws::VROLL]);
        }
        e[2 * n] = x[ws::S];
        e
    }

    /// The Wheelset's state of the engine's state e, or its derivative of the
    /// engine's derivative (`rate`: z without its offset).
    pub fn wheelset(&self, e: &DVector<f64>, rate: bool) -> State {
        let n = self.n;
        let mut x = State::zeros();
        for (k, (q, qd)) in [(self.y, (ws::Y, ws::VY)), (self.yaw, (ws::YAW, ws::YAW_RATE))] {
            (x[q], x[qd]) = (e[k], e[n + k]);
        }
        x[ws::OMEGA] = e[n + self.spin];
        if let (Some(z), Some(roll)) = (self.z, self.roll) {
            (x[ws::Z], x[ws::VZ]) = (e[z] + if rate { 0.0 } else { self.pose_z }, e[n + z]);
            (x[ws::ROLL], x[ws::VROLL]) = (e[roll], e[n + roll]);
        }
        x[ws::S] = e[2 * n];
        x
    }
}

/// The engine's inputs of the Wheelset's: the alignment input shifts the rails.
pub fn inputs(u: &ws::Inputs) -> super::Inputs {
    let mut i = super::Inputs::rolling(u.speed, 1);
    i.torques[0] = u.torque;
    i.rails[0][0] = u.alignment;
    i
}

/// Whether the contact is the elastic one (ten states in the Wheelset's layout).
pub fn is_elastic(p: &Params) -> bool {
    matches!(p.contact, ContactModel::Elastic(_))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::hertz::Material;
    use crate::contact::knife_edge::ConicalKnifeEdge;
    use crate::contact::Setup;
    use crate::creep::Law;
    use crate::dynamics::wheelset::{CreepModel, ProfileContact, Wheelset};
    use crate::track::{Track, TrackLocal};

    const STEEL: Material = Material { young: 2.1e11, poisson: 0.28 };

    fn params(contact: ContactModel, creep: CreepModel, track: Track) -> Params {
        Params {
            contact,
            mass: 1813.0,
            ixx: 1120.0,
            iyy: 112.0,
            izz: 1120.0,
            frame_load: 91_307.0,
            kx: 8.0e5,
            ky: 3.0e5,
            cx: 2.0e3,
            cy: 4.0e3,
            semi_spacing: 1.0,
            creep,
            mu: 0.36,
            track,
            irregularities: None,
            rail_distance: 1.5,
            gravity: 9.81,
        }
    }

    /// S1002 on UIC60 1:40: the contact table over ±9 mm.
    fn profiles() -> std::sync::Arc<ProfileContact> {
        let wheel = crate::profile::builtin("S1002").unwrap();
        let rail = crate::profile::builtin("UIC60").unwrap();
        std::sync::Arc::new(ProfileContact::build(wheel, &rail, Setup::default(), 0.009, STEEL).unwrap())
    }

    /// A reproducible pseudo-random number in [−1, 1).
    fn noise(seed: &mut u64) -> f64 {
        *seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((*seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }

    const SPEED: f64 = 30.0;

    /// Random states within a few mm and mrad of the centred wheelset, with rates
    /// of a hunting wheelset: the Wheelset's and the engine's derivatives and forces.
    fn pairs(p: &Params, states: usize, y_range: f64) -> Vec<(State, State, State, ws::WheelsetForces, super::super::Evaluation)> {
        let v = vehicle(p).unwrap();
        let layout = Layout::of(&v);
        let u = ws::Inputs { speed: SPEED, torque: 0.0, alignment: 0.0 };
        let old = Wheelset::new(p, u);
        let mut seed = 7;
        (0..states)
            .map(|_| {
                let mut x = State::zeros();
                x[ws::Y] = y_range * noise(&mut seed);
                x[ws::VY] = 0.05 * noise(&mut seed);
                x[ws::YAW] = 3e-3 * noise(&mut seed);
                x[ws::YAW_RATE] = 0.05 * noise(&mut seed);
                x[ws::OMEGA] = SPEED / p.contact.radius() * (1.0 + 1e-3 * noise(&mut seed));
                x[ws::S] = 50.0 + 10.0 * noise(&mut seed);
                if is_elastic(p) {
                    // Near the loaded pose of the constraint contact.
                    let c = v.wheelsets[0].constraint(x[ws::Y], 0.0, x[ws::S], SPEED, &[0.0; 3]).unwrap();
                    x[ws::Z] = c.z + layout.pose_z - v.wheelsets[0].approach() + 2e-5 * noise(&mut seed);
                    x[ws::ROLL] = c.roll + 2e-5 * noise(&mut seed);
                    x[ws::VZ] = 1e-3 * noise(&mut seed);
                    x[ws::VROLL] = 1e-3 * noise(&mut seed);
                }
                let (dx_old, f_old) = old.evaluate(&x).unwrap();
                let xe = layout.engine(&x);
                let e = v.evaluate(&xe, &inputs(&u)).unwrap();
                assert!((layout.wheelset(&xe, false) - x).norm() <= 1e-12 * x.norm());
                (x, dx_old, layout.wheelset(&e.dx, true), f_old, e)
            })
            .collect()
    }

    fn conical(track: Track) -> Params {
        let creep = CreepModel::new(Law::Linear, 8.2e10, 0.28, Some((6e-3, 4e-3)));
        params(ContactModel::Conical(ConicalKnifeEdge::new(0.05, 0.46, 0.75)), creep, track)
    }

    fn tangent() -> Track {
        Track::Uniform(TrackLocal::uniform(0.0, 0.0, 1.5))
    }

    /// The engine's single wheelset reproduces dynamics::wheelset's equations where
    /// those are exact: the lateral equation (same suspension, gravity, frame load
    /// and inertia) and the contact forces agree, and so do the yaw and spin
    /// accelerations up to the terms of second order in the small displacements
    /// (yaw spring sin ψ cos ψ against ψ, the roll–spin coupling of the inertia
    /// I_y sin φ, the gyroscopic moments of the yawed axle) that the Wheelset drops.
    /// The one first-order difference is the constraint contact's vertical inertia:
    /// the Wheelset's vertical equation is quasi-static, the engine's carries m z̈
    /// with z̈ = z′ÿ + z″ẏ², which the normal forces take up: the sum of the
    /// vertical wheel forces differs by exactly m z̈, and their lateral share by
    /// m Δÿ (the lateral equation is otherwise the same).
    #[test]
    fn engine_reproduces_the_single_wheelset() {
        let w = 91_307.0 + 1813.0 * 9.81;
        let polach = CreepModel::new(Law::parse("polach").unwrap(), STEEL.shear_modulus(), 0.28, None);
        let linear = CreepModel::new(Law::Linear, STEEL.shear_modulus(), 0.28, None);
        let pc = profiles();
        let cases = [
            ("conical, tangent", conical(tangent()), 5e-3),
            ("conical, curve without cant", conical(Track::Uniform(TrackLocal::uniform(1.0 / 600.0, 0.0, 1.5))), 5e-3),
            ("conical, cant without curve", conical(Track::Uniform(TrackLocal::uniform(0.0, 0.12, 1.5))), 5e-3),
            ("S1002/UIC60 CCF, Polach", params(ContactModel::Table(pc.clone()), polach, tangent()), 7e-3),
            // The online search (the ECF table's points are the search's, and its
            // build would dominate the test's time).
            ("S1002/UIC60 ECF", params(ContactModel::Elastic(pc), linear, tangent()), 5e-3),
        ];
        for (name, p, range) in cases {
            let elastic = is_elastic(&p);
            for (x, old, new, f, e) in pairs(&p, 12, range) {
                let c = &e.contacts[0];
                let at = format!("{name} at y = {:.2} mm, ẏ = {:.3} m/s, ψ = {:.2} mrad", x[ws::Y] * 1e3, x[ws::VY], x[ws::YAW] * 1e3);
                let dq = c.left.vertical + c.right.vertical - f.left.vertical - f.right.vertical;
                let inertia = if elastic { 0.0 } else { p.mass * e.qdd[WHEELSET][Z] };
                assert!((dq - inertia).abs() < 1e-6 * w + 1e-4 * inertia.abs(), "{at}: ΔQ = {dq} N, m z̈ = {inertia} N");
                let dy = c.left.lateral + c.right.lateral - f.left.lateral - f.right.lateral;
                let m_dy = p.mass * (new[ws::VY] - old[ws::VY]);
                assert!((dy - m_dy).abs() < 1e-6 * w + 1e-4 * dy.abs(), "{at}: ΔY = {dy} N, m Δÿ = {m_dy} N");
                if elastic {
                    // z, φ are degrees of freedom of both: the same Hertz forces. The
                    // engine's roll is about the yawed axis R_z x̂, the Wheelset's about
                    // the track's x: the axle's creep moment (~ r0 F_x) projects by ψ.
                    assert!((new[ws::VZ] - old[ws::VZ]).abs() < 1e-6 * (1.0 + old[ws::VZ].abs()), "{at}: z̈");
                    assert!((new[ws::VROLL] - old[ws::VROLL]).abs() < 3e-3 * (1.0 + old[ws::VROLL].abs()), "{at}: φ̈ {} vs {}", new[ws::VROLL], old[ws::VROLL]);
                }
                if inertia.abs() < 1e-4 * w {
                    assert!(dy.abs() < 1e-4 * w, "{at}: ΔY = {dy} N");
                    for (i, what) in [(ws::VY, "ÿ"), (ws::YAW_RATE, "ψ̈"), (ws::OMEGA, "Ω̇")] {
                        assert!((new[i] - old[i]).abs() < 1e-3 * (1.0 + old[i].abs()), "{at}: {what} {} vs {}", new[i], old[i]);
                    }
                }
                assert_eq!(new[ws::Y], old[ws::Y]);
                assert_eq!(new[ws::YAW], old[ws::YAW]);
                assert_eq!(new[ws::S], old[ws::S]);
            }
        }
    }

    /// On a canted curve the track frame turns at Vκ about the vertical, Vκ cos θ
    /// about its own normal: the rails' lateral spacing is 2e cos θ horizontally and
    /// the curving creepage of each wheel ∓eκ cos θ. The Wheelset takes Vκ; the
    /// engine's yaw acceleration exceeds its by the moment of the longitudinal creep
    /// forces f11 ξ of the difference, 2 e² κ (1 − cos θ) f11 / I_z, with f11 = G a b C11.
    #[test]
    fn cant_reduces_the_curving_creepage_by_the_cosine_of_the_cant() {
        let (kappa, h) = (1.0 / 600.0, 0.15);
        let p = conical(Track::Uniform(TrackLocal::uniform(kappa, h, 1.5)));
        let k = crate::creep::KalkerCoefficients::new(6e-3, 4e-3, 0.28);
        let f11 = 8.2e10 * 6e-3 * 4e-3 * k.c11;
        let cos = (1.0 - (h / 1.5f64).powi(2)).sqrt();
        let expected = 2.0 * 0.75 * 0.75 * kappa * (1.0 - cos) * f11 / p.izz;
        for (x, old, new, ..) in pairs(&p, 8, 5e-3) {
            let d = new[ws::YAW_RATE] - old[ws::YAW_RATE];
            eprintln!("y = {:.2} mm: Δψ̈ = {d:.5} rad/s², expected {expected:.5}", x[ws::Y] * 1e3);
            assert!((d / expected - 1.0).abs() < 0.05, "y = {:.2} mm: Δψ̈ = {d}, expected {expected}", x[ws::Y] * 1e3);
        }
    }
}
