"""Physics of the Wheelset FMU against closed forms and an independent linear model.

Every reference number here is computed in this file from the textbook formulas
(Klingel; Shabana, *Mathematical Foundation of Railroad Vehicle Systems*, Sections
1.3-1.5 and Chapter 6; Wickens' linear wheelset), never read from the FMU.
"""

from __future__ import annotations

import math

import fmpy
import numpy as np
import pytest

R0, E, GAMMA = 0.46, 0.75, 0.05  # FMU defaults: radius, contact semi-distance, conicity
MASS, IZZ, IYY = 1813.0, 1120.0, 112.0
G = 9.80665
LOAD = 91307.0

FREE = {"primary.kx": 0.0, "primary.ky": 0.0, "primary.cx": 0.0, "primary.cy": 0.0}
LINEAR = {"creep.saturation": False}

Y, YAW = "wheelset[1].y", "wheelset[1].yaw"


def simulate(fmu, stop, start, outputs=(Y, YAW), dt=1e-3, tol=None):
    kw = {} if tol is None else {"relative_tolerance": tol}
    return fmpy.simulate_fmu(str(fmu), stop_time=stop, output_interval=dt, start_values=start, output=list(outputs), **kw)


def klingel(gamma, r0=R0, e=E):
    """Klingel's kinematic wavelength, Shabana Eq. 1.17."""
    return 2 * math.pi * math.sqrt(r0 * e / gamma)


def roll_coefficient(gamma, r0=R0, e=E):
    """Roll per lateral displacement of a coned wheelset on knife-edge rails, dφ/dy =
    γ/(e − r0γ) (both contact conditions, first order), and the effective conicity
    γe = γe/(e − r0γ) of the rolling radius difference Δr = 2γe·y it implies."""
    sigma = gamma / (e - r0 * gamma)
    return sigma, sigma * e


def rolling_slip_factor(gamma, r0=R0, e=E):
    """Klingel assumes the wheelset translates: ẏ = Vψ. The material point at the
    contact also moves laterally with the roll rate, r0·φ̇ = r0·σ·ẏ, and its vertical
    velocity e·φ̇ projects on the contact plane tilted by tan δ0 = γ, so pure rolling
    reads ẏ·(1 + σ(r0 + γe)) = Vψ."""
    sigma, _ = roll_coefficient(gamma, r0, e)
    return 1 + sigma * (r0 + gamma * e)


def kinematic_wavelength(gamma, r0=R0, e=E):
    """From ψ̇ = −Vγe·y/(r0 e) and a·ẏ = Vψ: λ = 2π√(r0 e a/γe) = 2π√(r0 e (1 + γ²)/γ);
    the roll terms of order r0γ/e cancel, leaving Klingel's formula times √(1 + γ²)."""
    _, gamma_e = roll_coefficient(gamma, r0, e)
    return 2 * math.pi * math.sqrt(r0 * e * rolling_slip_factor(gamma, r0, e) / gamma_e)


def crossings(t, y):
    """Times of the downward zero crossings of y (linear interpolation)."""
    i = np.nonzero((y[:-1] > 0) & (y[1:] <= 0))[0]
    return t[i] - y[i] * (t[i + 1] - t[i]) / (y[i + 1] - y[i])


def fit_harmonic(t, y, omega):
    """Amplitude and phase of y ≈ A sin(ωt + φ) by least squares."""
    m = np.column_stack([np.sin(omega * t), np.cos(omega * t), np.ones_like(t)])
    a, b, _ = np.linalg.lstsq(m, y, rcond=None)[0]
    return math.hypot(a, b), math.atan2(b, a)


@pytest.mark.parametrize("gamma", [0.05, 0.1, 0.2])
def test_kinematic_wavelength(wheelset_fmu, gamma):
    V = 5.0
    lam_exact = kinematic_wavelength(gamma)
    assert lam_exact == pytest.approx(klingel(gamma) * math.sqrt(1 + gamma**2), rel=1e-12)
    stop = 6 * lam_exact / V
    r = simulate(wheelset_fmu, stop, {"speed": V, "wheel.conicity": gamma, "init.y": 1e-3, **FREE, **LINEAR})
    tc = crossings(r["time"], r[Y])
    assert len(tc) >= 4
    lam = V * np.mean(np.diff(tc))
    # The pure-rolling kinematics of the model, within 0.2 %.
    assert lam == pytest.approx(lam_exact, rel=2e-3)
    # Klingel's formula itself: within 1 % for γ ≤ 0.1 (0.13 % at γ = 0.05).
    if gamma <= 0.1:
        assert lam == pytest.approx(klingel(gamma), rel=1e-2)


def test_kinematic_amplitudes_and_phase(wheelset_fmu):
    """A_y = V A_ψ / ω_h with the same slip factor; ψ leads y by π/2 (ẏ ∝ Vψ for a
    yaw angle positive to the left)."""
    V = 5.0
    omega = 2 * math.pi * V / kinematic_wavelength(GAMMA)
    r = simulate(wheelset_fmu, 4 * kinematic_wavelength(GAMMA) / V, {"speed": V, "init.y": 2e-3, **FREE, **LINEAR})
    t = r["time"]
    ay, py = fit_harmonic(t, r[Y], omega)
    apsi, ppsi = fit_harmonic(t, r[YAW], omega)
    assert ay == pytest.approx(V * apsi / (omega * rolling_slip_factor(GAMMA)), rel=1e-2)
    dphase = (ppsi - py + math.pi) % (2 * math.pi) - math.pi
    assert dphase == pytest.approx(math.pi / 2, abs=math.radians(2))


def test_zero_conicity_does_not_centre(wheelset_fmu):
    """Shabana Fig. 1.13b: cylindrical wheels have no restoring mechanism. Offset
    without yaw: the wheelset stays where it is; with a small yaw it runs off in a
    straight line, ẏ = Vψ0, and never comes back."""
    V = 5.0
    r = simulate(wheelset_fmu, 10.0, {"speed": V, "wheel.conicity": 0.0, "init.y": 2e-3, **FREE, **LINEAR})
    assert np.all(np.abs(r[Y] - 2e-3) < 1e-9)
    psi0 = 2e-4
    r = simulate(wheelset_fmu, 10.0, {"speed": V, "wheel.conicity": 0.0, "init.yaw": psi0, "limit.y": 0.05, **FREE, **LINEAR})
    y = r[Y]
    assert np.all(np.diff(y[100:]) > 0), "the wheelset turned back"
    assert y[-1] == pytest.approx(V * psi0 * 10.0, rel=0.02)


# --- stability ------------------------------------------------------------------

KX = KY = 1e6  # soft primary springs per axlebox, so that the critical speed is ~100 m/s
STABILITY = {"primary.kx": KX, "primary.ky": KY, "primary.cx": 0.0, "primary.cy": 0.0, **LINEAR}


def creep_coefficients(fmu):
    """f11 and f22 as the FMU computed them from Hertz and Kalker's table (the Hertz and
    Kalker values themselves are tested in the Rust unit tests)."""
    r = simulate(fmu, 1e-3, {}, outputs=("creep.f11", "creep.f22"))
    return r["creep.f11"][0], r["creep.f22"][0]


def linear_model(V, f11, f22, kx=KX, ky=KY, b=1.0):
    """Linearised lateral/yaw equations of the wheelset (Wickens; Shabana Ch. 6):

        m ÿ + 2 f22' a ẏ/V + (2ky + kg) y − 2 f22' ψ = 0
        Iz ψ̈ + (2 f11 e²/V) ψ̇ + (Iy V/r0) σ ẏ + 2 kx b² ψ + (2 f11 e γe/r0) y = 0

    with f22' = f22 cos²δ0 (the contact plane tilts by the cone angle), a the rolling-
    slip factor, σ and γe the roll coefficient and effective conicity above, the
    gravitational stiffness kg = 2Wγ/e (roll of the normals and load transfer of the
    shifted contact points, each about Wγ/e) and the gyroscopic yaw moment Iy Ω φ̇
    with Ω = V/r0, φ̇ = σẏ.
    """
    w = LOAD + MASS * G
    f22c = f22 / (1 + GAMMA**2)
    a = rolling_slip_factor(GAMMA)
    sigma, gamma_e = roll_coefficient(GAMMA)
    kg = 2 * w * GAMMA / E
    M = np.diag([MASS, IZZ])
    C = np.array([[2 * f22c * a / V, 0.0], [IYY * V / R0 * sigma, 2 * f11 * E**2 / V]])
    K = np.array([[2 * ky + kg, -2 * f22c], [2 * f11 * E * gamma_e / R0, 2 * kx * b * b]])
    mi = np.linalg.inv(M)
    return np.block([[np.zeros((2, 2)), np.eye(2)], [-mi @ K, -mi @ C]])


def critical_speed(f11, f22):
    growth = lambda V: np.linalg.eigvals(linear_model(V, f11, f22)).real.max()
    lo, hi = 20.0, 400.0
    assert growth(lo) < 0 < growth(hi)
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if growth(mid) > 0 else (mid, hi)
    return 0.5 * (lo + hi)


def growth_and_frequency(r):
    """Growth rate from the peaks of y, and the oscillation frequency."""
    t, y = r["time"], r[Y]
    i = np.nonzero((y[1:-1] > y[:-2]) & (y[1:-1] >= y[2:]) & (y[1:-1] > 0))[0] + 1
    tp, yp = t[i][1:], y[i][1:]
    return np.polyfit(tp, np.log(yp), 1)[0], 1.0 / np.mean(np.diff(tp))


def test_critical_speed_from_the_linear_model(wheelset_fmu):
    f11, f22 = creep_coefficients(wheelset_fmu)
    vc = critical_speed(f11, f22)
    assert 50 < vc < 200
    for factor in (0.9, 1.1):
        V = factor * vc
        r = simulate(wheelset_fmu, 3.0, {"speed": V, "init.y": 5e-4, **STABILITY})
        sigma, freq = growth_and_frequency(r)
        ev = np.linalg.eigvals(linear_model(V, f11, f22))
        lead = ev[np.argmax(ev.real)]
        if factor < 1:
            assert sigma < -0.5, f"the oscillation does not decay at {V:.1f} m/s (σ = {sigma:.2f}/s)"
        else:
            assert sigma > 0.5, f"the oscillation does not grow at {V:.1f} m/s (σ = {sigma:.2f}/s)"
        # The nonlinear FMU and the linear model agree on the hunting mode.
        assert sigma == pytest.approx(lead.real, abs=0.25)
        assert freq == pytest.approx(abs(lead.imag) / (2 * math.pi), rel=0.01)


# --- curving --------------------------------------------------------------------


def pure_rolling_offset(radius, gamma=GAMMA):
    """y = −r0 e/(γR): a left-hand curve (R > 0) moves the wheelset to the right. This
    is the classical offset (Shabana Section 1.5); the rolled wheelset's effective
    conicity γe = γ/(1 − r0γ/e) makes the model's offset smaller by r0γ/e (3 % at
    γ = 0.05, 6 % at 0.1), which the tests take into account."""
    return -R0 * E / (gamma * radius)


def model_rolling_offset(radius, gamma=GAMMA):
    return pure_rolling_offset(radius, roll_coefficient(gamma)[1])


@pytest.mark.parametrize("radius,gamma", [(1200.0, 0.05), (600.0, 0.1), (-1200.0, 0.05)])
def test_free_wheelset_curves_at_the_pure_rolling_offset(wheelset_fmu, radius, gamma):
    """Released on the centreline, the free wheelset oscillates kinematically about
    the pure-rolling offset (the kinematic mode of a free wheelset is undamped at low
    speed, Shabana Section 1.3); released at the offset, it stays there."""
    V = 5.0
    y_eq = model_rolling_offset(radius, gamma)
    assert y_eq == pytest.approx(pure_rolling_offset(radius, gamma), rel=R0 * gamma / E + 1e-12)
    start = {"speed": V, "track.radius": radius, "wheel.conicity": gamma, "limit.y": 0.05, **FREE, **LINEAR}
    r = simulate(wheelset_fmu, 5 * kinematic_wavelength(gamma) / V, start, dt=1e-2)
    t, y = r["time"], r[Y]
    tc = crossings(t, -(y - y_eq) * np.sign(y_eq))
    window = (t >= tc[0]) & (t < tc[-1])
    assert np.mean(y[window]) == pytest.approx(y_eq, rel=0.03)
    r = simulate(wheelset_fmu, 20.0, {**start, "init.y": y_eq}, dt=1e-2)
    assert np.max(np.abs(r[Y] - y_eq)) < 0.03 * abs(y_eq)


@pytest.mark.parametrize("factor", [0.5, 1.0, 1.3])
def test_uncompensated_acceleration_is_carried_by_rails_and_suspension(wheelset_fmu, factor):
    """Steady curving on a canted curve: the rails (ΣY) and the primary suspension
    (2 k_y y) carry the mass of the wheelset and of the frame's share (load/g) times
    the uncompensated lateral acceleration a = V²/R·cos θ − g·sin θ in the track plane
    (Shabana Section 1.5), which vanishes at the balance speed V_b = √(g R h/G)."""
    radius, h = 1200.0, 0.15
    ky = 3.884e6
    vb = math.sqrt(G * radius * h / (2 * E))
    assert vb == pytest.approx(34.3, abs=0.1)
    V = factor * vb
    theta = math.asin(h / (2 * E))
    a_unc = V**2 / radius * math.cos(theta) - G * math.sin(theta)
    outs = (Y, "wheelset[1].sumY", "wheelset[1].vy")
    r = simulate(wheelset_fmu, 3.0, {"speed": V, "track.radius": radius, "track.superelevation": h}, outputs=outs, dt=1e-2)
    assert abs(r["wheelset[1].vy"][-1]) < 1e-6, "not settled"
    carried = r["wheelset[1].sumY"][-1] - 2 * ky * r[Y][-1]
    m_total = MASS + LOAD / G
    assert carried == pytest.approx(m_total * a_unc, abs=max(1.0, 0.01 * m_total * abs(a_unc)))


def test_static_load_and_derailment_quotient_on_tangent_track(wheelset_fmu):
    outs = ("wheelset[1].left.Q", "wheelset[1].right.Q", "wheelset[1].left.YQ", "wheelset[1].left.N")
    r = simulate(wheelset_fmu, 0.01, {}, outputs=outs)
    w = LOAD + MASS * G
    assert r[outs[0]][-1] + r[outs[1]][-1] == pytest.approx(w, rel=1e-9)
    # The static spin of a coned wheel (±Ω sin δ0) adds lateral creep forces that
    # cancel over the axle; without creep, Y/Q of the normal force alone is tan δ0 = γ.
    assert r[outs[2]][-1] != pytest.approx(GAMMA, rel=1e-3)
    r = simulate(wheelset_fmu, 0.01, {"creep.scale": 0.0}, outputs=outs)
    assert r[outs[2]][-1] == pytest.approx(GAMMA, rel=1e-9)
    assert r[outs[3]][-1] == pytest.approx(0.5 * w * math.sqrt(1 + GAMMA**2), rel=1e-9)


def test_traction_torque_gives_the_creep_force(wheelset_fmu):
    """Steady traction: T = r0 ΣFx, and ξx = −Fx/f11 per wheel (Kalker's linear law).
    The spin moments (f33 φ about the tilted normals) brake the axle by about
    0.6 N·m, 1.2e-4 of this torque."""
    T = 5000.0
    outs = ("wheelset[1].traction_force", "wheelset[1].left.creepage.x", "creep.f11")
    r = simulate(wheelset_fmu, 1.0, {"traction_torque": T, **LINEAR}, outputs=outs)
    fx = r[outs[0]][-1]
    assert fx == pytest.approx(T / R0, rel=2e-4)
    assert fx < T / R0
    assert r[outs[1]][-1] == pytest.approx(-0.5 * fx / r[outs[2]][-1], rel=1e-3)


def test_saturation_limits_the_creep_force_at_mu_n(wheelset_fmu):
    """A torque far beyond adhesion: the wheel spins up and the creep force stays at
    μN (Shen-Hedrick-Elkins tends to μN for large creepage)."""
    mu = 0.3
    outs = ("wheelset[1].traction_force", "wheelset[1].left.N", "wheelset[1].right.N")
    r = simulate(wheelset_fmu, 0.5, {"traction_torque": 50e3, "friction.mu": mu}, outputs=outs)
    n = r[outs[1]][-1] + r[outs[2]][-1]
    assert r[outs[0]][-1] == pytest.approx(mu * n, rel=0.02)
    assert r[outs[0]][-1] < mu * n


def test_result_converges_as_the_tolerance_tightens(wheelset_fmu):
    """Hunting transient at 90 m/s: the error against a tight reference falls with
    the relative tolerance of fmi2SetupExperiment (second order under per-step error
    control: about tol^(2/3), a factor 20 per factor 100 of tolerance). Communication
    steps of 50 ms leave the step size to the error control."""
    start = {"speed": 90.0, "init.y": 3e-3, "primary.kx": KX, "primary.ky": KY, "solver.max_step": 0.05}
    run = lambda tol: simulate(wheelset_fmu, 1.0, start, dt=0.05, tol=tol)[Y]
    ref = run(1e-11)
    errs = [np.max(np.abs(run(tol) - ref)) for tol in (1e-3, 1e-5, 1e-7)]
    assert errs[0] < 3e-4
    assert errs[1] < errs[0] / 5 and errs[2] < errs[1] / 5, errs


@pytest.mark.parametrize("method", ["TR-BDF2", "BDF2"])
def test_speed_input_changed_every_step(wheelset_fmu, method):
    """As in a coupling with a traction model: the speed ramps from 10 to 40 m/s over
    2 s, set at every 1 ms communication point. The distance is the sum of V·h over
    the steps (the input is held over each step: the two-step BDF2 moves its history
    onto the new input's trajectory), and the free-rolling wheels follow with
    Ω = V/r0."""
    t = np.linspace(0.0, 3.0, 3001)
    speed = np.clip(10.0 + 15.0 * t, 10.0, 40.0)
    signal = np.array(list(zip(t, speed)), dtype=[("time", float), ("speed", float)])
    r = fmpy.simulate_fmu(str(wheelset_fmu), stop_time=3.0, output_interval=1e-3, start_values={"speed": 10.0, "solver.method": method},
                          input=signal, output=["distance", "wheelset[1].omega"])
    assert r["time"][-1] == pytest.approx(3.0)
    assert r["distance"][-1] == pytest.approx(np.sum(speed[:-1]) * 1e-3, rel=1e-9)
    assert r["wheelset[1].omega"][-1] * R0 == pytest.approx(40.0, rel=1e-4)


def test_saturated_creep_forces_respect_the_friction_limit(wheelset_fmu):
    """A large yaw angle at low speed saturates the creep forces and transfers load
    between the wheels; on each wheel the longitudinal creep force stays within μN of
    that wheel's own normal force."""
    mu = 0.36
    outs = [f"wheelset[1].{s}.{q}" for s in ("left", "right") for q in ("Fx", "N")]
    r = simulate(wheelset_fmu, 0.2, {"speed": 5.0, "init.yaw": 0.02, "friction.mu": mu}, outputs=outs)
    for side in ("left", "right"):
        fx, n = r[f"wheelset[1].{side}.Fx"], r[f"wheelset[1].{side}.N"]
        assert np.all(np.abs(fx) <= mu * n * (1 + 1e-9)), side
    assert np.max(np.abs(r["wheelset[1].left.Fx"])) > 0.5 * mu * r["wheelset[1].left.N"][0]


def test_loose_tolerance_stays_close_under_traction(wheelset_fmu):
    """Traction beyond adhesion at 5 m/s: the wheel spins up. A loose tolerance must
    give the same spin-up as a tight one (an integrator that accepts a wrong Newton
    solution would not)."""
    start = {"speed": 5.0, "traction_torque": 25e3, "init.y": 3e-3}
    outs = ("wheelset[1].omega", "wheelset[1].traction_force")
    loose = simulate(wheelset_fmu, 2.0, start, outputs=outs, tol=1e-4)
    tight = simulate(wheelset_fmu, 2.0, start, outputs=outs, tol=1e-8)
    assert loose[outs[0]][-1] == pytest.approx(tight[outs[0]][-1], rel=1e-3)
    assert loose[outs[1]][-1] == pytest.approx(tight[outs[1]][-1], rel=1e-3)


def test_curving_quantities(wheelset_fmu):
    """Balance speed √(g R h/G) = 34.30 m/s for R = 1200 m, h = 150 mm, G = 1.5 m
    (Shabana Section 1.5), and the cant deficiency G V²/(g R) − h at 200 km/h; a
    right-hand curve with the cant mirrored reads the same."""
    outs = ("track.balance_speed", "track.cant_deficiency")
    v = 200 / 3.6
    for radius, h in ((1200.0, 0.15), (-1200.0, -0.15)):
        r = simulate(wheelset_fmu, 1e-3, {"speed": v, "track.radius": radius, "track.superelevation": h}, outputs=outs)
        assert r[outs[0]][0] == pytest.approx(math.sqrt(G * 1200.0 * 0.15 / 1.5), rel=1e-12)
        assert r[outs[0]][0] == pytest.approx(34.30, abs=0.01)
        assert r[outs[1]][0] == pytest.approx(1.5 * v**2 / (G * 1200.0) - 0.15, rel=1e-12)
    r = simulate(wheelset_fmu, 1e-3, {}, outputs=outs)
    assert r[outs[0]][0] == 0.0 and r[outs[1]][0] == 0.0
