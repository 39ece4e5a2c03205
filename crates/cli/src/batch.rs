//! CSV batch mode: one row in, one row out; a bad row gets its own error.
//! Rows are processed in parallel with rayon, output in input order.

use crate::commands::{manipulator, numbers};
use ortho3r_core::classify::classify;
use ortho3r_core::ik::solve;
use ortho3r_core::indices::indices;
use ortho3r_core::topology::geometry;
use rayon::prelude::*;
use std::io::Read;

#[derive(Clone, Copy)]
pub enum Kind {
    Classify,
    Indices,
    Ik,
}

const CLASSIFY_HEADER: &str =
    "d3,d4,r2,domain,wt,cusps,nodes,aspects,cavity,four_solution_region,generic,error";
const INDICES_HEADER: &str =
    "d3,d4,r2,kinv_mean,kinv_max,prop4,prop2,prop_reachable,vol4,vol2,vol_reachable,error";
const IK_HEADER: &str = "d3,d4,r2,x,y,z,count,solutions,error";

pub fn run(file: &str, kind: Kind) -> Result<String, String> {
    let mut text = String::new();
    if file == "-" {
        std::io::stdin()
            .read_to_string(&mut text)
            .map_err(|e| format!("stdin: {e}"))?;
    } else {
        text = std::fs::read_to_string(file).map_err(|e| format!("{file}: {e}"))?;
    }
    let rows: Vec<&str> = text
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .filter(|l| !l.starts_with("d3"))
        .collect();
    let header = match kind {
        Kind::Classify => CLASSIFY_HEADER,
        Kind::Indices => INDICES_HEADER,
        Kind::Ik => IK_HEADER,
    };
    let lines: Vec<String> = rows.par_iter().map(|r| row(r, kind)).collect();
    let mut out = String::with_capacity(lines.len() * 64);
    out.push_str(header);
    out.push('\n');
    for l in lines {
        out.push_str(&l);
        out.push('\n');
    }
    Ok(out)
}

fn clean(s: &str) -> String {
    s.replace([',', '\n'], ";").replace('"', "'")
}

fn row(line: &str, kind: Kind) -> String {
    let cells: Vec<String> = line.split(',').map(|c| c.trim().to_string()).collect();
    let n = match kind {
        Kind::Ik => 6,
        _ => 3,
    };
    let names = ["d3", "d4", "r2", "x", "y", "z"];
    let echo: Vec<String> = (0..n)
        .map(|i| cells.get(i).cloned().unwrap_or_default())
        .collect();
    let empty = match kind {
        Kind::Classify => 8,
        Kind::Indices => 8,
        Kind::Ik => 2,
    };
    let fail = |e: String| format!("{},{}{}", echo.join(","), ",".repeat(empty), clean(&e));
    let vals = match numbers(&cells, &names[..n]) {
        Ok(v) => v,
        Err(e) => return fail(e),
    };
    let man = match manipulator(&vals) {
        Ok(m) => m,
        Err(e) => return fail(e),
    };
    let b = |v: bool| if v { "1" } else { "0" };
    match kind {
        Kind::Classify => {
            let c = classify(&man);
            let g = geometry(&man);
            format!(
                "{},{},{},{},{},{},{},{},{},{},{},",
                vals[0],
                vals[1],
                vals[2],
                c.domain,
                c.wt.label(),
                g.cusps,
                g.nodes,
                g.aspects,
                b(g.cavity),
                b(g.four_solution_region),
                b(g.generic)
            )
        }
        Kind::Indices => {
            let i = indices(&man);
            let p = i.proportions;
            format!(
                "{},{},{},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},",
                vals[0],
                vals[1],
                vals[2],
                i.kinv.mean,
                i.kinv.max,
                p.prop4,
                p.prop2,
                p.prop_reachable,
                p.vol4,
                p.vol2,
                p.vol_reachable
            )
        }
        Kind::Ik => match solve(&man, [vals[3], vals[4], vals[5]]) {
            Ok(s) => {
                let sols: Vec<String> = s
                    .solutions
                    .iter()
                    .map(|q| format!("{:.12};{:.12};{:.12}", q[0], q[1], q[2]))
                    .collect();
                format!("{},{},{},", echo.join(","), s.count(), sols.join("|"))
            }
            Err(e) => fail(e.to_string()),
        },
    }
}
