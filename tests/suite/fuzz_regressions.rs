//! Inputs the coverage-guided fuzzer (fuzz/afl, cargo-afl) once crashed on,
//! replayed through the same target: each must now return a value or a
//! typed error. Also replays the seeds (the example input files).

#[path = "../../fuzz/afl/src/target.rs"]
mod target;

/// Replays every file in `dir`; returns (files, valid input files).
fn replay(dir: &str) -> (usize, usize) {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(dir);
    let (mut n, mut valid) = (0, 0);
    for entry in std::fs::read_dir(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
        let path = entry.unwrap().path();
        if path.is_file() && path.file_name().is_some_and(|f| f != ".gitkeep" && f != "README.md") {
            valid += usize::from(target::run(&std::fs::read(&path).unwrap()));
            n += 1;
        }
    }
    (n, valid)
}

#[test]
fn fuzz_regressions_and_seeds_run_cleanly() {
    let (regressions, _) = replay("fuzz/afl/regressions");
    let (seeds, valid) = replay("python/rotormodes/examples");
    assert!(seeds >= 4 && valid == seeds, "the seed corpus is the example files: {valid} of {seeds} valid");
    eprintln!("replayed {regressions} fuzz regressions and {seeds} seeds");
}
