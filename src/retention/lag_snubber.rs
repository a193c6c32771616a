//! The lag snubber (equivalent α2).

super::snubber::snubber! {
    /// A spring `k_sξ` (N/m) at `(x_h − lever, 0, −h)` along `y`: effective lag
    /// rate `k_sξ lever²`, and with a rigid snubber `φ₀ = (lever/h) ξ` (paper
    /// Eq. 12b; docs/theory.md §6).
    LagSnubber: "A lag snubber: a spring along y at an arm and an offset below the hinge.", k_sxi, Y, (1e5, 3e5)
}
