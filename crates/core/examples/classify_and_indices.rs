//! Classify a few manipulators and print their performance indices:
//! `cargo run --release -p ortho3r-core --example classify_and_indices`.
use ortho3r_core::classify::{classify, nearest_surface};
use ortho3r_core::indices::indices;
use ortho3r_core::Manipulator;

fn main() {
    for (d3, d4, r2) in [
        (2.0, 1.5, 1.0),
        (3.0, 1.7, 1.0),
        (3.0, 0.5, 1.0),
        (2.491, 4.781, 1.0),
    ] {
        let m = Manipulator::new(d3, d4, r2).expect("a valid manipulator");
        let c = classify(&m);
        let (cusps, nodes) = c.wt.cusps_nodes();
        let i = indices(&m);
        println!(
            "({d3}, {d4}, {r2}): {} ({cusps} cusps, {nodes} nodes), {} | mean K^-1 {:.4}, max {:.4}, 4-solution area {:.3}",
            c.wt.label(),
            nearest_surface(&m),
            i.kinv.mean,
            i.kinv.max,
            i.proportions.prop4
        );
    }
}
