//! `cargo xtask`: the reproduction pipeline (declared experiments → cells → cached
//! results → tables → figures). This is the orchestrator's skeleton: it parses its
//! subcommands and says plainly which ones exist yet.

use std::process::ExitCode;

const USAGE: &str = "\
usage: cargo xtask <command>

commands:
  reproduce <target>   run every cell a thesis figure needs, aggregate, draw (not yet built)
  list                 list the targets (not yet built)
  help                 this text

Until the pipeline exists, single runs are made with the library's binary:
  cargo run --release -- train --config FILE --out DIR";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        None | Some("help") | Some("--help") | Some("-h") => {
            println!("{USAGE}");
            ExitCode::SUCCESS
        }
        Some(cmd @ ("reproduce" | "list" | "plan" | "run-cell" | "bench" | "paper")) => {
            eprintln!(
                "xtask {cmd}: the reproduction pipeline is not built yet (declared experiments, \
                 the cell cache and aggregation come next); see README.md for what works today"
            );
            ExitCode::from(2)
        }
        Some(other) => {
            eprintln!("xtask: unknown command `{other}`\n\n{USAGE}");
            ExitCode::from(2)
        }
    }
}
