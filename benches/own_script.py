"""The paper's method as a user would write it in numpy/scipy: a Campbell
diagram of a uniform cantilevered blade from the nonrotating cantilever
modes of each family (closed form, docs/theory.md §2), the energies of §2
integrated by Gauss-Legendre quadrature, and ``scipy.linalg.eig`` of the
state matrix at each speed, frequencies sorted (no tracking, no shapes).
The root DOFs of the paper's basis are clamped here (a cantilever), so the
coordinates are the elastic shapes only. Used by benches/compare.py.
"""

from __future__ import annotations

import math

import numpy as np
import scipy.linalg


def beta_l(n: int) -> np.ndarray:
    """Roots of ``cos x cosh x = -1`` (Newton on ``cos x + sech x``)."""
    out = []
    for k in range(1, n + 1):
        x = (2 * k - 1) * math.pi / 2 + (0.3042 if k == 1 else 0.0)
        for _ in range(50):
            g = math.cos(x) + 1 / math.cosh(x)
            dg = -math.sin(x) - math.tanh(x) / math.cosh(x)
            x -= g / dg
        out.append(x)
    return np.array(out)


def bending(n: int, length: float, s: np.ndarray):
    """Cantilever modes ``phi, phi', phi''`` at ``s`` (columns), in the
    cancellation-free form of docs/theory.md §2, ``∫phi² = L``."""
    cols = [], [], []
    for bl in beta_l(n):
        b, x = bl / length, bl * s / length
        e = math.exp(-bl)
        den = 1 - e * e + 2 * e * math.sin(bl)
        sig = (1 + e * e + 2 * e * math.cos(bl)) / den
        a, c = (1 + sig) / 2, (math.sin(bl) - math.cos(bl) - e) / den
        em, ep = np.exp(-x), np.exp(x - bl)
        cols[0].append(a * em + c * ep - np.cos(x) + sig * np.sin(x))
        cols[1].append(b * (-a * em + c * ep + np.sin(x) + sig * np.cos(x)))
        cols[2].append(b * b * (a * em + c * ep + np.cos(x) - sig * np.sin(x)))
    return [np.array(c).T for c in cols]


def matrices(p: dict, counts: tuple[int, int, int], nq: int = 400):
    """Mass ``A``, stiffness ``K_e`` and ``K_Omega`` (per Ω²) of the uniform
    cantilevered blade ``p`` with ``counts = (lag, flap, torsion)`` shapes."""
    length, ea, m = p["radius"] - p["attachment"], p["attachment"], p["mass"]
    xq, wq = np.polynomial.legendre.leggauss(nq)
    s, w = 0.5 * length * (xq + 1), 0.5 * length * wq
    tension = m * (ea * (length - s) + 0.5 * (length**2 - s**2))  # T(s)/Ω²
    blocks = []
    for fam, n in zip(("lag", "flap"), counts[:2], strict=True):
        f, f1, f2 = bending(n, length, s)
        a = m * (f.T * w) @ f
        ke = p["ei_" + fam] * (f2.T * w) @ f2
        ko = ((f1.T * (w * tension)) @ f1) - (a if fam == "lag" else 0.0)
        blocks.append((a, ke, ko))
    k = np.arange(1, counts[2] + 1)
    g = np.sqrt(2) * np.sin(np.outer(s, (2 * k - 1) * math.pi / (2 * length)))
    g1 = np.sqrt(2) * np.cos(np.outer(s, (2 * k - 1) * math.pi / (2 * length)))
    g1 *= (2 * k - 1) * math.pi / (2 * length)
    ip = p["i_yy"] + p["i_zz"]
    gg = (g.T * w) @ g
    blocks.append((ip * gg, p["gj"] * (g1.T * w) @ g1, (p["i_zz"] - p["i_yy"]) * gg))
    return [scipy.linalg.block_diag(*[b[i] for b in blocks]) for i in range(3)]


def campbell(p: dict, rpm: np.ndarray, counts: tuple[int, int, int], n_modes: int = 6):
    """Lowest ``n_modes`` natural frequencies (rad/s) at each speed:
    ``scipy.linalg.eig`` of the state matrix ``[[0, I], [-A⁻¹C, 0]]``."""
    a, ke, ko = matrices(p, counts)
    ainv = np.linalg.inv(a)
    n = a.shape[0]
    s = np.zeros((2 * n, 2 * n))
    s[:n, n:] = np.eye(n)
    out = np.empty((len(rpm), n_modes))
    for i, r in enumerate(rpm):
        om = r * math.pi / 30
        s[n:, :n] = -ainv @ (ke + om * om * ko)
        lam = scipy.linalg.eig(s, right=False)
        out[i] = np.sort(np.abs(lam[lam.imag > 0]))[:n_modes]
    return out


def damped_campbell(m: dict, k5s, c5: np.ndarray, rpm: np.ndarray, n_modes: int = 6):
    """The same loop for a rotor with its root DOFs free (the paper's Eq. 3
    without constraints): modal matrices ``m`` (``A``, ``G``, ``K_e``,
    ``K_omega``; the blade's root DOFs v0, ξ, w0, β, φ0 are coordinates
    0, 1, nv, nv + 1, nv + nw), the retention's 5×5 root stiffness at each
    speed ``k5s`` and root damping ``c5``: ``scipy.linalg.eig`` of
    ``[[−A⁻¹B, −A⁻¹C], [I, 0]]`` with ``B = ΩG + C₅``, ``C = K_e + Ω²K_Ω +
    K₅``; the lowest ``n_modes`` oscillatory ``|λ|`` and their damping
    ratios, sorted by frequency (no tracking, no shapes)."""
    a, g, ke, ko = m["A"], m["G"], m["K_e"], m["K_omega"]
    n = a.shape[0]
    nv, nw = m["nv"], m["nw"]
    idx = np.ix_([0, 1, nv, nv + 1, nv + nw], [0, 1, nv, nv + 1, nv + nw])
    ainv = np.linalg.inv(a)
    s = np.zeros((2 * n, 2 * n))
    s[n:, :n] = np.eye(n)
    freq = np.empty((len(rpm), n_modes))
    zeta = np.empty((len(rpm), n_modes))
    for i, r in enumerate(rpm):
        om = r * math.pi / 30
        c = ke + om * om * ko
        c[idx] += k5s[i]
        b = om * g
        b[idx] += c5
        s[:n, :n] = -ainv @ b
        s[:n, n:] = -ainv @ c
        lam = scipy.linalg.eig(s, right=False)
        lam = lam[lam.imag > 1e-9 * np.abs(lam)]
        lam = lam[np.argsort(np.abs(lam))][:n_modes]
        freq[i], zeta[i] = np.abs(lam), -lam.real / np.abs(lam)
    return freq, zeta
