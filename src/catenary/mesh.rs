//! The finite-element model of a catenary: ANCF wires, droppers, clamps, supports.
//!
//! Degrees of freedom are node by node, `[x, z, ∂x/∂s, ∂z/∂s]` (planar, `D = 2`);
//! contact-wire and messenger nodes alternate along the line, which keeps the
//! matrices banded before faer's fill-reducing ordering. The model is:
//! * wires: chains of [`Element`]s, pinned (position fixed, gradient free) at their
//!   anchors at both ends of the line;
//! * droppers: tension-only springs between a messenger node and a contact-wire node,
//!   `F = k·max(0, d − L)` along the dropper (no stiffness in compression: slack),
//!   or linear both ways (`F = k·(d − L)`) where the design says they do not go
//!   slack; their unstretched length `L` is found by the static form finding;
//! * clamps, steady arms and half of each dropper's mass as lumped masses;
//! * steady arms and messenger supports as vertical springs to ground, with a preload
//!   (the static support force found by the form finding);
//! * Rayleigh damping `C = α M + β K_s`, `K_s` the tangent of the wires and supports at
//!   the static state (the droppers' own damping is not modelled, so that a slack
//!   dropper transmits nothing).
//!
//! # Planar, with stagger
//! The model lies in the vertical plane along the track; the stagger of the contact
//! wire (its zig-zag of typically ±0.2–0.3 m between supports) is read, checked and
//! reported but not modelled. Stagger changes the vertical response little: the
//! wire's length grows by the factor √(1 + (2s/L)²) − 1 ≈ 2·10⁻⁵ for s = 0.2 m on a
//! 60 m span, which is what the vertical stiffness and the wave speed see, and the
//! lateral component of the tension, T·2s/L ≈ 130 N at a 20 kN wire, is taken by the
//! registration arm horizontally, with no vertical component in a level line. What
//! stagger does change is where the contact point lies on the pan head (wear and
//! dewirement), a lateral, not a vertical, question.

use super::ancf::{self, Element, ElementVector, Section};
use super::design::CatenaryDesign;
use super::sparse::Assembly;
use crate::constants::GRAVITY;

/// Position components (the vertical plane along the track).
pub const D: usize = 2;
/// Coordinates per node: position and position gradient.
pub const NODE_DOFS: usize = 2 * D;
/// Index of the vertical component.
pub const Z: usize = D - 1;

/// A chain of ANCF elements.
#[derive(Clone, Debug)]
pub struct Wire {
    pub section: Section,
    /// Design tension (horizontal component in the static state) [N].
    pub tension: f64,
    /// Global node numbers, along the line.
    pub nodes: Vec<usize>,
    /// Reference (material) coordinate of each node along the line [m].
    pub x: Vec<f64>,
    /// Element `e` joins `nodes[e]` and `nodes[e + 1]`.
    pub elements: Vec<Element>,
}

impl Wire {
    /// The element that holds the reference coordinate `x`, and ξ ∈ [0, 1] in it.
    pub fn locate(&self, x: f64) -> Option<(usize, f64)> {
        let (first, last) = (*self.x.first()?, *self.x.last()?);
        if !(x >= first && x <= last) {
            return None;
        }
        let e = self.x.partition_point(|&xn| xn <= x).clamp(1, self.x.len() - 1) - 1;
        Some((e, ((x - self.x[e]) / self.elements[e].length).clamp(0.0, 1.0)))
    }
}

/// A tension-only dropper.
#[derive(Clone, Debug)]
pub struct Dropper {
    pub messenger: usize,
    pub contact: usize,
    /// Stiffness in tension [N/m].
    pub stiffness: f64,
    /// Unstretched length [m] (set by the form finding).
    pub length: f64,
    /// Position along the line [m].
    pub x: f64,
    /// Whether it goes slack in compression (else a linear spring both ways).
    pub slack: bool,
}

impl Dropper {
    /// Axial force for the elongation `e = d − L` [N], tension positive.
    #[inline]
    pub fn force(&self, e: f64) -> f64 {
        let f = self.stiffness * e;
        if self.slack {
            f.max(0.0)
        } else {
            f
        }
    }

    /// Whether the dropper carries no stiffness at the elongation `e`.
    #[inline]
    pub fn is_slack(&self, e: f64) -> bool {
        self.slack && e <= 0.0
    }
}

/// A vertical spring from a node to ground: upward force `preload − k (z − reference)`.
#[derive(Clone, Debug)]
pub struct GroundSpring {
    pub node: usize,
    pub stiffness: f64,
    pub reference: f64,
    pub preload: f64,
}

/// The assembled model (element data and connectivity; no state).
#[derive(Clone, Debug)]
pub struct Mesh {
    pub n_nodes: usize,
    pub wires: Vec<Wire>,
    pub droppers: Vec<Dropper>,
    pub springs: Vec<GroundSpring>,
    /// Lumped masses (node, kg), on both position components.
    pub lumped: Vec<(usize, f64)>,
    /// Coordinates held fixed (anchors).
    pub fixed: Vec<bool>,
    /// Gravitational acceleration, downwards [m/s²].
    pub gravity: f64,
    /// Rayleigh coefficients (α [1/s], β [s]).
    pub rayleigh: (f64, f64),
    /// A first guess of the static configuration.
    pub initial: Vec<f64>,
}

/// Where the parts of a catenary built from a [`CatenaryDesign`] are in its [`Mesh`].
#[derive(Clone, Debug)]
pub struct Layout {
    /// Index of the contact wire and the messenger in `Mesh::wires`.
    pub contact: usize,
    pub messenger: usize,
    /// Supports along the line [m], and the contact-wire and messenger node at each.
    pub supports: Vec<f64>,
    pub support_contact_nodes: Vec<usize>,
    pub support_messenger_nodes: Vec<usize>,
    /// Ground springs: steady arms and messenger supports (indices into `Mesh::springs`).
    pub steady_arms: Vec<usize>,
    pub messenger_supports: Vec<usize>,
    /// Design height of the contact wire at each dropper [m].
    pub dropper_heights: Vec<f64>,
    /// Design height of the messenger at each support [m].
    pub messenger_heights: Vec<f64>,
}

#[inline]
pub fn dof(node: usize, k: usize) -> usize {
    node * NODE_DOFS + k
}

impl Mesh {
    pub fn ndof(&self) -> usize {
        self.n_nodes * NODE_DOFS
    }

    /// The nodal coordinates of element `e` of wire `w`.
    #[inline]
    pub fn element_coords(&self, q: &[f64], w: usize, e: usize) -> ElementVector<D> {
        let wire = &self.wires[w];
        let (a, b) = (wire.nodes[e] * NODE_DOFS, wire.nodes[e + 1] * NODE_DOFS);
        let mut v = [[0.0; D]; 4];
        for i in 0..D {
            v[0][i] = q[a + i];
            v[1][i] = q[a + D + i];
            v[2][i] = q[b + i];
            v[3][i] = q[b + D + i];
        }
        v
    }

    #[inline]
    fn element_dofs(&self, w: usize, e: usize) -> [usize; 4] {
        let wire = &self.wires[w];
        let (a, b) = (wire.nodes[e] * NODE_DOFS, wire.nodes[e + 1] * NODE_DOFS);
        [a, a + D, b, b + D]
    }

    /// The vertical shape vector of wire `w` at `x`: the height there is
    /// `Σ s_k q[i_k]` over the pairs `(i_k, s_k)`, and a vertical point force F there
    /// loads the coordinate `i_k` by `F s_k` (the cubic Hermite shape functions of
    /// the element that holds `x`). `None` off the wire.
    pub fn vertical_shape(&self, w: usize, x: f64) -> Option<[(usize, f64); 4]> {
        let wire = &self.wires[w];
        let (e, xi) = wire.locate(x)?;
        let s = ancf::shape(wire.elements[e].length, xi);
        let (a, b) = (wire.nodes[e], wire.nodes[e + 1]);
        Some([(dof(a, Z), s[0]), (dof(a, D + Z), s[1]), (dof(b, Z), s[2]), (dof(b, D + Z), s[3])])
    }

    /// Dropper `i`: current length and unit vector from the contact-wire node to the
    /// messenger node.
    #[inline]
    pub fn dropper_geometry(&self, i: usize, q: &[f64]) -> (f64, [f64; D]) {
        let dr = &self.droppers[i];
        let (m, c) = (dr.messenger * NODE_DOFS, dr.contact * NODE_DOFS);
        let mut n = [0.0; D];
        for k in 0..D {
            n[k] = q[m + k] - q[c + k];
        }
        let d = ancf::dot(&n, &n).sqrt();
        for v in &mut n {
            *v /= d;
        }
        (d, n)
    }

    /// Tension of dropper `i` [N] (zero when slack).
    #[inline]
    pub fn dropper_tension(&self, i: usize, q: &[f64]) -> f64 {
        let (d, _) = self.dropper_geometry(i, q);
        let dr = &self.droppers[i];
        dr.force(d - dr.length)
    }

    /// Adds the internal forces (elastic forces of the wires, dropper tensions, ground
    /// springs) at `q` to `f`; the equilibrium is `f_int = f_ext`.
    pub fn add_internal_force(&self, q: &[f64], f: &mut [f64]) {
        self.add_wire_force(q, f);
        self.add_dropper_force(q, f);
        self.add_spring_force(q, f);
    }

    pub fn add_wire_force(&self, q: &[f64], f: &mut [f64]) {
        for (w, wire) in self.wires.iter().enumerate() {
            for (e, el) in wire.elements.iter().enumerate() {
                let qe = self.element_coords(q, w, e);
                let mut fe = [[0.0; D]; 4];
                el.add_elastic_force(&wire.section, &qe, &mut fe);
                for (k, start) in self.element_dofs(w, e).into_iter().enumerate() {
                    for i in 0..D {
                        f[start + i] += fe[k][i];
                    }
                }
            }
        }
    }

    pub fn add_dropper_force(&self, q: &[f64], f: &mut [f64]) {
        for (i, dr) in self.droppers.iter().enumerate() {
            let (d, n) = self.dropper_geometry(i, q);
            let t = dr.force(d - dr.length);
            if t != 0.0 {
                for k in 0..D {
                    // The tension pulls the contact wire towards the messenger.
                    f[dof(dr.contact, k)] -= t * n[k];
                    f[dof(dr.messenger, k)] += t * n[k];
                }
            }
        }
    }

    pub fn add_spring_force(&self, q: &[f64], f: &mut [f64]) {
        for s in &self.springs {
            let z = dof(s.node, Z);
            f[z] += s.stiffness * (q[z] - s.reference) - s.preload;
        }
    }

    /// Tangent stiffness of the wires and ground springs at `q`.
    pub fn assemble_structure_tangent(&self, q: &[f64], out: &mut Assembly) {
        for (w, wire) in self.wires.iter().enumerate() {
            for (e, el) in wire.elements.iter().enumerate() {
                let qe = self.element_coords(q, w, e);
                let k = el.tangent(&wire.section, &qe);
                let dofs = self.element_dofs(w, e);
                for (a, ka) in k.iter().enumerate() {
                    for (b, kab) in ka.iter().enumerate() {
                        for (i, kabi) in kab.iter().enumerate() {
                            for (j, &v) in kabi.iter().enumerate() {
                                out.add(dofs[a] + i, dofs[b] + j, v);
                            }
                        }
                    }
                }
            }
        }
        for s in &self.springs {
            let z = dof(s.node, Z);
            out.add(z, z, s.stiffness);
        }
    }

    /// Adds the tangent of a two-node axial element with force `t` and stiffness `k`
    /// between nodes `c` and `m` (unit vector `n` from c to m, length `d`):
    /// `k n nᵀ + t/d (I − n nᵀ)` in the pattern [[K, −K], [−K, K]].
    // Index loops: the block and component indices address several arrays at once.
    #[allow(clippy::needless_range_loop)]
    pub fn add_link_tangent(out: &mut Assembly, c: usize, m: usize, n: [f64; D], d: f64, k: f64, t: f64) {
        for i in 0..D {
            for j in 0..D {
                let kij = k * n[i] * n[j] + t / d * (if i == j { 1.0 } else { 0.0 } - n[i] * n[j]);
                out.add(dof(c, i), dof(c, j), kij);
                out.add(dof(m, i), dof(m, j), kij);
                out.add(dof(c, i), dof(m, j), -kij);
                out.add(dof(m, i), dof(c, j), -kij);
            }
        }
    }

    /// Tangent of the droppers at `q`, each taken taut when `all_taut` (the linear
    /// part of the dynamics), else as it is.
    pub fn assemble_dropper_tangent(&self, q: &[f64], all_taut: bool, out: &mut Assembly) {
        for (i, dr) in self.droppers.iter().enumerate() {
            let (d, n) = self.dropper_geometry(i, q);
            let e = d - dr.length;
            if !dr.is_slack(e) || all_taut {
                Self::add_link_tangent(out, dr.contact, dr.messenger, n, d, dr.stiffness, dr.force(e));
            }
        }
    }

    /// Mass matrix: consistent element masses and lumped masses.
    pub fn assemble_mass(&self) -> Assembly {
        let mut out = Assembly::new(self.ndof());
        for (w, wire) in self.wires.iter().enumerate() {
            for (e, el) in wire.elements.iter().enumerate() {
                let m = el.mass(wire.section.mass_per_length);
                let dofs = self.element_dofs(w, e);
                for a in 0..4 {
                    for b in 0..4 {
                        for i in 0..D {
                            out.add(dofs[a] + i, dofs[b] + i, m[a][b]);
                        }
                    }
                }
            }
        }
        for &(node, m) in &self.lumped {
            for i in 0..D {
                out.add(dof(node, i), dof(node, i), m);
            }
        }
        out
    }

    /// The weight of the wires and lumped masses as a load vector.
    pub fn gravity_load(&self) -> Vec<f64> {
        let mut f = vec![0.0; self.ndof()];
        for (w, wire) in self.wires.iter().enumerate() {
            let mut load = [0.0; D];
            load[Z] = -wire.section.mass_per_length * self.gravity;
            for (e, el) in wire.elements.iter().enumerate() {
                let mut fe = [[0.0; D]; 4];
                el.add_distributed_load(load, &mut fe);
                for (k, start) in self.element_dofs(w, e).into_iter().enumerate() {
                    for i in 0..D {
                        f[start + i] += fe[k][i];
                    }
                }
            }
        }
        for &(node, m) in &self.lumped {
            f[dof(node, Z)] -= m * self.gravity;
        }
        f
    }

    /// Total weight of everything modelled [N].
    pub fn total_weight(&self) -> f64 {
        let wires: f64 = self.wires.iter().map(|w| w.section.mass_per_length * w.elements.iter().map(|e| e.length).sum::<f64>()).sum();
        (wires + self.lumped.iter().map(|l| l.1).sum::<f64>()) * self.gravity
    }

    /// A straight horizontal wire of `elements` equal elements from `(x0, z)` to
    /// `(x0 + length, z)`, pinned at both ends, pre-stressed with `tension`, without
    /// gravity (the building block of the verification tests).
    pub fn single_wire(x0: f64, length: f64, z: f64, elements: usize, section: Section, tension: f64) -> Mesh {
        let n = elements + 1;
        let l = length / elements as f64;
        let x: Vec<f64> = (0..n).map(|i| x0 + i as f64 * l).collect();
        let mut initial = vec![0.0; n * NODE_DOFS];
        for (i, &xi) in x.iter().enumerate() {
            initial[dof(i, 0)] = xi;
            initial[dof(i, Z)] = z;
            initial[dof(i, D)] = 1.0;
        }
        let mut fixed = vec![false; n * NODE_DOFS];
        for node in [0, n - 1] {
            for i in 0..D {
                fixed[dof(node, i)] = true;
            }
        }
        Mesh {
            n_nodes: n,
            wires: vec![Wire { section, tension, nodes: (0..n).collect(), x, elements: vec![Element { length: l, prestress: tension }; elements] }],
            droppers: Vec::new(),
            springs: Vec::new(),
            lumped: Vec::new(),
            fixed,
            gravity: 0.0,
            rayleigh: (0.0, 0.0),
            initial,
        }
    }

    /// The mesh of a simple catenary (contact wire and messenger over its spans),
    /// before the form finding: dropper lengths and support preloads are first guesses.
    pub fn from_design(c: &CatenaryDesign) -> Result<(Mesh, Layout), String> {
        // Also bounds every size below (spans, droppers, stations).
        c.validate()?;
        // Stations: every support and dropper, the intervals between them divided
        // evenly into elements no longer than `element_length`.
        let supports = c.support_positions();
        let droppers = c.dropper_positions();
        let mut keys: Vec<f64> = supports.iter().chain(droppers.iter()).copied().collect();
        keys.sort_by(f64::total_cmp);
        keys.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
        let mut stations = Vec::with_capacity(c.station_count());
        stations.push(keys[0]);
        for w in keys.windows(2) {
            let n = ((w[1] - w[0]) / c.element_length - 1e-9).ceil().max(1.0) as usize;
            for k in 1..=n {
                stations.push(if k == n { w[1] } else { w[0] + (w[1] - w[0]) * k as f64 / n as f64 });
            }
        }
        let station_of = |x: f64| stations.partition_point(|&s| s < x - 1e-9);
        let ns = stations.len();
        let n_nodes = 2 * ns;
        let cw = |s: usize| 2 * s;
        let mw = |s: usize| 2 * s + 1;

        let g = GRAVITY;
        let h0 = c.contact_wire_height;
        let messenger_heights: Vec<f64> = c.supports.iter().map(|s| h0 + s.encumbrance).collect();
        // First guess of the messenger: in each span a parabola carrying both wires'
        // weight below the chord between its supports' heights.
        let w_total = (c.contact_wire.mass_per_length + c.messenger_wire.mass_per_length) * g;
        let messenger_guess = |x: f64| {
            let Some((i, local)) = c.span_at(x) else { return h0 };
            let span = &c.spans[i];
            let (ha, hb) = (messenger_heights[i], messenger_heights[i + 1]);
            let clearance = c.supports[i].encumbrance.min(c.supports[i + 1].encumbrance) - span.presag;
            let sag = (w_total * span.length * span.length / (8.0 * c.messenger_wire.tension)).min(0.8 * clearance);
            let xi = local / span.length;
            ha + (hb - ha) * xi - 4.0 * sag * xi * (1.0 - xi)
        };

        let mut initial = vec![0.0; n_nodes * NODE_DOFS];
        for (s, &x) in stations.iter().enumerate() {
            initial[dof(cw(s), 0)] = x;
            initial[dof(cw(s), Z)] = c.contact_wire_design_height(x);
            initial[dof(cw(s), D)] = 1.0;
            initial[dof(mw(s), 0)] = x;
            initial[dof(mw(s), Z)] = messenger_guess(x);
            initial[dof(mw(s), D)] = 1.0;
        }
        let mut fixed = vec![false; n_nodes * NODE_DOFS];
        for s in [0, ns - 1] {
            for node in [cw(s), mw(s)] {
                for i in 0..D {
                    fixed[dof(node, i)] = true;
                }
            }
        }
        let wire = |design: &super::design::Wire, nodes: Vec<usize>| Wire {
            section: Section { mass_per_length: design.mass_per_length, ea: design.ea, ei: design.ei },
            tension: design.tension,
            nodes,
            x: stations.clone(),
            elements: stations.windows(2).map(|w| Element { length: w[1] - w[0], prestress: design.tension }).collect(),
        };
        let wires = vec![wire(&c.contact_wire, (0..ns).map(cw).collect()), wire(&c.messenger_wire, (0..ns).map(mw).collect())];

        let mut mesh_droppers = Vec::with_capacity(droppers.len());
        let mut dropper_heights = Vec::with_capacity(droppers.len());
        for &x in &droppers {
            let s = station_of(x);
            let length = messenger_guess(x) - c.contact_wire_design_height(x);
            let stiffness = c.dropper_stiffness_for(length);
            mesh_droppers.push(Dropper { messenger: mw(s), contact: cw(s), stiffness, length, x, slack: c.dropper_slack });
            dropper_heights.push(c.contact_wire_design_height(x));
        }
        let mut springs = Vec::new();
        let (mut steady_arms, mut messenger_supports) = (Vec::new(), Vec::new());
        let mut lumped = Vec::new();
        let (mut sc, mut sm) = (Vec::new(), Vec::new());
        let (k_contact, m_contact) = (c.contact_support_stiffness(), c.contact_support_mass());
        for (i, &x) in supports.iter().enumerate() {
            let s = station_of(x);
            sc.push(cw(s));
            sm.push(mw(s));
            if i == 0 || i == c.span_count() {
                continue; // anchors
            }
            steady_arms.push(springs.len());
            springs.push(GroundSpring { node: cw(s), stiffness: k_contact, reference: h0, preload: 0.0 });
            messenger_supports.push(springs.len());
            springs.push(GroundSpring { node: mw(s), stiffness: c.messenger_support_stiffness, reference: messenger_heights[i], preload: 0.0 });
            if m_contact > 0.0 {
                lumped.push((cw(s), m_contact));
            }
        }
        let mut mesh =
            Mesh { n_nodes, wires, droppers: mesh_droppers, springs, lumped, fixed, gravity: g, rayleigh: (c.rayleigh_alpha, c.rayleigh_beta), initial };
        mesh.set_clamp_masses(c);
        Ok((
            mesh,
            Layout {
                contact: 0,
                messenger: 1,
                supports,
                support_contact_nodes: sc,
                support_messenger_nodes: sm,
                steady_arms,
                messenger_supports,
                dropper_heights,
                messenger_heights,
            },
        ))
    }

    /// Clamp masses and half of each dropper's mass at both its ends, for the current
    /// dropper lengths; steady-arm masses are kept.
    pub fn set_clamp_masses(&mut self, c: &CatenaryDesign) {
        let dropper_nodes: Vec<usize> = self.droppers.iter().flat_map(|d| [d.contact, d.messenger]).collect();
        self.lumped.retain(|(n, _)| !dropper_nodes.contains(n));
        for d in &self.droppers {
            let half = 0.5 * c.dropper_mass_per_length * d.length.max(0.0);
            let (mc, mm) = (c.clamp_mass_contact + half, c.clamp_mass_messenger + half);
            if mc > 0.0 {
                self.lumped.push((d.contact, mc));
            }
            if mm > 0.0 {
                self.lumped.push((d.messenger, mm));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::catenary::design::en50318_2018_simple_catenary;

    #[test]
    fn catenary_mesh_has_nodes_at_droppers_and_supports() {
        let c = en50318_2018_simple_catenary();
        let (m, layout) = Mesh::from_design(&c).unwrap();
        let cw = &m.wires[layout.contact];
        for d in &m.droppers {
            let s = cw.nodes.iter().position(|&n| n == d.contact).unwrap();
            assert!((cw.x[s] - d.x).abs() < 1e-9);
        }
        assert_eq!(m.droppers.len(), 90);
        assert!(cw.elements.iter().all(|e| e.length <= c.element_length + 1e-9));
        assert_eq!(layout.steady_arms.len(), 9);
        let (e, xi) = cw.locate(100.3).unwrap();
        assert!((cw.x[e] + xi * cw.elements[e].length - 100.3).abs() < 1e-9);
        assert!(cw.locate(-0.1).is_none() && cw.locate(550.1).is_none());
        // 90 droppers' clamps on both wires.
        assert_eq!(m.lumped.len(), 180);
        let mut bad = c.clone();
        bad.set_span_count(0).unwrap();
        assert!(Mesh::from_design(&bad).unwrap_err().contains("spans"));
    }
}
