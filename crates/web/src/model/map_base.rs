//! The map's picture without its selection ring: a key for everything it
//! depends on, so that a new selection on an unchanged map is drawn as the
//! kept picture plus the ring (the map's topology cells, surfaces and
//! labels cost milliseconds; a copy and a ring do not).

use crate::model::panels::map_scene;
use crate::model::state::PageState;
use std::hash::{Hash, Hasher};

/// A key of what the map draws except the selection: r2, the window, the
/// device pixel ratio, the overlay (its values, range and grid) and the
/// designs' markers. Equal keys on the same canvas size draw the same
/// picture under the ring.
pub fn map_base_key(s: &PageState) -> u64 {
    let markers = s.design_markers();
    let scene = map_scene(s, None, &markers);
    let mut h = std::collections::hash_map::DefaultHasher::new();
    let bits = |v: f64, h: &mut std::collections::hash_map::DefaultHasher| v.to_bits().hash(h);
    for v in [
        scene.r2,
        scene.window.d3.0,
        scene.window.d3.1,
        scene.window.d4.0,
        scene.window.d4.1,
        s.dpr,
    ] {
        bits(v, &mut h);
    }
    (
        scene.fill,
        scene.node_surfaces,
        format!("{:?}", scene.labels),
    )
        .hash(&mut h);
    match &scene.overlay {
        Some(o) => {
            (1u8, o.grid.w(), o.grid.h(), o.values.len()).hash(&mut h);
            bits(o.range.0, &mut h);
            bits(o.range.1, &mut h);
            for &v in o.values {
                bits(v, &mut h);
            }
        }
        None => 0u8.hash(&mut h),
    }
    for &(x, y) in scene.markers {
        bits(x, &mut h);
        bits(y, &mut h);
    }
    format!("{:?}", scene.style).hash(&mut h);
    h.finish()
}

#[cfg(test)]
mod tests {
    use super::map_base_key;
    use crate::model::state::{update, Msg, PageState};
    use ortho3r_core::maps::MapIndex;

    #[test]
    fn the_key_ignores_the_selection_and_follows_what_the_map_draws() {
        let mut s = PageState::new(2);
        let k0 = map_base_key(&s);
        update(&mut s, Msg::MapDown(3.0, 2.0), 0.0);
        update(&mut s, Msg::MapUp(None), 1.0);
        assert_eq!(map_base_key(&s), k0, "a new selection keeps the picture");
        update(&mut s, Msg::Zoom(2.0, 2.0, 0.8), 2.0);
        let k1 = map_base_key(&s);
        assert_ne!(k1, k0, "a zoom changes it");
        update(&mut s, Msg::Overlay(Some(MapIndex::KinvMean)), 3.0);
        assert_ne!(map_base_key(&s), k1, "an overlay changes it");
        let mut t = PageState::new(2);
        t.dpr = 2.0;
        assert_ne!(map_base_key(&t), k0, "the pixel ratio changes it");
        let mut r = PageState::new(2);
        update(&mut r, Msg::R2Slider("0.5".into()), 0.0);
        assert_eq!(r.man().r2(), 0.5, "{}", r.error);
        assert_ne!(map_base_key(&r), k0, "r2 changes it");
    }
}
