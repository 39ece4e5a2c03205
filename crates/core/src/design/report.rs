//! A reported design: every index at full accuracy and the faces of the box
//! it lies on; its columns in a table or a CSV file, the same for every
//! front end.

use super::evaluate::Evaluation;
use super::query::Objective;
use serde::Serialize;

/// A reported design: every index at full accuracy, and the faces of the
/// box it lies on.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Reported {
    /// The evaluation (all values computed).
    pub eval: Evaluation,
    /// The box faces it lies on: `d3_min`, `d3_max`, …
    pub on_bound: Vec<&'static str>,
}

impl Reported {
    /// The columns of a front's table and CSV: the design, its topology,
    /// whether it is cuspidal, every objective, the box faces it lies on.
    pub const COLUMNS: [&'static str; 16] = [
        "d3",
        "d4",
        "r2",
        "wt",
        "cuspidal",
        "kinv_mean",
        "kinv_max",
        "prop4",
        "prop2",
        "prop_reachable",
        "vol4",
        "vol2",
        "vol_reachable",
        "margin",
        "length",
        "on_bound",
    ];

    /// Its fields under [`Reported::COLUMNS`], numbers in full precision
    /// (the shortest decimals that read back the same; "" for a value not
    /// computed, and for `wt` outside the family), `cuspidal` as
    /// `true`/`false`, the faces joined by `;`.
    pub fn fields(&self) -> Vec<String> {
        let e = &self.eval;
        let num = |v: f64| {
            if v.is_finite() {
                format!("{v}")
            } else {
                String::new()
            }
        };
        let mut f = vec![
            num(e.d3),
            num(e.d4),
            num(e.r2),
            // empty outside the family, as in the class maps' CSV
            e.wt.map_or("", |t| t.label()).to_string(),
            e.cuspidal.to_string(),
        ];
        f.extend(Objective::ALL.iter().map(|&o| num(e.value(o))));
        f.push(self.on_bound.join(";"));
        f
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_columns_name_every_objective_in_order() {
        let names: Vec<&str> = Objective::ALL.iter().map(|o| o.name()).collect();
        assert_eq!(&Reported::COLUMNS[5..15], &names[..]);
    }
}
