use ortho3r_core::{indices::*, params::Manipulator};
fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .map(|a| a.parse().unwrap())
        .collect();
    let man = Manipulator::new(a[0], a[1], a[2]).unwrap();
    for n in [32, 64, 128, 256, 512, 1024] {
        println!("n={n} mean={:.6}", kinv_mean_grid(&man, n));
    }
    let t = std::time::Instant::now();
    let k = kinv_stats(&man);
    println!("{:?} {:?}", k, t.elapsed());
}
