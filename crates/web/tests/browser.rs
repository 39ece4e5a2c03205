//! wasm-bindgen tests of the web crate, run in headless Chromium.
#![cfg(target_arch = "wasm32")]

use ortho3r_core::topology::Analysis;
use ortho3r_core::Manipulator;
use ortho3r_web::param_map::{self, Window};
use ortho3r_web::{hash, joint_space, section};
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

fn pixel(c: &HtmlCanvasElement, x: f64, y: f64) -> [u8; 4] {
    let ctx = ortho3r_web::canvas::context(c).unwrap();
    let d = ctx.get_image_data(x, y, 1.0, 1.0).unwrap().data();
    [d[0], d[1], d[2], d[3]]
}

#[wasm_bindgen_test]
fn hash_parsing_in_the_browser() {
    let m = hash::parse("#d3=2&d4=1.5&r2=1").unwrap();
    assert_eq!((m.d3, m.d4, m.r2), (2.0, 1.5, 1.0));
    assert!(hash::parse("#d3=abc&d4=1&r2=1").is_err());
    assert!(hash::parse("#d4=-1&d3=1&r2=1").is_err());
}

#[wasm_bindgen_test]
fn param_map_draws_the_topology_colour_under_a_point() {
    let c = canvas(640, 520);
    let mut cache = None;
    let v = param_map::draw(&c, 1.0, Window::DEFAULT, (2.0, 1.5), &mut cache, None).unwrap();
    let (u, w) = v.to_pixel(3.5, 1.0);
    let (d3, d4) = v.to_value(u, w).unwrap();
    assert!((d3 - 3.5).abs() < 1e-9 && (d4 - 1.0).abs() < 1e-9);
    // (3.5, 1.0) is WT3 for r2 = 1: its colour, not white
    let p = pixel(&c, u, w);
    let e = ortho3r_web::palette::light(ortho3r_web::palette::WT[2], 0.35);
    assert_eq!([p[0], p[1], p[2]], [e.0, e.1, e.2]);
    assert!(cache.is_some());
}

#[wasm_bindgen_test]
fn section_and_joint_space_draw_without_error() {
    let man = Manipulator::new(2.0, 1.5, 1.0).unwrap();
    let a = Analysis::new(&man);
    let c = canvas(460, 520);
    let v = section::draw(&c, &a, None, &[]).unwrap();
    // (ρ, z) = (2.2, 0.3) lies in the 4-solution region of WT3 (2, 1.5, 1)
    let (u, w) = v.to_pixel(2.2, 0.3);
    let p = pixel(&c, u.round(), w.round());
    let f = ortho3r_web::palette::count_fill(4);
    assert_eq!([p[0], p[1], p[2]], [f.0, f.1, f.2]);
    let c2 = canvas(460, 520);
    let asp = ortho3r_core::aspects::AspectMap::new(&man);
    let marks = joint_space::Marks {
        max_at: [0.0, 0.0],
        marks: &[[0.1, 0.2]],
        path: &[[0.0, 0.0], [0.5, 0.5]],
        heat: true,
    };
    joint_space::draw(&c2, &man, &asp, &marks).unwrap();
    let c3 = canvas(420, 360);
    ortho3r_web::arm::draw(&c3, &man, &[[0.0, 0.3, 0.5]], "test").unwrap();
}

#[wasm_bindgen_test]
fn worker_chunk_function_returns_the_core_values() {
    use ortho3r_core::maps::Grid;
    use ortho3r_web::overlay::{chunk_values, Overlay};
    let grid = Grid::new((0.5, 4.5), (0.5, 4.5), 16, 16).unwrap();
    let job = Overlay::new("kinv-max", 1.0, grid, 1, 0.0)
        .unwrap()
        .next_job()
        .unwrap();
    let js = serde_wasm_bindgen::to_value(&job).unwrap();
    let v = ortho3r_web::map_chunk(js).unwrap();
    assert_eq!(v, chunk_values(&job).unwrap());
    assert_eq!(v.len(), job.pixels.len() / 2);
    assert!(!v.is_empty());
    let bad = ortho3r_web::overlay::Job {
        index: "nope".into(),
        ..job
    };
    assert!(ortho3r_web::map_chunk(serde_wasm_bindgen::to_value(&bad).unwrap()).is_err());
}

#[wasm_bindgen_test]
fn panels_export_as_svg_documents() {
    let man = Manipulator::new(2.0, 1.5, 1.0).unwrap();
    let a = Analysis::new(&man);
    let s = section::svg(&a, 340, 620, Some((2.0, 0.3))).unwrap();
    assert!(s.starts_with("<svg") && s.contains("<polyline") && s.contains("<rect"));
    // the 4-solution shade is present as vector rectangles
    let f = ortho3r_web::palette::count_fill(4);
    assert!(
        s.contains(&format!("rgb({},{},{})", f.0, f.1, f.2))
            || s.contains("#4292C6")
            || s.contains("#4292c6"),
        "no 4-solution fill"
    );
    let asp = ortho3r_core::aspects::AspectMap::new(&man);
    let marks = joint_space::Marks {
        max_at: [0.0, 0.0],
        marks: &[],
        path: &[],
        heat: false,
    };
    let j = joint_space::svg(&man, &asp, &marks, 460, 520).unwrap();
    assert!(j.contains("<polyline"));
    let p = param_map::svg(1.0, Window::DEFAULT, (2.0, 1.5), None, 640, 520).unwrap();
    assert!(p.contains("<polyline") && p.matches("<rect").count() > 50);
}
