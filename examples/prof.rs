use rotormodes::*;
use std::time::Instant;
fn main() {
    let rotor = paper::case("I", ModeCounts::default(), &[]).unwrap();
    let op = Operating::rpm(286.0);
    let (_, sys) = rotor.system(&op, Method::Lagrange).unwrap();
    let (a, b, c) = sys.reduced();
    let s = eigen::state_form(&a, &b, &c).unwrap().matrix;
    let n = 20000;
    let t = Instant::now();
    for _ in 0..n {
        std::hint::black_box(rotor.system(&op, Method::Lagrange).unwrap());
    }
    println!("system {:.1} us", t.elapsed().as_secs_f64() / n as f64 * 1e6);
    let t = Instant::now();
    for _ in 0..n {
        std::hint::black_box(sys.reduced());
    }
    println!("reduced {:.1} us", t.elapsed().as_secs_f64() / n as f64 * 1e6);
    let t = Instant::now();
    for _ in 0..n {
        std::hint::black_box(eigen::state_form(&a, &b, &c).unwrap());
    }
    println!("state_form {:.1} us", t.elapsed().as_secs_f64() / n as f64 * 1e6);
    let t = Instant::now();
    for _ in 0..n {
        std::hint::black_box(hqr::eigenvalues(&s).unwrap());
    }
    println!("hqr {:.1} us", t.elapsed().as_secs_f64() / n as f64 * 1e6);
    let nn = s.nrows();
    let mut flat = vec![0.0; nn * nn];
    for i in 0..nn {
        for j in 0..nn {
            flat[i * nn + j] = s[(i, j)];
        }
    }
    let t = Instant::now();
    for _ in 0..n {
        let mut a = flat.clone();
        hqr::hessenberg(&mut a, nn);
        std::hint::black_box(a);
    }
    println!("hessenberg {:.1} us", t.elapsed().as_secs_f64() / n as f64 * 1e6);
    let mut h = flat.clone();
    hqr::hessenberg(&mut h, nn);
    let t = Instant::now();
    for _ in 0..n {
        let mut a = h.clone();
        std::hint::black_box(hqr::hqr(&mut a, nn).unwrap());
    }
    println!("qr {:.1} us", t.elapsed().as_secs_f64() / n as f64 * 1e6);
    let t = Instant::now();
    for _ in 0..n {
        std::hint::black_box(rotor.solve(&op, Method::Lagrange, false).unwrap());
    }
    println!("solve(no vec) {:.1} us", t.elapsed().as_secs_f64() / n as f64 * 1e6);
}
#[allow(dead_code)]
fn _x() {}
