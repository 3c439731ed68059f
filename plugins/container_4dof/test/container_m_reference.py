#!/usr/bin/python3
"""Independent line-by-line Python transcription of MSS container.m
(cybergalactic/MSS, CRAFT/SHIP/models/container.m, commit 23c307eb), used only to
produce the literal reference numbers in test_container_4dof_model.cpp.
Run: /usr/bin/python3 plugins/container_4dof/test/container_m_reference.py
Not part of the build."""
import math
import numpy as np


def sign(a):
    return float(a > 0) - float(a < 0)


def container(x, ui, verbose=False):
    assert len(x) == 10 and len(ui) == 2
    L = 175.0
    U = math.sqrt(x[0]**2 + x[1]**2)
    if U <= 0: raise ValueError('The ship must have speed greater than zero')
    if x[9] <= 0: raise ValueError('The propeller RPM must be greater than zero')
    delta_max = 10.0; Ddelta_max = 5.0; n_max = 160.0

    delta_c = ui[0]
    n_c = ui[1] / 60 * L / U
    u = x[0] / U; v = x[1] / U
    p = x[6] * L / U; r = x[2] * L / U
    phi = x[7]; psi = x[5]
    delta = x[8]; n = x[9] / 60 * L / U

    m = 0.00792; mx = 0.000238; my = 0.007049
    Ix = 0.0000176; alphay = 0.05; lx = 0.0313
    ly = 0.0313; Iz = 0.000456
    Jx = 0.0000034; Jz = 0.000419
    g = 9.81; nabla = 21222.0
    AR = 33.0376; Delta = 1.8219; D = 6.533; GM = 0.3 / L
    rho = 1025.0; t = 0.175
    W = rho * g * nabla / (rho * L**2 * U**2 / 2)

    Xuu = -0.0004226; Xvr = -0.00311; Xrr = 0.00020
    Xphiphi = -0.00020; Xvv = -0.00386
    Kv = 0.0003026; Kr = -0.000063; Kp = -0.0000075
    Kphi = -0.000021; Kvvv = 0.002843; Krrr = -0.0000462
    Kvvr = -0.000588; Kvrr = 0.0010565; Kvvphi = -0.0012012
    Kvphiphi = -0.0000793; Krrphi = -0.000243; Krphiphi = 0.00003569
    Yv = -0.0116; Yr = 0.00242; Yp = 0.0
    Yphi = -0.000063; Yvvv = -0.109; Yrrr = 0.00177
    Yvvr = 0.0214; Yvrr = -0.0405; Yvvphi = 0.04605
    Yvphiphi = 0.00304; Yrrphi = 0.009325; Yrphiphi = -0.001368
    Nv = -0.0038545; Nr = -0.00222; Np = 0.000213
    Nphi = -0.0001424; Nvvv = 0.001492; Nrrr = -0.00229
    Nvvr = -0.0424; Nvrr = 0.00156; Nvvphi = -0.019058
    Nvphiphi = -0.0053766; Nrrphi = -0.0038592; Nrphiphi = 0.0024195
    kk = 0.631; epsilon = 0.921; xR = -0.5
    wp = 0.184; tau = 1.09; xp = -0.526
    cpv = 0.0; cpr = 0.0; ga = 0.088
    cRr = -0.156; cRrrr = -0.275; cRrrv = 1.96
    cRX = 0.71; aH = 0.237; zR = 0.033
    xH = -0.48

    m11 = m + mx; m22 = m + my; m32 = -my * ly; m42 = my * alphay
    m33 = Ix + Jx; m44 = Iz + Jz

    if abs(delta_c) >= delta_max * math.pi / 180:
        delta_c = sign(delta_c) * delta_max * math.pi / 180
    delta_dot = delta_c - delta
    if abs(delta_dot) >= Ddelta_max * math.pi / 180:
        delta_dot = sign(delta_dot) * Ddelta_max * math.pi / 180

    n_c = n_c * U / L
    n = n * U / L
    if abs(n_c) >= n_max / 60:
        n_c = sign(n_c) * n_max / 60
    Tm = 5.65 / n if n > 0.3 else 18.83
    n_dot = 1 / Tm * (n_c - n) * 60

    vR = ga * v + cRr * r + cRrrr * r**3 + cRrrv * r**2 * v
    uP = u * ((1 - wp) + tau * ((v + xp * r)**2 + cpv * v + cpr * r))
    J = uP * U / (n * D)
    KT = 0.527 - 0.455 * J
    uR = uP * epsilon * math.sqrt(1 + 8 * kk * KT / (math.pi * J**2))
    alphaR = delta + math.atan(vR / uR)
    FN = -((6.13 * Delta) / (Delta + 2.25)) * (AR / L**2) * (uR**2 + vR**2) * math.sin(alphaR)
    T = 2 * rho * D**4 / (U**2 * L**2 * rho) * KT * n * abs(n)

    X = (Xuu * u**2 + (1 - t) * T + Xvr * v * r + Xvv * v**2 + Xrr * r**2 + Xphiphi * phi**2
         + cRX * FN * math.sin(delta) + (m + my) * v * r)
    Y = (Yv * v + Yr * r + Yp * p + Yphi * phi + Yvvv * v**3 + Yrrr * r**3 + Yvvr * v**2 * r
         + Yvrr * v * r**2 + Yvvphi * v**2 * phi + Yvphiphi * v * phi**2 + Yrrphi * r**2 * phi
         + Yrphiphi * r * phi**2 + (1 + aH) * FN * math.cos(delta) - (m + mx) * u * r)
    K = (Kv * v + Kr * r + Kp * p + Kphi * phi + Kvvv * v**3 + Krrr * r**3 + Kvvr * v**2 * r
         + Kvrr * v * r**2 + Kvvphi * v**2 * phi + Kvphiphi * v * phi**2 + Krrphi * r**2 * phi
         + Krphiphi * r * phi**2 - (1 + aH) * zR * FN * math.cos(delta) + mx * lx * u * r
         - W * GM * phi)
    N = (Nv * v + Nr * r + Np * p + Nphi * phi + Nvvv * v**3 + Nrrr * r**3 + Nvvr * v**2 * r
         + Nvrr * v * r**2 + Nvvphi * v**2 * phi + Nvphiphi * v * phi**2 + Nrrphi * r**2 * phi
         + Nrphiphi * r * phi**2 + (xR + aH * xH) * FN * math.cos(delta))

    detM = m22 * m33 * m44 - m32**2 * m44 - m42**2 * m33
    xdot = np.array([
        X * (U**2 / L) / m11,
        -((-m33 * m44 * Y + m32 * m44 * K + m42 * m33 * N) / detM) * (U**2 / L),
        ((-m42 * m33 * Y + m32 * m42 * K + N * m22 * m33 - N * m32**2) / detM) * (U**2 / L**2),
        (math.cos(psi) * u - math.sin(psi) * math.cos(phi) * v) * U,
        (math.sin(psi) * u + math.cos(psi) * math.cos(phi) * v) * U,
        math.cos(phi) * r * (U / L),
        ((-m32 * m44 * Y + K * m22 * m44 - K * m42**2 + m32 * m42 * N) / detM) * (U**2 / L**2),
        p * (U / L),
        delta_dot,
        n_dot])
    if verbose:
        for name, val in [('U', U), ('u', u), ('v', v), ('r', r), ('p', p), ('phi', phi),
                          ('n_rps', n), ('n_c_rps', n_c), ('Tm', Tm), ('n_dot', n_dot),
                          ('delta_c_sat', delta_c), ('delta_dot', delta_dot), ('W', W),
                          ('vR', vR), ('uP', uP), ('J', J), ('KT', KT), ('uR', uR),
                          ('alphaR', alphaR), ('FN', FN), ('T', T),
                          ('X', X), ('Y', Y), ('K', K), ('N', N), ('detM', detM)]:
            print(f'{name:12s} = {val:.17g}')
        # cross-check the closed-form solve against numpy
        M = np.array([[m22, m32, m42], [m32, m33, 0.0], [m42, 0.0, m44]])
        a = np.linalg.solve(M, [Y, K, N])
        print('solve(M,[Y K N]) (v_dot\', p_dot\', r_dot\') =', [f'{q:.17g}' for q in a])
        for i, val in enumerate(xdot):
            print(f'xdot[{i}] = {val:.17g}')
    return xdot, U


def rk4(x, ui, h):
    k1, _ = container(x, ui)
    k2, _ = container(x + h / 2 * k1, ui)
    k3, _ = container(x + h / 2 * k2, ui)
    k4, _ = container(x + h * k3, ui)
    return x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


def steady_u(n_rpm):
    lo, hi = 0.5, 20.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        xd, _ = container(np.array([mid, 0, 0, 0, 0, 0, 0, 0, 0, n_rpm]), [0.0, n_rpm])
        if xd[0] > 0: lo = mid
        else: hi = mid
    return 0.5 * (lo + hi)


def turning_circle(n_rpm=80.0, delta_deg=10.0, h=0.1, t_end=600.0):
    u0 = steady_u(n_rpm)
    x = np.array([u0, 0, 0, 0, 0, 0, 0, 0, 0, n_rpm], dtype=float)
    ui = [math.radians(delta_deg), n_rpm]
    tactical = None; advance = None; prev = x.copy()
    steps = int(round(t_end / h))
    for k in range(steps):
        x = rk4(x, ui, h)
        if advance is None and prev[5] < math.pi / 2 <= x[5]:
            f = (math.pi / 2 - prev[5]) / (x[5] - prev[5])
            advance = prev[3] + f * (x[3] - prev[3])
        if tactical is None and prev[5] < math.pi <= x[5]:
            f = (math.pi - prev[5]) / (x[5] - prev[5])
            tactical = prev[4] + f * (x[4] - prev[4])
        prev = x.copy()
    return u0, x, advance, tactical


if __name__ == '__main__':
    x = [7.0, 0.3, 0.005, 0.0, 0.0, 0.0, 0.01, 0.05, math.radians(5), 70.0]
    ui = [math.radians(10), 80.0]
    print('--- point check state ---')
    container(x, ui, verbose=True)
    print('--- steady straight run ---')
    for nn in (70.0, 80.0):
        print(f'steady u at n = {nn} rpm: {steady_u(nn):.12g} m/s')
    u0, xe, adv, tac = turning_circle()
    print('--- turning circle n=80, delta_c=10 deg, RK4 h=0.1, 600 s ---')
    print(f'u0 = {u0:.12g}')
    print('final state', [f'{q:.10g}' for q in xe])
    print(f'r_final = {xe[2]:.10g} rad/s = {math.degrees(xe[2]):.10g} deg/s')
    print(f'phi_final = {math.degrees(xe[7]):.10g} deg, U_final = {math.hypot(xe[0], xe[1]):.10g}')
    print(f'advance = {adv:.10g} m, tactical diameter = {tac:.10g} m')
    U = math.hypot(xe[0], xe[1])
    print(f'steady turning diameter 2U/r = {2 * U / xe[2]:.10g} m')
