//! Follow every posture around a loop that encloses a cusp and say what
//! cuspidality does: `cargo run --release -p ortho3r-core --example follow_a_loop`.
use ortho3r_core::classify::nearest_non_cuspidal_with;
use ortho3r_core::kinematics::ik::solution_count;
use ortho3r_core::path::{track_path, Path};
use ortho3r_core::Manipulator;

fn main() {
    let loop_ = Path::circle(1.3555, -0.5047, 0.4, 200).expect("a circle of the half-plane");
    let m = Manipulator::new(2.0, 1.5, 1.0).expect("a valid manipulator");
    let t = track_path(&m, &loop_);
    println!("(2, 1.5, 1): {}", t.verdict());
    println!("  permutation: {:?}", t.permutation);
    // the nearest non-cuspidal manipulator that reaches the whole loop
    let reaches = |n: &Manipulator| {
        loop_
            .points()
            .iter()
            .all(|p| solution_count(n, p[0].hypot(p[1]), p[2]) > 0)
    };
    if let Some(n) = nearest_non_cuspidal_with(&m, reaches) {
        let t = track_path(&n, &loop_);
        println!(
            "({:.3}, {:.3}, {}): {}",
            n.d3(),
            n.d4(),
            n.r2(),
            t.verdict()
        );
    }
}
