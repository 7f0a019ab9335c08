//! `cornerfold` — the core from the shell, for batch runs, tests and benchmarks.

use std::process::ExitCode;

mod cmd_compose;
mod cmd_corpus;
mod cmd_skeleton;

const USAGE: &str = "usage: cornerfold --version | compose CONFIG.json | solve CONFIG.json | skeleton MODEL.obj [--scale m|cm|mm] [--tolerance METRES] | corpus DIR [--update-golden] [--repeat N] [--json OUT]";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("cornerfold: {message}");
            ExitCode::from(2)
        }
    }
}

fn run(args: &[String]) -> Result<(), String> {
    match args.first().map(String::as_str) {
        Some("--version") | Some("-V") => {
            println!("cornerfold {}", cornerfold::VERSION);
            Ok(())
        }
        Some("compose") => cmd_compose::run(&args[1..]),
        Some("solve") => {
            let path = args.get(1).ok_or(USAGE)?;
            let bytes = std::fs::read(path).map_err(|e| format!("{path}: {e}"))?;
            let _config = cornerfold::config::parse_corner_config(&bytes, path).map_err(|e| e.to_string())?;
            let _config = cmd_skeleton::resolve_config(_config, path)?;
            Err(cornerfold::SolveError::NotImplemented("solve: the contraction engine").to_string())
        }
        Some("skeleton") => cmd_skeleton::run(&args[1..]),
        Some("corpus") => cmd_corpus::run(&args[1..]).and_then(|ok| if ok { Ok(()) } else { Err("corpus: some cases failed".into()) }),
        _ => Err(USAGE.to_string()),
    }
}
