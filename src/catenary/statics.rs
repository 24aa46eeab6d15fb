//! Static equilibrium and form finding of the catenary.
//!
//! [`solve`] is Newton's method on the nonlinear equilibrium `f_int(q) = f_ext`,
//! optionally with height constraints whose Lagrange multipliers are forces: the
//! tension of a dropper (the constraint holds its contact-wire end at a design
//! height) or the preload of a ground spring (it holds its node at a height). The
//! Newton–KKT matrix is non-symmetric (a dropper's constraint acts on its lower end,
//! its force on both ends), so it is factorised by sparse LU.
//!
//! [`form_find`] is the initial configuration of a catenary: under gravity the
//! contact wire passes through its design heights (with pre-sag) at every dropper,
//! the messenger through its design height at every support, and each wire carries
//! its design tension (horizontal component). The unknowns are the dropper lengths,
//! the support preloads and the wires' initial stresses; a fixed-point loop on the
//! latter two around the constrained Newton solve converges in a few passes because
//! the shape barely depends on them. A last unconstrained Newton solve of the model
//! that the dynamics uses (droppers as springs of the found lengths) gives the static
//! state exactly.

use super::design::CatenaryDesign;
use super::mesh::{dof, Layout, Mesh, D, Z};
use super::sparse::{Assembly, LuPattern};

/// A height constraint of the static solve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Constraint {
    /// The contact-wire end of dropper `dropper` at height `z`; the multiplier is the
    /// dropper's tension, and the dropper acts by it alone (not as a spring).
    DropperHeight { dropper: usize, z: f64 },
    /// The node of ground spring `spring` at height `z`; the multiplier is the
    /// spring's preload (upward support force).
    SpringHeight { spring: usize, z: f64 },
}

/// Result of a static solve.
#[derive(Clone, Debug)]
pub struct Equilibrium {
    pub q: Vec<f64>,
    /// One multiplier per constraint [N].
    pub multipliers: Vec<f64>,
    pub iterations: usize,
}

const MAX_ITERATIONS: usize = 60;

/// Newton's method on `f_int(q) − λ·B(q) = f_ext + extra`, `g(q) = 0`.
///
/// `extra` is a further external load (empty for none).
pub fn solve(mesh: &Mesh, q0: &[f64], extra: &[f64], constraints: &[Constraint]) -> Result<Equilibrium, String> {
    solve_reusing(mesh, q0, extra, constraints, &mut LuPattern::default())
}

/// [`solve`] with the symbolic LU analysis of `pattern` reused while the matrix's
/// pattern is the same (the form finding's passes share it).
fn solve_reusing(mesh: &Mesh, q0: &[f64], extra: &[f64], constraints: &[Constraint], pattern: &mut LuPattern) -> Result<Equilibrium, String> {
    let n = mesh.ndof();
    let m = constraints.len();
    // The model without the constrained droppers and springs: their forces are the
    // multipliers.
    let mut free = mesh.clone();
    let mut dropper_slot = vec![None; mesh.droppers.len()];
    let mut spring_slot = vec![None; mesh.springs.len()];
    for (k, c) in constraints.iter().enumerate() {
        match *c {
            Constraint::DropperHeight { dropper, .. } => dropper_slot[dropper] = Some(k),
            Constraint::SpringHeight { spring, .. } => spring_slot[spring] = Some(k),
        }
    }
    free.droppers = mesh.droppers.iter().enumerate().filter(|(i, _)| dropper_slot[*i].is_none()).map(|(_, d)| d.clone()).collect();
    free.springs = mesh.springs.iter().enumerate().filter(|(i, _)| spring_slot[*i].is_none()).map(|(_, s)| s.clone()).collect();
    let gravity = mesh.gravity_load();
    let mut q = q0.to_vec();
    let mut lambda = vec![0.0; m];
    let scale = mesh.total_weight().max(1.0);
    for it in 1..=MAX_ITERATIONS {
        // Residual r = f_ext − f_int + Σ λ b, constraint residual −g.
        let mut r = gravity.clone();
        for (i, e) in extra.iter().enumerate() {
            r[i] += e;
        }
        let mut fi = vec![0.0; n];
        free.add_internal_force(&q, &mut fi);
        let mut a = Assembly::keeping_zeros(n + m);
        free.assemble_structure_tangent(&q, &mut a);
        free.assemble_dropper_tangent(&q, false, &mut a);
        let mut rhs = vec![0.0; n + m];
        for (k, c) in constraints.iter().enumerate() {
            match *c {
                Constraint::DropperHeight { dropper, z } => {
                    let dr = &mesh.droppers[dropper];
                    let (d, nv) = mesh.dropper_geometry(dropper, &q);
                    for i in 0..D {
                        r[dof(dr.contact, i)] += lambda[k] * nv[i];
                        r[dof(dr.messenger, i)] -= lambda[k] * nv[i];
                        // −∂(λ b)/∂q and the force column −b.
                        a.add(dof(dr.contact, i), n + k, -nv[i]);
                        a.add(dof(dr.messenger, i), n + k, nv[i]);
                    }
                    Mesh::add_link_tangent(&mut a, dr.contact, dr.messenger, nv, d, 0.0, lambda[k]);
                    a.add(n + k, dof(dr.contact, Z), 1.0);
                    rhs[n + k] = z - q[dof(dr.contact, Z)];
                }
                Constraint::SpringHeight { spring, z } => {
                    let node = mesh.springs[spring].node;
                    r[dof(node, Z)] += lambda[k];
                    a.add(dof(node, Z), n + k, -1.0);
                    a.add(n + k, dof(node, Z), 1.0);
                    rhs[n + k] = z - q[dof(node, Z)];
                }
            }
        }
        for i in 0..n {
            rhs[i] = if mesh.fixed[i] { 0.0 } else { r[i] - fi[i] };
        }
        let mut fixed = mesh.fixed.clone();
        fixed.resize(n + m, false);
        a.constrain(&fixed);
        let res = rhs.iter().fold(0.0f64, |acc, v| acc.max(v.abs()));
        let lu = a.build().lu_reusing(pattern)?;
        lu.solve_in_place(&mut rhs);
        if rhs.iter().any(|v| !v.is_finite()) {
            return Err("static solve: singular equilibrium matrix".into());
        }
        let step = rhs[..n].iter().fold(0.0f64, |acc, v| acc.max(v.abs()));
        // Damp overly large first steps (a wire far from its sag): at most 0.5 m.
        let damp = if step > 0.5 { 0.5 / step } else { 1.0 };
        for i in 0..n {
            q[i] += damp * rhs[i];
        }
        for k in 0..m {
            lambda[k] += damp * rhs[n + k];
        }
        if step < 1e-11 || (step < 1e-9 && res < 1e-9 * scale) {
            return Ok(Equilibrium { q, multipliers: lambda, iterations: it });
        }
    }
    Err(format!("static solve did not converge in {MAX_ITERATIONS} Newton iterations"))
}

/// Result of the form finding.
#[derive(Clone, Debug)]
pub struct StaticState {
    /// Nodal coordinates of the static state.
    pub q: Vec<f64>,
    /// Static tension of each dropper [N].
    pub dropper_forces: Vec<f64>,
    /// Static force of each ground spring (steady arms and messenger supports) [N].
    pub spring_forces: Vec<f64>,
    /// Outer (tension and length) passes and the Newton iterations of the last.
    pub passes: usize,
}

/// Initial stress of each wire, uniform along it, such that its mean horizontal
/// tension equals its design tension; returns the largest relative change.
///
/// One value per wire, not per element: under vertical loads the horizontal tension
/// is constant along a wire anyway, and element-wise updates would excite an
/// alternating (checkerboard) pattern of initial stress that the C¹ displacement
/// field cannot follow. The update is a secant step on each wire's scalar equation
/// H(N₀) = T: raising N₀ straightens a sagging wire and gives back part of the
/// raise, so H moves by less than N₀ does. `history` keeps (N₀, H) of the last pass.
// Index loop: the wire's elements are updated while the mesh is read.
#[allow(clippy::needless_range_loop)]
fn update_prestress(mesh: &mut Mesh, q: &[f64], history: &mut [Option<(f64, f64)>]) -> f64 {
    let mut change = 0.0f64;
    for w in 0..mesh.wires.len() {
        let (mut h_sum, mut len) = (0.0, 0.0);
        let wire = &mesh.wires[w];
        for (e, el) in wire.elements.iter().enumerate() {
            let qe = mesh.element_coords(q, w, e);
            for (xi, wt) in [(0.211_324_865_405_187_1, 0.5), (0.788_675_134_594_812_9, 0.5)] {
                let rp = super::ancf::interpolate(&super::ancf::shape_dx(el.length, xi), &qe);
                // The section force is N r' (second Piola–Kirchhoff force times the tangent), its
                // horizontal component N r'_x.
                h_sum += wt * el.length * el.axial_force(&wire.section, &qe, xi) * rp[0];
            }
            len += el.length;
        }
        let h = h_sum / len;
        let n0 = wire.elements[0].prestress;
        let slope = match history[w] {
            Some((n_old, h_old)) if (n0 - n_old).abs() > 1e-12 * wire.tension => ((h - h_old) / (n0 - n_old)).clamp(0.05, 1.5),
            _ => 1.0,
        };
        history[w] = Some((n0, h));
        let dn = (wire.tension - h) / slope;
        change = change.max((dn / wire.tension).abs());
        for el in &mut mesh.wires[w].elements {
            el.prestress += dn;
        }
    }
    change
}

/// The form finding of a catenary built by [`Mesh::from_design`]: sets the dropper
/// lengths and stiffnesses, the support preloads and the wires' initial stresses in
/// `mesh`, and returns the static state.
pub fn form_find(mesh: &mut Mesh, layout: &Layout, design: &CatenaryDesign) -> Result<StaticState, String> {
    let mut constraints: Vec<Constraint> = layout.dropper_heights.iter().enumerate().map(|(i, &z)| Constraint::DropperHeight { dropper: i, z }).collect();
    // Messenger support i (0-based among the inner ones) is at support i + 1.
    constraints.extend(layout.messenger_supports.iter().enumerate().map(|(i, &s)| Constraint::SpringHeight { spring: s, z: layout.messenger_heights[i + 1] }));
    let mut q = mesh.initial.clone();
    let mut passes = 0;
    let mut history = vec![None; mesh.wires.len()];
    let mut pattern = LuPattern::default();
    loop {
        passes += 1;
        let eq = solve_reusing(mesh, &q, &[], &constraints, &mut pattern)?;
        q = eq.q;
        let mut length_change = 0.0f64;
        for (k, c) in constraints.iter().enumerate() {
            match *c {
                Constraint::DropperHeight { dropper, .. } => {
                    let t = eq.multipliers[k];
                    if t <= 0.0 && design.dropper_slack {
                        return Err(format!(
                            "the design needs dropper {} (at {:.3} m) in compression ({t:.1} N): no static state with the design heights",
                            dropper + 1,
                            mesh.droppers[dropper].x
                        ));
                    }
                    let (d, _) = mesh.dropper_geometry(dropper, &q);
                    // Unstretched length from F = k (d − L); with k = EA/L, L = EA d/(EA + F).
                    let length = match design.dropper_ea {
                        Some(ea) => ea * d / (ea + t),
                        None => d - t / design.dropper_stiffness,
                    };
                    let dr = &mut mesh.droppers[dropper];
                    length_change = length_change.max((length - dr.length).abs());
                    dr.length = length;
                    dr.stiffness = design.dropper_stiffness_for(length);
                }
                Constraint::SpringHeight { spring, .. } => mesh.springs[spring].preload = eq.multipliers[k],
            }
        }
        mesh.set_clamp_masses(design);
        let tension_change = update_prestress(mesh, &q, &mut history);
        if (tension_change < 1e-9 && length_change < 1e-9) || passes >= 30 {
            break;
        }
    }
    // The dynamics' model itself, droppers as springs: its equilibrium.
    let eq = solve(mesh, &q, &[], &[])?;
    let q = eq.q;
    let dropper_forces = (0..mesh.droppers.len()).map(|i| mesh.dropper_tension(i, &q)).collect();
    let spring_forces = mesh.springs.iter().map(|s| s.preload - s.stiffness * (q[dof(s.node, Z)] - s.reference)).collect();
    Ok(StaticState { q, dropper_forces, spring_forces, passes })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::catenary::ancf::{self, Section};
    use crate::catenary::design::{en50318_2002_catenary, en50318_2018_simple_catenary};

    fn height(mesh: &Mesh, q: &[f64], w: usize, x: f64) -> f64 {
        let wire = &mesh.wires[w];
        let (e, xi) = wire.locate(x).unwrap();
        let qe = mesh.element_coords(q, w, e);
        ancf::interpolate(&ancf::shape(wire.elements[e].length, xi), &qe)[Z]
    }

    /// Deflection of a pinned tensioned beam under a central point load P:
    /// w = P/(2 T μ)·(μL/2 − tanh(μL/2)), μ = √(T/EI) (Timoshenko & Gere, beam-column
    /// with a concentrated load).
    #[test]
    fn tensioned_beam_point_load_converges_with_the_mesh() {
        let sec = Section { mass_per_length: 1.35, ea: 1.5e7, ei: 195.0 };
        // A small load: the geometric stiffening of the pinned wire, ΔT/T ≈ EA (2w/L)²/(2T),
        // stays below 1e-5.
        let (len, t, p) = (20.0, 2.0e4, 5.0);
        let mu = (t / sec.ei).sqrt();
        let exact = p / (2.0 * t * mu) * (mu * len / 2.0 - (mu * len / 2.0).tanh());
        let mut errors = Vec::new();
        // The bending boundary layer at the load is 1/μ = 0.1 m wide: convergence is
        // first order until the elements resolve it.
        for elements in [4, 16, 64, 256] {
            let mesh = Mesh::single_wire(0.0, len, 0.0, elements, sec, t);
            let mut load = vec![0.0; mesh.ndof()];
            load[dof(elements / 2, Z)] = -p;
            let eq = solve(&mesh, &mesh.initial, &load, &[]).unwrap();
            let w = -eq.q[dof(elements / 2, Z)];
            errors.push((w - exact).abs() / exact);
        }
        assert!(errors[3] < 1e-3, "{errors:?}");
        assert!(errors[0] > errors[1] && errors[1] > errors[2] && errors[2] > errors[3], "{errors:?}");
    }

    fn check_form_finding(design: &CatenaryDesign) {
        let (mut mesh, layout) = Mesh::from_design(design).unwrap();
        let st = form_find(&mut mesh, &layout, design).unwrap();
        let q = &st.q;
        let cw = layout.contact;
        // Design heights at the droppers to the solver's tolerance.
        let mut worst = 0.0f64;
        for (d, &h) in mesh.droppers.iter().zip(&layout.dropper_heights) {
            worst = worst.max((height(&mesh, q, cw, d.x) - h).abs());
        }
        assert!(worst < 1e-6, "worst height error at the droppers {worst} m");
        // Between droppers the wire hangs as a string under its own weight: the line
        // through the dropper points minus ρ g a b / (2T), a solution of the tensioned
        // beam T z'' − EI z'''' = ρg exactly. Bending rounds the kink Δs = F/T that
        // each dropper's net force F puts into the string's slope, over the length
        // 1/μ = √(EI/T): the beam is the string plus −e^{−μ|x−x_d|}·Δs/(2μ), which
        // cancels the kink and has died out mid-way between droppers; with the height
        // held at the dropper, the string part passes Δs/(2μ) above it.
        let t = design.contact_wire.tension;
        let w = design.contact_wire.mass_per_length * crate::constants::GRAVITY;
        let mu = (t / design.contact_wire.ei).sqrt();
        let clamp_weight = |i: usize| mesh.lumped.iter().filter(|(n, _)| *n == mesh.droppers[i].contact).map(|l| l.1).sum::<f64>() * crate::constants::GRAVITY;
        let lift = |i: usize| (st.dropper_forces[i] - clamp_weight(i)) / t / (2.0 * mu);
        let span_of = |x: f64| design.span_at(x).map(|(i, _)| i);
        let mut worst_between = 0.0f64;
        for i in 0..mesh.droppers.len() - 1 {
            let (xl, xr) = (mesh.droppers[i].x, mesh.droppers[i + 1].x);
            if span_of(xl) != span_of(xr) {
                continue;
            }
            let xm = 0.5 * (xl + xr);
            let chord = 0.5 * (layout.dropper_heights[i] + lift(i) + layout.dropper_heights[i + 1] + lift(i + 1));
            let expected = chord - w * (xm - xl) * (xr - xm) / (2.0 * t);
            worst_between = worst_between.max((height(&mesh, q, cw, xm) - expected).abs());
        }
        eprintln!("worst height error between droppers {worst_between:e} m");
        assert!(worst_between < 1e-4, "between droppers {worst_between} m");
        // Vertical equilibrium: the droppers and the contact-wire supports (steady arms
        // and the anchors' reactions) carry the contact wire, clamps included.
        let mut f = vec![0.0; mesh.ndof()];
        mesh.add_internal_force(q, &mut f);
        let g = mesh.gravity_load();
        let anchor_reaction = |node: usize| f[dof(node, Z)] - g[dof(node, Z)];
        let cw_nodes = &mesh.wires[cw].nodes;
        let cw_weight: f64 = -cw_nodes.iter().map(|&n| g[dof(n, Z)]).sum::<f64>();
        let droppers: f64 = (0..mesh.droppers.len()).map(|i| st.dropper_forces[i] * mesh.dropper_geometry(i, q).1[Z]).sum();
        let arms: f64 = layout.steady_arms.iter().map(|&s| st.spring_forces[s]).sum();
        let anchors = anchor_reaction(cw_nodes[0]) + anchor_reaction(*cw_nodes.last().unwrap());
        let total = droppers + arms + anchors;
        assert!((total - cw_weight).abs() < 1e-6 * cw_weight, "{total} vs {cw_weight}");
        // And each dropper carries about its share (no dropper near zero or huge).
        assert!(st.dropper_forces.iter().all(|&t| t > 0.0));
        // Messenger supports and anchors carry everything.
        let mw_nodes = &mesh.wires[layout.messenger].nodes;
        let supports: f64 = layout.messenger_supports.iter().map(|&s| st.spring_forces[s]).sum::<f64>()
            + anchor_reaction(mw_nodes[0])
            + anchor_reaction(*mw_nodes.last().unwrap());
        let all = mesh.total_weight();
        assert!((supports + arms + anchors - all).abs() < 1e-6 * all, "{} vs {all}", supports + arms + anchors);
        // Horizontal tension equals the design tension in both wires: on average
        // exactly, element by element up to the share that bending shear carries at
        // the kinks of supports and clamps (the axial force alone is evaluated here).
        for w in [cw, layout.messenger] {
            let wire = &mesh.wires[w];
            let (mut sum, mut worst) = (0.0, 0.0f64);
            for e in 0..wire.elements.len() {
                let qe = mesh.element_coords(q, w, e);
                let rp = ancf::interpolate(&ancf::shape_dx(wire.elements[e].length, 0.5), &qe);
                let h = wire.elements[e].axial_force(&wire.section, &qe, 0.5) * rp[0];
                sum += h;
                worst = worst.max((h / wire.tension - 1.0).abs());
            }
            let mean = sum / wire.elements.len() as f64;
            eprintln!("wire {w}: mean H {mean} N, worst element deviation {worst:e}");
            assert!((mean / wire.tension - 1.0).abs() < 5e-4, "wire {w}: mean H {mean}");
            assert!(worst < 5e-3, "wire {w}: worst H deviation {worst}");
        }
    }

    #[test]
    fn form_finding_2018_simple() {
        // A finer mesh than the preset's, for the closed form between droppers.
        check_form_finding(&CatenaryDesign { element_length: 0.25, ..en50318_2018_simple_catenary() });
    }

    #[test]
    fn form_finding_2002() {
        check_form_finding(&CatenaryDesign { element_length: 0.5, ..en50318_2002_catenary() });
    }

    /// The same line with the reported 55 mm pre-sag (the value that the 60 m set
    /// borrowed from the benchmark catenary): the form finding meets it too.
    #[test]
    fn form_finding_2002_with_presag() {
        let mut d = CatenaryDesign { element_length: 0.5, ..en50318_2002_catenary() };
        d.set_presag(0.055);
        check_form_finding(&d);
    }
}
