use rotormodes::*;
fn main() -> Result<()> {
    for n in [4usize, 8, 12, 20] {
        let blade = Blade::uniform(
            31.623,
            0.0,
            100.0,
            1.0,
            1.0,
            1e8,
            1e9,
            1e5,
            vec![],
            ModeCounts::new(n, n, 2),
        )?;
        let rotor = Rotor::new(blade, Retention::clamped());
        for om in [0.0f64, 1.0, 6.0, 12.0] {
            let m = rotor.modes(
                &Operating::rpm(om * 30.0 / std::f64::consts::PI),
                Method::Lagrange,
            )?;
            let f = m.frequency();
            let k: Vec<String> = m.kinds.iter().map(|k| k.to_string()).collect();
            println!(
                "n={n} om={om}: {:?} {:?} z={:?}",
                &f[..4],
                &k[..4],
                &m.damping_ratio()[..2]
            );
        }
    }
    Ok(())
}
