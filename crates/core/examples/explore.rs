use ortho3r_core::{classify::classify, params::Manipulator, topology::Analysis};
fn main() {
    let args: Vec<f64> = std::env::args()
        .skip(1)
        .map(|a| a.parse().unwrap())
        .collect();
    let man = Manipulator::new(args[0], args[1], args[2]).unwrap();
    let c = classify(&man);
    let t = std::time::Instant::now();
    let a = Analysis::new(&man);
    let el = t.elapsed();
    let g = a.geometry();
    println!(
        "{:?} domain {} expected {:?}  ({el:?})",
        c.wt,
        c.domain,
        c.wt.cusps_nodes()
    );
    println!(
        "cusps {} nodes {} aspects {} cavity {} axial {} four {} generic {} regions {:?} incons {}",
        g.cusps,
        g.nodes,
        g.aspects,
        g.cavity,
        g.axial_void,
        g.four_solution_region,
        g.generic,
        g.regions,
        a.sweep.inconsistencies
    );
    println!("cusp pts {:?}", g.cusp_points);
    println!("node pts {:?}", a.nodes);
    println!("regions {:?}", a.regions());
    let i = a.sweep.integrals(8);
    let rm = man.rho_max();
    let q = std::f64::consts::PI * rm * rm / 4.0;
    println!(
        "prop4 {:.4} prop2 {:.4} reach {:.4} vol4 {:.4} vol2 {:.4} volr {:.4}",
        i[0] / q,
        i[1] / q,
        i[2] / q,
        3.0 * i[3] / rm.powi(3),
        3.0 * i[4] / rm.powi(3),
        3.0 * i[5] / rm.powi(3)
    );
}
#[allow(dead_code)]
fn unused() {}
