//! The URL hash `#d3=2&d4=1.5&r2=1` ↔ a manipulator.

use ortho3r_core::Manipulator;

/// The manipulator shown when the hash is missing or rejected.
pub const DEFAULT: (f64, f64, f64) = (2.0, 1.5, 1.0);

/// A number typed by a person: a decimal comma is read as a point
/// (`1,5` = 1.5) when there is no point already.
pub fn parse_number(name: &str, text: &str) -> Result<f64, String> {
    // a minus sign pasted from a paper (U+2212) is a minus
    let t = text.trim().replace('\u{2212}', "-");
    let t = t.as_str();
    let t = if t.contains(',') && !t.contains('.') {
        t.replace(',', ".")
    } else {
        t.to_string()
    };
    t.parse::<f64>()
        .map_err(|_| format!("{name} = \"{}\" is not a number", text.trim()))
}

/// Parses a hash (with or without the leading `#`). Every key must be
/// present and a valid number; the triple must be a valid manipulator.
pub fn parse(hash: &str) -> Result<Manipulator, String> {
    let body = hash.trim_start_matches('#');
    let (mut d3, mut d4, mut r2) = (None, None, None);
    for part in body.split('&').filter(|p| !p.is_empty()) {
        let (k, v) = part.split_once('=').unwrap_or((part, ""));
        let slot = match k {
            "d3" => &mut d3,
            "d4" => &mut d4,
            "r2" => &mut r2,
            _ => continue,
        };
        let v: f64 = v
            .trim()
            .parse()
            .map_err(|_| format!("{k} = \"{v}\" is not a number in the URL"))?;
        *slot = Some(v);
    }
    let need = |name: &str, v: Option<f64>| v.ok_or_else(|| format!("missing {name} in the URL"));
    let man = Manipulator::new(need("d3", d3)?, need("d4", d4)?, need("r2", r2)?)
        .map_err(|e| e.to_string())?;
    Ok(man)
}

/// Formats the hash of a manipulator (shortest round-trip decimals).
pub fn format(man: &Manipulator) -> String {
    format!(
        "#d3={}&d4={}&r2={}",
        trim(man.d3()),
        trim(man.d4()),
        trim(man.r2())
    )
}

fn trim(v: f64) -> String {
    let s = format!("{v:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s.is_empty() || s == "-" {
        "0".into()
    } else {
        s.into()
    }
}

/// The page's view keys of a hash: the overlay (`ov=kinv-mean`), the map
/// window when zoomed (`win=d3a,d3b,d4a,d4b`), the K⁻¹ heat map (`heat=1`)
/// and the clicked section point (`pick=ρ,z`). Unknown or malformed values
/// are ignored (the view is a convenience, the manipulator is the state).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ViewKeys {
    /// The overlay index name.
    pub overlay: Option<String>,
    /// The window `(d3 range, d4 range)`.
    pub window: Option<((f64, f64), (f64, f64))>,
    /// The heat map.
    pub heat: bool,
    /// The clicked point `(ρ, z)`.
    pub pick: Option<(f64, f64)>,
    /// The overlay's absolute colour scale (`scale=fixed`).
    pub fixed: bool,
}

fn nums(v: &str) -> Option<Vec<f64>> {
    v.split(',')
        .map(|t| t.trim().parse::<f64>().ok().filter(|x| x.is_finite()))
        .collect()
}

/// Reads the view keys of a hash.
pub fn view_keys(hash: &str) -> ViewKeys {
    let mut k = ViewKeys::default();
    for part in hash.trim_start_matches('#').split('&') {
        let (key, v) = part.split_once('=').unwrap_or((part, ""));
        match key {
            "ov" => k.overlay = Some(v.to_string()),
            "heat" => k.heat = v == "1",
            "scale" => k.fixed = v == "fixed",
            "win" => {
                // spans within the zoom's limits, [0.01, 100], on both axes
                let span = |a: f64, b: f64| ortho3r_plot::view::span_ok((a, b));
                if let Some(n) =
                    nums(v).filter(|n| n.len() == 4 && span(n[0], n[1]) && span(n[2], n[3]))
                {
                    k.window = Some(((n[0], n[1]), (n[2], n[3])));
                }
            }
            "pick" => {
                if let Some(n) = nums(v).filter(|n| n.len() == 2 && n[0] >= 0.0) {
                    k.pick = Some((n[0], n[1]));
                }
            }
            _ => {}
        }
    }
    k
}

/// Formats the view keys (`&`-joined, empty when all default).
pub fn format_view(k: &ViewKeys) -> String {
    let mut parts = Vec::new();
    if let Some(o) = &k.overlay {
        parts.push(format!("ov={o}"));
    }
    if let Some((a, b)) = k.window {
        parts.push(format!(
            "win={},{},{},{}",
            trim(a.0),
            trim(a.1),
            trim(b.0),
            trim(b.1)
        ));
    }
    if k.heat {
        parts.push("heat=1".into());
    }
    if k.fixed {
        parts.push("scale=fixed".into());
    }
    if let Some((r, z)) = k.pick {
        parts.push(format!("pick={},{}", trim(r), trim(z)));
    }
    parts.join("&")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn view_keys_round_trip_and_ignore_nonsense() {
        let k = ViewKeys {
            overlay: Some("kinv-max".into()),
            window: Some(((1.0, 2.5), (0.5, 2.0))),
            heat: true,
            pick: Some((2.2, -0.3)),
            fixed: true,
        };
        let h = format_view(&k);
        assert_eq!(
            h,
            "ov=kinv-max&win=1,2.5,0.5,2&heat=1&scale=fixed&pick=2.2,-0.3"
        );
        assert_eq!(view_keys(&format!("#d3=2&d4=1.5&r2=1&{h}")), k);
        let bad = view_keys("#win=3,1,0,1&pick=-1,0&heat=yes");
        assert_eq!(bad, ViewKeys::default());
        // spans the zoom could not reach (a hand-edited link) are refused
        for w in ["0,5,1,1.00001", "1,1.00001,0,5", "0,500,0,5"] {
            assert_eq!(view_keys(&format!("#win={w}")).window, None, "{w}");
        }
        assert!(view_keys("#win=0,5,1,1.01").window.is_some());
    }

    #[test]
    fn round_trip() {
        let m = parse("#d3=2&d4=1.5&r2=1").unwrap();
        assert_eq!((m.d3(), m.d4(), m.r2()), (2.0, 1.5, 1.0));
        assert_eq!(format(&m), "#d3=2&d4=1.5&r2=1");
    }

    #[test]
    fn rejects_bad_hashes() {
        assert!(parse("#d3=abc&d4=1&r2=1")
            .unwrap_err()
            .contains("not a number"));
        assert!(parse("#d3=1&d4=-1&r2=1").unwrap_err().contains("d4"));
        assert!(parse("#d3=1&r2=1").unwrap_err().contains("missing d4"));
        assert!(parse("").is_err());
        assert!(parse("#d3=1e300&d4=1&r2=1").is_err());
        assert!(parse("#d3=NaN&d4=1&r2=1").is_err());
    }

    #[test]
    fn typed_numbers_accept_a_decimal_comma() {
        assert_eq!(parse_number("d3", " 1,5 ").unwrap(), 1.5);
        assert_eq!(parse_number("d3", "2.5").unwrap(), 2.5);
        assert_eq!(parse_number("r2", "\u{2212}1").unwrap(), -1.0);
        assert!(parse_number("d3", "1,5.2")
            .unwrap_err()
            .contains("not a number"));
        assert!(parse_number("d3", "banana")
            .unwrap_err()
            .contains("d3 = \"banana\""));
    }
}
