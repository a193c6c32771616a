"""A finite-element hingeless blade in hover, written for the tests: the
physics of docs/theory.md §9 (second-order elastic kinematics, exact
strip-theory loads, momentum inflow) on a discretization of its own.

Cubic Hermite elements in ``v``, ``w`` and ``φ`` (nodal values and slopes),
clamped at the attachment; the position of a section is
``r = (e_a + s + u, v, w)`` with ``u = −½∫₀ˢ(v'² + w'²)``, its triad
``R_y(w')R_z(v')`` applied to ``ŷ``, ``ẑ``, its pitch ``θ₀ + φ``. The
energies are evaluated as functions of the nodal vector and differentiated
numerically (the potential's Hessian, the aerodynamic stiffness and
damping and the Newton Jacobian by central differences): nothing is shared with the
solver's modal basis or its analytic derivatives.
"""

from __future__ import annotations

import numpy as np


def hermite(xi, h):
    """Cubic Hermite functions on ``[0, h]`` at ``xi ∈ [0, 1]``: values,
    first and second derivatives (4 each: u0, u0', u1, u1')."""
    n = np.stack(
        [
            1 - 3 * xi**2 + 2 * xi**3,
            h * (xi - 2 * xi**2 + xi**3),
            3 * xi**2 - 2 * xi**3,
            h * (-(xi**2) + xi**3),
        ]
    )
    d1 = (
        np.stack(
            [
                -6 * xi + 6 * xi**2,
                h * (1 - 4 * xi + 3 * xi**2),
                6 * xi - 6 * xi**2,
                h * (-2 * xi + 3 * xi**2),
            ]
        )
        / h
    )
    d2 = np.stack([-6 + 12 * xi, h * (-4 + 6 * xi), 6 - 12 * xi, h * (-2 + 6 * xi)]) / h**2
    return n, d1, d2


class FEBlade:
    """Uniform cantilever blade of ``n_el`` elements from the attachment
    ``e_a`` to the radius ``R``."""

    def __init__(
        self,
        *,
        radius,
        attachment,
        mass,
        i_yy,
        i_zz,
        ei_flap,
        ei_lag,
        gj,
        theta0,
        omega,
        blades,
        chord,
        lift_slope,
        drag,
        density,
        n_el=8,
        n_gauss=6,
    ):
        self.R, self.ea, self.m = radius, attachment, mass
        self.idiff, self.ip = i_zz - i_yy, i_yy + i_zz
        self.theta0, self.omega = theta0, omega
        self.nb, self.c, self.a, self.cd, self.rho = blades, chord, lift_slope, drag, density
        L = radius - attachment
        h = L / n_el
        self.n_node = n_el + 1
        # (v, v', w, w', φ, φ') per node; the root node clamped but for the
        # torsion rate φ'(0) (the root torque), DOF 0.
        self.ndof = 6 * n_el + 1
        gx, gw = np.polynomial.legendre.leggauss(n_gauss)
        xi = 0.5 * (gx + 1)
        # Interpolation rows at every Gauss point: value, slope, curvature.
        pts, wts, rows = [], [], []
        sub_x, sub_w = np.polynomial.legendre.leggauss(n_gauss)
        for e in range(n_el):
            for k in range(n_gauss):
                s = (e + xi[k]) * h
                pts.append(s)
                wts.append(0.5 * h * gw[k])
                rows.append(self._rows(e, xi[k], h))
        self.s, self.w = np.array(pts), np.array(wts)
        self.rows = rows
        # ∫₀ˢ f: whole elements before, then a Gauss rule on [e h, s].
        self.prefix = []
        for i, s in enumerate(self.s):
            e = int(i // n_gauss)
            parts = []
            for ee in range(e):
                parts += [(self._rows(ee, xi[k], h), 0.5 * h * gw[k]) for k in range(n_gauss)]
            a = e * h
            for k in range(n_gauss):
                t = a + 0.5 * (s - a) * (sub_x[k] + 1)
                parts.append((self._rows(e, (t - a) / h, h), 0.5 * (s - a) * sub_w[k]))
            self.prefix.append(parts)
        # Elastic stiffness (section principal axes at θ₀).
        c, sn = np.cos(theta0), np.sin(theta0)
        evv, eww, evw = (
            ei_lag * c * c + ei_flap * sn * sn,
            ei_lag * sn * sn + ei_flap * c * c,
            (ei_lag - ei_flap) * sn * c,
        )
        k = np.zeros((self.ndof, self.ndof))
        for r, wq in zip(rows, self.w, strict=True):
            dv2, dw2, dp1 = r["v"][2], r["w"][2], r["p"][1]
            k += wq * (
                evv * np.outer(dv2, dv2)
                + evw * (np.outer(dv2, dw2) + np.outer(dw2, dv2))
                + eww * np.outer(dw2, dw2)
                + gj * np.outer(dp1, dp1)
            )
        self.k_e = k
        # Row arrays and the foreshortening matrices P_i = ∫₀^{s_i} (v'v'ᵀ + w'w'ᵀ).
        self.v0 = np.array([r["v"][0] for r in rows])
        self.v1 = np.array([r["v"][1] for r in rows])
        self.w0 = np.array([r["w"][0] for r in rows])
        self.w1 = np.array([r["w"][1] for r in rows])
        self.p0 = np.array([r["p"][0] for r in rows])
        self.pmat = np.array(
            [
                sum(
                    wq * (np.outer(rr["v"][1], rr["v"][1]) + np.outer(rr["w"][1], rr["w"][1]))
                    for rr, wq in parts
                )
                for parts in self.prefix
            ]
        )

    def _rows(self, e, xi, h):
        """Rows over the free DOFs of v, w, φ (value, slope, curvature) at a point."""
        n, d1, d2 = hermite(np.atleast_1d(xi), h)
        out = {}
        for f, off in (("v", 0), ("w", 2), ("p", 4)):
            rv, r1, r2 = (np.zeros(self.ndof) for _ in range(3))
            for node, cols in ((e, (0, 1)), (e + 1, (2, 3))):
                for j, col in enumerate(cols):
                    if node == 0 and not (f == "p" and j == 1):
                        continue
                    dof = 0 if node == 0 else 1 + 6 * (node - 1) + off + j
                    rv[dof] += n[col, 0]
                    r1[dof] += d1[col, 0]
                    r2[dof] += d2[col, 0]
            out[f] = (rv, r1, r2)
        return out

    # --- kinematics -------------------------------------------------------
    def positions(self, x):
        """``r`` (3 × n_points) for a (possibly complex) nodal vector."""
        u = -0.5 * np.einsum("ijk,j,k->i", self.pmat, x, x)
        return np.stack([self.ea + self.s + u, self.v0 @ x, self.w0 @ x])

    def jacobian(self, x):
        """``∂r/∂x`` (3 × n_points × ndof): ``(−P_i x, v rows, w rows)``."""
        return np.stack([-np.einsum("ijk,k->ij", self.pmat, x), self.v0, self.w0])

    def potential(self, x):
        r = self.positions(x)
        phi = self.p0 @ x
        om2 = self.omega**2
        v = (
            -0.5 * om2 * self.m * (r[0] ** 2 + r[1] ** 2)
            + 0.5 * om2 * self.idiff * np.sin(self.theta0 + phi) ** 2
        ) @ self.w
        return v + 0.5 * x @ self.k_e @ x

    def grad(self, x):
        """``∇V``: centrifugal ``−Ω²∫m(r_x ∂r_x + r_y ∂r_y)``, propeller, elastic."""
        r, jac = self.positions(x), self.jacobian(x)
        om2 = self.omega**2
        g = -om2 * np.einsum("p,pj->j", self.m * self.w * r[0], jac[0])
        g -= om2 * np.einsum("p,pj->j", self.m * self.w * r[1], jac[1])
        g += (
            0.5
            * om2
            * np.einsum(
                "p,pj->j", self.idiff * self.w * np.sin(2 * (self.theta0 + self.p0 @ x)), self.p0
            )
        )
        return g + self.k_e @ x

    # --- aerodynamics -----------------------------------------------------
    def loads(self, x, xd, lam, jac=None):
        jac = self.jacobian(x) if jac is None else jac
        r = self.positions(x)
        rd = jac @ xd
        v1, w1, phi = self.v1 @ x, self.w1 @ x, self.p0 @ x
        cv, sv, cw, sw = np.cos(v1), np.sin(v1), np.cos(w1), np.sin(w1)
        t = np.stack([-sv * cw, cv, -sv * sw])
        n = np.stack([-sw, 0 * sw, cw])
        om = self.omega
        vs = np.stack([-om * r[1], om * r[0], 0 * r[0]]) + rd
        w = -vs
        w[2] -= lam * om * self.R
        ut, up = -(w * t).sum(0), -(w * n).sum(0)
        u2 = ut**2 + up**2
        lift = 0.5 * self.rho * self.c * self.a * u2 * (self.theta0 + phi - np.arctan2(up, ut))
        drag = 0.5 * self.rho * self.c * self.cd * u2
        f = ((-lift * up - drag * ut) * t + (lift * ut - drag * up) * n) / np.sqrt(u2)
        q = np.einsum("ip,ipj,p->j", f, jac, self.w)
        return q, f[2] @ self.w

    def ct_scale(self):
        return self.nb / (self.rho * np.pi * self.R**2 * (self.omega * self.R) ** 2)

    def solve(self, lam0=0.05, iters=30):
        """Equilibrium by Newton (Jacobian by central differences)."""
        x = np.zeros(self.ndof)
        lam = lam0

        def residual(y):
            q, thrust = self.loads(y[:-1], np.zeros(self.ndof), y[-1])
            return np.concatenate(
                [q - self.grad(y[:-1]), [y[-1] * abs(y[-1]) - 0.5 * self.ct_scale() * thrust]]
            )

        y = np.concatenate([x, [lam]])
        for _ in range(iters):
            r = residual(y)
            jm = np.zeros((len(y), len(y)))
            for j in range(len(y)):
                hj = 1e-7 * max(1.0, abs(y[j]))
                e = np.zeros(len(y))
                e[j] = hj
                jm[:, j] = (residual(y + e) - residual(y - e)) / (2 * hj)
            dy = np.linalg.solve(jm, -r)
            y = y + dy
            if np.max(np.abs(dy)) < 1e-12:
                break
        return y

    def modes(self, y):
        x, lam = y[:-1], y[-1]
        jac = self.jacobian(x)
        nd = self.ndof
        mass = np.einsum("ipj,ipk,p->jk", jac, jac, self.m * self.w)
        mass += np.einsum("pj,pk,p->jk", self.p0, self.p0, self.ip * self.w)
        gyro = 2 * self.omega * np.einsum("pb,pa,p->ab", jac[0], jac[1], self.m * self.w)
        gyro -= gyro.T
        kq, cq = np.zeros((nd, nd)), np.zeros((nd, nd))
        hess = np.zeros((nd, nd))
        h = 1e-6
        zero = np.zeros(nd)
        for j in range(nd):
            e = np.zeros(nd)
            e[j] = h
            kq[:, j] = (self.loads(x + e, zero, lam)[0] - self.loads(x - e, zero, lam)[0]) / (2 * h)
            cq[:, j] = (self.loads(x, e, lam, jac)[0] - self.loads(x, -e, lam, jac)[0]) / (2 * h)
            hess[:, j] = (self.grad(x + e) - self.grad(x - e)) / (2 * h)
        k = hess - kq
        c = gyro - cq
        mi = np.linalg.inv(mass)
        a = np.block([[np.zeros((nd, nd)), np.eye(nd)], [-mi @ k, -mi @ c]])
        lamb, vec = np.linalg.eig(a)
        keep = lamb.imag > 1e-9
        lamb, vec = lamb[keep], vec[:nd, keep]
        # Family by kinetic energy: v (lag), w (flap), φ (torsion) rows.
        fam = []
        for col in vec.T:
            kin = [np.sum(np.abs(col[1 + f :: 6]) ** 2) for f in (0, 2, 4)]
            fam.append(("lag", "flap", "torsion")[int(np.argmax(kin))])
        order = np.argsort(np.abs(lamb))
        return lamb[order], [fam[i] for i in order], x, lam
