//! Colours: a colour-blind-safe palette (Okabe–Ito plus wine) for the nine
//! topologies, and shades for the solution counts.

/// RGB of WT1 … WT9 (index 0 = WT1).
pub const WT: [(u8, u8, u8); 9] = [
    (230, 159, 0),   // WT1 orange
    (86, 180, 233),  // WT2 sky blue
    (0, 158, 115),   // WT3 bluish green
    (240, 228, 66),  // WT4 yellow
    (0, 114, 178),   // WT5 blue
    (213, 94, 0),    // WT6 vermillion
    (204, 121, 167), // WT7 reddish purple
    (153, 153, 153), // WT8 grey
    (136, 34, 85),   // WT9 wine
];

/// A WT colour blended with white (`t` = 0 → colour, 1 → white).
pub fn light(c: (u8, u8, u8), t: f64) -> (u8, u8, u8) {
    let mix = |v: u8| (v as f64 + (255.0 - v as f64) * t).round() as u8;
    (mix(c.0), mix(c.1), mix(c.2))
}

/// Fill of a section region by its number of inverse solutions.
pub fn count_fill(count: usize) -> (u8, u8, u8) {
    match count {
        0 => (255, 255, 255),
        1 | 2 => (189, 215, 238),
        _ => (66, 146, 198),
    }
}

/// The maps' colour scale ([`ortho3r_core::maps::viridis`]) as a tuple.
pub fn viridis(t: f64) -> (u8, u8, u8) {
    let [r, g, b] = ortho3r_core::maps::viridis(t);
    (r, g, b)
}

/// Pastel fills of up to 8 aspects (cycled beyond).
pub const ASPECTS: [(u8, u8, u8); 8] = [
    (253, 224, 221),
    (222, 235, 247),
    (229, 245, 224),
    (255, 247, 188),
    (239, 230, 246),
    (254, 230, 206),
    (224, 243, 248),
    (240, 240, 240),
];
