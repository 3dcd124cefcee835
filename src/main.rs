//! The `nmpcc` binary: the command line of `cli`, run on a thread with a
//! large stack, its result turned into an exit code.

use clap::Parser;
use std::process::ExitCode;

mod cli;

/// Compilation recurses over expressions; give it room (the parser bounds depth).
const STACK_BYTES: usize = 256 << 20;

/// Rust ignores SIGPIPE, so printing to a closed pipe (`nmpcc solve ... | head`)
/// panics in `println!`. A command-line tool should just stop, as `cat` does.
fn restore_default_sigpipe() {
    #[cfg(unix)]
    // SAFETY: called first thing in main, before any thread exists; SIG_DFL
    // is a valid disposition for SIGPIPE.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}

fn main() -> ExitCode {
    restore_default_sigpipe();
    let args: Vec<String> = std::env::args().collect();
    // AMPL's and Pyomo's ways of calling a solver, which clap would refuse:
    // `nmpcc -v` for the version, `nmpcc STUB -AMPL [key=value ...]` to solve.
    if args.len() == 2 && args[1] == "-v" {
        println!(
            "nmpcc {} (AMPL solver interface: nmpcc STUB -AMPL)",
            env!("CARGO_PKG_VERSION")
        );
        return ExitCode::SUCCESS;
    }
    if args.iter().skip(1).any(|a| a == "-AMPL") {
        return on_worker(move || cli::ampl::run(&args[1..]));
    }
    // Usage errors exit with 1, as every other bad input does (clap's own
    // convention is 2); --help and --version still exit with 0.
    let cli = match cli::Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let _ = e.print();
            return if e.use_stderr() {
                ExitCode::from(1)
            } else {
                ExitCode::SUCCESS
            };
        }
    };
    on_worker(move || cli::run(cli))
}

/// Run a command on a thread with a large stack; its result to an exit code.
fn on_worker(f: impl FnOnce() -> Result<bool, String> + Send + 'static) -> ExitCode {
    let worker = std::thread::Builder::new()
        .name("nmpcc".into())
        .stack_size(STACK_BYTES)
        .spawn(f);
    let result = match worker {
        Ok(handle) => handle
            .join()
            .unwrap_or_else(|_| Err("internal error (a panic): please report it".into())),
        Err(e) => Err(format!("cannot start a thread: {e}")),
    };
    match result {
        Ok(true) => ExitCode::SUCCESS,
        Ok(false) => ExitCode::from(1),
        Err(msg) => {
            eprintln!("error: {msg}");
            ExitCode::from(1)
        }
    }
}
