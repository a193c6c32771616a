"""An independent rigid flap-lag blade in hover, written for the tests.

The model of Ormiston & Hodges ("Linear flap-lag dynamics of hingeless
helicopter rotor blades in hover", J. AHS 17(2), 1972): a rigid blade on a
flap hinge and then a lag hinge at the offset ``e``, restrained by springs
``K`` on the hinge angles (``x = (ζ, β)``: lag, lead positive; flap, up),
the spring-rotation parameter ``R_s`` giving the compliance
``K⁻¹ = (1 − R_s) diag(1/k_ζ, 1/k_β) + R_s T(θ) diag(1/k_ζ, 1/k_β) T(θ)ᵀ``
(springs outboard of the pitch bearing turn with the pitch ``θ``,
``T = [[cos θ, −sin θ], [sin θ, cos θ]]``), pitch ``θ = θ₀ − tan δ3 · β``.
Quasi-steady strip theory on the exact position of every section, uniform
momentum inflow ``λ|λ| = C_T/2``.

Derived here from its own Lagrangian: a point at ``ρ`` from the hinge is at
``r = (e + ρ cos β cos ζ, ρ sin ζ, ρ sin β cos ζ)`` (rotating hub axes), so
with ``S = ∫m ρ``, ``I = ∫m ρ²``

    T = ½ I (cos²ζ β̇² + ζ̇²) + Ω[½ I sin β sin 2ζ β̇ + (eS cos ζ + I cos β) ζ̇]
    V = −½Ω²[2eS cos β cos ζ + I(cos²β cos²ζ + sin²ζ)] + ½ xᵀKx

giving the gyroscopic coupling ``G_βζ = −G_ζβ = 2ΩI sin β cos²ζ`` and the
stiffness ``∂²V/∂x²`` written out below. Nothing here calls rotormodes.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import fsolve


def spring_matrix(k_lag, k_flap, theta, r_s):
    """``K`` over ``(ζ, β)`` for the spring-rotation parameter ``r_s``."""
    c0 = np.diag([1.0 / k_lag, 1.0 / k_flap])
    t = np.array([[np.cos(theta), -np.sin(theta)], [np.sin(theta), np.cos(theta)]])
    return np.linalg.inv((1.0 - r_s) * c0 + r_s * t @ c0 @ t.T)


class RigidFlapLag:
    """Rigid uniform blade, hinges at the offset ``e`` (m) of a rotor of
    radius ``R`` (m), mass per length ``m`` (kg/m)."""

    def __init__(
        self,
        *,
        radius,
        offset,
        mass,
        blades,
        chord,
        lift_slope,
        drag,
        density,
        omega,
        k=None,
        delta3_deg=0.0,
        n_gauss=80,
    ):
        self.R, self.e, self.m = radius, offset, mass
        L = radius - offset
        self.S, self.I = mass * L**2 / 2.0, mass * L**3 / 3.0
        self.nb, self.c, self.a, self.cd, self.rho = blades, chord, lift_slope, drag, density
        self.omega = omega
        self.K = np.zeros((2, 2)) if k is None else np.asarray(k, float)
        self.tan_d3 = np.tan(np.radians(delta3_deg))
        x, w = np.polynomial.legendre.leggauss(n_gauss)
        self.rho_q = 0.5 * L * (x + 1.0)
        self.w_q = 0.5 * L * w

    # --- structure -------------------------------------------------------
    def grad_v(self, x):
        z, b = x
        om2, eS, inertia = self.omega**2, self.e * self.S, self.I
        gz = om2 * (eS * np.cos(b) * np.sin(z) - inertia * np.sin(b) ** 2 * np.sin(z) * np.cos(z))
        gb = om2 * (eS * np.sin(b) * np.cos(z) + inertia * np.sin(b) * np.cos(b) * np.cos(z) ** 2)
        return np.array([gz, gb]) + self.K @ np.asarray(x)

    def hess_v(self, x):
        z, b = x
        om2, eS, inertia = self.omega**2, self.e * self.S, self.I
        hzz = om2 * (eS * np.cos(b) * np.cos(z) - inertia * np.sin(b) ** 2 * np.cos(2 * z))
        hbb = om2 * (eS * np.cos(b) * np.cos(z) + inertia * np.cos(2 * b) * np.cos(z) ** 2)
        hzb = om2 * (
            -eS * np.sin(b) * np.sin(z)
            - 2 * inertia * np.sin(b) * np.cos(b) * np.cos(z) * np.sin(z)
        )
        return np.array([[hzz, hzb], [hzb, hbb]]) + self.K

    def mass(self, x):
        return np.diag([self.I, self.I * np.cos(x[0]) ** 2])

    def gyro(self, x):
        z, b = x
        g = 2.0 * self.omega * self.I * np.sin(b) * np.cos(z) ** 2
        return np.array([[0.0, -g], [g, 0.0]])

    # --- aerodynamics ----------------------------------------------------
    def loads(self, x, xd, lam, theta0):
        """Generalized forces ``(Q_ζ, Q_β)`` and the thrust of one blade."""
        z, b = x
        cz, sz, cb, sb = np.cos(z), np.sin(z), np.cos(b), np.sin(b)
        rho = self.rho_q
        r = np.stack([self.e + rho * cb * cz, rho * sz, rho * sb * cz])
        jz = np.stack([-rho * cb * sz, rho * cz, -rho * sb * sz])
        jb = np.stack([-rho * sb * cz, 0.0 * rho, rho * cb * cz])
        rdot = jz * xd[0] + jb * xd[1]
        t = np.array([-sz * cb, cz, -sz * sb])[:, None]
        n = np.array([-sb, 0.0, cb])[:, None]
        om = self.omega
        vs = np.stack([-om * r[1], om * r[0], 0.0 * rho]) + rdot
        w = -vs
        w[2] -= lam * om * self.R
        ut = -(w * t).sum(0)
        up = -(w * n).sum(0)
        u2 = ut**2 + up**2
        u = np.sqrt(u2)
        theta = theta0 - self.tan_d3 * b
        lift = 0.5 * self.rho * self.c * self.a * u2 * (theta - np.arctan2(up, ut))
        drag = 0.5 * self.rho * self.c * self.cd * u2
        f = ((-lift * up - drag * ut) * t + (lift * ut - drag * up) * n) / u
        q = np.array([(f * jz).sum(0) @ self.w_q, (f * jb).sum(0) @ self.w_q])
        return q, f[2] @ self.w_q

    def ct_scale(self):
        tip = self.omega * self.R
        return self.nb / (self.rho * np.pi * self.R**2 * tip**2)

    def equilibrium(self, theta0, guess=(0.0, 0.0, 0.05)):
        """``(ζ₀, β₀, λ)`` from ``∇V = Q`` and ``λ|λ| = C_T/2``."""

        def res(y):
            x, lam = y[:2], y[2]
            q, thrust = self.loads(x, np.zeros(2), lam, theta0)
            ct = self.ct_scale() * thrust
            return np.concatenate([self.grad_v(x) - q, [lam * abs(lam) - 0.5 * ct]])

        y = np.array(guess, float)
        if y[2] == 0.0 and theta0 > 0.0:
            y[2] = 0.01
        for _ in range(50):
            r = res(y)
            jm = np.empty((3, 3))
            for j in range(3):
                e = np.zeros(3)
                e[j] = 1e-8
                jm[:, j] = (res(y + e) - res(y - e)) / 2e-8
            dy = np.linalg.solve(jm, -r)
            y = y + dy
            if np.max(np.abs(dy)) < 1e-14:
                return y
        y2, _, ok, msg = fsolve(res, y, xtol=1e-13, full_output=True)
        if ok != 1:
            raise RuntimeError(msg)
        return y2

    def modes(self, theta0, guess=(0.0, 0.0, 0.05), drop_lag=False):
        """Eigenvalues (Im > 0) and the flap share of each mode's kinetic
        energy, of the equations linearized about the equilibrium (inflow
        frozen; aerodynamic derivatives by central differences).
        ``drop_lag``: linearized about the equilibrium with its steady lag
        set to zero (coning and inflow kept)."""
        y = self.equilibrium(theta0, guess)
        x, lam = y[:2].copy(), y[2]
        if drop_lag:
            x[0] = 0.0
        h = 1e-7
        dq, dqd = np.zeros((2, 2)), np.zeros((2, 2))
        for j in range(2):
            e = np.zeros(2)
            e[j] = h
            dq[:, j] = (
                self.loads(x + e, np.zeros(2), lam, theta0)[0]
                - self.loads(x - e, np.zeros(2), lam, theta0)[0]
            ) / (2 * h)
            dqd[:, j] = (self.loads(x, e, lam, theta0)[0] - self.loads(x, -e, lam, theta0)[0]) / (
                2 * h
            )
        m = self.mass(x)
        c = self.gyro(x) - dqd
        k = self.hess_v(x) - dq
        mi = np.linalg.inv(m)
        a = np.block([[np.zeros((2, 2)), np.eye(2)], [-mi @ k, -mi @ c]])
        lamb, vec = np.linalg.eig(a)
        keep = lamb.imag > 0
        lamb, vec = lamb[keep], vec[:2, keep]
        flap = (
            np.abs(vec[1]) ** 2
            * m[1, 1]
            / (np.abs(vec[0]) ** 2 * m[0, 0] + np.abs(vec[1]) ** 2 * m[1, 1])
        )
        return y, lamb, flap
