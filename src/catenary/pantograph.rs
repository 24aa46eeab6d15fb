//! The lumped-mass pantograph (two or three masses on springs and dampers, on a
//! moving roof), its generalised-α step, and the pan-head/contact-wire contact.
//!
//! # Model
//! Stage `i` (0 = pan-head, last = lowest frame) has mass `m_i`; the spring `k_i` and
//! damper `c_i` join it to stage `i+1`, the last one to the roof, whose vertical
//! position `z_b(t)` is an input (moving base). Coordinates `u_i` are the stage
//! displacements, upwards, from the static configuration in which the head touches
//! the contact wire with the base at `z_b = 0`. Gravity is not modelled separately:
//! the static uplift is the net upward force of the raising mechanism, which is how
//! the EN 50318 reference models state it. The uplift `U` acts on the lowest frame;
//! at rest it is passed up the chain, so every inter-stage spring carries the preload
//! `U0` (the static uplift at which `u = 0` is the equilibrium) and the last spring none.
//!
//! # Integration
//! The catenary's generalised-α method ([`GeneralizedAlpha`], the trapezoidal rule
//! at ρ∞ = 1, its state a [`Motion`]): the pantograph is linear, so its step is `u_{n+1} = u_free + G·f_{n+1}` exactly, where `f` is the contact force on
//! the head (downwards) and `G` a column of the inverse effective matrix. With the
//! catenary's own form `w_{n+1} = w_free + g_c·f_{n+1}` at the contact point, the
//! contact force of the step is solved for in closed form: that is the implicit,
//! monolithic coupling (no staggering lag), [`solve_contact`].
//!
//! # Contact
//! * ECF (elastic contact formulation): `f = k_c·max(0, z_head − z_wire)`, the
//!   penalty stiffness `k_c` (50 kN/m in EN 50318), contact may be lost.
//! * CCF (constraint contact formulation): `z_head = z_wire` by a Lagrange multiplier
//!   `f`, which may turn negative (no separation).

use super::design::PantographDesign;
use crate::solver::{GeneralizedAlpha, Motion};
use railfmu_fmi::state::{StateReader, StateWriter};

/// How the pan-head touches the contact wire.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Formulation {
    /// Penalty spring, loss of contact allowed.
    Elastic,
    /// Lagrange multiplier, no separation.
    Constraint,
}

impl Formulation {
    pub fn from_name(name: &str) -> Result<Formulation, String> {
        match name.trim() {
            "ECF" | "ecf" => Ok(Formulation::Elastic),
            "CCF" | "ccf" => Ok(Formulation::Constraint),
            other => Err(format!("unknown contact.formulation \"{other}\" (known: ECF, CCF)")),
        }
    }
}

/// The contact force of a step [N] (positive: the wire pushes the head down), from
/// the free gap `d = z_head,free − z_wire,free` (positive: interpenetration) and the
/// compliances at the contact point: the head's `g_head` (down per unit force) and
/// the wire's `g_wire` (up per unit force) [m/N].
///
/// ECF: `f = k (d − (g_head + g_wire) f)` if positive, else 0 (lost contact).
/// CCF: `d − (g_head + g_wire) f = 0`.
pub fn solve_contact(formulation: Formulation, stiffness: f64, d: f64, g_head: f64, g_wire: f64) -> f64 {
    let g = g_head + g_wire;
    match formulation {
        Formulation::Elastic => {
            let f = stiffness * d / (1.0 + stiffness * g);
            f.max(0.0)
        }
        Formulation::Constraint => d / g,
    }
}

/// A pan-head over one step, before its contact force is known: where it touches
/// the wire at the end of the step, its height then without contact force, and how
/// far it moves down per newton of contact force (the pantograph's step compliance,
/// [`Prediction::head_compliance`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Head {
    /// Contact point along the line at `t + h` [m].
    pub x: f64,
    /// Head height at `t + h` without contact force [m above rail].
    pub free: f64,
    /// [m/N].
    pub compliance: f64,
}

/// The catenary as the pantograph's contact sees it: one implicit step of the line
/// with the pan-head's linear response at the contact point. The FMU couples a line
/// and a [`Pantograph`] through it.
///
/// Heights are absolute (above the rail), displacements are from the static
/// configuration of the line, `x` is the distance from the first support.
pub trait ContactWire: Send {
    /// Length of the modelled line [m].
    fn length(&self) -> f64;
    /// Static height of the contact wire at `x` [m].
    fn static_height(&self, x: f64) -> f64;
    /// Current uplift of the contact wire at `x` from its static position [m].
    fn uplift(&self, x: f64) -> f64;
    /// Current uplift of the contact wire at every support, `spans + 1` values [m].
    fn support_uplift(&self) -> Vec<f64>;
    /// One step to `t + h` under the pan-heads `heads` (one per raised pantograph).
    /// The line solves their contact forces with its own compliance (as
    /// [`solve_contact`] does for one head) consistently with its nonlinear part and
    /// with each other (a head moves the wire under the others), applies them and
    /// returns them in order [N, upwards on the wire].
    fn step(&mut self, heads: &[Head], formulation: Formulation, stiffness: f64) -> Result<Vec<f64>, String>;
    /// Writes the line's state, for FMU state serialisation.
    fn write(&self, w: &mut StateWriter);
    /// Restores what [`ContactWire::write`] wrote.
    fn read(&mut self, r: &mut StateReader) -> Result<(), String>;
    /// Changes the time step of the next steps [s].
    fn set_step(&mut self, h: f64) -> Result<(), String>;
    fn boxed_clone(&self) -> Box<dyn ContactWire>;
}

/// The state and the constant step matrices of a lumped-mass pantograph.
#[derive(Clone, Debug)]
pub struct Pantograph {
    design: PantographDesign,
    /// Displacements `u`, velocities, accelerations of the stages [m, m/s, m/s²] and
    /// the integrator's memory.
    motion: Motion,
    /// Uplift at which `u = 0` is the static equilibrium (the springs' preload) [N].
    preload: f64,
    /// Base position and velocity at the current state [m, m/s].
    base: (f64, f64),
    h: f64,
    /// Inverse of the effective matrix K + γ/(βh) C + (1−αm)/((1−αf)βh²) M (dense, n ≤ 3).
    keff_inv: Vec<Vec<f64>>,
}

/// What a step is prepared with, before the contact force is known.
#[derive(Clone, Debug)]
pub struct Prediction {
    /// Stage displacements at `t + h` with no contact force.
    pub u_free: Vec<f64>,
    /// Displacement of each stage at `t + h` per newton of contact force (downwards
    /// on the head) [m/N], non-positive for the head.
    pub g: Vec<f64>,
    base_next: (f64, f64),
}

impl Prediction {
    /// Head displacement at `t + h` with no contact force [m].
    pub fn head_free(&self) -> f64 {
        self.u_free[0]
    }
    /// How far the head moves down per newton of contact force [m/N].
    pub fn head_compliance(&self) -> f64 {
        -self.g[0]
    }
}

fn invert(a: &[Vec<f64>]) -> Vec<Vec<f64>> {
    // Gauss-Jordan with partial pivoting; n ≤ 3 and the matrix is SPD.
    let n = a.len();
    let mut m: Vec<Vec<f64>> = a.to_vec();
    let mut inv: Vec<Vec<f64>> = (0..n).map(|i| (0..n).map(|j| if i == j { 1.0 } else { 0.0 }).collect()).collect();
    for col in 0..n {
        let p = (col..n).max_by(|&i, &j| m[i][col].abs().total_cmp(&m[j][col].abs())).unwrap();
        m.swap(col, p);
        inv.swap(col, p);
        let d = m[col][col];
        for j in 0..n {
            m[col][j] /= d;
            inv[col][j] /= d;
        }
        for i in 0..n {
            if i != col {
                let f = m[i][col];
                for j in 0..n {
                    m[i][j] -= f * m[col][j];
                    inv[i][j] -= f * inv[col][j];
                }
            }
        }
    }
    inv
}

impl Pantograph {
    /// A pantograph at rest in its static configuration (`u = 0`, base at 0) under
    /// the uplift `preload` [N], stepped with step `h` [s].
    pub fn new(design: &PantographDesign, preload: f64, integrator: GeneralizedAlpha, h: f64) -> Self {
        let n = design.stages.len();
        let mut p =
            Pantograph { design: design.clone(), motion: Motion::at_rest(integrator, &vec![0.0; n]), preload, base: (0.0, 0.0), h, keff_inv: Vec::new() };
        p.set_step(h);
        p
    }

    pub fn design(&self) -> &PantographDesign {
        &self.design
    }

    pub fn step(&self) -> f64 {
        self.h
    }

    pub fn preload(&self) -> f64 {
        self.preload
    }

    /// Stiffness and damping matrices of the chain (base fixed).
    fn matrices(&self) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
        let s = &self.design.stages;
        let n = s.len();
        let mut k = vec![vec![0.0; n]; n];
        let mut c = vec![vec![0.0; n]; n];
        for i in 0..n {
            k[i][i] += s[i].stiffness;
            c[i][i] += s[i].damping;
            if i + 1 < n {
                k[i + 1][i + 1] += s[i].stiffness;
                k[i][i + 1] -= s[i].stiffness;
                k[i + 1][i] -= s[i].stiffness;
                c[i + 1][i + 1] += s[i].damping;
                c[i][i + 1] -= s[i].damping;
                c[i + 1][i] -= s[i].damping;
            }
        }
        (k, c)
    }

    /// Changes the time step (refactorises the 2×2 or 3×3 effective matrix: cheap
    /// beside the catenary's step, so kept for the current step only).
    pub fn set_step(&mut self, h: f64) {
        if h.to_bits() == self.h.to_bits() && !self.keff_inv.is_empty() {
            return;
        }
        self.h = h;
        let method = self.motion.method();
        let (cw, mw) = (method.damping_weight(h), method.mass_weight(h));
        let (k, c) = self.matrices();
        let n = k.len();
        let mut keff = k.clone();
        for i in 0..n {
            for j in 0..n {
                keff[i][j] += cw * c[i][j];
            }
            keff[i][i] += self.design.stages[i].mass * mw;
        }
        self.keff_inv = invert(&keff);
    }

    /// External forces other than contact: uplift, preload and the base's spring and
    /// damper, for uplift `uplift` and base `(z_b, v_b)`.
    fn load(&self, uplift: f64, base: (f64, f64)) -> Vec<f64> {
        let s = &self.design.stages;
        let n = s.len();
        let mut f = vec![0.0; n];
        // Preload P on every inter-stage spring: +P on the upper, −P on the lower mass;
        // it cancels the uplift at rest so that u = 0 is the equilibrium.
        for i in 0..n - 1 {
            f[i] += self.preload;
            f[i + 1] -= self.preload;
        }
        f[n - 1] += uplift + s[n - 1].stiffness * base.0 + s[n - 1].damping * base.1;
        f
    }

    /// Accelerations from the equations of motion for contact force `fc` (downwards
    /// on the head).
    pub fn accelerations(&self, uplift: f64, fc: f64) -> Vec<f64> {
        let (k, c) = self.matrices();
        let mut f = self.load(uplift, self.base);
        f[0] -= fc;
        let (u, v) = (self.motion.q(), self.motion.v());
        (0..f.len())
            .map(|i| {
                let r: f64 = (0..f.len()).map(|j| k[i][j] * u[j] + c[i][j] * v[j]).sum();
                (f[i] - r) / self.design.stages[i].mass
            })
            .collect()
    }

    /// Sets the accelerations consistent with the current state (at the start, or
    /// after a discontinuous input).
    pub fn equilibrate_accelerations(&mut self, uplift: f64, fc: f64) {
        let a = self.accelerations(uplift, fc);
        self.motion.set_acceleration(&a);
    }

    /// Prepares the step to `t + h` with the uplift and the base motion at `t + h`.
    pub fn predict(&self, uplift: f64, base_next: (f64, f64)) -> Prediction {
        let h = self.h;
        let (_, c) = self.matrices();
        let n = self.motion.len();
        let mut rhs = self.load(uplift, base_next);
        // The end-of-step velocity and acceleration are affine in u_{n+1}: their values
        // at u_{n+1} = 0 go to the right-hand side (the effective load), their slopes
        // are in the effective matrix.
        let (mut v0, mut a0) = (vec![0.0; n], vec![0.0; n]);
        self.motion.end_of_step(h, &vec![0.0; n], &mut v0, &mut a0);
        for i in 0..n {
            rhs[i] -= self.design.stages[i].mass * a0[i];
            rhs[i] -= (0..n).map(|j| c[i][j] * v0[j]).sum::<f64>();
        }
        let u_free = (0..n).map(|i| (0..n).map(|j| self.keff_inv[i][j] * rhs[j]).sum()).collect();
        let g = (0..n).map(|i| -self.keff_inv[i][0]).collect();
        Prediction { u_free, g, base_next }
    }

    /// Completes the step with contact force `fc` (downwards on the head) [N].
    pub fn advance(&mut self, p: &Prediction, fc: f64) {
        let mut u1: Vec<f64> = p.u_free.iter().zip(&p.g).map(|(u, g)| u + g * fc).collect();
        self.motion.advance(self.h, &mut u1);
        self.base = p.base_next;
    }

    /// Stiffness of the pantograph at the head with the base fixed, statically: the
    /// inter-stage springs in series with the lowest one [N/m].
    pub fn static_stiffness(&self) -> f64 {
        let s = &self.design.stages;
        let kl = s[s.len() - 1].stiffness;
        let series: f64 = s[..s.len() - 1].iter().map(|st| 1.0 / st.stiffness).sum();
        kl / (1.0 + kl * series)
    }

    /// Puts the pantograph at rest in static equilibrium with the head displaced by
    /// `head` [m], the base at `base` [m] and the uplift `uplift` [N]; returns the
    /// contact force that holds it there [N]. Every inter-stage spring carries that
    /// force, so `u_i − u_(i+1) = (P − F)/k_i`, and `F = U − k_n (u_n − z_b)`.
    pub fn set_static(&mut self, head: f64, uplift: f64, base: f64) -> f64 {
        let s = self.design.stages.clone();
        let n = s.len();
        let kl = s[n - 1].stiffness;
        let series: f64 = s[..n - 1].iter().map(|st| 1.0 / st.stiffness).sum();
        let f = (uplift + kl * self.preload * series - kl * (head - base)) / (1.0 + kl * series);
        let mut u = vec![head; n];
        for (i, st) in s[..n - 1].iter().enumerate() {
            u[i + 1] = u[i] - (self.preload - f) / st.stiffness;
        }
        self.motion.rest_at(&u);
        self.base = (base, 0.0);
        self.equilibrate_accelerations(uplift, f);
        f
    }

    /// Head displacement from its static position [m].
    pub fn head(&self) -> f64 {
        self.motion.q()[0]
    }

    /// Stage displacements from the static configuration [m], the head first.
    pub fn displacements(&self) -> &[f64] {
        self.motion.q()
    }

    /// Puts the stages at rest at the displacements `u` [m], the base where it is;
    /// [`Self::equilibrate_accelerations`] then gives the accelerations.
    pub fn displace(&mut self, u: &[f64]) {
        self.motion.rest_at(u);
    }

    /// Base position and velocity at the current state [m, m/s].
    pub fn base(&self) -> (f64, f64) {
        self.base
    }

    /// Force that the pantograph exerts on the roof, positive downwards [N]: the
    /// reaction of the uplift mechanism minus the pull of the lowest spring and damper.
    pub fn base_force(&self, uplift: f64) -> f64 {
        let s = self.design.stages.last().unwrap();
        let n = self.motion.len();
        let (u, v) = (self.motion.q(), self.motion.v());
        uplift - s.stiffness * (u[n - 1] - self.base.0) - s.damping * (v[n - 1] - self.base.1)
    }

    /// Writes the state, for FMU state serialisation: the integrator's, the base
    /// and the preload.
    pub fn write(&self, w: &mut StateWriter) {
        self.motion.write(w);
        w.f64s(&[self.base.0, self.base.1, self.preload]);
    }

    /// Restores what [`Pantograph::write`] wrote; on an error nothing changes.
    pub fn read(&mut self, r: &mut StateReader) -> Result<(), String> {
        let mut motion = self.motion.clone();
        motion.read(r).map_err(|e| format!("pantograph state: {e}"))?;
        let mut rest = [0.0; 3];
        r.f64s_into(&mut rest).map_err(|e| format!("pantograph state: {e}"))?;
        self.motion = motion;
        self.base = (rest[0], rest[1]);
        self.preload = rest[2];
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::catenary::design::{en50318_2002_pantograph, en50318_2018_simple_pantograph};

    /// A rigid wire (zero compliance) in contact with the head; with ECF the wire is
    /// U/k_c below the static head, the penetration that carries the static force.
    fn run_on_rigid_wire(design: &PantographDesign, formulation: Formulation, uplift: f64, t_end: f64, h: f64) -> (Pantograph, f64) {
        let mut p = Pantograph::new(design, design.static_uplift, GeneralizedAlpha::trapezoidal(), h);
        let mut fc = design.static_uplift;
        let wire = if formulation == Formulation::Elastic { -design.static_uplift / 50e3 } else { 0.0 };
        p.equilibrate_accelerations(uplift, fc);
        for _ in 0..(t_end / h).round() as usize {
            let pr = p.predict(uplift, (0.0, 0.0));
            fc = solve_contact(formulation, 50e3, pr.head_free() - wire, pr.head_compliance(), 0.0);
            p.advance(&pr, fc);
        }
        (p, fc)
    }

    fn series_and_last(d: &PantographDesign) -> (f64, f64) {
        let n = d.stages.len();
        let ks = 1.0 / d.stages[..n - 1].iter().map(|s| 1.0 / s.stiffness).sum::<f64>();
        (ks, d.stages[n - 1].stiffness)
    }

    #[test]
    fn static_equilibrium_is_kept() {
        for d in [en50318_2002_pantograph(), en50318_2018_simple_pantograph()] {
            let (p, fc) = run_on_rigid_wire(&d, Formulation::Elastic, d.static_uplift, 1.0, 1e-3);
            assert!((fc - d.static_uplift).abs() < 1e-9, "fc = {fc}");
            assert!(p.displacements().iter().all(|u| u.abs() < 1e-12));
            assert!((p.base_force(d.static_uplift) - d.static_uplift).abs() < 1e-9);
        }
    }

    #[test]
    fn contact_force_follows_a_step_in_uplift() {
        // On a rigid wire with CCF, the extra uplift splits between the contact and the
        // lowest spring k_n in the ratio of k_s (the inter-stage springs in series) to k_n.
        for d in [en50318_2002_pantograph(), en50318_2018_simple_pantograph()] {
            let (p, fc) = run_on_rigid_wire(&d, Formulation::Constraint, d.static_uplift + 30.0, 20.0, 1e-3);
            let (ks, kn) = series_and_last(&d);
            let expected = d.static_uplift + 30.0 * ks / (ks + kn);
            assert!((fc - expected).abs() < 1e-3, "fc = {fc}, expected {expected}");
            assert!(p.head().abs() < 1e-12);
        }
    }

    #[test]
    fn free_oscillation_matches_the_two_mass_eigenfrequency() {
        // Without contact, the 2-mass pantograph's higher mode has the closed-form
        // frequency of the undamped chain; the trapezoidal rule keeps its amplitude and
        // lags its period by (ωh)²/12 only.
        let mut d = en50318_2002_pantograph();
        for s in &mut d.stages {
            s.damping = 0.0;
        }
        let (m1, k1, m2, k2) = (d.stages[0].mass, d.stages[0].stiffness, d.stages[1].mass, d.stages[1].stiffness);
        // det(K − ω² M) = 0.
        let (a, b, c) = (m1 * m2, -(k1 * m2 + (k1 + k2) * m1), k1 * k2);
        let w2 = (-b + (b * b - 4.0 * a * c).sqrt()) / (2.0 * a);
        let h = 1e-4;
        // 2 s from the higher mode's shape, (k1 − ω² m1) φ1 = k1 φ2: the mean period
        // between upward zero crossings of the head and its largest excursion in the
        // last 0.2 s.
        let oscillate = |integrator: GeneralizedAlpha| {
            let mut p = Pantograph::new(&d, 0.0, integrator, h);
            p.displace(&[1e-3, 1e-3 * (k1 - w2 * m1) / k1]);
            p.equilibrate_accelerations(0.0, 0.0);
            let (mut crossings, mut prev, mut peak_last) = (Vec::new(), p.head(), 0.0f64);
            for n in 0..20_000 {
                let pr = p.predict(0.0, (0.0, 0.0));
                p.advance(&pr, 0.0);
                let x = p.head();
                if prev < 0.0 && x >= 0.0 {
                    crossings.push((n + 1) as f64 * h);
                }
                if n >= 18_000 {
                    peak_last = peak_last.max(x.abs());
                }
                prev = x;
            }
            ((crossings.last().unwrap() - crossings[0]) / (crossings.len() - 1) as f64, peak_last)
        };
        let expected = 2.0 * std::f64::consts::PI / w2.sqrt();
        let (period, _) = oscillate(GeneralizedAlpha::trapezoidal());
        assert!((period / expected - 1.0).abs() < 0.01, "period {period} vs {expected}");
        // The same mode under the dissipative generalised-α (ρ∞ = 0, the constraint
        // contact's): the period within 1 % still, and the amplitude decays only by
        // the method's small low-frequency dissipation (here ωh ≈ 0.003; a first-order
        // method such as Newmark with γ = 3/2 would lose it all within the 2 s).
        let (period, peak_last) = oscillate(GeneralizedAlpha::new(0.0));
        assert!((period / expected - 1.0).abs() < 0.01, "ρ∞ = 0: period {period} vs {expected}");
        assert!(peak_last < 1e-3 && peak_last > 0.9e-3, "ρ∞ = 0: amplitude {peak_last} after 2 s");
    }

    #[test]
    fn elastic_contact_is_lost_and_constraint_holds() {
        // Free gap negative (wire above the free head): ECF gives no force, CCF pulls.
        assert_eq!(solve_contact(Formulation::Elastic, 5e4, -1e-3, 1e-4, 1e-5), 0.0);
        let f = solve_contact(Formulation::Constraint, 5e4, -1e-3, 1e-4, 1e-5);
        assert!((f + 1e-3 / 1.1e-4).abs() < 1e-9);
        // Penalty limit: a stiff spring tends to the constraint.
        let fe = solve_contact(Formulation::Elastic, 1e12, 1e-3, 1e-4, 1e-5);
        assert!((fe / (1e-3 / 1.1e-4) - 1.0).abs() < 1e-6);
        assert!(Formulation::from_name("XCF").unwrap_err().contains("ECF, CCF"));
    }

    #[test]
    fn moving_base_transmits_to_the_roof_force() {
        // Base raised slowly by 10 mm under a rigid wire: the lowest spring is
        // compressed, so the contact force and the roof force rise by (k_s k_n/(k_s + k_n))·10 mm.
        let d = en50318_2002_pantograph();
        let h = 1e-3;
        let mut p = Pantograph::new(&d, d.static_uplift, GeneralizedAlpha::trapezoidal(), h);
        p.equilibrate_accelerations(d.static_uplift, d.static_uplift);
        let mut fc = 0.0;
        for n in 0..20_000 {
            let t = (n + 1) as f64 * h;
            let zb = 0.01 * (t / 10.0).min(1.0);
            let vb = if t < 10.0 { 0.001 } else { 0.0 };
            let pr = p.predict(d.static_uplift, (zb, vb));
            fc = solve_contact(Formulation::Constraint, 5e4, pr.head_free(), pr.head_compliance(), 0.0);
            p.advance(&pr, fc);
        }
        let (ks, kn) = series_and_last(&d);
        let expected = d.static_uplift + ks * kn / (ks + kn) * 0.01;
        assert!((fc - expected).abs() < 1e-3, "fc = {fc}, expected {expected}");
        assert!((p.base_force(d.static_uplift) - fc).abs() < 1e-3);
    }

    #[test]
    fn set_static_is_an_equilibrium() {
        for d in [en50318_2002_pantograph(), en50318_2018_simple_pantograph()] {
            // Preload 5 N under the uplift: the inter-stage springs are not at their
            // preload, the general case.
            let mut p = Pantograph::new(&d, d.static_uplift, GeneralizedAlpha::trapezoidal(), 1e-3);
            let f = p.set_static(-0.03, d.static_uplift + 5.0, 0.01);
            // With the uplift above the preload by ΔU the head sees ΔU·k_n s/(1 + k_n s) less.
            let n = d.stages.len();
            let kn = d.stages[n - 1].stiffness;
            let s: f64 = d.stages[..n - 1].iter().map(|st| 1.0 / st.stiffness).sum();
            let shift = 5.0 * kn * s / (1.0 + kn * s);
            let expected = d.static_uplift + 5.0 - shift - p.static_stiffness() * (-0.03 - 0.01);
            assert!((f - expected).abs() < 1e-9, "{f} vs {expected}");
            assert!(p.motion.a().iter().all(|a| a.abs() < 1e-9), "{:?}", p.motion.a());
            assert!((p.base_force(d.static_uplift + 5.0) - f).abs() < 1e-9);
        }
    }
}
