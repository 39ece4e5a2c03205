use ortho3r_core::{
    classify::{classify, distance_to_surfaces},
    params::Manipulator,
    topology::Analysis,
};
fn main() {
    let r2: f64 = std::env::args()
        .nth(1)
        .map(|a| a.parse().unwrap())
        .unwrap_or(1.0);
    let mut bad = 0;
    let mut tot = 0;
    let mut seen = std::collections::BTreeMap::new();
    let mut s = 7u64;
    let mut rnd = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((s >> 11) as f64) / ((1u64 << 53) as f64)
    };
    for _ in 0..3000 {
        let d3 = 0.05 + 4.95 * rnd();
        let d4 = 0.05 + 4.95 * rnd();
        let man = Manipulator::new(d3, d4, r2).unwrap();
        if distance_to_surfaces(&man) < 0.02 {
            continue;
        }
        let c = classify(&man);
        let g = Analysis::new(&man).geometry();
        tot += 1;
        let exp = c.wt.cusps_nodes();
        let key = (
            c.wt,
            g.cusps,
            g.nodes,
            g.aspects,
            g.cavity,
            g.axial_void,
            g.four_solution_region,
            g.regions.cavities,
            g.regions.two,
            g.regions.four,
            g.generic,
        );
        let e = seen.entry(key).or_insert((0, d3, d4));
        e.0 += 1;
        if (g.cusps as u32, g.nodes as u32) != exp {
            bad += 1;
        }
    }
    println!("r2={r2} total {tot} mismatches {bad}");
    for (k, v) in seen {
        println!("{:?} n={} ex=({:.3},{:.3})", k, v.0, v.1, v.2);
    }
}
