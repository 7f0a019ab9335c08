//! `cornerfold` — the core from the shell, for batch runs, tests and benchmarks.

use std::process::ExitCode;

mod cmd_building;
mod cmd_check;
mod cmd_cityjson;
mod cmd_compose;
mod cmd_corpus;
mod cmd_detail;
mod cmd_skeleton;
mod cmd_solve;

const USAGE: &str = "usage: cornerfold --version | compose CONFIG.json | solve CONFIG.json [--obj OUT.obj] [--glb OUT.glb] [--log LOG.json] [--report REPORT.json] | check FILE | skeleton MODEL.obj [--scale m|cm|mm] [--tolerance METRES] | corpus DIR [--update-golden] [--repeat N] [--json OUT] | detail SOURCE [--theta DEG] [--T M] [--alpha DEG] [--attributes] | detail --list | building MODEL.obj [--detail NAME] [--use CONFIG.json] [--config OUT.json] [--obj OUT.obj] [--glb OUT.glb] | building FILE.city.json|FILE.city.jsonl|- [--object ID] [--lod L] [--detail NAME] [--threads N] [--obj|--glb|--ifc OUT] [--cityjson OUT|-]";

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
        Some("solve") => cmd_solve::run(&args[1..]),
        Some("check") => cmd_check::run(&args[1..]),
        Some("skeleton") => cmd_skeleton::run(&args[1..]),
        Some("building") => cmd_building::run(&args[1..]),
        Some("detail") => cmd_detail::run(&args[1..]),
        Some("corpus") => cmd_corpus::run(&args[1..]).and_then(|ok| {
            if ok {
                Ok(())
            } else {
                Err("corpus: some cases failed".into())
            }
        }),
        _ => Err(USAGE.to_string()),
    }
}
