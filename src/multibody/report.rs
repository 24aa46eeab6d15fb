//! The text report of `railfmu vehicle`: the static equilibrium (wheel loads,
//! element forces and static deflections, body heights) and the linearised modes.

use super::element::Kind;
use super::modes::modes;
use super::statics::at_rest;
use super::vehicle::Vehicle;
use std::fmt::Write;

/// CSV sections, each headed by a `#` line.
pub fn report(vehicle: &Vehicle, speed: f64) -> Result<String, String> {
    let (_, e) = at_rest(vehicle, 0.0)?;
    let mut out = String::new();
    let w = |out: &mut String, s: String| out.push_str(&s);
    w(
        &mut out,
        format!("# {}: static equilibrium on tangent track\n# wheel loads\nwheelset,side,Q_N,N_N,Y_N,contact_angle_deg,rolling_radius_m\n", vehicle.name),
    );
    for (k, c) in e.contacts.iter().enumerate() {
        let name = &vehicle.bodies[vehicle.wheelsets[k].body].name;
        for (side, f) in [("left", &c.left), ("right", &c.right)] {
            let angle = f.geometry.sin_angle.atan2(f.geometry.cos_angle).to_degrees();
            w(&mut out, format!("{name},{side},{:.1},{:.1},{:.1},{angle:.3},{:.6}\n", f.vertical, f.normal, f.lateral, f.geometry.radius));
        }
    }
    out.push_str("# suspension: force on the second body in the first body's axes, static deflection = force/stiffness\n");
    out.push_str("element,between,force_x,force_y,force_z,deflection_x,deflection_y,deflection_z\n");
    for (el, st) in vehicle.elements.iter().zip(&e.elements) {
        let f = st.deflection.force;
        let k = match &el.kind {
            Kind::SpringDamper(s) => s.stiffness,
            Kind::Rotational(r) => r.stiffness,
            Kind::BumpStop(_) => nalgebra::Vector3::zeros(),
        };
        let d = |i: usize| if k[i] > 0.0 { format!("{:.6}", f[i] / k[i]) } else { String::new() };
        let between = format!("{}-{}", vehicle.bodies[el.a].name, vehicle.bodies[el.b].name);
        w(&mut out, format!("{},{between},{:.1},{:.1},{:.1},{},{},{}\n", el.name, f.x + 0.0, f.y + 0.0, f.z + 0.0, d(0), d(1), d(2)));
    }
    out.push_str("# bodies: centre of gravity above the rails and displacement from the nominal configuration\nbody,mass_kg,height_m,y_m,z_m,roll_rad,pitch_rad,yaw_rad\n");
    for (b, q) in vehicle.bodies.iter().zip(&e.q) {
        let pitch = if b.role == super::body::Role::Wheelset { 0.0 } else { q[4] };
        w(&mut out, format!("{},{},{:.6},{:.3e},{:.3e},{:.3e},{:.3e},{:.3e}\n", b.name, b.mass, b.height + q[2], q[1], q[2], q[3], pitch, q[5]));
    }
    let (_, list) = modes(vehicle, speed)?;
    let _ = writeln!(out, "# linearised modes at {speed} m/s ({:.1} km/h) on tangent track\nfrequency_Hz,damping_ratio,name,participation", speed * 3.6);
    for m in list {
        let parts: Vec<String> = m.participation.iter().map(|(n, s)| format!("{n} {:.0}%", s * 100.0)).collect();
        let _ = writeln!(out, "{:.4},{:.4},{},{}", m.frequency, m.damping_ratio, m.name, parts.join("; "));
    }
    Ok(out)
}
