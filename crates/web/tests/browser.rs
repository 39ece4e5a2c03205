//! wasm-bindgen tests of the web crate in headless Chromium: every panel on
//! a real canvas (pixels read back), the worker entry, the SVG export.
#![cfg(target_arch = "wasm32")]

use ortho3r_core::maps::{Grid, MapIndex};
use ortho3r_plot::palette;
use ortho3r_web::browser::view::panels::draw_canvas;
use ortho3r_web::model::overlay::{answer, Overlay};
use ortho3r_web::model::panels::{self, Panel};
use ortho3r_web::model::state::{update, Msg, PageState};
use ortho3r_web::model::wire::{FromWorker, ToWorker};
use wasm_bindgen::JsCast;
use wasm_bindgen_test::*;
use web_sys::HtmlCanvasElement;

wasm_bindgen_test_configure!(run_in_browser);

fn canvas(w: u32, h: u32) -> HtmlCanvasElement {
    let doc = web_sys::window().unwrap().document().unwrap();
    let c: HtmlCanvasElement = doc.create_element("canvas").unwrap().dyn_into().unwrap();
    c.set_width(w);
    c.set_height(h);
    doc.body().unwrap().append_child(&c).unwrap();
    c
}

fn pixel(c: &HtmlCanvasElement, x: f64, y: f64) -> (u8, u8, u8) {
    let ctx = ortho3r_web::browser::canvas::context(c).unwrap();
    let d = ctx
        .get_image_data(x.floor(), y.floor(), 1.0, 1.0)
        .unwrap()
        .data();
    (d[0], d[1], d[2])
}

#[wasm_bindgen_test]
fn the_map_shows_the_topology_under_a_point_and_caches_its_raster() {
    let s = PageState::new(0);
    let c = canvas(640, 520);
    let mut cache = None;
    let v = draw_canvas(&c, Panel::Map, &s, &mut cache)
        .unwrap()
        .unwrap();
    let (u, w) = v.to_pixel(3.5, 1.0);
    let (d3, d4) = v.to_value(u, w).unwrap();
    assert!((d3 - 3.5).abs() < 1e-9 && (d4 - 1.0).abs() < 1e-9);
    // (3.5, 1.0) is WT3 for r2 = 1
    assert_eq!(
        pixel(&c, u, w),
        palette::topology(ortho3r_core::classify::Topology::WT3)
    );
    assert!(cache.is_some());
}

#[wasm_bindgen_test]
fn the_section_shades_regions_by_their_solution_count() {
    let s = PageState::new(0);
    let c = canvas(340, 620);
    let v = draw_canvas(&c, Panel::Section, &s, &mut None)
        .unwrap()
        .unwrap();
    for (rho, z) in [(2.2, 0.3), (4.9, 0.0)] {
        let n = ortho3r_core::kinematics::ik::solution_count(&s.sel.man, rho, z);
        let (u, w) = v.to_pixel(rho, z);
        assert_eq!(pixel(&c, u, w), palette::solutions(n), "({rho}, {z})");
    }
}

#[wasm_bindgen_test]
fn the_joint_space_shows_aspects_or_the_heat_map() {
    let mut s = PageState::new(0);
    let c = canvas(460, 520);
    let v = draw_canvas(&c, Panel::Joint, &s, &mut None)
        .unwrap()
        .unwrap();
    let (u, w) = v.to_pixel(10.0, 60.0);
    let (t2, t3) = v.to_value(u.floor() + 0.5, w.floor() + 0.5).unwrap();
    let label = s
        .sel
        .analysis
        .aspect_map
        .label(t2.to_radians(), t3.to_radians());
    assert_eq!(pixel(&c, u, w), palette::aspect(label));
    update(&mut s, Msg::Heat(true), 0.0);
    draw_canvas(&c, Panel::Joint, &s, &mut None).unwrap();
    let k = ortho3r_core::indices::kinv(&s.sel.man, t2.to_radians(), t3.to_radians());
    assert_eq!(pixel(&c, u, w), palette::scale(k));
}

#[wasm_bindgen_test]
fn the_arm_draws_each_posture_in_its_colour() {
    let mut s = PageState::new(0);
    update(&mut s, Msg::SectionClick(2.2, 0.3), 0.0);
    let c = canvas(420, 360);
    draw_canvas(&c, Panel::Arm, &s, &mut None).unwrap();
    let ctx = ortho3r_web::browser::canvas::context(&c).unwrap();
    let d = ctx.get_image_data(0.0, 0.0, 420.0, 360.0).unwrap().data();
    for k in 0..4 {
        let col = palette::posture(k);
        let n = d.chunks(4).filter(|p| (p[0], p[1], p[2]) == col).count();
        assert!(n > 30, "posture {k}: {n} pixels");
    }
}

#[wasm_bindgen_test]
fn the_worker_entry_answers_a_typed_job() {
    // the start-up warm-up runs (its values are thrown away)
    ortho3r_web::warm_up(0, 2);
    ortho3r_web::warm_up(1, 2);
    let grid = Grid::new((0.5, 4.5), (0.5, 4.5), 16, 16).unwrap();
    let (_, job) = Overlay::new(MapIndex::KinvMax, 1.0, grid, 1, 0.0, 1)
        .unwrap()
        .dispatch(&mut [0])
        .pop()
        .unwrap();
    let wire = ortho3r_web::work(&ToWorker::Map(job.clone()).to_wire());
    let FromWorker::Map(reply) = FromWorker::from_wire(&wire).unwrap() else {
        panic!("not a map reply: {wire}");
    };
    assert_eq!(reply, answer(&job));
    assert_eq!(reply.values.unwrap().len(), job.pixels.len() / 2);
}

#[wasm_bindgen_test]
fn panels_export_as_svg_documents() {
    let mut s = PageState::new(0);
    update(&mut s, Msg::SectionClick(2.2, 0.3), 0.0);
    let sec = panels::svg_with_legend(Panel::Section, &s, 340, 620).unwrap();
    assert!(sec.starts_with("<svg") && sec.contains("<polyline") && sec.contains("<rect"));
    let f = palette::solutions(4);
    assert!(
        sec.contains(&format!("rgb({},{},{})", f.0, f.1, f.2))
            || sec.to_lowercase().contains(&palette::hex(f)),
        "no 4-solution fill"
    );
    let j = panels::svg_with_legend(Panel::Joint, &s, 460, 520).unwrap();
    assert!(j.contains("<polyline"));
    let m = panels::svg_with_legend(Panel::Map, &s, 640, 520).unwrap();
    assert!(m.contains("<polyline") && m.matches("<rect").count() > 50 && m.contains("WT3(4,0)"));
}
