use ortho3r_core::{aspects::aspects, params::Manipulator, singular::*};
fn main() {
    let a: Vec<f64> = std::env::args()
        .skip(1)
        .map(|a| a.parse().unwrap())
        .collect();
    let man = Manipulator::new(a[0], a[1], a[2]).unwrap();
    println!("lines {:?}", axis2_lines(&man));
    for l in axis2_lines(&man) {
        println!("  cross {:?}", crossings_with_line(&man, l));
    }
    println!("aspects {:?}", aspects(&man));
    for i in 0..16 {
        let t2 = -3.14159 + i as f64 * 0.3927;
        println!(
            "{t2:.3}: {:.4} {:.4}",
            theta3_on(&man, 0, t2),
            theta3_on(&man, 1, t2)
        );
    }
}
