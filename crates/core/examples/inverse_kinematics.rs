//! Every inverse solution of a point, checked by forward kinematics:
//! `cargo run --release -p ortho3r-core --example inverse_kinematics`.
use ortho3r_core::kinematics::ik::solve;
use ortho3r_core::kinematics::{det_j, forward};
use ortho3r_core::Manipulator;

fn main() {
    let m = Manipulator::new(2.0, 1.5, 1.0).expect("a valid manipulator");
    let target = [2.2, 0.0, 0.3];
    let s = solve(&m, target).expect("a finite target");
    println!("{} solutions of {target:?}:", s.count());
    for q in &s.solutions {
        let p = forward(&m, *q);
        let err =
            ((p[0] - target[0]).powi(2) + (p[1] - target[1]).powi(2) + (p[2] - target[2]).powi(2))
                .sqrt();
        println!(
            "  θ = ({:8.3}°, {:8.3}°, {:8.3}°)  det J = {:+.4}  |FK − p| = {err:.1e}",
            q[0].to_degrees(),
            q[1].to_degrees(),
            q[2].to_degrees(),
            det_j(&m, q[1], q[2])
        );
    }
}
