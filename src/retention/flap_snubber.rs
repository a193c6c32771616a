//! The flap snubber.

super::snubber::snubber! {
    /// A spring `k_sβ` (N/m) at `(x_h − lever, 0, −h)` along `z`
    /// (docs/theory.md §6).
    FlapSnubber: "A flap snubber: a spring along z at an arm and an offset below the hinge.", k_sbeta, Z, (1e5, 1e6)
}
