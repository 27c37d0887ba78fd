//! The `vocalfold` command-line program: simulate without FMI, package the FMU,
//! write the mesh, benchmark the time step.

use clap::{Parser, Subcommand};
use std::process::ExitCode;
use vocalfold::cli;

#[derive(Parser)]
#[command(
    name = "vocalfold",
    version,
    about = "Finite-element vocal-fold model and FMI 2.0 FMU packager"
)]
struct Args {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run the model (the same code as the FMU, no FMI) and write a CSV.
    Simulate(cli::SimulateArgs),
    /// Write fmus/VocalFold.fmu from the built shared library.
    Package(cli::PackageArgs),
    /// Mesh one fold and write it as VTU for ParaView.
    Mesh(cli::MeshArgs),
    /// Measure the cost of one internal time step.
    Bench(cli::BenchArgs),
    /// Natural frequencies and mode shapes of one fold (2D or 3D).
    Modal(cli::ModalArgs),
    /// Phonation onset: eigenvalues of the linearized flow–fold system.
    Onset(cli::OnsetArgs),
}

fn main() -> ExitCode {
    // Like any Unix filter, end quietly when the reader of our output goes away
    // (`vocalfold modal | head -1`) instead of panicking in println!. Rust sets
    // SIGPIPE to "ignore" before main; this restores the default. The library
    // (the FMU) never touches the host's signals.
    #[cfg(unix)]
    // SAFETY: called once at start-up, before any thread exists.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    let args = Args::parse();
    let result = match args.command {
        Command::Simulate(a) => cli::simulate(&a),
        Command::Package(a) => cli::package(&a),
        Command::Mesh(a) => cli::mesh(&a),
        Command::Bench(a) => cli::bench(&a),
        Command::Modal(a) => cli::modal(&a),
        Command::Onset(a) => cli::onset(&a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("vocalfold: {e}");
            ExitCode::FAILURE
        }
    }
}
