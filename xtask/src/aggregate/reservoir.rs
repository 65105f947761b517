//! The tables of the reservoir itself, no learning in them: fig 5.3's weight matrices
//! with their spectra, and table 5.1's declared search space.

use anyhow::Result;
use polars::prelude::*;

use esfq::esn::{Reservoir, spectral_radius};

use crate::experiment::{MatrixDecl, ParameterDecl};

/// Reservoir matrices drawn by the library, long form, and their measured spectra.
pub fn matrices(decls: &[MatrixDecl]) -> Result<(DataFrame, DataFrame)> {
    let (mut panel, mut row, mut column, mut weight) = (vec![], vec![], vec![], vec![]);
    let (mut names, mut sizes, mut radii, mut zeros, mut norms) = (vec![], vec![], vec![], vec![], vec![]);
    for d in decls {
        // The input dimension does not affect W; 4 is the cart-pole's.
        let r = Reservoir::generate(&d.reservoir, 4, d.seed)?;
        let w = r.w();
        for i in 0..w.nrows() {
            for j in 0..w.ncols() {
                panel.push(d.name.clone());
                row.push(i as i64);
                column.push(j as i64);
                weight.push(w[(i, j)]);
            }
        }
        names.push(d.name.clone());
        sizes.push(w.nrows() as i64);
        radii.push(spectral_radius(w)?);
        zeros.push(w.iter().filter(|v| **v == 0.0).count() as f64 / w.len() as f64);
        norms.push(w.norm());
    }
    let long = df!("panel" => panel, "row" => row, "col" => column, "weight" => weight)?;
    let summary = df!(
        "panel" => names,
        "size" => sizes,
        "spectral_radius" => radii,
        "zero_fraction" => zeros,
        "frobenius_norm" => norms,
    )?;
    Ok((long, summary))
}

/// The declared search space, one row per parameter (Table 5.1).
pub fn search_space(params: &[ParameterDecl]) -> Result<DataFrame> {
    let kind = |p: &ParameterDecl| {
        serde_json::to_value(p.kind)
            .ok()
            .and_then(|v| v.as_str().map(str::to_string))
            .unwrap_or_default()
    };
    Ok(df!(
        "parameter" => params.iter().map(|p| p.name.clone()).collect::<Vec<_>>(),
        "values" => params.iter().map(ParameterDecl::values_text).collect::<Vec<_>>(),
        "kind" => params.iter().map(kind).collect::<Vec<_>>(),
        "optimized" => params.iter().map(ParameterDecl::is_optimized).collect::<Vec<_>>(),
        "only_with_readout" => params.iter().map(|p| p.when.clone().unwrap_or_default()).collect::<Vec<_>>(),
        "config_key" => params.iter().map(|p| p.key.clone()).collect::<Vec<_>>(),
        "description" => params.iter().map(|p| p.description.clone()).collect::<Vec<_>>(),
    )?)
}
